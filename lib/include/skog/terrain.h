/* Terrain: a regular grid of height, slopes and friction (model.md §12),
 * an analytic plane, or an embedder's own ground through callbacks, with
 * convex obstacles (stones, stumps, logs, cleats) placed on top.
 *
 * World frame: x, y horizontal, z up, SI units. A terrain is read-only once
 * built (after its obstacles are added and its interpolation is chosen) and
 * may then be shared by any number of threads. */
#ifndef SKOG_TERRAIN_H
#define SKOG_TERRAIN_H

#include <stddef.h>

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct skog_terrain skog_terrain;

/* A grid given as arrays. Node (i, j) sits at (x0 + i*dx, y0 + j*dy) and is
 * element [j*nx + i] of every layer: ny rows of nx. The library copies the
 * arrays. dzdx, dzdy NULL: derived from z by finite differences (central
 * inside, second-order one-sided at the edges; docs/terrain.md). mu NULL:
 * mu_default at every node. Heights and slopes must be finite, mu >= 0,
 * nx, ny >= 2, dx, dy > 0. */
typedef struct {
  size_t struct_size;
  size_t nx, ny;
  double x0, y0, dx, dy;
  const double *z;
  const double *dzdx, *dzdy;
  const double *mu;
  double mu_default;
  /* Added after the original five layers: the cross derivative d2z/dxdy
   * that bicubic interpolation also needs. NULL: derived from dzdx, dzdy. */
  const double *d2zdxdy;
} skog_grid_desc;
/* Every field, so that -Wextra is quiet in C and C++ alike. */
#define SKOG_GRID_DESC_INIT {sizeof(skog_grid_desc), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.8, 0}

/* What a sample returns: height, its gradient and the friction value. */
typedef struct {
  double z, dzdx, dzdy, mu;
} skog_terrain_point;

/* An embedder's own ground. sample is required; raycast is optional (NULL:
 * the library marches the ray on sample); destroy is optional and is called
 * with user by skog_terrain_free. Callbacks must be safe to call from
 * several threads at once if the terrain is shared. sample returns SKOG_OK,
 * SKOG_EOUTSIDE (with a usable, edge-held point) or a negative code; raycast
 * returns SKOG_OK, SKOG_NOHIT or a negative code. */
typedef struct {
  size_t struct_size;
  int (*sample)(void *user, double x, double y, skog_terrain_point *out);
  int (*raycast)(void *user, const double origin[3], const double dir[3], double max_dist,
                 double *dist, skog_terrain_point *hit);
  void (*destroy)(void *user);
} skog_terrain_ops;
#define SKOG_TERRAIN_OPS_INIT {sizeof(skog_terrain_ops), 0, 0, 0}

/* Interpolation of the height on a grid; friction is always bilinear. */
enum {
  SKOG_INTERP_BICUBIC = 0, /* Hermite bicubic from z and its derivatives (default) */
  SKOG_INTERP_BILINEAR = 1 /* the report's (50)-(52) */
};

/* Convex obstacles. Each has a centre, a rotation (unit quaternion
 * w, x, y, z; all zero means none) and sizes in its own frame:
 *   ELLIPSOID   centre = its centre; size = semi-axes a, b, c (a sphere: a = b = c).
 *   PARABOLOID  the report's stone (Fig. 29): a paraboloid of revolution
 *               z = h (1 - r^2/R^2) over a flat base; centre = centre of the
 *               base; size = R, R, h (size[1] is ignored).
 *   CYLINDER    a stump: centre = its centre; size = radius, radius, half height
 *               (along its own z; size[1] ignored).
 *   CAPSULE     a log: centre = its centre; size = radius, radius, half length
 *               of the core segment (along its own z; size[1] ignored).
 *   BOX         a cleat: centre = its centre; size = half extents.
 * mu <= 0: the friction of the ground beneath. */
enum {
  SKOG_OBSTACLE_ELLIPSOID = 1,
  SKOG_OBSTACLE_PARABOLOID = 2,
  SKOG_OBSTACLE_CYLINDER = 3,
  SKOG_OBSTACLE_CAPSULE = 4,
  SKOG_OBSTACLE_BOX = 5
};
typedef struct {
  size_t struct_size;
  int kind;
  double centre[3];
  double rotation[4];
  double size[3];
  double mu;
} skog_obstacle;
#define SKOG_OBSTACLE_INIT {sizeof(skog_obstacle), 0, {0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0}, 0}

SKOG_API int skog_terrain_create_grid(const skog_grid_desc *desc, skog_terrain **out,
                                      skog_error *err);
SKOG_API int skog_terrain_create_plane(double z0, double dzdx, double dzdy, double mu,
                                       skog_terrain **out, skog_error *err);
SKOG_API int skog_terrain_create_callback(const skog_terrain_ops *ops, void *user,
                                          skog_terrain **out, skog_error *err);

/* The grid file (docs/formats/grid.md): layers stored as IEEE-754 float64
 * little-endian, so save then load is bit-exact. Only grid terrains can be
 * saved; obstacles are not part of the file. */
SKOG_API int skog_terrain_load(const char *path, skog_terrain **out, skog_error *err);
SKOG_API int skog_terrain_save(const skog_terrain *terrain, const char *path, skog_error *err);
/* The same format in memory (what load parses; used by the fuzz target). */
SKOG_API int skog_terrain_load_memory(const void *data, size_t size, const char *name,
                                      skog_terrain **out, skog_error *err);

SKOG_API void skog_terrain_free(skog_terrain *terrain);

/* Free text stored with a grid (where it came from, which frame it is in).
 * The terrain copies it. NULL clears it. */
SKOG_API int skog_terrain_set_provenance(skog_terrain *terrain, const char *text,
                                         skog_error *err);
SKOG_API const char *skog_terrain_provenance(const skog_terrain *terrain); /* never NULL */

/* For a grid terrain: fills desc with its size and pointers to its layers
 * (valid until the terrain is freed). SKOG_EUNSUPPORTED for other kinds. */
SKOG_API int skog_terrain_get_grid(const skog_terrain *terrain, skog_grid_desc *desc);

SKOG_API int skog_terrain_set_interpolation(skog_terrain *terrain, int mode);

/* Height, gradient and friction at (x, y), obstacles included: SKOG_OK, or
 * SKOG_EOUTSIDE with the edge-held sample (value and gradient at the
 * nearest point of the grid). */
SKOG_API int skog_terrain_sample(const skog_terrain *terrain, double x, double y,
                                 skog_terrain_point *out);

/* The first crossing of the ray origin + t*dir/|dir|, 0 <= t <= max_dist,
 * with the surface (obstacles included). SKOG_OK: *dist is the Euclidean
 * distance to it and *hit the terrain there (may be NULL). A ray that starts
 * below the surface hits at distance 0. SKOG_NOHIT: none within max_dist.
 * The work per call is bounded by max_dist and the grid spacing. */
SKOG_API int skog_terrain_raycast(const skog_terrain *terrain, const double origin[3],
                                  const double dir[3], double max_dist, double *dist,
                                  skog_terrain_point *hit);

SKOG_API int skog_terrain_add_obstacle(skog_terrain *terrain, const skog_obstacle *obstacle,
                                       skog_error *err);
SKOG_API size_t skog_terrain_obstacle_count(const skog_terrain *terrain);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_TERRAIN_H */
