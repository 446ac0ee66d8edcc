/* Private: walking the grid cells that a ray's horizontal projection
 * crosses, one axis at a time (raycast_grid.c and tyre_search_grid.c). */
#ifndef SK_GRID_WALK_H
#define SK_GRID_WALK_H

#include <math.h>
#include <stddef.h>

/* One axis of the walk: grid coordinate xi(t) = xi0 + t * rate over nodes
 * 0 .. n-1, and the next grid line the ray meets. */
typedef struct {
  double xi0, rate;
  long n, next; /* next line index, or -1 when there is none */
} sk_axis;

static inline void axis_init(sk_axis *a, double o, double d, double origin, double h, size_t n) {
  a->xi0 = (o - origin) / h;
  a->rate = d / h;
  a->n = (long)n;
  a->next = -1;
  /* Inside [0, n-1] truncation is floor; ceil is one more unless whole. */
  if (a->rate > 0 && a->xi0 < (double)(n - 1)) {
    a->next = a->xi0 < 0 ? 0 : (long)a->xi0 + 1;
  } else if (a->rate < 0 && a->xi0 > 0) {
    long k = a->xi0 > (double)(n - 1) ? 0 : (long)a->xi0;
    a->next = a->xi0 > (double)(n - 1) ? a->n - 1 : ((double)k < a->xi0 ? k : k - 1);
  }
}

/* The ray parameter at which the next grid line is met (INFINITY: none). */
static inline double axis_line_t(const sk_axis *a) {
  return a->next < 0 ? INFINITY : ((double)a->next - a->xi0) / a->rate;
}

static inline void axis_advance(sk_axis *a) {
  if (a->rate > 0)
    a->next = a->next + 1 < a->n ? a->next + 1 : -1;
  else
    a->next = a->next - 1;
}

/* Steps each axis past every line met at or before ta (both at a cell
 * corner; a line whose time rounded to at or before ta is passed too),
 * *tx and *ty the times of the lines each meets next. */
static inline void axes_pass(sk_axis *ax, sk_axis *ay, double *tx, double *ty, double ta) {
  while (*tx <= ta) {
    axis_advance(ax);
    *tx = axis_line_t(ax);
  }
  while (*ty <= ta) {
    axis_advance(ay);
    *ty = axis_line_t(ay);
  }
}

/* The cell the ray is over at t, its grid coordinate clamped into the
 * grid, as interp.c locates it. */
static inline size_t axis_cell(const sk_axis *a, double t) {
  double xi = a->xi0 + t * a->rate;
  if (!(xi > 0)) return 0;
  if (xi >= (double)(a->n - 2)) return (size_t)(a->n - 2); /* before the cast: xi may be huge */
  return (size_t)xi;
}

/* The local coordinate (0 .. 1 across the cell) of the ray at t, clamped
 * as a sample clamps outside. */
static inline double axis_local(const sk_axis *a, double t, size_t cell) {
  double xi = a->xi0 + t * a->rate;
  if (xi < 0) xi = 0;
  if (xi > (double)(a->n - 1)) xi = (double)(a->n - 1);
  double u = xi - (double)cell;
  return u < 0 ? 0 : u > 1 ? 1 : u;
}

#endif
