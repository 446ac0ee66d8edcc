/* skog-rig static --soil and dynamic --soil: the tyre on soft ground
 * (model.md §16) in a soil bin (rig_soil.c): sinkage against load at
 * rest, beside a rigid wheel's; and the rolling wheel's drawbar pull and
 * sinkage against slip (docs/skog-rig.md, "Soft ground"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rig_cli.h"
#include "rig_commands.h"
#include "rig_soil.h"

static const char static_usage[] =
    "usage: skog-rig static --tyre FILE --soil FILE.soil [--loads LIST]\n"
    "                       [-o OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "Presses the tyre, not rolling, into fresh soil (a flat bin at 1 cm, the soil\n"
    "of the file over it) until it carries each load: the hub height, the soil's\n"
    "sinkage, the rut left, the tyre's deflection and the contact area, beside a\n"
    "rigid wheel of the same radius and width (the quadrature of Bekker's\n"
    "pressure over its arc, and Bekker's closed form for a towed wheel).\n"
    "\n"
    "  --tyre FILE        tyre property file (.tir, the ring: INTERRADIAL_MODEL = 1)\n"
    "  --soil FILE.soil   soil file (docs/formats/soil.md, soils/*.soil)\n"
    "  --loads LIST       N (default 5000:60000:5000); a,b,c or FROM:TO:STEP\n"
    "  -o OUT.csv         the CSV (default skog-rig-static.csv; - for standard output);\n"
    "                     the PNG beside it; --png OUT.png, --no-png\n"
    "  --quiet            no summary on standard output\n";

static const char dynamic_usage[] =
    "usage: skog-rig dynamic --tyre FILE --soil FILE.soil [--slips LIST] [--load N]\n"
    "                        [--speed M/S] [--length M] [--sync-dt S]\n"
    "                        [-o OUT.csv] [--png OUT.png | --no-png] [--quiet]\n"
    "\n"
    "A soil bin: at each slip the wheel rolls over fresh soil carrying the load on a\n"
    "hub free to move vertically, its spin held at speed / (rolling radius (1 -\n"
    "slip)); fixed steps (the soil keeps every step's sinkage). Reports the drawbar\n"
    "pull, the sinkage, the rut and the compaction resistance against slip, as means\n"
    "over the second half of each run.\n"
    "\n"
    "  --tyre FILE        tyre property file (.tir, the ring: INTERRADIAL_MODEL = 1)\n"
    "  --soil FILE.soil   soil file (docs/formats/soil.md, soils/*.soil)\n"
    "  --slips LIST       slip ratios in [0, 0.95] (default 0,0.05,0.1,0.2,0.3,0.5,0.7,0.9)\n"
    "  --load N           wheel load (default 30000)\n"
    "  --speed M/S        carriage speed (default 0.5)\n"
    "  --length M         each run's length (default 3, at least 2)\n"
    "  --sync-dt S        the fixed step (default 0.001)\n"
    "  -o OUT.csv         the CSV (default skog-rig-dynamic.csv; - for standard output);\n"
    "                     the PNG beside it; --png OUT.png, --no-png\n"
    "  --quiet            no summary on standard output\n";

int rig_has_soil(int argc, char **argv) {
  for (int i = 1; i < argc; i++)
    if (strcmp(argv[i], "--soil") == 0) return 1;
  return 0;
}

/* The options of both: the common ones (no --ground: the bin is flat),
 * --soil, and the command's own numbers. 0 to go on, or an exit code
 * (RIG_EXIT_OK after --help). */
typedef struct {
  const char *name, *unit;
  double *slot, lo, hi;
} num_opt;

