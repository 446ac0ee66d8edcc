/* The Delaunay triangulation of the survey's plan positions, by Qhull
 * (reentrant libqhull_r): the lower hull of the points lifted onto a
 * paraboloid. Options as scipy.spatial.Delaunay uses them: Qbb scales the
 * lifted coordinate, Qc keeps coplanar points, Qz adds a point at infinity
 * for cospherical input (a regular grid), Q12 allows wide facets from
 * such input, Qt triangulates the non-simplicial facets. Q5 skips Qhull's
 * final check of the outer planes (qh_check_maxout: every point tested
 * against its facet again, for the planes' offsets), which nothing here
 * reads: the facets are the same, in 2.5 % fewer instructions. Qhull's
 * messages are caught so that a failure is one line.
 *
 * Qhull's time per point grows with the input (4 us a point at 5000
 * points, 13 us at 10^6 here: the caches), so a large survey is cut into
 * tiles of about TILE_POINTS points, each triangulated with its neighbours
 * out to a margin, on two threads or more. A tile keeps a triangle when the
 * triangle's circumcentre lies in the tile and its circumcircle (within
 * the survey's box) lies inside what the tile triangulated: then no point
 * of the whole survey is inside the circle, so the triangle is Delaunay
 * for the whole survey, and every triangle is kept by exactly one tile
 * (a sliver whose circumcentre lies far from it, by the nearest tile
 * that sees its vertices). A
 * triangle whose circle reaches beyond the run is certified by searching
 * the points of the tiles it covers that the run did not see; a tile with
 * a triangle that fails is redone with a doubled margin.
 * The union is checked (its area is the convex hull's and its boundary is
 * the hull's perimeter, so there is no gap and no overlap); if anything is
 * off, the whole survey goes to one Qhull run instead, which costs time,
 * not correctness. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libqhull_r/qhull_ra.h>

#include "g2g_interp.h"

#define TILE_POINTS 3000
#define TILED_FROM 40000 /* below this one Qhull run is as fast */
#define HULL_BAND 4 /* the hull band's width, in first margins */

/* A growing list of triangles (global vertex ids). */
typedef struct {
  uint32_t (*t)[3];
  size_t n, cap;
} tri_list;

static int tri_push(tri_list *l, uint32_t a, uint32_t b, uint32_t c) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 1024;
    void *q = realloc(l->t, cap * sizeof *l->t);
    if (!q) return -1;
    l->t = q;
    l->cap = cap;
  }
  l->t[l->n][0] = a;
  l->t[l->n][1] = b;
  l->t[l->n][2] = c;
  l->n++;
  return 0;
}

/* What a triangle from a Qhull run is told to. keep(): 1 keep, 0 drop,
 * -1 uncertified (the run must be redone wider). */
typedef int (*tri_filter)(void *user, const uint32_t v[3]);

/* qh_new_qhull without its output step. That step, qh_prepare_output,
 * walks every facet three times more: to triangulate the non-simplicial
 * ones (Qt), and twice to mark the "good" ones against the Delaunay
 * thresholds (qh_findgood_all), which nothing here reads. On a survey's
 * random points every facet is simplicial and the triangulation would only
 * walk; collect asks for it when a lower facet is not. Each walk misses
 * the cache at every facet. 0, or Qhull's exit code. */
static int build_hull(qhT *qh, coordT *xy, int n, FILE *errfile) {
  qh_memcheck(qh); /* qh_zero did qh_meminit */
  qh_initqhull_start(qh, NULL, NULL, errfile);
  int exitcode = setjmp(qh->errexit);
  if (!exitcode) {
    char options[] = "qhull d Qbb Qc Qz Q12 Qt Q5";
    qh->NOerrexit = False;
    qh_initflags(qh, options);
    qh->PROJECTdelaunay = True; /* as qh_new_qhull sets it for 'd' */
    qh_init_B(qh, xy, n, 2, False);
    qh_qhull(qh);
    qh_check_output(qh);
  }
  qh->NOerrexit = True;
  return exitcode;
}

/* Qt's triangulation, as qh_prepare_output does it. */
static int triangulate(qhT *qh) {
  int exitcode = setjmp(qh->errexit);
  if (!exitcode) {
    qh->NOerrexit = False;
    qh_triangulate(qh);
  }
  qh->NOerrexit = True;
  return exitcode;
}

