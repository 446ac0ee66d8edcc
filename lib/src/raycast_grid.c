/* The first crossing of a ray with a grid terrain, for bilinear and bicubic
 * heights alike (docs/terrain.md, "On a grid").
 *
 * 1. Walk the cells that the ray's xy projection crosses (a 2-D DDA over
 *    the grid lines x0 + k dx, y0 + k dy). Outside the footprint the height
 *    is edge-held, as skog_terrain_sample clamps: there a coordinate is
 *    clamped, which is still a (constant) straight line in the edge cell, so
 *    the walk treats the outside as more of the same intervals.
 * 2. On each interval the ray stays over one cell, and the gap
 *    f = ray z - surface z is a polynomial of degree <= 6 in the ray
 *    parameter. Bounds of the cell's patch (from its corners, then its 16
 *    Bezier control points) reject intervals that the ray passes above.
 * 3. Otherwise f is written in Bernstein form on the interval and
 *    subdivided, left half first: a piece whose coefficients are all
 *    positive holds no crossing; a piece that starts at f <= 0 is the
 *    crossing; a piece whose coefficients fall monotonically from + to - has
 *    exactly one, which a safeguarded Newton iteration on that polynomial
 *    finds to ~1e-12 m. The polynomial is the one interp.c evaluates (to
 *    rounding, ~1e-15 m), so the hit agrees with skog_terrain_sample there
 *    without costing a sample per iteration.
 * 4. A graze: a piece that is within the tolerance (~1e-12 m) of a straight
 *    line, has positive ends and yet a coefficient <= 0 is a ray that comes
 *    within the tolerance of the surface without crossing it by more. It
 *    counts as a hit, at the end nearer the surface. A piece that exhausts
 *    the depth or the budget is answered the same way.
 *
 * Work bound per call: the walk visits at most
 *   min(nx, max_t |dir_x| / dx + 1) + min(ny, max_t |dir_y| / dy + 1) + 1
 * intervals (at most max_t * (1/dx + 1/dy) + 3, and never more than
 * nx + ny + 1 however long the ray); each costs a corner bound, at most one
 * control net and, where the bounds overlap, at most SUBDIV_BUDGET
 * subdivisions of depth at most SUBDIV_MAX_DEPTH; one refinement (at most
 * SK_REFINE_MAX_ITER polynomial evaluations) ends the search. Nothing is
 * precomputed or stored: the terrain stays read-only. */
#include <float.h>
#include <math.h>

#include "grid_walk.h"
#include "patch_bernstein.h"
#include "raycast_ground.h"

#define SUBDIV_MAX_DEPTH 40
#define SUBDIV_BUDGET 256
#define N (SK_SEG_DEGREE + 1)

enum { ROOT_NONE = 0, ROOT_AT = 1, ROOT_BRACKET = 2 };

typedef struct {
  double tol;   /* graze tolerance in z, m */
  int budget;   /* subdivisions left for this interval */
  double a, b;  /* the answer: ROOT_AT a, or ROOT_BRACKET [a, b] ... */
  double piece[N]; /* ... with the polynomial over [a, b] */
} sk_root_search;

static int bracket(const double F[N], double s0, double s1, sk_root_search *rs) {
  rs->a = s0, rs->b = s1;
  for (int k = 0; k < N; k++) rs->piece[k] = F[k];
  return ROOT_BRACKET;
}

/* The first root of the Bernstein polynomial F on [s0, s1], given that
 * there is none before s0. */
static int first_root(const double F[N], double s0, double s1, int depth, sk_root_search *rs) {
  if (F[0] <= 0) {
    rs->a = s0;
    return ROOT_AT;
  }
  double lo = F[0];
  int falling = 1;
  for (int k = 1; k < N; k++) {
    if (F[k] < lo) lo = F[k];
    if (F[k] > F[k - 1]) falling = 0;
  }
  if (lo > 0) return ROOT_NONE;
  /* F[N-1] <= 0 here when falling: one crossing. */
  if (falling) return bracket(F, s0, s1, rs);
  double spread = 0; /* distance of the coefficients from the chord */
  for (int k = 1; k < N - 1; k++) {
    double chord = F[0] + (F[N - 1] - F[0]) * k / (double)(N - 1);
    spread = fmax(spread, fabs(F[k] - chord));
  }
  if (spread <= rs->tol || depth >= SUBDIV_MAX_DEPTH || --rs->budget < 0) {
    if (F[N - 1] <= 0) return bracket(F, s0, s1, rs);
    rs->a = F[0] <= F[N - 1] ? s0 : s1; /* a graze within tolerance */
    return ROOT_AT;
  }
  double left[N], right[N], sm = 0.5 * (s0 + s1);
  sk_bernstein_split(F, left, right);
  int found = first_root(left, s0, sm, depth + 1, rs);
  return found ? found : first_root(right, sm, s1, depth + 1, rs);
}

