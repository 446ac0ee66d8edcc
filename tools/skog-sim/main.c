/* skog-sim: runs a machine over a track grid with the Skog tyre (through
 * the ODE plug-in) or ODE's own contact, and writes the CSV of the run, a
 * summary and the bogie angle plots. Manual: docs/skog-sim.md. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "outset.h"
#include "run.h"
#include "sim.h"
#include "tool_number.h"
#include "tool_util.h"


static const char usage[] =
    "usage: skog-sim --machine FILE --track GRID [--speed M/S] [--time S | --distance M]\n"
    "                [--payload KG] [--contact skog|ode|none] [--dt S] [--csv FILE]\n"
    "                [--lcm URL] [--steer FILE] [--plot PREFIX] [--summary FILE] [OPTIONS]\n"
    "\n"
    "Runs a machine (machines/*.machine) over a track grid and reports the tyre forces,\n"
    "ground pressures and bogie angles.\n"
    "\n"
    "  --machine FILE     the machine description (docs/formats/machine.md)\n"
    "  --track GRID       the track, a Skog grid file (geo2grid, skog-track)\n"
    "  --speed M/S        0 (parked, brakes on) or 0.2 to 1.5 (default 1.0)\n"
    "  --time S           stop after S seconds of simulated time\n"
    "  --distance M       stop after M metres; default: stop at the track's edge\n"
    "  --payload KG       load on the bunk (0 to the machine's rated payload; default 0)\n"
    "  --contact MODE     skog: the Skog tyre through the ODE plug-in (default);\n"
    "                     ode: ODE's cylinder-heightfield contact (the baseline);\n"
    "                     none: no ground forces (ODE's bare cost)\n"
    "  --dt S             time step (default 0.001)\n"
    "  --csv FILE         the run, one row every --csv-interval (default 0.01 s)\n"
    "  --lcm URL          LCM telemetry (docs/telemetry.md): a log file path, file://...,\n"
    "                     or udpm://... to stream live\n"
    "  --steer FILE       articulation angle against distance: 'distance_m angle_deg' lines\n"
    "  --follow-line      steer back to the start line (a driver); default: held straight\n"
    "  --plot PREFIX      PREFIX-front-bogies.png and PREFIX-rear-bogies.png (gnuplot)\n"
    "  --summary FILE     the summary (also printed unless --quiet)\n"
    "\n"
    "  --csv-interval S   seconds between CSV rows (default 0.01)\n"
    "  --plugin PATH      the ODE plug-in (default: ../lib/libskog_ode.so beside skog-sim,\n"
    "                     then $SKOG_ODE_PLUGIN, then the loader's search path)\n"
    "  --solver step|quick  dWorldStep (default) or dWorldQuickStep\n"
    "  --threads N        step the tyres on N threads (default 1; results are the same)\n"
    "  --settle S         braked at the start for S seconds before driving (default 0)\n"
    "  --drop M           start M metres above the ground and fall, instead of at rest\n"
    "  --heading DEG      the heading from the track's x axis (default: along its longer side)\n"
    "  --start X,Y        the machine origin's start on the track (default: the track's start)\n"
    "  --drawbar N        a pull of N newtons against the travel, on the rear frame\n"
    "  --tyre-set KEY=V   override a tyre property on every wheel (repeatable)\n"
    "  --mu MU            friction of --contact ode (default: the grid's)\n"
    "  --soil FILE        soft ground: a soil file (soils/*.soil) over the track (docs/soil.md)\n"
    "  --rut OUT.grid     with --soil: the rutted surface as a grid file, OUT.png of the\n"
    "                     rut depth and OUT-profile.csv, the rut under each wheel's track\n"
    "  --quiet            do not print the summary\n"
    "  --help             this text\n";

static void die(int code, const char *fmt, ...) {
  va_list ap;
  fputs("skog-sim: ", stderr);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
  exit(code); /* atexit removes unfinished outputs */
}

/* ODE reports its failed asserts here instead of aborting. */
static void ode_fatal(int num, const char *msg, va_list ap) {
  fprintf(stderr, "skog-sim: ODE error %d: ", num);
  vfprintf(stderr, msg, ap);
  fputc('\n', stderr);
  exit(1);
}

static void ode_message(int num, const char *msg, va_list ap) {
  static int count; /* ODE repeats some warnings every step: show a few */
  if (++count > 5) return;
  fprintf(stderr, "skog-sim: ODE message %d: ", num);
  vfprintf(stderr, msg, ap);
  fputc('\n', stderr);
}

static double number(const char *opt, const char *v) {
  double x;
  int rc = tool_option_number(v, &x);
  if (rc == -1) die(2, "%s: '%s' is not a number", opt, v);
  if (rc == -2) die(2, "%s: '%.40s' is not a finite number", opt, v);
  return x;
}

