/* skog-rig's shared command line (rig_cli.h). */
#include "rig_cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "skog/skog.h"
#include "tool_number.h"

int rig_error(int code, const char *fmt, ...) {
  char msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  for (char *p = msg; *p; p++)
    if (*p == '\n' || *p == '\r') *p = ' '; /* one line, always */
  fprintf(stderr, "skog-rig: %s\n", msg);
  return code;
}

const char *rig_option_value(int argc, char **argv, int *i) {
  if (*i + 1 >= argc) {
    rig_error(RIG_EXIT_USAGE, "%s needs a value", argv[*i]);
    return NULL;
  }
  return argv[++*i];
}

int rig_parse_double(const char *opt, const char *s, double *v) {
  *v = 0; /* also on failure, so that no caller reads an unset number */
  if (tool_option_number(s, v) != 0) return rig_error(RIG_EXIT_USAGE, "%s: '%.40s' is not a number", opt, s);
  return 0;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int rig_parse_list(const char *opt, const char *s, double **vals, size_t *n) {
  *vals = NULL, *n = 0;
  const size_t max = 100000;
  char buf[512];
  if (strlen(s) >= sizeof buf) return rig_error(RIG_EXIT_USAGE, "%s: list too long", opt);
  strcpy(buf, s);
  char *c1 = strchr(buf, ':');
  double *v = NULL;
  size_t k = 0;
  if (c1) {
    char *c2 = strchr(c1 + 1, ':');
    if (!c2 || strchr(c2 + 1, ':'))
      return rig_error(RIG_EXIT_USAGE, "%s: '%.40s' is not FROM:TO:STEP", opt, s);
    *c1 = *c2 = '\0';
    double from, to, step;
    if (rig_parse_double(opt, buf, &from) || rig_parse_double(opt, c1 + 1, &to) ||
        rig_parse_double(opt, c2 + 1, &step))
      return RIG_EXIT_USAGE;
    if (!(step > 0) || !(to >= from))
      return rig_error(RIG_EXIT_USAGE, "%s: FROM:TO:STEP needs TO >= FROM and STEP > 0", opt);
    double count = floor((to - from) / step + 1e-9) + 1;
    if (count > (double)max) return rig_error(RIG_EXIT_USAGE, "%s: more than %zu values", opt, max);
    v = malloc((size_t)count * sizeof *v);
    if (!v) return rig_error(RIG_EXIT_FAIL, "out of memory");
    for (k = 0; k < (size_t)count; k++) v[k] = from + (double)k * step;
  } else {
    size_t cap = 1;
    for (const char *p = buf; *p; p++) cap += *p == ',';
    v = malloc(cap * sizeof *v);
    if (!v) return rig_error(RIG_EXIT_FAIL, "out of memory");
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ","))
      if (rig_parse_double(opt, tok, &v[k++])) return free(v), RIG_EXIT_USAGE;
    if (k == 0) return free(v), rig_error(RIG_EXIT_USAGE, "%s: empty list", opt);
  }
  qsort(v, k, sizeof *v, cmp_double);
  size_t u = 0; /* drop repeats: a table's first column increases */
  for (size_t j = 0; j < k; j++)
    if (u == 0 || v[j] > v[u - 1]) v[u++] = v[j];
  *vals = v, *n = u;
  return 0;
}

int rig_sweep_option(rig_sweep *s, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (strcmp(a, "--loads") == 0 || strcmp(a, "--deflections") == 0 || strcmp(a, "--measured") == 0) {
    if (!(v = rig_option_value(argc, argv, i))) return -RIG_EXIT_USAGE;
    *(a[2] == 'l' ? &s->loads : a[2] == 'd' ? &s->deflections : &s->measured) = v;
    return 1;
  }
  if (strcmp(a, "--noise") == 0 || strcmp(a, "--seed") == 0) {
    if (!(v = rig_option_value(argc, argv, i)) || rig_parse_double(a, v, a[2] == 'n' ? &s->noise : &s->seed))
      return -RIG_EXIT_USAGE;
    return 1;
  }
  return 0;
}