static int parse(int argc, char **argv, const char *cmd, const char *usage, rig_common *c,
                 const char **soil, const char **list_opt, const char **list, num_opt *nums,
                 size_t nnums) {
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int r = rig_common_option(c, argc, argv, &i, 0);
    if (r < 0) return -r;
    if (r) continue;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) return fputs(usage, stdout), -1;
    if (strcmp(a, "--soil") == 0 || strcmp(a, *list_opt) == 0) {
      if (!(v = rig_option_value(argc, argv, &i))) return RIG_EXIT_USAGE;
      *(strcmp(a, "--soil") == 0 ? soil : list) = v;
      continue;
    }
    size_t k = 0;
    while (k < nnums && strcmp(a, nums[k].name)) k++;
    if (k == nnums)
      return rig_error(RIG_EXIT_USAGE, "%s --soil: unknown option '%.40s' (see skog-rig %s --soil --help)",
                       cmd, a, cmd);
    if (!(v = rig_option_value(argc, argv, &i)) || rig_parse_double(a, v, nums[k].slot))
      return RIG_EXIT_USAGE;
    if (!(*nums[k].slot >= nums[k].lo && *nums[k].slot <= nums[k].hi))
      return rig_error(RIG_EXIT_USAGE, "%s: %g %s is out of range: must be in [%g, %g] %s", a,
                       *nums[k].slot, nums[k].unit, nums[k].lo, nums[k].hi, nums[k].unit);
  }
  if (!*soil) return rig_error(RIG_EXIT_USAGE, "--soil FILE.soil is required");
  return 0;
}

static void write_head(FILE *f, const char *cmd, const rig_common *c, const char *soil) {
  rig_write_provenance(f, cmd, c, 0);
  fputs("#: test = soil\n#: soil = ", f);
  for (const char *p = soil; *p && p - soil < 100; p++)
    fputc((unsigned char)*p < 0x20 || *p == 0x7f ? '?' : *p, f); /* a path is one line */
  fputc('\n', f);
}

/* A list option's values, each in [lo, hi] (lo excluded when lo_open). */
static int checked_list(const char *opt, const char *s, double lo, double hi, int lo_open,
                        const char *unit, double **vals, size_t *n) {
  int rc = rig_parse_list(opt, s, vals, n);
  if (rc) return rc;
  for (size_t k = 0; k < *n; k++) {
    double x = (*vals)[k];
    if (lo_open ? x > lo && x <= hi : x >= lo && x <= hi) continue;
    free(*vals);
    *vals = NULL, *n = 0;
    return rig_error(RIG_EXIT_USAGE, "%s: %g%s is out of range: must be in %c%g, %g]%s", opt, x, unit,
                     lo_open ? '(' : '[', lo, hi, unit);
  }
  return 0;
}

/* The bin of a run, the tyre made from the command's parameters, and the
 * tyre's radius and contact width (2 CONTACT_HALF_WIDTH). */
typedef struct {
  rig_soil bin;
  skog_tyre *tyre;
  double r0, width;
} soil_rig;

static int soil_rig_open(soil_rig *r, const rig_common *c, const char *soil, double length) {
  skog_error err = {0, ""};
  double half = 0;
  memset(r, 0, sizeof *r);
  skog_tyre_params_get(c->tyre, "UNLOADED_RADIUS", &r->r0);
  skog_tyre_params_get(c->tyre, "CONTACT_HALF_WIDTH", &half);
  r->width = 2 * half;
  if (rig_soil_open(&r->bin, soil, length, &err) != SKOG_OK ||
      skog_tyre_create(c->tyre, &r->tyre, &err) != SKOG_OK)
    return rig_error(RIG_EXIT_FAIL, "%s", err.message);
  return 0;
}

static void soil_rig_close(soil_rig *r) {
  skog_tyre_free(r->tyre);
  rig_soil_close(&r->bin);
  r->tyre = NULL;
}

/* A command's list option: its name, its values without it, their range
 * (checked_list's). */
typedef struct {
  const char *opt, *def;
  double lo, hi;
  int lo_open;
  const char *unit;
} list_option;

/* What both commands hold from the command line to their outputs. */
typedef struct {
  rig_common c;
  const char *soil, *list; /* --soil; the list option's value, NULL: its default */
  double *vals;
  size_t n;
  void *rows; /* n of the command's, zeroed */
  soil_rig sr;
  rig_outputs out;
  int have_out; /* out is open and not yet committed */
} soil_run;

/* After parse: the list's values, the tyre (default_csv without -o), n
 * rows of row_size bytes, the bin of the given length and the tyre. 0, or
 * an exit code after the message. */
