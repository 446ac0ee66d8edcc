/* The soil bin (rig_soil.h). */
#include "rig_soil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool_error.h"

#define BIN_H 0.01       /* m: node spacing */
#define BIN_HALF_WIDTH 1 /* m either side of the wheel's plane */
#define PRESS_DT 1e-3    /* s; the step at rest does not depend on it */

int rig_soil_open(rig_soil *b, const char *path, double length, skog_error *err) {
  memset(b, 0, sizeof *b);
  int rc = skog_soil_params_load(path, &b->params, err);
  if (rc != SKOG_OK) return rc;
  double phi = 0;
  skog_soil_params_get(b->params, "KC", &b->k_c);
  skog_soil_params_get(b->params, "KPHI", &b->k_phi);
  skog_soil_params_get(b->params, "N", &b->n);
  skog_soil_params_get(b->params, "COHESION", &b->cohesion);
  skog_soil_params_get(b->params, "FRICTION_ANGLE", &phi);
  b->tan_phi = tan(phi);
  const size_t nx = (size_t)ceil((length + 2) / BIN_H) + 1, ny = 2 * BIN_HALF_WIDTH * 100 + 1;
  double *z = calloc(nx * ny, sizeof *z); /* flat: the undisturbed surface at 0 */
  if (!z) {
    rig_soil_close(b);
    return tool_fail(err, SKOG_ENOMEM, "out of memory for the soil bin");
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.x0 = -1, d.y0 = -BIN_HALF_WIDTH, d.dx = d.dy = BIN_H, d.z = z;
  rc = skog_terrain_create_grid(&d, &b->bed, err);
  free(z);
  if (rc == SKOG_OK) rc = skog_soil_create(b->bed, b->params, &b->soil, err);
  if (rc != SKOG_OK) rig_soil_close(b);
  return rc;
}

void rig_soil_close(rig_soil *b) {
  skog_soil_free(b->soil);
  skog_terrain_free(b->bed);
  skog_soil_params_free(b->params);
  memset(b, 0, sizeof *b);
}

static skog_wheel_state wheel(double x, double z, double v, double vz, double spin) {
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = x, w.centre[1] = RIG_SOIL_WHEEL_Y, w.centre[2] = z;
  w.velocity[0] = v, w.velocity[2] = vz;
  w.angular_velocity[1] = spin; /* axis +y: forward roll */
  return w;
}

static int step(rig_soil *b, skog_tyre *t, const skog_wheel_state *w, double dt,
                skog_tyre_output *o, skog_error *err) {
  *o = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
  int rc = skog_tyre_step_soil(t, b->soil, w, dt, o);
  if (rc == SKOG_EUNSUPPORTED)
    return tool_fail(err, rc, "--soil needs a tyre with the ring (INTERRADIAL_MODEL = 1)");
  if (rc != SKOG_OK)
    return tool_fail(err, rc, "tyre step on the soil failed at x = %g m, hub height %g m (%s)",
                    w->centre[0], w->centre[2], skog_strerror(rc));
  return SKOG_OK;
}

int rig_soil_press_at(rig_soil *b, skog_tyre *t, double z, skog_tyre_output *o,
                      skog_soil_tyre_info *info, skog_error *err) {
  skog_soil_reset(b->soil);
  skog_tyre_reset(t);
  skog_wheel_state w = wheel(0, z, 0, 0, 0);
  int rc = step(b, t, &w, PRESS_DT, o, err);
  if (rc != SKOG_OK) return rc;
  *info = (skog_soil_tyre_info)SKOG_SOIL_TYRE_INFO_INIT;
  skog_soil_tyre_info_get(b->soil, t, info); /* EKEY (zeroed) when nothing touched */
  return SKOG_OK;
}

int rig_soil_press_to(rig_soil *b, skog_tyre *t, double r0, double load, double *z,
                      skog_tyre_output *o, skog_soil_tyre_info *info, skog_error *err) {
  /* fz falls as the hub rises (the surface is a height field and the
   * soil's laws are monotone): fz(lo) >= load > fz(hi) = 0 */
  double lo = 0.4 * r0, hi = r0 + 0.001;
  int rc = rig_soil_press_at(b, t, lo, o, info, err);
  if (rc != SKOG_OK) return rc;
  if (o->force[2] < load)
    return tool_fail(err, SKOG_ERANGE,
                    "more than the tyre carries on this soil with its hub down to %.3g m (%.6g N)", lo,
                    o->force[2]);
  while (hi - lo > 1e-8) {
    double mid = 0.5 * (lo + hi);
    if ((rc = rig_soil_press_at(b, t, mid, o, info, err)) != SKOG_OK) return rc;
    if (o->force[2] >= load) lo = mid; else hi = mid;
  }
  *z = lo;
  return rig_soil_press_at(b, t, lo, o, info, err);
}

/* W(h) for the rigid wheel: Simpson's rule on 2000 panels over the arc. */
static double rigid_load(const rig_soil *b, double r, double w, double h) {
  if (h >= r) return 0;
  const double th0 = acos(h / r), chord = 2 * r * sin(th0), K = b->k_c / fmin(w, chord) + b->k_phi;
  const int N = 2000;
  double sum = 0;
  for (int k = 0; k <= N; k++) {
    double th = -th0 + 2 * th0 * k / N, Z = r - h / cos(th);
    double f = Z > 0 ? K * pow(Z, b->n) * cos(th) : 0;
    sum += f * (k == 0 || k == N ? 1 : (k % 2 ? 4 : 2));
  }
  return w * r * sum * (2 * th0 / N) / 3;
}

double rig_soil_rigid_sinkage(const rig_soil *b, double r, double w, double load) {
  double lo = 0, hi = r; /* sinkage: W(r - z) grows with z */
  if (rigid_load(b, r, w, 0) < load) return NAN; /* sunk to the axle */
  while (hi - lo > 1e-9) {
    double mid = 0.5 * (lo + hi);
    if (rigid_load(b, r, w, r - mid) >= load) hi = mid; else lo = mid;
  }
  return hi;
}

double rig_soil_bekker_z0(const rig_soil *b, double r, double w, double load) {
  const double n = b->n;
  return pow(3 * load / ((3 - n) * (b->k_c + w * b->k_phi) * sqrt(2 * r)), 2 / (2 * n + 1));
}

int rig_soil_roll_run(rig_soil *b, skog_tyre *t, double r0, double load, double speed, double slip,
                      double length, double dt, rig_soil_roll *out, skog_error *err) {
  memset(out, 0, sizeof *out);
  out->slip = slip;
  skog_tyre_output o;
  skog_soil_tyre_info info;
  double z;
  int rc = rig_soil_press_to(b, t, r0, load, &z, &o, &info, err);
  if (rc != SKOG_OK) return rc;
  skog_tyre_reset(t);
  const double g = 9.81, m = load / g, c = 2 * sqrt(1e6 * m);
  double vz = 0, rr = o.rolling_radius > 0.3 * r0 ? o.rolling_radius : r0;
  const long nsteps = (long)ceil(length / (speed * dt));
  long counted = 0;
  for (long k = 0; k < nsteps; k++) {
    const double x = (double)k * speed * dt;
    skog_wheel_state w = wheel(x, z, speed, vz, speed / (rr * (1 - slip)));
    if ((rc = step(b, t, &w, dt, &o, err)) != SKOG_OK) return rc;
    if (o.elements_in_contact > 0 && o.rolling_radius > 0.3 * r0) rr = o.rolling_radius;
    /* semi-implicit Euler: the hub's height under the tyre's force */
    vz += dt * (o.force[2] - load - c * vz) / m;
    z += dt * vz;
    if (2 * k < nsteps) continue;
    skog_soil_tyre_info_get(b->soil, t, &info);
    out->slip_tyre += o.slip_ratio, out->fx += o.force[0], out->fz += o.force[2];
    out->my += o.moment[1], out->sinkage += info.sinkage;
    out->compaction_resistance += info.compaction_resistance;
    out->hub_z += w.centre[2], out->deflection += o.deflection;
    counted++;
  }
  out->steps = nsteps;
  if (counted == 0) return tool_fail(err, SKOG_ERANGE, "the run is too short: no steps to average");
  const double inv = 1.0 / (double)counted;
  out->slip_tyre *= inv, out->fx *= inv, out->fz *= inv, out->my *= inv, out->sinkage *= inv;
  out->compaction_resistance *= inv, out->hub_z *= inv, out->deflection *= inv;
  /* the rut the wheel left in the second half, behind its contact (a
   * radius back from the hub's last position) */
  const double x_end = (double)(nsteps - 1) * speed * dt - r0, x_start = 0.5 * length;
  int nr = 0;
  for (double x = x_start; x <= x_end; x += 0.02, nr++) {
    double p = 0;
    skog_soil_sinkage(b->soil, x, RIG_SOIL_WHEEL_Y, &p, NULL);
    out->rut += p;
  }
  out->rut = nr ? out->rut / nr : NAN;
  return SKOG_OK;
}
