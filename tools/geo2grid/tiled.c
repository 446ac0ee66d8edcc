/* Large scattered surveys, tile by tile: the points are bucketed into
 * tiles of about TILE_POINTS, and each tile in turn is triangulated with a
 * margin of its neighbours' points (one Qhull run), its own grid nodes are
 * interpolated, its part of the survey's boundary is kept for the nodes
 * outside, and the rest is freed. Memory is the points, the grid, the
 * boundary and one tile's structures per thread, whatever the survey's
 * size; tiles run on as many threads as there are processors, each
 * writing only its own nodes, so the grid does not depend on the threads.
 *
 * The grid is the whole-survey pipeline's (pipeline.c), to rounding, when
 * everything a tile uses is what the whole survey's triangulation has:
 *   - a triangle that gives a node, or that holds an edge of the boundary
 *     (the edge's midpoint in the tile), is Delaunay for the whole survey:
 *     its circumcircle holds no point that the run did not see (it lies
 *     within the run, or the points around it are searched);
 *   - for the Clough-Tocher surface, the gradient of such a triangle's
 *     vertex v is fitted over two rings of v and bounded by the triangles
 *     around v and their vertices' fitted gradients (limit.c: one pass,
 *     so nothing further matters): so every vertex within two rings of v
 *     must have its whole star, each triangle certified as above, closed
 *     around it or open only along the convex hull;
 *   - a node that no triangle of the run holds is outside the survey only
 *     if it is outside the convex hull;
 * except further inside the run than the edge limit, where every kept
 * triangle of the whole survey is one of the run's (deep()), so that only
 * the kept triangles there need certifying: a sliver along the hull that
 * the run has wrong is dropped either way.
 * A tile where any of these fails is done again with its margin 1.5 times
 * (the runs are counted), up to MAX_ATTEMPTS; the last one is taken as it
 * is (counted too: a warning). The long triangles are dropped by the same
 * rule, with the survey's spacing estimated from a sample of the tiles
 * (the whole pipeline takes a sample of its triangles), or --max-edge. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_tiled.h"

#define TILE_POINTS 4000
#define MARGIN_SPACINGS 8 /* the first margin, in mean spacings */
#define MAX_ATTEMPTS 6
#define SPACING_TILES 32  /* tiles sampled for the spacing */
#define EPS_IN 1e-10      /* as rasterize.c: nodes on an edge are inside */

typedef struct {
  g2g_fill_seg *s;
  size_t n, cap;
} seg_list;

typedef struct {
  size_t triangles, dropped, runs;
  int uncertain; /* taken as the last attempt left it */
  g2g_limit_stats limits;
} tile_stats;

typedef struct {
  g2g_mesh *m; /* the points, in tile order */
  const g2g_options *o;
  int method;
  double max_edge, overshoot;
  double x0, y0, x1, y1; /* the survey's box, a little wider */
  double tw, th, margin0, tol;
  size_t tx, ty;
  size_t *start; /* tile t: m->pts[start[t] .. start[t + 1]) */
  g2g_point *hull;
  size_t nhull;
  g2g_grid *g;
  seg_list *segs;
  tile_stats *stats;
  size_t next, done;
  pthread_mutex_t lock;
  int error;
  char err[256];
} tiling;

static size_t tile_of(double v, double o, double size, size_t n) {
  double f = floor((v - o) / size);
  return f < 0 ? 0 : f >= (double)n ? n - 1 : (size_t)f;
}

static size_t tile_index(const tiling *w, double x, double y) {
  return tile_of(y, w->y0, w->th, w->ty) * w->tx + tile_of(x, w->x0, w->tw, w->tx);
}

typedef struct {
  const tiling *w;
  size_t a, b;
  uint32_t *key;
} key_share;

static void *tile_keys(void *arg) {
  key_share *k = arg;
  const g2g_point *p = k->w->m->pts;
  for (size_t i = k->a; i < k->b; i++) k->key[i] = (uint32_t)tile_index(k->w, p[i].x, p[i].y);
  return NULL;
}

/* The points reordered tile by tile, in place (each point moved once to
 * its tile's next free slot: an American flag sort). Each point's tile is
 * worked out once, on every processor, and moves with it. */
static int bucket(tiling *w) {
  size_t nt = w->tx * w->ty, n = w->m->npts;
  g2g_point *p = w->m->pts;
  size_t *next = malloc(nt * sizeof *next);
  uint32_t *key = malloc((n ? n : 1) * sizeof *key);
  w->start = calloc(nt + 1, sizeof *w->start);
  if (!next || !key || !w->start || nt > UINT32_MAX) {
    free(next);
    free(key);
    return -1;
  }
  int nthreads = n < 100000 ? 1 : g2g_thread_count();
  key_share ks[G2G_MAX_THREADS];
  for (int k = 0; k < nthreads; k++)
    ks[k] = (key_share){w, n * (size_t)k / (size_t)nthreads, n * (size_t)(k + 1) / (size_t)nthreads, key};
  g2g_on_threads(tile_keys, ks, sizeof *ks, nthreads);
  for (size_t k = 0; k < n; k++) w->start[key[k] + 1]++;
  for (size_t t = 0; t < nt; t++) w->start[t + 1] += w->start[t];
  memcpy(next, w->start, nt * sizeof *next);
  for (size_t b = 0; b < nt; b++)
    while (next[b] < w->start[b + 1]) {
      size_t k = key[next[b]];
      if (k == b) {
        next[b]++;
        continue;
      }
      g2g_point s = p[next[k]];
      p[next[k]] = p[next[b]];
      p[next[b]] = s;
      key[next[b]] = key[next[k]];
      next[k]++;
    }
  free(next);
  free(key);
  return 0;
}

