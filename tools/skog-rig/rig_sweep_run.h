/* A sweep of the static rig over loads or deflections, as skog-rig static
 * and area run it (docs/skog-rig.md): the command line (the common and
 * sweep options of rig_cli.h), the measured table, the press over the
 * ground, each point's equilibrium and output, the CSV's first lines, and
 * what is freed at the end. Each command keeps its own rows, CSV columns,
 * plot and summary. */
#ifndef RIG_SWEEP_RUN_H
#define RIG_SWEEP_RUN_H

#include <stddef.h>

#include "rig_cli.h"
#include "rig_kinsol.h"
#include "rig_press.h"
#include "rig_rand.h"
#include "rig_table.h"

/* What a sweep command is. */
typedef struct {
  const char *name;        /* "static": in messages and the CSV's provenance */
  const char *usage;       /* its --help */
  const char *default_csv; /* without -o */
  rig_ground ground;       /* the ground without --ground and its options */
  int ground_ok;           /* takes --ground, --height, --offset, --mu */
  int noise_needs_deflections, deflection_zero_ok; /* rig_sweep_finish's */
  const rig_table_want *measured; /* the columns --measured must have */
  size_t measured_columns; /* an input: no output may replace it */
} rig_sweep_command;

typedef struct {
  const rig_sweep_command *cmd;
  rig_common c;
  rig_sweep sw;
  int loads_mode; /* the values are loads (else deflections) */
  double *vals;
  size_t n;
  void *rows;          /* n rows of the command's, zeroed */
  rig_table *measured; /* NULL without --measured */
  skog_terrain *ground;
  rig_press press;
  rig_rand rng; /* seeded by --seed */
  rig_outputs out;
  int have_out; /* out is open and not yet committed */
} rig_sweep_run;

/* From the command line to the press: the options, the values, the tyre,
 * n rows of row_size bytes, the measured table, the ground and the press.
 * 0 to go on, -1 after --help, or an exit code after the message; then,
 * and after the outputs, rig_sweep_run_free. */
int rig_sweep_run_start(rig_sweep_run *r, const rig_sweep_command *cmd, int argc, char **argv,
                        size_t row_size);

/* Point k: at a load (*load set to it), KINSOL's equilibrium deflection,
 * with *info, and when bisection is not NULL the bisection's answer and
 * *gap (rig_press_bisect); at a deflection, that one, *info zero. Then
 * *delta and the tyre's output there, *o. 0, or RIG_EXIT_FAIL after the
 * message. */
int rig_sweep_run_point(rig_sweep_run *r, size_t k, double *load, double *delta,
                        rig_equilibrium_info *info, double *bisection, double *gap,
                        skog_tyre_output *o);

/* x with --noise's seeded Gaussian noise on it (x itself without --noise). */
double rig_sweep_run_noisy(rig_sweep_run *r, double x);

/* Opens the outputs and writes the CSV's provenance, "#: test = test" and
 * the noise's lines. 0, or an exit code after the message. */
int rig_sweep_run_open(rig_sweep_run *r, const char *test);

void rig_sweep_run_free(rig_sweep_run *r);

#endif
