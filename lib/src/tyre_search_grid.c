/* What the tyre needs of the ground, fast: an upper bound of its height
 * over a disc's footprint (to cull elements that cannot touch), and the
 * first crossing of an element's ray with a grid's ground.
 *
 * The bound over a grid cell: a cell's height patch is a bicubic Bezier
 * patch whose control points at corner n are z_n + (+-dx z_x)/3 +
 * (+-dy z_y)/3 + (+-dx dy z_xy)/9 (patch_bernstein.c), so by the convex hull
 * property the patch never exceeds the largest over its corners of
 *   z + (dx |z_x| + dy |z_y|)/3 + dx dy |z_xy|/9,
 * and a bilinear patch never exceeds its largest corner. Outside the grid
 * the height is edge-held, so the edge cells bound it too. The maxima of
 * those node values over blocks of SK_GRID_BLOCK nodes of a row are built
 * at grid creation (grid.c), so a bound over a row costs a load a block. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "grid_walk.h"
#include "patch_bernstein.h"
#include "raycast_ground.h"
#include "terrain_impl.h"
#include "tyre_internal.h"

/* The bound of nodes k0..k1 (consecutive in memory, one grid row), node
 * by node: two accumulators, no calls. */
static double node_run_bound(const sk_grid *g, int bicubic, size_t k0, size_t k1) {
  double m0 = -INFINITY, m1 = -INFINITY;
  size_t k = k0;
  if (!bicubic) {
    const double *z = g->z;
    for (; k + 1 <= k1; k += 2) {
      m0 = z[k] > m0 ? z[k] : m0;
      m1 = z[k + 1] > m1 ? z[k + 1] : m1;
    }
    if (k == k1) m0 = z[k] > m0 ? z[k] : m0;
    return m0 > m1 ? m0 : m1;
  }
  for (; k + 1 <= k1; k += 2) {
    double v0 = sk_grid_node_top_cubic(g, k), v1 = sk_grid_node_top_cubic(g, k + 1);
    m0 = v0 > m0 ? v0 : m0;
    m1 = v1 > m1 ? v1 : m1;
  }
  if (k == k1) {
    double v0 = sk_grid_node_top_cubic(g, k);
    m0 = v0 > m0 ? v0 : m0;
  }
  return m0 > m1 ? m0 : m1;
}

/* The bound of nodes i0..i1 of node row j: the row-block maxima of
 * sk_grid_derive for the blocks wholly inside, node by node at the two
 * ends. The same maximum over the same nodes as a plain scan, to the bit. */
static double run_bound(const sk_grid *g, int bicubic, size_t j, size_t i0, size_t i1) {
  const size_t B = SK_GRID_BLOCK, base = j * g->nx;
  size_t b0 = (i0 + B - 1) / B;           /* first block starting at or after i0 */
  size_t b1 = (i1 + 1) / B;               /* blocks b0 .. b1-1 end at or before i1 */
  if (i1 == g->nx - 1) b1 = g->nbx;       /* the row's last block may be short */
  if (b1 <= b0) return node_run_bound(g, bicubic, base + i0, base + i1);
  const double *bt = (bicubic ? g->block_top_cubic : g->block_top_linear) + j * g->nbx;
  double m0 = -INFINITY, m1 = -INFINITY;
  size_t b = b0;
  for (; b + 1 < b1; b += 2) {
    m0 = bt[b] > m0 ? bt[b] : m0;
    m1 = bt[b + 1] > m1 ? bt[b + 1] : m1;
  }
  if (b < b1) m0 = bt[b] > m0 ? bt[b] : m0;
  if (i0 < b0 * B) {
    double v = node_run_bound(g, bicubic, base + i0, base + b0 * B - 1);
    m0 = v > m0 ? v : m0;
  }
  if (b1 * B <= i1) {
    double v = node_run_bound(g, bicubic, base + b1 * B, base + i1);
    m1 = v > m1 ? v : m1;
  }
  return m0 > m1 ? m0 : m1;
}

/* floor(xi) clamped to [0, n-1]. */
static long clamp_floor(double xi, long n) {
  if (!(xi > 0)) return 0;
  if (xi >= (double)(n - 1)) return n - 1;
  return (long)xi; /* xi > 0: truncation is floor */
}

