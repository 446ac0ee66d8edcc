/* Telemetry speed: messages per second the module writes to a log file and
 * skog-log reads back (scan and bounded decode; CSV); and the cost of
 * logging a 1 kHz, 8-tyre run on the stony grid (demo_machine: every tyre
 * stepped by skog_tyre_step), every step of SKOG_TYRES and SKOG_STATE and
 * the elements at 20 Hz, against the same run without logging. Checks that
 * the log holds every message (exit 1 if not); prints the time ratio and
 * asserts nothing about time. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "demo_machine.h"
#include "skog_telemetry.h"
#include "sl_cmd.h"

#define RUN_SECONDS 5.0 /* simulated: 5000 steps at 1 ms */
#define REPEATS 5       /* the fastest of each, against the noise of a shared machine */

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The process's CPU time (user and system: the kernel's copy of the log
 * into the page cache is part of the cost), which other jobs on a shared
 * machine disturb far less than the wall clock. */
static double cpu(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what, const skog_error *err) {
  fprintf(stderr, "bench_telemetry: %s: %s\n", what, err ? err->message : "");
  exit(1);
}

/* One run of the demo machine; with a log path, telemetry to it. CPU
 * seconds, wall seconds in *wall, and the wall seconds spent inside the
 * publishing code (demo_publish_seconds) in *inside. */
static double run(const char *log, double *wall, double *inside) {
  skog_error err = {0, ""};
  demo_config cfg = DEMO_CONFIG_INIT;
  cfg.time = RUN_SECONDS;
  demo_machine *d = NULL;
  if (demo_create(&cfg, &d, &err) != SKOG_OK) die("demo", &err);
  skog_telemetry *tel = NULL;
  double w0 = now(), t0 = cpu();
  if (log) {
    skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
    opt.url = log;
    if (skog_telemetry_open(&opt, &tel, &err) != SKOG_OK) die("open", &err);
    skog_telemetry_run info = SKOG_TELEMETRY_RUN_INIT;
    info.ntyres = demo_tyre_count(d);
    info.tyre_names = demo_tyre_names(d);
    info.dt = cfg.dt;
    if (skog_telemetry_run_info(tel, &info, &err) != SKOG_OK) die("run_info", &err);
  }
  for (int64_t s = 0; s < demo_steps(d); s++)
    if (demo_step(d, tel, &err) != SKOG_OK) die("step", &err);
  if (skog_telemetry_close(tel) != SKOG_OK) die("close", NULL); /* flushed inside the timing */
  double t = cpu() - t0;
  *wall = now() - w0;
  *inside = demo_publish_seconds(d);
  demo_free(d);
  return t;
}

static const sl_channel *find(const sl_channels *tab, const char *name) {
  for (size_t i = 0; i < tab->n; i++)
    if (strcmp(tab->ch[i].name, name) == 0) return &tab->ch[i];
  return NULL;
}

