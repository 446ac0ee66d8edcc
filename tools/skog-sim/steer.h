/* A steering profile (docs/skog-sim.md): the articulation angle to hold
 * against the distance travelled, as "distance_m angle_deg" lines,
 * distances strictly increasing; linear between points, held beyond the
 * ends. '#' starts a comment. */
#ifndef SKOG_SIM_STEER_H
#define SKOG_SIM_STEER_H

#include <stddef.h>

#include "skog/error.h"

#define STEER_MAX_POINTS 100000

typedef struct {
  size_t n;
  double *s;     /* m */
  double *angle; /* rad */
} steer_profile;

int steer_parse(const char *text, size_t size, const char *name, steer_profile *out,
                skog_error *err);
int steer_load(const char *path, steer_profile *out, skog_error *err);
/* The angle at distance d (0 for an empty profile). */
double steer_at(const steer_profile *p, double d);
void steer_free(steer_profile *p);

#endif
