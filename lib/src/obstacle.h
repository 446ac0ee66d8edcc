/* Private: convex obstacles placed on a terrain (obstacle.c). */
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

/* Validates desc and fills out. SKOG_EINVAL with a message if invalid. */
int sk_obstacle_prepare(const skog_obstacle *desc, sk_obstacle *out, skog_error *err);

/* The obstacle's top surface above (x, y): returns 1 and fills *z and the
 * gradient if the vertical line through (x, y) meets it, else 0. */
int sk_obstacle_top(const sk_obstacle *ob, double x, double y, double *z, double grad[2]);

/* First crossing of origin + t*dir (dir unit), 0 <= t <= max_dist: returns
 * 1 with *t and the outward unit normal, else 0. A ray starting inside hits
 * at t = 0. */
int sk_obstacle_raycast(const sk_obstacle *ob, const double origin[3], const double dir[3],
                        double max_dist, double *t, double normal[3]);

#endif
