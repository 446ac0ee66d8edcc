/* Private: the obstacles as libccd convex shapes (obstacle_ccd.c). The
 * library uses them for sk_obstacle_touches_cylinder; the tests use them
 * for a reference raycast that the closed forms are checked against. */
#ifndef SK_OBSTACLE_CCD_H
#define SK_OBSTACLE_CCD_H

#include <ccd/ccd.h>

#include "obstacle.h"

/* libccd callbacks for an obj that is a const sk_obstacle *. */
void sk_obstacle_ccd_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out);
void sk_obstacle_ccd_center(const void *obj, ccd_vec3_t *out);

/* CCD_INIT with an iteration bound and a refinement tolerance of tol
 * metres, so that every call ends (libccd's default bound is none). */
void sk_ccd_setup(ccd_t *ccd, double tol);

/* sk_obstacle_touches_cylinder with the number of support calls after
 * which it gives up and answers 1 (overlap); the public budget is
 * SK_CCD_SUPPORT_BUDGET, far above the few dozen a query needs. */
#define SK_CCD_SUPPORT_BUDGET 1000
int sk_obstacle_touches_cylinder_budget(const sk_obstacle *ob, const double centre[3],
                                        const double axis[3], double radius, double half_width,
                                        unsigned long budget);

#endif
