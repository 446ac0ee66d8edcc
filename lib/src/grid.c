/* The grid terrain: creation from arrays, its layers, the finite-difference
 * rule for slopes that were not given, and the accessors. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "terrain_impl.h"

skog_terrain *sk_terrain_alloc(enum sk_terrain_kind kind) {
  skog_terrain *t = calloc(1, sizeof *t);
  if (t) {
    t->kind = kind;
    t->interpolation = SKOG_INTERP_BICUBIC;
  }
  return t;
}

int sk_finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

int sk_grid_alloc_layers(sk_grid *g, size_t nx, size_t ny, skog_error *err) {
  if (nx < 2 || ny < 2)
    return sk_fail(err, SKOG_EINVAL, "grid must have at least 2 x 2 nodes, not %zu x %zu", nx, ny);
  if (nx > SK_GRID_MAX_NODES / ny)
    return sk_fail(err, SKOG_ERANGE, "grid of %zu x %zu nodes is larger than the limit of %zu nodes",
                   nx, ny, SK_GRID_MAX_NODES);
  size_t n = nx * ny, nbx = (nx + SK_GRID_BLOCK - 1) / SK_GRID_BLOCK;
  /* Five layers, then the two row-block maxima (1/8 of a layer each). */
  double *block = malloc((5 * n + 2 * nbx * ny) * sizeof *block);
  if (!block) return sk_fail(err, SKOG_ENOMEM, "out of memory for a grid of %zu nodes", n);
  g->nx = nx;
  g->ny = ny;
  g->z = block;
  g->dzdx = block + n;
  g->dzdy = block + 2 * n;
  g->mu = block + 3 * n;
  g->d2zdxdy = block + 4 * n;
  g->nbx = nbx;
  g->block_top_linear = block + 5 * n;
  g->block_top_cubic = block + 5 * n + nbx * ny;
  return SKOG_OK;
}

/* Derivative of layer f along one axis at index k of a line of n samples
 * spaced h apart, the samples stride apart in memory: central inside,
 * second-order one-sided at the ends (first-order when n == 2). */
static double diff_along(const double *f, size_t k, size_t n, size_t stride, double h) {
  if (n == 2) return (f[stride] - f[0]) / h;
  if (k == 0) return (-3.0 * f[0] + 4.0 * f[stride] - f[2 * stride]) / (2.0 * h);
  if (k == n - 1) {
    const double *e = f + (n - 1) * stride;
    return (3.0 * e[0] - 4.0 * e[-(ptrdiff_t)stride] + e[-2 * (ptrdiff_t)stride]) / (2.0 * h);
  }
  return (f[(k + 1) * stride] - f[(k - 1) * stride]) / (2.0 * h);
}

void sk_grid_derive(sk_grid *g, int derive_slopes) {
  size_t nx = g->nx, ny = g->ny;
  g->net_scale[0] = g->dx / 3.0;
  g->net_scale[1] = g->dy / 3.0;
  g->net_scale[2] = g->dx * g->dy / 9.0;
  for (size_t j = 0; j < ny; j++) {
    for (size_t i = 0; i < nx; i++) {
      size_t k = j * nx + i;
      if (derive_slopes) {
        g->dzdx[k] = diff_along(g->z + j * nx, i, nx, 1, g->dx);
        g->dzdy[k] = diff_along(g->z + i, j, ny, nx, g->dy);
      }
    }
  }
  if (!g->cross_given) {
    /* Symmetric: the mean of d/dy of dz/dx and d/dx of dz/dy. */
    for (size_t j = 0; j < ny; j++)
      for (size_t i = 0; i < nx; i++)
        g->d2zdxdy[j * nx + i] = 0.5 * (diff_along(g->dzdx + i, j, ny, nx, g->dy) +
                                        diff_along(g->dzdy + j * nx, i, nx, 1, g->dx));
  }
  double lo = g->z[0], hi = g->z[0];
  for (size_t k = 1; k < nx * ny; k++) {
    if (g->z[k] < lo) lo = g->z[k];
    if (g->z[k] > hi) hi = g->z[k];
  }
  g->zmin = lo;
  g->zmax = hi;
  /* The row-block maxima of the height bounds (tyre_search_grid.c). */
  for (size_t j = 0; j < ny; j++)
    for (size_t b = 0; b < g->nbx; b++) {
      size_t k0 = j * nx + b * SK_GRID_BLOCK, k1 = k0 + SK_GRID_BLOCK;
      if (k1 > (j + 1) * nx) k1 = (j + 1) * nx;
      double ml = -INFINITY, mc = -INFINITY;
      for (size_t k = k0; k < k1; k++) {
        double vc = sk_grid_node_top_cubic(g, k);
        ml = g->z[k] > ml ? g->z[k] : ml;
        mc = vc > mc ? vc : mc;
      }
      g->block_top_linear[j * g->nbx + b] = ml;
      g->block_top_cubic[j * g->nbx + b] = mc;
    }
}

