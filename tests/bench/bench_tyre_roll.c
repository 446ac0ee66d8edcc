/* The tyre's roll for instruction counts: the default tyre rolled 2 m at
 * 1 m/s, 1 mm a step (dt 1 ms), centre 5 cm below the free radius, as
 * bench_tyre rolls it, on one ground; prints the microseconds a step (one
 * core) and a checksum of every output, so that two builds can be told
 * apart to the bit. docs/model.md's instruction counts are
 *
 *   valgrind --tool=callgrind --toggle-collect=skog_tyre_step \
 *     build/bench/bench_tyre_roll stony
 *
 * (the grid's creation left out), divided by the 2000 steps.
 *
 *   bench_tyre_roll [plane|slope|flat|stony|bilinear] [STEPS] [--dump]
 *
 * --dump prints each step's outputs in hex instead of the checksum. With
 * no ground named, every ground in turn. Asserts nothing about time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "skog/skog.h"
#include "stony_grid.h"

static skog_terrain *ground_named(const char *name) {
  skog_terrain *t = NULL;
  skog_error err;
  if (!strcmp(name, "plane")) skog_terrain_create_plane(0, 0, 0, 0.8, &t, &err);
  else if (!strcmp(name, "slope")) skog_terrain_create_plane(0.01, 0.1, -0.05, 0.8, &t, &err);
  else if (!strcmp(name, "flat")) t = stony_grid(1);
  else if (!strcmp(name, "stony")) t = stony_grid(0);
  else if (!strcmp(name, "bilinear") && (t = stony_grid(0)))
    skog_terrain_set_interpolation(t, SKOG_INTERP_BILINEAR);
  return t;
}

/* FNV-1a over the bytes of the outputs. */
static unsigned long long fnv(unsigned long long h, const void *p, size_t n) {
  const unsigned char *b = p;
  for (size_t k = 0; k < n; k++) h = (h ^ b[k]) * 1099511628211ULL;
  return h;
}

static int roll(const char *name, int steps, int dump) {
  skog_terrain *t = ground_named(name);
  skog_tyre_params *p = NULL;
  skog_tyre *tyre = NULL;
  skog_error err;
  if (!t || skog_tyre_params_default(&p, &err) || skog_tyre_create(p, &tyre, &err)) {
    fprintf(stderr, "bench_tyre_roll: %s: cannot set up\n", name);
    return 1;
  }
  skog_tyre_params_free(p);
  const double dt = 1e-3, speed = 1.0, r0 = 0.6666;
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[1] = 2.0, w.centre[2] = r0 - 0.05;
  w.velocity[0] = speed;
  w.angular_velocity[1] = speed / (r0 - 0.05);
  unsigned long long h = 1469598103934665603ULL;
  clock_t c0 = clock();
  for (int k = 0; k < steps; k++) {
    w.centre[0] = 1.0 + 2.0 * k / steps;
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    if (skog_tyre_step(tyre, t, &w, dt, &o) != SKOG_OK) {
      fprintf(stderr, "bench_tyre_roll: %s: step %d failed\n", name, k);
      return 1;
    }
    if (dump)
      printf("%d %d %a %a %a %a %a %a %a %a %a\n", k, o.elements_in_contact, o.force[0], o.force[1],
             o.force[2], o.moment[0], o.moment[1], o.moment[2], o.slip_ratio, o.slip_angle,
             o.deflection);
    h = fnv(h, o.force, sizeof o.force);
    h = fnv(h, o.moment, sizeof o.moment);
    h = fnv(h, &o.deflection, sizeof o.deflection);
  }
  double us = 1e6 * (double)(clock() - c0) / CLOCKS_PER_SEC / steps;
  if (!dump) printf("  %-9s %6d steps  %7.2f us/step (CPU)  outputs %016llx\n", name, steps, us, h);
  skog_tyre_free(tyre);
  skog_terrain_free(t);
  return 0;
}

int main(int argc, char **argv) {
  const char *name = NULL;
  int steps = 2000, dump = 0;
  for (int k = 1; k < argc; k++) {
    if (!strcmp(argv[k], "--dump"))
      dump = 1;
    else if (argv[k][0] >= '0' && argv[k][0] <= '9')
      steps = atoi(argv[k]);
    else
      name = argv[k];
  }
  if (steps < 1) steps = 1;
  const char *all[] = {"plane", "slope", "flat", "stony", "bilinear"};
  const size_t grounds = sizeof all / sizeof all[0];
  if (name) {
    size_t k = 0;
    while (k < grounds && strcmp(all[k], name)) k++;
    if (k == grounds) {
      fprintf(stderr, "bench_tyre_roll: unknown ground '%s' (plane, slope, flat, stony, bilinear)\n", name);
      return 2;
    }
    return roll(name, steps, dump);
  }
  printf("The default tyre rolled 2 m in %d steps (bench_tyre's roll), one ground at a time:\n", steps);
  for (size_t k = 0; k < grounds; k++)
    if (roll(all[k], steps, 0)) return 1;
  return 0;
}
