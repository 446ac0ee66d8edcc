/* skog_terrain_raycast: the first crossing of a ray with the ground and
 * with every convex obstacle, the nearest of them.
 *
 *   plane     closed form;
 *   grid      cell walk with Bernstein bounds (raycast_grid.c);
 *   callback  the embedder's ops.raycast, else a march on ops.sample
 *             (raycast_march.c);
 *   vertical  rays (no xy component) on any ground without ops.raycast meet
 *             it where they pass one sample: closed form too;
 *   obstacles sk_obstacle_raycast for each obstacle whose bounding box the
 *             segment touches, nearest first; the ground is then searched
 *             only up to the nearest obstacle hit.
 *
 * A ray that starts on or below the ground hits it at distance 0; obstacles
 * are solids, hit where the ray enters them (at 0 when it starts inside).
 * A ground hit reports the ground sample there; an obstacle hit reports
 * z = the hit point's height, the slopes of the plane normal to the hit
 * normal and the obstacle's friction (the ground's beneath when mu <= 0).
 * No state is kept between calls: a terrain is safe to share. */
#include <math.h>

#include "raycast_ground.h"

/* The steepest slope reported at an obstacle hit: where the hit normal is
 * horizontal or faces down the tangent plane is vertical or overhangs, and
 * the tyre needs a finite gradient. The same cap as sk_obstacle_top's, so
 * that a raycast and a sample agree on a steep side. */
#ifdef SK_OBSTACLE_MAX_SLOPE
#define SK_MAX_SLOPE SK_OBSTACLE_MAX_SLOPE
#else
#define SK_MAX_SLOPE 1e6
#endif

static const skog_terrain_point zero_point = {0, 0, 0, 0};

/* Does the segment origin + t dir, 0 <= t <= len, meet the box [lo, hi]
 * (grown by a hair, for rounding in the box)? Slab test. */
static int segment_meets_box(const sk_ray *r, double len, const double lo[3],
                             const double hi[3]) {
  double t0 = 0, t1 = len;
  for (int k = 0; k < 3; k++) {
    double margin = 1e-9 * (1 + fabs(lo[k]) + fabs(hi[k]));
    double a = lo[k] - margin, b = hi[k] + margin;
    if (r->d[k] == 0) {
      if (r->o[k] < a || r->o[k] > b) return 0;
      continue;
    }
    double ta = (a - r->o[k]) / r->d[k], tb = (b - r->o[k]) / r->d[k];
    if (ta > tb) {
      double s = ta;
      ta = tb, tb = s;
    }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return 0;
  }
  return 1;
}

/* The nearest obstacle hit within max_t: its index, or -1. */
static long nearest_obstacle(const skog_terrain *t, const sk_ray *r, double max_t,
                             double *t_hit, double normal[3]) {
  long best = -1;
  double reach = max_t;
  for (size_t k = 0; k < t->obstacle_count; k++) {
    const sk_obstacle *ob = &t->obstacles[k];
    if (!segment_meets_box(r, reach, ob->lo, ob->hi)) continue;
    double th, n[3];
    if (!sk_obstacle_raycast(ob, r->o, r->d, reach, &th, n)) continue;
    if (!(isfinite(th) && th >= 0 && th <= reach && sk_finite3(n))) continue;
    if (best < 0 || th < reach) {
      best = (long)k;
      reach = th;
      normal[0] = n[0], normal[1] = n[1], normal[2] = n[2];
    }
  }
  *t_hit = reach;
  return best;
}

static int plane_crossing(const skog_terrain *t, const sk_ray *r, double f0, double max_t,
                          double *t_hit) {
  /* f(t) = f0 + t (dz - a dx - b dy): linear. */
  double rate = r->d[2] - t->plane.dzdx * r->d[0] - t->plane.dzdy * r->d[1];
  if (!(rate < 0)) return 0;
  double th = f0 / -rate;
  if (!(th <= max_t)) return 0;
  *t_hit = th;
  return 1;
}

/* The first ground crossing in [0, max_t]: 1 with *t_hit, 0, or a negative
 * code from a callback. */