/* The lower facets' triangles, as in qhull_run. 2 when a lower facet is
 * not simplicial and the hull is not yet triangulated (nothing kept then
 * counts: the caller triangulates and walks again; the filters only mark
 * their own state, so a second call of one on a triangle is harmless). */
static int collect(qhT *qh, const uint32_t *id, size_t n, tri_filter keep, void *user,
                   tri_list *out, char *err, size_t errsize) {
  facetT *facet;
  vertexT *vertex, **vertexp;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    if (!facet->simplicial && !qh->hasTriangulation) return 2;
    uint32_t v[3];
    int k = 0, bad = 0;
    FOREACHvertex_(facet->vertices) {
      int p = qh_pointid(qh, vertex->point);
      if (k < 3 && p >= 0 && (size_t)p < n) v[k] = id ? id[p] : (uint32_t)p;
      else bad = 1;
      k++;
    }
    if (bad || k != 3) continue;
    int verdict = keep ? keep(user, v) : 1;
    if (verdict < 0) return 1;
    if (verdict && tri_push(out, v[0], v[1], v[2])) {
      snprintf(err, errsize, "out of memory for the triangulation");
      return -1;
    }
  }
  return 0;
}

/* One Qhull run over n points (coordinates xy, global ids id, or the
 * point's own index when id is NULL); triangles the filter keeps go to
 * out. Returns 0, 1 when a triangle was uncertified, -1 on failure. */
static int qhull_run(coordT *xy, const uint32_t *id, size_t n, tri_filter keep, void *user,
                     tri_list *out, char *err, size_t errsize) {
  char *msg = NULL;
  size_t msglen = 0;
  FILE *errfile = open_memstream(&msg, &msglen);
  if (!errfile) {
    snprintf(err, errsize, "cannot set up Qhull's message stream");
    return -1;
  }
  qhT qh_qh;
  qhT *qh = &qh_qh;
  QHULL_LIB_CHECK
  qh_zero(qh, errfile);
  const size_t first = out->n;
  int exitcode = build_hull(qh, xy, (int)n, errfile);
  int rc = exitcode ? -1 : collect(qh, id, n, keep, user, out, err, errsize);
  if (rc == 2) {
    out->n = first;
    exitcode = triangulate(qh);
    rc = exitcode ? -1 : collect(qh, id, n, keep, user, out, err, errsize);
  }
  if (exitcode) {
    fflush(errfile);
    const char *text = msg && *msg ? msg : "unknown error";
    size_t len = strcspn(text, "\n");
    snprintf(err, errsize,
             "Qhull could not triangulate the %zu points (are they all on a line?): %.*s", n,
             (int)(len > 200 ? 200 : len), text);
  }
  int curlong, totlong;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &curlong, &totlong);
  fclose(errfile);
  free(msg);
  return rc;
}

/* --- tiles ------------------------------------------------------------------ */

typedef struct {
  const g2g_mesh *m;
  double x0, y0, x1, y1; /* the survey's box */
  double tw, th;         /* tile size */
  size_t tx, ty;         /* tiles across and up */
  size_t *start;         /* points of tile t: list[start[t] .. start[t+1]) */
  uint32_t *list;
  double margin0;
  tri_list *result; /* one per tile */
  int *failed;      /* per tile: could not be certified */
  unsigned char *band; /* per tile: it met a triangle for the hull band */
  size_t next;      /* the next tile to do */
  pthread_mutex_t lock;
  char err[256];
  int error;
} tiling;

typedef struct {
  const tiling *w;
  size_t tile, ti, tj;
  double lx, hx, ly, hy; /* what this run triangulated (open sides: the box's) */
  int band;              /* it met a triangle for the hull band's run */
} tile_run;

static size_t tile_of(const tiling *w, double v, double o, double size, size_t n) {
  (void)w;
  double f = floor((v - o) / size);
  return f < 0 ? 0 : f >= (double)n ? n - 1 : (size_t)f;
}

/* The tile that keeps a triangle, along one axis: the one holding its
 * circumcentre o, so that the triangles of cocircular points (a regular
 * grid's cells) go together. But the circumcentre of a sliver along the
 * hull lies far from its vertices, often beyond the box, and that tile
 * may never triangulate them; then the tile nearest to it among those
 * whose first run (tile and margin0) holds the vertices [v0, v1]. When no
 * tile's does (the vertices are further apart than a tile and two
 * margins), SIZE_MAX: the hull band's run keeps it (band_keep). */
