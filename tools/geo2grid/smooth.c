/* The report's smoothing of the grid (Fig. 32): "the z-value for this
 * point is multiplied by the value 1 - eps, eps < 1, and the surrounding
 * point z-values are multiplied by 1 + eps", each point having 3 (corner),
 * 5 (edge) or 8 (inside) neighbours. Read literally the heights would
 * depend on the datum (100 m of ground would rise by 100 eps m); here the
 * weights are normalised, so that a node becomes
 *   ((1 - eps) z + (1 + eps) sum of neighbours) / ((1 - eps) + (1 + eps) K)
 * and a constant or a plane (inside) stays as it is. One pass reads the
 * layer as it was before the pass. */
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

static void smooth_layer(const double *in, double *out, size_t nx, size_t ny, double eps) {
  double wc = 1 - eps, wn = 1 + eps;
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double sum = 0;
      int count = 0;
      for (int dj = -1; dj <= 1; dj++)
        for (int di = -1; di <= 1; di++) {
          if (!di && !dj) continue;
          if ((di < 0 && i == 0) || (di > 0 && i + 1 == nx) || (dj < 0 && j == 0) ||
              (dj > 0 && j + 1 == ny))
            continue;
          sum += in[(size_t)((ptrdiff_t)j + dj) * nx + (size_t)((ptrdiff_t)i + di)];
          count++;
        }
      out[j * nx + i] = (wc * in[j * nx + i] + wn * sum) / (wc + wn * count);
    }
}

int g2g_smooth(g2g_grid *g, double eps, int passes, g2g_diag *d) {
  if (!(eps >= 0 && eps < 1))
    return g2g_fail(d, "--smooth: eps %g is not in [0, 1)", eps);
  size_t n = g->nx * g->ny;
  double *tmp = malloc(n * sizeof *tmp);
  if (!tmp) return g2g_fail(d, "out of memory for smoothing");
  double *layers[3] = {g->z, g->dzdx, g->dzdy};
  for (int p = 0; p < passes; p++)
    for (int l = 0; l < 3; l++) {
      smooth_layer(layers[l], tmp, g->nx, g->ny, eps);
      memcpy(layers[l], tmp, n * sizeof *tmp);
    }
  free(tmp);
  return 0;
}
