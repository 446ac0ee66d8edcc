/* skog-rig static: force-deflection of a non-rolling tyre pressed onto
 * flat ground, a step or a triangular cleat; the equilibrium deflection at
 * each load by KINSOL, checked against bisection (docs/skog-rig.md). */
#include <math.h>

#include "rig_commands.h"
#include "rig_sweep_run.h"

static const char usage[] =
    "usage: skog-rig static --tyre FILE [--ground flat|step|cleat] [--height M] [--offset M]\n"
    "                       [--mu MU] [--loads LIST | --deflections LIST]\n"
    "                       [--noise REL [--seed N]] [--measured TABLE]\n"
    "                       [-o OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "Presses the tyre, not rolling, straight down onto the ground and reports the\n"
    "vertical force Fz and the force along the rig Fx against the deflection (the\n"
    "hub's travel from first contact): the quasi-static envelopment test.\n"
    "\n"
    "  --tyre FILE         tyre property file (.tir, docs/formats/tyre.md)\n"
    "  --ground KIND       flat (default), step (face at x = offset, ground at\n"
    "                      height beyond it) or cleat (triangular, 90-degree apex\n"
    "                      at x = offset); the hub is at x = 0\n"
    "  --height M          step or cleat height (default 0.05 m)\n"
    "  --offset M          x of the step's face or the cleat's apex (default 0)\n"
    "  --mu MU             friction value of the ground (default 0.8)\n"
    "  --loads LIST        N: solve for the equilibrium deflection at each load with\n"
    "                      KINSOL (default 5000:60000:5000); LIST is a,b,c or\n"
    "                      FROM:TO:STEP\n"
    "  --deflections LIST  m: report the forces at these deflections instead\n"
    "  --noise REL         add seeded Gaussian noise of relative size REL to Fz and\n"
    "                      Fx (with --deflections): synthetic measurements\n"
    "  --seed N            the noise's seed (default 1)\n"
    "  --measured TABLE    draw a measured force-deflection table in the PNG too\n"
    "  -o OUT.csv          the CSV (default skog-rig-static.csv; - for standard\n"
    "                      output); the PNG goes beside it as OUT.png\n"
    "  --png OUT.png       the PNG's path; --no-png: none\n"
    "  --quiet             no summary on standard output\n";

typedef struct {
  double load, delta, fz, fx, bisection, gap;
  int kinsol, iterations, elements;
  double area_se, area_el;
} static_row;

static int plot_static(FILE *g, const rig_common *c, rig_press *press, const static_row *rows,
                       size_t n, const rig_table *measured, int loads_mode) {
  if (loads_mode) {
    /* the curve the equilibria lie on, every 0.25 mm from first contact */
    skog_error e;
    double top = 1.05 * rows[n - 1].delta + 0.002;
    fputs("$curve << EOD\n", g);
    for (double d = 0; d <= top; d += 0.00025) {
      double fz, fx;
      if (rig_press_force(press, d, &fz, &fx, &e) != SKOG_OK) return rig_error(RIG_EXIT_FAIL, "%s", e.message);
      fprintf(g, "%.10g %.10g %.10g\n", d * 1000, fz / 1000, fx / 1000);
    }
    fputs("EOD\n", g);
  }
  fputs("$model << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.10g %.10g %.10g\n", rows[k].delta * 1000, rows[k].fz / 1000, rows[k].fx / 1000);
  fputs("EOD\n", g);
  int mz = -1, md = -1, mx = -1;
  if (measured) {
    skog_error e;
    rig_table_column(measured, "deflection", RIG_DIM_LENGTH, 0, &md, &e);
    rig_table_column(measured, "fz", RIG_DIM_FORCE, 0, &mz, &e);
    rig_table_column(measured, "fx", RIG_DIM_FORCE, 0, &mx, &e);
    fputs("$measured << EOD\n", g);
    for (size_t k = 0; k < measured->nrow; k++)
      fprintf(g, "%.10g %.10g %.10g\n", rig_table_at(measured, k, md) * 1000,
              rig_table_at(measured, k, mz) / 1000, mx >= 0 ? rig_table_at(measured, k, mx) / 1000 : 0);
    fputs("EOD\n", g);
  }
  fputs("set title ", g);
  char title[400];
  snprintf(title, sizeof title, "skog-rig static: %s on %s%s", rig_basename(c->tyre_path),
           rig_ground_name(c->ground.kind),
           c->ground.kind == RIG_GROUND_FLAT ? " ground" : "");
  tool_gnuplot_quoted(g, title);
  fputs("\nset xlabel 'deflection from first contact [mm]'\nset ylabel 'force on the hub [kN]'\n"
        "set grid\nset key top left\n",
        g);
  if (loads_mode)
    fputs("plot $curve using 1:2 with lines lw 2 lc rgb '#6020a0' title 'Fz (model)', "
          "$curve using 1:3 with lines lw 2 lc rgb '#20a060' title 'Fx (model)', "
          "$model using 1:2 with points pt 7 ps 1 lc rgb '#6020a0' title 'equilibria (KINSOL)'", g);
  else
    fputs("plot $model using 1:2 with linespoints pt 7 ps 0.6 lw 2 title 'Fz (model)', "
          "$model using 1:3 with linespoints pt 5 ps 0.5 lw 2 title 'Fx (model)'", g);
  if (measured) {
    fputs(", $measured using 1:2 with points pt 6 ps 1.2 lc rgb 'black' title ", g);
    char t[300];
    snprintf(t, sizeof t, "Fz measured: %s", rig_basename(measured->name));
    tool_gnuplot_quoted(g, t);
    if (mx >= 0) fputs(", $measured using 1:3 with points pt 4 ps 1.2 lc rgb 'gray30' title 'Fx measured'", g);
  }
  fputc('\n', g);
  return 0;
}