static int soil_run_start(soil_run *s, const list_option *l, const char *default_csv,
                          size_t row_size, double length) {
  int rc = checked_list(l->opt, s->list ? s->list : l->def, l->lo, l->hi, l->lo_open, l->unit,
                        &s->vals, &s->n);
  if (rc) return rc;
  if ((rc = rig_common_finish(&s->c, default_csv)) != 0) return rc;
  if (!(s->rows = calloc(s->n, row_size))) return rig_error(RIG_EXIT_FAIL, "out of memory");
  return soil_rig_open(&s->sr, &s->c, s->soil, length) ? RIG_EXIT_FAIL : 0;
}

/* The outputs, and the CSV's first lines. 0, or an exit code. */
static int soil_run_open(soil_run *s, const char *cmd) {
  int rc = rig_outputs_open(&s->out, &s->c);
  if (rc) return rc;
  s->have_out = 1;
  write_head(s->out.f, cmd, &s->c, s->soil);
  return 0;
}

static void soil_run_free(soil_run *s) {
  if (s->have_out) rig_outputs_abandon(&s->out);
  s->have_out = 0;
  soil_rig_close(&s->sr);
  free(s->rows);
  free(s->vals);
  rig_common_free(&s->c);
}

typedef struct {
  double load, z, fz, sinkage, rut, deflection, area_se, area_el, rigid, bekker;
  int elements, on_soil;
} soil_row;

static void plot_static(FILE *g, const rig_common *c, const char *soil, const soil_row *r, size_t n) {
  fputs("$rows << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.10g %.10g %.10g %.10g %.10g %.10g\n", r[k].load / 1000, r[k].sinkage * 1000,
            r[k].rut * 1000, r[k].deflection * 1000, r[k].rigid * 1000, r[k].bekker * 1000);
  fputs("EOD\n", g);
  char title[400];
  snprintf(title, sizeof title, "skog-rig static --soil: %s on %s", rig_basename(c->tyre_path),
           rig_basename(soil));
  fputs("set title ", g);
  tool_gnuplot_quoted(g, title);
  fputs("\nset xlabel 'load [kN]'\nset ylabel 'sinkage, deflection [mm]'\nset grid\nset key top left\n"
        "plot $rows using 1:2 with linespoints pt 7 lw 2 lc rgb '#8b4513' title 'sinkage (tyre)', "
        "$rows using 1:3 with linespoints pt 5 lw 2 lc rgb '#d2a060' title 'rut left (tyre)', "
        "$rows using 1:4 with linespoints pt 9 lw 2 lc rgb '#6020a0' title 'tyre deflection', "
        "$rows using 1:5 with lines dt 2 lw 2 lc rgb 'black' title 'rigid wheel at rest (quadrature)', "
        "$rows using 1:6 with lines dt 3 lw 2 lc rgb 'gray40' title 'rigid wheel towed (Bekker z0)'\n",
        g);
}

