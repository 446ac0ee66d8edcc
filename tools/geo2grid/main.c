/* geo2grid: land-survey data to Skog terrain grids (docs/geo2grid.md).
 *
 *   geo2grid [OPTIONS] INPUT... -o OUTPUT.grid
 *   geo2grid info GRID
 *   geo2grid points [OPTIONS] INPUT...
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g.h"
#include "g2g_cli.h"
#include "g2g_names.h"
#include "g2g_pipeline.h"
#include "g2g_read.h"
#include "g2g_write.h"
#include "outset.h"
#include "tool_progress.h"
#include "skog/version.h"

static const double MAIN_PI = 3.14159265358979323846;

static const char usage[] =
    "usage: geo2grid [OPTIONS] INPUT... -o OUTPUT.grid\n"
    "       geo2grid info GRID\n"
    "       geo2grid points [OPTIONS] INPUT...\n"
    "\n"
    "Survey data to a Skog terrain grid of height, slopes and friction (docs/geo2grid.md).\n"
    "\n"
    "Inputs (format from the extension, or --format):\n"
    "  .job .are         Geodimeter job/area files (coordinates, or raw observations)\n"
    "  .xyz .txt .csv    x y z [mu] text\n"
    "  .rdf              ADAMS 3D road (METHOD '3D')\n"
    "  .obj              Wavefront OBJ triangle mesh\n"
    "  .crg              OpenCRG, text or binary (LRFI, LDFI, KRBI, KDBI; curved roads)\n"
    "  .grid             Skog grid file\n"
    "  .tif .tiff .img .hgt .vrt .dem\n"
    "                    a single-band elevation raster through GDAL (--format gdal\n"
    "                    for any other that GDAL reads); nodata is outside\n"
    "\n"
    "Outputs (at least one):\n"
    "  -o, --output FILE      Skog grid file\n"
    "  --adams FILE           the triangulated survey as an ADAMS 3D road file\n"
    "  --crg FILE             the grid as OpenCRG (text LDFI unless --crg-format)\n"
    "  --crg-format F         LDFI, LRFI (text), KDBI or KRBI (binary, big-endian)\n"
    "  --esri PREFIX          ESRI ASCII grids PREFIX_z.asc, _dzdx, _dzdy, _mu\n"
    "  --png FILE             a hillshade preview\n"
    "  --geotiff FILE         the heights as a GeoTIFF (GDAL): the input raster's CRS,\n"
    "                         nodes outside the survey as nodata -9999\n"
    "\n"
    "Grid:\n"
    "  --cell M               node spacing in metres (0.02)\n"
    "  --interp cubic|linear  Clough-Tocher C1 patches, bounded by each triangle's\n"
    "                         data (the default for surveys), or linear triangles (the\n"
    "                         default for meshes: OBJ, ADAMS, OpenCRG, grids)\n"
    "  --overshoot F          how far a cubic patch may leave its triangle's height\n"
    "                         range, as a fraction of it (0.75; 0: not at all)\n"
    "  --max-edge M|none      drop Delaunay triangles with an edge longer than M metres\n"
    "                         (default: 4 times the survey's spacing); their area is\n"
    "                         outside the survey\n"
    "  --smooth EPS[,PASSES]  the report's epsilon smoothing (Fig. 32), EPS in [0, 1)\n"
    "  --outside nearest|refuse\n"
    "                         nodes outside the survey: the nearest boundary point's\n"
    "                         height (default), or an error\n"
    "  --delaunay             triangulate mesh inputs anew instead of using their triangles\n"
    "Frame (default: x = easting 38, y = northing 37):\n"
    "  --axis E1,N1,E2,N2     track frame: x from the first point towards the second\n"
    "  --axis P1,P2           the same from two surveyed points' names\n"
    "  --axis DEG             x axis at DEG degrees counter-clockwise from easting\n"
    "  --origin E,N | --origin P\n"
    "                         the frame's origin (default: the first --axis point)\n"
    "  --crop X0,X1,Y0,Y1     the grid's extent in the frame (default: the survey's box)\n"
    "Survey:\n"
    "  --format F             geodimeter, xyz, adams, obj, crg, grid or gdal for every input\n"
    "  --units ANGLE[,DIST]   Geodimeter units over label 23: gon, dms (DDD.MMSS), deg,\n"
    "                         mil; m, ft\n"
    "  --friction CODE=MU[,CODE=MU...]\n"
    "                         friction for Geodimeter point codes (4=)\n"
    "  --friction-table FILE  the same from a file of CODE MU lines\n"
    "  --mu MU                friction where none is given (0.8)\n"
    "  --stations             stations and reference objects are terrain points too\n"
    "  --obj-up z|y           the up axis of OBJ inputs (z)\n"
    "Other:\n"
    "  --quiet                no warnings\n"
    "  --progress, --no-progress\n"
    "                         a progress bar on a terminal (default: for large inputs)\n"
    "  --help, --version\n";

enum { FMT_AUTO, FMT_GEO, FMT_XYZ, FMT_ADAMS, FMT_OBJ, FMT_CRG, FMT_GRID, FMT_GDAL };
static const char *format_names[] = {"auto", "geodimeter", "xyz", "adams", "obj", "crg", "grid", "gdal"};

typedef struct {
  const char *output, *adams, *crg, *esri, *png, *geotiff;
  char *crs; /* the CRS of a raster input (WKT), or NULL */
  const char **inputs;
  size_t ninputs;
  int format, quiet, progress, obj_up_y, points_only, crg_format;
  const char *axis, *origin;
  g2g_options opt;
  g2g_geodimeter_opts geo;
  g2g_codes codes;
} cli;

