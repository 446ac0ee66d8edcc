/* The triangulated survey as an ADAMS 3D road file (.rdf), the report's
 * intermediate: TeimOrbit blocks, METHOD = '3D', node ids from 1, a
 * friction per triangle. Coordinates are those of the grid's frame, with
 * 17 significant digits so that reading the file back gives the same
 * doubles, and so the same grid. */
#include <stdio.h>

#include "g2g_write.h"

int g2g_write_adams(FILE *f, const g2g_result *r, double mu_default, const char *title) {
  const g2g_mesh *m = &r->mesh;
  const g2g_topology *t = &r->topo;
  fprintf(f,
          "$---------------------------------------------------------------------MDI_HEADER\n"
          "[MDI_HEADER]\nFILE_TYPE  =  'rdf'\nFILE_VERSION  =  5.00\nFILE_FORMAT  =  'ASCII'\n"
          "(COMMENTS)\n{comment_string}\n'%s'\n"
          "$--------------------------------------------------------------------------UNITS\n"
          "[UNITS]\n LENGTH             = 'meter'\n FORCE              = 'newton'\n"
          " ANGLE              = 'radian'\n MASS               = 'kg'\n TIME               = 'sec'\n"
          "$--------------------------------------------------------------------------MODEL\n"
          "[MODEL]\n METHOD             = '3D'\n FUNCTION_NAME      = 'ARC904'\n"
          "$--------------------------------------------------------------------------NODES\n"
          "[NODES]\n NUMBER_OF_NODES    = %zu\n{ node   x_value   y_value   z_value }\n",
          title, m->npts);
  for (size_t k = 0; k < m->npts; k++)
    fprintf(f, "%zu %.17g %.17g %.17g\n", k + 1, m->pts[k].x + r->x0, m->pts[k].y + r->y0,
            m->pts[k].z);
  fprintf(f,
          "$-----------------------------------------------------------------------ELEMENTS\n"
          "[ELEMENTS]\n NUMBER_OF_ELEMENTS = %zu\n{ node_1   node_2  node_3   mu }\n",
          t->ntri);
  for (size_t i = 0; i < t->ntri; i++) {
    double mu = t->tri_mu[i];
    if (mu < 0) {
      double sum = 0;
      int n = 0;
      for (int c = 0; c < 3; c++) {
        double v = m->pts[t->tri[i][c]].mu;
        sum += v >= 0 ? v : mu_default;
        n += v >= 0;
      }
      mu = n ? sum / 3 : mu_default;
    }
    fprintf(f, "%u %u %u %.17g\n", t->tri[i][0] + 1, t->tri[i][1] + 1, t->tri[i][2] + 1, mu);
  }
  return 0;
}
