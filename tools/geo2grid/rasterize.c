/* Heights, slopes and friction at the grid nodes inside the mesh. Rather
 * than locate each node in the triangulation, each triangle visits the
 * nodes inside its bounding box: every triangle is touched once and every
 * node tested by the few triangles whose boxes hold it, so the work is
 * linear in triangles plus nodes (a million points onto a 2 cm grid of a
 * 25 m x 5 m track in a fraction of a second). A node on an edge shared by
 * two triangles goes by g2g_triangle_before; the interpolant is
 * continuous there (its slope too, but for a linear one). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

/* A node counts as inside for barycentric coordinates down to -EPS_IN:
 * nodes exactly on an edge are not lost to rounding. */
#define EPS_IN 1e-10

int g2g_grid_alloc(g2g_grid *g, size_t nx, size_t ny, double dx, double dy, g2g_diag *d) {
  memset(g, 0, sizeof *g);
  if (nx < 2 || ny < 2 || nx > (size_t)1 << 28 || ny > ((size_t)1 << 28) / nx)
    return g2g_fail(d, "a grid of %zu x %zu nodes is not possible (2 x 2 up to 2^28 nodes)",
                    nx, ny);
  size_t n = nx * ny;
  g->nx = nx;
  g->ny = ny;
  g->dx = dx;
  g->dy = dy;
  g->z = malloc(n * sizeof *g->z);
  g->dzdx = malloc(n * sizeof *g->dzdx);
  g->dzdy = malloc(n * sizeof *g->dzdy);
  g->mu = malloc(n * sizeof *g->mu);
  g->owner = malloc(n * sizeof *g->owner);
  if (!g->z || !g->dzdx || !g->dzdy || !g->mu || !g->owner) {
    g2g_grid_free(g);
    return g2g_fail(d, "out of memory for a grid of %zu x %zu nodes", nx, ny);
  }
  for (size_t k = 0; k < n; k++) {
    g->z[k] = g->dzdx[k] = g->dzdy[k] = 0;
    g->mu[k] = 0;
    g->owner[k] = -1;
  }
  return 0;
}

void g2g_grid_free(g2g_grid *g) {
  free(g->z);
  free(g->dzdx);
  free(g->dzdy);
  free(g->mu);
  free(g->owner);
  memset(g, 0, sizeof *g);
}

int g2g_triangle_patch(const g2g_mesh *m, const g2g_topology *t, const double *gx,
                       const double *gy, int method, size_t tri, g2g_patch *p) {
  double v[3][2], f[3], g[3][2];
  for (int c = 0; c < 3; c++) {
    uint32_t k = t->tri[tri][c];
    v[c][0] = m->pts[k].x;
    v[c][1] = m->pts[k].y;
    f[c] = m->pts[k].z;
    g[c][0] = gx ? gx[k] : 0;
    g[c][1] = gy ? gy[k] : 0;
  }
  int cubic = method == G2G_CLOUGH_TOCHER && !(t->linear && t->linear[tri]);
  return g2g_patch_init(p, v, f, g, cubic);
}

double g2g_mu_rule(double tri_mu, const double vmu[3], const double b[3], double mu_default) {
  if (tri_mu >= 0) return tri_mu;
  double best = -1, mu = mu_default;
  for (int c = 0; c < 3; c++)
    if (vmu[c] >= 0 && b[c] > best) {
      best = b[c];
      mu = vmu[c];
    }
  return mu;
}

double g2g_triangle_mu(const g2g_mesh *m, const g2g_topology *t, size_t tri, const double b[3],
                       double mu_default) {
  double vmu[3];
  for (int c = 0; c < 3; c++) vmu[c] = m->pts[t->tri[tri][c]].mu;
  return g2g_mu_rule(t->tri_mu[tri], vmu, b, mu_default);
}

/* The node index range [*i0, *i1] x [*j0, *j1] in triangle tri's box;
 * 0 if there is none. */
static int node_range(const g2g_mesh *m, const uint32_t tri[3], size_t nx, size_t ny, double dx,
                      double dy, size_t *i0, size_t *i1, size_t *j0, size_t *j1) {
  double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
  for (int c = 0; c < 3; c++) {
    const g2g_point *p = &m->pts[tri[c]];
    lx = fmin(lx, p->x);
    hx = fmax(hx, p->x);
    ly = fmin(ly, p->y);
    hy = fmax(hy, p->y);
  }
  double xmax = (double)(nx - 1), ymax = (double)(ny - 1);
  double fi0 = ceil(lx / dx - 1e-9), fi1 = floor(hx / dx + 1e-9);
  double fj0 = ceil(ly / dy - 1e-9), fj1 = floor(hy / dy + 1e-9);
  if (fi1 < 0 || fj1 < 0 || fi0 > xmax || fj0 > ymax || fi0 > fi1 || fj0 > fj1) return 0;
  *i0 = fi0 < 0 ? 0 : (size_t)fi0;
  *i1 = fi1 > xmax ? nx - 1 : (size_t)fi1;
  *j0 = fj0 < 0 ? 0 : (size_t)fj0;
  *j1 = fj1 > ymax ? ny - 1 : (size_t)fj1;
  return 1;
}

