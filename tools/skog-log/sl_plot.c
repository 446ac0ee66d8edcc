/* skog-log plot: chosen columns of one channel against simulated time (or
 * log time, for a type without utime) or distance, drawn by gnuplot into
 * a PNG. A FIELD is a column name ("fz[3]") or a field name ("fz": all
 * its columns). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sl_cmd.h"

#define PLOT_MAX_LINES 256

typedef struct {
  const sl_layout *layout;
  const int32_t *slot;  /* layout column -> line, or -1 */
  double *row;
  int field;
  uint64_t k;
} grab;

static int grab_value(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  grab *g = user;
  int i = (int)(f - g->layout->type->fields);
  if (i != g->field) {
    g->field = i;
    g->k = 0;
  }
  int32_t s = g->slot[sl_layout_column(g->layout, i, g->k++)];
  if (s >= 0) g->row[s] = (v->prim == SL_FLOAT || v->prim == SL_DOUBLE) ? v->d : (double)v->i;
  return 0;
}

void sl_plot_data_free(sl_plot_data *pd) {
  for (size_t i = 0; pd->names && i < pd->ncols; i++) free(pd->names[i]);
  free(pd->names);
  free(pd->x);
  free(pd->y);
  memset(pd, 0, sizeof *pd);
}

static int fail(sl_ctx *ctx, const char *msg, const char *arg) {
  snprintf(ctx->why, sizeof ctx->why, "%s: %s%s", ctx->log_name, msg, arg ? arg : "");
  return 1;
}

/* The layout's columns FIELD... name; fills slot. */
static int choose(sl_ctx *ctx, const sl_layout *l, const char *const *fields, size_t nfields,
                  int32_t *slot, sl_plot_data *pd) {
  const sl_type *t = l->type;
  char name[160];
  for (size_t a = 0; a < nfields; a++) {
    size_t before = pd->ncols;
    for (uint64_t c = 0; c < l->ncolumns; c++) {
      int f = sl_layout_field(l, c);
      if (strcmp(t->fields[f].name, fields[a]) != 0) {
        sl_layout_name(l, c, name, sizeof name);
        if (strcmp(name, fields[a]) != 0) continue;
      } else {
        sl_layout_name(l, c, name, sizeof name);
      }
      if (t->fields[f].prim == SL_STRING) return fail(ctx, "not a number: ", fields[a]);
      if (slot[c] >= 0) continue; /* named twice */
      if (pd->ncols >= PLOT_MAX_LINES) return fail(ctx, "too many lines to plot at ", fields[a]);
      slot[c] = (int32_t)pd->ncols;
      pd->names[pd->ncols] = strdup(name);
      if (!pd->names[pd->ncols++]) return fail(ctx, "out of memory", NULL);
    }
    if (pd->ncols == before) {
      snprintf(ctx->why, sizeof ctx->why, "%s: %s has no field or column %s", ctx->log_name,
               t->name, fields[a]);
      return 1;
    }
  }
  return 0;
}

int sl_plot_collect(sl_ctx *ctx, const uint8_t *buf, size_t len, const char *channel,
                    const char *const *fields, size_t nfields, int against, sl_plot_data *pd) {
  memset(pd, 0, sizeof *pd);
  if (nfields == 0) return fail(ctx, "plot needs a FIELD", NULL);
  sl_channels tab;
  sl_scan_totals tot;
  sl_shape *shape = malloc(sizeof *shape);
  pd->names = calloc(PLOT_MAX_LINES, sizeof *pd->names);
  if (!shape || !pd->names || sl_scan(ctx, buf, len, &tab, &tot) != 0) {
    free(shape);
    sl_channels_free(&tab);
    sl_plot_data_free(pd);
    return fail(ctx, "out of memory", NULL);
  }
  int32_t *slot = NULL;
  double *row = NULL;
  int rc = 0;
  const sl_channel *c = sl_channel_pick(ctx, &tab, channel);
  if (!c) rc = 1;
  const sl_layout *lay = c ? c->layout : NULL;
  if (!rc && against == SL_AGAINST_DISTANCE && c->type->distance_field < 0) {
    snprintf(ctx->why, sizeof ctx->why, "%s: %s has no distance field to plot against",
             ctx->log_name, c->type->name);
    rc = 1;
  }
  if (!rc) {
    slot = malloc((lay->ncolumns ? lay->ncolumns : 1) * sizeof *slot);
    if (!slot) rc = fail(ctx, "out of memory", NULL);
    for (uint64_t k = 0; !rc && k < lay->ncolumns; k++) slot[k] = -1;
  }
  if (!rc) rc = choose(ctx, lay, fields, nfields, slot, pd);
  if (!rc && !(row = malloc(pd->ncols * sizeof *row))) rc = fail(ctx, "out of memory", NULL);
  if (!rc) pd->sim_clock = against == SL_AGAINST_TIME && c->type->utime_field >= 0;

  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  sl_issue is;
  int k;
  while (!rc && (k = sl_log_next(&log, &r, &is)) != SL_END) {
    if (k != SL_RECORD || strlen(channel) != r.channel_len ||
        memcmp(r.channel, channel, r.channel_len) != 0 || r.data_len < 8 ||
        (int64_t)sl_be64(r.data) != c->fingerprint)
      continue;
    char why[128];
    if (sl_walk(c->type, r.data, r.data_len, shape, NULL, NULL, why, sizeof why) != 0 ||
        !sl_layout_fits(lay, shape))
      continue;
    if (pd->rows == pd->cap) {
      size_t cap = pd->cap ? 2 * pd->cap : 1024;
      double *x = realloc(pd->x, cap * sizeof *x);
      if (x) pd->x = x;
      double *y = x ? realloc(pd->y, cap * pd->ncols * sizeof *y) : NULL;
      if (!y) {
        rc = fail(ctx, "out of memory", NULL);
        break;
      }
      pd->y = y;
      pd->cap = cap;
    }
    /* A column this message lacks (a shorter array) is a gap in its line. */
    for (size_t j = 0; j < pd->ncols; j++) row[j] = NAN;
    grab g = {lay, slot, row, -1, 0};
    sl_walk(c->type, r.data, r.data_len, NULL, grab_value, &g, why, sizeof why);
    double x;
    if (against == SL_AGAINST_DISTANCE) x = shape->dval[c->type->distance_field];
    else if (pd->sim_clock) x = (double)shape->ival[c->type->utime_field] * 1e-6;
    else x = ((double)r.timestamp - (double)c->first_ts) * 1e-6;
    pd->x[pd->rows] = x;
    memcpy(pd->y + pd->rows * pd->ncols, row, pd->ncols * sizeof *row);
    pd->rows++;
  }
  free(shape);
  free(slot);
  free(row);
  sl_channels_free(&tab);
  if (rc) sl_plot_data_free(pd);
  return rc;
}

