/* The step of one wheel: the body's state to a skog_wheel_state, one tyre
 * step per distinct simulation time, the force and moment onto
 * qfrc_passive at the wheel centre, the outputs into the plug-in state. */
#include <math.h>
#include <string.h>

#include "mj_wheel.h"
#include "skog_mujoco.h"

static void write_outputs(const skog_tyre_output *o, mjtNum *s) {
  for (int k = 0; k < 3; k++) s[SKOG_MJ_FORCE + k] = o->force[k], s[SKOG_MJ_MOMENT + k] = o->moment[k];
  s[SKOG_MJ_FX] = o->fx;
  s[SKOG_MJ_FY] = o->fy;
  s[SKOG_MJ_FZ] = o->fz;
  s[SKOG_MJ_SLIP_RATIO] = o->slip_ratio;
  s[SKOG_MJ_SLIP_ANGLE] = o->slip_angle;
  s[SKOG_MJ_DEFLECTION] = o->deflection;
  s[SKOG_MJ_AREA] = o->area_elements;
  s[SKOG_MJ_PRESSURE] = o->mean_pressure;
  s[SKOG_MJ_ELEMENTS] = o->elements_in_contact;
  s[SKOG_MJ_FLAGS] = o->flags;
}

static void step_tyre(const mjModel *m, mjData *d, int instance, mj_wheel *w, mjtNum *state) {
  const int b = w->body;
  skog_wheel_state ws = SKOG_WHEEL_STATE_INIT;
  mjtNum vel[6]; /* rot:lin at the body frame's origin, world orientation */
  mj_objectVelocity(m, d, mjOBJ_XBODY, b, vel, 0); /* at the frame origin, not the com */
  const mjtNum *R = d->xmat + 9 * b; /* row-major body-to-world rotation */
  for (int k = 0; k < 3; k++) {
    ws.centre[k] = d->xpos[3 * b + k];
    ws.axis[k] = R[3 * k] * w->axis_body[0] + R[3 * k + 1] * w->axis_body[1] +
                 R[3 * k + 2] * w->axis_body[2];
    ws.angular_velocity[k] = vel[k];
    ws.velocity[k] = vel[3 + k];
  }
  skog_tyre_output out = SKOG_TYRE_OUTPUT_INIT;
  int rc = skog_tyre_step(w->tyre, w->ground->terrain, &ws, m->opt.timestep, &out);
  if (rc != SKOG_OK) {
    skog_tyre_output zero = SKOG_TYRE_OUTPUT_INIT;
    out = zero;
    if (!w->warned) {
      w->warned = 1;
      mju_warning("%s: body '%s' (instance %d): tyre step failed at t = %g (%s); no force "
                  "applied", SKOG_MJ_PLUGIN_NAME, mj_id2name(m, mjOBJ_BODY, b), instance,
                  d->time, skog_strerror(rc));
    }
  }
  write_outputs(&out, state);
}

void mj_wheel_compute(const mjModel *m, mjData *d, int instance, mj_wheel *w, mjtNum *state) {
  /* mj_forward may run more than once at one time (a host's extra
   * mj_forward, mj_step's own): the tyre's states advance once. */
  if (!(d->time == w->last_time)) {
    step_tyre(m, d, instance, w, state);
    w->last_time = d->time;
  }
  mjtNum force[3] = {state[SKOG_MJ_FORCE], state[SKOG_MJ_FORCE + 1], state[SKOG_MJ_FORCE + 2]};
  mjtNum moment[3] = {state[SKOG_MJ_MOMENT], state[SKOG_MJ_MOMENT + 1],
                      state[SKOG_MJ_MOMENT + 2]};
  mj_applyFT(m, d, force, moment, d->xpos + 3 * w->body, w->body, d->qfrc_passive);
}