static size_t owner(const tiling *w, double o, double v0, double v1, double origin, double size,
                    size_t n) {
  size_t c = tile_of(w, o, origin, size, n);
  size_t lo = tile_of(w, v1 - w->margin0, origin, size, n);
  size_t hi = tile_of(w, v0 + w->margin0, origin, size, n);
  if (lo > hi) return SIZE_MAX;
  return c < lo ? lo : c > hi ? hi : c;
}

/* A triangle's circumcircle, and the tiles' verdict on it. */
typedef struct {
  double ox, oy, rad;            /* centre and radius */
  double xlo, xhi, ylo, yhi;     /* the box of its part within the survey's box */
  int inside_box;                /* 0: it misses the box */
  size_t oi, oj;                 /* the owner tile (SIZE_MAX: the band's) */
} circle;

/* 0 if the triangle has no area (the mesh drops it anyway). */
static int circle_of(const tiling *w, const uint32_t v[3], circle *k) {
  const g2g_point *a = &w->m->pts[v[0]], *b = &w->m->pts[v[1]], *c = &w->m->pts[v[2]];
  double bx = b->x - a->x, by = b->y - a->y, cx = c->x - a->x, cy = c->y - a->y;
  double det = 2 * (bx * cy - by * cx);
  double scale = fabs(bx) + fabs(by) + fabs(cx) + fabs(cy);
  if (!(fabs(det) > 1e-12 * scale * scale)) return 0;
  double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  double ux = (cy * b2 - by * c2) / det, uy = (bx * c2 - cx * b2) / det;
  double ox = a->x + ux, oy = a->y + uy, rad = hypot(ux, uy) * (1 + 1e-9);
  k->ox = ox;
  k->oy = oy;
  k->rad = hypot(ux, uy);
  double vx0 = fmin(a->x, fmin(b->x, c->x)), vx1 = fmax(a->x, fmax(b->x, c->x));
  double vy0 = fmin(a->y, fmin(b->y, c->y)), vy1 = fmax(a->y, fmax(b->y, c->y));
  k->oi = owner(w, ox, vx0, vx1, w->x0, w->tw, w->tx);
  k->oj = owner(w, oy, vy0, vy1, w->y0, w->th, w->ty);
  if (k->oi == SIZE_MAX || k->oj == SIZE_MAX) k->oi = k->oj = SIZE_MAX;
  /* The circle within the survey's box (no point lies outside it): its
   * extent across from the band it covers up and down, and back. */
  k->inside_box = 0;
  double ylo = fmax(oy - rad, w->y0), yhi = fmin(oy + rad, w->y1);
  if (ylo > yhi) return 1;
  double dy = oy < ylo ? ylo - oy : oy > yhi ? oy - yhi : 0;
  double hw = sqrt(fmax(rad * rad - dy * dy, 0));
  double xlo = fmax(ox - hw, w->x0), xhi = fmin(ox + hw, w->x1);
  if (xlo > xhi) return 1;
  double dx = ox < xlo ? xlo - ox : ox > xhi ? ox - xhi : 0;
  double hh = sqrt(fmax(rad * rad - dx * dx, 0));
  k->xlo = xlo;
  k->xhi = xhi;
  k->ylo = fmax(oy - hh, w->y0);
  k->yhi = fmin(oy + hh, w->y1);
  k->inside_box = 1;
  return 1;
}

/* No point that the run did not see lies strictly inside the circle
 * (centre ox, oy, radius rad; [xlo, xhi] x [ylo, yhi] holds its part
 * within the survey's box). The circles that reach beyond a run are
 * those of the slivers along a hull with edges much longer than the
 * spacing (a survey whose edges were not walked): big, but their part
 * inside the box is a thin lens, whose few tiles are searched here
 * rather than the whole survey triangulated at once. */
