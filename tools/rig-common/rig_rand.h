/* A seeded generator for synthetic measurement noise: splitmix64 and the
 * Box-Muller transform. The same seed gives the same numbers on every
 * machine (no libc rand). */
#ifndef RIG_RAND_H
#define RIG_RAND_H

#include <math.h>
#include <stdint.h>

#include "tool_util.h"

typedef struct {
  uint64_t s;
  int have_spare;
  double spare;
} rig_rand;

static inline void rig_rand_seed(rig_rand *r, uint64_t seed) {
  r->s = seed, r->have_spare = 0, r->spare = 0;
}

static inline uint64_t rig_rand_next(rig_rand *r) { return tool_splitmix64(&r->s); }

/* Uniform in (0, 1). */
static inline double rig_rand_uniform(rig_rand *r) {
  return ((double)(rig_rand_next(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* Standard normal. */
static inline double rig_rand_normal(rig_rand *r) {
  if (r->have_spare) return r->have_spare = 0, r->spare;
  double u = rig_rand_uniform(r), v = rig_rand_uniform(r);
  double m = sqrt(-2.0 * log(u)), a = 2 * TOOL_PI * v;
  r->spare = m * sin(a), r->have_spare = 1;
  return m * cos(a);
}

#endif
