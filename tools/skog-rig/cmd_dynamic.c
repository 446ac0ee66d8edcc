/* skog-rig dynamic: the wheel on its rig rolling over an obstacle at
 * constant speed, integrated by CVODE (rig_dynamic.c); the force history
 * as CSV and PNG, the report's Fig. 46 (docs/skog-rig.md). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rig_cli.h"
#include "rig_commands.h"
#include "rig_dynamic.h"
#include "rig_kinsol.h"
#include "rig_press.h"

static const char usage[] =
    "usage: skog-rig dynamic --tyre FILE [--ground flat|step|cleat] [--height M]\n"
    "                        [--offset M] [--mu MU] [--speed M/S] [--load N] [--mass KG]\n"
    "                        [--inertia KGM2] [--k-susp N/M] [--c-susp NS/M]\n"
    "                        [--spin free|fixed] [--start static|touch] [--from M] [--to M]\n"
    "                        [--sync-dt S] [--out-dt S] [--rtol R] [--check-coupling]\n"
    "                        [-o OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "A wheel on a rig: the hub (mass m) on a vertical suspension, carried along x\n"
    "at constant speed over the ground; the wheel spins freely on its bearing. The\n"
    "suspension holds the load: a preload (load - m g), a spring about the static\n"
    "height on flat ground and a damper. CVODE (BDF) integrates the hub's height,\n"
    "vertical speed and the wheel's spin; the tyre's slip states advance once per\n"
    "sync step (docs/skog-rig.md). Reports Fz, Fx and the hub's motion against time.\n"
    "\n"
    "  --ground KIND      cleat (default), step or flat; --height M (0.05), --offset M\n"
    "                     (x of the cleat's apex or the step's face, default 0)\n"
    "  --speed M/S        carriage speed (default 1.0)\n"
    "  --load N           static wheel load (default 30000)\n"
    "  --mass KG          hub and wheel mass (default load / g: a dead-weight rig)\n"
    "  --inertia KGM2     wheel inertia about its axis (default 60)\n"
    "  --k-susp N/M       suspension spring (default 0: a constant load)\n"
    "  --c-susp NS/M      suspension damper (default 20000)\n"
    "  --spin free|fixed  free on its bearing (default), or held at speed / rolling\n"
    "                     radius\n"
    "  --start static|touch  begin at the static deflection on flat ground (default)\n"
    "                     or at first contact, dropped onto the ground\n"
    "  --from M, --to M   the hub's run (default -1.5 to 1.5)\n"
    "  --sync-dt S        interval of the tyre's state updates (default 0.001)\n"
    "  --out-dt S         interval of the CSV rows (default 0.005)\n"
    "  --rtol R           CVODE relative tolerance (default 1e-6)\n"
    "  --check-coupling   run again with half the sync step and report the change\n"
    "  -o OUT.csv         the CSV (default skog-rig-dynamic.csv; - for standard output);\n"
    "                     the PNG beside it; --png OUT.png, --no-png\n"
    "  --quiet            no summary on standard output\n";

static void plot_dynamic(FILE *g, const rig_common *c, const rig_dyn_sample *s, size_t n,
                         double speed) {
  fputs("$run << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.10g %.10g %.10g %.10g\n", s[k].x, s[k].fz / 1000, s[k].fx / 1000,
            s[k].z * 1000);
  fputs("EOD\n", g);
  char title[400];
  snprintf(title, sizeof title, "skog-rig dynamic: %s over a %s%s at %.3g m/s", rig_basename(c->tyre_path),
           rig_ground_name(c->ground.kind), c->ground.kind == RIG_GROUND_FLAT ? " ground" : "",
           speed);
  fputs("set multiplot layout 3,1 title ", g);
  tool_gnuplot_quoted(g, title);
  fputs("\nset grid\nset lmargin 10\nunset key\n"
        "set ylabel 'Fz [kN]'\nset format x ''\nplot $run using 1:2 with lines lw 2\n"
        "set ylabel 'Fx [kN]'\nplot $run using 1:3 with lines lw 2 lc rgb '#c03030'\n"
        "set ylabel 'hub height [mm]'\nset format x '%g'\nset xlabel 'hub position x [m] (obstacle at its offset)'\n"
        "plot $run using 1:4 with lines lw 2 lc rgb '#208020'\nunset multiplot\n",
        g);
}

/* How much two runs differ at the sample times of a (b, with half the sync
 * step, has samples at the same times): the hub height, which is smooth,
 * and the forces, as RMS and at the peaks. The largest single force
 * difference is not a fair measure: where the load sits on a step of the
 * tyre's curve the force flips between the step's two sides from sample to
 * sample, in both runs alike. */