static int circle_is_empty(const tiling *w, const circle *k, const tile_run *r,
                           const unsigned char *seen) {
  size_t i0 = tile_of(w, k->xlo, w->x0, w->tw, w->tx), i1 = tile_of(w, k->xhi, w->x0, w->tw, w->tx);
  size_t j0 = tile_of(w, k->ylo, w->y0, w->th, w->ty), j1 = tile_of(w, k->yhi, w->y0, w->th, w->ty);
  double r2 = k->rad * k->rad * (1 - 1e-12); /* on the circle (cocircular) is not inside */
  for (size_t j = j0; j <= j1; j++)
    for (size_t i = i0; i <= i1; i++) {
      size_t t = j * w->tx + i;
      /* A tile's cell is wholly outside the circle: none of its points. */
      double cx0 = w->x0 + (double)i * w->tw, cy0 = w->y0 + (double)j * w->th;
      double ddx = fmax(fmax(cx0 - k->ox, k->ox - (cx0 + w->tw)), 0);
      double ddy = fmax(fmax(cy0 - k->oy, k->oy - (cy0 + w->th)), 0);
      if (ddx * ddx + ddy * ddy >= r2) continue;
      for (size_t s = w->start[t]; s < w->start[t + 1]; s++) {
        const g2g_point *p = &w->m->pts[w->list[s]];
        if (r ? p->x >= r->lx && p->x <= r->hx && p->y >= r->ly && p->y <= r->hy
              : seen[w->list[s]])
          continue; /* the run had it */
        double dx = p->x - k->ox, dy = p->y - k->oy;
        if (dx * dx + dy * dy < r2) return 0;
      }
    }
  return 1;
}

/* The circumcircle of triangle v, certified against the run's region. */
static int tile_keep(void *user, const uint32_t v[3]) {
  tile_run *r = user;
  circle k;
  if (!circle_of(r->w, v, &k)) return 0; /* no area: the mesh drops it anyway */
  if (k.oi == SIZE_MAX) {
    r->band = 1;
    return 0;
  }
  if (k.oi != r->ti || k.oj != r->tj) return 0; /* another tile's */
  if (!k.inside_box || (k.xlo >= r->lx && k.xhi <= r->hx && k.ylo >= r->ly && k.yhi <= r->hy))
    return 1;
  return circle_is_empty(r->w, &k, r, NULL) ? 1 : -1;
}

/* The hull band's run keeps the triangles no tile can (their vertices
 * too far apart), when no point it did not see is in their circle. */
typedef struct {
  const tiling *w;
  const unsigned char *in_band;
} band_run;

static int band_keep(void *user, const uint32_t v[3]) {
  const band_run *b = user;
  circle k;
  if (!circle_of(b->w, v, &k) || k.oi != SIZE_MAX) return 0;
  return !k.inside_box || circle_is_empty(b->w, &k, NULL, b->in_band);
}

/* Triangulates one tile, widening the margin until every triangle it owns
 * is certified (up to 7 doublings). 0, 1 if it could not, -1 on failure. */
static int do_tile(tiling *w, size_t t, char *err, size_t errsize) {
  tile_run r;
  r.w = w;
  r.tile = t;
  r.ti = t % w->tx;
  r.tj = t / w->tx;
  r.band = 0;
  double margin = w->margin0;
  for (int attempt = 0; attempt < 8; attempt++, margin *= 2) {
    r.lx = r.ti == 0 ? -INFINITY : w->x0 + (double)r.ti * w->tw - margin;
    r.hx = r.ti + 1 == w->tx ? INFINITY : w->x0 + (double)(r.ti + 1) * w->tw + margin;
    r.ly = r.tj == 0 ? -INFINITY : w->y0 + (double)r.tj * w->th - margin;
    r.hy = r.tj + 1 == w->ty ? INFINITY : w->y0 + (double)(r.tj + 1) * w->th + margin;
    size_t i0 = tile_of(w, r.lx, w->x0, w->tw, w->tx), i1 = tile_of(w, r.hx, w->x0, w->tw, w->tx);
    size_t j0 = tile_of(w, r.ly, w->y0, w->th, w->ty), j1 = tile_of(w, r.hy, w->y0, w->th, w->ty);
    size_t cap = 0;
    for (size_t j = j0; j <= j1; j++)
      cap += w->start[j * w->tx + i1 + 1] - w->start[j * w->tx + i0];
    coordT *xy = malloc((cap ? cap : 1) * 2 * sizeof *xy);
    uint32_t *id = malloc((cap ? cap : 1) * sizeof *id);
    if (!xy || !id) {
      free(xy);
      free(id);
      snprintf(err, errsize, "out of memory for the triangulation");
      return -1;
    }
    size_t n = 0;
    for (size_t j = j0; j <= j1; j++)
      for (size_t s = w->start[j * w->tx + i0]; s < w->start[j * w->tx + i1 + 1]; s++) {
        const g2g_point *p = &w->m->pts[w->list[s]];
        if (p->x < r.lx || p->x > r.hx || p->y < r.ly || p->y > r.hy) continue;
        xy[2 * n] = p->x;
        xy[2 * n + 1] = p->y;
        id[n++] = w->list[s];
      }
    w->result[t].n = 0;
    /* Too few points to triangulate: wider, unless that was the last try
     * (then the tile owns nothing, and the union's check says if it should). */
    int rc = n >= 3 ? qhull_run(xy, id, n, tile_keep, &r, &w->result[t], err, errsize)
                    : attempt < 7 ? 1 : 0;
    free(xy);
    free(id);
    if (rc <= 0) {
      w->band[t] = (unsigned char)r.band; /* this tile's own slot: no lock */
      return rc;
    }
  }
  return 1;
}

