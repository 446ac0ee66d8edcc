/* Private: the few 3-vector operations the tyre modules share. */
#ifndef SK_VEC3_H
#define SK_VEC3_H

#include <math.h>

static inline double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out = a x b; out may alias a or b. */
static inline void cross3(const double a[3], const double b[3], double out[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x, out[1] = y, out[2] = z;
}

/* Scales v to unit length; 0 if it is too short to have a direction.
 * The inputs are bounded (axes, and normals (-z_x, -z_y, 1) whose slopes
 * the terrain caps), so the plain form cannot overflow. */
static inline int normalize3(double v[3]) {
  double len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (!(len2 > 1e-300) || !isfinite(len2)) return 0;
  double inv = 1.0 / sqrt(len2);
  v[0] *= inv, v[1] *= inv, v[2] *= inv;
  return 1;
}

#endif
