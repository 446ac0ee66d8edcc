/* The first crossing of a ray with a callback terrain that gives no
 * raycast of its own: march on ops.sample and refine.
 *
 * The library cannot know how fine an embedder's ground is, so it steps a
 * fixed SK_MARCH_STEP (5 mm) along the ray, or max_t / SK_MARCH_MAX_STEPS
 * when the ray is longer than that many steps (bounded work: at most
 * SK_MARCH_MAX_STEPS + 1 steps). Between two samples the gap is modelled
 * as the cubic Hermite curve through the sampled gaps and their rates (from
 * the sampled gradient); where that curve dips below zero although both
 * ends are above, the dip is sampled too, which catches most rays that
 * graze a bump between two steps. A feature narrower than a step that the
 * gradients do not announce can still be missed: an embedder who needs
 * exact rays supplies ops.raycast. */
#include <math.h>

#include "raycast_ground.h"

/* Where, in (0, 1), the Hermite curve with values f0, f1 and end rates
 * m0, m1 (per unit of the step) has its least value, if below zero. */
static int hermite_dip(double f0, double m0, double f1, double m1, double *at) {
  /* h(s) = f0 H0 + m0 G0 + f1 H1 + m1 G1; h'(s) = A s^2 + B s + C. */
  double A = 6 * f0 + 3 * m0 - 6 * f1 + 3 * m1;
  double B = -6 * f0 - 4 * m0 + 6 * f1 - 2 * m1;
  double C = m0;
  double roots[2];
  int n = 0;
  if (fabs(A) < 1e-300) {
    if (fabs(B) > 1e-300) roots[n++] = -C / B;
  } else {
    double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      double q = -0.5 * (B + copysign(sqrt(disc), B));
      roots[n++] = q / A;
      if (q != 0) roots[n++] = C / q;
    }
  }
  double best = 0, best_s = -1;
  for (int k = 0; k < n; k++) {
    double s = roots[k];
    if (!(s > 0 && s < 1)) continue;
    double s2 = s * s, s3 = s2 * s;
    double h = f0 * (2 * s3 - 3 * s2 + 1) + m0 * (s3 - 2 * s2 + s) + f1 * (-2 * s3 + 3 * s2) +
               m1 * (s3 - s2);
    if (h < best) best = h, best_s = s;
  }
  if (best_s < 0) return 0;
  *at = best_s;
  return 1;
}

int sk_raycast_march(const skog_terrain *t, const sk_ray *r, double f0, double df0,
                     double max_t, double *t_hit) {
  double steps = ceil(max_t / SK_MARCH_STEP);
  if (steps < 1) steps = 1;
  if (steps > SK_MARCH_MAX_STEPS) steps = SK_MARCH_MAX_STEPS;
  long n = (long)steps;
  double h = max_t / (double)n;
  double ta = 0, fa = f0, dfa = df0;
  for (long k = 1; k <= n; k++) {
    double tb = k == n ? max_t : (double)k * h, fb, dfb;
    int rc = sk_ray_gap(t, r, tb, &fb, &dfb);
    if (rc != SKOG_OK) return rc;
    if (fb <= 0) return sk_ray_refine(t, r, ta, tb, t_hit);
    double s;
    if (hermite_dip(fa, dfa * (tb - ta), fb, dfb * (tb - ta), &s)) {
      double tm = ta + s * (tb - ta), fm, dfm;
      rc = sk_ray_gap(t, r, tm, &fm, &dfm);
      if (rc != SKOG_OK) return rc;
      if (fm <= 0) return sk_ray_refine(t, r, ta, tm, t_hit);
    }
    ta = tb, fa = fb, dfa = dfb;
  }
  return 0;
}