static void *worker(void *arg) {
  tiling *w = arg;
  char err[256];
  for (;;) {
    pthread_mutex_lock(&w->lock);
    size_t t = w->error ? w->tx * w->ty : w->next++;
    pthread_mutex_unlock(&w->lock);
    if (t >= w->tx * w->ty) return NULL;
    int rc = do_tile(w, t, err, sizeof err);
    if (rc != 0) {
      pthread_mutex_lock(&w->lock);
      if (rc < 0 && !w->error) {
        w->error = 1;
        snprintf(w->err, sizeof w->err, "%s", err);
      }
      w->failed[t] = 1;
      pthread_mutex_unlock(&w->lock);
    }
  }
}

static double cross3(const g2g_point *o, const g2g_point *a, const g2g_point *b) {
  return (a->x - o->x) * (b->y - o->y) - (a->y - o->y) * (b->x - o->x);
}

static int cmp_xy(const void *pa, const void *pb) {
  const g2g_point *a = pa, *b = pb;
  if (a->x != b->x) return a->x < b->x ? -1 : 1;
  return (a->y > b->y) - (a->y < b->y);
}

static const double hull_dir[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

/* One thread's share of the points for the hull: [a, b). */
typedef struct {
  const g2g_mesh *m;
  size_t a, b;
  size_t ext[8];       /* the first extreme point of the share in each direction */
  const size_t *oct;   /* the survey's extremes (the octagon) */
  g2g_point *out;      /* the share's points outside the octagon, in order */
  size_t n, cap;
  int oom;
} hull_share;

static void *hull_extremes(void *arg) {
  hull_share *h = arg;
  const g2g_point *pts = h->m->pts;
  for (int k = 0; k < 8; k++) h->ext[k] = h->a;
  for (size_t i = h->a + 1; i < h->b; i++)
    for (int k = 0; k < 8; k++) {
      const g2g_point *p = &pts[i], *e = &pts[h->ext[k]];
      if (hull_dir[k][0] * p->x + hull_dir[k][1] * p->y > hull_dir[k][0] * e->x + hull_dir[k][1] * e->y)
        h->ext[k] = i;
    }
  return NULL;
}

static void *hull_candidates(void *arg) {
  hull_share *h = arg;
  const g2g_point *pts = h->m->pts;
  for (size_t i = h->a; i < h->b; i++) {
    int inside = 1;
    for (int k = 0; k < 8 && inside; k++) {
      const g2g_point *a = &pts[h->oct[k]], *b = &pts[h->oct[(k + 1) % 8]];
      if (a->x == b->x && a->y == b->y) continue;
      inside = cross3(a, b, &pts[i]) > 0;
    }
    if (inside) continue;
    if (h->n == h->cap) {
      size_t cap = h->cap ? 2 * h->cap : 64;
      void *q = realloc(h->out, cap * sizeof *h->out);
      if (!q) {
        h->oom = 1;
        return NULL;
      }
      h->out = q;
      h->cap = cap;
    }
    h->out[h->n++] = pts[i];
  }
  return NULL;
}

/* The convex hull, counter-clockwise and closed (h[k-1] == h[0]), or
 * NULL when out of memory. Points inside the octagon of the extremes in
 * eight directions cannot be on the hull (Akl and Toussaint), so only the
 * few outside it are sorted (Andrew's monotone chain): no copy of the
 * survey, whatever its size. Both passes over the points run on every
 * processor (shares in order: the first extreme of each direction, and
 * the points outside in order, as one pass finds them). */
g2g_point *g2g_convex_hull(const g2g_mesh *m, size_t *count) {
  int nthreads = m->npts < 200000 ? 1 : g2g_thread_count();
  hull_share s[G2G_MAX_THREADS];
  memset(s, 0, sizeof s);
  for (int k = 0; k < nthreads; k++) {
    s[k].m = m;
    s[k].a = m->npts * (size_t)k / (size_t)nthreads;
    s[k].b = m->npts * (size_t)(k + 1) / (size_t)nthreads;
  }
  g2g_on_threads(hull_extremes, s, sizeof *s, nthreads);
  size_t ext[8] = {0};
  for (int t = 0; t < nthreads; t++)
    for (int k = 0; k < 8 && s[t].a < s[t].b; k++) {
      const g2g_point *p = &m->pts[s[t].ext[k]], *e = &m->pts[ext[k]];
      if (t == 0 || hull_dir[k][0] * p->x + hull_dir[k][1] * p->y > hull_dir[k][0] * e->x + hull_dir[k][1] * e->y)
        ext[k] = s[t].ext[k];
    }
  for (int k = 0; k < nthreads; k++) s[k].oct = ext;
  g2g_on_threads(hull_candidates, s, sizeof *s, nthreads);
  size_t n = 0;
  int oom = 0;
  for (int k = 0; k < nthreads; k++) {
    n += s[k].n;
    oom |= s[k].oom;
  }
  g2g_point *p = oom ? NULL : malloc((n ? n : 1) * sizeof *p);
  for (size_t k = 0, o = 0; k < (size_t)nthreads; k++) {
    if (p && s[k].n) memcpy(p + o, s[k].out, s[k].n * sizeof *p);
    o += s[k].n;
    free(s[k].out);
  }
  if (!p) return NULL;
  g2g_point *h = malloc((2 * n + 1) * sizeof *h);
  if (!h) {
    free(p);
    return NULL;
  }
  size_t k = 0;
  qsort(p, n, sizeof *p, cmp_xy);
  for (size_t i = 0; i < n; i++) {
    while (k >= 2 && cross3(&h[k - 2], &h[k - 1], &p[i]) <= 0) k--;
    h[k++] = p[i];
  }
  for (size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross3(&h[k - 2], &h[k - 1], &p[i]) <= 0) k--;
    h[k++] = p[i];
  }
  free(p);
  *count = k;
  return h;
}