static int check_layer(const double *v, size_t n, size_t nx, const char *layer, double limit,
                       int nonnegative, const char *name, skog_error *err) {
  for (size_t k = 0; k < n; k++) {
    if (!sk_within(v[k], limit))
      return sk_fail(err, isfinite(v[k]) ? SKOG_ERANGE : SKOG_EINVAL,
                     "%sgrid layer %s: node %zu (i %zu, j %zu) is %g, expected a finite value within %g..%g",
                     name, layer, k, k % nx, k / nx, v[k], nonnegative ? 0 : -limit, limit);
    if (nonnegative && v[k] < 0)
      return sk_fail(err, SKOG_ERANGE, "%sgrid layer %s: node %zu (i %zu, j %zu) is negative (%g)", name,
                     layer, k, k % nx, k / nx, v[k]);
  }
  return SKOG_OK;
}

int sk_grid_check(const sk_grid *g, const char *name, skog_error *err) {
  if (!(g->dx >= SK_GRID_MIN_SPACING && g->dx <= SK_GRID_MAX_SPACING && g->dy >= SK_GRID_MIN_SPACING &&
        g->dy <= SK_GRID_MAX_SPACING))
    return sk_fail(err, SKOG_ERANGE, "%sgrid spacing dx %g, dy %g: expected within %g..%g m", name,
                   g->dx, g->dy, SK_GRID_MIN_SPACING, SK_GRID_MAX_SPACING);
  double x1 = g->x0 + (double)(g->nx - 1) * g->dx, y1 = g->y0 + (double)(g->ny - 1) * g->dy;
  if (!(sk_within(g->x0, SK_GRID_MAX_COORD) && sk_within(g->y0, SK_GRID_MAX_COORD) &&
        sk_within(x1, SK_GRID_MAX_COORD) && sk_within(y1, SK_GRID_MAX_COORD)))
    return sk_fail(err, SKOG_ERANGE,
                   "%sgrid extent x %.12g..%.12g, y %.12g..%.12g m: expected within %g..%g m", name,
                   g->x0, x1, g->y0, y1, -SK_GRID_MAX_COORD, SK_GRID_MAX_COORD);
  if (!(sk_within(g->mu_default, SK_GRID_MAX_MU) && g->mu_default >= 0))
    return sk_fail(err, SKOG_ERANGE, "%sgrid mu_default %g: expected within 0..%g", name,
                   g->mu_default, SK_GRID_MAX_MU);
  size_t n = g->nx * g->ny;
  int rc = check_layer(g->z, n, g->nx, "z", SK_GRID_MAX_HEIGHT, 0, name, err);
  if (rc == SKOG_OK) rc = check_layer(g->dzdx, n, g->nx, "dzdx", SK_GRID_MAX_SLOPE, 0, name, err);
  if (rc == SKOG_OK) rc = check_layer(g->dzdy, n, g->nx, "dzdy", SK_GRID_MAX_SLOPE, 0, name, err);
  if (rc == SKOG_OK) rc = check_layer(g->mu, n, g->nx, "mu", SK_GRID_MAX_MU, 1, name, err);
  if (rc == SKOG_OK) rc = check_layer(g->d2zdxdy, n, g->nx, "d2zdxdy", SK_GRID_MAX_CROSS, 0, name, err);
  return rc;
}