static double cross3(double ox, double oy, double ax, double ay, double bx, double by) {
  return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox);
}

/* (x, y) lies inside the convex hull by more than the tolerance. */
static int inside_hull(const tiling *w, double x, double y) {
  for (size_t k = 0; k + 1 < w->nhull; k++) {
    const g2g_point *a = &w->hull[k], *b = &w->hull[k + 1];
    double l = hypot(b->x - a->x, b->y - a->y);
    if (!(cross3(a->x, a->y, b->x, b->y, x, y) > w->tol * l)) return 0;
  }
  return w->nhull >= 4;
}

/* The edge p-q lies along an edge of the convex hull. */
static int on_hull(const tiling *w, const g2g_point *p, const g2g_point *q) {
  for (size_t k = 0; k + 1 < w->nhull; k++) {
    const g2g_point *a = &w->hull[k], *b = &w->hull[k + 1];
    double ex = b->x - a->x, ey = b->y - a->y, l = hypot(ex, ey);
    if (!(l > 0)) continue;
    const g2g_point *e[2] = {p, q};
    int on = 1;
    for (int c = 0; c < 2 && on; c++) {
      double u = ((e[c]->x - a->x) * ex + (e[c]->y - a->y) * ey) / l;
      on = fabs(cross3(a->x, a->y, b->x, b->y, e[c]->x, e[c]->y)) <= w->tol * l &&
           u >= -w->tol && u <= l + w->tol;
    }
    if (on) return 1;
  }
  return 0;
}

/* --- one run ------------------------------------------------------------------ */

/* What one run of a tile holds: its region, its points, their triangles. */
typedef struct {
  const tiling *w;
  size_t tile, ti, tj;
  double lx, hx, ly, hy; /* the region (open sides: the box's) */
  int last;
  g2g_mesh lm;           /* the region's points and Qhull's triangles */
  g2g_topology t;        /* all of them, connected */
  signed char *cert;     /* per triangle: 1 Delaunay for the whole survey, 0 not known, -1 to do */
  unsigned char *keep;   /* per triangle: no edge over the limit */
} run;

static void run_free(run *r) {
  g2g_mesh_free(&r->lm);
  g2g_topology_free(&r->t);
  free(r->cert);
  free(r->keep);
}

static int in_region(const run *r, double x, double y) {
  return x >= r->lx && x <= r->hx && y >= r->ly && y <= r->hy;
}

/* Triangle i's circumcircle holds no point of the survey that the run did
 * not see (its part within the box lies in the region, or the points of
 * the tiles it covers are searched). */
static int certify(run *r, size_t i) {
  if (r->cert[i] >= 0) return r->cert[i];
  const tiling *w = r->w;
  const g2g_point *a = &r->lm.pts[r->t.tri[i][0]], *b = &r->lm.pts[r->t.tri[i][1]],
                  *c = &r->lm.pts[r->t.tri[i][2]];
  double bx = b->x - a->x, by = b->y - a->y, cx = c->x - a->x, cy = c->y - a->y;
  double det = 2 * (bx * cy - by * cx);
  int ok = 0;
  if (fabs(det) > 0) {
    double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    double ux = (cy * b2 - by * c2) / det, uy = (bx * c2 - cx * b2) / det;
    double ox = a->x + ux, oy = a->y + uy, rad = hypot(ux, uy) * (1 + 1e-9);
    /* The circle's part within the box, as a box (the lens of delaunay.c). */
    double ylo = fmax(oy - rad, w->y0), yhi = fmin(oy + rad, w->y1);
    double dy = oy < ylo ? ylo - oy : oy > yhi ? oy - yhi : 0;
    double hw = sqrt(fmax(rad * rad - dy * dy, 0));
    double xlo = fmax(ox - hw, w->x0), xhi = fmin(ox + hw, w->x1);
    if (ylo > yhi || xlo > xhi) {
      ok = 1; /* it misses the box: no point is in it */
    } else {
      double dx = ox < xlo ? xlo - ox : ox > xhi ? ox - xhi : 0;
      double hh = sqrt(fmax(rad * rad - dx * dx, 0));
      ylo = fmax(oy - hh, w->y0);
      yhi = fmin(oy + hh, w->y1);
      ok = 1;
      if (!(xlo >= r->lx && xhi <= r->hx && ylo >= r->ly && yhi <= r->hy)) {
        double r2 = rad * rad * (1 - 1e-12) / ((1 + 1e-9) * (1 + 1e-9)); /* on it is not in it */
        size_t i0 = tile_of(xlo, w->x0, w->tw, w->tx), i1 = tile_of(xhi, w->x0, w->tw, w->tx);
        size_t j0 = tile_of(ylo, w->y0, w->th, w->ty), j1 = tile_of(yhi, w->y0, w->th, w->ty);
        for (size_t j = j0; j <= j1 && ok; j++)
          for (size_t ii = i0; ii <= i1 && ok; ii++) {
            double tx0 = w->x0 + (double)ii * w->tw, ty0 = w->y0 + (double)j * w->th;
            double ddx = fmax(fmax(tx0 - ox, ox - (tx0 + w->tw)), 0);
            double ddy = fmax(fmax(ty0 - oy, oy - (ty0 + w->th)), 0);
            if (ddx * ddx + ddy * ddy >= r2) continue; /* the tile is outside the circle */
            size_t t = j * w->tx + ii;
            for (size_t s = w->start[t]; s < w->start[t + 1] && ok; s++) {
              const g2g_point *p = &w->m->pts[s];
              if (in_region(r, p->x, p->y)) continue;
              double ex = p->x - ox, ey = p->y - oy;
              ok = ex * ex + ey * ey >= r2;
            }
          }
      }
    }
  }
  r->cert[i] = (signed char)ok;
  return ok;
}

