/* A node's pressure-sinkage law and its update under a loaded element
 * (model.md §16): Bekker's virgin curve sigma = K z^n with K = k_c/b +
 * k_phi, elastic unloading and reloading of slope k_u below the largest
 * sinkage z_max, so that a node springs back by p_max/k_u and keeps the
 * rest as its plastic sinkage z_p; nothing sinks below the depth D.
 *
 * A node stores z_max; its p_max and z_p follow from the modulus K of the
 * tyre that reads it, so that every law is continuous and monotone even
 * when tyres of different widths pass (the plastic sinkage stored beside
 * z_max, for the rut depth, is that of the tyre that last deepened it). */
#include <math.h>
#include <stdlib.h>

#include "soil_internal.h"

#define SK_SOIL_TOE 1e-4 /* m: the linear toe of the virgin curve */

double sk_soil_modulus(const skog_soil *s, double b) { return s->p.k_c / b + s->p.k_phi; }

int sk_soil_nearest_node(const skog_soil *s, double x, double y, size_t *i, size_t *j) {
  double u = (x - s->x0) / s->dx, v = (y - s->y0) / s->dy;
  if (!(u >= -0.5 && v >= -0.5 && u < (double)s->nx - 0.5 && v < (double)s->ny - 0.5)) return 0;
  *i = (size_t)floor(u + 0.5);
  *j = (size_t)floor(v + 0.5);
  if (*i >= s->nx) *i = s->nx - 1;
  if (*j >= s->ny) *j = s->ny - 1;
  return 1;
}

static double plastic(const skog_soil *s, double K, double z_max, double *p_max) {
  double p = z_max > 0 ? K * pow(z_max, s->p.n) : 0;
  double zp = z_max - p / s->p.k_unload;
  if (p_max) *p_max = p;
  return zp > 0 ? zp : 0;
}

int sk_soil_law_at(const skog_soil *s, double x, double y, double K, double *z_max,
                   double *p_max, double *z_p, double *k_u) {
  return sk_soil_law_at_cursor(s, NULL, x, y, K, z_max, p_max, z_p, k_u);
}

int sk_soil_law_at_cursor(const skog_soil *s, sk_soil_cursor *cur, double x, double y, double K,
                          double *z_max, double *p_max, double *z_p, double *k_u) {
  *z_max = *p_max = *z_p = 0;
  *k_u = s->p.k_unload;
  double u = (x - s->x0) / s->dx, v = (y - s->y0) / s->dy;
  if (!(u >= -0.5 && v >= -0.5 && u < (double)s->nx - 0.5 && v < (double)s->ny - 0.5)) return 0;
  /* The four nodes round (u, v), in integers (u, v >= -0.5: i0, j0 >= -1),
   * and their weights, as the bilinear sample has them. */
  const double fu = floor(u), fv = floor(v), au = u - fu, av = v - fv;
  const double wu[2] = {1 - au, au}, wv[2] = {1 - av, av};
  const long i0 = (long)fu, j0 = (long)fv, imax = (long)s->nx - 1, jmax = (long)s->ny - 1;
  double zm = 0;
  for (int c = 0; c < 4; c++) {
    const long iu = i0 + (c & 1), iv = j0 + (c >> 1);
    const double w = wu[c & 1] * wv[c >> 1];
    if (w == 0 || iu < 0 || iv < 0 || iu > imax || iv > jmax) continue;
    const sk_soil_node *nd;
    if (!cur || !sk_soil_cursor_find(cur, (size_t)iu, (size_t)iv, &nd))
      nd = sk_soil_tiles_find_at(&s->tiles, cur, (size_t)iu, (size_t)iv);
    if (nd) zm += w * nd->z_max;
  }
  if (zm < SK_SOIL_TOE) {
    /* Bekker's curve starts with an unbounded slope when n < 1, which no
     * Newton step resolves: below a tenth of a millimetre the virgin soil
     * takes the chord's slope, springing back whole. */
    *z_max = SK_SOIL_TOE;
    *p_max = K * pow(SK_SOIL_TOE, s->p.n);
    *z_p = 0;
    *k_u = *p_max / SK_SOIL_TOE;
    return 1;
  }
  *z_max = zm;
  *z_p = plastic(s, K, zm, p_max);
  /* So shallow that the whole sinkage would spring back (K z^(n-1) > k_u,
   * with n < 1 at tiny z): the reloading line is the secant from the
   * surface, so that the law stays continuous at z_max. */
  if (*z_p == 0 && zm > 0 && *p_max > *k_u * zm) *k_u = *p_max / zm;
  return 1;
}

/* Node nd loaded to total sinkage Z: if that passes its largest, the
 * virgin curve's work on the node's cell from the old largest sinkage to
 * the new one (Bekker's compaction work) and the plastic sinkage that
 * stays. The fast path takes Z^(n+1) as Z Z^n from the Z^n the plastic
 * sinkage needs anyway, and the old one as z0 z0^n from the node: the same
 * to rounding; the reference computes each power on its own. */