/* A usage error: one line, exit status 2. */
static int fail(const char *fmt, const char *a) {
  fprintf(stderr, "geo2grid: ");
  fprintf(stderr, fmt, a);
  fprintf(stderr, "\n");
  return 2;
}

/* A bad file named by an option: one line, exit status 1. */
static int fail_data(const g2g_diag *d) {
  fprintf(stderr, "geo2grid: %s\n", d->error);
  return 1;
}

static int ext_is(const char *path, const char *ext) {
  size_t n = strlen(path), e = strlen(ext);
  if (n < e) return 0;
  for (size_t k = 0; k < e; k++)
    if (tolower((unsigned char)path[n - e + k]) != ext[k]) return 0;
  return 1;
}

static int format_of(const char *path, int forced) {
  if (forced != FMT_AUTO) return forced;
  if (ext_is(path, ".job") || ext_is(path, ".are")) return FMT_GEO;
  if (ext_is(path, ".xyz") || ext_is(path, ".txt") || ext_is(path, ".csv")) return FMT_XYZ;
  if (ext_is(path, ".rdf")) return FMT_ADAMS;
  if (ext_is(path, ".obj")) return FMT_OBJ;
  if (ext_is(path, ".crg")) return FMT_CRG;
  if (ext_is(path, ".grid")) return FMT_GRID;
  if (ext_is(path, ".tif") || ext_is(path, ".tiff") || ext_is(path, ".img") ||
      ext_is(path, ".hgt") || ext_is(path, ".vrt") || ext_is(path, ".dem"))
    return FMT_GDAL;
  return FMT_AUTO;
}

/* Numbers separated by commas: how many (up to max), or -1 if one is not. */
static int numbers(const char *s, double *v, int max) {
  int n = 0;
  while (*s) {
    const char *end = strchr(s, ',');
    size_t len = end ? (size_t)(end - s) : strlen(s);
    if (n == max || g2g_parse_number(s, len, &v[n])) return -1;
    n++;
    s += len;
    if (*s == ',') {
      s++;
      if (!*s) return -1;
    }
  }
  return n;
}

static int lookup(const g2g_names *names, const char *s, size_t n, double *e, double *no,
                  const char *opt) {
  const g2g_named *p = g2g_names_find(names, s, n);
  if (!p) {
    fprintf(stderr, "geo2grid: %s: no surveyed point is named '%.*s'\n", opt,
            (int)(n > 40 ? 40 : n), s);
    return -1;
  }
  *e = p->x;
  *no = p->y;
  return 0;
}