static int ground_crossing(const skog_terrain *t, const sk_ray *r, double max_t,
                           double *t_hit, skog_terrain_point *hit) {
  if (t->kind == SK_TERRAIN_CALLBACK && t->callback.ops.raycast) {
    double th = 0;
    skog_terrain_point p = zero_point;
    int rc = t->callback.ops.raycast(t->callback.user, r->o, r->d, max_t, &th, &p);
    if (rc == SKOG_NOHIT) return 0;
    if (rc < 0) return rc;
    if (rc != SKOG_OK || !(isfinite(th) && th >= 0 && th <= max_t) ||
        !(isfinite(p.z) && isfinite(p.dzdx) && isfinite(p.dzdy) && isfinite(p.mu)))
      return SKOG_ECALLBACK;
    *t_hit = th;
    *hit = p;
    return 1;
  }
  double f0, df0;
  int rc = sk_ray_gap(t, r, 0, &f0, &df0);
  if (rc != SKOG_OK) return rc;
  if (f0 <= 0) {
    *t_hit = 0;
    rc = 1;
  } else if (max_t <= 0) {
    return 0;
  } else if (t->kind == SK_TERRAIN_PLANE) {
    rc = plane_crossing(t, r, f0, max_t, t_hit);
  } else if (r->d[0] == 0 && r->d[1] == 0) {
    /* Straight up never meets a height field from above; straight down
     * meets it f0 below (d[2] = -1). */
    if (r->d[2] > 0 || f0 > max_t) return 0;
    *t_hit = f0;
    rc = 1;
  } else if (t->kind == SK_TERRAIN_GRID) {
    rc = sk_raycast_grid(t, r, max_t, t_hit);
  } else {
    rc = sk_raycast_march(t, r, f0, df0, max_t, t_hit);
  }
  if (rc != 1) return rc;
  int src = sk_ground_sample(t, r->o[0] + *t_hit * r->d[0], r->o[1] + *t_hit * r->d[1], hit);
  if (src < 0 && src != SKOG_EOUTSIDE) return src;
  return 1;
}

/* The terrain point reported for an obstacle hit (see the file comment). */
static int obstacle_point(const skog_terrain *t, const sk_obstacle *ob, const sk_ray *r,
                          double th, const double n[3], skog_terrain_point *out) {
  double x = r->o[0] + th * r->d[0], y = r->o[1] + th * r->d[1];
  double horizontal = hypot(n[0], n[1]);
  double nz = fmax(n[2], horizontal / SK_MAX_SLOPE);
  out->z = r->o[2] + th * r->d[2];
  out->dzdx = nz > 0 ? -n[0] / nz : 0; /* a normal straight down: a flat underside */
  out->dzdy = nz > 0 ? -n[1] / nz : 0;
  if (ob->desc.mu > 0) {
    out->mu = ob->desc.mu;
    return SKOG_OK;
  }
  skog_terrain_point ground;
  int rc = sk_ground_sample(t, x, y, &ground);
  if (rc < 0 && rc != SKOG_EOUTSIDE) return rc;
  out->mu = ground.mu;
  return SKOG_OK;
}

/* dir scaled to unit length without overflow; 0 if it cannot be. */
static int unit_vector(const double v[3], double u[3]) {
  double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
  if (!(m > 0) || !isfinite(m)) return 0;
  double a = v[0] / m, b = v[1] / m, c = v[2] / m, len = sqrt(a * a + b * b + c * c);
  u[0] = a / len, u[1] = b / len, u[2] = c / len;
  return 1;
}

int skog_terrain_raycast(const skog_terrain *t, const double origin[3], const double dir[3],
                         double max_dist, double *dist, skog_terrain_point *hit) {
  if (dist) *dist = 0;
  if (hit) *hit = zero_point;
  if (!t || !origin || !dir || !dist) return SKOG_EINVAL;
  sk_ray r;
  if (!sk_finite3(origin) || !sk_finite3(dir) || !unit_vector(dir, r.d)) return SKOG_EINVAL;
  if (!(isfinite(max_dist) && max_dist >= 0)) return SKOG_EINVAL;
  r.o[0] = origin[0], r.o[1] = origin[1], r.o[2] = origin[2];
  for (int k = 0; k < 3; k++) /* the far end must be a number too */
    if (!isfinite(r.o[k] + max_dist * r.d[k])) return SKOG_EINVAL;

  double normal[3] = {0, 0, 1}, t_ob, t_ground;
  long ob = nearest_obstacle(t, &r, max_dist, &t_ob, normal);
  skog_terrain_point p = zero_point;
  int rc = ground_crossing(t, &r, ob >= 0 ? t_ob : max_dist, &t_ground, &p);
  if (rc < 0) return rc;
  if (rc == 0 && ob >= 0) {
    rc = obstacle_point(t, &t->obstacles[ob], &r, t_ob, normal, &p);
    if (rc != SKOG_OK) return rc;
    t_ground = t_ob;
  } else if (rc == 0) {
    *dist = max_dist;
    return SKOG_NOHIT;
  }
  *dist = t_ground;
  if (hit) *hit = p;
  return SKOG_OK;
}
