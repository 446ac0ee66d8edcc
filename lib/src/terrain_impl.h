/* Private: the terrain object shared by grid.c, interp.c, terrain.c,
 * raycast.c, obstacle.c, terrain_callback.c and grid_file.c. */
#ifndef SK_TERRAIN_IMPL_H
#define SK_TERRAIN_IMPL_H

#include <math.h>
#include <stddef.h>

#include "obstacle.h"
#include "skog/error.h"
#include "skog/terrain.h"

/* Limits on a grid. Within them every interpolated height and gradient is
 * finite (interp.c sums terms up to dx*dy*|d2z/dxdy|, divided by dx: far
 * below DBL_MAX), so sampling never returns infinity or NaN. */
#define SK_GRID_MAX_NODES ((size_t)1 << 28)
#define SK_GRID_MAX_COORD 1e9    /* m: |x0|, |y0| and the far edges */
#define SK_GRID_MIN_SPACING 1e-6 /* m */
#define SK_GRID_MAX_SPACING 1e6  /* m */
#define SK_GRID_MAX_HEIGHT 1e6   /* m: |z| */
#define SK_GRID_MAX_SLOPE 1e7    /* |dz/dx|, |dz/dy| */
#define SK_GRID_MAX_CROSS 1e14   /* 1/m: |d2z/dxdy| */
#define SK_GRID_MAX_MU 100.0

/* 1 if v is finite and |v| <= limit (NaN fails both comparisons). */
static inline int sk_within(double v, double limit) { return v >= -limit && v <= limit; }

enum sk_terrain_kind { SK_TERRAIN_GRID = 1, SK_TERRAIN_PLANE = 2, SK_TERRAIN_CALLBACK = 3 };

/* The regular grid and its layers, all ny rows of nx, in one allocation. */
typedef struct {
  size_t nx, ny;
  double x0, y0, dx, dy;
  double *z, *dzdx, *dzdy, *mu;
  double *d2zdxdy; /* cross derivative, for bicubic Hermite */
  int cross_given; /* d2zdxdy came from the caller, not from differences */
  double mu_default;
  double zmin, zmax; /* height range of the nodes (bounds for raycasts) */
  /* Row-block maxima, built at creation (sk_grid_derive) so that the tyre's
   * height bounds cost a few loads: block b of node row j holds the largest
   * sk_grid_node_top_* over nodes SK_GRID_BLOCK b .. SK_GRID_BLOCK b + 7 of
   * that row. nbx blocks a row, ny rows, in the layers' allocation. */
  size_t nbx;
  double *block_top_linear, *block_top_cubic;
  /* dx/3, dy/3 and dx dy/9: a bicubic cell's control net holds its
   * corners' slopes and cross derivative in these shares (set by
   * sk_grid_derive). */
  double net_scale[3];
} sk_grid;

#define SK_GRID_BLOCK 8

/* What a node contributes to an upper bound of the patches of the cells it
 * is a corner of: its height (bilinear), or its height plus the largest
 * shares of its slopes in the cell's Bezier control points (bicubic:
 * patch_bernstein.c, z + (dx|z_x| + dy|z_y|)/3 + dx dy |z_xy|/9). One
 * definition, so that the block maxima and a node-by-node scan agree to the
 * bit. */
static inline double sk_grid_node_top_cubic(const sk_grid *g, size_t k) {
  const double cx = g->net_scale[0], cy = g->net_scale[1], cxy = g->net_scale[2];
  return g->z[k] + cx * fabs(g->dzdx[k]) + cy * fabs(g->dzdy[k]) +
         cxy * fabs(g->d2zdxdy[k]);
}

struct skog_terrain {
  enum sk_terrain_kind kind;
  int interpolation; /* SKOG_INTERP_* */
  sk_grid grid;
  struct { double z0, dzdx, dzdy, mu; } plane;
  struct { skog_terrain_ops ops; void *user; } callback;
  sk_obstacle *obstacles;
  size_t obstacle_count, obstacle_capacity;
  char *provenance;
};

/* Allocates a terrain of the given kind with everything zeroed. */
skog_terrain *sk_terrain_alloc(enum sk_terrain_kind kind);

/* The ground without obstacles at (x, y): SKOG_OK or SKOG_EOUTSIDE (edge
 * held) or a negative code from a callback. */
int sk_ground_sample(const skog_terrain *t, double x, double y, skog_terrain_point *out);

/* Grid interpolation (interp.c). (x, y) must already lie inside the grid. */
void sk_grid_sample_bilinear(const sk_grid *g, double x, double y, skog_terrain_point *out);
void sk_grid_sample_bicubic(const sk_grid *g, double x, double y, skog_terrain_point *out);

/* Checks the geometry (spacing, origin, far edges) and every layer of a
 * filled grid against the limits above; name prefixes the message. */
int sk_grid_check(const sk_grid *g, const char *name, skog_error *err);

/* Fills dzdx, dzdy (if derive_slopes) and d2zdxdy (if not cross_given) by
 * the finite-difference rule of docs/terrain.md, and zmin/zmax. */
void sk_grid_derive(sk_grid *g, int derive_slopes);

/* Allocates the layers of a grid of nx by ny nodes. */
int sk_grid_alloc_layers(sk_grid *g, size_t nx, size_t ny, skog_error *err);

/* True if every component is finite. */
int sk_finite3(const double v[3]);

#endif