/* The bound over the cells that the rectangle touches. The rectangle is a
 * centre line P(s) = p + s h, |s| <= hs, widened by hl along g. In grid
 * units, row by row of nodes (rows run along x in memory): node row j is a
 * corner of the cells between rows j-1 and j+1, so it is needed where the
 * strip reaches into Y in [j-1, j+1]; the centre line is there for s in an
 * interval, over which X spans a range, widened by the strip's half width;
 * the nodes of that range are contiguous. Beyond the grid the height is
 * edge-held, so the first and last rows also stand for everything beyond
 * them, and clamping X does the same for the columns. */
static double grid_bound(const sk_grid *g, int bicubic, const double p[2], const double h[2],
                         const double gv[2], double hs, double hl) {
  const long nx = (long)g->nx, ny = (long)g->ny;
  const double px = (p[0] - g->x0) / g->dx, py = (p[1] - g->y0) / g->dy;
  const double hx = h[0] / g->dx, hy = h[1] / g->dy;
  const double wx = hl * fabs(gv[0]) / g->dx, wy = hl * fabs(gv[1]) / g->dy;
  const double reach_y = hs * fabs(hy) + wy;
  long j0 = clamp_floor(py - reach_y - 1, ny), j1 = clamp_floor(py + reach_y + 1, ny) + 1;
  if (j1 > ny - 1) j1 = ny - 1;
  double best = -INFINITY;
  for (long j = j0; j <= j1; j++) {
    double lo = (double)j - 1 - wy, hi = (double)j + 1 + wy;
    if (j == 0) lo = -INFINITY;
    if (j == ny - 1) hi = INFINITY;
    double s_lo = -hs, s_hi = hs;
    if (hy != 0) {
      double a = (lo - py) / hy, b = (hi - py) / hy;
      if (a > b) {
        double tmp = a;
        a = b, b = tmp;
      }
      if (a > s_lo) s_lo = a;
      if (b < s_hi) s_hi = b;
    } else if (py < lo || py > hi) {
      continue;
    }
    if (s_lo > s_hi) continue;
    double xa = px + s_lo * hx, xb = px + s_hi * hx;
    if (xa > xb) {
      double tmp = xa;
      xa = xb, xb = tmp;
    }
    long i0 = clamp_floor(xa - wx, nx), i1 = clamp_floor(xb + wx, nx) + 1;
    if (i1 > nx - 1) i1 = nx - 1;
    double v = run_bound(g, bicubic, (size_t)j, (size_t)i0, (size_t)i1);
    best = v > best ? v : best;
  }
  return best;
}

double sk_height_bound(const skog_terrain *terrain, const double centre[2], const double h[2],
                       const double gv[2], double hs, double hl) {
  double ex = hs * fabs(h[0]) + hl * fabs(gv[0]), ey = hs * fabs(h[1]) + hl * fabs(gv[1]);
  double best;
  switch (terrain->kind) {
    case SK_TERRAIN_GRID:
      best = grid_bound(&terrain->grid, terrain->interpolation == SKOG_INTERP_BICUBIC, centre, h,
                        gv, hs, hl);
      break;
    case SK_TERRAIN_PLANE: {
      /* A plane's largest height over the box is at a corner of it. */
      best = terrain->plane.z0 + terrain->plane.dzdx * centre[0] +
             terrain->plane.dzdy * centre[1] + fabs(terrain->plane.dzdx) * ex +
             fabs(terrain->plane.dzdy) * ey;
      break;
    }
    default:
      return INFINITY;
  }
  for (size_t k = 0; k < terrain->obstacle_count; k++) {
    const sk_obstacle *ob = &terrain->obstacles[k];
    if (ob->hi[0] >= centre[0] - ex && ob->lo[0] <= centre[0] + ex &&
        ob->hi[1] >= centre[1] - ey && ob->lo[1] <= centre[1] + ey && ob->hi[2] > best)
      best = ob->hi[2];
  }
  /* A hair above, so that rounding in the callers' comparisons stays on
   * the safe side. */
  return best + 1e-9 * (1.0 + fabs(best));
}

/* --- the first crossing on a grid ------------------------------------------
 *
 * The same surface and the same walk as raycast_grid.c (cells along the
 * ray's xy projection; edge-held outside; on each interval the gap
 * ray z - surface z is a degree-6 Bernstein polynomial), with two savings
 * that matter when hundreds of short rays are cast per step: a cell is
 * first rejected on its four corners' bound, and the crossing is refined by
 * Newton's method on that polynomial itself rather than by sampling the
 * grid at every iteration. One sample at the end reports the ground there. */

