/* The ray-ground gap and the safeguarded Newton refinement of a bracketed
 * crossing, shared by the grid and the callback searches. The gap is
 * computed through sk_ground_sample, the same code skog_terrain_sample
 * runs, so that a hit agrees with a sample at the hit point. */
#include <float.h>
#include <math.h>

#include "raycast_ground.h"

int sk_ray_gap(const skog_terrain *t, const sk_ray *r, double s, double *f, double *df) {
  double x = r->o[0] + s * r->d[0], y = r->o[1] + s * r->d[1];
  skog_terrain_point p;
  int rc = sk_ground_sample(t, x, y, &p);
  if (rc < 0 && rc != SKOG_EOUTSIDE) return rc;
  double sx = p.dzdx, sy = p.dzdy;
  if (t->kind == SK_TERRAIN_GRID) {
    /* Outside, the edge-held surface does not change along a clamped axis. */
    const sk_grid *g = &t->grid;
    if (x < g->x0 || x > g->x0 + (double)(g->nx - 1) * g->dx) sx = 0;
    if (y < g->y0 || y > g->y0 + (double)(g->ny - 1) * g->dy) sy = 0;
  }
  *f = r->o[2] + s * r->d[2] - p.z;
  *df = r->d[2] - (sx * r->d[0] + sy * r->d[1]);
  return SKOG_OK;
}

int sk_ray_refine(const skog_terrain *t, const sk_ray *r, double lo, double hi, double *t_hit) {
  double flo, dflo, fhi, dfhi;
  int rc = sk_ray_gap(t, r, lo, &flo, &dflo);
  if (rc == SKOG_OK) rc = sk_ray_gap(t, r, hi, &fhi, &dfhi);
  if (rc != SKOG_OK) return rc;
  if (flo <= 0) {
    *t_hit = lo;
    return 1;
  }
  if (fhi > 0) { /* the bound saw a crossing that rounding hides: take the nearer end */
    *t_hit = fhi <= flo ? hi : lo;
    return 1;
  }
  /* Numerical Recipes' rtsafe, for a gap falling from + at lo to - at hi. */
  double s = fabs(flo) < fabs(fhi) ? lo : hi;
  double f = s == lo ? flo : fhi, df = s == lo ? dflo : dfhi;
  double step = hi - lo, prev = step;
  for (int it = 0; it < SK_REFINE_MAX_ITER; it++) {
    s = sk_rtsafe_next(s, lo, hi, f, df, &step, &prev);
    double tol = SK_REFINE_TOL + 4.0 * DBL_EPSILON * fabs(s);
    rc = sk_ray_gap(t, r, s, &f, &df);
    if (rc != SKOG_OK) return rc;
    if (f > 0)
      lo = s;
    else
      hi = s;
    if (f == 0 || fabs(step) < tol || hi - lo < tol) break;
  }
  *t_hit = s;
  return 1;
}
