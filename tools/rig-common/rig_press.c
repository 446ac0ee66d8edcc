/* The static rig (rig_press.h). Every evaluation resets the tyre and takes
 * one step at rest: the relaxation states start at zero and stay there
 * (no motion, no slip), so the force is the radial springs' alone and a
 * pure function of the deflection. */
#include "rig_press.h"

#include <math.h>
#include <string.h>

#include "tool_error.h"

#define PRESS_DT 1e-3 /* s; the step at rest does not depend on it */

static int contact_at(rig_press *p, double z, int *contact, skog_error *err) {
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  w.centre[0] = p->x, w.centre[2] = z;
  skog_tyre_reset(p->tyre);
  int rc = skog_tyre_step(p->tyre, p->ground, &w, PRESS_DT, &o);
  p->evaluations++;
  if (rc != SKOG_OK) return tool_fail(err, rc, "tyre step failed at hub height %g m (%s)", z, skog_strerror(rc));
  *contact = o.elements_in_contact > 0;
  return SKOG_OK;
}

int rig_press_init(rig_press *p, const skog_tyre_params *params, const skog_terrain *ground,
                   double ground_top, double x, skog_error *err) {
  memset(p, 0, sizeof *p);
  p->ground = ground;
  p->x = x;
  int rc = skog_tyre_params_get(params, "UNLOADED_RADIUS", &p->r0);
  if (rc != SKOG_OK) return tool_fail(err, rc, "tyre has no UNLOADED_RADIUS");
  rc = skog_tyre_create(params, &p->tyre, err);
  if (rc != SKOG_OK) return rc;
  p->max_delta = 0.6 * p->r0;
  /* First contact: the highest hub at which an element touches. Lowering
   * the hub only deepens every element (the ground is a height field), so
   * contact is monotone in the height and bisection finds the edge. */
  double hi = ground_top + p->r0 + 0.01, lo = ground_top + 0.4 * p->r0;
  int c_hi, c_lo;
  if ((rc = contact_at(p, hi, &c_hi, err)) != SKOG_OK || (rc = contact_at(p, lo, &c_lo, err)) != SKOG_OK)
    goto fail;
  if (c_hi || !c_lo) {
    rc = tool_fail(err, SKOG_EINVAL, "cannot find the first contact of the tyre with the ground");
    goto fail;
  }
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    int c;
    if ((rc = contact_at(p, mid, &c, err)) != SKOG_OK) goto fail;
    if (c) lo = mid; else hi = mid;
  }
  p->z_touch = hi;
  return SKOG_OK;
fail:
  rig_press_free(p);
  return rc;
}

int rig_press_on_ground(rig_press *p, const skog_tyre_params *params, const rig_ground *g,
                        skog_terrain **terrain, skog_error *err) {
  int rc = rig_ground_build(g, terrain, err);
  if (rc != SKOG_OK) return rc;
  return rig_press_init(p, params, *terrain, rig_ground_top(g), 0, err);
}

void rig_press_free(rig_press *p) {
  skog_tyre_free(p->tyre);
  p->tyre = NULL;
}

int rig_press_retyre(rig_press *p, const skog_tyre_params *params, skog_error *err) {
  skog_tyre *t = NULL;
  int rc = skog_tyre_create(params, &t, err);
  if (rc != SKOG_OK) return rc;
  skog_tyre_free(p->tyre);
  p->tyre = t;
  return SKOG_OK;
}

int rig_press_at(rig_press *p, double delta, skog_tyre_output *out, skog_error *err) {
  if (!isfinite(delta)) return tool_fail(err, SKOG_EINVAL, "deflection is not finite");
  /* deeper, the hub nears the ground and the tyre bottoms: no data */
  if (delta > p->max_delta)
    return tool_fail(err, SKOG_ERANGE,
                    "deflection %.6g m is more than the tyre can take (at most %.3g m, 0.6 of its radius)",
                    delta, p->max_delta);
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = p->x, w.centre[2] = p->z_touch - delta;
  skog_tyre_reset(p->tyre);
  int rc = skog_tyre_step(p->tyre, p->ground, &w, PRESS_DT, out);
  p->evaluations++;
  if (rc != SKOG_OK)
    return tool_fail(err, rc, "tyre step failed at deflection %g m (%s)", delta, skog_strerror(rc));
  return SKOG_OK;
}

int rig_press_force(rig_press *p, double delta, double *fz, double *fx, skog_error *err) {
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  int rc = rig_press_at(p, delta, &o, err);
  if (fz) *fz = o.force[2];
  if (fx) *fx = o.force[0];
  return rc;
}

int rig_press_bracket(rig_press *p, double load, double step, double *lo, double *hi,
                      skog_error *err) {
  if (!(load > 0) || !isfinite(load))
    return tool_fail(err, SKOG_ERANGE, "load %g N is out of range: must be > 0", load);
  double a = 0, f = 0;
  int rc;
  for (;;) {
    double b = fmin(a + step, p->max_delta);
    if ((rc = rig_press_force(p, b, &f, NULL, err)) != SKOG_OK) return rc;
    if (f >= load) {
      *lo = a, *hi = b;
      return SKOG_OK;
    }
    if (b >= p->max_delta)
      return tool_fail(err, SKOG_ERANGE,
                      "load %g N is more than the tyre carries at %.3g m deflection (%.6g N)",
                      load, p->max_delta, f);
    a = b;
  }
}

int rig_press_bisect(rig_press *p, double load, double tol, double *delta, double *gap,
                     skog_error *err) {
  double lo, hi, flo = 0, fhi = 0;
  int rc = rig_press_bracket(p, load, 0.01, &lo, &hi, err);
  if (rc != SKOG_OK) return rc;
  if ((rc = rig_press_force(p, hi, &fhi, NULL, err)) != SKOG_OK) return rc;
  if (lo > 0 && (rc = rig_press_force(p, lo, &flo, NULL, err)) != SKOG_OK) return rc;
  while (hi - lo > tol) {
    double mid = 0.5 * (lo + hi), f;
    if (mid <= lo || mid >= hi) break;
    if ((rc = rig_press_force(p, mid, &f, NULL, err)) != SKOG_OK) return rc;
    if (f >= load) hi = mid, fhi = f; else lo = mid, flo = f;
  }
  /* hi is on the curve at or above the load: the answer. The interpolation
   * inside the final bracket is the smooth-part equilibrium. */
  double d = fhi > flo ? lo + (hi - lo) * (load - flo) / (fhi - flo) : hi;
  *delta = d;
  /* On a smooth part the final bracket holds a force difference of the
   * slope times tol (under a millinewton for tol = 1e-10 m); across a step
   * it holds the step. */
  if (gap) *gap = fhi - flo > 1e-6 * load ? fhi - flo : 0;
  return SKOG_OK;
}
