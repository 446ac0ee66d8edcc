/* skog-log: inspects LCM logs of Skog telemetry (docs/skog-log.md). */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "outset.h"
#include "sl_cmd.h"

static const char usage[] =
    "usage: skog-log info LOG\n"
    "       skog-log csv LOG CHANNEL [-o FILE]\n"
    "       skog-log stats LOG [CHANNEL]\n"
    "       skog-log plot LOG CHANNEL FIELD... [--against time|distance] [--title TEXT] -o PNG\n"
    "       skog-log types\n"
    "Inspects an LCM log (lcm-logger's, or one Skog telemetry wrote directly).\n"
    "  info   channels, their types (by fingerprint), counts, rates, time spans, gaps,\n"
    "         and what is wrong with the file (skipped bytes, a truncated final record)\n"
    "  csv    one channel decoded to CSV, a header row of column names first\n"
    "         (log_timestamp, then the fields; arrays as fz[0], fz[1], ...)\n"
    "  stats  count, min, mean, max and standard deviation of every numeric column\n"
    "  plot   columns (\"fz[2]\") or whole fields (\"fz\") against simulated time\n"
    "         (default) or distance, drawn by gnuplot into a PNG\n"
    "  types  the message types this skog-log decodes, with their fingerprints\n"
    "A damaged log is read as far as it goes: bad records are skipped and reported,\n"
    "a truncated final record is reported and the records before it are kept.\n"
    "Exit status: 0 success, 1 failure, 2 usage.\n";

