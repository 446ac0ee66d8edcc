/* Interpolation on the grid: bilinear (the report's (50)-(52)) and bicubic
 * Hermite (Numerical Recipes' bcuint, written as the tensor product of the
 * cubic Hermite basis). Both take a point already clamped into the grid.
 * Friction is bilinear in both. */
#include <math.h>
#include <stddef.h>

#include "terrain_impl.h"

/* The cell holding (x, y) and the local coordinates u, v in [0, 1]. */
typedef struct {
  size_t k00, k10, k01, k11; /* node indices of the corners */
  double u, v;
} sk_cell;

static size_t cell_index(double s, size_t n, double *frac) {
  /* s is in [0, n-1]; the last node belongs to the last cell. */
  double f = floor(s);
  size_t i = f <= 0 ? 0 : (size_t)f;
  if (i > n - 2) i = n - 2;
  *frac = s - (double)i;
  return i;
}

static sk_cell locate(const sk_grid *g, double x, double y) {
  sk_cell c;
  size_t i = cell_index((x - g->x0) / g->dx, g->nx, &c.u);
  size_t j = cell_index((y - g->y0) / g->dy, g->ny, &c.v);
  c.k00 = j * g->nx + i;
  c.k10 = c.k00 + 1;
  c.k01 = c.k00 + g->nx;
  c.k11 = c.k01 + 1;
  return c;
}

static double bilinear(const double *f, const sk_cell *c) {
  return (1 - c->u) * (1 - c->v) * f[c->k00] + c->u * (1 - c->v) * f[c->k10] +
         (1 - c->u) * c->v * f[c->k01] + c->u * c->v * f[c->k11];
}

void sk_grid_sample_bilinear(const sk_grid *g, double x, double y, skog_terrain_point *out) {
  sk_cell c = locate(g, x, y);
  const double *z = g->z;
  out->z = bilinear(z, &c);
  /* The gradient of the bilinear surface itself: it jumps at cell edges. */
  out->dzdx = ((1 - c.v) * (z[c.k10] - z[c.k00]) + c.v * (z[c.k11] - z[c.k01])) / g->dx;
  out->dzdy = ((1 - c.u) * (z[c.k01] - z[c.k00]) + c.u * (z[c.k11] - z[c.k10])) / g->dy;
  out->mu = bilinear(g->mu, &c);
}

/* Cubic Hermite basis on [0, 1] and its derivative: value weights at the
 * two ends (h0, h1) and slope weights (g0, g1). */
typedef struct {
  double h0, h1, g0, g1;
} sk_hermite;

static sk_hermite hermite(double t) {
  double t2 = t * t, t3 = t2 * t;
  sk_hermite b = {2 * t3 - 3 * t2 + 1, -2 * t3 + 3 * t2, t3 - 2 * t2 + t, t3 - t2};
  return b;
}

static sk_hermite hermite_derivative(double t) {
  double t2 = t * t;
  sk_hermite b = {6 * t2 - 6 * t, -6 * t2 + 6 * t, 3 * t2 - 4 * t + 1, 3 * t2 - 2 * t};
  return b;
}

/* The patch sum over the four corners, with basis bu along x and bv along
 * y (each either the basis or its derivative). */
static double patch(const sk_grid *g, const sk_cell *c, const sk_hermite *bu,
                    const sk_hermite *bv) {
  const size_t k[2][2] = {{c->k00, c->k01}, {c->k10, c->k11}}; /* [a][b]: a along x */
  const double hu[2] = {bu->h0, bu->h1}, gu[2] = {bu->g0, bu->g1};
  const double hv[2] = {bv->h0, bv->h1}, gv[2] = {bv->g0, bv->g1};
  double s = 0;
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      size_t n = k[a][b];
      s += g->z[n] * hu[a] * hv[b] + g->dx * g->dzdx[n] * gu[a] * hv[b] +
           g->dy * g->dzdy[n] * hu[a] * gv[b] + g->dx * g->dy * g->d2zdxdy[n] * gu[a] * gv[b];
    }
  return s;
}

void sk_grid_sample_bicubic(const sk_grid *g, double x, double y, skog_terrain_point *out) {
  sk_cell c = locate(g, x, y);
  sk_hermite bu = hermite(c.u), bv = hermite(c.v);
  sk_hermite du = hermite_derivative(c.u), dv = hermite_derivative(c.v);
  out->z = patch(g, &c, &bu, &bv);
  out->dzdx = patch(g, &c, &du, &bv) / g->dx;
  out->dzdy = patch(g, &c, &bu, &dv) / g->dy;
  out->mu = bilinear(g->mu, &c);
}