int rig_sweep_finish(const rig_sweep *s, const char *cmd, int noise_needs_deflections,
                     int deflection_zero_ok, int *loads_mode, double **vals, size_t *n) {
  *vals = NULL, *n = 0;
  if (s->loads && s->deflections)
    return rig_error(RIG_EXIT_USAGE, "%s: give --loads or --deflections, not both", cmd);
  if (!(s->noise >= 0 && s->noise <= 0.5))
    return rig_error(RIG_EXIT_USAGE, "--noise: %g is out of range: must be in [0, 0.5]", s->noise);
  if (noise_needs_deflections && s->noise > 0 && !s->deflections)
    return rig_error(RIG_EXIT_USAGE, "--noise needs --deflections (noise on measured forces)");
  if (!(s->seed >= 0 && s->seed == floor(s->seed) && s->seed < 9e15))
    return rig_error(RIG_EXIT_USAGE, "--seed: must be a whole number >= 0");
  *loads_mode = s->deflections == NULL;
  int rc = rig_parse_list(*loads_mode ? "--loads" : "--deflections",
                          *loads_mode ? (s->loads ? s->loads : "5000:60000:5000") : s->deflections, vals, n);
  if (rc) return rc;
  for (size_t k = 0; k < *n; k++) {
    double x = (*vals)[k];
    int ok = *loads_mode ? x > 0 && x <= 1e7 : (deflection_zero_ok ? x >= 0 : x > 0) && x <= 1;
    if (!ok) {
      free(*vals);
      *vals = NULL, *n = 0;
      if (*loads_mode) return rig_error(RIG_EXIT_USAGE, "--loads: %g N is out of range: must be in (0, 1e7] N", x);
      return rig_error(RIG_EXIT_USAGE, "--deflections: %g m is out of range: must be in %s0, 1] m", x,
                       deflection_zero_ok ? "[" : "(");
    }
  }
  return 0;
}

int rig_common_option(rig_common *c, int argc, char **argv, int *i, int ground_ok) {
  const char *a = argv[*i], *val;
  double x;
  if (strcmp(a, "--tyre") == 0) {
    if (!(val = rig_option_value(argc, argv, i))) return -RIG_EXIT_USAGE;
    c->tyre_path = val;
    return 1;
  }
  if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
    if (!(val = rig_option_value(argc, argv, i))) return -RIG_EXIT_USAGE;
    c->csv = val;
    return 1;
  }
  if (strcmp(a, "--png") == 0) {
    if (!(val = rig_option_value(argc, argv, i))) return -RIG_EXIT_USAGE;
    c->png = val;
    return 1;
  }
  if (strcmp(a, "--no-png") == 0) return c->no_png = 1, 1;
  if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) return c->quiet = 1, 1;
  if (!ground_ok) return 0;
  if (strcmp(a, "--ground") == 0) {
    if (!(val = rig_option_value(argc, argv, i))) return -RIG_EXIT_USAGE;
    if (rig_ground_kind(val, &c->ground.kind) != 0)
      return -rig_error(RIG_EXIT_USAGE, "--ground: '%.40s' is not flat, step or cleat", val);
    return 1;
  }
  double *slot = strcmp(a, "--height") == 0 ? &c->ground.height
                 : strcmp(a, "--offset") == 0 ? &c->ground.offset
                 : strcmp(a, "--mu") == 0    ? &c->ground.mu
                                             : NULL;
  if (!slot) return 0;
  if (!(val = rig_option_value(argc, argv, i)) || rig_parse_double(a, val, &x)) return -RIG_EXIT_USAGE;
  if (slot == &c->ground.mu && !(x >= 0 && x <= 5))
    return -rig_error(RIG_EXIT_USAGE, "--mu: %g is out of range: must be in [0, 5]", x);
  if (slot == &c->ground.height && !(x > 0 && x <= 1))
    return -rig_error(RIG_EXIT_USAGE, "--height: %g m is out of range: must be in (0, 1] m", x);
  if (slot == &c->ground.offset && !(fabs(x) <= 100))
    return -rig_error(RIG_EXIT_USAGE, "--offset: %g m is out of range: must be within 100 m", x);
  *slot = x;
  return 1;
}

