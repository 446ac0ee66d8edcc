/* The start at rest: the machine is solved for its static equilibrium on
 * the ground before t = 0, so that the run starts with the tyres carrying
 * the weight instead of dropping it onto them.
 *
 * The solve is dynamic relaxation: from the levelled pose just above the
 * ground (sim_world.c), the machine is stepped braked with every body's
 * velocities damped at START_DAMPING per second (ODE's body damping, no
 * threshold) until no body moves faster than START_SPEED (m/s, and rad/s
 * for spin) for START_CALM_STEPS steps in a row, or START_MAX_TIME is
 * spent. Damping forces vanish at rest, so where it stops is an
 * equilibrium of the undamped machine: tyre forces, joints, brakes and
 * weight in balance. Then the damping is removed, every velocity is set to
 * zero and the clock, distance and timers start from 0; the tyres keep
 * their states (the slip states that hold a braked machine on a slope).
 *
 * --drop M skips it: the machine then falls from M above the ground. */
#include <math.h>

#include "sim_internal.h"

#define START_DAMPING 8.0    /* 1/s: about critical for the 2 Hz body on its tyres */
#define START_SPEED 1e-4     /* m/s, rad/s */
#define START_CALM_STEPS 200 /* in a row */
#define START_MAX_TIME 60.0  /* s of relaxation */

static double fastest(const sim *s) {
  double v = 0;
  for (int b = 0; b < s->asm_.nbodies; b++) {
    const dReal *l = dBodyGetLinearVel(s->body[b]), *w = dBodyGetAngularVel(s->body[b]);
    v = fmax(v, sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]));
    v = fmax(v, sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  }
  return v;
}

static void set_damping(sim *s, double scale) {
  for (int b = 0; b < s->asm_.nbodies; b++) {
    dBodySetLinearDamping(s->body[b], scale);
    dBodySetAngularDamping(s->body[b], scale);
    dBodySetLinearDampingThreshold(s->body[b], 0);
    dBodySetAngularDampingThreshold(s->body[b], 0);
  }
}

int sim_start_at_rest(sim *s, skog_error *err) {
  const double dt = s->cfg.dt;
  const long max_steps = lround(START_MAX_TIME / dt);
  set_damping(s, 1 - exp(-START_DAMPING * dt)); /* ODE scales velocities by 1 - scale a step */
  s->starting = 1;
  long calm = 0, n = 0;
  while (calm < START_CALM_STEPS && n < max_steps) {
    int rc = sim_step(s, err);
    if (rc) return rc;
    n++;
    calm = fastest(s) < START_SPEED ? calm + 1 : 0;
  }
  s->starting = 0;
  s->start_steps = n;
  s->start_speed = fastest(s);
  set_damping(s, 0);
  for (int b = 0; b < s->asm_.nbodies; b++) {
    dBodySetLinearVel(s->body[b], 0, 0, 0);
    dBodySetAngularVel(s->body[b], 0, 0, 0);
  }
  s->steps = 0, s->t = 0, s->distance = 0;
  s->tyre_seconds = 0, s->ode_seconds = 0;
  s->v_ref = 0, s->v_int = 0;
  return SKOG_OK;
}

void sim_start_info(const sim *s, long *steps, double *fastest) {
  *steps = s->start_steps, *fastest = s->start_speed;
}