static inline void press(skog_soil *s, sk_soil_node *nd, double K, double Z, double zn,
                         int reference, double *work) {
  if (!(Z > nd->z_max)) return;
  const double np1 = s->p.n + 1, z0 = nd->z_max;
  if (!(zn > 0)) zn = pow(Z, s->p.n); /* not found when the step began */
  if (!reference) {
    *work += s->dx * s->dy * K * (Z * zn - z0 * nd->zn_max) / np1;
    const double zp = Z - K * zn / s->p.k_unload;
    nd->z_p = zp > 0 ? zp : 0;
  } else {
    *work += s->dx * s->dy * K * (pow(Z, np1) - pow(z0, np1)) / np1;
    nd->z_p = plastic(s, K, Z, NULL);
  }
  if (z0 == 0) s->tiles.touched++;
  nd->z_max = Z;
  nd->zn_max = zn;
  if (nd->z_p > s->rut_max) s->rut_max = nd->z_p;
}

/* Room for `more` in a list of n with room for cap. */
static int reserve(sk_soil_press **load, size_t n, size_t *cap, size_t more) {
  if (n + more <= *cap) return SKOG_OK;
  size_t c = *cap ? 2 * *cap : 256;
  while (c < n + more) c *= 2;
  sk_soil_press *l = realloc(*load, c * sizeof *l);
  if (!l) return SKOG_ENOMEM;
  *load = l, *cap = c;
  return SKOG_OK;
}

/* Sorts the points by `along`, stably: they come nearly in order (the
 * contact list runs round the disc), so insertion does it in one pass. */
static void sort_along(sk_soil_point *p, int m) {
  for (int k = 1; k < m; k++) {
    sk_soil_point x = p[k];
    int i = k;
    for (; i > 0 && p[i - 1].along > x.along; i--) p[i] = p[i - 1];
    p[i] = x;
  }
}

/* The sinkage at a in the segment from element i to i + 1 (p[i].along < a
 * <= p[i + 1].along): linear if they are no farther apart than gap, else
 * each end's within hs of it and -1 between. */
static inline double segment_z(const sk_soil_point *p, int i, double a, double hs, double gap) {
  const double span = p[i + 1].along - p[i].along;
  if (span <= gap) return span > 0 ? p[i].z + (p[i + 1].z - p[i].z) * (a - p[i].along) / span : p[i].z;
  if (a <= p[i].along + hs) return p[i].z;
  if (a >= p[i + 1].along - hs) return p[i + 1].z;
  return -1;
}

/* The disc's sinkage at distance a along the heading: linear between
 * neighbouring elements (no farther apart than gap), the end element's
 * within hs of it, -1 elsewhere. *k (from 0 to m - 2) is where the last
 * call found a (0: a scan from the start, the reference): the nodes of a
 * row come in order along the heading, one way or the other, so the
 * segment of a is a step or two from there. It is the first k with
 * a <= p[k + 1].along whatever *k was: the same as the scan. */
static inline double profile_at(const sk_soil_point *p, int m, double a, double lo, double hi,
                                double hs, double gap, int *k) {
  if (a < lo || a > hi) return -1; /* lo = p[0].along - hs, hi = p[m - 1].along + hs */
  if (a <= p[0].along || m == 1) return p[0].z; /* m = 1: a within hs beyond it */
  int i = *k;
  while (i > 0 && !(p[i].along < a)) i--;
  while (i + 1 < m && a > p[i + 1].along) i++;
  if (i + 1 == m) return p[m - 1].z;
  *k = i;
  return segment_z(p, i, a, hs, gap);
}

