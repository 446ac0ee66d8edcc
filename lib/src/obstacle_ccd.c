/* The obstacles as libccd convex shapes: support and centre callbacks, and
 * the tyre's broad-phase query (does its cylindrical envelope overlap an
 * obstacle?) through libccd's Minkowski Portal Refinement. Every ccd_t is
 * set up on the stack per call: no global state, safe from any thread. */
#include <math.h>

#include "obstacle_ccd.h"
#include "skog/error.h"

/* Bounds for libccd's loops that honour max_iterations (GJK, EPA, the MPR
 * penetration search): smooth shapes reach 1e-9 m in a few dozen. */
#define SK_CCD_MAX_ITERATIONS 500

void sk_obstacle_ccd_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out) {
  sk_obstacle_support(obj, dir->v, out->v);
}

void sk_obstacle_ccd_center(const void *obj, ccd_vec3_t *out) { sk_obstacle_interior(obj, out->v); }

void sk_ccd_setup(ccd_t *ccd, double tol) {
  CCD_INIT(ccd);
  ccd->max_iterations = SK_CCD_MAX_ITERATIONS;
  ccd->mpr_tolerance = tol;
  ccd->epa_tolerance = tol;
  ccd->dist_tolerance = tol;
}

/* The solid cylinder: centre c, unit axis u, radius r, half width w. */
typedef struct {
  double c[3], u[3], r, w;
} tyre_envelope;

static void envelope_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out) {
  const tyre_envelope *e = obj;
  const double *d = dir->v;
  double du = d[0] * e->u[0] + d[1] * e->u[1] + d[2] * e->u[2];
  double q[3], len = 0;
  for (int i = 0; i < 3; i++) {
    q[i] = d[i] - du * e->u[i]; /* d across the axis: towards the rim */
    len += q[i] * q[i];
  }
  len = sqrt(len);
  double rim = len > 0 ? e->r / len : 0.0, side = du < 0 ? -e->w : e->w;
  for (int i = 0; i < 3; i++) out->v[i] = e->c[i] + side * e->u[i] + rim * q[i];
}

static void envelope_center(const void *obj, ccd_vec3_t *out) {
  const tyre_envelope *e = obj;
  for (int i = 0; i < 3; i++) out->v[i] = e->c[i];
}

/* libccd's MPR intersection test has no iteration bound (only its
 * penetration search has one): it ends when a new support point no longer
 * advances the portal by mpr_tolerance, which a tolerance far above
 * rounding guarantees in practice. As a guard all the same, the
 * obstacle's support mapping counts its calls; past the budget it answers
 * a point far out along the query direction, which makes the portal engulf
 * the origin within a few steps, so that a runaway call ends as "overlap":
 * the answer a broad phase can afford to get wrong. */
typedef struct {
  const sk_obstacle *ob;
  unsigned long *calls, budget;
  double far;
} guarded_obstacle;

static void guarded_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out) {
  const guarded_obstacle *g = obj;
  if (++*g->calls <= g->budget) {
    sk_obstacle_support(g->ob, dir->v, out->v);
    return;
  }
  const double *d = dir->v;
  double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), c[3];
  sk_obstacle_interior(g->ob, c);
  for (int i = 0; i < 3; i++) out->v[i] = c[i] + (len > 0 ? g->far * d[i] / len : 0.0);
}

static void guarded_center(const void *obj, ccd_vec3_t *out) {
  const guarded_obstacle *g = obj;
  sk_obstacle_interior(g->ob, out->v);
}

int sk_obstacle_touches_cylinder_budget(const sk_obstacle *ob, const double centre[3],
                                        const double axis[3], double radius, double half_width,
                                        unsigned long budget) {
  if (!ob || !centre || !axis) return SKOG_EINVAL;
  double len = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!isfinite(len) || !(len > 0) || !isfinite(radius) || !(radius >= 0) ||
      !isfinite(half_width) || !(half_width >= 0))
    return SKOG_EINVAL;
  tyre_envelope e = {{0, 0, 0}, {0, 0, 0}, radius, half_width};
  double scale = radius + half_width;
  for (int i = 0; i < 3; i++) {
    if (!isfinite(centre[i])) return SKOG_EINVAL;
    e.c[i] = centre[i];
    e.u[i] = axis[i] / len;
  }
  /* Bounding boxes first: exact for the cylinder, cheap, and most pairs
   * end here. */
  for (int i = 0; i < 3; i++) {
    double ext = fabs(e.u[i]) * e.w + e.r * sqrt(fmax(0.0, 1.0 - e.u[i] * e.u[i]));
    if (e.c[i] + ext < ob->lo[i] || e.c[i] - ext > ob->hi[i]) return 0;
    scale = fmax(scale, ob->hi[i] - ob->lo[i]);
  }
  scale = fmax(1.0, scale);
  unsigned long calls = 0;
  guarded_obstacle g = {ob, &calls, budget, 1e6 * scale};
  ccd_t ccd;
  /* A tolerance far above rounding at this scale (1e-16), far below what
   * a tyre element resolves. */
  sk_ccd_setup(&ccd, 1e-9 * scale);
  ccd.support1 = guarded_support;
  ccd.center1 = guarded_center;
  ccd.support2 = envelope_support;
  ccd.center2 = envelope_center;
  return ccdMPRIntersect(&g, &e, &ccd) ? 1 : 0;
}

int sk_obstacle_touches_cylinder(const sk_obstacle *ob, const double centre[3],
                                 const double axis[3], double radius, double half_width) {
  return sk_obstacle_touches_cylinder_budget(ob, centre, axis, radius, half_width,
                                             SK_CCD_SUPPORT_BUDGET);
}