/* --axis and --origin, now that the points' names are known. */
static int resolve_frame(cli *c, const g2g_names *names) {
  g2g_frame *f = &c->opt.frame;
  if (!c->axis && !c->origin) return 0;
  f->track = 1;
  int have_origin = 0;
  if (c->axis) {
    double v[4];
    int n = numbers(c->axis, v, 4);
    if (n == 1) {
      f->angle = v[0] * MAIN_PI / 180;
    } else {
      double e1, n1, e2, n2;
      if (n == 4) {
        e1 = v[0], n1 = v[1], e2 = v[2], n2 = v[3];
      } else {
        const char *comma = strchr(c->axis, ',');
        if (n != -1 || !comma || strchr(comma + 1, ',')) {
          fprintf(stderr, "geo2grid: --axis %s: expected E1,N1,E2,N2, P1,P2 or an angle\n",
                  c->axis);
          return -1;
        }
        if (lookup(names, c->axis, (size_t)(comma - c->axis), &e1, &n1, "--axis") ||
            lookup(names, comma + 1, strlen(comma + 1), &e2, &n2, "--axis"))
          return -1;
      }
      if (hypot(e2 - e1, n2 - n1) < 1e-6) {
        fprintf(stderr, "geo2grid: --axis %s: the two points coincide\n", c->axis);
        return -1;
      }
      f->angle = atan2(n2 - n1, e2 - e1);
      f->oe = e1;
      f->on = n1;
      have_origin = 1;
    }
  }
  if (c->origin) {
    double v[2];
    int n = numbers(c->origin, v, 2);
    if (n == 2) {
      f->oe = v[0];
      f->on = v[1];
    } else if (n == -1 && !strchr(c->origin, ',')) {
      if (lookup(names, c->origin, strlen(c->origin), &f->oe, &f->on, "--origin")) return -1;
    } else {
      fprintf(stderr, "geo2grid: --origin %s: expected E,N or a point's name\n", c->origin);
      return -1;
    }
    have_origin = 1;
  }
  if (!have_origin) f->oe = f->on = 0;
  return 0;
}

static int parse_units(cli *c, const char *arg) {
  char buf[64];
  snprintf(buf, sizeof buf, "%s", arg);
  char *dist = strchr(buf, ',');
  if (dist) *dist++ = '\0';
  static const char *angles[] = {"gon", "dms", "deg", "mil"};
  c->geo.angle_unit = 0;
  for (int k = 0; k < 4; k++)
    if (!strcmp(buf, angles[k])) c->geo.angle_unit = k + 1;
  if (!c->geo.angle_unit) return fail("--units: '%s' is not gon, dms, deg or mil", buf);
  if (dist) {
    if (!strcmp(dist, "m")) c->geo.dist_unit = G2G_DIST_M;
    else if (!strcmp(dist, "ft")) c->geo.dist_unit = G2G_DIST_FT;
    else return fail("--units: '%s' is not m or ft", dist);
  }
  return 0;
}

/* Parses argv; 0, or the exit status to leave with (-1: exit 0 after
 * --help or --version). */