typedef struct { double dz, fz_rms, fx_rms, fz_peak, fx_peak; } run_diff;

static run_diff compare_runs(const rig_dyn_sample *a, size_t na, const rig_dyn_sample *b, size_t nb) {
  run_diff d = {0, 0, 0, 0, 0};
  double sz = 0, sx = 0, pza = -INFINITY, pzb = -INFINITY, pxa = 0, pxb = 0;
  size_t j = 0, m = 0;
  for (size_t k = 0; k < na; k++) {
    while (j + 1 < nb && b[j].t < a[k].t - 1e-9) j++;
    if (fabs(b[j].t - a[k].t) > 1e-9) continue;
    d.dz = fmax(d.dz, fabs(a[k].z - b[j].z));
    sz += (a[k].fz - b[j].fz) * (a[k].fz - b[j].fz);
    sx += (a[k].fx - b[j].fx) * (a[k].fx - b[j].fx);
    pza = fmax(pza, a[k].fz), pzb = fmax(pzb, b[j].fz);
    if (fabs(a[k].fx) > fabs(pxa)) pxa = a[k].fx;
    if (fabs(b[j].fx) > fabs(pxb)) pxb = b[j].fx;
    m++;
  }
  if (m > 0) d.fz_rms = sqrt(sz / (double)m), d.fx_rms = sqrt(sx / (double)m);
  d.fz_peak = fabs(pza - pzb), d.fx_peak = fabs(pxa - pxb);
  return d;
}

/* The command's own options, one row each, as machine.c's key table drives
 * its parser: a number in a range (lo_open excludes lo) into a field of the
 * run's configuration, or a choice of two words into an int (1 for the
 * first word). */
typedef struct {
  const char *name, *unit;
  size_t field; /* offsetof(rig_dyn_config, ...), or of dyn_options for the choices */
  double lo, hi;
  int lo_open;
  const char *word1, *word0; /* a choice: the word that gives 1, the one that gives 0 */
  const char *choices;       /* the two, as the message lists them */
} dyn_option;

/* What the options fill beside the run's configuration. */
typedef struct {
  rig_dyn_config cfg;
  int start_touch, check, spin_free;
} dyn_options;

#define CFG(f) offsetof(dyn_options, cfg.f)
static const dyn_option dyn_options_table[] = {
    {"--speed", "m/s", CFG(speed), 0, 20, 1, NULL, NULL, NULL},
    {"--load", "N", CFG(load), 0, 1e6, 1, NULL, NULL, NULL},
    {"--mass", "kg", CFG(mass), 0, 1e5, 1, NULL, NULL, NULL},
    {"--inertia", "kg m2", CFG(inertia), 0, 1e4, 1, NULL, NULL, NULL},
    {"--k-susp", "N/m", CFG(k_susp), 0, 1e9, 0, NULL, NULL, NULL},
    {"--c-susp", "N s/m", CFG(c_susp), 0, 1e8, 0, NULL, NULL, NULL},
    {"--from", "m", CFG(x_from), -1000, 1000, 0, NULL, NULL, NULL},
    {"--to", "m", CFG(x_to), -1000, 1000, 0, NULL, NULL, NULL},
    {"--sync-dt", "s", CFG(sync_dt), 1e-5, 0.01, 0, NULL, NULL, NULL},
    {"--out-dt", "s", CFG(out_dt), 1e-5, 1, 0, NULL, NULL, NULL},
    {"--rtol", "", CFG(rtol), 1e-10, 1e-3, 0, NULL, NULL, NULL},
    {"--spin", NULL, offsetof(dyn_options, spin_free), 0, 0, 0, "free", "fixed", "free or fixed"},
    {"--start", NULL, offsetof(dyn_options, start_touch), 0, 0, 0, "touch", "static", "static or touch"},
};
#undef CFG
#define NDYN (sizeof dyn_options_table / sizeof dyn_options_table[0])

