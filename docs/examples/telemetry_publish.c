/* A simulator's telemetry, the smallest form: one default tyre rolls over
 * flat ground for 100 steps of 1 ms and its outputs go to an LCM log every
 * step (channels SKOG_RUN and SKOG_TYRES, docs/telemetry.md). Read it back
 * with `skog-log info LOG`, `skog-log csv LOG SKOG_TYRES`, lcm-logplayer
 * or Python.
 *
 *   telemetry_publish LOG.lcm
 *
 * Build: cc telemetry_publish.c $(pkg-config --cflags --libs skog-telemetry) */
#include <skog/skog.h>
#include <skog/skog_telemetry.h>

#include <stdio.h>

int main(int argc, char **argv) {
  if (argc != 2) return fprintf(stderr, "usage: telemetry_publish LOG.lcm\n"), 2;
  skog_error err;
  skog_terrain *ground = NULL;
  skog_tyre_params *params = NULL;
  skog_tyre *tyre = NULL;
  skog_telemetry *tel = NULL;
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = argv[1]; /* a plain path: a log file, written directly */
  skog_telemetry_run run = SKOG_TELEMETRY_RUN_INIT;
  const char *names[] = {"test_wheel"};
  run.machine = "telemetry_publish", run.contact = "skog", run.dt = 0.001;
  run.ntyres = 1, run.tyre_names = names;
  if (skog_terrain_create_plane(0, 0, 0, 0.8, &ground, &err) ||
      skog_tyre_params_default(&params, &err) || skog_tyre_create(params, &tyre, &err) ||
      skog_telemetry_open(&opt, &tel, &err) || skog_telemetry_run_info(tel, &run, &err))
    return fprintf(stderr, "telemetry_publish: %s\n", err.message), 1;

  double r0 = 0;
  skog_tyre_params_get(params, "UNLOADED_RADIUS", &r0);
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT; /* axis +y, to the wheel's left */
  w.centre[2] = r0 - 0.04;
  w.velocity[0] = 1.0;
  w.angular_velocity[1] = 1.0 / (r0 - 0.03); /* rolling forward: + about the axis */
  skog_tyre_output out = SKOG_TYRE_OUTPUT_INIT;
  for (int step = 1; step <= 100; step++) { /* steps are numbered from 1, as skog-sim's */
    w.centre[0] += 0.001 * w.velocity[0];
    if (skog_tyre_step(tyre, ground, &w, 0.001, &out) != SKOG_OK ||
        skog_telemetry_begin_step(tel, step, 0.001 * step, w.centre[0]) != SKOG_OK ||
        skog_telemetry_tyres(tel, &out, 1, &err) < 0)
      return fprintf(stderr, "telemetry_publish: step %d failed\n", step), 1;
  }
  int rc = skog_telemetry_close(tel);
  skog_tyre_free(tyre);
  skog_tyre_params_free(params);
  skog_terrain_free(ground);
  if (rc != SKOG_OK) return fprintf(stderr, "telemetry_publish: writing %s failed\n", argv[1]), 1;
  printf("100 steps published to %s\n", argv[1]);
  return 0;
}