int main(void) {
  char dir[] = "/tmp/skog-bench-telemetry-XXXXXX";
  if (!mkdtemp(dir)) die("mkdtemp", NULL);
  char log[128], flood[128];
  snprintf(log, sizeof log, "%s/run.lcm", dir);
  snprintf(flood, sizeof flood, "%s/flood.lcm", dir);
  skog_error err = {0, ""};

  /* Writing: 8-tyre SKOG_TYRES messages as fast as they go. */
  const int nmsg = 50000;
  skog_tyre_output out[8];
  /* Every number a full-precision value, as a real run's are: CSV
   * formatting costs by the digits (a log of zeros converts ten times
   * faster than a skog-sim log). */
  for (int i = 0; i < 8; i++) {
    out[i] = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
    double *d[] = {&out[i].force[0], &out[i].force[1], &out[i].force[2], &out[i].moment[0],
                   &out[i].moment[1], &out[i].moment[2], &out[i].fx, &out[i].fy, &out[i].fz,
                   &out[i].mx, &out[i].my, &out[i].mz, &out[i].slip_ratio, &out[i].slip_angle,
                   &out[i].deflection, &out[i].rolling_radius, &out[i].area_superellipse,
                   &out[i].area_elements, &out[i].mean_pressure, &out[i].contact_point[0],
                   &out[i].contact_point[1], &out[i].contact_point[2], &out[i].contact_normal[0],
                   &out[i].contact_normal[1], &out[i].contact_normal[2]};
    for (size_t k = 0; k < sizeof d / sizeof d[0]; k++) *d[k] = 20000.0 / (3.0 + (double)(i + k)) + 1e-3 / 7;
    out[i].elements_in_contact = 35 + i;
  }
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = flood;
  skog_telemetry *tel = NULL;
  if (skog_telemetry_open(&opt, &tel, &err) != SKOG_OK) die("open", &err);
  double t0 = now();
  for (int k = 0; k < nmsg; k++) {
    skog_telemetry_begin_step(tel, k, k * 1e-3, 0);
    if (skog_telemetry_tyres(tel, out, 8, &err) != 1) die("tyres", &err);
  }
  if (skog_telemetry_close(tel) != SKOG_OK) die("close", NULL);
  double tw = now() - t0;

  /* Reading: skog-log's scan (every record framed, typed, decoded). */
  sl_registry reg;
  if (sl_registry_init(&reg) != 0) die("registry", NULL);
  const uint8_t *buf;
  size_t len;
  size_t shrunk; /* the length the file had if it was cut while read */
  if (sl_read_file(flood, &buf, &len, &shrunk) != 0) die("map", NULL);
  FILE *null = fopen("/dev/null", "w");
  sl_ctx ctx = {null, stderr, &reg, flood, ""};
  sl_channels tab;
  sl_scan_totals tot;
  t0 = now();
  if (sl_scan(&ctx, buf, len, &tab, &tot) != 0) die("scan", NULL);
  double tr = now() - t0;
  const sl_channel *c = find(&tab, "SKOG_TYRES");
  if (!c || c->count != (uint64_t)nmsg || c->bad) die("flood log incomplete", NULL);
  sl_channels_free(&tab);
  t0 = now();
  if (sl_csv(&ctx, buf, len, "SKOG_TYRES") != 0) die("csv", NULL);
  double tc = now() - t0;
  size_t msg_bytes = len / (size_t)nmsg;
  sl_free_file(buf);
  printf("SKOG_TYRES (8 tyres, %zu bytes a record), %d messages:\n", msg_bytes, nmsg);
  printf("  written by skog_telemetry (file://)   %10.0f msg/s  %7.1f MB/s\n", nmsg / tw,
         (double)len / tw / 1e6);
  printf("  read by skog-log (frame, type, decode) %9.0f msg/s  %7.1f MB/s\n", nmsg / tr,
         (double)len / tr / 1e6);
  printf("  read by skog-log csv (to /dev/null)    %9.0f msg/s\n", nmsg / tc);

  /* The cost of logging a 1 kHz run. */
  double bare = 1e30, logged = 1e30, bare_wall = 1e30, logged_wall = 1e30, share = 1e30;
  for (int r = 0; r < REPEATS; r++) {
    double wa, wb, ia, ib, a = run(NULL, &wa, &ia), b = run(log, &wb, &ib);
    if (ib / wb < share) share = ib / wb;
    if (a < bare) bare = a;
    if (b < logged) logged = b;
    if (wa < bare_wall) bare_wall = wa;
    if (wb < logged_wall) logged_wall = wb;
  }
  if (sl_read_file(log, &buf, &len, &shrunk) != 0) die("map", NULL);
  if (sl_scan(&ctx, buf, len, &tab, &tot) != 0) die("scan", NULL);
  long steps = (long)(RUN_SECONDS * 1000 + 0.5);
  int complete = !tot.truncated && !tot.skipped_stretches;
  const sl_channel *ty = find(&tab, "SKOG_TYRES"), *st = find(&tab, "SKOG_STATE");
  complete &= ty && ty->count == (uint64_t)steps && !ty->bad;
  complete &= st && st->count == (uint64_t)steps && !st->bad;
  uint64_t nel = 0;
  for (size_t i = 0; i < tab.n; i++)
    if (strncmp(tab.ch[i].name, "SKOG_ELEMENTS_", 14) == 0) nel += tab.ch[i].count;
  complete &= nel == 8 * (uint64_t)(RUN_SECONDS * 20 + 0.5);
  /* Every step's utime present exactly once: 1 ms apart from 1 ms. */
  for (size_t k = 0; complete && ty && k < ty->ntimes; k++)
    complete &= ty->times[k] == (int64_t)(k + 1) * 1000;
  double ratio = (logged - bare) / bare;
  printf("1 kHz run, 8 tyres on the stony grid, %.0f s simulated (%ld steps), best of %d:\n",
         RUN_SECONDS, steps, REPEATS);
  printf("  without logging %8.3f s CPU, %.3f s wall (%.2f x real time)\n", bare, bare_wall,
         RUN_SECONDS / bare_wall);
  printf("  with logging    %8.3f s CPU, %.3f s wall; log %.1f MB: %llu SKOG_TYRES, %llu SKOG_STATE, "
         "%llu element messages\n",
         logged, logged_wall, (double)len / 1e6, ty ? (unsigned long long)ty->count : 0ULL,
         st ? (unsigned long long)st->count : 0ULL, (unsigned long long)nel);
  printf("  logging cost    %+7.2f %% of the run's CPU time (wall: %+.2f %%), against the run\n"
         "                  without logging (a difference of two noisy times)\n",
         100 * ratio, 100 * (logged_wall - bare_wall) / bare_wall);
  printf("  inside logging  %7.2f %% of the logged run's wall time, timed around the calls\n"
         "                  (the steadier figure; target: under 5 %%)\n", 100 * share);
  printf("  every step logged: %s\n", complete ? "yes, no loss" : "NO: messages missing");
  sl_channels_free(&tab);
  sl_free_file(buf);
  sl_registry_free(&reg);
  fclose(null);
  unlink(log);
  unlink(flood);
  rmdir(dir);
  return complete ? 0 : 1;
}