/* The run's points and triangles. 0, 1: too few points, -1 on failure. */
static int run_triangulate(run *r, char *err, size_t errsize) {
  const tiling *w = r->w;
  size_t i0 = tile_of(r->lx, w->x0, w->tw, w->tx), i1 = tile_of(r->hx, w->x0, w->tw, w->tx);
  size_t j0 = tile_of(r->ly, w->y0, w->th, w->ty), j1 = tile_of(r->hy, w->y0, w->th, w->ty);
  size_t cap = 0;
  for (size_t j = j0; j <= j1; j++) cap += w->start[j * w->tx + i1 + 1] - w->start[j * w->tx + i0];
  g2g_mesh_init(&r->lm);
  r->lm.pts = malloc((cap ? cap : 1) * sizeof *r->lm.pts);
  double *xy = malloc((cap ? cap : 1) * 2 * sizeof *xy);
  if (!r->lm.pts || !xy) {
    free(xy);
    snprintf(err, errsize, "out of memory for a tile");
    return -1;
  }
  r->lm.cap_pts = cap ? cap : 1;
  size_t n = 0;
  for (size_t j = j0; j <= j1; j++)
    for (size_t s = w->start[j * w->tx + i0]; s < w->start[j * w->tx + i1 + 1]; s++) {
      const g2g_point *p = &w->m->pts[s];
      if (!in_region(r, p->x, p->y)) continue;
      r->lm.pts[n] = *p;
      xy[2 * n] = p->x;
      xy[2 * n + 1] = p->y;
      n++;
    }
  r->lm.npts = n;
  if (n < 3) {
    free(xy);
    return 1;
  }
  uint32_t(*tri)[3];
  size_t ntri;
  int rc = g2g_qhull_delaunay(xy, n, &tri, &ntri, err, errsize);
  free(xy);
  if (rc) return -1;
  r->lm.tri = tri;
  r->lm.ntri = r->lm.cap_tri = ntri;
  g2g_diag quiet = {.quiet = 1};
  if (g2g_topology_build(&r->lm, &r->t, &quiet)) {
    snprintf(err, errsize, "out of memory for a tile");
    return -1;
  }
  r->cert = malloc((r->t.ntri ? r->t.ntri : 1) * sizeof *r->cert);
  r->keep = malloc(r->t.ntri ? r->t.ntri : 1);
  if (!r->cert || !r->keep) {
    snprintf(err, errsize, "out of memory for a tile");
    return -1;
  }
  double lim2 = w->max_edge > 0 ? w->max_edge * w->max_edge : INFINITY;
  for (size_t i = 0; i < r->t.ntri; i++) {
    r->cert[i] = -1;
    int ok = 1;
    for (int c = 0; c < 3 && ok; c++) {
      const g2g_point *a = &r->lm.pts[r->t.tri[i][c]], *b = &r->lm.pts[r->t.tri[i][(c + 1) % 3]];
      ok = (b->x - a->x) * (b->x - a->x) + (b->y - a->y) * (b->y - a->y) <= lim2;
    }
    r->keep[i] = (unsigned char)ok;
  }
  return 0;
}

/* (x, y) lies further than the edge limit inside the region: then every
 * kept triangle of the whole survey that holds it, or has it as a vertex,
 * has its vertices in the region, so it is one of the run's (its empty
 * circle is empty of the run's points too). So a kept triangle there that
 * the run does not have is none of the survey's, and what the run drops
 * there does not hide a kept one. */
static int deep(const run *r, double x, double y) {
  double m = r->w->max_edge;
  return m > 0 && x - r->lx > m && r->hx - x > m && y - r->ly > m && r->hy - y > m;
}

/* Vertex v's kept star is the whole survey's. Deep in the region: its
 * kept triangles certified. Elsewhere: every triangle around it
 * certified, and closed around it, or open only along the hull. */
