/* Private: the five convex primitives in their own (body) frame, shared by
 * obstacle.c (placement, raycast, top surface) and obstacle_ccd.c (libccd
 * support functions). Nothing here knows the world frame. */
#ifndef SK_OBSTACLE_SHAPES_H
#define SK_OBSTACLE_SHAPES_H

/* The part of the line o + t d inside a solid: the closed interval
 * [t0, t1] (empty when t0 > t1), and the outward normals (body frame, not
 * unit, never zero) where the line enters at t0 and leaves at t1. d need
 * not be unit; t is in units of |d|. */
typedef struct {
  double t0, t1;
  double n0[3], n1[3];
} sk_span;

/* Fills *s for a primitive of the given kind (SKOG_OBSTACLE_*) and sizes
 * (size[1] ignored for the round kinds). Returns 1 if the span is not
 * empty, else 0. d must not be the zero vector. */
int sk_shape_span(int kind, const double size[3], const double o[3], const double d[3],
                  sk_span *s);

/* The outward normal (body frame, not unit) of the boundary piece nearest
 * to p, a point inside the solid: what a ray starting inside reports.
 * Returns 0, leaving n alone, where that piece is not defined (the centre
 * of an ellipsoid, the core segment of a capsule). */
int sk_shape_inside_normal(int kind, const double size[3], const double p[3], double n[3]);

/* The support point: a point of the solid furthest along d (any d; the
 * zero vector gives some boundary point). */
void sk_shape_support(int kind, const double size[3], const double d[3], double p[3]);

/* A point well inside the solid (libccd's "center"). */
void sk_shape_interior(int kind, const double size[3], double p[3]);

#endif