static int parse(cli *c, int argc, char **argv, g2g_diag *d) {
  c->opt.cell = 0.02;
  c->opt.method = G2G_AUTO;
  c->opt.mu_default = 0.8;
  c->progress = -1;
  c->inputs = calloc((size_t)argc, sizeof *c->inputs);
  if (!c->inputs) return fail("%s", "out of memory");
  int first = 1;
  if (argc > 1 && !strcmp(argv[1], "points")) {
    c->points_only = 1;
    first = 2;
  }
  for (int k = first; k < argc; k++) {
    const char *a = argv[k];
    if (a[0] != '-' || !a[1]) {
      c->inputs[c->ninputs++] = a;
      continue;
    }
    if (!strcmp(a, "--")) {
      while (++k < argc) c->inputs[c->ninputs++] = argv[k];
      break;
    }
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      fputs(usage, stdout);
      return -1;
    }
    if (!strcmp(a, "--version")) {
      printf("geo2grid %s\n", SKOG_VERSION_STRING);
      return -1;
    }
    if (!strcmp(a, "--quiet")) { c->quiet = 1; continue; }
    if (!strcmp(a, "--progress")) { c->progress = 1; continue; }
    if (!strcmp(a, "--no-progress")) { c->progress = 0; continue; }
    if (!strcmp(a, "--delaunay")) { c->opt.delaunay = 1; continue; }
    if (!strcmp(a, "--stations")) { c->geo.with_stations = 1; continue; }
    /* The rest take a value: --opt VALUE or --opt=VALUE. */
    char name[32];
    const char *val = NULL, *eq = strchr(a, '=');
    if (eq && (size_t)(eq - a) < sizeof name) {
      memcpy(name, a, (size_t)(eq - a));
      name[eq - a] = '\0';
      val = eq + 1;
    } else {
      snprintf(name, sizeof name, "%s", a);
      if (k + 1 < argc) val = argv[++k];
    }
    static const char *valued[] = {"-o", "--output", "--adams", "--crg", "--esri", "--png", "--geotiff",
                                   "--cell", "--interp", "--smooth", "--outside", "--axis",
                                   "--origin", "--crop", "--format", "--units", "--friction",
                                   "--friction-table", "--mu", "--obj-up", "--max-edge", "--overshoot", "--crg-format", NULL};
    int known = 0;
    for (int v = 0; valued[v]; v++) known |= !strcmp(name, valued[v]);
    if (!known) return fail("unknown option %s (geo2grid --help lists them)", a);
    if (!val) return fail("%s needs a value", name);
    double num[4];
    if (!strcmp(name, "-o") || !strcmp(name, "--output")) c->output = val;
    else if (!strcmp(name, "--adams")) c->adams = val;
    else if (!strcmp(name, "--crg")) c->crg = val;
    else if (!strcmp(name, "--esri")) c->esri = val;
    else if (!strcmp(name, "--png")) c->png = val;
    else if (!strcmp(name, "--geotiff")) c->geotiff = val;
    else if (!strcmp(name, "--axis")) c->axis = val;
    else if (!strcmp(name, "--origin")) c->origin = val;
    else if (!strcmp(name, "--cell")) {
      if (numbers(val, num, 1) != 1 || !(num[0] > 0)) return fail("--cell: '%s' is not a positive spacing", val);
      c->opt.cell = num[0];
    } else if (!strcmp(name, "--mu")) {
      if (numbers(val, num, 1) != 1 || !(num[0] >= 0)) return fail("--mu: '%s' is not a friction value >= 0", val);
      if (!(num[0] <= G2G_MAX_MU)) return fail("--mu: %s is outside 0..100 (the grid's limit)", val);
      c->opt.mu_default = num[0];
    } else if (!strcmp(name, "--crg-format")) {
      c->crg_format = g2g_crg_format(val);
      if (c->crg_format < 0) return fail("--crg-format: '%s' is not LDFI, LRFI, KDBI or KRBI", val);
    } else if (!strcmp(name, "--overshoot")) {
      if (numbers(val, num, 1) != 1 || !(num[0] >= 0 && num[0] <= 10)) return fail("--overshoot: '%s' is not a fraction from 0 to 10", val);
      c->opt.overshoot = num[0] > 0 ? num[0] : -1;
    } else if (!strcmp(name, "--max-edge")) {
      if (!strcmp(val, "none")) c->opt.max_edge = -1;
      else if (numbers(val, num, 1) != 1 || !(num[0] > 0)) return fail("--max-edge: '%s' is not a positive length or none", val);
      else c->opt.max_edge = num[0];
    } else if (!strcmp(name, "--interp")) {
      if (!strcmp(val, "cubic") || !strcmp(val, "clough-tocher")) c->opt.method = G2G_CLOUGH_TOCHER;
      else if (!strcmp(val, "linear")) c->opt.method = G2G_LINEAR;
      else return fail("--interp: '%s' is not cubic or linear", val);
    } else if (!strcmp(name, "--smooth")) {
      int n = numbers(val, num, 2);
      if (n < 1 || !(num[0] >= 0 && num[0] < 1) || (n == 2 && (num[1] < 1 || num[1] > 1000 || num[1] != floor(num[1]))))
        return fail("--smooth: '%s' is not EPS[,PASSES] with 0 <= EPS < 1", val);
      c->opt.smooth_eps = num[0];
      c->opt.smooth_passes = n == 2 ? (int)num[1] : 1;
    } else if (!strcmp(name, "--outside")) {
      if (!strcmp(val, "nearest")) c->opt.outside = G2G_OUTSIDE_NEAREST;
      else if (!strcmp(val, "refuse")) c->opt.outside = G2G_OUTSIDE_REFUSE;
      else return fail("--outside: '%s' is not nearest or refuse", val);
    } else if (!strcmp(name, "--crop")) {
      if (numbers(val, num, 4) != 4 || !(num[1] > num[0] && num[3] > num[2]))
        return fail("--crop: '%s' is not X0,X1,Y0,Y1 with X0 < X1, Y0 < Y1", val);
      c->opt.frame.crop = 1;
      c->opt.frame.cx0 = num[0];
      c->opt.frame.cx1 = num[1];
      c->opt.frame.cy0 = num[2];
      c->opt.frame.cy1 = num[3];
    } else if (!strcmp(name, "--format")) {
      c->format = -1;
      for (int f = 1; f <= FMT_GDAL; f++)
        if (!strcmp(val, format_names[f])) c->format = f;
      if (c->format < 0) return fail("--format: '%s' is not geodimeter, xyz, adams, obj, crg, grid or gdal", val);
    } else if (!strcmp(name, "--units")) {
      if (parse_units(c, val)) return 2;
    } else if (!strcmp(name, "--friction")) {
      if (g2g_codes_parse_option(&c->codes, val, d)) return fail("%s", d->error);
    } else if (!strcmp(name, "--friction-table")) {
      if (g2g_codes_read_file(&c->codes, val, d)) return fail_data(d);
      outset_input(val);
    } else if (!strcmp(name, "--obj-up")) {
      if (!strcmp(val, "z")) c->obj_up_y = 0;
      else if (!strcmp(val, "y")) c->obj_up_y = 1;
      else return fail("--obj-up: '%s' is not z or y", val);
    }
  }
  if (!c->ninputs) return fail("%s", "no input files (geo2grid --help)");
  if (!c->points_only && !c->output && !c->adams && !c->crg && !c->esri && !c->png && !c->geotiff)
    return fail("%s", "no output: give -o FILE.grid (or --adams, --crg, --esri, --png)");
  return 0;
}