static int star_whole(run *r, uint32_t v) {
  int d = deep(r, r->lm.pts[v].x, r->lm.pts[v].y);
  for (size_t s = r->t.vt_start[v]; s < r->t.vt_start[v + 1]; s++) {
    uint32_t i = r->t.vt_list[s];
    if (d && !r->keep[i]) continue;
    if (!certify(r, i)) return 0;
    if (d) continue;
    for (int c = 0; c < 3; c++) {
      if (r->t.tri[i][c] == v || r->t.nbr[i][c] >= 0) continue; /* the edge opposite v, or inside */
      const g2g_point *p = &r->lm.pts[r->t.tri[i][(c + 1) % 3]], *q = &r->lm.pts[r->t.tri[i][(c + 2) % 3]];
      if (!on_hull(r->w, p, q)) return 0;
    }
  }
  return 1;
}

/* The barycentric coordinates of (x, y) in triangle i are all >= -EPS_IN. */
static int holds(const run *r, size_t i, double x, double y) {
  const g2g_point *a = &r->lm.pts[r->t.tri[i][0]], *b = &r->lm.pts[r->t.tri[i][1]],
                  *c = &r->lm.pts[r->t.tri[i][2]];
  double det = (b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x);
  if (!(det > 0)) return 0;
  double l1 = cross3(b->x, b->y, c->x, c->y, x, y) / det, l2 = cross3(c->x, c->y, a->x, a->y, x, y) / det;
  double l3 = 1 - l1 - l2;
  return l1 >= -EPS_IN && l2 >= -EPS_IN && l3 >= -EPS_IN;
}

static int tri_before(const run *r, size_t i, size_t j) {
  const g2g_point *a[3], *b[3];
  for (int c = 0; c < 3; c++) {
    a[c] = &r->lm.pts[r->t.tri[i][c]];
    b[c] = &r->lm.pts[r->t.tri[j][c]];
  }
  return g2g_triangle_before(a, b);
}

/* The node range [i0, i1] x [j0, j1] of the points' box [lx, hx] x [ly, hy],
 * clipped to the tile's nodes' box; 0 if empty. */
static int nodes_in(const g2g_grid *g, double lx, double hx, double ly, double hy, const size_t c[4],
                    size_t *i0, size_t *i1, size_t *j0, size_t *j1) {
  double a = fmax(ceil(lx / g->dx - 1e-9), (double)c[0]), b = fmin(floor(hx / g->dx + 1e-9), (double)c[1]);
  double e = fmax(ceil(ly / g->dy - 1e-9), (double)c[2]), f = fmin(floor(hy / g->dy + 1e-9), (double)c[3]);
  if (!(a <= b && e <= f)) return 0;
  *i0 = (size_t)a;
  *i1 = (size_t)b;
  *j0 = (size_t)e;
  *j1 = (size_t)f;
  return 1;
}

/* The tile's nodes lie in [c0, c1] x [c2, c3] (and are those of that box
 * whose tile this is). 0 when it has none. */
static int tile_nodes(const tiling *w, size_t t, size_t c[4]) {
  const g2g_grid *g = w->g;
  size_t ti = t % w->tx, tj = t / w->tx;
  double lo[2], hi[2];
  lo[0] = ti == 0 ? 0 : floor((w->x0 + (double)ti * w->tw) / g->dx) - 1;
  hi[0] = ti + 1 == w->tx ? (double)(g->nx - 1) : ceil((w->x0 + (double)(ti + 1) * w->tw) / g->dx) + 1;
  lo[1] = tj == 0 ? 0 : floor((w->y0 + (double)tj * w->th) / g->dy) - 1;
  hi[1] = tj + 1 == w->ty ? (double)(g->ny - 1) : ceil((w->y0 + (double)(tj + 1) * w->th) / g->dy) + 1;
  double n[2] = {(double)(g->nx - 1), (double)(g->ny - 1)};
  for (int k = 0; k < 2; k++) {
    lo[k] = fmax(lo[k], 0);
    hi[k] = fmin(hi[k], n[k]);
    if (lo[k] > hi[k]) return 0;
    c[2 * k] = (size_t)lo[k];
    c[2 * k + 1] = (size_t)hi[k];
  }
  return 1;
}

/* One run of tile t with the given margin. 0 done, 1 to be done wider,
 * -1 on failure (err). */
