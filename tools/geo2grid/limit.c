/* Shape preservation for the Clough-Tocher surface. A cubic Bezier patch
 * lies within the range of its ordinates (they weigh it with positive
 * Bernstein weights), so a triangle whose 19 ordinates stay within
 *   [zmin - a R, zmax + a R],   R = zmax - zmin of its three vertices,
 * a = G2G_OVERSHOOT, cannot leave its data by more than a R anywhere.
 *
 * The ordinates are linear in the vertex gradients: c = c0 + sum_v d_v,
 * c0 those of zero gradients and d_v vertex v's share. A triangle allows
 * a factor s_T on the gradients of its vertices when, for every ordinate,
 * c0 + s_T (sum of the positive d_v) stays below the top and
 * c0 + s_T (sum of the negative ones) above the bottom; then any factors
 * s_v <= s_T keep it too (each share is scaled down on its own). Each
 * vertex takes the smallest factor of its triangles, which keeps the
 * surface C1 (a vertex has one gradient) and every triangle in its bound,
 * in one pass over the triangles: a vertex's gradient depends only on the
 * triangles around it and their vertices' gradients as fitted, not on the
 * order of the triangles, so that a survey cut into tiles gets the same
 * surface as one done whole (tiled.c).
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

/* The largest factor in [0, 1] that the triangle allows on each of its
 * vertices' gradients (whatever the others' factors, up to it); -1 if
 * zero gradients do not keep it in bound (a sliver). */
static double triangle_factor(const double v[3][2], const double f[3], const double g[3][2],
                              double lo, double hi, double tol) {
  const double zero[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  g2g_patch base, share[3];
  if (g2g_patch_init(&base, v, f, zero, 1) || !within(&base, lo, hi, tol)) return -1;
  for (int c = 0; c < 3; c++) {
    double gc[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    gc[c][0] = g[c][0];
    gc[c][1] = g[c][1];
    if (g2g_patch_init(&share[c], v, f, gc, 1)) return -1;
  }
  double s = 1;
  for (int o = 0; o < 19; o++) {
    double up = 0, down = 0;
    for (int c = 0; c < 3; c++) {
      double d = share[c].c[o] - base.c[o];
      if (d > 0) up += d;
      else down += d;
    }
    /* Aimed at half the rounding room, so that the factor's own rounding
     * does not take the patch out again. */
    if (base.c[o] + up > hi + tol) s = fmin(s, (hi + 0.5 * tol - base.c[o]) / up);
    if (base.c[o] + down < lo - tol) s = fmin(s, (base.c[o] - lo + 0.5 * tol) / -down);
  }
  return fmax(s, 0);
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

int g2g_limit_gradients(const g2g_mesh *m, g2g_topology *t, double overshoot, double *gx,
                        double *gy, g2g_limit_stats *st, g2g_diag *d) {
  return g2g_limit_gradients_near(m, t, overshoot, gx, gy, NULL, st, d);
}

/* near[] of triangle tri's vertices: how many are marked (3 when near is NULL). */
static int marked(const unsigned char *near, const uint32_t tri[3]) {
  return near ? (near[tri[0]] != 0) + (near[tri[1]] != 0) + (near[tri[2]] != 0) : 3;
}

int g2g_limit_gradients_near(const g2g_mesh *m, g2g_topology *t, double overshoot, double *gx,
                             double *gy, const unsigned char *near, g2g_limit_stats *st,
                             g2g_diag *d) {
  memset(st, 0, sizeof *st);
  size_t nt = t->ntri;
  double *scale = malloc((m->npts ? m->npts : 1) * sizeof *scale);
  unsigned char *linear = calloc(nt ? nt : 1, 1);
  if (!scale || !linear) {
    free(scale);
    free(linear);
    return g2g_fail(d, "out of memory while bounding the surface");
  }
  for (size_t k = 0; k < m->npts; k++) scale[k] = 1;
  /* Every factor from the gradients as fitted, then applied at once. */
  for (size_t i = 0; i < nt; i++) {
    if (!marked(near, t->tri[i])) continue;
    double v[3][2], f[3], g[3][2], lo, hi, tol;
    triangle_setup(m, t, gx, gy, overshoot, i, v, f, g, &lo, &hi, &tol);
    double s = triangle_factor(v, f, g, lo, hi, tol);
    if (s < 0) {
      linear[i] = 1; /* a sliver: its gradients do not matter to it */
      continue;
    }
    for (int c = 0; c < 3; c++) scale[t->tri[i][c]] = fmin(scale[t->tri[i][c]], s);
  }
  for (size_t k = 0; k < m->npts; k++) {
    gx[k] *= scale[k];
    gy[k] *= scale[k];
  }
  for (size_t k = 0; k < m->npts; k++) st->vertices += scale[k] < 1 && (!near || near[k]);
  /* Every cubic triangle checked with the gradients as they now are. */
  for (size_t i = 0; i < nt; i++) {
    const uint32_t *tri = t->tri[i];
    if (marked(near, tri) < 3) continue;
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
  free(t->linear);
  t->linear = linear;
  return 0;
}
