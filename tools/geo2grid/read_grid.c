/* A Skog grid file as input (to re-grid it, or to write it as ADAMS,
 * OpenCRG or ESRI): every node a point with its friction, every cell two
 * triangles. The file itself is parsed by libskog. */
#include "g2g_cli.h"
#include "skog/terrain.h"

int g2g_read_grid(const char *path, g2g_mesh *out, g2g_diag *d) {
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_load(path, &t, &err) != SKOG_OK) return g2g_fail(d, "%s", err.message);
  skog_grid_desc gd = SKOG_GRID_DESC_INIT;
  int rc = 0;
  if (skog_terrain_get_grid(t, &gd) != SKOG_OK) {
    rc = g2g_fail(d, "%s: not a grid terrain", path);
    goto done;
  }
  size_t base = out->npts;
  if (gd.nx * gd.ny > UINT32_MAX - base) {
    rc = g2g_fail(d, "%s: too many nodes", path);
    goto done;
  }
  for (size_t j = 0; j < gd.ny && !rc; j++)
    for (size_t i = 0; i < gd.nx && !rc; i++) {
      size_t k = j * gd.nx + i;
      if (g2g_mesh_add_point(out, gd.x0 + (double)i * gd.dx, gd.y0 + (double)j * gd.dy, gd.z[k],
                             gd.mu[k]))
        rc = g2g_fail(d, "%s: out of memory", path);
    }
  for (size_t j = 0; j + 1 < gd.ny && !rc; j++)
    for (size_t i = 0; i + 1 < gd.nx && !rc; i++) {
      uint32_t a = (uint32_t)(base + j * gd.nx + i), b = a + 1;
      uint32_t c = (uint32_t)(a + gd.nx + 1), e = (uint32_t)(a + gd.nx);
      if (g2g_mesh_add_tri(out, a, b, c, -1) || g2g_mesh_add_tri(out, a, c, e, -1))
        rc = g2g_fail(d, "%s: out of memory", path);
    }
done:
  skog_terrain_free(t);
  return rc;
}
