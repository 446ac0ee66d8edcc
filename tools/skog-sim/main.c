/* skog-sim: runs a machine over a track grid with the Skog tyre (through
 * the ODE plug-in) or ODE's own contact, and writes the CSV of the run, a
 * summary and the bogie angle plots. Manual: docs/skog-sim.md. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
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

/* --- the command line ------------------------------------------------------ */

/* What the options fill. */
typedef struct {
  sim_config cfg;
  run_options ro;
  const char *rut, *lcm;
  int quiet;
} cli;

/* The options that need more than a path or a number in a range. */
static void opt_speed(cli *c, const char *a, const char *v) {
  c->cfg.speed = number(a, v);
  if (!(c->cfg.speed == 0 || (c->cfg.speed >= 0.2 && c->cfg.speed <= 1.5)))
    die(2, "--speed: %s m/s: must be 0 (parked) or 0.2 to 1.5", v);
}
static void opt_contact(cli *c, const char *a, const char *v) {
  (void)a;
  if (strcmp(v, "skog") == 0) c->cfg.contact = SIM_CONTACT_SKOG;
  else if (strcmp(v, "ode") == 0) c->cfg.contact = SIM_CONTACT_ODE;
  else if (strcmp(v, "none") == 0) c->cfg.contact = SIM_CONTACT_NONE;
  else die(2, "--contact: '%s': must be skog, ode or none", v);
}
static void opt_threads(cli *c, const char *a, const char *v) {
  double n = number(a, v);
  if (!(n >= 1 && n <= 64 && n == (int)n)) die(2, "--threads: %s: must be a whole number in [1, 64]", v);
  c->cfg.threads = (int)n;
}
static void opt_solver(cli *c, const char *a, const char *v) {
  (void)a;
  if (strcmp(v, "step") == 0) c->cfg.solver = SIM_SOLVER_STEP;
  else if (strcmp(v, "quick") == 0) c->cfg.solver = SIM_SOLVER_QUICK;
  else die(2, "--solver: '%s': must be step or quick", v);
}
static void opt_heading(cli *c, const char *a, const char *v) {
  double h = number(a, v);
  if (fabs(h) > 360) die(2, "--heading: %s deg: must be in [-360, 360]", v);
  c->cfg.heading = h * TOOL_PI / 180;
  c->cfg.has_heading = 1;
}
static void opt_start(cli *c, const char *a, const char *v) {
  char buf[128];
  snprintf(buf, sizeof buf, "%s", v);
  char *comma = strchr(buf, ',');
  if (!comma) die(2, "--start: '%s': expected X,Y", v);
  *comma = '\0';
  c->cfg.start[0] = number(a, buf);
  c->cfg.start[1] = number(a, comma + 1);
  c->cfg.has_start = 1;
}
static void opt_tyre_set(cli *c, const char *a, const char *v) {
  sim_config *cfg = &c->cfg;
  const char *eq = strchr(v, '=');
  if (!eq || eq == v || (size_t)(eq - v) >= sizeof cfg->tyre_key[0])
    die(2, "--tyre-set: '%s': expected KEY=VALUE", v);
  if (cfg->ntyre_set == SIM_MAX_TYRE_SET) die(2, "--tyre-set: more than %d", SIM_MAX_TYRE_SET);
  int k = cfg->ntyre_set++;
  memcpy(cfg->tyre_key[k], v, (size_t)(eq - v));
  cfg->tyre_key[k][eq - v] = '\0';
  cfg->tyre_value[k] = number(a, eq + 1);
  /* An unknown key or a value outside the key's range is a usage error:
   * tried on the default tyre here, before any file is read (a value that
   * clashes only with a tyre file's others fails with that file, later). */
  skog_tyre_params *probe = NULL;
  skog_error err;
  if (skog_tyre_params_default(&probe, &err)) die(1, "%s", err.message);
  int rc = skog_tyre_params_set(probe, cfg->tyre_key[k], cfg->tyre_value[k], &err);
  skog_tyre_params_free(probe);
  if (rc) die(2, "--tyre-set: %s", err.message);
}

/* Each option's row says what it takes and where it goes, as the machine
 * file's key table (machine.c) does for its keys. */
enum {
  O_FLAG,   /* no value: the int at offset becomes 1 */
  O_PATH,   /* a path or URL: the const char * at offset */
  O_NUMBER, /* a number in [lo, hi] ((lo, hi] when lo_open): the double at offset */
  O_CUSTOM  /* its own function */
};
typedef struct {
  const char *name;
  int kind;
  size_t offset;
  double lo, hi;
  int lo_open;
  const char *unit, *must; /* for the message: "--dt: 1 s: must be in [1e-5, 0.01]" */
  void (*custom)(cli *c, const char *opt, const char *value);
} option;