/* The root of F on [0, 1], given F(0) > 0 >= F(1): Numerical Recipes'
 * rtsafe (Newton while it stays inside the bracket and converges, else
 * bisection) to tol in s. */
static double refine_root(const double F[N], double tol) {
  double lo = 0, hi = 1, df, f = sk_bernstein_eval(F, 0, &df), s = 0;
  double step = 1, prev = 1;
  for (int it = 0; it < SK_REFINE_MAX_ITER; it++) {
    s = sk_rtsafe_next(s, lo, hi, f, df, &step, &prev);
    f = sk_bernstein_eval(F, s, &df);
    if (f > 0)
      lo = s;
    else
      hi = s;
    if (f == 0 || fabs(step) < tol || hi - lo < tol) break;
  }
  return s;
}

/* The least and greatest control point of a net: bounds of the patch. */
static void net_bounds(const double c[4][4], double *lo, double *hi) {
  *lo = *hi = c[0][0];
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++) {
      if (c[a][b] < *lo) *lo = c[a][b];
      if (c[a][b] > *hi) *hi = c[a][b];
    }
}

/* The first crossing while the ray is over one cell, t in [ta, tb]:
 * returns 1 with *t_hit, else 0. */
static int cell_crossing(const skog_terrain *t, const sk_ray *r, const sk_axis *ax,
                         const sk_axis *ay, double ta, double tb, double *t_hit) {
  const sk_grid *g = &t->grid;
  double tm = 0.5 * (ta + tb);
  size_t i = axis_cell(ax, tm), j = axis_cell(ay, tm);
  double za = r->o[2] + ta * r->d[2], zb = r->o[2] + tb * r->d[2];
  /* Most of a ray passes high above the ground: reject on the corners. */
  if (fmin(za, zb) > sk_patch_quick_top(g, i, j, t->interpolation)) return 0;
  double c[4][4], clo, chi;
  sk_patch_control_net(g, i, j, t->interpolation, c);
  net_bounds(c, &clo, &chi);
  if (fmin(za, zb) > chi) return 0;

  double P[N], F[N];
  sk_patch_along_segment(c, axis_local(ax, ta, i), axis_local(ay, ta, j), axis_local(ax, tb, i),
                         axis_local(ay, tb, j), P);
  for (int k = 0; k < N; k++) F[k] = za + (zb - za) * k / (double)(N - 1) - P[k];
  /* Rounding of F is a few ulps of the heights involved. */
  double scale = fmax(fmax(fabs(za), fabs(zb)), fmax(fabs(clo), fabs(chi)));
  sk_root_search rs = {1e-12 + 64 * DBL_EPSILON * scale, SUBDIV_BUDGET, 0, 0, {0}};
  switch (first_root(F, 0, 1, 0, &rs)) {
    case ROOT_AT:
      *t_hit = ta + rs.a * (tb - ta);
      return 1;
    case ROOT_BRACKET: {
      double t0 = ta + rs.a * (tb - ta), t1 = ta + rs.b * (tb - ta);
      double tol = (SK_REFINE_TOL + 4 * DBL_EPSILON * t1) / (t1 - t0);
      *t_hit = t0 + refine_root(rs.piece, tol) * (t1 - t0);
      return 1;
    }
  }
  return 0;
}

int sk_raycast_grid(const skog_terrain *t, const sk_ray *r, double max_t, double *t_hit) {
  const sk_grid *g = &t->grid;
  sk_axis ax, ay;
  axis_init(&ax, r->o[0], r->d[0], g->x0, g->dx, g->nx);
  axis_init(&ay, r->o[1], r->d[1], g->y0, g->dy, g->ny);
  double tx = axis_line_t(&ax), ty = axis_line_t(&ay);
  double ta = 0;
  while (ta < max_t) {
    double tb = fmin(max_t, fmin(tx, ty));
    if (tb > ta && cell_crossing(t, r, &ax, &ay, ta, tb, t_hit)) return 1;
    ta = tb;
    axes_pass(&ax, &ay, &tx, &ty, ta);
  }
  return 0;
}
