/* Private: convex obstacles placed on a terrain (obstacle.c, with the
 * primitives' closed forms in obstacle_shapes.c and the libccd glue in
 * obstacle_ccd.c). docs/terrain.md, "Obstacles", describes each shape. */
#ifndef SK_OBSTACLE_H
#define SK_OBSTACLE_H

#include "skog/terrain.h"

/* An obstacle as the terrain keeps it: the caller's description plus what
 * is precomputed for fast queries. */
typedef struct {
  skog_obstacle desc;
  double rot[9];    /* body to world, row-major, from desc.rotation */
  double lo[3], hi[3]; /* world-frame bounding box */
} sk_obstacle;

/* Sizes outside this range (metres) are refused: it keeps every closed
 * form clear of overflow and underflow. */
#define SK_OBSTACLE_MIN_SIZE 1e-6
#define SK_OBSTACLE_MAX_SIZE 1e6

/* The steepest slope sk_obstacle_top reports: where the vertical line only
 * grazes a curved side (the silhouette of a sphere), the true slope is
 * infinite; this one is within 1 mrad of vertical, the same bound that
 * raycast.c puts on the slope of an obstacle hit. */
#define SK_OBSTACLE_MAX_SLOPE 1e3

/* Validates desc and fills out. SKOG_EINVAL with a message if invalid
 * (unknown kind, non-finite centre, rotation or mu, size not > 0),
 * SKOG_ERANGE for a size outside [SK_OBSTACLE_MIN_SIZE, SK_OBSTACLE_MAX_SIZE].
 * The stored desc has its quaternion normalised (all zero: identity) and,
 * for the round kinds, size[1] = size[0]. */
int sk_obstacle_prepare(const skog_obstacle *desc, sk_obstacle *out, skog_error *err);

/* The obstacle's top surface above (x, y): returns 1 and fills *z and the
 * gradient if the vertical line through (x, y) meets it, else 0. *z is the
 * highest point of the solid on that line; grad is dz/dx, dz/dy of the
 * face there. Vertical faces are never the top (the cap or top face is);
 * exactly on an edge between two faces, see docs/terrain.md. */
int sk_obstacle_top(const sk_obstacle *ob, double x, double y, double *z, double grad[2]);

/* First crossing of origin + t*dir (dir unit), 0 <= t <= max_dist: returns
 * 1 with *t and the outward unit normal, else 0. A ray starting inside (or
 * on the surface) hits at t = 0; its normal is that of the boundary piece
 * nearest to the origin, or -dir where that is undefined. */
int sk_obstacle_raycast(const sk_obstacle *ob, const double origin[3], const double dir[3],
                        double max_dist, double *t, double normal[3]);

/* World-frame support point: a point of the solid furthest along dir. */
void sk_obstacle_support(const sk_obstacle *ob, const double dir[3], double p[3]);

/* A world-frame point well inside the solid. */
void sk_obstacle_interior(const sk_obstacle *ob, double p[3]);

/* Broad phase for the tyre: does the solid cylinder of the given radius
 * and half width about centre and axis (need not be unit) overlap the
 * obstacle? Bounding boxes first, then libccd's MPR on the two support
 * mappings (obstacle_ccd.c). Returns 1 (overlap; within 1e-9 m times the
 * pair's size, at least 1 m, of touching it may go either way), 0 (apart)
 * or SKOG_EINVAL (non-finite input, zero axis, negative radius or half
 * width). Thread-safe. */
int sk_obstacle_touches_cylinder(const sk_obstacle *ob, const double centre[3],
                                 const double axis[3], double radius, double half_width);

#endif
