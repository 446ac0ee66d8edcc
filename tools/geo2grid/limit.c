/* Shape preservation for the Clough-Tocher surface. A cubic Bezier patch
 * lies within the range of its ordinates (they weigh it with positive
 * Bernstein weights), so a triangle whose 19 ordinates stay within
 *   [zmin - a R, zmax + a R],   R = zmax - zmin of its three vertices,
 * a = G2G_OVERSHOOT, cannot leave its data by more than a R anywhere.
 *
 * The ordinates are linear in the vertex gradients: c = c0 + sum_v d_v,
 * c0 those of zero gradients and d_v vertex v's share. A triangle allows
 * a common factor s_T on the gradients of its vertices when, for every
 * ordinate, c0 + s_T (sum of the positive d_v) stays below the top and
 * c0 - s_T (sum of the negative ones) above the bottom; then any factors
 * s_v <= s_T keep it too (each share is scaled down on its own). Each
 * vertex takes the smallest factor of its triangles, which keeps the
 * surface C1 (a vertex has one gradient) and every triangle in its bound.
 *
 * Even with zero gradients a very obtuse sliver can overshoot (the
 * ordinates next to an edge follow the centroid's foot on it, which lies
 * beyond the edge's end); such a triangle, and any whose ordinates still
 * miss the bound after rounding, is interpolated linearly (C0 across its
 * edges; the provenance counts them). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

/* The ordinates' bounds of triangle tri, with room for the rounding of
 * averaging equal heights (a flat triangle must stay flat to rounding). */
static void triangle_bound(const double f[3], double overshoot, double *lo, double *hi,
                           double *tol) {
  double zmin = fmin(f[0], fmin(f[1], f[2])), zmax = fmax(f[0], fmax(f[1], f[2]));
  double range = zmax - zmin;
  *lo = zmin - overshoot * range;
  *hi = zmax + overshoot * range;
  *tol = 64 * DBL_EPSILON * (fabs(zmin) + fabs(zmax) + range);
}

static void triangle_data(const g2g_mesh *m, const g2g_topology *t, size_t tri, double v[3][2],
                          double f[3]) {
  for (int c = 0; c < 3; c++) {
    const g2g_point *p = &m->pts[t->tri[tri][c]];
    v[c][0] = p->x;
    v[c][1] = p->y;
    f[c] = p->z;
  }
}

static int within(const g2g_patch *p, double lo, double hi, double tol) {
  for (int o = 0; o < 19; o++)
    if (!(p->c[o] >= lo - tol && p->c[o] <= hi + tol)) return 0;
  return 1;
}

/* The largest factor in [0, 1] on the triangle's gradients as they are
 * that keeps it in bound (the ordinates move linearly from those of zero
 * gradients); -1 if zero gradients do not (a sliver). */