int rig_cmd_static_soil(int argc, char **argv) {
  static const list_option loads = {"--loads", "5000:60000:5000", 0, 1e6, 1, " N"};
  soil_run s = {0};
  const char *list_opt = "--loads";
  int rc = parse(argc, argv, "static", static_usage, &s.c, &s.soil, &list_opt, &s.list, NULL, 0);
  if (rc || (rc = soil_run_start(&s, &loads, "skog-rig-static.csv", sizeof(soil_row), 1)) != 0)
    goto done;
  rc = RIG_EXIT_FAIL;
  skog_error err = {0, ""};
  soil_row *rows = s.rows;
  for (size_t k = 0; k < s.n; k++) {
    soil_row *r = &rows[k];
    skog_tyre_output o;
    skog_soil_tyre_info info;
    r->load = s.vals[k];
    if (rig_soil_press_to(&s.sr.bin, s.sr.tyre, s.sr.r0, r->load, &r->z, &o, &info, &err) != SKOG_OK) {
      rig_error(RIG_EXIT_FAIL, "load %g N: %s", r->load, err.message);
      goto done;
    }
    r->fz = o.force[2], r->sinkage = info.sinkage, r->deflection = o.deflection;
    r->elements = o.elements_in_contact, r->on_soil = info.elements_on_soil;
    r->area_se = o.area_superellipse, r->area_el = o.area_elements;
    skog_soil_sinkage(s.sr.bin.soil, 0, RIG_SOIL_WHEEL_Y, &r->rut, NULL);
    r->rigid = rig_soil_rigid_sinkage(&s.sr.bin, s.sr.r0, s.sr.width, r->load);
    r->bekker = rig_soil_bekker_z0(&s.sr.bin, s.sr.r0, s.sr.width, r->load);
  }

  if (soil_run_open(&s, "static")) goto done;
  FILE *f = s.out.f;
  fputs("load,hub_height,fz,sinkage,rut,tyre_deflection,elements,elements_on_soil,"
        "area_superellipse,area_elements,rigid_sinkage,bekker_z0\n"
        "N,m,N,m,m,m,-,-,m2,m2,m,m\n", f);
  for (size_t k = 0; k < s.n; k++) {
    const soil_row *r = &rows[k];
    fprintf(f, "%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%d,%d,%.8g,%.8g,%.8g,%.8g\n", r->load, r->z, r->fz,
            r->sinkage, r->rut, r->deflection, r->elements, r->on_soil, r->area_se, r->area_el,
            r->rigid, r->bekker);
  }
  FILE *g;
  if (rig_outputs_plot(&s.out, &s.c, 900, 600, &g)) goto done;
  if (g) plot_static(g, &s.c, s.soil, rows, s.n);
  s.have_out = 0;
  if ((rc = rig_outputs_commit(&s.out)) != 0) goto done;
  if (!s.c.quiet && !s.out.to_stdout)
    printf("skog-rig static --soil: %zu loads on %s: sinkage %.1f to %.1f mm (a rigid wheel at rest "
           "%.1f to %.1f mm), tyre deflection %.1f to %.1f mm; wrote %s\n",
           s.n, rig_basename(s.soil), 1000 * rows[0].sinkage, 1000 * rows[s.n - 1].sinkage,
           1000 * rows[0].rigid, 1000 * rows[s.n - 1].rigid, 1000 * rows[0].deflection,
           1000 * rows[s.n - 1].deflection, s.c.csv);
  rc = RIG_EXIT_OK;
done:
  soil_run_free(&s);
  return rc < 0 ? RIG_EXIT_OK : rc;
}

static void plot_dynamic(FILE *g, const rig_common *c, const char *soil, const rig_soil_roll *r,
                         size_t n, double load, double limit) {
  fputs("$rows << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.10g %.10g %.10g %.10g\n", r[k].slip, r[k].fx / load, r[k].sinkage * 1000,
            r[k].rut * 1000);
  fputs("EOD\n", g);
  char title[400];
  snprintf(title, sizeof title, "skog-rig dynamic --soil: %s on %s, %.0f kN", rig_basename(c->tyre_path),
           rig_basename(soil), load / 1000);
  fputs("set title ", g);
  tool_gnuplot_quoted(g, title);
  fprintf(g, "\nset xlabel 'slip'\nset ylabel 'drawbar pull / load'\nset y2label 'sinkage, rut [mm]'\n"
             "set ytics nomirror\nset y2tics\nset grid\nset key bottom right\n"
             "plot $rows using 1:2 with linespoints pt 7 lw 2 lc rgb '#6020a0' title 'drawbar pull / load', "
             "%.10g with lines dt 2 lc rgb 'black' title '(c A + W tan phi) / W', "
             "$rows using 1:3 axes x1y2 with linespoints pt 5 lw 2 lc rgb '#8b4513' title 'sinkage', "
             "$rows using 1:4 axes x1y2 with linespoints pt 9 lw 2 lc rgb '#d2a060' title 'rut'\n",
          limit / load);
}

