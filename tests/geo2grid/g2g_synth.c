/* g2g_synth: surveys of the analytic stone field (stone_field.h) and the
 * errors of grids made from them, for the shell tests and the bench.
 *
 *   g2g_synth survey [FIELD] [--step M] [--ring N]   a crew's survey, x y z
 *   g2g_synth random N [FIELD]                        N random points, x y z
 *   g2g_synth error FILE [FIELD]                      height (and slope)
 *                                                     errors of a Skog grid
 *                                                     or an ESRI ASCII grid
 *   g2g_synth compare A.grid B.grid                   largest differences of
 *                                                     two grids' layers
 * FIELD: --seed S --len L --width W --stones K (defaults 1, 25, 5, 20). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g.h"
#include "skog/terrain.h"
#include "stone_field.h"

typedef struct {
  unsigned seed;
  double len, width, step;
  int stones, ring;
} synth_args;

static int write_points(const g2g_mesh *m) {
  for (size_t k = 0; k < m->npts; k++)
    printf("%.6f %.6f %.6f\n", m->pts[k].x, m->pts[k].y, m->pts[k].z);
  return ferror(stdout) ? 1 : 0;
}

/* An ESRI ASCII grid: header lines (a word and a number), then rows from
 * the top; GDAL writes no NODATA line when there is none. */
static int read_esri(const char *path, size_t *nx, size_t *ny, double *x0, double *y0, double *cs,
                     double **z) {
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[256], key[64];
  double v;
  int corner = 0;
  long data = 0;
  *nx = *ny = 0;
  for (;;) {
    data = ftell(f);
    if (!fgets(line, sizeof line, f) || sscanf(line, "%63s %lf", key, &v) != 2) break;
    if (!((key[0] | 0x20) >= 'a' && (key[0] | 0x20) <= 'z')) break;
    for (char *p = key; *p; p++) *p = (char)(*p | 0x20);
    if (!strcmp(key, "ncols")) *nx = (size_t)v;
    else if (!strcmp(key, "nrows")) *ny = (size_t)v;
    else if (!strcmp(key, "xllcorner")) *x0 = v, corner = 1;
    else if (!strcmp(key, "xllcenter")) *x0 = v;
    else if (!strcmp(key, "yllcorner")) *y0 = v;
    else if (!strcmp(key, "yllcenter")) *y0 = v;
    else if (!strcmp(key, "cellsize")) *cs = v;
  }
  if (!*nx || !*ny || fseek(f, data, SEEK_SET)) {
    fclose(f);
    return -1;
  }
  if (corner) {
    *x0 += 0.5 * *cs;
    *y0 += 0.5 * *cs;
  }
  *z = malloc(*nx * *ny * sizeof **z);
  for (size_t j = *ny; j-- > 0;)
    for (size_t i = 0; i < *nx; i++)
      if (fscanf(f, "%lf", &(*z)[j * *nx + i]) != 1) {
        fclose(f);
        return -1;
      }
  fclose(f);
  return 0;
}

static int error(const char *path, const sf_field *f) {
  size_t nx, ny;
  double x0 = 0, y0 = 0, dx = 0, dy;
  const double *z, *zx = NULL, *zy = NULL;
  double *esri = NULL;
  skog_terrain *t = NULL;
  size_t len = strlen(path);
  if (len > 4 && !strcmp(path + len - 4, ".asc")) {
    if (read_esri(path, &nx, &ny, &x0, &y0, &dx, &esri)) {
      fprintf(stderr, "g2g_synth: %s: not an ESRI ASCII grid\n", path);
      return 1;
    }
    dy = dx;
    z = esri;
  } else {
    skog_error err;
    if (skog_terrain_load(path, &t, &err) != SKOG_OK) {
      fprintf(stderr, "g2g_synth: %s\n", err.message);
      return 1;
    }
    skog_grid_desc d = SKOG_GRID_DESC_INIT;
    skog_terrain_get_grid(t, &d);
    nx = d.nx, ny = d.ny, x0 = d.x0, y0 = d.y0, dx = d.dx, dy = d.dy;
    z = d.z, zx = d.dzdx, zy = d.dzdy;
  }
  double sz = 0, mz = 0, sg = 0, mg = 0;
  size_t n = 0;
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double x = x0 + (double)i * dx, y = y0 + (double)j * dy, gx, gy;
      if (x < 0 || y < 0 || x > f->len || y > f->width) continue;
      double e = fabs(z[j * nx + i] - sf_eval(f, x, y, &gx, &gy, NULL));
      if (!isfinite(e)) continue; /* a nodata value */
      sz += e * e;
      mz = fmax(mz, e);
      if (zx) {
        double eg = hypot(zx[j * nx + i] - gx, zy[j * nx + i] - gy);
        sg += eg * eg;
        mg = fmax(mg, eg);
      }
      n++;
    }
  printf("nodes %zu height_rms_mm %.4f height_max_mm %.4f", n, 1e3 * sqrt(sz / (double)n), 1e3 * mz);
  if (zx) printf(" slope_rms %.5f slope_max %.5f", sqrt(sg / (double)n), mg);
  printf("\n");
  free(esri);
  skog_terrain_free(t);
  return 0;
}

