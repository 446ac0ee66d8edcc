/* skog-log csv: one channel's messages as CSV, a header row of column
 * names and a row per message, the log timestamp first. The first type
 * seen on the channel is the one read; its columns are the layout of all
 * its messages (a shorter array leaves its last cells empty). A message of
 * another type, one that does not decode or does not fit, is skipped and
 * counted. */
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

typedef struct {
  FILE *out;
  sl_layout_cursor at;
  uint64_t next; /* the next column to print */
} row;

/* Empty cells up to column c. */
static void pad(row *r, uint64_t c) {
  for (; r->next < c; r->next++) fputc(',', r->out);
}

static int print_cell(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  row *r = user;
  pad(r, sl_layout_cursor_next(&r->at, f));
  fputc(',', r->out);
  sl_print_value(r->out, v);
  r->next++;
  return 0;
}

int sl_csv(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel) {
  sl_channels tab;
  sl_scan_totals tot;
  sl_shape *shape = malloc(sizeof *shape);
  if (!shape || sl_scan(ctx, buf, len, &tab, &tot) != 0) {
    free(shape);
    sl_channels_free(&tab);
    snprintf(ctx->why, sizeof ctx->why, "out of memory");
    return 1;
  }
  const sl_channel *c = sl_channel_pick(ctx, &tab, channel);
  if (!c) {
    free(shape);
    sl_channels_free(&tab);
    return 1;
  }
  const sl_layout *lay = c->layout;
  fputs("log_timestamp", ctx->out);
  char name[160];
  for (uint64_t col = 0; col < lay->ncolumns; col++) {
    sl_layout_name(lay, col, name, sizeof name);
    fprintf(ctx->out, ",%s", name);
  }
  fputc('\n', ctx->out);

  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  /* The scan warned of the file's issues already. */
  while (sl_log_next_record(&log, &r)) {
    if (!sl_record_on(&r, channel, c->fingerprint) || !sl_layout_takes(lay, r.data, r.data_len, shape))
      continue;
    fprintf(ctx->out, "%lld", (long long)r.timestamp);
    row rw = {ctx->out, {0}, 0};
    sl_layout_cursor_start(&rw.at, lay);
    char why[128];
    sl_walk(c->type, r.data, r.data_len, NULL, print_cell, &rw, why, sizeof why);
    pad(&rw, lay->ncolumns);
    fputc('\n', ctx->out);
  }
  uint64_t others = sl_channel_others(&tab, c);
  if ((c->bad || others || lay->misfit) && ctx->err) {
    fprintf(ctx->err,
            "skog-log: warning: %s: %llu records skipped: %llu bad, %llu of another type, %llu "
            "whose inner array sizes differ from the first's",
            channel, (unsigned long long)(c->bad + others + lay->misfit),
            (unsigned long long)c->bad, (unsigned long long)others,
            (unsigned long long)lay->misfit);
    if (c->bad) fprintf(ctx->err, " (the first bad: %s)", c->first_bad);
    fputc('\n', ctx->err);
  }
  free(shape);
  sl_channels_free(&tab);
  return 0;
}
