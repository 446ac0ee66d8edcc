/* One layer as an ESRI ASCII grid (.asc): the nodes are cell centres
 * (xllcenter, yllcenter), rows from the north (largest y) down, ten
 * significant digits (0.1 micrometre at 1 km). */
#include <stdio.h>

#include "g2g_write.h"

int g2g_write_esri(FILE *f, const g2g_result *r, int layer) {
  const g2g_grid *g = &r->grid;
  const double *v = layer == 0 ? g->z : layer == 1 ? g->dzdx : layer == 2 ? g->dzdy : g->mu;
  fprintf(f, "ncols %zu\nnrows %zu\nxllcenter %.10f\nyllcenter %.10f\n", g->nx, g->ny, r->x0,
          r->y0);
  if (g->dx == g->dy)
    fprintf(f, "cellsize %.17g\n", g->dx);
  else
    fprintf(f, "dx %.17g\ndy %.17g\n", g->dx, g->dy);
  fprintf(f, "NODATA_value -9999\n");
  for (size_t jj = g->ny; jj-- > 0;) {
    for (size_t i = 0; i < g->nx; i++) fprintf(f, i ? " %.10g" : "%.10g", v[jj * g->nx + i]);
    fputc('\n', f);
  }
  return 0;
}
