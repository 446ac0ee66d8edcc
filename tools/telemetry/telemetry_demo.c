/* skog-telemetry-demo: steps default tyres over a plane or a stony grid
 * (demo_machine.h) and publishes their telemetry, so that the telemetry,
 * skog-log and the LCM interop can be tried and tested without skog-sim.
 * docs/telemetry.md. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "demo_machine.h"
#include "skog_telemetry.h"
#include "tool_number.h"

static const char usage[] =
    "usage: skog-telemetry-demo [--lcm URL|PATH] [--time S] [--dt S] [--tyres N]\n"
    "                           [--ground stones|plane] [--speed M/S] [--realtime X]\n"
    "                           [--tyre-rate HZ] [--state-rate HZ] [--element-rate HZ]\n"
    "                           [--element-all] [--prefix P] [--quiet]\n"
    "Steps N default tyres (8: four axle pairs) driven kinematically at --speed over\n"
    "a stony 2 cm grid or a plane, and publishes their LCM telemetry (docs/telemetry.md).\n"
    "  --lcm URL|PATH     LCM URL (udpm://239.255.76.67:7667?ttl=0 streams live), or a\n"
    "                     log file path, written directly (default: skog-demo.lcm)\n"
    "  --time S           simulated time (default 1)\n"
    "  --dt S             step (default 0.001)\n"
    "  --tyres N          1 to 64 (default 8)\n"
    "  --ground G         stones (default) or plane\n"
    "  --speed M/S        forward speed (default 1)\n"
    "  --realtime X       pace the run at X times real time (0, default: as fast as it goes)\n"
    "  --tyre-rate HZ     SKOG_TYRES rate in Hz of simulated time; 0 = every step (default)\n"
    "  --state-rate HZ    SKOG_STATE rate (default 0 = every step)\n"
    "  --element-rate HZ  SKOG_ELEMENTS_<i> rate (default 20); < 0 = never\n"
    "  --element-all      every element in those messages, not only those touching\n"
    "  --prefix P         before every channel name\n"
    "  --quiet            no summary line\n"
    "Prints: steps N tyres N SKOG_RUN N SKOG_TYRES N SKOG_STATE N SKOG_ELEMENTS N\n";

static void die(int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("skog-telemetry-demo: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(code);
}

static double number(const char *opt, const char *v) {
  double x;
  if (tool_option_number(v, &x) != 0) die(2, "%s: not a number: %s", opt, v);
  return x;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  demo_config cfg = DEMO_CONFIG_INIT;
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = "skog-demo.lcm";
  double realtime = 0;
  int quiet = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(usage, stdout);
      return 0;
    }
    if (strcmp(a, "--quiet") == 0) {
      quiet = 1;
      continue;
    }
    if (strcmp(a, "--element-all") == 0) {
      opt.element_all = 1;
      continue;
    }
    if (i + 1 >= argc) die(2, "%s: needs a value (see --help)", a);
    const char *v = argv[++i];
    if (strcmp(a, "--lcm") == 0) opt.url = v;
    else if (strcmp(a, "--time") == 0) cfg.time = number(a, v);
    else if (strcmp(a, "--dt") == 0) cfg.dt = number(a, v);
    else if (strcmp(a, "--tyres") == 0) cfg.ntyres = (int)number(a, v);
    else if (strcmp(a, "--speed") == 0) cfg.speed = number(a, v);
    else if (strcmp(a, "--realtime") == 0) realtime = number(a, v);
    else if (strcmp(a, "--tyre-rate") == 0) opt.tyre_rate = number(a, v);
    else if (strcmp(a, "--state-rate") == 0) opt.state_rate = number(a, v);
    else if (strcmp(a, "--element-rate") == 0) opt.element_rate = number(a, v);
    else if (strcmp(a, "--prefix") == 0) opt.prefix = v;
    else if (strcmp(a, "--ground") == 0) {
      if (strcmp(v, "stones") == 0) cfg.stones = 1;
      else if (strcmp(v, "plane") == 0) cfg.stones = 0;
      else die(2, "--ground: stones or plane, not %s", v);
    } else {
      die(2, "unknown option %s (see --help)", a);
    }
  }
  if (realtime < 0) die(2, "--realtime: not negative");

  skog_error err = {0, ""};
  demo_machine *d = NULL;
  if (demo_create(&cfg, &d, &err) != SKOG_OK) die(2, "%s", err.message);
  skog_telemetry *tel = NULL;
  if (skog_telemetry_open(&opt, &tel, &err) != SKOG_OK) {
    demo_free(d);
    die(1, "%s", err.message);
  }
  skog_telemetry_run run = SKOG_TELEMETRY_RUN_INIT;
  run.machine = "telemetry-demo";
  run.contact = "skog";
  run.dt = cfg.dt;
  run.ntyres = demo_tyre_count(d);
  run.tyre_names = demo_tyre_names(d);
  int rc = skog_telemetry_run_info(tel, &run, &err);
  double start = now();
  for (int64_t s = 0; rc == SKOG_OK && s < demo_steps(d); s++) {
    rc = demo_step(d, tel, &err);
    if (realtime > 0) {
      /* Sleep until the wall clock catches up with simulated time / X. */
      double ahead = demo_time(d) / realtime - (now() - start);
      if (ahead > 0) {
        struct timespec ts = {(time_t)ahead, (long)((ahead - floor(ahead)) * 1e9)};
        nanosleep(&ts, NULL);
      }
    }
  }
  if (rc != SKOG_OK) {
    skog_telemetry_close(tel);
    demo_free(d);
    die(1, "%s", err.message);
  }
  if (!quiet)
    printf("steps %lld tyres %d SKOG_RUN %lld SKOG_TYRES %lld SKOG_STATE %lld SKOG_ELEMENTS %lld\n",
           (long long)demo_step_index(d), demo_tyre_count(d),
           (long long)skog_telemetry_count(tel, SKOG_TELEMETRY_RUN),
           (long long)skog_telemetry_count(tel, SKOG_TELEMETRY_TYRES),
           (long long)skog_telemetry_count(tel, SKOG_TELEMETRY_STATE),
           (long long)skog_telemetry_count(tel, SKOG_TELEMETRY_ELEMENTS));
  int closed = skog_telemetry_close(tel);
  demo_free(d);
  if (closed != SKOG_OK) die(1, "writing the log failed (%s)", skog_strerror(closed));
  return 0;
}