static int tile_run(tiling *w, size_t t, double margin, int last, tile_stats *st, seg_list *segs,
                    char *err, size_t errsize) {
  run r;
  memset(&r, 0, sizeof r);
  r.w = w;
  r.tile = t;
  r.ti = t % w->tx;
  r.tj = t / w->tx;
  r.last = last;
  r.lx = r.ti == 0 ? -INFINITY : w->x0 + (double)r.ti * w->tw - margin;
  r.hx = r.ti + 1 == w->tx ? INFINITY : w->x0 + (double)(r.ti + 1) * w->tw + margin;
  r.ly = r.tj == 0 ? -INFINITY : w->y0 + (double)r.tj * w->th - margin;
  r.hy = r.tj + 1 == w->ty ? INFINITY : w->y0 + (double)(r.tj + 1) * w->th + margin;
  const g2g_grid *g = w->g;
  size_t c[4] = {0, 0, 0, 0};
  int has_nodes = tile_nodes(w, t, c);
  size_t cw = has_nodes ? c[1] - c[0] + 1 : 0, ch = has_nodes ? c[3] - c[2] + 1 : 0, cn = cw * ch;
  int32_t *claim = NULL;
  unsigned char *depth = NULL, *need = NULL;
  int32_t *kmap = NULL;
  double *gx = NULL, *gy = NULL;
  g2g_mesh km;
  g2g_mesh_init(&km);
  g2g_topology kt;
  memset(&kt, 0, sizeof kt);
  uint32_t *bnd = NULL; /* boundary edges: triangle * 3 + edge */
  size_t nbnd = 0, capbnd = 0;
  int rc = run_triangulate(&r, err, errsize);
  if (rc < 0) goto done;
  if (rc == 1) {
    /* Too few points to triangulate: none of the tile's nodes is inside
     * a triangle, which is right only if they are all outside the hull. */
    rc = 0;
    if (!last && has_nodes)
      for (size_t j = c[2]; j <= c[3] && !rc; j++)
        for (size_t i = c[0]; i <= c[1] && !rc; i++)
          if (tile_index(w, (double)i * g->dx, (double)j * g->dy) == t &&
              inside_hull(w, (double)i * g->dx, (double)j * g->dy))
            rc = 1;
    goto done;
  }
  size_t nt = r.t.ntri, nv = r.lm.npts;
  claim = malloc((cn ? cn : 1) * sizeof *claim);
  depth = malloc(nv);
  kmap = malloc((nt ? nt : 1) * sizeof *kmap);
  if (!claim || !depth || !kmap) goto oom;
  for (size_t k = 0; k < cn; k++) claim[k] = -1;
  memset(depth, 0xff, nv);
  /* Nodes: kept triangles first, so that a node on the edge between a
   * kept and a dropped one is inside, as when the dropped ones are gone. */
  for (int pass = 0; pass < 2 && has_nodes; pass++)
    for (size_t i = 0; i < nt; i++) {
      if (r.keep[i] != (pass == 0)) continue;
      double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
      for (int k = 0; k < 3; k++) {
        const g2g_point *p = &r.lm.pts[r.t.tri[i][k]];
        lx = fmin(lx, p->x);
        hx = fmax(hx, p->x);
        ly = fmin(ly, p->y);
        hy = fmax(hy, p->y);
      }
      size_t i0, i1, j0, j1;
      if (!nodes_in(g, lx, hx, ly, hy, c, &i0, &i1, &j0, &j1)) continue;
      for (size_t j = j0; j <= j1; j++)
        for (size_t ii = i0; ii <= i1; ii++) {
          size_t k = (j - c[2]) * cw + (ii - c[0]);
          double x = (double)ii * g->dx, y = (double)j * g->dy;
          if (!holds(&r, i, x, y) || tile_index(w, x, y) != t) continue;
          if (claim[k] >= 0 && (pass == 1 || !tri_before(&r, i, (size_t)claim[k]))) continue;
          if (!(pass == 1 && deep(&r, x, y)) && !certify(&r, i) && !last) {
            rc = 1;
            goto done;
          }
          claim[k] = (int32_t)i;
        }
    }
  /* Nodes that no triangle holds must be outside the hull. */
  if (!last)
    for (size_t j = 0; j < ch; j++)
      for (size_t i = 0; i < cw; i++) {
        double x = (double)(c[0] + i) * g->dx, y = (double)(c[2] + j) * g->dy;
        if (claim[j * cw + i] < 0 && tile_index(w, x, y) == t && !deep(&r, x, y) &&
            inside_hull(w, x, y)) {
          rc = 1;
          goto done;
        }
      }
  /* The triangles used: those that give a node, and those with an edge of
   * the boundary whose midpoint is in the tile (each edge has one tile). */
  for (size_t k = 0; k < cn; k++)
    if (claim[k] >= 0 && r.keep[claim[k]])
      for (int v = 0; v < 3; v++) depth[r.t.tri[claim[k]][v]] = 0;
  for (size_t i = 0; i < nt; i++) {
    const g2g_point *p0 = &r.lm.pts[r.t.tri[i][0]], *p1 = &r.lm.pts[r.t.tri[i][1]],
                    *p2 = &r.lm.pts[r.t.tri[i][2]];
    double cx = (p0->x + p1->x + p2->x) / 3, cy = (p0->y + p1->y + p2->y) / 3;
    if (tile_index(w, cx, cy) == t) {
      if (r.keep[i]) st->triangles++;
      else st->dropped++;
    }
    if (!r.keep[i]) continue;
    for (int e = 0; e < 3; e++) {
      const g2g_point *p = &r.lm.pts[r.t.tri[i][(e + 1) % 3]], *q = &r.lm.pts[r.t.tri[i][(e + 2) % 3]];
      if (tile_index(w, 0.5 * (p->x + q->x), 0.5 * (p->y + q->y)) != t) continue;
      int32_t nb = r.t.nbr[i][e];
      int boundary;
      if (!certify(&r, i) && !last) {
        rc = 1;
        goto done;
      }
      int d = deep(&r, p->x, p->y) && deep(&r, q->x, q->y);
      if (nb >= 0) {
        if (!(d && !r.keep[nb]) && !certify(&r, (size_t)nb) && !last) {
          rc = 1;
          goto done;
        }
        boundary = !r.keep[nb];
      } else {
        if (!last && !d && !on_hull(w, p, q)) {
          rc = 1;
          goto done;
        }
        boundary = 1;
      }
      if (!boundary) continue;
      if (nbnd == capbnd) {
        capbnd = capbnd ? 2 * capbnd : 64;
        void *q2 = realloc(bnd, capbnd * sizeof *bnd);
        if (!q2) goto oom;
        bnd = q2;
      }
      bnd[nbnd++] = (uint32_t)(i * 3 + (size_t)e);
      for (int v = 0; v < 3; v++) depth[r.t.tri[i][v]] = 0;
    }
  }
  /* Two rings out from the vertices used (Clough-Tocher), each with its
   * whole star; the kept triangles of those stars are the tile's mesh. */
  int cubic = w->method == G2G_CLOUGH_TOCHER;
  for (unsigned char dd = 0; dd < (cubic ? 3 : 1); dd++)
    for (uint32_t v = 0; v < nv; v++) {
      if (depth[v] != dd) continue;
      if (cubic && !star_whole(&r, v) && !last) {
        rc = 1;
        goto done;
      }
      if (dd == 2 || !cubic) continue;
      for (size_t s = r.t.vt_start[v]; s < r.t.vt_start[v + 1]; s++) {
        uint32_t i = r.t.vt_list[s];
        if (!r.keep[i]) continue;
        for (int k = 0; k < 3; k++)
          if (depth[r.t.tri[i][k]] > dd + 1) depth[r.t.tri[i][k]] = (unsigned char)(dd + 1);
      }
    }
  km.pts = r.lm.pts; /* borrowed */
  km.npts = nv;
  for (size_t i = 0; i < nt; i++) {
    kmap[i] = -1;
    if (!r.keep[i]) continue;
    int in = 0;
    for (int k = 0; k < 3; k++) in |= depth[r.t.tri[i][k]] <= (cubic ? 2 : 0);
    if (!cubic) { /* linear: only the triangles used, all three vertices at 0 */
      in = depth[r.t.tri[i][0]] == 0 && depth[r.t.tri[i][1]] == 0 && depth[r.t.tri[i][2]] == 0;
    }
    if (!in) continue;
    kmap[i] = (int32_t)km.ntri;
    if (g2g_mesh_add_tri(&km, r.t.tri[i][0], r.t.tri[i][1], r.t.tri[i][2], -1)) goto oom;
  }
  g2g_diag quiet = {.quiet = 1};
  if (g2g_topology_build(&km, &kt, &quiet)) goto oom;
  if (kt.ntri != km.ntri) { /* cannot happen: these had area in r.t */
    snprintf(err, errsize, "a tile's triangles lost their area");
    rc = -1;
    goto done;
  }
  if (cubic) {
    gx = malloc(nv * sizeof *gx);
    gy = malloc(nv * sizeof *gy);
    need = malloc(nv);
    if (!gx || !gy || !need) goto oom;
    for (size_t v = 0; v < nv; v++) need[v] = depth[v] <= 1;
    g2g_diag dg = {.quiet = 1};
    if (g2g_gradients(&km, &kt, need, gx, gy, &dg)) goto oom;
    if (!isinf(w->overshoot)) {
      for (size_t v = 0; v < nv; v++) need[v] = depth[v] == 0;
      if (g2g_limit_gradients_near(&km, &kt, w->overshoot, gx, gy, need, &st->limits, &dg)) goto oom;
    }
  }
  /* The nodes, and the boundary edges. */
  for (size_t j = 0; j < ch; j++)
    for (size_t i = 0; i < cw; i++) {
      int32_t tri = claim[j * cw + i];
      if (tri < 0 || !r.keep[tri]) continue;
      g2g_patch p;
      if (g2g_triangle_patch(&km, &kt, gx, gy, w->method, (size_t)kmap[tri], &p)) continue;
      size_t gi = c[0] + i, gj = c[2] + j, k = gj * g->nx + gi;
      double b[3];
      g2g_patch_bary(&p, (double)gi * g->dx, (double)gj * g->dy, b);
      g2g_patch_eval(&p, b, &w->g->z[k], &w->g->dzdx[k], &w->g->dzdy[k]);
      w->g->mu[k] = g2g_triangle_mu(&km, &kt, (size_t)kmap[tri], b, w->o->mu_default);
      w->g->owner[k] = (int32_t)t;
    }
  for (size_t k = 0; k < nbnd; k++) {
    if (segs->n == segs->cap) {
      size_t cap2 = segs->cap ? 2 * segs->cap : 64;
      void *q2 = realloc(segs->s, cap2 * sizeof *segs->s);
      if (!q2) goto oom;
      segs->s = q2;
      segs->cap = cap2;
    }
    if (g2g_fill_segment(&km, &kt, gx, gy, w->method, (size_t)kmap[bnd[k] / 3], (int)(bnd[k] % 3),
                         &segs->s[segs->n]) == 0)
      segs->n++;
  }
  st->uncertain = last;
  rc = 0;
  goto done;
oom:
  snprintf(err, errsize, "out of memory for a tile");
  rc = -1;
done:
  km.pts = NULL;
  g2g_mesh_free(&km);
  g2g_topology_free(&kt);
  run_free(&r);
  free(claim);
  free(depth);
  free(need);
  free(kmap);
  free(gx);
  free(gy);
  free(bnd);
  return rc;
}

