/* Divergence: a run whose numbers left the physics behind. A blown-up
 * integration still produces numbers (6 GJ and -106 m/s within 10 ms with
 * C_RADIAL = 1e7 at dt = 1 ms), and a summary of them would read as a
 * result; the run is stopped instead, naming when and what. The bounds are
 * far beyond what a forwarder does (1.5 m/s at most, a wheel turning at
 * 2-3 rad/s, a drop of at most 10 m) and far below what a blow-up reaches
 * in a few steps. */
#include <math.h>
#include <stdio.h>

#include "sim_internal.h"

#define GUARD_SPIN_MAX 50.0  /* rad/s: a 0.67 m wheel at 120 km/h */
#define GUARD_RISE_MAX 3.0   /* m above the ground, beyond where the body started */

static int diverged(sim *s, skog_error *err, const char *what, const char *body, double value,
                    const char *unit, double bound) {
  if (err) {
    err->code = SKOG_ERANGE;
    snprintf(err->message, sizeof err->message,
             "the simulation diverged at t = %.4f s: %.40s %s %.4g %s (bound %.3g); try a smaller --dt "
             "or softer settings", s->t, body, what, value, unit, bound);
  }
  return SKOG_ERANGE;
}

/* How high body b is above the ground under it (edge-held off the grid). */
static double height_above_ground(const sim *s, int b) {
  const dReal *p = dBodyGetPosition(s->body[b]);
  skog_terrain_point pt = {0, 0, 0, 0};
  skog_terrain_sample(s->terrain, p[0], p[1], &pt);
  return p[2] - pt.z;
}

void sim_guard_start(sim *s) {
  for (int b = 0; b < s->asm_.nbodies; b++) s->start_height[b] = height_above_ground(s, b);
}

int sim_guard_check(sim *s, skog_error *err) {
  /* without a ground (--contact none) the machine falls freely: no bound */
  if (s->cfg.contact == SIM_CONTACT_NONE) return SKOG_OK;
  /* a drop from 10 m lands at 14 m/s; the machine drives at 1.5 m/s at most */
  double v_max = sqrt(2 * 9.81 * (s->cfg.drop + GUARD_RISE_MAX)) + 3 * fabs(s->cfg.speed) + 5;
  for (int b = 0; b < s->asm_.nbodies; b++) {
    const char *name = s->asm_.bodies[b].name;
    const dReal *v = dBodyGetLinearVel(s->body[b]);
    const dReal *w = dBodyGetAngularVel(s->body[b]);
    double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double spin = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(speed <= v_max)) return diverged(s, err, "moves at", name, speed, "m/s", v_max);
    if (!(spin <= GUARD_SPIN_MAX)) return diverged(s, err, "turns at", name, spin, "rad/s", GUARD_SPIN_MAX);
    /* off the ground by metres: every 10th step, it takes a terrain sample */
    if (s->steps % 10) continue;
    double rise = height_above_ground(s, b) - s->start_height[b];
    if (!(rise <= GUARD_RISE_MAX)) return diverged(s, err, "rose above the ground by", name, rise, "m", GUARD_RISE_MAX);
  }
  return SKOG_OK;
}
