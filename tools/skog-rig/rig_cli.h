/* skog-rig's command line: the options the three tests share, number
 * lists, and the outputs (CSV and PNG) that appear whole or not at all. */
#ifndef RIG_CLI_H
#define RIG_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "outset.h"
#include "rig_ground.h"
#include "rig_plot.h"
#include "skog/tyre.h"

/* Exit codes: 0 done, 1 a failure (input, output, solver), 2 a usage error. */
enum { RIG_EXIT_OK = 0, RIG_EXIT_FAIL = 1, RIG_EXIT_USAGE = 2 };

/* Prints "skog-rig: message" (one line) and returns code. */
int rig_error(int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Options every command takes. */
typedef struct {
  const char *tyre_path;
  skog_tyre_params *tyre;
  rig_ground ground;
  const char *csv;        /* -o; "-" for stdout */
  const char *png;        /* --png, NULL: beside the CSV */
  int no_png;
  int quiet;
} rig_common;

/* Tries argv[*i] as a common option (consuming its value): 1 taken, 0 not
 * one of them, or -RIG_EXIT_USAGE after printing the error. ground_ok: the
 * command takes --ground, --height, --offset, --mu. */
int rig_common_option(rig_common *c, int argc, char **argv, int *i, int ground_ok);
/* After the options: loads the tyre (required). 0, or an exit code. */
int rig_common_finish(rig_common *c, const char *default_csv);
void rig_common_free(rig_common *c);

/* The value of option argv[*i] (advancing *i), or NULL after an error. */
const char *rig_option_value(int argc, char **argv, int *i);
/* A finite number; 0, or RIG_EXIT_USAGE after "skog-rig: OPT: ...". */
int rig_parse_double(const char *opt, const char *s, double *v);
/* "a,b,c" or "from:to:step" (both ends in); sorted, at most 100000. */
int rig_parse_list(const char *opt, const char *s, double **vals, size_t *n);

/* The sweep options of static and area: --loads or --deflections (one
 * list), --measured TABLE, --noise REL and --seed N. */
typedef struct {
  const char *loads, *deflections, *measured;
  double noise, seed;
} rig_sweep;
#define RIG_SWEEP_INIT {NULL, NULL, NULL, 0, 1}

/* Tries argv[*i] as a sweep option (consuming its value): 1 taken, 0 not
 * one of them, or -RIG_EXIT_USAGE after printing the error. */
int rig_sweep_option(rig_sweep *s, int argc, char **argv, int *i);
/* After the options: checks them (cmd names the command in messages;
 * noise_needs_deflections: noise is put on measured forces, so only a
 * deflection sweep takes it; deflection_zero_ok: a deflection of 0 is
 * allowed) and parses the list, loads by default (5 to 60 kN). Sets
 * *loads_mode and the values (the caller frees them). 0, or an exit code. */
int rig_sweep_finish(const rig_sweep *s, const char *cmd, int noise_needs_deflections,
                     int deflection_zero_ok, int *loads_mode, double **vals, size_t *n);

/* The outputs of one run. */
typedef struct {
  outfile csv;
  FILE *f; /* the CSV stream: the temporary, or stdout */
  int to_stdout;
  rig_plot plot;
  int plotting;
} rig_outputs;

int rig_outputs_open(rig_outputs *o, const rig_common *c);
/* The plot script, after the CSV is written, in *g (NULL when no PNG is
 * wanted). 0, or RIG_EXIT_FAIL after the message. */
int rig_outputs_plot(rig_outputs *o, const rig_common *c, int width, int height, FILE **g);
/* Draws, then renames CSV and PNG into place. 0, or an exit code. */
int rig_outputs_commit(rig_outputs *o);
void rig_outputs_abandon(rig_outputs *o);

/* The last component of a path (for legends). */
const char *rig_basename(const char *path);

/* The attribute lines every skog-rig CSV starts with. */
void rig_write_provenance(FILE *f, const char *command, const rig_common *c, int with_ground);

#endif
