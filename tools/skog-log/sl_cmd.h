/* skog-log's commands over a log in memory (docs/skog-log.md), and what
 * they share: the table of channels and the number formats. main.c reads
 * the file and calls one; tests/fuzz/fuzz_skog_log_*.c call them on
 * arbitrary bytes. */
#ifndef SKOG_LOG_SL_CMD_H
#define SKOG_LOG_SL_CMD_H

#include <stdint.h>
#include <stdio.h>

#include "sl_log.h"
#include "sl_types.h"

/* Distinct (channel, type) pairs kept apart; the rest are counted together. */
#define SL_MAX_CHANNELS 1024

typedef struct {
  FILE *out;               /* the command's output */
  FILE *err;               /* warnings ("skog-log: warning: ...") */
  const sl_registry *reg;
  const char *log_name;    /* for messages */
  char why[256];           /* a failing command's one-line reason */
} sl_ctx;

/* The columns of one channel's messages. Arrays of variable length get as
 * many columns as the longest message has (a shorter one leaves the rest
 * empty), so a channel whose element count changes from step to step is
 * still one table. A message whose inner array dimensions differ from the
 * first one's would put values under the wrong names: it does not fit and
 * is skipped. */
typedef struct {
  const sl_type *type;
  uint64_t *count;      /* per field: the most values any message had */
  int64_t *inner;       /* per field, SL_MAX_DIMS each: dimensions 1.. (-1: not seen yet) */
  uint64_t *offset;     /* per field: its first column (sl_layout_finish) */
  uint64_t ncolumns;
  uint64_t fit, misfit; /* messages that fit, and those that do not */
} sl_layout;

sl_layout *sl_layout_new(const sl_type *t);
void sl_layout_free(sl_layout *l);
int sl_layout_fits(const sl_layout *l, const sl_shape *s);
void sl_layout_add(sl_layout *l, const sl_shape *s);
void sl_layout_finish(sl_layout *l);
/* The column of value k (in the message's order) of field f. */
static inline uint64_t sl_layout_column(const sl_layout *l, int f, uint64_t k) {
  return l->offset[f] + k;
}
/* The layout columns of one message's values as sl_walk visits them,
 * each field's values in turn: start before the walk, then next for each
 * value. */
typedef struct {
  const sl_layout *layout;
  int field;  /* the field of the last value (-1 before the first) */
  uint64_t k; /* its values so far */
} sl_layout_cursor;
static inline void sl_layout_cursor_start(sl_layout_cursor *c, const sl_layout *l) {
  c->layout = l, c->field = -1, c->k = 0;
}
/* The column of the next value, one of field f. */
static inline uint64_t sl_layout_cursor_next(sl_layout_cursor *c, const sl_field *f) {
  int i = (int)(f - c->layout->type->fields);
  if (i != c->field) c->field = i, c->k = 0;
  return sl_layout_column(c->layout, i, c->k++);
}
/* A message (data, the whole LCM message) that decodes as the layout's
 * type into shape and fits the layout: 1, else 0 (the scan counted it). */
int sl_layout_takes(const sl_layout *l, const uint8_t *data, size_t len, sl_shape *shape);
/* The field of a column, or -1; its name ("fz[3]"). */
int sl_layout_field(const sl_layout *l, uint64_t column);
int sl_layout_name(const sl_layout *l, uint64_t column, char *buf, size_t n);

/* One channel with one type: everything info and stats report of it. */
typedef struct {
  char name[SL_LOG_MAX_CHANNEL + 1];
  int has_fingerprint;     /* 0: the message is shorter than a fingerprint */
  int64_t fingerprint;
  const sl_type *type;     /* NULL: not a type of lcmtypes/ */
  uint64_t count, bad;     /* records; records of a known type that did not decode */
  char first_bad[128];     /* why the first bad one was bad */
  int64_t first_ts, last_ts; /* log timestamps, us */
  /* The clock of rates and gaps: the message's utime (simulated time)
   * when the type has one, else the log timestamp; us. */
  int sim_clock;
  int64_t *times;
  size_t ntimes, cap;
  sl_layout *layout;       /* of the messages that decoded; NULL if none did */
} sl_channel;

typedef struct {
  sl_channel *ch;
  size_t n, cap;
  size_t last;             /* the channel of the previous record: logs repeat */
  uint64_t overflow;       /* records on channels beyond SL_MAX_CHANNELS */
} sl_channels;

typedef struct {
  uint64_t records, skipped_bytes, skipped_stretches;
  int truncated;
  sl_issue first_skip, truncation;
  int64_t first_ts, last_ts;
} sl_scan_totals;

/* Reads every record into the table; issues are warned about on ctx->err
 * (may be NULL) and summed in totals; the layouts are finished. 0, or -1
 * out of memory. */
int sl_scan(sl_ctx *ctx, const uint8_t *buf, size_t len, sl_channels *tab,
            sl_scan_totals *totals);
void sl_channels_free(sl_channels *tab);
/* The index in tab of the record's (channel, type), or -1. */
long sl_channel_find(sl_channels *tab, const sl_record *r);
/* The first (channel, type) of that name, the one csv and plot read; NULL
 * with ctx->why set when there is none, its type is unknown or none of its
 * messages decoded. */
const sl_channel *sl_channel_pick(sl_ctx *ctx, const sl_channels *tab, const char *name);
/* Records on the channel name of another type than c's. */
uint64_t sl_channel_others(const sl_channels *tab, const sl_channel *c);

/* Warns (ctx->err) of one issue. */
void sl_warn_issue(sl_ctx *ctx, const sl_issue *issue);

/* Shortest text that reads back as the same double (or float). */
void sl_format_double(char *buf, size_t n, double v);
void sl_format_float(char *buf, size_t n, float v);
/* A value as CSV text (strings quoted, quotes doubled). */
void sl_print_value(FILE *f, const sl_value *v);

/* The commands: 0 success, 1 failure with ctx->why set. */
int sl_info(sl_ctx *ctx, const uint8_t *buf, size_t len);
int sl_csv(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel);
int sl_stats(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel);

/* What plot draws: x (time or distance) and the chosen columns of one
 * channel, and their names. */
enum { SL_AGAINST_TIME = 0, SL_AGAINST_DISTANCE = 1 };
typedef struct {
  size_t ncols, rows, cap;
  char **names;            /* ncols column names */
  double *x, *y;           /* rows; y is rows x ncols */
  int sim_clock;           /* x is simulated time (else seconds of log time) */
  char ylabel[256];        /* the fields drawn and their units: "fz (N)" */
} sl_plot_data;
/* The unit of a field of the skog types ("N", "m/s", "-"), or NULL
 * (sl_units.c). */
const char *sl_field_unit(const char *field);
int sl_plot_collect(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel,
                    const char *const *fields, size_t nfields, int against, sl_plot_data *pd);
void sl_plot_data_free(sl_plot_data *pd);
/* Draws pd with gnuplot into tmp, the temporary the caller reserved for png
 * (which names it in messages) and puts in place. */
int sl_plot_write(sl_ctx *ctx, const sl_plot_data *pd, int against, const char *title,
                  const char *png, const char *tmp);

#endif
