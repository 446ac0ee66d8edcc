/* The Skog grid file, through the library: layers z, dzdx, dzdy and mu as
 * interpolated (the cross derivative is left to the library to derive),
 * and the provenance. */
#include "g2g_write.h"
#include "skog/terrain.h"

int g2g_write_grid(const char *tmp, const g2g_result *r, double mu_default, const char *provenance,
                   g2g_diag *d) {
  skog_grid_desc gd = SKOG_GRID_DESC_INIT;
  gd.nx = r->grid.nx;
  gd.ny = r->grid.ny;
  gd.x0 = r->x0;
  gd.y0 = r->y0;
  gd.dx = r->grid.dx;
  gd.dy = r->grid.dy;
  gd.z = r->grid.z;
  gd.dzdx = r->grid.dzdx;
  gd.dzdy = r->grid.dzdy;
  gd.mu = r->grid.mu;
  gd.mu_default = mu_default;
  skog_terrain *t = NULL;
  skog_error err;
  int rc = skog_terrain_create_grid(&gd, &t, &err);
  if (rc == SKOG_OK) rc = skog_terrain_set_provenance(t, provenance, &err);
  if (rc == SKOG_OK) rc = skog_terrain_save(t, tmp, &err);
  skog_terrain_free(t);
  if (rc != SKOG_OK) return g2g_fail(d, "grid file: %s", err.message);
  return 0;
}
