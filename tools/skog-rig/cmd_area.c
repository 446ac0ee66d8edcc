/* skog-rig area: the contact area against load on flat ground, both the
 * super-ellipse of model.md §11 and the element count (the report's
 * Fig. 50-51), at the KINSOL equilibrium of each load (docs/skog-rig.md). */
#include <math.h>

#include "rig_commands.h"
#include "rig_sweep_run.h"

static const char usage[] =
    "usage: skog-rig area --tyre FILE [--loads LIST | --deflections LIST]\n"
    "                     [--noise REL [--seed N]] [--measured TABLE]\n"
    "                     [-o OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "The contact area of the tyre at rest on flat ground against the load: the\n"
    "super-ellipse (UNLOADED_RADIUS, CONTACT_HALF_WIDTH, SUPERELLIPSE_N) and the\n"
    "element count (ELEMENT_AREA per element in contact, half on the shoulders),\n"
    "with the mean ground pressure Fz / element area.\n"
    "\n"
    "  --tyre FILE         tyre property file (.tir)\n"
    "  --loads LIST        N: the equilibrium deflection of each load by KINSOL\n"
    "                      (default 5000:60000:5000); a,b,c or FROM:TO:STEP\n"
    "  --deflections LIST  m: at these deflections instead\n"
    "  --noise REL         seeded Gaussian noise of relative size REL on both areas\n"
    "                      (synthetic planimeter readings); --seed N (default 1)\n"
    "  --measured TABLE    draw a measured area table (load, area) in the PNG too\n"
    "  -o OUT.csv          the CSV (default skog-rig-area.csv; - for standard output);\n"
    "                      the PNG beside it; --png OUT.png, --no-png\n"
    "  --quiet             no summary on standard output\n";

typedef struct {
  double load, delta, area_se, area_el, pressure, length, width;
  int elements, kinsol;
} area_row;

static void plot_area(FILE *g, const rig_common *c, const area_row *rows, size_t n,
                      const rig_table *measured) {
  fputs("$model << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.10g %.10g %.10g %.10g\n", rows[k].load / 1000, rows[k].area_se, rows[k].area_el,
            rows[k].pressure / 1000);
  fputs("EOD\n", g);
  if (measured) {
    int ml, ma;
    skog_error e;
    rig_table_column(measured, "load", RIG_DIM_FORCE, 1, &ml, &e);
    rig_table_column(measured, "area", RIG_DIM_AREA, 1, &ma, &e);
    fputs("$measured << EOD\n", g);
    for (size_t k = 0; k < measured->nrow; k++)
      fprintf(g, "%.10g %.10g\n", rig_table_at(measured, k, ml) / 1000, rig_table_at(measured, k, ma));
    fputs("EOD\n", g);
  }
  char title[400];
  snprintf(title, sizeof title, "skog-rig area: %s on flat ground", rig_basename(c->tyre_path));
  fputs("set title ", g);
  tool_gnuplot_quoted(g, title);
  fputs("\nset xlabel 'load [kN]'\nset ylabel 'contact area [m^2]'\nset y2label 'mean pressure [kPa]'\n"
        "set ytics nomirror\nset y2tics\nset grid\nset key bottom right\n"
        "plot $model using 1:2 with linespoints pt 7 ps 0.6 lw 2 title 'super-ellipse', "
        "$model using 1:3 with linespoints pt 5 ps 0.6 lw 2 title 'element count', "
        "$model using 1:4 axes x1y2 with lines dt 2 lw 1 title 'mean pressure (element area)'",
        g);
  if (measured) {
    char t[300];
    snprintf(t, sizeof t, "measured: %s", rig_basename(measured->name));
    fputs(", $measured using 1:2 with points pt 6 ps 1.3 lc rgb 'black' title ", g);
    tool_gnuplot_quoted(g, t);
  }
  fputc('\n', g);
}