static int read_inputs(cli *c, g2g_mesh *survey, g2g_names *names, char *desc, size_t size,
                       g2g_diag *d) {
  size_t o = 0;
  desc[0] = '\0';
  c->geo.codes = c->codes.list;
  c->geo.ncodes = c->codes.n;
  for (size_t k = 0; k < c->ninputs; k++) {
    const char *path = c->inputs[k];
    int fmt = format_of(path, c->format);
    if (fmt == FMT_AUTO)
      return g2g_fail(d, "%s: cannot tell the format from the name: use --format", path);
    size_t before = survey->npts;
    int rc;
    if (fmt == FMT_GRID) {
      rc = g2g_read_grid(path, survey, d);
    } else if (fmt == FMT_GDAL) {
      char *crs = NULL;
      rc = g2g_read_gdal(path, survey, &crs, d);
      if (crs && !c->crs) c->crs = crs; /* the first raster's */
      else free(crs);
    } else {
      char *data;
      size_t len;
      if (g2g_read_file(path, &data, &len, d)) return -1;
      switch (fmt) {
        case FMT_GEO: rc = g2g_read_geodimeter(path, data, len, &c->geo, names, survey, d); break;
        case FMT_XYZ: rc = g2g_read_xyz(path, data, len, survey, d); break;
        case FMT_ADAMS: rc = g2g_read_adams(path, data, len, survey, d); break;
        case FMT_OBJ: rc = g2g_read_obj(path, data, len, c->obj_up_y, survey, d); break;
        default: rc = g2g_read_crg(path, data, len, survey, d); break;
      }
      free(data);
    }
    if (rc) return -1;
    if (o < size)
      o += (size_t)snprintf(desc + o, size - o, "%s%s (%s, %zu points)", k ? ", " : "", path,
                            format_names[fmt], survey->npts - before);
  }
  /* Triangles of several mesh inputs do not make one mesh. */
  if (c->ninputs > 1 && survey->ntri) c->opt.delaunay = 1;
  return 0;
}

