/* Private: the pieces of skog_terrain_raycast that find where a ray first
 * meets the ground (grid, plane or callback; obstacles are raycast.c's).
 * Each search returns 1 with *t_hit, 0 for no crossing in [0, max_t], or a
 * negative SKOG_E* code from a callback. */
#ifndef SK_RAYCAST_GROUND_H
#define SK_RAYCAST_GROUND_H

#include <math.h>

#include "terrain_impl.h"

/* origin + t * dir, dir a unit vector, t the Euclidean distance. */
typedef struct {
  double o[3], d[3];
} sk_ray;

/* The gap between the ray and the ground at t: *f = ray z - ground z
 * (positive above the ground) and *df its rate along the ray (a grid's
 * edge-held outside contributes no slope along a clamped axis). Returns
 * SKOG_OK or a negative code. */
int sk_ray_gap(const skog_terrain *t, const sk_ray *r, double s, double *f, double *df);

/* The crossing inside a bracket: gap(lo) > 0 >= gap(hi) expected. A
 * safeguarded Newton iteration (Newton inside the bracket, bisection when
 * Newton leaves it or stalls) to SK_REFINE_TOL; at most SK_REFINE_MAX_ITER
 * gap evaluations. When rounding has spoilt the bracket it returns the end
 * nearer the surface. */
#define SK_REFINE_TOL 2.5e-13 /* m, plus the rounding of t itself */
#define SK_REFINE_MAX_ITER 80
int sk_ray_refine(const skog_terrain *t, const sk_ray *r, double lo, double hi, double *t_hit);

/* One step of that iteration (Numerical Recipes' rtsafe) from s, where the
 * function is f with slope df, in the bracket [lo, hi]: Newton's step, or
 * half the bracket when Newton's would leave it or be more than half the
 * step before last (*prev). Returns the next s; *step is the step taken. */
static inline double sk_rtsafe_next(double s, double lo, double hi, double f, double df,
                                    double *step, double *prev) {
  int newton_leaves = ((s - hi) * df - f) * ((s - lo) * df - f) > 0;
  int newton_stalls = fabs(2.0 * f) > fabs(*prev * df);
  *prev = *step;
  if (newton_leaves || newton_stalls) {
    *step = 0.5 * (hi - lo);
    return lo + *step;
  }
  *step = f / df;
  return s - *step;
}

/* Grid terrain, gap(0) > 0 already checked: the cell walk and Bernstein
 * bounds of raycast_grid.c. */
int sk_raycast_grid(const skog_terrain *t, const sk_ray *r, double max_t, double *t_hit);

/* Callback terrain without ops.raycast, gap(0) = f0 > 0 with rate df0: the
 * fixed-step march of raycast_march.c. */
#define SK_MARCH_STEP 0.005         /* m */
#define SK_MARCH_MAX_STEPS 16384    /* longer rays take proportionally longer steps */
int sk_raycast_march(const skog_terrain *t, const sk_ray *r, double f0, double df0,
                     double max_t, double *t_hit);

#endif