/* Area and perimeter of the convex hull. */
static int hull_measure(const g2g_mesh *m, double *area, double *perimeter) {
  size_t k;
  g2g_point *h = g2g_convex_hull(m, &k);
  if (!h) return -1;
  double a = 0, per = 0;
  for (size_t i = 0; i + 1 < k; i++) {
    a += h[i].x * h[i + 1].y - h[i + 1].x * h[i].y;
    per += hypot(h[i + 1].x - h[i].x, h[i + 1].y - h[i].y);
  }
  *area = 0.5 * a;
  *perimeter = per;
  free(h);
  return 0;
}

/* The hull band: the points within width of the hull's edges, in one
 * Qhull run, for the triangles whose vertices are too far apart for any
 * tile (the slivers along a hull whose edges are much longer than the
 * spacing). Its triangles are added to out. 0, 1 if the run could not be
 * made (the union's check then fails), -1 on failure. */
static int hull_band(const tiling *w, double width, tri_list *out, char *err, size_t errsize) {
  const g2g_mesh *m = w->m;
  size_t k, n = 0;
  g2g_point *h = g2g_convex_hull(m, &k);
  unsigned char *in_band = calloc(m->npts ? m->npts : 1, 1);
  if (!h || !in_band) {
    free(h);
    free(in_band);
    snprintf(err, errsize, "out of memory for the triangulation");
    return -1;
  }
  for (size_t i = 0; i < m->npts; i++) {
    const g2g_point *p = &m->pts[i];
    for (size_t e = 0; e + 1 < k && !in_band[i]; e++) {
      double ex = h[e + 1].x - h[e].x, ey = h[e + 1].y - h[e].y, l = hypot(ex, ey);
      /* inside the hull: the distance to an edge's line is its cross / l */
      in_band[i] = l > 0 && ((p->y - h[e].y) * ex - (p->x - h[e].x) * ey) <= width * l;
    }
    n += in_band[i];
  }
  free(h);
  coordT *xy = malloc((n ? n : 1) * 2 * sizeof *xy);
  uint32_t *id = malloc((n ? n : 1) * sizeof *id);
  int rc = 1;
  if (!xy || !id) {
    snprintf(err, errsize, "out of memory for the triangulation");
    rc = -1;
  } else if (n >= 3) {
    size_t j = 0;
    for (size_t i = 0; i < m->npts; i++)
      if (in_band[i]) {
        xy[2 * j] = m->pts[i].x;
        xy[2 * j + 1] = m->pts[i].y;
        id[j++] = (uint32_t)i;
      }
    band_run b = {w, in_band};
    rc = qhull_run(xy, id, n, band_keep, &b, out, err, errsize);
  }
  free(xy);
  free(id);
  free(in_band);
  return rc;
}