static void die(int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("skog-log: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(code);
}

static int types(const sl_registry *reg) {
  printf("%-28s %-18s %s\n", "type", "fingerprint", "fields");
  for (size_t i = 0; i < reg->ntypes; i++) {
    const sl_type *t = &reg->types[i];
    printf("%-28s 0x%016llx %d%s\n", t->name, (unsigned long long)t->fingerprint, t->nfields,
           t->decodable ? "" : " (not decodable)");
  }
  return 0;
}

/* Output to FILE through a reserved temporary (outset.h), or stdout. */
typedef struct {
  FILE *f;
  char tmp[4200];
  const char *path;
} output_file;

static FILE *out_open(output_file *o, const char *path) {
  o->path = path;
  o->tmp[0] = 0;
  if (!path || strcmp(path, "-") == 0) return o->f = stdout;
  if (outset_reserve(path, o->tmp, sizeof o->tmp)) die(1, "%s", outset_error());
  o->f = fopen(o->tmp, "w");
  if (!o->f) die(1, "%s: %s", path, strerror(errno));
  return o->f;
}

/* 0, or -1 and errno (0: no reason known) when it could not be written. */
static int out_close(output_file *o, int ok) {
  errno = 0;
  if (!o->tmp[0]) return fflush(o->f) == 0 && !ferror(o->f) && ok ? 0 : -1;
  int bad = ferror(o->f);
  bad |= fclose(o->f) != 0;
  if (!ok || bad) return outset_drop(o->tmp), -1;
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 2) die(2, "no command: info, csv, stats, plot or types (see --help)");
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    fputs(usage, stdout);
    return 0;
  }
  for (int i = 2; i < argc; i++)
    if (strcmp(argv[i], "--help") == 0) {
      fputs(usage, stdout);
      return 0;
    }
  sl_registry reg;
  if (sl_registry_init(&reg) != 0) die(1, "out of memory");
  if (strcmp(cmd, "types") == 0) {
    if (argc != 2) die(2, "types takes no arguments");
    int rc = types(&reg);
    sl_registry_free(&reg);
    return rc;
  }
  int is_info = strcmp(cmd, "info") == 0, is_csv = strcmp(cmd, "csv") == 0;
  int is_stats = strcmp(cmd, "stats") == 0, is_plot = strcmp(cmd, "plot") == 0;
  if (!is_info && !is_csv && !is_stats && !is_plot)
    die(2, "unknown command %s (info, csv, stats, plot, types; see --help)", cmd);

  /* Options anywhere after the command; the rest are positional. */
  const char *output = NULL, *title = NULL;
  int against = SL_AGAINST_TIME;
  const char **pos = calloc((size_t)argc, sizeof *pos);
  int npos = 0;
  if (!pos) die(1, "out of memory");
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    if ((strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) && (is_csv || is_plot)) {
      if (++i >= argc) die(2, "%s: needs a file", a);
      output = argv[i];
    } else if (strcmp(a, "--against") == 0 && is_plot) {
      if (++i >= argc) die(2, "--against: time or distance");
      if (strcmp(argv[i], "time") == 0) against = SL_AGAINST_TIME;
      else if (strcmp(argv[i], "distance") == 0) against = SL_AGAINST_DISTANCE;
      else die(2, "--against: time or distance, not %s", argv[i]);
    } else if (strcmp(a, "--title") == 0 && is_plot) {
      if (++i >= argc) die(2, "--title: needs a text");
      title = argv[i];
    } else if (a[0] == '-' && a[1]) {
      die(2, "%s: unknown option %s (see --help)", cmd, a);
    } else {
      pos[npos++] = a;
    }
  }
  if (is_info && npos != 1) die(2, "usage: skog-log info LOG");
  if (is_csv && npos != 2) die(2, "usage: skog-log csv LOG CHANNEL [-o FILE]");
  if (is_stats && (npos < 1 || npos > 2)) die(2, "usage: skog-log stats LOG [CHANNEL]");
  if (is_plot && npos < 3) die(2, "usage: skog-log plot LOG CHANNEL FIELD... -o PNG");
  if (is_plot && !output) die(2, "plot: -o PNG is required");

  outset_cleanup_on_signals();
  if (outset_input(pos[0])) die(1, "%s", outset_error());
  const uint8_t *buf;
  size_t len, shrunk;
  if (sl_read_file(pos[0], &buf, &len, &shrunk) != 0) {
    if (errno == EFBIG) die(1, "%s: more than %zu MiB, the most skog-log reads", pos[0], SL_MAX_FILE >> 20);
    die(1, "%s: %s", pos[0], strerror(errno));
  }
  if (shrunk)
    fprintf(stderr, "skog-log: %s: cut from %zu to %zu bytes while being read; the rest is read\n", pos[0],
            shrunk, len);
  sl_ctx ctx = {stdout, stderr, &reg, pos[0], ""};
  int rc;
  if (is_info) {
    rc = sl_info(&ctx, buf, len);
  } else if (is_stats) {
    rc = sl_stats(&ctx, buf, len, npos == 2 ? pos[1] : NULL);
  } else if (is_csv) {
    output_file o;
    ctx.out = out_open(&o, output);
    rc = sl_csv(&ctx, buf, len, pos[1]);
    if (out_close(&o, rc == 0) != 0 && rc == 0) {
      snprintf(ctx.why, sizeof ctx.why, "%s: could not be written%s%s", output ? output : "stdout",
               errno ? ": " : "", errno ? strerror(errno) : "");
      rc = 1;
    }
  } else {
    char deftitle[512];
    if (!title) {
      snprintf(deftitle, sizeof deftitle, "%s in %s", pos[1], pos[0]);
      title = deftitle;
    }
    sl_plot_data pd;
    rc = sl_plot_collect(&ctx, buf, len, pos[1], pos + 2, (size_t)(npos - 2), against, &pd);
    char tmp[4200];
    if (rc == 0 && outset_reserve(output, tmp, sizeof tmp)) die(1, "%s", outset_error());
    if (rc == 0) rc = sl_plot_write(&ctx, &pd, against, title, output, tmp);
    sl_plot_data_free(&pd);
  }
  sl_free_file(buf);
  sl_registry_free(&reg);
  free(pos);
  if (rc) die(1, "%s", ctx.why);
  if (outset_publish()) die(1, "%s", outset_error());
  return 0;
}
