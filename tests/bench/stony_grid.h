/* The benches' stony ground (bench_tyre, bench_tyre_roll): 24 m x 4 m at
 * 2 cm, a flat base with stones (paraboloids of radius 5-15 cm, 2-8 cm
 * high), about 6 per square metre, the same stones every run. */
#ifndef SKOG_BENCH_STONY_GRID_H
#define SKOG_BENCH_STONY_GRID_H

#include <stdio.h>
#include <stdlib.h>

#include "skog/skog.h"

/* A deterministic generator, so that every run sees the same stones. */
static double uniform(unsigned long *state) {
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) / 9007199254740992.0;
}

/* The stony grid (flat: the base alone), bicubic. */
static skog_terrain *stony_grid(int flat) {
  const size_t nx = 1201, ny = 201;
  const double dx = 0.02;
  double *z = calloc(nx * ny, sizeof *z);
  if (!z) return NULL;
  unsigned long seed = 12345;
  int stones = flat ? 0 : (int)(6 * 24 * 4);
  for (int k = 0; k < stones; k++) {
    double cx = 24 * uniform(&seed), cy = 4 * uniform(&seed);
    double R = 0.05 + 0.10 * uniform(&seed), H = 0.02 + 0.06 * uniform(&seed);
    long i0 = (long)((cx - R) / dx), i1 = (long)((cx + R) / dx) + 1;
    long j0 = (long)((cy - R) / dx), j1 = (long)((cy + R) / dx) + 1;
    for (long j = j0 < 0 ? 0 : j0; j <= j1 && j < (long)ny; j++)
      for (long i = i0 < 0 ? 0 : i0; i <= i1 && i < (long)nx; i++) {
        double x = (double)i * dx - cx, y = (double)j * dx - cy, rr = (x * x + y * y) / (R * R);
        if (rr < 1) {
          double h = H * (1 - rr);
          if (h > z[(size_t)j * nx + (size_t)i]) z[(size_t)j * nx + (size_t)i] = h;
        }
      }
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = dx, d.dy = dx, d.z = z;
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_create_grid(&d, &t, &err) != SKOG_OK) fprintf(stderr, "%s\n", err.message);
  free(z);
  return t;
}

#endif
