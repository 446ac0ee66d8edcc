/* Convex obstacles: placeholder until the libccd primitives land. */
#include "error_report.h"
#include "obstacle.h"

int sk_obstacle_prepare(const skog_obstacle *desc, sk_obstacle *out, skog_error *err) {
  (void)desc;
  (void)out;
  return sk_fail(err, SKOG_EUNSUPPORTED, "obstacles are not implemented yet");
}

int sk_obstacle_top(const sk_obstacle *ob, double x, double y, double *z, double grad[2]) {
  (void)ob, (void)x, (void)y, (void)z, (void)grad;
  return 0;
}

int sk_obstacle_raycast(const sk_obstacle *ob, const double origin[3], const double dir[3],
                        double max_dist, double *t, double normal[3]) {
  (void)ob, (void)origin, (void)dir, (void)max_dist, (void)t, (void)normal;
  return 0;
}