/* The union of the tiles is a triangulation of the hull: same area, and
 * its boundary edges add up to the hull's perimeter (a gap or an overlap
 * inside adds boundary). */
static int union_is_whole(const g2g_mesh *m, g2g_topology *keep, g2g_diag *d) {
  double area = 0;
  for (size_t t = 0; t < m->ntri; t++)
    area += 0.5 * fabs(cross3(&m->pts[m->tri[t][0]], &m->pts[m->tri[t][1]], &m->pts[m->tri[t][2]]));
  double harea, hper;
  if (hull_measure(m, &harea, &hper)) return 0;
  if (!(fabs(area - harea) <= 1e-9 * harea)) return 0;
  g2g_topology topo;
  g2g_diag quiet = {.quiet = 1};
  if (g2g_topology_build(m, &topo, &quiet)) return 0;
  double per = 0;
  for (size_t t = 0; t < topo.ntri; t++)
    for (int c = 0; c < 3; c++)
      if (topo.nbr[t][c] < 0) {
        const g2g_point *a = &m->pts[topo.tri[t][(c + 1) % 3]], *b = &m->pts[topo.tri[t][(c + 2) % 3]];
        per += hypot(b->x - a->x, b->y - a->y);
      }
  (void)d;
  int whole = fabs(per - hper) <= 1e-9 * hper;
  if (whole && keep) *keep = topo; /* the caller needs it next: not built twice */
  else g2g_topology_free(&topo);
  return whole;
}