/* Tile t, its margin doubled until it holds. 0, or -1 on failure. */
static int do_tile(tiling *w, size_t t, char *err, size_t errsize) {
  tile_stats *st = &w->stats[t];
  double margin = w->margin0;
  for (int attempt = 0;; attempt++, margin *= 1.5) {
    memset(st, 0, sizeof *st);
    st->runs = (size_t)attempt + 1;
    w->segs[t].n = 0;
    int rc = tile_run(w, t, margin, attempt + 1 == MAX_ATTEMPTS, st, &w->segs[t], err, errsize);
    if (rc <= 0) {
      st->runs = (size_t)attempt + 1;
      if (rc == 0 && attempt + 1 < MAX_ATTEMPTS) st->uncertain = 0;
      return rc;
    }
  }
}

static void *worker(void *arg) {
  tiling *w = arg;
  char err[256];
  size_t nt = w->tx * w->ty;
  for (;;) {
    pthread_mutex_lock(&w->lock);
    size_t t = w->error ? nt : w->next++;
    pthread_mutex_unlock(&w->lock);
    if (t >= nt) return NULL;
    int rc = do_tile(w, t, err, sizeof err);
    pthread_mutex_lock(&w->lock);
    if (rc < 0 && !w->error) {
      w->error = 1;
      snprintf(w->err, sizeof w->err, "%s", err);
    }
    w->done++;
    if (w->o->progress) w->o->progress(w->o->user, (double)w->done / (double)nt);
    pthread_mutex_unlock(&w->lock);
  }
}

