/* An analytic stony track for tests and the bench: gently undulating
 * ground with paraboloid stones (the report's Fig. 29) whose rims are
 * rounded into the ground, so that the surface is C1:
 *   z = h (1 - 2 rho^2)      for rho = r / R <= 1/2   (the paraboloid top)
 *   z = 2 h (1 - rho)^2      for 1/2 <= rho <= 1      (the fillet)
 * The curvature is bounded (|z''| <= 4 h / R^2 on a stone), and a survey
 * of it can be made as a crew would: ground on a jittered lattice, rings
 * of points on each stone. Seeded, so every run sees the same field. */
#ifndef G2G_STONE_FIELD_H
#define G2G_STONE_FIELD_H

#include <stddef.h>

#include "g2g.h"

typedef struct {
  double cx, cy, R, h;
} sf_stone;

typedef struct {
  double len, width;
  sf_stone stones[64];
  size_t nstones;
} sf_field;

/* A field of len x width metres (x along, y across from 0) with stones
 * 0.1 to 0.4 m high and 0.25 to 0.5 m in radius that do not overlap. */
void sf_make(sf_field *f, unsigned seed, double len, double width, size_t nstones);

/* Height and gradient; curv: the largest |second directional derivative|
 * at (x, y) (may be NULL). */
double sf_eval(const sf_field *f, double x, double y, double *zx, double *zy, double *curv);

/* The largest |second derivative| anywhere. */
double sf_max_curvature(const sf_field *f);

/* A crew's survey: ground points on a jittered lattice of spacing
 * ground_step (none inside stones) and on each stone its top and rings at
 * rho = 0.3, 0.6, 0.85 and the foot ring at 1.1, ring_points on the outer
 * ones. Exact heights. */
int sf_survey(const sf_field *f, unsigned seed, double ground_step, int ring_points, g2g_mesh *out);

/* n points: the field's edges at the points' mean spacing, the rest
 * uniformly at random inside (for the bench). */
int sf_random(const sf_field *f, unsigned seed, size_t n, g2g_mesh *out);

/* A small deterministic generator (xorshift64*), uniform in [0, 1). */
double sf_rand(unsigned long long *state);

#endif