#define NB (SK_SEG_DEGREE + 1)

/* The patch evaluations run several times per element ray: inlined, the
 * basis arrays live in registers (2-3x fewer instructions than a call). */
#if defined(__GNUC__) || defined(__clang__)
#define SK_HOT static inline __attribute__((always_inline))
#else
#define SK_HOT static inline
#endif
#define SUBDIV_MAX_DEPTH 40
#define SUBDIV_BUDGET 256

enum { ROOT_NONE = 0, ROOT_AT = 1, ROOT_BRACKET = 2 };

typedef struct {
  double tol;  /* graze tolerance in z, m */
  int budget;  /* subdivisions left */
  double a, b; /* ROOT_AT a, or ROOT_BRACKET [a, b] */
} sk_root_search;

/* The first root of F on [s0, s1], none before s0: the rule of
 * raycast_grid.c, so that both searches call the same rays grazes. */
static int first_root(const double F[NB], double s0, double s1, int depth, sk_root_search *rs) {
  if (F[0] <= 0) {
    rs->a = s0;
    return ROOT_AT;
  }
  double lo = F[0];
  int falling = 1;
  for (int k = 1; k < NB; k++) {
    if (F[k] < lo) lo = F[k];
    if (F[k] > F[k - 1]) falling = 0;
  }
  if (lo > 0) return ROOT_NONE;
  if (falling) {
    rs->a = s0, rs->b = s1;
    return ROOT_BRACKET;
  }
  double spread = 0;
  for (int k = 1; k < NB - 1; k++) {
    double chord = F[0] + (F[NB - 1] - F[0]) * k / (double)(NB - 1);
    spread = fmax(spread, fabs(F[k] - chord));
  }
  if (spread <= rs->tol || depth >= SUBDIV_MAX_DEPTH || --rs->budget < 0) {
    if (F[NB - 1] <= 0) {
      rs->a = s0, rs->b = s1;
      return ROOT_BRACKET;
    }
    rs->a = F[0] <= F[NB - 1] ? s0 : s1;
    return ROOT_AT;
  }
  double left[NB], right[NB], sm = 0.5 * (s0 + s1);
  sk_bernstein_split(F, left, right);
  int found = first_root(left, s0, sm, depth + 1, rs);
  return found ? found : first_root(right, sm, s1, depth + 1, rs);
}

/* The crossing of F (falling from + at a to <= 0 at b, parameters in
 * [0, 1]) to within tol: safeguarded Newton, bisection when Newton leaves
 * the bracket. F is turned into its power form once, so that each
 * iteration is a Horner evaluation (degree 6 on [0, 1] is well
 * conditioned: the rounding stays near 1e-15 of the coefficients). */
static double refine_root(const double F[NB], double a, double b, double tol) {
  /* p(t) = sum_j c_j t^j, c_j = C(6,j) sum_{k<=j} (-1)^(j-k) C(j,k) F_k. */
  static const double C6[NB] = {1, 6, 15, 20, 15, 6, 1};
  static const double Cjk[NB][NB] = {{1},
                                     {1, 1},
                                     {1, 2, 1},
                                     {1, 3, 3, 1},
                                     {1, 4, 6, 4, 1},
                                     {1, 5, 10, 10, 5, 1},
                                     {1, 6, 15, 20, 15, 6, 1}};
  double c[NB];
  for (int j = 0; j < NB; j++) {
    double acc = 0;
    for (int k = 0; k <= j; k++) acc += ((j - k) & 1 ? -1.0 : 1.0) * Cjk[j][k] * F[k];
    c[j] = C6[j] * acc;
  }
#define HORNER(t, f, df)                                  \
  do {                                                    \
    f = c[NB - 1], df = 0;                                \
    for (int k_ = NB - 2; k_ >= 0; k_--) {                \
      df = df * (t) + f;                                  \
      f = f * (t) + c[k_];                                \
    }                                                     \
  } while (0)
  double fa, fb, df;
  HORNER(a, fa, df);
  HORNER(b, fb, df);
  if (!(fa > 0)) return a;
  if (fb > 0) return fb <= fa ? b : a; /* rounding spoilt the bracket: the nearer end */
  double t = a + (b - a) * fa / (fa - fb); /* regula falsi to start */
  for (int it = 0; it < 100; it++) {
    double f;
    HORNER(t, f, df);
    if (f > 0)
      a = t;
    else
      b = t;
    if (f == 0 || b - a <= tol) break;
    double next = df < 0 ? t - f / df : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    double step = next - t;
    t = next;
    if (fabs(step) <= 0.25 * tol) break;
  }
#undef HORNER
  return t;
}

