/* geo2grid info GRID: what a grid file holds. */
#include <math.h>
#include <stdio.h>

#include "g2g_cli.h"
#include "skog/terrain.h"

static void range(const double *v, size_t n, double *lo, double *hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (size_t k = 0; k < n; k++) {
    if (v[k] < *lo) *lo = v[k];
    if (v[k] > *hi) *hi = v[k];
  }
}

int g2g_info(const char *path, FILE *out) {
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_load(path, &t, &err) != SKOG_OK) {
    fprintf(stderr, "geo2grid: %s\n", err.message);
    return 1;
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(t, &d) != SKOG_OK) {
    fprintf(stderr, "geo2grid: %s: not a grid terrain\n", path);
    skog_terrain_free(t);
    return 1;
  }
  size_t n = d.nx * d.ny;
  double zl, zh, gxl, gxh, gyl, gyh, ml, mh;
  range(d.z, n, &zl, &zh);
  range(d.dzdx, n, &gxl, &gxh);
  range(d.dzdy, n, &gyl, &gyh);
  range(d.mu, n, &ml, &mh);
  double x1 = d.x0 + (double)(d.nx - 1) * d.dx, y1 = d.y0 + (double)(d.ny - 1) * d.dy;
  fprintf(out, "file:       %s\n", path);
  fprintf(out, "size:       %zu x %zu nodes (%zu)\n", d.nx, d.ny, n);
  fprintf(out, "spacing:    dx %g m, dy %g m\n", d.dx, d.dy);
  fprintf(out, "extent:     x %.4f .. %.4f (%.4f m), y %.4f .. %.4f (%.4f m)\n", d.x0, x1,
          x1 - d.x0, d.y0, y1, y1 - d.y0);
  fprintf(out, "height:     %.4f .. %.4f m (range %.4f m)\n", zl, zh, zh - zl);
  fprintf(out, "dz/dx:      %.4f .. %.4f\n", gxl, gxh);
  fprintf(out, "dz/dy:      %.4f .. %.4f\n", gyl, gyh);
  fprintf(out, "friction:   %.4g .. %.4g (default %.4g)\n", ml, mh, d.mu_default);
  fprintf(out, "provenance:\n");
  const char *p = skog_terrain_provenance(t);
  if (!*p) fprintf(out, "  (none)\n");
  while (*p) {
    fputs("  ", out);
    while (*p && *p != '\n') fputc(*p++, out);
    fputc('\n', out);
    if (*p) p++;
  }
  skog_terrain_free(t);
  return 0;
}
