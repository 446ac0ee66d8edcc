/* skog-log info: the channels of a log, their types, counts, rates, time
 * spans and gaps, and what was wrong with the file. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sl_cmd.h"

/* An interval this much longer than the channel's median interval is a
 * gap: a step's messages missing, a lost datagram, a paused simulator.
 * 1.5 keeps the jitter of a 20 Hz channel on a 1 kHz step (intervals of
 * 50 or 51 steps) out and a single missing message (2x) in. */
#define GAP_FACTOR 1.5
#define GAPS_LISTED 3

typedef struct {
  double span, rate, median;   /* s, Hz, s */
  uint64_t gaps, backwards, repeats;
  double gap_at[GAPS_LISTED], gap_len[GAPS_LISTED], largest;
} timing;

static int cmp_i64(const void *a, const void *b) {
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

static int time_channel(const sl_channel *c, timing *tm) {
  memset(tm, 0, sizeof *tm);
  if (c->ntimes < 2) return 0;
  int64_t lo = c->times[0], hi = c->times[0];
  int64_t *d = malloc((c->ntimes - 1) * sizeof *d);
  if (!d) return -1;
  size_t nd = 0;
  for (size_t i = 1; i < c->ntimes; i++) {
    int64_t a = c->times[i - 1], b = c->times[i];
    if (b < lo) lo = b;
    if (b > hi) hi = b;
    /* Differences of hostile timestamps can overflow: compare first. */
    if (b < a) tm->backwards++;
    else if (b == a) tm->repeats++;
    else if ((uint64_t)b - (uint64_t)a <= (uint64_t)INT64_MAX) d[nd++] = b - a;
  }
  tm->span = ((double)hi - (double)lo) * 1e-6;
  if (tm->span > 0) tm->rate = (double)(c->ntimes - 1) / tm->span;
  if (nd > 0) {
    qsort(d, nd, sizeof *d, cmp_i64);
    int64_t med = d[nd / 2];
    tm->median = (double)med * 1e-6;
    for (size_t i = 1; i < c->ntimes; i++) {
      int64_t a = c->times[i - 1], b = c->times[i];
      if (b <= a || (uint64_t)b - (uint64_t)a > (uint64_t)INT64_MAX) continue;
      double gap = (double)(b - a) * 1e-6;
      if (gap > GAP_FACTOR * tm->median) {
        if (tm->gaps < GAPS_LISTED) {
          tm->gap_at[tm->gaps] = (double)a * 1e-6;
          tm->gap_len[tm->gaps] = gap;
        }
        tm->gaps++;
        if (gap > tm->largest) tm->largest = gap;
      }
    }
  }
  free(d);
  return 0;
}

static void utc(char *buf, size_t n, int64_t us) {
  time_t s = (time_t)(us / 1000000);
  struct tm tmv;
  if (us < 0 || !gmtime_r(&s, &tmv) || !strftime(buf, n, "%Y-%m-%d %H:%M:%S", &tmv))
    snprintf(buf, n, "%lld us", (long long)us);
  else
    snprintf(buf + strlen(buf), n - strlen(buf), ".%03d UTC", (int)(us % 1000000 / 1000));
}

int sl_info(sl_ctx *ctx, const uint8_t *buf, size_t len) {
  sl_channels tab;
  sl_scan_totals tot;
  if (sl_scan(ctx, buf, len, &tab, &tot) != 0) {
    sl_channels_free(&tab);
    snprintf(ctx->why, sizeof ctx->why, "%s: out of memory", ctx->log_name);
    return 1;
  }
  FILE *o = ctx->out;
  fprintf(o, "log       %s\n", ctx->log_name);
  fprintf(o, "size      %zu bytes, %llu records, %zu channels\n", len,
          (unsigned long long)tot.records, tab.n);
  if (tot.records) {
    char a[64], b[64];
    utc(a, sizeof a, tot.first_ts);
    utc(b, sizeof b, tot.last_ts);
    fprintf(o, "written   %s to %s (%.3f s)\n", a, b,
            ((double)tot.last_ts - (double)tot.first_ts) * 1e-6);
  }
  fprintf(o, "\n%-24s %-24s %-18s %9s %6s %-5s %10s %10s %10s %6s\n", "channel", "type",
          "fingerprint", "count", "bad", "clock", "start_s", "span_s", "rate_hz", "gaps");
  int failed = 0;
  for (size_t i = 0; i < tab.n; i++) {
    const sl_channel *c = &tab.ch[i];
    timing tm;
    if (time_channel(c, &tm) != 0) {
      failed = 1;
      break;
    }
    char fp[24];
    if (c->has_fingerprint)
      snprintf(fp, sizeof fp, "0x%016llx", (unsigned long long)c->fingerprint);
    else
      snprintf(fp, sizeof fp, "(none)");
    double start = 0;
    if (c->ntimes) {
      start = (double)c->times[0] * 1e-6;
      if (!c->sim_clock) start = ((double)c->times[0] - (double)tot.first_ts) * 1e-6;
    }
    fprintf(o, "%-24s %-24s %-18s %9llu %6llu %-5s %10.3f %10.3f %10.2f %6llu\n", c->name,
            c->type ? c->type->name : "unknown", fp, (unsigned long long)c->count,
            (unsigned long long)c->bad, c->sim_clock ? "sim" : "log", start, tm.span, tm.rate,
            (unsigned long long)tm.gaps);
  }
  if (tab.overflow)
    fprintf(o, "%-24s %llu records on more channels than the %d listed\n", "(more)",
            (unsigned long long)tab.overflow, SL_MAX_CHANNELS);

  /* The details that do not fit the table. */
  int notes = 0;
  for (size_t i = 0; i < tab.n && !failed; i++) {
    const sl_channel *c = &tab.ch[i];
    timing tm;
    if (time_channel(c, &tm) != 0) {
      failed = 1;
      break;
    }
    if (!tm.gaps && !tm.backwards && !tm.repeats && !c->bad) continue;
    if (!notes++) fprintf(o, "\n");
    if (tm.gaps) {
      fprintf(o, "%s: %llu gaps (interval > %.1f x the median %.6f s), largest %.6f s:",
              c->name, (unsigned long long)tm.gaps, GAP_FACTOR, tm.median, tm.largest);
      for (uint64_t g = 0; g < tm.gaps && g < GAPS_LISTED; g++)
        fprintf(o, " %.6f s after %.6f s%s", tm.gap_len[g], tm.gap_at[g],
                g + 1 < tm.gaps && g + 1 < GAPS_LISTED ? "," : "");
      fprintf(o, "%s\n", tm.gaps > GAPS_LISTED ? ", ..." : "");
    }
    if (tm.backwards || tm.repeats)
      fprintf(o, "%s: %llu times going backwards, %llu repeated\n", c->name,
              (unsigned long long)tm.backwards, (unsigned long long)tm.repeats);
    if (c->bad)
      fprintf(o, "%s: %llu records of %s did not decode; the first: %s\n", c->name,
              (unsigned long long)c->bad, c->type->name, c->first_bad);
  }
  if (tot.skipped_stretches || tot.truncated) {
    fprintf(o, "\nproblems\n");
    if (tot.skipped_stretches)
      fprintf(o, "  %llu bytes skipped in %llu stretches, the first at offset %zu (%s)\n",
              (unsigned long long)tot.skipped_bytes, (unsigned long long)tot.skipped_stretches,
              tot.first_skip.offset, tot.first_skip.why);
    if (tot.truncated)
    {
      if (tot.truncation.declared)
        fprintf(o, "  truncated final record at offset %zu (%zu of %zu bytes present)\n",
                tot.truncation.offset, tot.truncation.bytes, tot.truncation.declared);
      else
        fprintf(o, "  truncated final record at offset %zu (%zu bytes, header cut)\n",
                tot.truncation.offset, tot.truncation.bytes);
    }
  }
  sl_channels_free(&tab);
  if (failed) {
    snprintf(ctx->why, sizeof ctx->why, "%s: out of memory", ctx->log_name);
    return 1;
  }
  return 0;
}