static double triangle_factor(const double v[3][2], const double f[3], const double g[3][2],
                              double lo, double hi, double tol) {
  const double zero[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  g2g_patch base, full;
  if (g2g_patch_init(&base, v, f, zero, 1) || !within(&base, lo, hi, tol)) return -1;
  if (g2g_patch_init(&full, v, f, g, 1)) return -1;
  double s = 1;
  for (int o = 0; o < 19; o++) {
    double step = full.c[o] - base.c[o];
    if (step > 0 && base.c[o] + step > hi + tol) s = fmin(s, (hi + tol - base.c[o]) / step);
    if (step < 0 && base.c[o] + step < lo - tol) s = fmin(s, (base.c[o] - lo + tol) / -step);
  }
  return s;
}

/* Gradients of the vertices of triangle tri, and its bound. */
static void triangle_setup(const g2g_mesh *m, const g2g_topology *t, const double *gx,
                           const double *gy, double overshoot, size_t tri, double v[3][2],
                           double f[3], double g[3][2], double *lo, double *hi, double *tol) {
  triangle_data(m, t, tri, v, f);
  for (int c = 0; c < 3; c++) {
    g[c][0] = gx[t->tri[tri][c]];
    g[c][1] = gy[t->tri[tri][c]];
  }
  triangle_bound(f, overshoot, lo, hi, tol);
}

/* Passes over the triangles that may be out of bound before the rest are
 * made linear: each pass only shrinks gradients, and on surveys it ends in
 * two or three. */
#define MAX_PASSES 64

int g2g_limit_gradients(const g2g_mesh *m, g2g_topology *t, double overshoot, double *gx,
                        double *gy, g2g_limit_stats *st, g2g_diag *d) {
  memset(st, 0, sizeof *st);
  size_t nt = t->ntri;
  double *scale = malloc((m->npts ? m->npts : 1) * sizeof *scale);
  unsigned char *linear = calloc(nt ? nt : 1, 1);
  uint32_t *work = malloc((nt ? nt : 1) * sizeof *work), *next = malloc((nt ? nt : 1) * sizeof *next);
  uint32_t *queued = malloc((nt ? nt : 1) * sizeof *queued); /* the pass it is queued for */
  if (!scale || !linear || !work || !next || !queued) {
    free(scale);
    free(linear);
    free(work);
    free(next);
    free(queued);
    return g2g_fail(d, "out of memory while bounding the surface");
  }
  for (size_t k = 0; k < m->npts; k++) scale[k] = 1;
  size_t nwork = nt;
  for (size_t i = 0; i < nt; i++) {
    work[i] = (uint32_t)i;
    queued[i] = 0;
  }
  /* Each triangle out of bound scales its three vertices' gradients by
   * the factor that brings it in; their other triangles are checked again
   * in the next pass (a share of theirs shrank, which may not help them). */
  for (uint32_t pass = 1; nwork && pass <= MAX_PASSES; pass++) {
    size_t nnext = 0;
    for (size_t w = 0; w < nwork; w++) {
      size_t i = work[w];
      if (linear[i]) continue;
      double v[3][2], f[3], g[3][2], lo, hi, tol;
      triangle_setup(m, t, gx, gy, overshoot, i, v, f, g, &lo, &hi, &tol);
      double s = triangle_factor(v, f, g, lo, hi, tol);
      if (s < 0) {
        linear[i] = 1; /* a sliver: its gradients do not matter to it */
        continue;
      }
      if (s >= 1) continue;
      for (int c = 0; c < 3; c++) {
        uint32_t u = t->tri[i][c];
        gx[u] *= s;
        gy[u] *= s;
        scale[u] *= s;
        for (size_t q = t->vt_start[u]; q < t->vt_start[u + 1]; q++) {
          uint32_t j = t->vt_list[q];
          if (queued[j] != pass) {
            queued[j] = pass;
            next[nnext++] = j;
          }
        }
      }
    }
    uint32_t *swap = work;
    work = next;
    next = swap;
    nwork = nnext;
  }
  for (size_t k = 0; k < m->npts; k++) st->vertices += scale[k] < 1;
  /* Every cubic triangle checked with the gradients as they now are. */
  for (size_t i = 0; i < nt; i++) {
    const uint32_t *tri = t->tri[i];
    if (linear[i]) {
      st->linear++;
      continue;
    }
    double v[3][2], f[3], g[3][2], lo, hi, tol;
    triangle_setup(m, t, gx, gy, overshoot, i, v, f, g, &lo, &hi, &tol);
    g2g_patch p;
    if (g2g_patch_init(&p, v, f, g, 1) || !within(&p, lo, hi, tol)) {
      linear[i] = 1;
      st->linear++;
    } else if (scale[tri[0]] < 1 || scale[tri[1]] < 1 || scale[tri[2]] < 1) {
      st->limited++;
    }
  }
  free(scale);
  free(work);
  free(next);
  free(queued);
  free(t->linear);
  t->linear = linear;
  return 0;
}