static int compare(const char *pa, const char *pb) {
  skog_terrain *a = NULL, *b = NULL;
  skog_error err;
  if (skog_terrain_load(pa, &a, &err) != SKOG_OK || skog_terrain_load(pb, &b, &err) != SKOG_OK) {
    fprintf(stderr, "g2g_synth: %s\n", err.message);
    skog_terrain_free(a);
    return 1;
  }
  skog_grid_desc da = SKOG_GRID_DESC_INIT, db = SKOG_GRID_DESC_INIT;
  skog_terrain_get_grid(a, &da);
  skog_terrain_get_grid(b, &db);
  int rc = 0;
  if (da.nx != db.nx || da.ny != db.ny) {
    printf("size %zu x %zu against %zu x %zu\n", da.nx, da.ny, db.nx, db.ny);
    rc = 1;
  } else {
    double dz = 0, dgx = 0, dgy = 0, dmu = 0;
    for (size_t k = 0; k < da.nx * da.ny; k++) {
      dz = fmax(dz, fabs(da.z[k] - db.z[k]));
      dgx = fmax(dgx, fabs(da.dzdx[k] - db.dzdx[k]));
      dgy = fmax(dgy, fabs(da.dzdy[k] - db.dzdy[k]));
      dmu = fmax(dmu, fabs(da.mu[k] - db.mu[k]));
    }
    printf("origin %.3g %.3g spacing %.3g %.3g z %.3g dzdx %.3g dzdy %.3g mu %.3g\n",
           fabs(da.x0 - db.x0), fabs(da.y0 - db.y0), fabs(da.dx - db.dx), fabs(da.dy - db.dy), dz,
           dgx, dgy, dmu);
  }
  skog_terrain_free(a);
  skog_terrain_free(b);
  return rc;
}

int main(int argc, char **argv) {
  synth_args a = {1, 25, 5, 0.3, 20, 12};
  if (argc < 2) {
    fprintf(stderr, "usage: g2g_synth survey|random N|error FILE [--seed S --len L --width W --stones K --step M --ring N]\n");
    return 2;
  }
  const char *cmd = argv[1], *arg = NULL;
  if (!strcmp(cmd, "compare")) return argc == 4 ? compare(argv[2], argv[3]) : 2;
  int k = 2;
  if (!strcmp(cmd, "random") || !strcmp(cmd, "error")) {
    if (argc < 3) return 2;
    arg = argv[k++];
  }
  for (; k + 1 < argc; k += 2) {
    const char *o = argv[k], *v = argv[k + 1];
    if (!strcmp(o, "--seed")) a.seed = (unsigned)atoi(v);
    else if (!strcmp(o, "--len")) a.len = atof(v);
    else if (!strcmp(o, "--width")) a.width = atof(v);
    else if (!strcmp(o, "--stones")) a.stones = atoi(v);
    else if (!strcmp(o, "--step")) a.step = atof(v);
    else if (!strcmp(o, "--ring")) a.ring = atoi(v);
    else {
      fprintf(stderr, "g2g_synth: unknown option %s\n", o);
      return 2;
    }
  }
  sf_field f;
  sf_make(&f, a.seed, a.len, a.width, (size_t)a.stones);
  g2g_mesh m;
  g2g_mesh_init(&m);
  int rc;
  if (!strcmp(cmd, "survey")) {
    rc = sf_survey(&f, a.seed, a.step, a.ring, &m) ? 1 : write_points(&m);
  } else if (!strcmp(cmd, "random")) {
    rc = sf_random(&f, a.seed, (size_t)atof(arg), &m) ? 1 : write_points(&m);
  } else if (!strcmp(cmd, "error")) {
    rc = error(arg, &f);
  } else {
    fprintf(stderr, "g2g_synth: unknown command %s\n", cmd);
    rc = 2;
  }
  g2g_mesh_free(&m);
  return rc;
}