static double *dyn_number(dyn_options *d, const dyn_option *o) {
  return (double *)(void *)((char *)d + o->field);
}

/* The command line into c and d: 0, or an exit code (after the message),
 * RIG_EXIT_OK with -1 in *help for --help. */
static int dyn_parse(int argc, char **argv, rig_common *c, dyn_options *d, int *help) {
  rig_dyn_config *cfg = &d->cfg;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int r = rig_common_option(c, argc, argv, &i, 1);
    if (r < 0) return -r;
    if (r) continue;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) return fputs(usage, stdout), *help = 1, RIG_EXIT_OK;
    if (strcmp(a, "--check-coupling") == 0) { d->check = 1; continue; }
    size_t k = 0;
    while (k < NDYN && strcmp(a, dyn_options_table[k].name)) k++;
    if (k == NDYN)
      return rig_error(RIG_EXIT_USAGE, "dynamic: unknown option '%.40s' (see skog-rig dynamic --help)",
                       a);
    const dyn_option *o = &dyn_options_table[k];
    if (!(v = rig_option_value(argc, argv, &i))) return RIG_EXIT_USAGE;
    if (o->word1) {
      if (strcmp(v, o->word1) && strcmp(v, o->word0))
        return rig_error(RIG_EXIT_USAGE, "%s: '%.40s' is not %s", a, v, o->choices);
      *(int *)(void *)((char *)d + o->field) = strcmp(v, o->word1) == 0;
      continue;
    }
    if (rig_parse_double(a, v, dyn_number(d, o))) return RIG_EXIT_USAGE;
  }
  cfg->spin_free = d->spin_free;
  int mass_given = cfg->mass != -1;
  if (!mass_given) cfg->mass = cfg->load / cfg->gravity; /* a dead-weight rig */
  for (size_t k = 0; k < NDYN; k++) {
    const dyn_option *o = &dyn_options_table[k];
    if (o->word1) continue;
    double x = *dyn_number(d, o);
    if (o->lo_open ? x > o->lo && x <= o->hi : x >= o->lo && x <= o->hi) continue;
    const char *sp = *o->unit ? " " : "";
    /* a mass derived from --load is --load's fault, not an option never given */
    if (o->field == offsetof(dyn_options, cfg.mass) && !mass_given)
      return rig_error(RIG_EXIT_USAGE,
                       "--load: %g N makes a dead-weight mass of %g kg, above %g kg: give --mass", cfg->load,
                       x, o->hi);
    return rig_error(RIG_EXIT_USAGE, "%s: %g%s%s is out of range: must be in %c%g, %g]%s%s", o->name, x,
                     sp, o->unit, o->lo_open ? '(' : '[', o->lo, o->hi, sp, o->unit);
  }
  if (!(cfg->x_to > cfg->x_from)) return rig_error(RIG_EXIT_USAGE, "--from, --to: need FROM < TO");
  if (!(cfg->out_dt >= cfg->sync_dt))
    return rig_error(RIG_EXIT_USAGE, "--out-dt: %g s is less than --sync-dt %g s", cfg->out_dt,
                     cfg->sync_dt);
  double steps = (cfg->x_to - cfg->x_from) / cfg->speed / cfg->sync_dt;
  if (steps > 2e7)
    return rig_error(RIG_EXIT_USAGE, "run too long: %.3g sync steps (at most 2e7)", steps);
  return 0;
}

