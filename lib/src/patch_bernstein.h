/* Private: one grid cell's height patch in Bernstein (Bezier) form, for
 * raycast.c's conservative bounds.
 *
 * A polynomial in Bernstein form lies between the least and the greatest of
 * its control points (the convex hull property), and de Casteljau
 * subdivision tightens that bound quadratically. Both interpolation modes
 * are written as bicubic Bezier patches (bilinear by degree elevation), so
 * one code path bounds either. */
#ifndef SK_PATCH_BERNSTEIN_H
#define SK_PATCH_BERNSTEIN_H

#include <stddef.h>

#include "terrain_impl.h"

/* Degree of the patch restricted to a straight segment: cubic in u times
 * cubic in v gives degree 6 along a line. */
#define SK_SEG_DEGREE 6

/* The 4 x 4 control net c[a][b] (a along x, b along y) of cell (i, j),
 * 0 <= i < nx-1, 0 <= j < ny-1, for the given SKOG_INTERP_* mode: the same
 * polynomial that interp.c evaluates, over local coordinates u, v in [0, 1]. */
void sk_patch_control_net(const sk_grid *g, size_t i, size_t j, int interpolation,
                          double c[4][4]);

/* The patch along the segment from (ua, va) to (ub, vb) (local coordinates,
 * either may run backwards or stand still) as a degree-6 Bernstein
 * polynomial in s in [0, 1]: its 7 coefficients. */
void sk_patch_along_segment(const double c[4][4], double ua, double va, double ub, double vb,
                            double out[SK_SEG_DEGREE + 1]);

/* de Casteljau split of a degree-6 Bernstein polynomial at s = 1/2. */
void sk_bernstein_split(const double b[SK_SEG_DEGREE + 1], double left[SK_SEG_DEGREE + 1],
                        double right[SK_SEG_DEGREE + 1]);

/* Value of a degree-6 Bernstein polynomial at s (de Casteljau), and its
 * derivative d/ds in *deriv if deriv is not NULL. */
double sk_bernstein_eval(const double b[SK_SEG_DEGREE + 1], double s, double *deriv);

/* An upper bound of cell (i, j)'s patch that is cheaper than the control
 * net (4 corners instead of 16 control points) and never below its
 * greatest control point: for a quick rejection. */
double sk_patch_quick_top(const sk_grid *g, size_t i, size_t j, int interpolation);

#endif