int sk_soil_disc_loads(const skog_soil *s, sk_soil_point *pts, int m, const double h[2], double hs,
                       double hl, sk_soil_press **load_list, size_t *n, size_t *cap) {
  if (m <= 0) return SKOG_OK;
  /* the strip's line: along the heading through the elements' mean */
  double cx = 0, cy = 0, lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < m; k++) cx += pts[k].x / m, cy += pts[k].y / m;
  int deepest = 0;
  for (int k = 0; k < m; k++) {
    if (pts[k].z > s->p.depth) pts[k].z = s->p.depth;
    pts[k].along = (pts[k].x - cx) * h[0] + (pts[k].y - cy) * h[1];
    lo = fmin(lo, pts[k].along), hi = fmax(hi, pts[k].along);
    if (pts[k].z > pts[deepest].z) deepest = k;
  }
  const double dx_deep = pts[deepest].x, dy_deep = pts[deepest].y, z_deep = pts[deepest].z;
  sort_along(pts, m);
  lo -= hs, hi += hs;
  /* the strip's bounding box in node indices, clipped to the grid */
  double ex[4] = {lo * h[0] - hl * h[1], lo * h[0] + hl * h[1], hi * h[0] - hl * h[1],
                  hi * h[0] + hl * h[1]};
  double ey[4] = {lo * h[1] + hl * h[0], lo * h[1] - hl * h[0], hi * h[1] + hl * h[0],
                  hi * h[1] - hl * h[0]};
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (int k = 0; k < 4; k++)
    xmin = fmin(xmin, ex[k]), xmax = fmax(xmax, ex[k]), ymin = fmin(ymin, ey[k]),
    ymax = fmax(ymax, ey[k]);
  double u0 = fmax(0, ceil((cx + xmin - s->x0) / s->dx));
  double u1 = fmin((double)s->nx - 1, floor((cx + xmax - s->x0) / s->dx));
  double v0 = fmax(0, ceil((cy + ymin - s->y0) / s->dy));
  double v1 = fmin((double)s->ny - 1, floor((cy + ymax - s->y0) / s->dy));
  const double gap = 6.0 * hs; /* three elements' arcs: not one contact patch */
  const int fast = !s->reference;
  const size_t first = *n;
  int seg = 0;
  if (u1 >= u0 && v1 >= v0) {
    const size_t i0 = (size_t)u0, i1 = (size_t)u1, j0 = (size_t)v0, j1 = (size_t)v1;
    /* every node of the box may be loaded: room for them all at once */
    if (reserve(load_list, *n, cap, (i1 - i0 + 1) * (j1 - j0 + 1))) return SKOG_ENOMEM;
    /* In locals: the stores below are doubles too, and would have the
     * compiler read these again at every node. */
    const double x0 = s->x0, dx = s->dx, h0 = h[0], h1 = h[1];
    sk_soil_cursor cursor = SK_SOIL_CURSOR_INIT;
    sk_soil_press *load = *load_list + *n;
    for (size_t j = j0; j <= j1; j++) {
      const double py = s->y0 + (double)j * s->dy - cy;
      double u = u0; /* i as a double, counted along (exact) */
      for (size_t i = i0; i <= i1; i++, u++) {
        const double px = x0 + u * dx - cx;
        const double along = px * h0 + py * h1, across = -px * h1 + py * h0;
        if (fabs(across) > hl) continue;
        double Z;
        if (fast && m > 1 && pts[seg].along < along && along <= pts[seg + 1].along) {
          Z = segment_z(pts, seg, along, hs, gap); /* the last node's segment holds it */
        } else {
          if (!fast) seg = 0;
          Z = profile_at(pts, m, along, lo, hi, hs, gap, &seg);
        }
        if (!(Z > 0)) continue;
        /* what the press will need of the node, found now: it only reads */
        sk_soil_press *l = load++;
        *l = (sk_soil_press){i, j, Z, 0, NULL};
        if (!fast) continue;
        const sk_soil_node *nd;
        if (!sk_soil_cursor_find(&cursor, i, j, &nd))
          nd = sk_soil_tiles_find_at(&s->tiles, &cursor, i, j);
        l->node = (sk_soil_node *)nd; /* the soil's own: the press writes it */
        if (!nd || Z > nd->z_max) l->zn = pow(Z, s->p.n);
      }
    }
    *n = (size_t)(load - *load_list);
  }
  /* a grid coarser than the disc: its deepest element's nearest node */
  size_t i, j;
  if (*n == first && sk_soil_nearest_node(s, dx_deep, dy_deep, &i, &j)) {
    if (reserve(load_list, *n, cap, 1)) return SKOG_ENOMEM;
    (*load_list)[(*n)++] = (sk_soil_press){i, j, z_deep, 0, NULL};
  }
  return SKOG_OK;
}

int sk_soil_press_loads(skog_soil *s, double K, const sk_soil_press *load, size_t n, double *work) {
  sk_soil_cursor cursor = SK_SOIL_CURSOR_INIT, *cur = s->reference ? NULL : &cursor;
  double w = *work; /* a local: the node stores would have it read again */
  int rc = SKOG_OK;
  for (size_t k = 0; k < n; k++) {
    sk_soil_node *nd = load[k].node;
    if (!nd && !(nd = sk_soil_tiles_get_at(&s->tiles, cur, load[k].i, load[k].j))) {
      rc = SKOG_ENOMEM;
      break;
    }
    press(s, nd, K, load[k].z, load[k].zn, cur == NULL, &w);
  }
  *work = w;
  return rc;
}

int sk_soil_press_disc(skog_soil *s, sk_soil_record *rec, double K, sk_soil_point *pts, int m,
                       const double h[2], double hs, double hl, double *work) {
  sk_soil_press *load = NULL;
  size_t n = 0, cap = 0;
  int rc = sk_soil_disc_loads(s, pts, m, h, hs, hl, &load, &n, &cap);
  if (rc == SKOG_OK) rc = sk_soil_press_loads(s, K, load, n, work);
  if (rc == SKOG_OK && rec) rc = sk_soil_record_loads(rec, load, n, 1);
  free(load);
  return rc;
}