static const rig_table_want measured_columns[] = {{"load", RIG_DIM_FORCE, 1},
                                                   {"area", RIG_DIM_AREA, 1}};

static const rig_sweep_command area_command = {
    .name = "area", .usage = usage, .default_csv = "skog-rig-area.csv",
    .ground = {RIG_GROUND_FLAT, RIG_GROUND_DEFAULT_HEIGHT, 0, 0.8}, .ground_ok = 0,
    .noise_needs_deflections = 0, .deflection_zero_ok = 0,
    .measured = measured_columns,
    .measured_columns = sizeof measured_columns / sizeof measured_columns[0]};

int rig_cmd_area(int argc, char **argv) {
  rig_sweep_run run;
  int rc = rig_sweep_run_start(&run, &area_command, argc, argv, sizeof(area_row));
  if (rc) goto done;
  rc = RIG_EXIT_FAIL;
  area_row *rows = run.rows;
  double r0 = 0, b = 0;
  skog_tyre_params_get(run.c.tyre, "UNLOADED_RADIUS", &r0);
  skog_tyre_params_get(run.c.tyre, "CONTACT_HALF_WIDTH", &b);
  for (size_t k = 0; k < run.n; k++) {
    area_row *r = &rows[k];
    skog_tyre_output o;
    rig_equilibrium_info info;
    if (rig_sweep_run_point(&run, k, &r->load, &r->delta, &info, NULL, NULL, &o)) goto done;
    r->kinsol = info.kinsol;
    if (!run.loads_mode) r->load = o.force[2];
    r->area_se = rig_sweep_run_noisy(&run, o.area_superellipse);
    r->area_el = rig_sweep_run_noisy(&run, o.area_elements);
    r->pressure = o.mean_pressure;
    r->elements = o.elements_in_contact;
    double dc = fmin(o.deflection, r0); /* the super-ellipse's half-length, model.md §11 */
    r->length = 2 * sqrt(fmax(0, r0 * r0 - (r0 - dc) * (r0 - dc)));
    r->width = 2 * b;
  }

  if (rig_sweep_run_open(&run, "area")) goto done;
  FILE *f = run.out.f;
  fprintf(f, "%s,area_superellipse,area_elements,elements,mean_pressure,length,width%s\n%s,m2,m2,-,Pa,m,m%s\n",
          run.loads_mode ? "load,deflection" : "deflection,load", run.loads_mode ? ",kinsol" : "",
          run.loads_mode ? "N,m" : "m,N", run.loads_mode ? ",-" : "");
  for (size_t k = 0; k < run.n; k++) {
    const area_row *r = &rows[k];
    if (run.loads_mode)
      fprintf(f, "%.10g,%.12g", r->load, r->delta);
    else
      fprintf(f, "%.12g,%.10g", r->delta, r->load);
    fprintf(f, ",%.8g,%.8g,%d,%.8g,%.8g,%.8g", r->area_se, r->area_el, r->elements, r->pressure,
            r->length, r->width);
    if (run.loads_mode) fprintf(f, ",%d", r->kinsol);
    fputc('\n', f);
  }
  FILE *g;
  if (rig_outputs_plot(&run.out, &run.c, 900, 600, &g)) goto done;
  if (g) plot_area(g, &run.c, rows, run.n, run.measured);
  run.have_out = 0;
  if ((rc = rig_outputs_commit(&run.out)) != 0) goto done;
  if (!run.c.quiet && !run.out.to_stdout)
    printf("skog-rig area: %zu %s; super-ellipse %.4g to %.4g m2, element count %.4g to %.4g m2; wrote %s\n",
           run.n, run.loads_mode ? "loads" : "deflections", rows[0].area_se, rows[run.n - 1].area_se,
           rows[0].area_el, rows[run.n - 1].area_el, run.c.csv);
  rc = RIG_EXIT_OK;
done:
  rig_sweep_run_free(&run);
  return rc < 0 ? RIG_EXIT_OK : rc;
}