int rig_cmd_dynamic(int argc, char **argv) {
  if (rig_has_soil(argc, argv)) return rig_cmd_dynamic_soil(argc, argv);
  rig_common c = {0};
  c.ground = (rig_ground){RIG_GROUND_CLEAT, RIG_GROUND_DEFAULT_HEIGHT, 0, 0.8};
  dyn_options d = {0};
  rig_dyn_config *cfgp = &d.cfg;
  cfgp->speed = 1.0, cfgp->load = 30000, cfgp->mass = -1, cfgp->inertia = 60, cfgp->k_susp = 0;
  cfgp->c_susp = 20000, cfgp->gravity = 9.81, cfgp->x_from = -1.5, cfgp->x_to = 1.5;
  cfgp->sync_dt = 1e-3, cfgp->out_dt = 5e-3, cfgp->rtol = 1e-6;
  d.spin_free = 1;
  int help = 0;
  int prc = dyn_parse(argc, argv, &c, &d, &help);
  if (prc || help) {
    rig_common_free(&c);
    return prc;
  }
  rig_dyn_config cfg = d.cfg;
  int start_touch = d.start_touch, check = d.check;
  int rc = rig_common_finish(&c, "skog-rig-dynamic.csv");
  if (rc) return rc;

  skog_error err = {0, ""};
  skog_terrain *ground = NULL, *flat = NULL;
  rig_press press = {0};
  rig_dyn_sample *s = NULL, *s2 = NULL;
  size_t n = 0, n2 = 0;
  rig_dyn_stats st, st2;
  rig_outputs out;
  int have_out = 0;
  rc = RIG_EXIT_FAIL;
  rig_ground fg = c.ground;
  fg.kind = RIG_GROUND_FLAT;
  /* The static state on flat ground, by the static rig's own solver: the
   * start, and the height about which the suspension spring acts. */
  double delta_static = 0;
  rig_equilibrium_info info;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  if (rig_ground_build(&c.ground, &ground, &err) != SKOG_OK || rig_ground_build(&fg, &flat, &err) != SKOG_OK ||
      rig_press_init(&press, c.tyre, flat, 0, 0, &err) != SKOG_OK ||
      rig_equilibrium(&press, cfg.load, &delta_static, &info, &err) != SKOG_OK ||
      rig_press_at(&press, delta_static, &o, &err) != SKOG_OK) {
    rig_error(RIG_EXIT_FAIL, "%s", err.message);
    goto done;
  }
  double z_touch = press.z_touch;
  cfg.z_ref = z_touch - delta_static;
  cfg.z_start = start_touch ? z_touch : cfg.z_ref;
  cfg.vz_start = 0;
  cfg.omega_start = cfg.speed / (o.rolling_radius > 0 ? o.rolling_radius : press.r0);
  cfg.progress = !c.quiet && isatty(2);
  if (rig_dynamic_run(c.tyre, ground, &cfg, &s, &n, &st, &err) != SKOG_OK) {
    rig_error(RIG_EXIT_FAIL, "%s", err.message);
    goto done;
  }
  run_diff diff = {0, 0, 0, 0, 0};
  if (check) {
    rig_dyn_config half = cfg;
    half.sync_dt = 0.5 * cfg.sync_dt;
    if (rig_dynamic_run(c.tyre, ground, &half, &s2, &n2, &st2, &err) != SKOG_OK) {
      rig_error(RIG_EXIT_FAIL, "--check-coupling: %s", err.message);
      goto done;
    }
    diff = compare_runs(s, n, s2, n2);
  }

  if (rig_outputs_open(&out, &c)) goto done;
  have_out = 1;
  FILE *f = out.f;
  rig_write_provenance(f, "dynamic", &c, 1);
  fprintf(f, "#: test = dynamic\n#: ground = %s\n#: speed = %.10g m/s\n#: load = %.10g N\n"
             "#: mass = %.10g\n#: static_deflection = %.12g m\n#: sync_dt = %.10g s\n",
          rig_ground_name(c.ground.kind), cfg.speed, cfg.load, cfg.mass, delta_static, cfg.sync_dt);
  if (check)
    fprintf(f, "#: coupling_dz = %.6g m\n#: coupling_fz_rms = %.6g N\n#: coupling_fx_rms = %.6g N\n"
               "#: coupling_fz_peak = %.6g N\n#: coupling_fx_peak = %.6g N\n",
            diff.dz, diff.fz_rms, diff.fx_rms, diff.fz_peak, diff.fx_peak);
  fputs("t,x,z,vz,omega,deflection,fz,fx,my,fz_radial,slip,tyre_deflection,elements,area_elements\n"
        "s,m,m,m/s,rad/s,m,N,N,N*m,N,-,m,-,m2\n", f);
  double fz_max = -INFINITY, fz_min = INFINITY, fx_max = -INFINITY, fx_min = INFINITY;
  for (size_t k = 0; k < n; k++) {
    const rig_dyn_sample *r = &s[k];
    fprintf(f, "%.10g,%.10g,%.12g,%.8g,%.10g,%.12g,%.10g,%.10g,%.8g,%.10g,%.8g,%.10g,%d,%.8g\n", r->t,
            r->x, r->z, r->vz, r->omega, z_touch - r->z, r->fz, r->fx, r->my, r->fz_radial, r->slip,
            r->deflection, r->elements, r->area_elements);
    fz_max = fmax(fz_max, r->fz), fz_min = fmin(fz_min, r->fz);
    fx_max = fmax(fx_max, r->fx), fx_min = fmin(fx_min, r->fx);
  }
  FILE *g;
  if (rig_outputs_plot(&out, &c, 1000, 800, &g)) goto done;
  if (g) plot_dynamic(g, &c, s, n, cfg.speed);
  have_out = 0;
  if ((rc = rig_outputs_commit(&out)) != 0) goto done;
  if (!c.quiet && !out.to_stdout) {
    printf("skog-rig dynamic: %s at %g m/s, load %g N (static deflection %.3f mm on flat ground)\n",
           rig_ground_name(c.ground.kind), cfg.speed, cfg.load, 1000 * delta_static);
    printf("  Fz %.1f to %.1f N, Fx %.1f to %.1f N; final deflection %.3f mm\n", fz_min, fz_max,
           fx_min, fx_max, 1000 * (z_touch - s[n - 1].z));
    printf("  CVODE: %ld steps, %ld right-hand sides (+%ld for Jacobians), %ld error-test and %ld "
           "convergence failures; %ld tyre syncs at %g s\n",
           st.steps, st.rhs, st.jac_rhs, st.err_fails, st.conv_fails, st.syncs, cfg.sync_dt);
    if (check)
      printf("  coupling check, sync step %g s against %g s: hub height within %.3g mm; Fz RMS %.1f N, "
             "peak %.1f N (%.2f %%); Fx RMS %.1f N, peak %.1f N (%.2f %%)\n",
             cfg.sync_dt, 0.5 * cfg.sync_dt, 1000 * diff.dz, diff.fz_rms, diff.fz_peak,
             100 * diff.fz_peak / fmax(fabs(fz_max), 1e-9), diff.fx_rms, diff.fx_peak,
             100 * diff.fx_peak / fmax(fmax(fabs(fx_max), fabs(fx_min)), 1e-9));
    printf("  wrote %s\n", c.csv);
  }
  rc = RIG_EXIT_OK;
done:
  if (have_out) rig_outputs_abandon(&out);
  free(s);
  free(s2);
  rig_press_free(&press);
  skog_terrain_free(ground);
  skog_terrain_free(flat);
  rig_common_free(&c);
  return rc;
}