/* Two doubles side by side (the vector extension of GCC and Clang): the
 * patch sums below run two lanes at a time. Each lane does the operations
 * of the plain scalar form in the same order, so every result is the same
 * to the bit, with about half the instructions. */
typedef double sk_d2 __attribute__((vector_size(16)));
typedef long long sk_m2 __attribute__((vector_size(16)));

static inline sk_d2 d2_load(const double *p) {
  sk_d2 v;
  memcpy(&v, p, sizeof v); /* unaligned */
  return v;
}

/* Lane by lane, x < m ? x : m, and x > m ? x : m (of finite values):
 * MINPD and MAXPD where there is SSE2. Taken in any order, a least or
 * largest value is the same but for a zero's sign, which none of the
 * comparisons they feed can see. */
static inline sk_d2 d2_min(sk_d2 x, sk_d2 m) {
#ifdef __SSE2__
  return (sk_d2)_mm_min_pd((__m128d)x, (__m128d)m);
#else
  sk_m2 lt = x < m;
  return (sk_d2)(((sk_m2)x & lt) | ((sk_m2)m & ~lt));
#endif
}

static inline sk_d2 d2_max(sk_d2 x, sk_d2 m) {
#ifdef __SSE2__
  return (sk_d2)_mm_max_pd((__m128d)x, (__m128d)m);
#else
  sk_m2 gt = x > m;
  return (sk_d2)(((sk_m2)x & gt) | ((sk_m2)m & ~gt));
#endif
}

/* The cubic Bernstein basis at the two parameters of t's lanes, B_k =
 * (B_k(t0), B_k(t1)), written out (no arrays: they stay in registers). */
#define SK_CUBIC_BASIS(t, m, B0, B1, B2, B3)                                  \
  const sk_d2 m = 1.0 - (t);                                                \
  const sk_d2 B0 = m * m * m, B1 = 3.0 * (t) * m * m, B2 = 3.0 * (t) * (t) * m, \
              B3 = (t) * (t) * (t)

/* sum_b c[a][b] W_b, left to right, each lane its own sum. */
#define SK_NET_ROW(c, a, W0, W1, W2, W3) \
  ((c)[a][0] * (W0) + (c)[a][1] * (W1) + (c)[a][2] * (W2) + (c)[a][3] * (W3))

/* The patch of control net c at the two points (u0, v0), (u1, v1), its
 * height only: z = sum_a Bu_a (sum_b c[a][b] Bv_b), each point a lane;
 * what net_eval gives as its value, to the bit (the same sums in the same
 * order). */
SK_HOT void net_heights(const double c[4][4], double u0, double v0, double u1, double v1,
                        double *z0, double *z1) {
  const sk_d2 u = {u0, u1}, v = {v0, v1};
  SK_CUBIC_BASIS(u, mu, Bu0, Bu1, Bu2, Bu3);
  SK_CUBIC_BASIS(v, mv, Bv0, Bv1, Bv2, Bv3);
  const sk_d2 zero = {0, 0};
  const sk_d2 z = zero + Bu0 * SK_NET_ROW(c, 0, Bv0, Bv1, Bv2, Bv3) +
                  Bu1 * SK_NET_ROW(c, 1, Bv0, Bv1, Bv2, Bv3) +
                  Bu2 * SK_NET_ROW(c, 2, Bv0, Bv1, Bv2, Bv3) +
                  Bu3 * SK_NET_ROW(c, 3, Bv0, Bv1, Bv2, Bv3);
  *z0 = z[0], *z1 = z[1];
}

/* The patch of control net c at local (u, v), with its derivatives along
 * u and v (per unit of the local coordinates):
 *   row_a = sum_b c[a][b] Bv_b, drow_a = sum_b c[a][b] Dv_b,
 *   z = sum_a Bu_a row_a, z_u = sum_a Du_a row_a, z_v = sum_a Bu_a drow_a,
 * with (row_a, drow_a) and (z, z_v) in the two lanes. */