int skog_terrain_create_grid(const skog_grid_desc *desc_in, skog_terrain **out,
                             skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!desc_in) return sk_fail(err, SKOG_EINVAL, "grid description is NULL");
  if (desc_in->struct_size < offsetof(skog_grid_desc, mu_default) + sizeof(double))
    return sk_fail(err, SKOG_EINVAL, "grid description struct_size %zu is too small",
                   desc_in->struct_size);
  /* Read no more than the caller's struct holds; newer fields stay zero. */
  skog_grid_desc d;
  memset(&d, 0, sizeof d);
  memcpy(&d, desc_in, desc_in->struct_size < sizeof d ? desc_in->struct_size : sizeof d);

  if (!d.z) return sk_fail(err, SKOG_EINVAL, "grid description has no z layer");
  if (!(isfinite(d.x0) && isfinite(d.y0)))
    return sk_fail(err, SKOG_EINVAL, "grid origin is not finite");
  if (!(isfinite(d.dx) && isfinite(d.dy) && d.dx > 0 && d.dy > 0))
    return sk_fail(err, SKOG_ERANGE, "grid spacing must be finite and positive (dx %g, dy %g)",
                   d.dx, d.dy);
  if (!(isfinite(d.mu_default) && d.mu_default >= 0))
    return sk_fail(err, SKOG_ERANGE, "mu_default must be finite and >= 0 (%g)", d.mu_default);

  skog_terrain *t = sk_terrain_alloc(SK_TERRAIN_GRID);
  if (!t) return sk_fail(err, SKOG_ENOMEM, "out of memory");
  sk_grid *g = &t->grid;
  int rc = sk_grid_alloc_layers(g, d.nx, d.ny, err);
  if (rc != SKOG_OK) {
    free(t);
    return rc;
  }
  size_t n = d.nx * d.ny;
  g->x0 = d.x0;
  g->y0 = d.y0;
  g->dx = d.dx;
  g->dy = d.dy;
  g->mu_default = d.mu_default;
  g->cross_given = d.d2zdxdy != NULL && d.dzdx != NULL && d.dzdy != NULL;

  memcpy(g->z, d.z, n * sizeof *g->z);
  int derive_slopes = !(d.dzdx && d.dzdy);
  if (!derive_slopes) {
    memcpy(g->dzdx, d.dzdx, n * sizeof *g->dzdx);
    memcpy(g->dzdy, d.dzdy, n * sizeof *g->dzdy);
  }
  if (g->cross_given) memcpy(g->d2zdxdy, d.d2zdxdy, n * sizeof *g->d2zdxdy);
  if (d.mu)
    memcpy(g->mu, d.mu, n * sizeof *g->mu);
  else
    for (size_t k = 0; k < n; k++) g->mu[k] = d.mu_default;
  /* Heights first, so that a NaN is named before it spoils the slopes
   * derived from it; then everything, derived layers included. */
  rc = check_layer(g->z, n, g->nx, "z", SK_GRID_MAX_HEIGHT, 0, "", err);
  if (rc == SKOG_OK) {
    sk_grid_derive(g, derive_slopes);
    rc = sk_grid_check(g, "", err);
  }
  if (rc != SKOG_OK) {
    skog_terrain_free(t);
    return rc;
  }
  *out = t;
  return SKOG_OK;
}

int skog_terrain_create_plane(double z0, double dzdx, double dzdy, double mu,
                              skog_terrain **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!(isfinite(z0) && isfinite(dzdx) && isfinite(dzdy)))
    return sk_fail(err, SKOG_EINVAL, "plane height and slopes must be finite");
  if (!(isfinite(mu) && mu >= 0))
    return sk_fail(err, SKOG_ERANGE, "plane friction must be finite and >= 0 (%g)", mu);
  skog_terrain *t = sk_terrain_alloc(SK_TERRAIN_PLANE);
  if (!t) return sk_fail(err, SKOG_ENOMEM, "out of memory");
  t->plane.z0 = z0;
  t->plane.dzdx = dzdx;
  t->plane.dzdy = dzdy;
  t->plane.mu = mu;
  *out = t;
  return SKOG_OK;
}

void skog_terrain_free(skog_terrain *t) {
  if (!t) return;
  if (t->kind == SK_TERRAIN_CALLBACK && t->callback.ops.destroy)
    t->callback.ops.destroy(t->callback.user);
  free(t->grid.z); /* the one block of all layers */
  free(t->obstacles);
  free(t->provenance);
  free(t);
}

int skog_terrain_set_provenance(skog_terrain *t, const char *text, skog_error *err) {
  sk_clear_error(err);
  if (!t) return sk_fail(err, SKOG_EINVAL, "terrain is NULL");
  char *copy = NULL;
  if (text) {
    size_t len = strlen(text);
    copy = malloc(len + 1);
    if (!copy) return sk_fail(err, SKOG_ENOMEM, "out of memory");
    memcpy(copy, text, len + 1);
  }
  free(t->provenance);
  t->provenance = copy;
  return SKOG_OK;
}

const char *skog_terrain_provenance(const skog_terrain *t) {
  return t && t->provenance ? t->provenance : "";
}

int skog_terrain_get_grid(const skog_terrain *t, skog_grid_desc *desc) {
  if (!t || !desc || desc->struct_size < offsetof(skog_grid_desc, mu_default) + sizeof(double))
    return SKOG_EINVAL;
  if (t->kind != SK_TERRAIN_GRID) return SKOG_EUNSUPPORTED;
  const sk_grid *g = &t->grid;
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = g->nx;
  d.ny = g->ny;
  d.x0 = g->x0;
  d.y0 = g->y0;
  d.dx = g->dx;
  d.dy = g->dy;
  d.z = g->z;
  d.dzdx = g->dzdx;
  d.dzdy = g->dzdy;
  d.mu = g->mu;
  d.mu_default = g->mu_default;
  d.d2zdxdy = g->d2zdxdy; /* given or derived */
  size_t size = desc->struct_size < sizeof d ? desc->struct_size : sizeof d;
  d.struct_size = desc->struct_size;
  memcpy(desc, &d, size);
  return SKOG_OK;
}
