/* Speed of skog_tyre_step for the default tyre (5 discs x 72 elements):
 * on flat ground (an analytic plane and a flat bicubic grid) and on a
 * stony grid (bicubic and bilinear), rolling at 1 m/s with dt = 1 ms.
 * Each line: the fast path's CPU microseconds per step (this thread's CPU
 * time, one core: wall time wanders on a shared machine), elements per
 * second (all 360, the rate at which the ring is evaluated), how many
 * element rays were searched and how many touched; beside it the baseline
 * measured in the same run, the reference path (every element raycast
 * with skog_terrain_raycast, no culling, the whole ring solved rather
 * than a window), and the ratio. docs/model.md
 * ("Speed") has the instruction counts. Asserts nothing about time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "skog/skog.h"
#include "stony_grid.h"
#include "tyre_internal.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
  double us;       /* CPU microseconds per step */
  double passes, newton; /* the ring solve: active-set passes and Newton steps per disc solved */
  double window;   /* elements solved per disc (the window; the ring's N on the reference path) */
  double searched; /* element rays searched per step */
  double touching; /* elements in contact per step */
} sk_bench_result;

static sk_bench_result run(skog_tyre *tyre, const skog_terrain *terrain, int path, int steps) {
  sk_tyre_set_path(tyre, path);
  skog_tyre_reset(tyre);
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  const double dt = 1e-3, speed = 1.0, r0 = 0.6666;
  w.centre[0] = 1.0, w.centre[1] = 2.0, w.centre[2] = r0 - 0.05;
  w.velocity[0] = speed;
  w.angular_velocity[1] = speed / (r0 - 0.05);
  long searched = 0, touching = 0;
  sk_ring_stats st0 = tyre->ring_stats;
  double t0 = now();
  for (int k = 0; k < steps; k++) {
    /* The same stretch of ground on both paths: 2 m, stepped to fit. */
    w.centre[0] = 1.0 + 2.0 * k / steps;
    if (skog_tyre_step(tyre, terrain, &w, dt, &o) != SKOG_OK) {
      fprintf(stderr, "step failed\n");
      exit(1);
    }
    searched += tyre->searched;
    touching += o.elements_in_contact;
  }
  double us = (now() - t0) / steps * 1e6;
  long solves = tyre->ring_stats.solves - st0.solves;
  double per = solves > 0 ? 1.0 / (double)solves : 0;
  sk_bench_result r = {us,
                       (double)(tyre->ring_stats.active_set_passes - st0.active_set_passes) * per,
                       (double)(tyre->ring_stats.newton_steps - st0.newton_steps) * per,
                       (double)(tyre->ring_stats.elements - st0.elements) * per,
                       (double)searched / steps, (double)touching / steps};
  return r;
}

/* One ground: the ring (the default) on the fast path, beside the first
 * build's literal rule on the same fast path and the ring on the
 * every-element reference path; the ring's own share is the difference
 * to the literal rule (the same search, the same friction). */
static void line(const char *name, skog_tyre *tyre, skog_tyre *literal,
                 const skog_terrain *terrain, int steps) {
  sk_bench_result f = run(tyre, terrain, SK_TYRE_PATH_FAST, steps);
  sk_bench_result l = run(literal, terrain, SK_TYRE_PATH_FAST, steps);
  sk_bench_result r = run(tyre, terrain, SK_TYRE_PATH_REFERENCE, steps / 20);
  double n = (double)skog_tyre_element_count(tyre);
  printf("  %-28s %6.2f us/step %5.1f M elem/s %5.1f searched %4.1f touching; ring %4.0f %% "
         "(%.2f passes, %.2f Newton, %.1f of %d elements a disc) | first build %6.2f us (%.2fx) | "
         "reference %6.1f us (%.1fx)\n",
         name, f.us, n / f.us, f.searched, f.touching, 100 * (f.us - l.us) / f.us, f.passes,
         f.newton, f.window, tyre->ne, l.us, f.us / l.us, r.us, r.us / f.us);
}

int main(void) {
  skog_tyre_params *p = NULL;
  skog_tyre *tyre = NULL;
  skog_error err;
  skog_tyre *literal = NULL;
  if (skog_tyre_params_default(&p, &err) != SKOG_OK || skog_tyre_create(p, &tyre, &err) != SKOG_OK ||
      skog_tyre_params_set(p, "INTERRADIAL_MODEL", 0, &err) != SKOG_OK ||
      skog_tyre_create(p, &literal, &err) != SKOG_OK) {
    fprintf(stderr, "%s\n", err.message);
    return 1;
  }
  skog_terrain *plane = NULL, *flat = stony_grid(1), *stony = stony_grid(0);
  skog_terrain_create_plane(0, 0, 0, 0.8, &plane, &err);
  if (!plane || !flat || !stony) return 1;
  printf("default tyre: %zu elements, dt 1 ms, 1 m/s, centre 5 cm below the free radius\n",
         skog_tyre_element_count(tyre));
  const int steps = 20000;
  printf("  %-28s %s\n", "ground", "the ring, fast path (CPU, one core) | baselines");
  line("flat plane", tyre, literal, plane, steps);
  line("flat grid (2 cm, bicubic)", tyre, literal, flat, steps);
  line("stony grid (2 cm, bicubic)", tyre, literal, stony, steps);
  skog_terrain_set_interpolation(stony, SKOG_INTERP_BILINEAR);
  line("stony grid (2 cm, bilinear)", tyre, literal, stony, steps);
  skog_tyre_free(tyre);
  skog_tyre_free(literal);
  skog_tyre_params_free(p);
  skog_terrain_free(plane);
  skog_terrain_free(flat);
  skog_terrain_free(stony);
  return 0;
}