static int print_points(const g2g_mesh *m, const g2g_names *names, double mu_default) {
  const char **label = calloc(m->npts ? m->npts : 1, sizeof *label);
  if (!label) return fail("%s", "out of memory");
  for (size_t k = 0; k < names->cap; k++)
    if (names->slots[k].name && names->slots[k].index < m->npts)
      label[names->slots[k].index] = names->slots[k].name;
  int with_mu = 0;
  for (size_t k = 0; k < m->npts; k++) with_mu |= m->pts[k].mu >= 0;
  printf(with_mu ? "# x y z mu (easting, northing, elevation, friction)\n"
                 : "# x y z (easting, northing, elevation)\n");
  for (size_t k = 0; k < m->npts; k++) {
    const g2g_point *p = &m->pts[k];
    printf("%.6f %.6f %.6f", p->x, p->y, p->z);
    if (with_mu) printf(" %.6g", p->mu >= 0 ? p->mu : mu_default);
    if (label[k]) printf(" # %s", label[k]);
    putchar('\n');
  }
  free(label);
  return ferror(stdout) ? 1 : 0;
}

/* The provenance with the raster input's CRS on one line (its WKT's line
 * breaks and indentation folded). */
static char *with_crs(char *prov, const char *crs, int track) {
  size_t n = strlen(prov), m = strlen(crs);
  char *s = realloc(prov, n + m + 96);
  if (!s) {
    free(prov);
    return NULL;
  }
  char *o = s + n;
  o += sprintf(o, "crs%s: ", track ? " (of the survey; the grid is in a track frame)" : "");
  int blank = 0;
  for (const char *p = crs; *p; p++) {
    int sp = *p == '\n' || *p == '\r' || *p == ' ' || *p == '\t';
    if (sp && blank) continue;
    *o++ = sp ? ' ' : *p;
    blank = sp;
  }
  *o++ = '\n';
  *o = '\0';
  return s;
}

static int write_outputs(const cli *c, const g2g_result *r, const char *prov, g2g_diag *d) {
  g2g_outputs out = {0};
  int rc = 0;
  for (size_t k = 0; k < c->ninputs; k++)
    if (outset_input(c->inputs[k])) return g2g_fail(d, "%s", outset_error());
  if (c->output) {
    const char *tmp = g2g_out_reserve(&out, c->output, d);
    outset_hold_signals(); /* the library's own temporary is not in the set */
    rc = !tmp || g2g_write_grid(tmp, r, c->opt.mu_default, prov, d);
    outset_release_signals();
  }
  if (!rc && c->adams) {
    FILE *f = g2g_out_open(&out, c->adams, d);
    rc = !f;
    if (f) {
      g2g_write_adams(f, r, c->opt.mu_default, "triangulated survey, written by geo2grid");
      rc = g2g_out_close(f, c->adams, d);
    }
  }
  if (!rc && c->crg) {
    FILE *f = g2g_out_open(&out, c->crg, d);
    rc = !f;
    if (f) {
      g2g_write_crg(f, r, "terrain grid written by geo2grid", c->crg_format);
      rc = g2g_out_close(f, c->crg, d);
    }
  }
  static const char *layer[4] = {"z", "dzdx", "dzdy", "mu"};
  for (int l = 0; !rc && c->esri && l < 4; l++) {
    char path[4096];
    snprintf(path, sizeof path, "%s_%s.asc", c->esri, layer[l]);
    FILE *f = g2g_out_open(&out, path, d);
    rc = !f;
    if (f) {
      g2g_write_esri(f, r, l);
      rc = g2g_out_close(f, path, d);
    }
  }
  if (!rc && c->geotiff) {
    const char *tmp = g2g_out_reserve(&out, c->geotiff, d);
    /* The raster's CRS holds for a grid in the survey's own frame only. */
    rc = !tmp || g2g_write_geotiff(tmp, c->geotiff, r, c->opt.frame.track ? NULL : c->crs, d);
  }
  if (!rc && c->png) {
    FILE *f = g2g_out_open(&out, c->png, d);
    rc = !f;
    if (f) {
      if (g2g_write_png(f, r)) rc = g2g_fail(d, "%s: the image is too large or memory ran out", c->png);
      rc |= g2g_out_close(f, c->png, d);
    }
  }
  if (rc) {
    g2g_out_abort(&out);
    return -1;
  }
  return g2g_out_commit(&out, d);
}