#define AT(field) offsetof(cli, field)
static const option options[] = {
    {"--quiet", O_FLAG, AT(quiet), 0, 0, 0, NULL, NULL, NULL},
    {"--follow-line", O_FLAG, AT(cfg.follow_line), 0, 0, 0, NULL, NULL, NULL},
    {"--machine", O_PATH, AT(cfg.machine_path), 0, 0, 0, NULL, NULL, NULL},
    {"--track", O_PATH, AT(cfg.track_path), 0, 0, 0, NULL, NULL, NULL},
    {"--speed", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_speed},
    {"--time", O_NUMBER, AT(ro.time_limit), 0, 1e5, 1, "s", "in (0, 1e5]", NULL},
    {"--distance", O_NUMBER, AT(ro.distance_limit), 0, 1e5, 1, "m", "in (0, 1e5]", NULL},
    {"--payload", O_NUMBER, AT(cfg.payload), 0, INFINITY, 0, "kg", "0 or more", NULL},
    {"--contact", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_contact},
    {"--dt", O_NUMBER, AT(cfg.dt), 1e-5, 0.01, 0, "s", "in [1e-5, 0.01]", NULL},
    {"--csv", O_PATH, AT(ro.csv_path), 0, 0, 0, NULL, NULL, NULL},
    {"--csv-interval", O_NUMBER, AT(ro.csv_interval), 0, 100, 1, "s", "in (0, 100]", NULL},
    {"--lcm", O_PATH, AT(lcm), 0, 0, 0, NULL, NULL, NULL},
    {"--steer", O_PATH, AT(cfg.steer_path), 0, 0, 0, NULL, NULL, NULL},
    {"--plot", O_PATH, AT(ro.plot_prefix), 0, 0, 0, NULL, NULL, NULL},
    {"--summary", O_PATH, AT(ro.summary_path), 0, 0, 0, NULL, NULL, NULL},
    {"--plugin", O_PATH, AT(cfg.plugin_path), 0, 0, 0, NULL, NULL, NULL},
    {"--threads", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_threads},
    {"--solver", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_solver},
    {"--settle", O_NUMBER, AT(cfg.settle), 0, 100, 0, "s", "in [0, 100]", NULL},
    {"--drop", O_NUMBER, AT(cfg.drop), 0, 10, 0, "m", "in [0, 10]", NULL},
    {"--heading", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_heading},
    {"--start", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_start},
    {"--drawbar", O_NUMBER, AT(cfg.drawbar), 0, 1e7, 0, "N", "in [0, 1e7]", NULL},
    {"--tyre-set", O_CUSTOM, 0, 0, 0, 0, NULL, NULL, opt_tyre_set},
    {"--mu", O_NUMBER, AT(cfg.ode_mu), 0, 10, 1, "", "in (0, 10]", NULL},
    {"--soil", O_PATH, AT(cfg.soil_path), 0, 0, 0, NULL, NULL, NULL},
    {"--rut", O_PATH, AT(rut), 0, 0, 0, NULL, NULL, NULL},
};
#undef AT

static void parse_command_line(cli *c, int argc, char **argv) {
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(usage, stdout);
      exit(0);
    }
    const option *o = NULL;
    for (size_t k = 0; k < sizeof options / sizeof options[0] && !o; k++)
      if (strcmp(a, options[k].name) == 0) o = &options[k];
    if (o && o->kind == O_FLAG) {
      *(int *)(void *)((char *)c + o->offset) = 1;
      continue;
    }
    if (strncmp(a, "--", 2) != 0) die(2, "'%s': unexpected argument (see --help)", a);
    if (i + 1 >= argc) die(2, "%s: needs a value (see --help)", a);
    const char *v = argv[++i];
    if (!o) die(2, "%s: unknown option (see --help)", a);
    void *at = (char *)c + o->offset;
    if (o->kind == O_PATH) {
      *(const char **)at = v;
    } else if (o->kind == O_NUMBER) {
      double x = number(a, v);
      if (!((o->lo_open ? x > o->lo : x >= o->lo) && x <= o->hi))
        die(2, "%s: %s%s%s: must be %s", a, v, o->unit[0] ? " " : "", o->unit, o->must);
      *(double *)at = x;
    } else {
      o->custom(c, a, v);
    }
  }
}

int main(int argc, char **argv) {
  cli c = {0};
  sim_config_default(&c.cfg);
  c.ro.csv_interval = 0.01;
  parse_command_line(&c, argc, argv);
  sim_config cfg = c.cfg;
  run_options ro = c.ro;
  const char *rut = c.rut, *lcm = c.lcm;
  int quiet = c.quiet;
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
