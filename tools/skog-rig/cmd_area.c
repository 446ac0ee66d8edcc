/* skog-rig area: the contact area against load on flat ground, both the
 * super-ellipse of model.md §11 and the element count (the report's
 * Fig. 50-51), at the KINSOL equilibrium of each load (docs/skog-rig.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rig_cli.h"
#include "rig_commands.h"
#include "rig_kinsol.h"
#include "rig_press.h"
#include "rig_rand.h"
#include "rig_table.h"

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

int rig_cmd_area(int argc, char **argv) {
  rig_common c = {0};
  c.ground = (rig_ground){RIG_GROUND_FLAT, RIG_GROUND_DEFAULT_HEIGHT, 0, 0.8};
  rig_sweep sw = RIG_SWEEP_INIT;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int r = rig_common_option(&c, argc, argv, &i, 0);
    if (!r) r = rig_sweep_option(&sw, argc, argv, &i);
    if (r < 0) return -r;
    if (r) continue;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) return fputs(usage, stdout), RIG_EXIT_OK;
    return rig_error(RIG_EXIT_USAGE, "area: unknown option '%.40s' (see skog-rig area --help)", a);
  }
  int loads_mode;
  double *vals;
  size_t n;
  int rc = rig_sweep_finish(&sw, "area", 0, 0, &loads_mode, &vals, &n);
  if (rc) return rc;
  const char *measured_path = sw.measured;
  const double noise = sw.noise, seed = sw.seed;
  if ((rc = rig_common_finish(&c, "skog-rig-area.csv")) != 0) return free(vals), rc;

  skog_error err = {0, ""};
  rig_table *measured = NULL;
  skog_terrain *ground = NULL;
  rig_press press = {0};
  area_row *rows = calloc(n, sizeof *rows);
  rig_outputs out;
  int have_out = 0;
  double r0 = 0, b = 0;
  skog_tyre_params_get(c.tyre, "UNLOADED_RADIUS", &r0);
  skog_tyre_params_get(c.tyre, "CONTACT_HALF_WIDTH", &b);
  rc = RIG_EXIT_FAIL;
  if (!rows) { rig_error(RIG_EXIT_FAIL, "out of memory"); goto done; }
  if (measured_path) {
    int col;
    if (rig_table_load(measured_path, &measured, &err) != SKOG_OK ||
        rig_table_column(measured, "load", RIG_DIM_FORCE, 1, &col, &err) != SKOG_OK ||
        rig_table_column(measured, "area", RIG_DIM_AREA, 1, &col, &err) != SKOG_OK) {
      rig_error(RIG_EXIT_FAIL, "%s", err.message);
      goto done;
    }
  }
  if (rig_ground_build(&c.ground, &ground, &err) != SKOG_OK ||
      rig_press_init(&press, c.tyre, ground, 0, 0, &err) != SKOG_OK) {
    rig_error(RIG_EXIT_FAIL, "%s", err.message);
    goto done;
  }
  rig_rand rng;
  rig_rand_seed(&rng, (uint64_t)seed);
  for (size_t k = 0; k < n; k++) {
    area_row *r = &rows[k];
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    if (loads_mode) {
      rig_equilibrium_info info;
      r->load = vals[k];
      if (rig_equilibrium(&press, r->load, &r->delta, &info, &err) != SKOG_OK) {
        rig_error(RIG_EXIT_FAIL, "load %g N: %s", r->load, err.message);
        goto done;
      }
      r->kinsol = info.kinsol;
    } else {
      r->delta = vals[k];
    }
    if (rig_press_at(&press, r->delta, &o, &err) != SKOG_OK) {
      rig_error(RIG_EXIT_FAIL, "%s", err.message);
      goto done;
    }
    if (!loads_mode) r->load = o.force[2];
    r->area_se = o.area_superellipse, r->area_el = o.area_elements;
    if (noise > 0) {
      r->area_se *= 1 + noise * rig_rand_normal(&rng);
      r->area_el *= 1 + noise * rig_rand_normal(&rng);
    }
    r->pressure = o.mean_pressure;
    r->elements = o.elements_in_contact;
    double dc = fmin(o.deflection, r0); /* the super-ellipse's half-length, model.md §11 */
    r->length = 2 * sqrt(fmax(0, r0 * r0 - (r0 - dc) * (r0 - dc)));
    r->width = 2 * b;
  }

  if (rig_outputs_open(&out, &c)) goto done;
  have_out = 1;
  FILE *f = out.f;
  rig_write_provenance(f, "area", &c, 0);
  fputs("#: test = area\n", f);
  if (noise > 0) fprintf(f, "#: noise = %.10g\n#: seed = %.0f\n", noise, seed);
  fprintf(f, "%s,area_superellipse,area_elements,elements,mean_pressure,length,width%s\n%s,m2,m2,-,Pa,m,m%s\n",
          loads_mode ? "load,deflection" : "deflection,load", loads_mode ? ",kinsol" : "",
          loads_mode ? "N,m" : "m,N", loads_mode ? ",-" : "");
  for (size_t k = 0; k < n; k++) {
    const area_row *r = &rows[k];
    if (loads_mode)
      fprintf(f, "%.10g,%.12g", r->load, r->delta);
    else
      fprintf(f, "%.12g,%.10g", r->delta, r->load);
    fprintf(f, ",%.8g,%.8g,%d,%.8g,%.8g,%.8g", r->area_se, r->area_el, r->elements, r->pressure,
            r->length, r->width);
    if (loads_mode) fprintf(f, ",%d", r->kinsol);
    fputc('\n', f);
  }
  FILE *g = rig_outputs_plot(&out, &c, 900, 600);
  if (!g && !c.no_png && !(out.to_stdout && !c.png)) goto done;
  if (g) plot_area(g, &c, rows, n, measured);
  have_out = 0;
  if ((rc = rig_outputs_commit(&out)) != 0) goto done;
  if (!c.quiet && !out.to_stdout)
    printf("skog-rig area: %zu %s; super-ellipse %.4g to %.4g m2, element count %.4g to %.4g m2; wrote %s\n",
           n, loads_mode ? "loads" : "deflections", rows[0].area_se, rows[n - 1].area_se,
           rows[0].area_el, rows[n - 1].area_el, c.csv);
  rc = RIG_EXIT_OK;
done:
  if (have_out) rig_outputs_abandon(&out);
  rig_press_free(&press);
  skog_terrain_free(ground);
  rig_table_free(measured);
  free(rows);
  free(vals);
  rig_common_free(&c);
  return rc;
}
