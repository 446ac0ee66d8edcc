/* The bogie angle plots (the report's Fig. 52-55): the front and the rear
 * bogies' left and right arm angles against distance, drawn by gnuplot
 * into PNGs that appear only when complete. */
#include <stdio.h>
#include <string.h>

#include "outset.h"
#include "run.h"
#include "sim_internal.h"
#include "tool_error.h"
#include "tool_gnuplot.h"

static int fail(skog_error *err, int code, const char *what, const char *path) {
  return tool_fail(err, code, "--plot: %.80s%s%.150s", what, path ? ": " : "", path ? path : "");
}

static int one_plot(const sim *s, const sim_config *cfg, const run_result *r, const char *prefix,
                    int role, const char *which, skog_error *err) {
  int cols[RUN_MAX_ANGLES], n = 0;
  for (int k = 0; k < r->angles.njoint; k++)
    if (r->angles.role[k] == role) cols[n++] = k;
  if (n == 0) return SKOG_OK; /* no such bogie: no plot */
  if (r->nrows < 2) return fail(err, SKOG_ERANGE, "the run is too short to plot", NULL);
  char png[4096], data[4200], script[4200], tmp_png[4200];
  if ((size_t)snprintf(png, sizeof png, "%s-%s-bogies.png", prefix, which) >= sizeof png)
    return fail(err, SKOG_ERANGE, "prefix too long", NULL);
  if (outset_reserve(png, tmp_png, sizeof tmp_png)) return fail(err, SKOG_EIO, outset_error(), NULL);
  if (outset_scratch(png, data, sizeof data) || outset_scratch(png, script, sizeof script)) {
    outset_drop(tmp_png), outset_drop(data);
    return fail(err, SKOG_EIO, outset_error(), NULL);
  }
  int rc = SKOG_OK;
  FILE *d = fopen(data, "w"), *g = d ? fopen(script, "w") : NULL;
  if (!d || !g) {
    if (d) fclose(d);
    rc = fail(err, SKOG_EIO, "cannot write beside", png);
    goto out;
  }
  /* the settling is no part of the run, unless the run is all settling */
  size_t after = 0;
  for (size_t i = 0; i < r->nrows; i++) after += r->row_time[i] >= r->stats_from - 0.5 * cfg->dt;
  double from = after >= 2 ? r->stats_from - 0.5 * cfg->dt : -1;
  for (size_t i = 0; i < r->nrows; i++) {
    if (r->row_time[i] < from) continue;
    fprintf(d, "%.4f", r->row_distance[i]);
    for (int c = 0; c < n; c++) fprintf(d, " %.4f", r->row_angle[cols[c]][i]);
    fputc('\n', d);
  }
  fprintf(g, "set terminal pngcairo size 1000,480 font 'sans,11' noenhanced\nset output ");
  tool_gnuplot_quoted(g, tmp_png);
  double kpa = 0;
  skog_tyre_params_get(s->tyre[0], "INFLATION_PRESSURE", &kpa);
  fprintf(g, "\nset title \"Bogie angles, %s bogie: %s, %.0f kPa tyres, payload %.0f kg, %.2f m/s, contact %s\" noenhanced\n",
          which, sim_machine(s)->name, kpa / 1000, sim_assembly(s)->payload_mass, cfg->speed,
          sim_contact_name(cfg->contact));
  fprintf(g, "set xlabel 'distance (m)'\nset ylabel 'bogie angle (deg, front wheel up +)'\nset grid\n"
             "set key below horizontal\nset autoscale xfix\nplot ");
  for (int c = 0; c < n; c++) {
    fprintf(g, "%s", c ? ", " : "");
    tool_gnuplot_quoted(g, data);
    fprintf(g, " using 1:%d with lines lw 2 title '%s'", c + 2, r->angles.name[cols[c]]);
  }
  fputc('\n', g);
  int bad = ferror(d) || ferror(g);
  bad |= fclose(d) != 0;
  bad |= fclose(g) != 0;
  if (bad) {
    rc = fail(err, SKOG_EIO, "cannot write beside", png);
    goto out;
  }
  if (tool_gnuplot(script) != 0) {
    rc = fail(err, SKOG_EIO, "gnuplot failed (is gnuplot with pngcairo installed?) for", png);
    goto out;
  }
  /* the picture waits in tmp_png for outset_publish */
out:
  outset_drop(data);
  outset_drop(script);
  if (rc) outset_drop(tmp_png);
  return rc;
}