static int point_before(const g2g_point *p, const g2g_point *q) {
  return p->x < q->x || (p->x == q->x && p->y < q->y);
}

static void sort3(const g2g_point *const in[3], const g2g_point *out[3]) {
  out[0] = in[0];
  out[1] = in[1];
  out[2] = in[2];
  for (int i = 1; i < 3; i++)
    for (int j = i; j > 0 && point_before(out[j], out[j - 1]); j--) {
      const g2g_point *t = out[j];
      out[j] = out[j - 1];
      out[j - 1] = t;
    }
}

int g2g_triangle_before(const g2g_point *const a[3], const g2g_point *const b[3]) {
  const g2g_point *sa[3], *sb[3];
  sort3(a, sa);
  sort3(b, sb);
  for (int k = 0; k < 3; k++) {
    if (point_before(sa[k], sb[k])) return 1;
    if (point_before(sb[k], sa[k])) return 0;
  }
  return 0;
}

static int tri_before(const g2g_mesh *m, const g2g_topology *t, size_t i, size_t j) {
  const g2g_point *a[3], *b[3];
  for (int c = 0; c < 3; c++) {
    a[c] = &m->pts[t->tri[i][c]];
    b[c] = &m->pts[t->tri[j][c]];
  }
  return g2g_triangle_before(a, b);
}

void g2g_needed_vertices(const g2g_mesh *m, const g2g_topology *t, size_t nx, size_t ny, double dx,
                         double dy, unsigned char *need) {
  memset(need, 0, m->npts);
  for (size_t i = 0; i < t->ntri; i++) {
    size_t i0, i1, j0, j1;
    int boundary = t->nbr[i][0] < 0 || t->nbr[i][1] < 0 || t->nbr[i][2] < 0;
    if (boundary || node_range(m, t->tri[i], nx, ny, dx, dy, &i0, &i1, &j0, &j1))
      for (int c = 0; c < 3; c++) need[t->tri[i][c]] = 1;
  }
  /* And their neighbours, whose gradients bound theirs (limit.c). */
  for (size_t v = 0; v < m->npts; v++)
    if (need[v] == 1)
      for (size_t s = t->vt_start[v]; s < t->vt_start[v + 1]; s++)
        for (int c = 0; c < 3; c++)
          if (!need[t->tri[t->vt_list[s]][c]]) need[t->tri[t->vt_list[s]][c]] = 2;
}

int g2g_rasterize(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
                  int method, double mu_default, g2g_grid *g, g2g_progress_fn progress,
                  void *user, g2g_diag *d) {
  (void)d;
  size_t nx = g->nx, ny = g->ny, step = t->ntri / 100 + 1;
  for (size_t i = 0; i < t->ntri; i++) {
    if (progress && i % step == 0) progress(user, (double)i / (double)t->ntri);
    size_t i0, i1, j0, j1;
    if (!node_range(m, t->tri[i], nx, ny, g->dx, g->dy, &i0, &i1, &j0, &j1)) continue;
    g2g_patch patch;
    int ready = 0;
    for (size_t j = j0; j <= j1; j++) {
      double y = (double)j * g->dy;
      for (size_t ii = i0; ii <= i1; ii++) {
        size_t k = j * nx + ii;
        /* Taken: only a node on the edge or vertex of both may change hands. */
        if (g->owner[k] >= 0 && !tri_before(m, t, i, (size_t)g->owner[k])) continue;
        if (!ready) {
          if (g2g_triangle_patch(m, t, gx, gy, method, i, &patch)) goto next_triangle;
          ready = 1;
        }
        double b[3];
        g2g_patch_bary(&patch, (double)ii * g->dx, y, b);
        if (b[0] < -EPS_IN || b[1] < -EPS_IN || b[2] < -EPS_IN) continue;
        g2g_patch_eval(&patch, b, &g->z[k], &g->dzdx[k], &g->dzdy[k]);
        g->mu[k] = g2g_triangle_mu(m, t, i, b, mu_default);
        g->owner[k] = (int32_t)i;
      }
    }
  next_triangle:;
  }
  size_t outside = 0;
  for (size_t k = 0; k < nx * ny; k++) outside += g->owner[k] < 0;
  g->outside = outside;
  if (progress) progress(user, 1.0);
  return 0;
}
