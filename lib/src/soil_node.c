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

void sk_soil_node_law(const skog_soil *s, size_t i, size_t j, double K, double *z_max,
                      double *p_max, double *z_p) {
  const sk_soil_node *nd = sk_soil_tiles_find(&s->tiles, i, j);
  double zm = nd ? nd->z_max : 0;
  *z_max = zm;
  *z_p = plastic(s, K, zm, p_max);
}

/* Node (i, j) loaded to total sinkage Z. */
static int press_node(skog_soil *s, sk_soil_record *rec, double K, size_t i, size_t j, double Z,
                      double *work) {
  sk_soil_node *nd = sk_soil_tiles_get(&s->tiles, i, j);
  if (!nd) return SKOG_ENOMEM;
  if (Z > nd->z_max) {
    const double np1 = s->p.n + 1;
    /* the virgin curve's work on the node's cell, from the old largest
     * sinkage to the new one: Bekker's compaction work */
    *work += s->dx * s->dy * K * (pow(Z, np1) - pow(nd->z_max, np1)) / np1;
    if (nd->z_max == 0) s->tiles.touched++;
    nd->z_max = Z;
    nd->z_p = plastic(s, K, Z, NULL);
    if (nd->z_p > s->rut_max) s->rut_max = nd->z_p;
  }
  if (rec) {
    if (rec->nload == rec->load_cap) {
      size_t cap = rec->load_cap ? 2 * rec->load_cap : 256;
      sk_soil_load *l = realloc(rec->load, cap * sizeof *l);
      if (!l) return SKOG_ENOMEM;
      rec->load = l, rec->load_cap = cap;
    }
    rec->load[rec->nload++] = (sk_soil_load){i, j, Z};
  }
  return SKOG_OK;
}

int sk_soil_press(skog_soil *s, sk_soil_record *rec, double K, double x, double y,
                  const double h[2], double hs, double hl, double Z, double *work) {
  if (!(Z > 0)) return SKOG_OK;
  if (Z > s->p.depth) Z = s->p.depth;
  /* the footprint's bounding box in node indices, clipped to the grid */
  double ex = fabs(h[0]) * hs + fabs(h[1]) * hl, ey = fabs(h[1]) * hs + fabs(h[0]) * hl;
  double u0 = ceil((x - ex - s->x0) / s->dx), u1 = floor((x + ex - s->x0) / s->dx);
  double v0 = ceil((y - ey - s->y0) / s->dy), v1 = floor((y + ey - s->y0) / s->dy);
  if (u0 < 0) u0 = 0;
  if (v0 < 0) v0 = 0;
  if (u1 > (double)s->nx - 1) u1 = (double)s->nx - 1;
  if (v1 > (double)s->ny - 1) v1 = (double)s->ny - 1;
  int inside = 0;
  for (double v = v0; v <= v1; v++)
    for (double u = u0; u <= u1; u++) {
      double px = s->x0 + u * s->dx - x, py = s->y0 + v * s->dy - y;
      double along = px * h[0] + py * h[1], across = -px * h[1] + py * h[0];
      if (fabs(along) > hs || fabs(across) > hl) continue;
      int rc = press_node(s, rec, K, (size_t)u, (size_t)v, Z, work);
      if (rc) return rc;
      inside = 1;
    }
  size_t i, j;
  if (!inside && sk_soil_nearest_node(s, x, y, &i, &j)) return press_node(s, rec, K, i, j, Z, work);
  return SKOG_OK;
}