int run_plot_check(skog_error *err) {
  if (tool_gnuplot("--version") != 0) return fail(err, SKOG_EUNSUPPORTED, "gnuplot cannot be run (is it installed?)", NULL);
  return SKOG_OK;
}

int run_plot(const sim *s, const sim_config *cfg, const run_result *r, const char *prefix,
             skog_error *err) {
  int rc = one_plot(s, cfg, r, prefix, MC_ROLE_BOGIE_FRONT, "front", err);
  if (!rc) rc = one_plot(s, cfg, r, prefix, MC_ROLE_BOGIE_REAR, "rear", err);
  return rc;
}

/* --rut: the rut depth (mm) over the box of the wheels' tracks, 0.5 m
 * around, sampled at most 400 x 400, as an image. */
int run_rut_png(const sim *s, const run_result *r, const char *png, skog_error *err) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (int i = 0; i < sim_wheel_count(s); i++)
    for (size_t k = 0; k < r->ntrack[i]; k++)
      for (int a = 0; a < 2; a++) {
        lo[a] = fmin(lo[a], r->track[i][2 * k + a] - 0.5);
        hi[a] = fmax(hi[a], r->track[i][2 * k + a] + 0.5);
      }
  if (!(lo[0] < hi[0] && lo[1] < hi[1])) return fail(err, SKOG_EINVAL, "--rut: no track to draw", NULL);
  char tmp_png[4200], data[4200], script[4200];
  if (outset_reserve(png, tmp_png, sizeof tmp_png)) return fail(err, SKOG_EIO, outset_error(), NULL);
  if (outset_scratch(png, data, sizeof data) || outset_scratch(png, script, sizeof script)) {
    outset_drop(tmp_png), outset_drop(data);
    return fail(err, SKOG_EIO, outset_error(), NULL);
  }
  double h = fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]) / 400, fmin(s->grid.dx, s->grid.dy));
  FILE *d = fopen(data, "w"), *g = fopen(script, "w");
  int rc = d && g ? SKOG_OK : fail(err, SKOG_EIO, "cannot write a scratch file for", png);
  for (double y = lo[1]; rc == SKOG_OK && y <= hi[1]; y += h) {
    for (double x = lo[0]; x <= hi[0]; x += h) {
      double p = 0;
      skog_soil_sinkage(sim_soil(s), x, y, &p, NULL);
      fprintf(d, "%.4f %.4f %.2f\n", x, y, 1000 * p);
    }
    fputc('\n', d);
  }
  if (g) {
    fprintf(g, "set terminal pngcairo size 1200,500\nset output ");
    tool_gnuplot_quoted(g, tmp_png);
    fprintf(g, "\nset title 'rut depth (mm)'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
               "set size ratio -1\nset palette defined (0 'white', 1 'yellow', 2 'red', 3 'black')\n"
               "plot ");
    tool_gnuplot_quoted(g, data);
    fprintf(g, " using 1:2:3 with image notitle\n");
  }
  if (d && fclose(d) != 0 && rc == SKOG_OK) rc = fail(err, SKOG_EIO, "cannot write", data);
  if (g && fclose(g) != 0 && rc == SKOG_OK) rc = fail(err, SKOG_EIO, "cannot write", script);
  if (rc == SKOG_OK && tool_gnuplot(script) != 0)
    rc = fail(err, SKOG_EIO, "gnuplot failed (is gnuplot with pngcairo installed?) for", png);
  outset_drop(data);
  outset_drop(script);
  if (rc) outset_drop(tmp_png);
  return rc;
}