int main(int argc, char **argv) {
  sim_config cfg;
  sim_config_default(&cfg);
  run_options ro = {0};
  const char *rut = NULL;
  ro.csv_interval = 0.01;
  const char *lcm = NULL;
  int quiet = 0, have_speed = 0;
  (void)have_speed;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(usage, stdout);
      return 0;
    }
    if (strcmp(a, "--quiet") == 0) {
      quiet = 1;
      continue;
    }
    if (strcmp(a, "--follow-line") == 0) {
      cfg.follow_line = 1;
      continue;
    }
    if (strncmp(a, "--", 2) != 0) die(2, "'%s': unexpected argument (see --help)", a);
    if (i + 1 >= argc) die(2, "%s: needs a value (see --help)", a);
    const char *v = argv[++i];
    if (strcmp(a, "--machine") == 0) cfg.machine_path = v;
    else if (strcmp(a, "--track") == 0) cfg.track_path = v;
    else if (strcmp(a, "--speed") == 0) {
      cfg.speed = number(a, v);
      have_speed = 1;
      if (!(cfg.speed == 0 || (cfg.speed >= 0.2 && cfg.speed <= 1.5)))
        die(2, "--speed: %s m/s: must be 0 (parked) or 0.2 to 1.5", v);
    } else if (strcmp(a, "--time") == 0) {
      ro.time_limit = number(a, v);
      if (!(ro.time_limit > 0 && ro.time_limit <= 1e5)) die(2, "--time: %s s: must be in (0, 1e5]", v);
    } else if (strcmp(a, "--distance") == 0) {
      ro.distance_limit = number(a, v);
      if (!(ro.distance_limit > 0 && ro.distance_limit <= 1e5)) die(2, "--distance: %s m: must be in (0, 1e5]", v);
    } else if (strcmp(a, "--payload") == 0) {
      cfg.payload = number(a, v);
      if (cfg.payload < 0) die(2, "--payload: %s kg: must be 0 or more", v);
    } else if (strcmp(a, "--contact") == 0) {
      if (strcmp(v, "skog") == 0) cfg.contact = SIM_CONTACT_SKOG;
      else if (strcmp(v, "ode") == 0) cfg.contact = SIM_CONTACT_ODE;
      else if (strcmp(v, "none") == 0) cfg.contact = SIM_CONTACT_NONE;
      else die(2, "--contact: '%s': must be skog, ode or none", v);
    } else if (strcmp(a, "--dt") == 0) {
      cfg.dt = number(a, v);
      if (!(cfg.dt >= 1e-5 && cfg.dt <= 0.01)) die(2, "--dt: %s s: must be in [1e-5, 0.01]", v);
    } else if (strcmp(a, "--csv") == 0) ro.csv_path = v;
    else if (strcmp(a, "--csv-interval") == 0) {
      ro.csv_interval = number(a, v);
      if (!(ro.csv_interval > 0 && ro.csv_interval <= 100)) die(2, "--csv-interval: %s s: must be in (0, 100]", v);
    } else if (strcmp(a, "--lcm") == 0) lcm = v;
    else if (strcmp(a, "--steer") == 0) cfg.steer_path = v;
    else if (strcmp(a, "--plot") == 0) ro.plot_prefix = v;
    else if (strcmp(a, "--summary") == 0) ro.summary_path = v;
    else if (strcmp(a, "--plugin") == 0) cfg.plugin_path = v;
    else if (strcmp(a, "--threads") == 0) {
      double n = number(a, v);
      if (!(n >= 1 && n <= 64 && n == (int)n)) die(2, "--threads: %s: must be a whole number in [1, 64]", v);
      cfg.threads = (int)n;
    } else if (strcmp(a, "--solver") == 0) {
      if (strcmp(v, "step") == 0) cfg.solver = SIM_SOLVER_STEP;
      else if (strcmp(v, "quick") == 0) cfg.solver = SIM_SOLVER_QUICK;
      else die(2, "--solver: '%s': must be step or quick", v);
    } else if (strcmp(a, "--settle") == 0) {
      cfg.settle = number(a, v);
      if (!(cfg.settle >= 0 && cfg.settle <= 100)) die(2, "--settle: %s s: must be in [0, 100]", v);
    } else if (strcmp(a, "--drop") == 0) {
      cfg.drop = number(a, v);
      if (!(cfg.drop >= 0 && cfg.drop <= 10)) die(2, "--drop: %s m: must be in [0, 10]", v);
    } else if (strcmp(a, "--heading") == 0) {
      double h = number(a, v);
      if (fabs(h) > 360) die(2, "--heading: %s deg: must be in [-360, 360]", v);
      cfg.heading = h * TOOL_PI / 180;
      cfg.has_heading = 1;
    } else if (strcmp(a, "--start") == 0) {
      char buf[128];
      snprintf(buf, sizeof buf, "%s", v);
      char *comma = strchr(buf, ',');
      if (!comma) die(2, "--start: '%s': expected X,Y", v);
      *comma = '\0';
      cfg.start[0] = number(a, buf);
      cfg.start[1] = number(a, comma + 1);
      cfg.has_start = 1;
    } else if (strcmp(a, "--drawbar") == 0) {
      cfg.drawbar = number(a, v);
      if (!(cfg.drawbar >= 0 && cfg.drawbar <= 1e7)) die(2, "--drawbar: %s N: must be in [0, 1e7]", v);
    } else if (strcmp(a, "--tyre-set") == 0) {
      const char *eq = strchr(v, '=');
      if (!eq || eq == v || (size_t)(eq - v) >= sizeof cfg.tyre_key[0])
        die(2, "--tyre-set: '%s': expected KEY=VALUE", v);
      if (cfg.ntyre_set == SIM_MAX_TYRE_SET) die(2, "--tyre-set: more than %d", SIM_MAX_TYRE_SET);
      int k = cfg.ntyre_set++;
      memcpy(cfg.tyre_key[k], v, (size_t)(eq - v));
      cfg.tyre_key[k][eq - v] = '\0';
      cfg.tyre_value[k] = number(a, eq + 1);
    } else if (strcmp(a, "--mu") == 0) {
      cfg.ode_mu = number(a, v);
      if (!(cfg.ode_mu > 0 && cfg.ode_mu <= 10)) die(2, "--mu: %s: must be in (0, 10]", v);
    } else if (strcmp(a, "--soil") == 0) cfg.soil_path = v;
    else if (strcmp(a, "--rut") == 0) rut = v;
    else die(2, "%s: unknown option (see --help)", a);
  }
  if (!cfg.machine_path) die(2, "--machine FILE is required (see --help)");
  if (!cfg.track_path) die(2, "--track GRID is required (see --help)");
  if (rut && !cfg.soil_path) die(2, "--rut needs --soil");
  if (ro.time_limit > 0 && ro.distance_limit > 0) die(2, "--time and --distance exclude each other");
  if (cfg.follow_line && cfg.steer_path) die(2, "--follow-line and --steer exclude each other");
  ro.lcm_url = lcm;
  ro.progress = isatty(2) && !quiet;

  outset_cleanup_on_signals();
  /* no output may overwrite what the run reads */
  const char *inputs[] = {cfg.machine_path, cfg.track_path, cfg.steer_path, cfg.plugin_path,
                          cfg.soil_path};
  for (size_t k = 0; k < sizeof inputs / sizeof inputs[0]; k++)
    if (outset_input(inputs[k])) die(2, "%s", outset_error());
  dSetErrorHandler(ode_fatal);
  dSetDebugHandler(ode_fatal);
  dSetMessageHandler(ode_message);

  skog_error err = {0, ""};
  if (ro.plot_prefix && run_plot_check(&err)) die(1, "%s", err.message);
  sim *s = NULL;
  if (sim_create(&cfg, &s, &err)) die(1, "%s", err.message);
  run_result r;
  if (run_simulation(s, &ro, &r, &err)) {
    sim_destroy(s);
    die(1, "%s", err.message);
  }
  if (ro.summary_path) {
    outfile o;
    if (outfile_open(&o, ro.summary_path)) die(1, "%s", outset_error());
    run_write_summary(o.f, s, &cfg, &r);
    if (outfile_close(&o)) die(1, "%s: cannot write: %s", ro.summary_path, strerror(errno));
  }
  if (ro.plot_prefix && run_plot(s, &cfg, &r, ro.plot_prefix, &err)) die(1, "%s", err.message);
  if (rut) {
    /* the rutted surface, atomically into the temporary outset reserved,
     * and the picture of the rut depth beside it */
    char tmp[4200], png[4200];
    if (outset_reserve(rut, tmp, sizeof tmp)) die(1, "%s", outset_error());
    if (skog_soil_save(sim_soil(s), tmp, &err)) die(1, "--rut: %s", err.message);
    size_t n = strlen(rut);
    int ext = n > 5 && strcmp(rut + n - 5, ".grid") == 0;
    snprintf(png, sizeof png, "%.*s.png", (int)(ext ? n - 5 : n), rut);
    if (run_rut_png(s, &r, png, &err)) die(1, "%s", err.message);
    char csv[4200];
    snprintf(csv, sizeof csv, "%.*s-profile.csv", (int)(ext ? n - 5 : n), rut);
    outfile o;
    if (outfile_open(&o, csv)) die(1, "%s", outset_error());
    run_rut_profile(o.f, s, &r);
    if (outfile_close(&o)) die(1, "%s: cannot write: %s", csv, strerror(errno));
  }
  /* every output is complete: only now is any of them put in place */
  if (outset_publish()) die(1, "%s", outset_error());
  if (!quiet) run_write_summary(stdout, s, &cfg, &r);
  run_result_free(&r);
  sim_destroy(s);
  return 0;
}
