/* skog-telemetry-listen: a live LCM subscriber for tests and quick looks.
 * Counts the messages of every channel, decodes SKOG_TYRES with the
 * lcm-gen C decoder (after checking its array length against the message
 * size: the decoder trusts it) and checks that step numbers only grow.
 * Stops after --count SKOG_TYRES messages, or --idle seconds without a
 * message once one has come, or --timeout seconds in all. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "skog_tyre_forces_t.h"
#include "tool_number.h"

static const char usage[] =
    "usage: skog-telemetry-listen [--lcm URL] [--count N] [--idle S] [--timeout S] [--prefix P]\n"
    "Subscribes to every channel, prints one line per channel at the end:\n"
    "  CHANNEL COUNT\n"
    "and for the tyre channel: tyres_decoded N, first_step, last_step, steps_backwards,\n"
    "mean_fz (N, over every tyre and message).\n";

#define MAX_CH 64

typedef struct {
  char name[MAX_CH][64];
  long count[MAX_CH];
  int n;
  char tyres[80];
  long tyres_decoded, tyres_bad, backwards;
  long long first_step, last_step;
  double fz_sum;
  long fz_n;
} listen_state;

static void die(int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("skog-telemetry-listen: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(code);
}

/* The size a skog.tyre_forces_t of n tyres encodes to: the fingerprint,
 * utime, step, distance, ntyres, 25 double and 2 int32 arrays. */
static long tyre_message_size(long n) { return 8 + 8 + 8 + 8 + 2 + n * (25 * 8 + 2 * 4); }

static void on_message(const lcm_recv_buf_t *rbuf, const char *channel, void *user) {
  listen_state *s = user;
  int i;
  for (i = 0; i < s->n; i++)
    if (strcmp(s->name[i], channel) == 0) break;
  if (i == s->n && s->n < MAX_CH) snprintf(s->name[s->n++], sizeof s->name[0], "%s", channel);
  if (i < MAX_CH) s->count[i]++;
  if (strcmp(channel, s->tyres) != 0) return;
  const uint8_t *d = rbuf->data;
  long n = rbuf->data_size >= 34 ? (int16_t)(d[32] << 8 | d[33]) : -1;
  if (n < 0 || tyre_message_size(n) != (long)rbuf->data_size) {
    s->tyres_bad++;
    return;
  }
  skog_tyre_forces_t m;
  memset(&m, 0, sizeof m);
  if (skog_tyre_forces_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0) {
    s->tyres_bad++;
    return;
  }
  if (s->tyres_decoded++ == 0) s->first_step = m.step;
  else if (m.step <= s->last_step) s->backwards++;
  s->last_step = m.step;
  for (int k = 0; k < m.ntyres; k++) {
    s->fz_sum += m.fz[k];
    s->fz_n++;
  }
  skog_tyre_forces_t_decode_cleanup(&m);
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double number(const char *opt, const char *v) {
  double x;
  if (tool_option_number(v, &x) != 0 || x < 0) die(2, "%s: not a number: %s", opt, v);
  return x;
}

int main(int argc, char **argv) {
  const char *url = NULL, *prefix = "";
  double count = 0, idle = 2, timeout = 30;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0) {
      fputs(usage, stdout);
      return 0;
    }
    if (i + 1 >= argc) die(2, "%s: needs a value", argv[i]);
    const char *a = argv[i], *v = argv[++i];
    if (strcmp(a, "--lcm") == 0) url = v;
    else if (strcmp(a, "--count") == 0) count = number(a, v);
    else if (strcmp(a, "--idle") == 0) idle = number(a, v);
    else if (strcmp(a, "--timeout") == 0) timeout = number(a, v);
    else if (strcmp(a, "--prefix") == 0) prefix = v;
    else die(2, "unknown option %s", a);
  }
  lcm_t *lcm = lcm_create(url);
  if (!lcm) die(1, "LCM cannot open %s", url ? url : "the default URL");
  listen_state *s = calloc(1, sizeof *s);
  if (!s) die(1, "out of memory");
  snprintf(s->tyres, sizeof s->tyres, "%sSKOG_TYRES", prefix);
  lcm_subscribe(lcm, ".*", on_message, s);
  /* Ready: a test waits for this line before it starts the publisher. */
  printf("listening\n");
  fflush(stdout);
  double start = now(), last = 0;
  while (now() - start < timeout) {
    if (count > 0 && s->tyres_decoded >= count) break;
    int rc = lcm_handle_timeout(lcm, 100);
    if (rc > 0) last = now();
    else if (rc < 0) break;
    if (last > 0 && now() - last > idle) break;
  }
  for (int i = 0; i < s->n; i++) printf("%s %ld\n", s->name[i], s->count[i]);
  printf("tyres_decoded %ld\ntyres_bad %ld\nfirst_step %lld\nlast_step %lld\nsteps_backwards %ld\n",
         s->tyres_decoded, s->tyres_bad, s->first_step, s->last_step, s->backwards);
  printf("mean_fz %.1f\n", s->fz_n ? s->fz_sum / (double)s->fz_n : 0.0);
  lcm_destroy(lcm);
  free(s);
  return 0;
}
