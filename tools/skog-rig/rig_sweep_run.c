/* A sweep of the static rig (rig_sweep_run.h): what skog-rig static and
 * area share. */
#include "rig_sweep_run.h"

#include <stdlib.h>
#include <string.h>

static int command_line(rig_sweep_run *r, int argc, char **argv) {
  const rig_sweep_command *cmd = r->cmd;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int o = rig_common_option(&r->c, argc, argv, &i, cmd->ground_ok);
    if (!o) o = rig_sweep_option(&r->sw, argc, argv, &i);
    if (o < 0) return -o;
    if (o) continue;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) return fputs(cmd->usage, stdout), -1;
    return rig_error(RIG_EXIT_USAGE, "%s: unknown option '%.40s' (see skog-rig %s --help)", cmd->name,
                     a, cmd->name);
  }
  int rc = rig_sweep_finish(&r->sw, cmd->name, cmd->noise_needs_deflections, cmd->deflection_zero_ok,
                            &r->loads_mode, &r->vals, &r->n);
  if (rc) return rc;
  return rig_common_finish(&r->c, cmd->default_csv);
}

int rig_sweep_run_start(rig_sweep_run *r, const rig_sweep_command *cmd, int argc, char **argv,
                        size_t row_size) {
  memset(r, 0, sizeof *r);
  r->cmd = cmd;
  r->c.ground = cmd->ground;
  r->sw = (rig_sweep)RIG_SWEEP_INIT;
  int rc = command_line(r, argc, argv);
  if (rc) return rc;
  skog_error err = {0, ""};
  if (!(r->rows = calloc(r->n, row_size))) return rig_error(RIG_EXIT_FAIL, "out of memory");
  const char *measured = r->sw.measured;
  if (measured) {
    if (rig_table_load_with(measured, cmd->measured, cmd->measured_columns, &r->measured, &err) != SKOG_OK)
      return rig_error(RIG_EXIT_FAIL, "%s", err.message);
    if (outset_input(measured))
      return rig_error(RIG_EXIT_FAIL, "%s", outset_error());
  }
  if (rig_press_on_ground(&r->press, r->c.tyre, &r->c.ground, &r->ground, &err) != SKOG_OK)
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  rig_rand_seed(&r->rng, (uint64_t)r->sw.seed);
  return 0;
}

int rig_sweep_run_point(rig_sweep_run *r, size_t k, double *load, double *delta,
                        rig_equilibrium_info *info, double *bisection, double *gap,
                        skog_tyre_output *o) {
  skog_error err = {0, ""};
  *o = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
  if (r->loads_mode) {
    *load = r->vals[k];
    if (rig_equilibrium(&r->press, *load, delta, info, &err) != SKOG_OK ||
        (bisection && rig_press_bisect(&r->press, *load, 1e-10, bisection, gap, &err) != SKOG_OK))
      return rig_error(RIG_EXIT_FAIL, "load %g N: %s", *load, err.message);
  } else {
    memset(info, 0, sizeof *info);
    *delta = r->vals[k];
  }
  if (rig_press_at(&r->press, *delta, o, &err) != SKOG_OK) return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  return 0;
}

double rig_sweep_run_noisy(rig_sweep_run *r, double x) {
  return r->sw.noise > 0 ? x * (1 + r->sw.noise * rig_rand_normal(&r->rng)) : x;
}

int rig_sweep_run_open(rig_sweep_run *r, const char *test) {
  int rc = rig_outputs_open(&r->out, &r->c);
  if (rc) return rc;
  r->have_out = 1;
  FILE *f = r->out.f;
  rig_write_provenance(f, r->cmd->name, &r->c, r->cmd->ground_ok);
  fprintf(f, "#: test = %s\n", test);
  if (r->sw.noise > 0) fprintf(f, "#: noise = %.10g\n#: seed = %.0f\n", r->sw.noise, r->sw.seed);
  return 0;
}

void rig_sweep_run_free(rig_sweep_run *r) {
  if (r->have_out) rig_outputs_abandon(&r->out);
  r->have_out = 0;
  rig_press_free(&r->press);
  skog_terrain_free(r->ground);
  rig_table_free(r->measured);
  free(r->rows);
  free(r->vals);
  rig_common_free(&r->c);
}
