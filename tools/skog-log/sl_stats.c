/* skog-log stats: for every channel of a known type (or one channel),
 * each numeric column's count, minimum, mean, maximum and standard
 * deviation over the channel's messages (the columns of its layout: a
 * column a short message lacks is not counted for it). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

/* Columns summarised per channel; the rest are counted, not summed (a
 * hostile message may claim a million). */
#define STATS_MAX_COLUMNS 65536

typedef struct {
  uint64_t n;
  double min, max, mean, m2; /* Welford's running mean and sum of squares */
} acc;

typedef struct {
  const sl_layout *layout;
  acc *cols;
  uint64_t ncols;
  sl_layout_cursor at; /* in the message being added */
} chan_stats;

static int add_value(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  chan_stats *cs = user;
  uint64_t col = sl_layout_cursor_next(&cs->at, f);
  if (col >= cs->ncols || v->prim == SL_STRING) return 0;
  double x = sl_value_number(v);
  if (!isfinite(x)) return 0;
  acc *a = &cs->cols[col];
  if (a->n++ == 0) a->min = a->max = x;
  if (x < a->min) a->min = x;
  if (x > a->max) a->max = x;
  double d = x - a->mean;
  a->mean += d / (double)a->n;
  a->m2 += d * (x - a->mean);
  return 0;
}

/* One column's line in one printf: five calls a column were most of
 * the fuzz target's time after the numbers themselves. */
static void column_line(FILE *o, const char *name, const acc *a) {
  if (!a->n) {
    fprintf(o, "  %-28s %9llu\n", name, 0ULL);
    return;
  }
  char c[4][40];
  sl_format_double(c[0], sizeof c[0], a->min);
  sl_format_double(c[1], sizeof c[1], a->mean);
  sl_format_double(c[2], sizeof c[2], a->max);
  sl_format_double(c[3], sizeof c[3], a->n > 1 ? sqrt(a->m2 / (double)(a->n - 1)) : 0.0);
  fprintf(o, "  %-28s %9llu %15s %15s %15s %15s\n", name, (unsigned long long)a->n, c[0], c[1], c[2], c[3]);
}

int sl_stats(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel) {
  sl_channels tab;
  sl_scan_totals tot;
  if (sl_scan(ctx, buf, len, &tab, &tot) != 0) {
    sl_channels_free(&tab);
    snprintf(ctx->why, sizeof ctx->why, "out of memory");
    return 1;
  }
  int any = 0;
  for (size_t i = 0; i < tab.n; i++) any |= !channel || strcmp(tab.ch[i].name, channel) == 0;
  if (!any) {
    snprintf(ctx->why, sizeof ctx->why, "%s: no channel %s", ctx->log_name,
             channel ? channel : "at all");
    sl_channels_free(&tab);
    return 1;
  }
  chan_stats *cs = calloc(tab.n ? tab.n : 1, sizeof *cs);
  sl_shape *shape = malloc(sizeof *shape);
  int rc = !cs || !shape;
  for (size_t i = 0; !rc && i < tab.n; i++) {
    const sl_layout *l = tab.ch[i].layout;
    if (!l || (channel && strcmp(tab.ch[i].name, channel) != 0)) continue;
    cs[i].layout = l;
    cs[i].ncols = l->ncolumns < STATS_MAX_COLUMNS ? l->ncolumns : STATS_MAX_COLUMNS;
    cs[i].cols = calloc(cs[i].ncols ? cs[i].ncols : 1, sizeof *cs[i].cols);
    rc = !cs[i].cols;
  }

  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  while (!rc && sl_log_next_record(&log, &r)) { /* the scan warned of the issues */
    long ci = sl_channel_find(&tab, &r);
    if (ci < 0 || !cs[ci].layout) continue;
    if (!sl_layout_takes(cs[ci].layout, r.data, r.data_len, shape)) continue;
    sl_layout_cursor_start(&cs[ci].at, cs[ci].layout);
    char why[128];
    sl_walk(tab.ch[ci].type, r.data, r.data_len, NULL, add_value, &cs[ci], why, sizeof why);
  }

  FILE *o = ctx->out;
  for (size_t i = 0; !rc && i < tab.n; i++) {
    const sl_channel *c = &tab.ch[i];
    if (channel && strcmp(c->name, channel) != 0) continue;
    if (!c->type) {
      fprintf(o, "%s  unknown type 0x%016llx  %llu messages, not decoded\n\n", c->name,
              (unsigned long long)c->fingerprint, (unsigned long long)c->count);
      continue;
    }
    const chan_stats *s = &cs[i];
    fprintf(o, "%s  %s  %llu messages", c->name, c->type->name, (unsigned long long)c->count);
    if (c->bad) fprintf(o, ", %llu bad", (unsigned long long)c->bad);
    if (c->layout && c->layout->misfit)
      fprintf(o, ", %llu of other inner array sizes skipped", (unsigned long long)c->layout->misfit);
    fputc('\n', o);
    if (!s->layout) {
      fputc('\n', o);
      continue;
    }
    fprintf(o, "  %-28s %9s %15s %15s %15s %15s\n", "column", "n", "min", "mean", "max", "std");
    char name[160];
    for (uint64_t col = 0; col < s->ncols; col++) {
      const acc *a = &s->cols[col];
      int f = sl_layout_field(s->layout, col);
      if (f < 0 || c->type->fields[f].prim == SL_STRING) continue;
      sl_layout_name(s->layout, col, name, sizeof name);
      column_line(o, name, a);
    }
    if (s->layout->ncolumns > s->ncols)
      fprintf(o, "  (%llu more columns not summarised)\n",
              (unsigned long long)(s->layout->ncolumns - s->ncols));
    fputc('\n', o);
  }
  for (size_t i = 0; cs && i < tab.n; i++) free(cs[i].cols);
  free(cs);
  free(shape);
  sl_channels_free(&tab);
  if (rc) snprintf(ctx->why, sizeof ctx->why, "out of memory");
  return rc;
}
