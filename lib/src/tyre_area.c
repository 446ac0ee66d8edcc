/* Contact area (model.md §11): the flat-ground super-ellipse of (37)-(39)
 * and the element count of (40)-(42). */
#define _DEFAULT_SOURCE /* lgamma_r: lgamma writes the sign to a global (signgam),
                         * a data race when tyres step on threads */
#include <math.h>

#include "tyre_internal.h"

double sk_superellipse_area(double a, double b, double n) {
  if (!(a > 0 && b > 0 && n > 0)) return 0;
  /* 4ab G(1+1/n)^2 / G(1+2/n), through lgamma so that a large n cannot
   * overflow: the ratio tends to 1 (the rectangle). */
  int sign;
  double g = exp(2.0 * lgamma_r(1.0 + 1.0 / n, &sign) - lgamma_r(1.0 + 2.0 / n, &sign));
  return 4.0 * a * b * g;
}

double sk_tyre_area_superellipse(const skog_tyre *t, double delta) {
  const double r0 = t->p.unloaded_radius;
  if (!(delta > 0)) return 0;
  if (delta > r0) delta = r0;
  double half_length = sqrt(r0 * r0 - (r0 - delta) * (r0 - delta));
  return sk_superellipse_area(half_length, t->p.contact_half_width, t->p.superellipse_n);
}

double sk_tyre_area_elements(const skog_tyre *t) {
  double area = 0;
  for (int j = 0; j < t->nd; j++) area += t->dres[j].count * t->disc[j].area;
  return area;
}