static int cmp_float(const void *a, const void *b) {
  float x = *(const float *)a, y = *(const float *)b;
  return (x > y) - (x < y);
}

/* The edges of the triangles whose centroid lies in sample tile t, from
 * a run with the first margin (as edge_limit.c takes them). */
typedef struct {
  tiling *w;
  size_t first, step, nt, every; /* samples first, first + every, ... */
  float **len;                   /* per sample */
  size_t *n;
  int failed;
  char err[256];
} spacing_share;

static void *sample_edges(void *arg) {
  spacing_share *sh = arg;
  tiling *w = sh->w;
  for (size_t k = sh->first, t = sh->step / 2 + k * sh->step; t < sh->nt && !sh->failed;
       k += sh->every, t = sh->step / 2 + k * sh->step) {
    run r;
    memset(&r, 0, sizeof r);
    r.w = w;
    r.ti = t % w->tx;
    r.tj = t / w->tx;
    r.lx = w->x0 + (double)r.ti * w->tw - w->margin0;
    r.hx = w->x0 + (double)(r.ti + 1) * w->tw + w->margin0;
    r.ly = w->y0 + (double)r.tj * w->th - w->margin0;
    r.hy = w->y0 + (double)(r.tj + 1) * w->th + w->margin0;
    int rc = run_triangulate(&r, sh->err, sizeof sh->err);
    size_t n = 0, cap = 0;
    float *len = NULL;
    for (size_t i = 0; rc == 0 && i < r.t.ntri; i++) {
      const g2g_point *p[3];
      for (int c = 0; c < 3; c++) p[c] = &r.lm.pts[r.t.tri[i][c]];
      if (tile_index(w, (p[0]->x + p[1]->x + p[2]->x) / 3, (p[0]->y + p[1]->y + p[2]->y) / 3) != t)
        continue;
      if (n + 3 > cap) {
        cap = cap ? 2 * cap : 4096;
        void *q = realloc(len, cap * sizeof *len);
        if (!q) {
          snprintf(sh->err, sizeof sh->err, "out of memory for the spacing");
          rc = -1;
          break;
        }
        len = q;
      }
      for (int c = 0; c < 3; c++)
        len[n++] = (float)hypot(p[(c + 1) % 3]->x - p[c]->x, p[(c + 1) % 3]->y - p[c]->y);
    }
    run_free(&r);
    sh->len[k] = len;
    sh->n[k] = n;
    if (rc < 0) sh->failed = 1;
  }
  return NULL;
}

/* The survey's spacing as edge_limit.c takes it (the upper quartile of
 * the Delaunay edges' lengths), from the triangles whose centroid lies in
 * one of SPACING_TILES tiles spread over the survey, triangulated on
 * every processor. -1 on failure. */