SK_HOT double net_eval(const double c[4][4], double u, double v, double *pu, double *pv) {
  const sk_d2 t = {u, v}; /* lanes: (at u, at v) */
  SK_CUBIC_BASIS(t, m, B0, B1, B2, B3);
  const sk_d2 D0 = -3.0 * m * m, D1 = 3.0 * m * m - 6.0 * t * m, D2 = 6.0 * t * m - 3.0 * t * t,
              D3 = 3.0 * t * t;
  /* (Bv_b, Dv_b) */
  const sk_d2 W0 = {B0[1], D0[1]}, W1 = {B1[1], D1[1]}, W2 = {B2[1], D2[1]}, W3 = {B3[1], D3[1]};
  const sk_d2 r0 = SK_NET_ROW(c, 0, W0, W1, W2, W3), r1 = SK_NET_ROW(c, 1, W0, W1, W2, W3);
  const sk_d2 r2 = SK_NET_ROW(c, 2, W0, W1, W2, W3), r3 = SK_NET_ROW(c, 3, W0, W1, W2, W3);
  const sk_d2 zero = {0, 0};
  const sk_d2 zzv = zero + B0[0] * r0 + B1[0] * r1 + B2[0] * r2 + B3[0] * r3;
  *pu = 0.0 + D0[0] * r0[0] + D1[0] * r1[0] + D2[0] * r2[0] + D3[0] * r3[0];
  *pv = zzv[1];
  return zzv[0];
}

/* The ground at local (u, v) of cell (i, j) with the patch's derivatives
 * there: what sk_ground_sample reports (the same polynomial), without
 * locating the cell again. Friction is bilinear, as interp.c has it. The
 * tyre uses the slopes and the friction; z is the ray's height there. */
static void net_point(const sk_grid *g, size_t i, size_t j, double z, const double deriv[2],
                      double u, double v, skog_terrain_point *hit) {
  hit->z = z;
  hit->dzdx = deriv[0] / g->dx;
  hit->dzdy = deriv[1] / g->dy;
  size_t k00 = j * g->nx + i;
  const double *mu = g->mu;
  hit->mu = (1 - u) * (1 - v) * mu[k00] + u * (1 - v) * mu[k00 + 1] + (1 - u) * v * mu[k00 + g->nx] +
            u * v * mu[k00 + g->nx + 1];
}

/* The crossing on one interval of the walk, local coordinates (ua, va) to
 * (ub, vb), ray heights za to zb. Returns 1 with *tau in [0, 1], 0 for
 * none. Where the net's derivative bounds prove the gap falling over the
 * whole cell, there is at most one crossing and Newton's method on the
 * patch finds it; otherwise the Bernstein search of raycast_grid.c. */
