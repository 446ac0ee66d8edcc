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
  sl_layout_cursor at;
  const int32_t *slot; /* layout column -> line, or -1 */
  double *row;
} grab;

static int grab_value(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  grab *g = user;
  int32_t s = g->slot[sl_layout_cursor_next(&g->at, f)];
  if (s >= 0) g->row[s] = sl_value_number(v);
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

/* The y axis: each field drawn once, with its unit. */
static void y_label(const sl_type *t, const sl_layout *l, const int32_t *slot, sl_plot_data *pd) {
  size_t used = 0;
  pd->ylabel[0] = 0;
  for (int f = 0; f < t->nfields; f++) {
    int drawn = 0;
    for (uint64_t c = 0; c < l->ncolumns && !drawn; c++) drawn = slot[c] >= 0 && sl_layout_field(l, c) == f;
    if (!drawn) continue;
    const char *unit = sl_field_unit(t->fields[f].name);
    int n = snprintf(pd->ylabel + used, sizeof pd->ylabel - used, "%s%s%s%s%s", used ? ", " : "",
                     t->fields[f].name, unit ? " (" : "", unit ? unit : "", unit ? ")" : "");
    if (n < 0 || (size_t)n >= sizeof pd->ylabel - used) break;
    used += (size_t)n;
  }
}

/* The run's tyre names (skog.run_info_t's tyre_names), the first such
 * message in the log. */
#define PLOT_MAX_TYRES 64
typedef struct {
  char name[PLOT_MAX_TYRES][48];
  int n;
} tyre_names;

static int grab_name(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  tyre_names *tn = user;
  if (v->prim == SL_STRING && strcmp(f->name, "tyre_names") == 0 && tn->n < PLOT_MAX_TYRES) {
    size_t len = v->len < sizeof tn->name[0] - 1 ? v->len : sizeof tn->name[0] - 1;
    memcpy(tn->name[tn->n], v->s, len);
    tn->name[tn->n++][len] = 0;
  }
  return 0;
}

static void find_tyre_names(sl_ctx *ctx, const uint8_t *buf, size_t len, tyre_names *tn) {
  tn->n = 0;
  const sl_type *run = sl_registry_find_name(ctx->reg, "skog.run_info_t");
  if (!run) return;
  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  char why[128];
  while (sl_log_next_record(&log, &r)) {
    if (r.data_len < 8 || (int64_t)sl_be64(r.data) != run->fingerprint) continue;
    tn->n = 0;
    if (sl_walk(run, r.data, r.data_len, NULL, grab_name, tn, why, sizeof why) == 0) return;
    tn->n = 0;
  }
}

/* "fz[3]" of a per-tyre array becomes "fz[3] rr1", the run's name of tyre 3. */
static int name_tyres(sl_ctx *ctx, const uint8_t *buf, size_t len, const sl_layout *l,
                      const int32_t *slot, sl_plot_data *pd) {
  const sl_type *t = l->type;
  tyre_names tn;
  find_tyre_names(ctx, buf, len, &tn);
  if (tn.n == 0) return 0;
  for (uint64_t c = 0; c < l->ncolumns; c++) {
    int f = sl_layout_field(l, c);
    if (slot[c] < 0 || f < 0 || t->fields[f].ndim != 1 || t->fields[f].dim_field[0] < 0) continue;
    const char *dim = t->fields[t->fields[f].dim_field[0]].name;
    if (strcmp(dim, "ntyres") != 0 && strcmp(dim, "nwheels") != 0) continue;
    uint64_t i = c - sl_layout_column(l, f, 0);
    if (i >= (uint64_t)tn.n) continue;
    char *old = pd->names[slot[c]], *named = malloc(strlen(old) + strlen(tn.name[i]) + 2);
    if (!named) return fail(ctx, "out of memory", NULL);
    sprintf(named, "%s %s", old, tn.name[i]);
    free(old);
    pd->names[slot[c]] = named;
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
  if (!rc) rc = name_tyres(ctx, buf, len, lay, slot, pd);
  if (!rc) y_label(c->type, lay, slot, pd);
  if (!rc && !(row = malloc(pd->ncols * sizeof *row))) rc = fail(ctx, "out of memory", NULL);
  if (!rc) pd->sim_clock = against == SL_AGAINST_TIME && c->type->utime_field >= 0;

  sl_log log;
  sl_log_init(&log, buf, len);
  sl_record r;
  while (!rc && sl_log_next_record(&log, &r)) {
    if (!sl_record_on(&r, channel, c->fingerprint) || !sl_layout_takes(lay, r.data, r.data_len, shape))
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
    grab g = {{0}, slot, row};
    sl_layout_cursor_start(&g.at, lay);
    char why[128];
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
  fputs("\nset ylabel ", g);
  quoted(g, pd->ylabel);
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
