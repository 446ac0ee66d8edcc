/* Convex obstacles on a terrain: validating and placing one (rotation,
 * bounding box), and the world-frame queries the terrain makes of it: the
 * top surface over a point (for sampling) and the first crossing of a ray.
 * Both move the query into the body frame and ask obstacle_shapes.c, so
 * that a rotated shape costs one matrix product more than an upright one. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "error_report.h"
#include "obstacle.h"
#include "obstacle_shapes.h"

static const char *kind_name(int kind) {
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID: return "ellipsoid";
    case SKOG_OBSTACLE_PARABOLOID: return "paraboloid";
    case SKOG_OBSTACLE_CYLINDER: return "cylinder";
    case SKOG_OBSTACLE_CAPSULE: return "capsule";
    case SKOG_OBSTACLE_BOX: return "box";
  }
  return NULL;
}

/* Body to world, row-major, from a unit quaternion (w, x, y, z). */
static void quat_to_matrix(const double q[4], double m[9]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  m[0] = 1 - 2 * (y * y + z * z), m[1] = 2 * (x * y - w * z), m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z), m[4] = 1 - 2 * (x * x + z * z), m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y), m[7] = 2 * (y * z + w * x), m[8] = 1 - 2 * (x * x + y * y);
}

/* v_body = R^T v_world and back. */
static void to_body(const double m[9], const double v[3], double out[3]) {
  for (int j = 0; j < 3; j++) out[j] = m[j] * v[0] + m[3 + j] * v[1] + m[6 + j] * v[2];
}
static void to_world(const double m[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
}

/* Normalises q in place (scaled first, so that tiny or huge components
 * neither underflow nor overflow); all zero becomes the identity. */
static void normalise_quat(double q[4]) {
  double big = fmax(fmax(fabs(q[0]), fabs(q[1])), fmax(fabs(q[2]), fabs(q[3])));
  if (big == 0) {
    q[0] = 1, q[1] = q[2] = q[3] = 0;
    return;
  }
  double s = 0;
  for (int i = 0; i < 4; i++) {
    q[i] /= big;
    s += q[i] * q[i];
  }
  s = sqrt(s);
  for (int i = 0; i < 4; i++) q[i] /= s;
}

static int check_size(const skog_obstacle *d, const char *name, int i, skog_error *err) {
  double v = d->size[i];
  if (!isfinite(v) || !(v > 0))
    return sk_fail(err, SKOG_EINVAL, "%s obstacle: size[%d] = %g must be finite and > 0", name, i,
                   v);
  if (v < SK_OBSTACLE_MIN_SIZE || v > SK_OBSTACLE_MAX_SIZE)
    return sk_fail(err, SKOG_ERANGE, "%s obstacle: size[%d] = %g m is outside [%g, %g] m", name,
                   i, v, SK_OBSTACLE_MIN_SIZE, SK_OBSTACLE_MAX_SIZE);
  return SKOG_OK;
}

int sk_obstacle_prepare(const skog_obstacle *desc, sk_obstacle *out, skog_error *err) {
  if (!desc || !out) return sk_fail(err, SKOG_EINVAL, "obstacle description is NULL");
  size_t need = offsetof(skog_obstacle, mu) + sizeof(double);
  if (desc->struct_size < need)
    return sk_fail(err, SKOG_EINVAL, "obstacle struct_size %zu is too small (at least %zu)",
                   desc->struct_size, need);
  skog_obstacle d = SKOG_OBSTACLE_INIT;
  memcpy(&d, desc, desc->struct_size < sizeof d ? desc->struct_size : sizeof d);
  d.struct_size = sizeof d;

  const char *name = kind_name(d.kind);
  if (!name)
    return sk_fail(err, SKOG_EINVAL,
                   "obstacle kind %d is unknown (ELLIPSOID 1, PARABOLOID 2, CYLINDER 3, "
                   "CAPSULE 4, BOX 5)",
                   d.kind);
  for (int i = 0; i < 3; i++)
    if (!isfinite(d.centre[i]))
      return sk_fail(err, SKOG_EINVAL, "%s obstacle: centre[%d] = %g is not finite", name, i,
                     d.centre[i]);
  int round = d.kind != SKOG_OBSTACLE_ELLIPSOID && d.kind != SKOG_OBSTACLE_BOX;
  for (int i = 0; i < 3; i++) {
    if (round && i == 1) continue; /* size[1] is ignored: the radius is size[0] */
    int rc = check_size(&d, name, i, err);
    if (rc != SKOG_OK) return rc;
  }
  if (round) d.size[1] = d.size[0];
  for (int i = 0; i < 4; i++)
    if (!isfinite(d.rotation[i]))
      return sk_fail(err, SKOG_EINVAL, "%s obstacle: rotation[%d] = %g is not finite", name, i,
                     d.rotation[i]);
  if (!isfinite(d.mu))
    return sk_fail(err, SKOG_EINVAL, "%s obstacle: mu = %g is not finite", name, d.mu);
  normalise_quat(d.rotation);

  memset(out, 0, sizeof *out);
  out->desc = d;
  quat_to_matrix(d.rotation, out->rot);

  /* The box is exact: along world axis i the solid reaches as far as its
   * support point along that axis. A few ulps of padding keep a point on
   * the boundary inside after rounding. */
  for (int i = 0; i < 3; i++) {
    double e[3] = {0, 0, 0}, p[3];
    e[i] = 1.0;
    sk_obstacle_support(out, e, p);
    double hi = p[i];
    e[i] = -1.0;
    sk_obstacle_support(out, e, p);
    double lo = p[i];
    double pad = 4.0 * DBL_EPSILON * (fabs(d.centre[i]) + (hi - lo));
    out->lo[i] = lo - pad;
    out->hi[i] = hi + pad;
  }
  return SKOG_OK;
}

void sk_obstacle_support(const sk_obstacle *ob, const double dir[3], double p[3]) {
  double db[3], pb[3], pw[3];
  to_body(ob->rot, dir, db);
  sk_shape_support(ob->desc.kind, ob->desc.size, db, pb);
  to_world(ob->rot, pb, pw);
  for (int i = 0; i < 3; i++) p[i] = ob->desc.centre[i] + pw[i];
}

void sk_obstacle_interior(const sk_obstacle *ob, double p[3]) {
  double pb[3], pw[3];
  sk_shape_interior(ob->desc.kind, ob->desc.size, pb);
  to_world(ob->rot, pb, pw);
  for (int i = 0; i < 3; i++) p[i] = ob->desc.centre[i] + pw[i];
}

int sk_obstacle_top(const sk_obstacle *ob, double x, double y, double *z, double grad[2]) {
  /* The vertical line through (x, y) at the centre's height, upwards: the
   * top is where it leaves the solid. */
  double rel[3] = {x - ob->desc.centre[0], y - ob->desc.centre[1], 0.0};
  double up[3] = {0, 0, 1}, o[3], d[3];
  to_body(ob->rot, rel, o);
  to_body(ob->rot, up, d);
  sk_span s;
  if (!sk_shape_span(ob->desc.kind, ob->desc.size, o, d, &s)) return 0;
  double n[3];
  to_world(ob->rot, s.n1, n);
  /* On the way out n_z >= 0; a line that only grazes a curved side has
   * n_z = 0, and the slope is held at SK_OBSTACLE_MAX_SLOPE there. */
  double horiz = hypot(n[0], n[1]);
  double nz = fmax(n[2], horiz / SK_OBSTACLE_MAX_SLOPE);
  double top = ob->desc.centre[2] + s.t1;
  double gx = nz > 0 ? -n[0] / nz : 0.0, gy = nz > 0 ? -n[1] / nz : 0.0;
  if (!isfinite(top) || !isfinite(gx) || !isfinite(gy)) return 0;
  *z = top;
  grad[0] = gx;
  grad[1] = gy;
  return 1;
}

int sk_obstacle_raycast(const sk_obstacle *ob, const double origin[3], const double dir[3],
                        double max_dist, double *t, double normal[3]) {
  if (!(max_dist >= 0)) return 0;
  double rel[3], o[3], d[3];
  for (int i = 0; i < 3; i++) rel[i] = origin[i] - ob->desc.centre[i];
  to_body(ob->rot, rel, o);
  to_body(ob->rot, dir, d);
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) return 0;
  sk_span s;
  if (!sk_shape_span(ob->desc.kind, ob->desc.size, o, d, &s)) return 0;
  if (s.t1 < 0 || s.t0 > max_dist) return 0;
  double tt, nb[3];
  if (s.t0 >= 0) {
    tt = s.t0;
    memcpy(nb, s.n0, sizeof nb);
  } else {
    tt = 0; /* the origin is inside */
    if (!sk_shape_inside_normal(ob->desc.kind, ob->desc.size, o, nb))
      for (int i = 0; i < 3; i++) nb[i] = -d[i];
  }
  double n[3];
  to_world(ob->rot, nb, n);
  double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !isfinite(len) || !isfinite(tt)) return 0;
  *t = tt;
  for (int i = 0; i < 3; i++) normal[i] = n[i] / len;
  return 1;
}