static const rig_table_want measured_columns[] = {
    {"deflection", RIG_DIM_LENGTH, 1}, {"fz", RIG_DIM_FORCE, 1}, {"fx", RIG_DIM_FORCE, 0}};

static const rig_sweep_command static_command = {
    .name = "static", .usage = usage, .default_csv = "skog-rig-static.csv",
    .ground = {RIG_GROUND_FLAT, RIG_GROUND_DEFAULT_HEIGHT, 0, 0.8}, .ground_ok = 1,
    .noise_needs_deflections = 1, .deflection_zero_ok = 1,
    .measured = measured_columns,
    .measured_columns = sizeof measured_columns / sizeof measured_columns[0]};

int rig_cmd_static(int argc, char **argv) {
  if (rig_has_soil(argc, argv)) return rig_cmd_static_soil(argc, argv);
  rig_sweep_run run;
  int rc = rig_sweep_run_start(&run, &static_command, argc, argv, sizeof(static_row));
  if (rc) goto done;
  rc = RIG_EXIT_FAIL;
  static_row *rows = run.rows;
  int kinsol_count = 0;
  double worst = 0;
  for (size_t k = 0; k < run.n; k++) {
    static_row *r = &rows[k];
    skog_tyre_output o;
    rig_equilibrium_info info;
    if (rig_sweep_run_point(&run, k, &r->load, &r->delta, &info, &r->bisection, &r->gap, &o)) goto done;
    r->kinsol = info.kinsol;
    r->iterations = (int)info.iterations;
    kinsol_count += r->kinsol;
    if (r->kinsol) worst = fmax(worst, fabs(r->delta - r->bisection));
    r->fz = rig_sweep_run_noisy(&run, o.force[2]);
    r->fx = rig_sweep_run_noisy(&run, o.force[0]);
    r->elements = o.elements_in_contact;
    r->area_se = o.area_superellipse, r->area_el = o.area_elements;
  }

  if (rig_sweep_run_open(&run, rig_ground_name(run.c.ground.kind))) goto done;
  FILE *f = run.out.f;
  if (run.loads_mode) {
    fputs("load,deflection,fz,fx,bisection,kinsol,iterations,step,elements,area_superellipse,area_elements\n"
          "N,m,N,N,m,-,-,N,-,m2,m2\n", f);
    for (size_t k = 0; k < run.n; k++) {
      const static_row *r = &rows[k];
      fprintf(f, "%.10g,%.12g,%.10g,%.10g,%.12g,%d,%d,%.6g,%d,%.8g,%.8g\n", r->load, r->delta, r->fz,
              r->fx, r->bisection, r->kinsol, r->iterations, r->gap, r->elements, r->area_se, r->area_el);
    }
  } else {
    fputs("deflection,fz,fx,elements,area_superellipse,area_elements\nm,N,N,-,m2,m2\n", f);
    for (size_t k = 0; k < run.n; k++) {
      const static_row *r = &rows[k];
      fprintf(f, "%.12g,%.10g,%.10g,%d,%.8g,%.8g\n", r->delta, r->fz, r->fx, r->elements, r->area_se, r->area_el);
    }
  }
  FILE *g;
  if (rig_outputs_plot(&run.out, &run.c, 900, 600, &g)) goto done;
  if (g && plot_static(g, &run.c, &run.press, rows, run.n, run.measured, run.loads_mode)) goto done;
  run.have_out = 0;
  if ((rc = rig_outputs_commit(&run.out)) != 0) goto done;
  if (!run.c.quiet && !run.out.to_stdout) {
    if (run.loads_mode)
      printf("skog-rig static: %zu loads on %s ground: KINSOL converged at %d, %zu in a step of the "
             "curve (bisection); max |KINSOL - bisection| %.3g m; %ld tyre evaluations; wrote %s\n",
             run.n, rig_ground_name(run.c.ground.kind), kinsol_count, run.n - (size_t)kinsol_count, worst,
             run.press.evaluations, run.c.csv);
    else
      printf("skog-rig static: %zu deflections on %s ground; wrote %s\n", run.n,
             rig_ground_name(run.c.ground.kind), run.c.csv);
  }
  rc = RIG_EXIT_OK;
done:
  rig_sweep_run_free(&run);
  return rc < 0 ? RIG_EXIT_OK : rc;
}
