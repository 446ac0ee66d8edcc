/* Grid nodes outside the mesh (beyond the survey's convex hull, or in a
 * hole of a mesh input) take the surface at the nearest point of the
 * mesh's boundary: its height, and the gradient of that extension, which
 * is constant across the boundary: the along-edge part of the boundary
 * gradient beside an edge, zero in the wedge beyond a corner. The nearest
 * boundary edge is found in a bucket grid of the edges, searched in rings
 * outwards until no nearer edge can remain. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

typedef g2g_fill_seg fill_seg;

typedef struct {
  double x0, y0, cs;
  size_t nx, ny;
  size_t *start; /* segments of cell c: list[start[c] .. start[c+1]) */
  uint32_t *list;
} fill_buckets;

static void cell_range(const fill_buckets *b, double lo, double hi, double o, size_t n,
                       size_t *i0, size_t *i1) {
  double a = floor((lo - o) / b->cs), c = floor((hi - o) / b->cs);
  *i0 = a < 0 ? 0 : a >= (double)n ? n - 1 : (size_t)a;
  *i1 = c < 0 ? 0 : c >= (double)n ? n - 1 : (size_t)c;
}

static int buckets_build(fill_buckets *b, const fill_seg *s, size_t ns) {
  double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
  for (size_t k = 0; k < ns; k++) {
    lx = fmin(lx, fmin(s[k].ax, s[k].bx));
    hx = fmax(hx, fmax(s[k].ax, s[k].bx));
    ly = fmin(ly, fmin(s[k].ay, s[k].by));
    hy = fmax(hy, fmax(s[k].ay, s[k].by));
  }
  double w = hx - lx, h = hy - ly;
  /* About one edge per cell along a boundary: cells of the mean edge
   * length, at most 4 ns of them. */
  double len = 0;
  for (size_t k = 0; k < ns; k++) len += hypot(s[k].bx - s[k].ax, s[k].by - s[k].ay);
  double cs = fmax(len / (double)ns, 1e-9);
  while ((w / cs + 1) * (h / cs + 1) > 4.0 * (double)ns + 16) cs *= 1.5;
  b->x0 = lx;
  b->y0 = ly;
  b->cs = cs;
  b->nx = (size_t)(w / cs) + 1;
  b->ny = (size_t)(h / cs) + 1;
  size_t nc = b->nx * b->ny;
  b->start = calloc(nc + 1, sizeof *b->start);
  if (!b->start) return -1;
  for (int pass = 0; pass < 2; pass++) {
    for (size_t k = 0; k < ns; k++) {
      size_t i0, i1, j0, j1;
      cell_range(b, fmin(s[k].ax, s[k].bx), fmax(s[k].ax, s[k].bx), b->x0, b->nx, &i0, &i1);
      cell_range(b, fmin(s[k].ay, s[k].by), fmax(s[k].ay, s[k].by), b->y0, b->ny, &j0, &j1);
      for (size_t j = j0; j <= j1; j++)
        for (size_t i = i0; i <= i1; i++) {
          size_t c = j * b->nx + i;
          if (pass == 0) b->start[c + 1]++;
          else b->list[b->start[c]++] = (uint32_t)k;
        }
    }
    if (pass == 0) {
      for (size_t c = 0; c < nc; c++) b->start[c + 1] += b->start[c];
      b->list = malloc((b->start[nc] ? b->start[nc] : 1) * sizeof *b->list);
      if (!b->list) return -1;
    } else {
      /* start[c] now holds the end of cell c: shift back. */
      for (size_t c = nc; c > 0; c--) b->start[c] = b->start[c - 1];
      b->start[0] = 0;
    }
  }
  return 0;
}

/* Squared distance from (x, y) to segment s, and the parameter of the
 * nearest point (0 at a, 1 at b; unclamped, so that a node whose foot
 * falls just on a vertex between two edges in line still counts as beside
 * an edge). */
static double seg_dist2(const fill_seg *s, double x, double y, double *t) {
  double ex = s->bx - s->ax, ey = s->by - s->ay, l2 = ex * ex + ey * ey;
  double u = l2 > 0 ? ((x - s->ax) * ex + (y - s->ay) * ey) / l2 : 0;
  *t = u;
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  double dx = s->ax + u * ex - x, dy = s->ay + u * ey - y;
  return dx * dx + dy * dy;
}

static int seg_before(const fill_seg *p, const fill_seg *q) {
  if (p->ax != q->ax) return p->ax < q->ax;
  if (p->ay != q->ay) return p->ay < q->ay;
  if (p->bx != q->bx) return p->bx < q->bx;
  return p->by < q->by;
}

