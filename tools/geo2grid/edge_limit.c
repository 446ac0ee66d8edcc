/* Delaunay triangles that are not survey: the long, thin triangles that
 * the triangulation lays across the gaps of a non-convex survey and
 * along its hull. A triangle whose longest edge exceeds a limit is
 * dropped, and the nodes it held count as outside the survey.
 *
 * The default limit comes from the survey's own spacing, taken as the
 * upper quartile of the Delaunay edges' lengths: a survey shot in
 * clusters (a few points centimetres apart at each feature) has most of
 * its short edges inside the clusters, so a mean or a median, or the
 * points' nearest neighbours, would see the clusters and not the spacing
 * between them; the gaps' few long triangles stay above the quartile.
 * For uniform random points the quartile is about 1.5 mean spacings, and
 * an empty circle four times as wide, which a dropped interior triangle
 * needs, has a probability below 1e-10. */
#include <math.h>
#include <stdlib.h>

#include "g2g_interp.h"

/* At most this many points' distances are sorted (every k-th point). */
#define SPACING_SAMPLE 200000

static int cmp_float(const void *a, const void *b) {
  float x = *(const float *)a, y = *(const float *)b;
  return (x > y) - (x < y);
}

double g2g_survey_spacing(const g2g_mesh *m) {
  size_t step = m->ntri / (SPACING_SAMPLE / 3) + 1, n = 0;
  float *len = malloc((m->ntri / step + 1) * 3 * sizeof *len);
  if (!len) return -1;
  for (size_t t = 0; t < m->ntri; t += step)
    for (int c = 0; c < 3; c++) {
      const g2g_point *a = &m->pts[m->tri[t][c]], *b = &m->pts[m->tri[t][(c + 1) % 3]];
      len[n++] = (float)hypot(b->x - a->x, b->y - a->y);
    }
  double spacing = 0;
  if (n) {
    qsort(len, n, sizeof *len, cmp_float);
    spacing = len[(n - 1) * 3 / 4];
  }
  free(len);
  return spacing;
}

size_t g2g_drop_long_triangles(g2g_mesh *m, double max_edge) {
  size_t kept = 0;
  double lim2 = max_edge * max_edge;
  for (size_t t = 0; t < m->ntri; t++) {
    int ok = 1;
    for (int c = 0; c < 3 && ok; c++) {
      const g2g_point *a = &m->pts[m->tri[t][c]], *b = &m->pts[m->tri[t][(c + 1) % 3]];
      double dx = b->x - a->x, dy = b->y - a->y;
      ok = dx * dx + dy * dy <= lim2;
    }
    if (!ok) continue;
    m->tri[kept][0] = m->tri[t][0];
    m->tri[kept][1] = m->tri[t][1];
    m->tri[kept][2] = m->tri[t][2];
    if (m->tri_mu) m->tri_mu[kept] = m->tri_mu[t];
    kept++;
  }
  size_t dropped = m->ntri - kept;
  m->ntri = kept;
  return dropped;
}