int main(int argc, char **argv) {
  if (argc > 1 && !strcmp(argv[1], "info")) {
    if (argc == 3 && strcmp(argv[2], "--help")) return g2g_info(argv[2], stdout);
    fputs("usage: geo2grid info GRID\n", argc == 3 ? stdout : stderr);
    return argc == 3 ? 0 : 2;
  }
  cli c;
  memset(&c, 0, sizeof c);
  g2g_diag d;
  memset(&d, 0, sizeof d);
  int rc = parse(&c, argc, argv, &d);
  if (rc) {
    free(c.inputs);
    g2g_codes_free(&c.codes);
    return rc < 0 ? 0 : rc;
  }
  d.quiet = c.quiet;
  outset_cleanup_on_signals(); /* an interrupted run leaves no temporary */
  g2g_mesh survey;
  g2g_mesh_init(&survey);
  g2g_names names;
  g2g_names_init(&names);
  g2g_result r;
  memset(&r, 0, sizeof r);
  char *prov = NULL;
  char inputs[2048];
  tool_progress progress;
  rc = 1;
  if (read_inputs(&c, &survey, &names, inputs, sizeof inputs, &d)) goto done;
  if (c.points_only) {
    rc = print_points(&survey, &names, c.opt.mu_default);
    goto done_ok;
  }
  if (resolve_frame(&c, &names)) goto done_quiet;
  /* A bar is worth it from about a hundred thousand points. */
  tool_progress_init(&progress, "geo2grid", c.progress == 1 || (c.progress < 0 && survey.npts >= 100000));
  c.opt.progress = tool_progress_update;
  c.opt.stage = tool_progress_stage;
  c.opt.user = &progress;
  if (c.adams) c.opt.tiles = -1; /* the whole triangulation is written */
  int ran = g2g_run(&survey, &c.opt, &r, &d);
  tool_progress_done(&progress);
  if (ran) goto done;
  char codes[1024] = "";
  for (size_t k = 0, o = 0; k < c.codes.n && o < sizeof codes; k++)
    o += (size_t)snprintf(codes + o, sizeof codes - o, "%s%s %g", k ? ", " : "", c.codes.list[k].code,
                          c.codes.list[k].mu);
  prov = g2g_provenance(&r, &c.opt, inputs, codes);
  if (prov && c.crs) prov = with_crs(prov, c.crs, c.opt.frame.track);
  if (!prov) {
    g2g_fail(&d, "out of memory");
    goto done;
  }
  if (write_outputs(&c, &r, prov, &d)) goto done;
  rc = 0;
  goto done_ok;
done:
  fprintf(stderr, "geo2grid: %s\n", d.error[0] ? d.error : "failed");
done_quiet:
done_ok:
  g2g_warn_summary(&d);
  free(prov);
  g2g_result_free(&r);
  g2g_mesh_free(&survey);
  g2g_names_free(&names);
  g2g_codes_free(&c.codes);
  free(c.inputs);
  free(c.crs);
  return rc;
}