static size_t nearest(const fill_buckets *b, const fill_seg *s, double x, double y, double *t) {
  /* p: the query clamped into the bucket box; any point of the box is at
   * least as far from the query as from p. */
  double px = fmin(fmax(x, b->x0), b->x0 + (double)b->nx * b->cs);
  double py = fmin(fmax(y, b->y0), b->y0 + (double)b->ny * b->cs);
  size_t ci, cj;
  cell_range(b, px, px, b->x0, b->nx, &ci, &ci);
  cell_range(b, py, py, b->y0, b->ny, &cj, &cj);
  double best = INFINITY, bt = 0;
  size_t bk = 0;
  size_t rmax = b->nx > b->ny ? b->nx : b->ny;
  for (size_t r = 0; r <= rmax; r++) {
    if (r >= 1 && (double)(r - 1) * b->cs > sqrt(best)) break;
    size_t i0 = ci >= r ? ci - r : 0, i1 = ci + r < b->nx ? ci + r : b->nx - 1;
    size_t j0 = cj >= r ? cj - r : 0, j1 = cj + r < b->ny ? cj + r : b->ny - 1;
    for (size_t j = j0; j <= j1; j++)
      for (size_t i = i0; i <= i1; i++) {
        /* Only the ring itself: the inside was searched before. */
        if (r && i != ci - r && i != ci + r && j != cj - r && j != cj + r) continue;
        size_t c = j * b->nx + i;
        for (size_t q = b->start[c]; q < b->start[c + 1]; q++) {
          double tt, d2 = seg_dist2(&s[b->list[q]], x, y, &tt);
          /* Edges as near (a vertex they share) by their ends, so that the
           * choice does not depend on the edges' order (see tiled.c). */
          if (d2 < best * (1 - 1e-12) ||
              (d2 <= best * (1 + 1e-12) && seg_before(&s[b->list[q]], &s[bk]))) {
            best = d2;
            bk = b->list[q];
            bt = tt;
          }
        }
      }
  }
  *t = bt;
  return bk;
}

int g2g_fill_segment(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
                     int method, size_t tri, int c, g2g_fill_seg *s) {
  const g2g_point *pa = &m->pts[t->tri[tri][(c + 1) % 3]], *pb = &m->pts[t->tri[tri][(c + 2) % 3]];
  s->ax = pa->x;
  s->ay = pa->y;
  s->bx = pb->x;
  s->by = pb->y;
  s->edge = c;
  s->tri_mu = t->tri_mu[tri];
  for (int k = 0; k < 3; k++) s->vmu[k] = m->pts[t->tri[tri][k]].mu;
  return g2g_triangle_patch(m, t, gx, gy, method, tri, &s->patch);
}

int g2g_fill(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
             int method, double mu_default, g2g_grid *g, g2g_diag *d) {
  if (!g->outside) return 0;
  size_t ns = 0;
  for (size_t i = 0; i < t->ntri; i++)
    for (int c = 0; c < 3; c++) ns += t->nbr[i][c] < 0;
  if (!ns) return g2g_fail(d, "the mesh has no boundary to fill from");
  fill_seg *s = malloc(ns * sizeof *s);
  if (!s) return g2g_fail(d, "out of memory while filling nodes outside the survey");
  ns = 0;
  for (size_t i = 0; i < t->ntri; i++)
    for (int c = 0; c < 3; c++)
      if (t->nbr[i][c] < 0 && g2g_fill_segment(m, t, gx, gy, method, i, c, &s[ns]) == 0) ns++;
  int rc = g2g_fill_from(s, ns, mu_default, g, d);
  free(s);
  return rc;
}

int g2g_fill_from(const g2g_fill_seg *s, size_t ns, double mu_default, g2g_grid *g, g2g_diag *d) {
  if (!g->outside) return 0;
  if (!ns) return g2g_fail(d, "the mesh has no boundary to fill from");
  fill_buckets b;
  memset(&b, 0, sizeof b);
  int rc = -1;
  if (buckets_build(&b, s, ns)) goto done;
  for (size_t j = 0; j < g->ny; j++)
    for (size_t i = 0; i < g->nx; i++) {
      size_t k = j * g->nx + i;
      if (g->owner[k] >= 0) continue;
      double x = (double)i * g->dx, y = (double)j * g->dy, uraw;
      const fill_seg *e = &s[nearest(&b, s, x, y, &uraw)];
      double u = uraw < 0 ? 0 : uraw > 1 ? 1 : uraw;
      double bc[3];
      bc[e->edge] = 0;
      bc[(e->edge + 1) % 3] = 1 - u;
      bc[(e->edge + 2) % 3] = u;
      double z, zx, zy;
      g2g_patch_eval(&e->patch, bc, &z, &zx, &zy);
      double ex = e->bx - e->ax, ey = e->by - e->ay, l = hypot(ex, ey);
      double along = 0;
      if (uraw > -1e-9 && uraw < 1 + 1e-9 && l > 0) {
        ex /= l;
        ey /= l;
        along = zx * ex + zy * ey;
      }
      g->z[k] = z;
      g->dzdx[k] = along * ex;
      g->dzdy[k] = along * ey;
      g->mu[k] = g2g_mu_rule(e->tri_mu, e->vmu, bc, mu_default);
    }
  rc = 0;
done:
  if (rc) g2g_fail(d, "out of memory while filling nodes outside the survey");
  free(b.start);
  free(b.list);
  return rc;
}