int rig_cmd_dynamic_soil(int argc, char **argv) {
  static const list_option slips = {"--slips", "0,0.05,0.1,0.2,0.3,0.5,0.7,0.9", 0, 0.95, 0, ""};
  soil_run s = {0};
  const char *list_opt = "--slips";
  double load = 30000, speed = 0.5, length = 3, dt = 1e-3;
  num_opt nums[] = {{"--load", "N", &load, 1, 1e6},     {"--speed", "m/s", &speed, 0.01, 5},
                    {"--length", "m", &length, 2, 100}, {"--sync-dt", "s", &dt, 1e-5, 0.01}};
  int rc = parse(argc, argv, "dynamic", dynamic_usage, &s.c, &s.soil, &list_opt, &s.list, nums,
                 sizeof nums / sizeof nums[0]);
  if (rc) goto done;
  if (length / (speed * dt) > 1e7) {
    rc = rig_error(RIG_EXIT_USAGE, "run too long: %.3g steps at each slip (at most 1e7)",
                   length / (speed * dt));
    goto done;
  }
  if ((rc = soil_run_start(&s, &slips, "skog-rig-dynamic.csv", sizeof(rig_soil_roll), length)) != 0)
    goto done;
  rc = RIG_EXIT_FAIL;
  skog_error err = {0, ""};
  rig_soil_roll *rows = s.rows;
  for (size_t k = 0; k < s.n; k++)
    if (rig_soil_roll_run(&s.sr.bin, s.sr.tyre, s.sr.r0, load, speed, s.vals[k], length, dt, &rows[k], &err) !=
        SKOG_OK) {
      rig_error(RIG_EXIT_FAIL, "slip %g: %s", s.vals[k], err.message);
      goto done;
    }
  /* Mohr-Coulomb's limit of the thrust: c A + W tan(phi), A the contact
   * area of the tyre at zero slip (the elements') */
  skog_tyre_output o;
  skog_soil_tyre_info info;
  double z;
  if (rig_soil_press_to(&s.sr.bin, s.sr.tyre, s.sr.r0, load, &z, &o, &info, &err) != SKOG_OK) {
    rig_error(RIG_EXIT_FAIL, "%s", err.message);
    goto done;
  }
  const double limit = s.sr.bin.cohesion * o.area_elements + load * s.sr.bin.tan_phi;

  if (soil_run_open(&s, "dynamic")) goto done;
  FILE *f = s.out.f;
  fprintf(f, "#: load = %.10g N\n#: speed = %.10g m/s\n#: length = %.10g m\n#: sync_dt = %.10g s\n"
             "#: thrust_limit = %.10g N\n",
          load, speed, length, dt, limit);
  fputs("slip,slip_tyre,drawbar_pull,fz,my,sinkage,rut,compaction_resistance,hub_height,"
        "tyre_deflection\n-,-,N,N,N*m,m,m,N,m,m\n", f);
  for (size_t k = 0; k < s.n; k++) {
    const rig_soil_roll *r = &rows[k];
    fprintf(f, "%.10g,%.8g,%.10g,%.10g,%.10g,%.8g,%.8g,%.10g,%.10g,%.8g\n", r->slip, r->slip_tyre,
            r->fx, r->fz, r->my, r->sinkage, r->rut, r->compaction_resistance, r->hub_z, r->deflection);
  }
  FILE *g;
  if (rig_outputs_plot(&s.out, &s.c, 900, 600, &g)) goto done;
  if (g) plot_dynamic(g, &s.c, s.soil, rows, s.n, load, limit);
  s.have_out = 0;
  if ((rc = rig_outputs_commit(&s.out)) != 0) goto done;
  if (!s.c.quiet && !s.out.to_stdout)
    printf("skog-rig dynamic --soil: %zu slips on %s at %g N: drawbar pull %.0f N at slip %g to %.0f N "
           "at %g (thrust limit c A + W tan(phi) %.0f N), sinkage %.1f to %.1f mm; wrote %s\n",
           s.n, rig_basename(s.soil), load, rows[0].fx, rows[0].slip, rows[s.n - 1].fx, rows[s.n - 1].slip,
           limit, 1000 * rows[0].sinkage, 1000 * rows[s.n - 1].sinkage, s.c.csv);
  rc = RIG_EXIT_OK;
done:
  soil_run_free(&s);
  return rc < 0 ? RIG_EXIT_OK : rc;
}
