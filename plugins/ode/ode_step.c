/* The per-step work: each wheel body's state into a skog_wheel_state, the
 * tyre step, and the tyre's force and moment onto the body. Called before
 * every dWorldStep, because ODE clears the force accumulators in it. */
#include <math.h>

#include "ode_instance.h"

static const skog_tyre_output sk_ode_zero_output = SKOG_TYRE_OUTPUT_INIT;

static int finite3(const double v[3]) {
  return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* The rim as the tyre sees it; 0 (with what) if ODE's state is not finite. */
static int read_wheel_state(const sk_ode_wheel *w, skog_wheel_state *ws, const char **what) {
  const dReal *p = dBodyGetPosition(w->body);
  const dReal *v = dBodyGetLinearVel(w->body);
  const dReal *omega = dBodyGetAngularVel(w->body);
  dVector3 axis;
  dBodyVectorToWorld(w->body, w->axis_body[0], w->axis_body[1], w->axis_body[2], axis);
  for (int k = 0; k < 3; k++) {
    ws->centre[k] = p[k];
    ws->axis[k] = axis[k];
    ws->velocity[k] = v[k];
    ws->angular_velocity[k] = omega[k];
  }
  *what = !finite3(ws->centre)             ? "position"
          : !finite3(ws->axis)             ? "rotation"
          : !finite3(ws->velocity)         ? "linear velocity"
          : !finite3(ws->angular_velocity) ? "angular velocity"
                                           : NULL;
  if (*what) return 0;
  /* A rotation that ODE has let drift from orthonormal still gives a
   * finite axis; the tyre wants it unit. */
  double n = sqrt(ws->axis[0] * ws->axis[0] + ws->axis[1] * ws->axis[1] + ws->axis[2] * ws->axis[2]);
  if (!(n > 0)) {
    *what = "rotation";
    return 0;
  }
  for (int k = 0; k < 3; k++) ws->axis[k] /= n;
  return 1;
}

/* Records the first failure of this step; later ones only in the return. */
static int step_fail(skog_ode *ode, int rc, int first_rc, int wheel, const char *what,
                     const char *detail) {
  if (first_rc == SKOG_OK)
    sk_ode_fail(&ode->error, rc, "skog_ode step: wheel %d: %s%s%s", wheel, what,
                detail ? ": " : "", detail ? detail : "");
  return first_rc == SKOG_OK ? rc : first_rc;
}

/* The tyres of part `part` of `parts`: wheels i with i % parts == part. */
static void step_part(void *ctx, int part, int parts) {
  skog_ode *ode = ctx;
  for (int i = part; i < ode->count; i += parts) {
    sk_ode_wheel *w = &ode->wheels[i];
    if (w->bad_state) continue;
    w->next = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
    w->rc = ode->soil ? skog_tyre_step_soil_begin(w->tyre, ode->soil, &w->ws, ode->dt, &w->next)
                      : skog_tyre_step(w->tyre, ode->terrain, &w->ws, ode->dt, &w->next);
  }
}

int sk_ode_step(skog_ode *ode, double dt) {
  if (!ode) return SKOG_EINVAL;
  sk_ode_clear_error(&ode->error);
  if (!(dt > 0) || !isfinite(dt))
    return sk_ode_fail(&ode->error, SKOG_EINVAL, "skog_ode step: dt %g is not finite and > 0", dt);

  /* ODE is read and written on the host's thread only: the bodies' states
   * first, then the tyres (on the pool's threads when set_threads asked
   * for them), then the forces, wheel by wheel in order. */
  for (int i = 0; i < ode->count; i++) {
    sk_ode_wheel *w = &ode->wheels[i];
    w->ws = (skog_wheel_state)SKOG_WHEEL_STATE_INIT;
    w->bad_state = NULL;
    if (!read_wheel_state(w, &w->ws, &w->bad_state) && !w->bad_state) w->bad_state = "state";
  }
  ode->dt = dt;
  if (ode->pool)
    sk_ode_pool_run(ode->pool);
  else
    step_part(ode, 0, 1);
  /* On a soil the tyres above only began their steps, each on the soil as
   * this step found it (whatever the threads); its state is shared, so the
   * steps are taken into it here, one after another, in the wheels' order. */
  if (ode->soil)
    for (int i = 0; i < ode->count; i++) {
      sk_ode_wheel *w = &ode->wheels[i];
      if (!w->bad_state && w->rc == SKOG_OK) w->rc = skog_tyre_step_soil_commit(w->tyre, ode->soil);
    }

  int first_rc = SKOG_OK;
  for (int i = 0; i < ode->count; i++) {
    sk_ode_wheel *w = &ode->wheels[i];
    if (w->bad_state) {
      w->out = sk_ode_zero_output;
      first_rc = step_fail(ode, SKOG_EINVAL, first_rc, i, "the body's state is not finite",
                           w->bad_state);
      continue;
    }
    const skog_tyre_output out = w->next;
    if (w->rc < 0) {
      w->out = sk_ode_zero_output;
      first_rc = step_fail(ode, w->rc, first_rc, i, "tyre step failed", skog_strerror(w->rc));
      continue;
    }
    /* The library promises finite output; ODE gets nothing else. */
    if (!finite3(out.force) || !finite3(out.moment)) {
      w->out = sk_ode_zero_output;
      first_rc = step_fail(ode, SKOG_ERANGE, first_rc, i, "the tyre's force is not finite", NULL);
      continue;
    }
    w->out = out;
    /* ODE keeps the accumulators of a disabled body to the next step it is
     * enabled in; adding to them every step would pile force up. */
    if (!dBodyIsEnabled(w->body)) continue;
    /* On the wheel centre, which is the body's position: the moment is the
     * torque about the centre of mass that ODE integrates. */
    dBodyAddForce(w->body, out.force[0], out.force[1], out.force[2]);
    dBodyAddTorque(w->body, out.moment[0], out.moment[1], out.moment[2]);
  }
  return first_rc;
}

int sk_ode_set_threads(skog_ode *ode, int threads, skog_error *err) {
  if (!ode) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode set_threads: instance is NULL");
  if (threads < 1 || threads > 64)
    return sk_ode_fail(err, SKOG_ERANGE, "skog_ode set_threads: %d threads (1 to 64)", threads);
  sk_ode_pool_stop(ode->pool);
  ode->pool = NULL;
  if (threads == 1) return SKOG_OK;
  int rc = sk_ode_pool_start(&ode->pool, threads, step_part, ode);
  if (rc != SKOG_OK)
    return sk_ode_fail(err, rc, "skog_ode set_threads: cannot start %d threads", threads - 1);
  return SKOG_OK;
}

int sk_ode_set_soil(skog_ode *ode, skog_soil *soil, skog_error *err) {
  if (!ode) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode set_soil: instance is NULL");
  ode->soil = soil;
  sk_ode_clear_error(err);
  return SKOG_OK;
}

int sk_ode_soil_info(const skog_ode *ode, int wheel_index, skog_soil_tyre_info *info) {
  if (!ode || !info || wheel_index < 0 || wheel_index >= ode->count) return SKOG_EINVAL;
  if (!ode->soil) return SKOG_EKEY;
  return skog_soil_tyre_info_get(ode->soil, ode->wheels[wheel_index].tyre, info);
}