static int tiled(g2g_mesh *m, g2g_topology *topo, g2g_diag *d) {
  tri_list band = {0};
  tiling w;
  memset(&w, 0, sizeof w);
  w.m = m;
  g2g_tile_layout lay;
  if (g2g_tile_layout_of(m, TILE_POINTS, &lay)) return 1;
  const double W = lay.W, H = lay.H;
  w.x0 = lay.x0, w.y0 = lay.y0, w.x1 = lay.x1, w.y1 = lay.y1;
  w.tw = lay.tw, w.th = lay.th, w.tx = lay.tx, w.ty = lay.ty;
  /* Margin: two and a half mean spacings (a tile that needs more doubles it). */
  w.margin0 = 2.5 * sqrt(W * H / (double)m->npts);
  size_t nt = w.tx * w.ty;
  w.start = calloc(nt + 1, sizeof *w.start);
  w.list = malloc(m->npts * sizeof *w.list);
  w.result = calloc(nt, sizeof *w.result);
  w.failed = calloc(nt, sizeof *w.failed);
  w.band = calloc(nt, 1);
  int rc = -1;
  if (!w.start || !w.list || !w.result || !w.failed || !w.band) {
    g2g_fail(d, "out of memory for the triangulation");
    goto done;
  }
  for (size_t k = 0; k < m->npts; k++)
    w.start[tile_of(&w, m->pts[k].y, w.y0, w.th, w.ty) * w.tx + tile_of(&w, m->pts[k].x, w.x0, w.tw, w.tx) + 1]++;
  for (size_t t = 0; t < nt; t++) w.start[t + 1] += w.start[t];
  for (size_t k = 0; k < m->npts; k++) {
    size_t t = tile_of(&w, m->pts[k].y, w.y0, w.th, w.ty) * w.tx + tile_of(&w, m->pts[k].x, w.x0, w.tw, w.tx);
    w.list[w.start[t]++] = (uint32_t)k;
  }
  for (size_t t = nt; t > 0; t--) w.start[t] = w.start[t - 1];
  w.start[0] = 0;
  pthread_mutex_init(&w.lock, NULL);
  g2g_on_threads(worker, &w, 0, g2g_thread_count());
  pthread_mutex_destroy(&w.lock);
  if (w.error) {
    g2g_fail(d, "%s", w.err);
    goto done;
  }
  rc = 1;
  int need_band = 0;
  for (size_t t = 0; t < nt; t++) {
    if (w.failed[t]) goto done; /* uncertified: one run for all */
    need_band |= w.band[t];
  }
  if (need_band) {
    char err[256];
    int b = hull_band(&w, HULL_BAND * w.margin0, &band, err, sizeof err);
    if (b < 0) {
      g2g_fail(d, "%s", err);
      rc = -1;
      goto done;
    }
  }
  m->ntri = 0;
  for (size_t k = 0; k < band.n; k++)
    if (g2g_mesh_add_tri(m, band.t[k][0], band.t[k][1], band.t[k][2], -1)) {
      g2g_fail(d, "out of memory for the triangulation");
      rc = -1;
      goto done;
    }
  for (size_t t = 0; t < nt; t++)
    for (size_t k = 0; k < w.result[t].n; k++)
      if (g2g_mesh_add_tri(m, w.result[t].t[k][0], w.result[t].t[k][1], w.result[t].t[k][2], -1)) {
        g2g_fail(d, "out of memory for the triangulation");
        rc = -1;
        goto done;
      }
  rc = union_is_whole(m, topo, d) ? 0 : 1;
done:
  if (w.result)
    for (size_t t = 0; t < nt; t++) free(w.result[t].t);
  free(w.result);
  free(w.failed);
  free(w.band);
  free(band.t);
  free(w.start);
  free(w.list);
  return rc;
}

int g2g_delaunay_tiles(g2g_mesh *m, int tiles, g2g_topology *topo, g2g_diag *d) {
  size_t n = m->npts;
  if (n < 3) return g2g_fail(d, "%zu points: a triangulation needs at least 3", n);
  if (n > 0x7fffffff) return g2g_fail(d, "%zu points are too many for Qhull", n);
  m->ntri = 0;
  int fell_back = 0;
  if (tiles > 0 || (tiles < 0 && n >= TILED_FROM)) {
    int rc = tiled(m, topo, d);
    if (rc <= 0) return rc;
    m->ntri = 0; /* the tiles did not fit together: all at once */
    fell_back = 1;
  }
  coordT *xy = malloc(2 * n * sizeof *xy);
  if (!xy) return g2g_fail(d, "out of memory for the triangulation");
  for (size_t k = 0; k < n; k++) {
    xy[2 * k] = m->pts[k].x;
    xy[2 * k + 1] = m->pts[k].y;
  }
  tri_list all = {0};
  char err[256];
  int rc = qhull_run(xy, NULL, n, NULL, NULL, &all, err, sizeof err);
  free(xy);
  if (rc) {
    free(all.t);
    return g2g_fail(d, "%s", err);
  }
  for (size_t k = 0; k < all.n && rc == 0; k++)
    if (g2g_mesh_add_tri(m, all.t[k][0], all.t[k][1], all.t[k][2], -1))
      rc = g2g_fail(d, "out of memory for the triangulation");
  free(all.t);
  if (!rc && m->ntri == 0) rc = g2g_fail(d, "Qhull made no triangles of the %zu points", n);
  return rc ? rc : fell_back;
}

int g2g_delaunay(g2g_mesh *m, g2g_diag *d) {
  return g2g_delaunay_tiles(m, -1, NULL, d) < 0 ? -1 : 0;
}

int g2g_qhull_delaunay(double *xy, size_t n, uint32_t (**tri)[3], size_t *ntri, char *err,
                       size_t errsize) {
  tri_list all = {0};
  int rc = qhull_run(xy, NULL, n, NULL, NULL, &all, err, errsize);
  if (rc) {
    free(all.t);
    *tri = NULL;
    *ntri = 0;
    return -1;
  }
  *tri = all.t;
  *ntri = all.n;
  return 0;
}