/* A gnuplot single-quoted string: quotes doubled. */
static void quoted(FILE *f, const char *s) {
  fputc('\'', f);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', f);
    if (*s != '\n' && *s != '\r') fputc(*s, f);
  }
  fputc('\'', f);
}

static int is_png(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  unsigned char b[8] = {0};
  size_t n = fread(b, 1, sizeof b, f);
  fclose(f);
  return n == 8 && memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0;
}

int sl_plot_write(sl_ctx *ctx, const sl_plot_data *pd, int against, const char *title,
                  const char *png, const char *tmp) {
  /* gnuplot's own messages go to a file, the last line of which becomes
   * the one-line reason if it fails. */
  char errpath[] = "/tmp/skog-log-gnuplot-XXXXXX";
  int efd = mkstemp(errpath);
  if (efd < 0) {
    return fail(ctx, "cannot make a temporary file", NULL);
  }
  close(efd);
  char cmd[128];
  snprintf(cmd, sizeof cmd, "gnuplot 2>%s", errpath);
  FILE *g = popen(cmd, "w");
  if (!g) {
    unlink(errpath);
    return fail(ctx, "cannot run gnuplot", NULL);
  }
  fputs("if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
        "  set terminal pngcairo size 1200,700 noenhanced font ',10'\n"
        "} else {\n"
        "  set terminal png size 1200,700 noenhanced\n"
        "}\n", g);
  fputs("set output ", g);
  quoted(g, tmp);
  fputs("\nset grid\nset key outside right top\nset xlabel ", g);
  quoted(g, against == SL_AGAINST_DISTANCE ? "distance (m)"
            : pd->sim_clock               ? "simulated time (s)"
                                          : "log time (s)");
  fputs("\nset title ", g);
  quoted(g, title ? title : "");
  fputs("\n$data << EOD\n", g);
  for (size_t r = 0; r < pd->rows; r++) {
    fprintf(g, "%.10g", pd->x[r]);
    for (size_t c = 0; c < pd->ncols; c++) {
      double v = pd->y[r * pd->ncols + c];
      if (isfinite(v)) fprintf(g, " %.10g", v);
      else fputs(" NaN", g);
    }
    fputc('\n', g);
  }
  fputs("EOD\nplot ", g);
  for (size_t c = 0; c < pd->ncols; c++) {
    fprintf(g, "%s$data using 1:%zu with lines title ", c ? ", " : "", c + 2);
    quoted(g, pd->names[c]);
  }
  fputs("\n", g);
  int status = pclose(g);
  if (status != 0 || !is_png(tmp)) {
    char last[160] = "", line[160];
    FILE *e = fopen(errpath, "r");
    while (e && fgets(line, sizeof line, e)) {
      line[strcspn(line, "\r\n")] = 0;
      if (line[0]) snprintf(last, sizeof last, "%s", line);
    }
    if (e) fclose(e);
    unlink(errpath);
    snprintf(ctx->why, sizeof ctx->why, "gnuplot failed to draw %s%s%s", png, last[0] ? ": " : "",
             last);
    return 1;
  }
  unlink(errpath);
  return 0;
}