static int cell_crossing(const double c[4][4], double ua, double va, double ub, double vb,
                         double za, double zb, double len, double s_end, double *tau,
                         double deriv[2]) {
  double du = ub - ua, dv = vb - va;
  /* The derivative nets: d/du has control points 3 (c[a+1][b] - c[a][b]).
   * The least rise needs only the one extreme of each that its direction
   * picks, and the factor 3 after the extreme (rounding is monotone: the
   * same value). */
  const double su = du >= 0 ? 1.0 : -1.0, sv = dv >= 0 ? 1.0 : -1.0;
  /* Two at a time: along u the rows' halves; along v each row's pairs
   * (0, 1), (1, 2), then (1, 2), (2, 3) (a pair twice does not change a
   * least value). */
#define SK_DIFF_U(a, h) (su * (d2_load(&c[(a) + 1][h]) - d2_load(&c[a][h])))
#define SK_DIFF_V(b, h) (sv * (d2_load(&c[b][(h) + 1]) - d2_load(&c[b][h])))
  const sk_d2 ue2 = d2_min(d2_min(d2_min(SK_DIFF_U(0, 0), SK_DIFF_U(0, 2)),
                                  d2_min(SK_DIFF_U(1, 0), SK_DIFF_U(1, 2))),
                           d2_min(SK_DIFF_U(2, 0), SK_DIFF_U(2, 2)));
  const sk_d2 ve2 = d2_min(d2_min(d2_min(SK_DIFF_V(0, 0), SK_DIFF_V(0, 1)),
                                  d2_min(SK_DIFF_V(1, 0), SK_DIFF_V(1, 1))),
                           d2_min(d2_min(SK_DIFF_V(2, 0), SK_DIFF_V(2, 1)),
                                  d2_min(SK_DIFF_V(3, 0), SK_DIFF_V(3, 1))));
#undef SK_DIFF_U
#undef SK_DIFF_V
  const double ue = ue2[0] < ue2[1] ? ue2[0] : ue2[1], ve = ve2[0] < ve2[1] ? ve2[0] : ve2[1];
  double rise_min = su * du * (3 * ue) + sv * dv * (3 * ve);
  const double tol = (SK_REFINE_TOL + 4.0 * DBL_EPSILON * s_end) / len;
  if ((zb - za) - rise_min < 0) {
    /* gap(tau) = za + (zb - za) tau - P(u(tau), v(tau)), strictly falling. */
    /* The ends need only the heights; the slopes come from the last
     * Newton point (or the start, if the ray begins under the ground). */
    double pu, pv, ha, hb;
    net_heights(c, ua, va, ub, vb, &ha, &hb);
    double g0 = za - ha;
    if (!(g0 > 0)) {
      *tau = 0;
      net_eval(c, ua, va, &deriv[0], &deriv[1]);
      return 1;
    }
    double g1 = zb - hb;
    if (g1 > 0) return 0;
    double lo = 0, hi = 1, t = g0 / (g0 - g1);
    for (int it = 0; it < 100; it++) {
      double gt = za + (zb - za) * t - net_eval(c, ua + du * t, va + dv * t, &pu, &pv);
      double dg = (zb - za) - (pu * du + pv * dv);
      if (gt > 0)
        lo = t;
      else
        hi = t;
      if (gt == 0 || hi - lo <= tol) break;
      double next = dg < 0 ? t - gt / dg : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      double step = next - t;
      t = next;
      if (fabs(step) <= 0.25 * tol) break;
    }
    /* The slopes at the last point evaluated, within tol of the answer. */
    *tau = t;
    deriv[0] = pu, deriv[1] = pv;
    return 1;
  }
  double P[NB], F[NB];
  sk_patch_along_segment(c, ua, va, ub, vb, P);
  static const double frac[NB] = {0, 1 / 6.0, 2 / 6.0, 3 / 6.0, 4 / 6.0, 5 / 6.0, 1};
  double scale = fmax(fabs(za), fabs(zb));
  for (int k = 0; k < NB; k++) {
    F[k] = za + (zb - za) * frac[k] - P[k];
    scale = fmax(scale, fabs(P[k]));
  }
  sk_root_search rs = {1e-12 + 64 * DBL_EPSILON * scale, SUBDIV_BUDGET, 0, 0};
  int found = first_root(F, 0, 1, 0, &rs);
  if (found == ROOT_NONE) return 0;
  *tau = found == ROOT_AT ? rs.a : refine_root(F, rs.a, rs.b, tol);
  net_eval(c, ua + *tau * du, va + *tau * dv, &deriv[0], &deriv[1]);
  return 1;
}

/* One node row of a cell's control net (below): the two corners at its
 * x ends, eb its y end, as the lanes (x end 0, x end 1); s holds dx/3,
 * dy/3, dx dy/9. Returns the largest of its eight points, lane by lane. */
SK_HOT sk_d2 net_edge(const sk_grid *g, const double s[3], size_t k, int eb, double c[4][4]) {
  const sk_d2 flip = {1.0, -1.0}; /* at the far end of an axis the inner point lies back */
  const sk_d2 z = d2_load(g->z + k), X = s[0] * d2_load(g->dzdx + k);
  const sk_d2 Y = s[1] * d2_load(g->dzdy + k), XY = s[2] * d2_load(g->d2zdxdy + k);
  const sk_d2 px = X * flip, py = eb ? -Y : Y, pxy = eb ? -(XY * flip) : XY * flip;
  const sk_d2 c0 = z, c1 = z + px, c2 = z + py, c3 = z + px + py + pxy;
  const int b0 = eb ? 3 : 0, b1 = eb ? 2 : 1;
  c[0][b0] = c0[0], c[3][b0] = c0[1];
  c[1][b0] = c1[0], c[2][b0] = c1[1];
  c[0][b1] = c2[0], c[3][b1] = c2[1];
  c[1][b1] = c3[0], c[2][b1] = c3[1];
  return d2_max(d2_max(c0, c1), d2_max(c2, c3));
}