static double sample_spacing(tiling *w, char *err, size_t errsize) {
  size_t nt = w->tx * w->ty, step = nt / SPACING_TILES + 1, ns = 0, n = 0;
  for (size_t t = step / 2; t < nt; t += step) ns++;
  float **len = calloc(ns ? ns : 1, sizeof *len);
  size_t *cnt = calloc(ns ? ns : 1, sizeof *cnt);
  double spacing = -1;
  int nthreads = g2g_thread_count();
  spacing_share sh[G2G_MAX_THREADS];
  if (!len || !cnt) {
    snprintf(err, errsize, "out of memory for the spacing");
    goto done;
  }
  for (int k = 0; k < nthreads; k++) {
    sh[k] = (spacing_share){w, (size_t)k, step, nt, (size_t)nthreads, len, cnt, 0, ""};
  }
  g2g_on_threads(sample_edges, sh, sizeof *sh, nthreads);
  for (int k = 0; k < nthreads; k++)
    if (sh[k].failed) {
      snprintf(err, errsize, "%s", sh[k].err);
      goto done;
    }
  /* The samples' lengths one after another, sorted. */
  for (size_t k = 0; k < ns; k++) n += cnt[k];
  float *all = malloc((n ? n : 1) * sizeof *all);
  if (!all) {
    snprintf(err, errsize, "out of memory for the spacing");
    goto done;
  }
  for (size_t k = 0, o = 0; k < ns; k++) {
    if (cnt[k]) memcpy(all + o, len[k], cnt[k] * sizeof *all);
    o += cnt[k];
  }
  spacing = 0;
  if (n) {
    qsort(all, n, sizeof *all, cmp_float);
    spacing = all[(n - 1) * 3 / 4];
  }
  free(all);
done:
  for (size_t k = 0; len && k < ns; k++) free(len[k]);
  free(len);
  free(cnt);
  return spacing;
}

int g2g_tiled(g2g_mesh *m, const g2g_options *o, int method, double overshoot, g2g_grid *g,
              g2g_tiled_result *res, g2g_diag *d) {
  memset(res, 0, sizeof *res);
  tiling w;
  memset(&w, 0, sizeof w);
  w.m = m;
  w.o = o;
  w.g = g;
  w.method = method;
  w.overshoot = overshoot;
  g2g_tile_layout lay;
  if (g2g_tile_layout_of(m, TILE_POINTS, &lay)) return g2g_fail(d, "the survey's points lie on a line");
  const double W = lay.W, H = lay.H;
  w.x0 = lay.x0, w.y0 = lay.y0, w.x1 = lay.x1, w.y1 = lay.y1;
  w.tw = lay.tw, w.th = lay.th, w.tx = lay.tx, w.ty = lay.ty;
  w.margin0 = MARGIN_SPACINGS * sqrt(W * H / (double)m->npts);
  w.tol = 1e-9 * fmax(W, H);
  size_t nt = w.tx * w.ty;
  int rc = -1;
  char err[256];
  if (bucket(&w)) goto oom;
  w.hull = g2g_convex_hull(m, &w.nhull);
  w.segs = calloc(nt, sizeof *w.segs);
  w.stats = calloc(nt, sizeof *w.stats);
  if (!w.hull || !w.segs || !w.stats) goto oom;
  res->tiles = nt;
  res->spacing = 0;
  res->max_edge = 0;
  if (o->max_edge >= 0) {
    if (o->max_edge > 0) {
      res->max_edge = o->max_edge;
    } else {
      res->spacing = sample_spacing(&w, err, sizeof err);
      if (res->spacing < 0) {
        g2g_fail(d, "%s", err);
        goto done;
      }
      res->max_edge = G2G_MAX_EDGE_SPACINGS * res->spacing;
    }
  }
  w.max_edge = res->max_edge;
  pthread_mutex_init(&w.lock, NULL);
  int nthreads = g2g_thread_count();
  g2g_on_threads(worker, &w, 0, nthreads);
  pthread_mutex_destroy(&w.lock);
  if (w.error) {
    g2g_fail(d, "%s", w.err);
    goto done;
  }
  size_t ns = 0;
  for (size_t t = 0; t < nt; t++) {
    const tile_stats *st = &w.stats[t];
    res->triangles += st->triangles;
    res->long_dropped += st->dropped;
    res->runs += st->runs;
    res->uncertain += (size_t)st->uncertain;
    res->limits.vertices += st->limits.vertices;
    res->limits.limited += st->limits.limited;
    res->limits.linear += st->limits.linear;
    ns += w.segs[t].n;
  }
  size_t outside = 0;
  for (size_t k = 0; k < g->nx * g->ny; k++) outside += g->owner[k] < 0;
  g->outside = outside;
  /* The boundary in tile order, for the fill (g2g_tiled_fill). */
  res->segs = malloc((ns ? ns : 1) * sizeof *res->segs);
  if (!res->segs) goto oom;
  for (size_t t = 0; t < nt; t++) {
    memcpy(res->segs + res->nsegs, w.segs[t].s, w.segs[t].n * sizeof *res->segs);
    res->nsegs += w.segs[t].n;
  }
  rc = 0;
  goto done;
oom:
  g2g_fail(d, "out of memory for the tiles");
done:
  if (w.segs)
    for (size_t t = 0; t < nt; t++) free(w.segs[t].s);
  free(w.segs);
  free(w.stats);
  free(w.hull);
  free(w.start);
  return rc;
}

void g2g_tiled_result_free(g2g_tiled_result *r) {
  free(r->segs);
  memset(r, 0, sizeof *r);
}
