/* Sampling a terrain: the ground (grid, plane or callback) with the convex
 * obstacles on top; choosing the interpolation; adding obstacles. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "terrain_impl.h"

static const skog_terrain_point zero_point = {0, 0, 0, 0};

static int point_finite(const skog_terrain_point *p) {
  return isfinite(p->z) && isfinite(p->dzdx) && isfinite(p->dzdy) && isfinite(p->mu);
}

/* Clamps s into [lo, hi]; sets *outside when it had to. */
static double clamp_into(double s, double lo, double hi, int *outside) {
  if (s < lo) {
    *outside = 1;
    return lo;
  }
  if (s > hi) {
    *outside = 1;
    return hi;
  }
  return s;
}

int sk_ground_sample(const skog_terrain *t, double x, double y, skog_terrain_point *out) {
  switch (t->kind) {
    case SK_TERRAIN_PLANE:
      out->z = t->plane.z0 + t->plane.dzdx * x + t->plane.dzdy * y;
      out->dzdx = t->plane.dzdx;
      out->dzdy = t->plane.dzdy;
      out->mu = t->plane.mu;
      return isfinite(out->z) ? SKOG_OK : SKOG_EINVAL;
    case SK_TERRAIN_GRID: {
      const sk_grid *g = &t->grid;
      int outside = 0;
      double xc = clamp_into(x, g->x0, g->x0 + (double)(g->nx - 1) * g->dx, &outside);
      double yc = clamp_into(y, g->y0, g->y0 + (double)(g->ny - 1) * g->dy, &outside);
      if (t->interpolation == SKOG_INTERP_BILINEAR)
        sk_grid_sample_bilinear(g, xc, yc, out);
      else
        sk_grid_sample_bicubic(g, xc, yc, out);
      return outside ? SKOG_EOUTSIDE : SKOG_OK;
    }
    case SK_TERRAIN_CALLBACK: {
      int rc = t->callback.ops.sample(t->callback.user, x, y, out);
      if (rc != SKOG_OK && rc != SKOG_EOUTSIDE) return rc < 0 ? rc : SKOG_ECALLBACK;
      if (!point_finite(out)) return SKOG_ECALLBACK;
      return rc;
    }
  }
  return SKOG_EINVAL;
}

int skog_terrain_sample(const skog_terrain *t, double x, double y, skog_terrain_point *out) {
  if (!out) return SKOG_EINVAL;
  *out = zero_point;
  if (!t || !isfinite(x) || !isfinite(y)) return SKOG_EINVAL;
  skog_terrain_point p;
  int rc = sk_ground_sample(t, x, y, &p);
  if (rc != SKOG_OK && rc != SKOG_EOUTSIDE) return rc;
  for (size_t k = 0; k < t->obstacle_count; k++) {
    const sk_obstacle *ob = &t->obstacles[k];
    if (x < ob->lo[0] || x > ob->hi[0] || y < ob->lo[1] || y > ob->hi[1]) continue;
    double z, grad[2];
    if (sk_obstacle_top(ob, x, y, &z, grad) && z > p.z) {
      p.z = z;
      p.dzdx = grad[0];
      p.dzdy = grad[1];
      if (ob->desc.mu > 0) p.mu = ob->desc.mu;
    }
  }
  *out = p;
  return rc;
}

int skog_terrain_set_interpolation(skog_terrain *t, int mode) {
  if (!t || (mode != SKOG_INTERP_BICUBIC && mode != SKOG_INTERP_BILINEAR)) return SKOG_EINVAL;
  t->interpolation = mode;
  return SKOG_OK;
}

int skog_terrain_add_obstacle(skog_terrain *t, const skog_obstacle *desc, skog_error *err) {
  sk_clear_error(err);
  if (!t || !desc) return sk_fail(err, SKOG_EINVAL, "terrain or obstacle is NULL");
  sk_obstacle ob;
  int rc = sk_obstacle_prepare(desc, &ob, err);
  if (rc != SKOG_OK) return rc;
  if (t->obstacle_count == t->obstacle_capacity) {
    size_t cap = t->obstacle_capacity ? 2 * t->obstacle_capacity : 8;
    sk_obstacle *grown = realloc(t->obstacles, cap * sizeof *grown);
    if (!grown) return sk_fail(err, SKOG_ENOMEM, "out of memory for obstacles");
    t->obstacles = grown;
    t->obstacle_capacity = cap;
  }
  t->obstacles[t->obstacle_count++] = ob;
  return SKOG_OK;
}

size_t skog_terrain_obstacle_count(const skog_terrain *t) { return t ? t->obstacle_count : 0; }
