/* The grid as OpenCRG text in LDFI (20-character doubles, four to an
 * 80-character record, each row of long sections starting a new record):
 * a straight reference line along the grid's x through a middle row of
 * nodes, u = x, v = y - y_ref (to the left), long sections from right
 * (smallest v) to left. Heights only: OpenCRG keeps friction apart. */
#include <stdio.h>

#include "g2g_write.h"

int g2g_write_crg(FILE *f, const g2g_result *r, const char *title) {
  const g2g_grid *g = &r->grid;
  size_t jref = (g->ny - 1) / 2;
  double yref = r->y0 + (double)jref * g->dy;
  double u0 = r->x0, u1 = r->x0 + (double)(g->nx - 1) * g->dx;
  double vr = -(double)jref * g->dy, vl = (double)(g->ny - 1 - jref) * g->dy;
  fprintf(f, "$CT\n%s\nwritten by geo2grid: %zu x %zu nodes at %g m\n", title, g->nx, g->ny,
          g->dx);
  fprintf(f,
          "$ROAD_CRG\n"
          "REFERENCE_LINE_START_U   = %.17g\nREFERENCE_LINE_END_U     = %.17g\n"
          "REFERENCE_LINE_START_X   = %.17g\nREFERENCE_LINE_START_Y   = %.17g\n"
          "REFERENCE_LINE_END_X     = %.17g\nREFERENCE_LINE_END_Y     = %.17g\n"
          "REFERENCE_LINE_START_PHI = 0\nREFERENCE_LINE_END_PHI   = 0\n"
          "REFERENCE_LINE_INCREMENT = %.17g\n"
          "LONG_SECTION_V_RIGHT     = %.17g\nLONG_SECTION_V_LEFT      = %.17g\n"
          "LONG_SECTION_V_INCREMENT = %.17g\n",
          u0, u1, u0, yref, u1, yref, g->dx, vr, vl, g->dy);
  fprintf(f, "$KD_Definition\n#:LDFI\nU:reference line u,m,%.17g,%.17g\n", u0, g->dx);
  for (size_t j = 0; j < g->ny; j++)
    fprintf(f, "D:long section %zu,m\n", j + 1);
  fprintf(f, "$$$$$$$$$$$$$$$$$$20$$$$$$$$$$$$$$$$$$40$$$$$$$$$$$$$$$$$$60$$$$$$$$$$$$$$$$$$80\n");
  for (size_t i = 0; i < g->nx; i++)
    for (size_t j = 0; j < g->ny; j++) {
      /* %20.13E is always 20 characters: sign, 14 digits, E+dd. */
      fprintf(f, "%20.13E", g->z[j * g->nx + i]);
      if (j % 4 == 3 || j + 1 == g->ny) fputc('\n', f);
    }
  return 0;
}