/* The control net of cell (i, j) (patch_bernstein.c's, for the bicubic
 * Hermite patch: corner n's points are z_n + (+-X)/3 + (+-Y)/3 + (+-XY)/9,
 * X = dx z_x, Y = dy z_y, XY = dx dy z_xy, signs pointing into the cell),
 * and its largest point. */
static double bicubic_net(const sk_grid *g, size_t i, size_t j, double c[4][4]) {
  const size_t k00 = j * g->nx + i;
  const double *s = g->net_scale;
  const sk_d2 top = d2_max(net_edge(g, s, k00, 0, c), net_edge(g, s, k00 + g->nx, 1, c));
  return top[0] > top[1] ? top[0] : top[1];
}

int sk_grid_first_crossing(const skog_terrain *terrain, const double origin[3],
                           const double dir[3], double max_s, double *s_hit,
                           skog_terrain_point *hit) {
  const sk_grid *g = &terrain->grid;
  const int mode = terrain->interpolation;
  sk_axis ax, ay;
  axis_init(&ax, origin[0], dir[0], g->x0, g->dx, g->nx);
  axis_init(&ay, origin[1], dir[1], g->y0, g->dy, g->ny);
  double tx = axis_line_t(&ax), ty = axis_line_t(&ay);
  double ta = 0;
  if (!(max_s > 0)) {
    /* No length: a hit only if the origin is on or under the surface. */
    int rc = sk_ground_sample(terrain, origin[0], origin[1], hit);
    if (rc < 0 && rc != SKOG_EOUTSIDE) return rc;
    if (origin[2] - hit->z > 0) return 0;
    *s_hit = 0;
    return 1;
  }
  while (ta < max_s) {
    double tb = max_s < tx ? max_s : tx;
    tb = tb < ty ? tb : ty;
    if (tb > ta) {
      double tm = 0.5 * (ta + tb);
      size_t i = axis_cell(&ax, tm), j = axis_cell(&ay, tm);
      double za = origin[2] + ta * dir[2], zb = origin[2] + tb * dir[2];
      double zlow = za < zb ? za : zb;
      double c[4][4], top;
      if (mode == SKOG_INTERP_BICUBIC) {
        /* The row-block maxima of the cell's two node rows bound its net
         * (see the top of this file): most cells the ray passes above cost
         * these few loads instead of their net. */
        const double *bt = g->block_top_cubic + j * g->nbx;
        size_t b0 = i / SK_GRID_BLOCK, b1 = (i + 1) / SK_GRID_BLOCK;
        double quick = bt[b0] > bt[b0 + g->nbx] ? bt[b0] : bt[b0 + g->nbx];
        if (b1 != b0) {
          double q1 = bt[b1] > bt[b1 + g->nbx] ? bt[b1] : bt[b1 + g->nbx];
          quick = q1 > quick ? q1 : quick;
        }
        top = zlow <= quick ? bicubic_net(g, i, j, c) : -INFINITY;
      } else if (zlow <= sk_patch_quick_top(g, i, j, mode)) {
        sk_patch_control_net(g, i, j, mode, c);
        top = -INFINITY;
        for (int a = 0; a < 4; a++)
          for (int b = 0; b < 4; b++) top = c[a][b] > top ? c[a][b] : top;
      } else {
        top = -INFINITY;
      }
      if (zlow <= top) {
        double ua = axis_local(&ax, ta, i), va = axis_local(&ay, ta, j);
        double ub = axis_local(&ax, tb, i), vb = axis_local(&ay, tb, j);
        double tau, deriv[2];
        if (cell_crossing(c, ua, va, ub, vb, za, zb, tb - ta, tb, &tau, deriv)) {
          *s_hit = ta + tau * (tb - ta);
          net_point(g, i, j, za + tau * (zb - za), deriv, ua + tau * (ub - ua),
                    va + tau * (vb - va), hit);
          return 1;
        }
      }
    }
    ta = tb;
    axes_pass(&ax, &ay, &tx, &ty, ta);
  }
  return 0;
}