int rig_common_finish(rig_common *c, const char *default_csv) {
  if (!c->tyre_path) return rig_error(RIG_EXIT_USAGE, "--tyre FILE is required (see --help)");
  if (!c->csv) c->csv = default_csv;
  skog_error err = {0, ""};
  if (skog_tyre_params_load(c->tyre_path, &c->tyre, &err) != SKOG_OK)
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  return 0;
}

void rig_common_free(rig_common *c) {
  skog_tyre_params_free(c->tyre);
  c->tyre = NULL;
}

int rig_outputs_open(rig_outputs *o, const rig_common *c) {
  memset(o, 0, sizeof *o);
  if (strcmp(c->csv, "-") == 0) {
    o->to_stdout = 1;
    o->f = stdout;
    return 0;
  }
  if (outset_input(c->tyre_path) || outfile_open(&o->csv, c->csv) != 0)
    return rig_error(RIG_EXIT_FAIL, "%s", outset_error());
  o->f = o->csv.f;
  return 0;
}

int rig_outputs_plot(rig_outputs *o, const rig_common *c, int width, int height, FILE **g) {
  *g = NULL;
  if (c->no_png || (o->to_stdout && !c->png)) return 0;
  char png[4096];
  if (c->png)
    snprintf(png, sizeof png, "%s", c->png);
  else
    rig_png_beside(c->csv, png, sizeof png);
  skog_error err = {0, ""};
  if (rig_plot_open(&o->plot, png, width, height, &err) != SKOG_OK)
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  o->plotting = 1;
  *g = o->plot.f;
  return 0;
}

int rig_outputs_commit(rig_outputs *o) {
  skog_error err = {0, ""};
  if (o->plotting && rig_plot_render(&o->plot, &err) != SKOG_OK) {
    rig_outputs_abandon(o);
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  }
  if (o->to_stdout) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
      rig_outputs_abandon(o);
      return rig_error(RIG_EXIT_FAIL, "cannot write the CSV to standard output");
    }
  } else if (outfile_close(&o->csv) != 0) {
    o->f = NULL;
    int e = errno;
    rig_outputs_abandon(o);
    return rig_error(RIG_EXIT_FAIL, "%s: cannot write: %s", o->csv.path, strerror(e));
  }
  o->f = NULL;
  if (o->plotting && rig_plot_commit(&o->plot, &err) != SKOG_OK)
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  o->plotting = 0;
  if (outset_publish() != 0) return rig_error(RIG_EXIT_FAIL, "%s", outset_error());
  return 0;
}

void rig_outputs_abandon(rig_outputs *o) {
  if (!o->to_stdout && o->f) outfile_abandon(&o->csv);
  o->f = NULL;
  if (o->plotting) rig_plot_abandon(&o->plot), o->plotting = 0;
}

const char *rig_basename(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

void rig_write_provenance(FILE *f, const char *command, const rig_common *c, int with_ground) {
  double kpa = 0;
  skog_tyre_params_get(c->tyre, "INFLATION_PRESSURE", &kpa);
  fprintf(f, "# skog-rig %s (Skog %s), docs/skog-rig.md; a table of docs/formats/tables.md\n",
          command, skog_version_string());
  fprintf(f, "#: source = model: skog-rig %s\n", command);
  fputs("#: tyre = ", f);
  for (const char *p = c->tyre_path; *p && p - c->tyre_path < 100; p++)
    fputc((unsigned char)*p < 0x20 || *p == 0x7f ? '?' : *p, f); /* a path is one line */
  fputc('\n', f);
  if (kpa > 0) fprintf(f, "#: pressure = %.10g kPa\n", kpa / 1000);
  if (with_ground) {
    fprintf(f, "#: mu = %.10g\n", c->ground.mu);
    if (c->ground.kind != RIG_GROUND_FLAT) {
      fprintf(f, "#: height = %.10g m\n", c->ground.height);
      fprintf(f, "#: offset = %.10g m\n", c->ground.offset);
    }
  }
}
