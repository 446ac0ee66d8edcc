/* Survey points in the order of a Morton (Z-order) curve over their plan
 * positions. Surveys arrive in walking order, or in no order at all; the
 * connectivity, the gradient fits and the interpolation all touch each
 * vertex's neighbours, and with neighbours near each other in memory a
 * million points run several times faster. Triangles are remapped. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

/* The bits of v spread to the even positions. */
static uint64_t spread(uint32_t v) {
  uint64_t x = v;
  x = (x | x << 16) & 0x0000FFFF0000FFFFull;
  x = (x | x << 8) & 0x00FF00FF00FF00FFull;
  x = (x | x << 4) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | x << 2) & 0x3333333333333333ull;
  x = (x | x << 1) & 0x5555555555555555ull;
  return x;
}

typedef struct {
  uint64_t key;
  uint32_t index;
} sort_item;

static int cmp_item(const void *a, const void *b) {
  uint64_t x = ((const sort_item *)a)->key, y = ((const sort_item *)b)->key;
  return (x > y) - (x < y);
}

int g2g_spatial_sort(g2g_mesh *m) {
  size_t n = m->npts;
  if (n < 2) return 0;
  double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
  for (size_t k = 0; k < n; k++) {
    lx = fmin(lx, m->pts[k].x);
    hx = fmax(hx, m->pts[k].x);
    ly = fmin(ly, m->pts[k].y);
    hy = fmax(hy, m->pts[k].y);
  }
  double span = fmax(hx - lx, hy - ly);
  double scale = span > 0 ? 4294967295.0 / span : 0;
  sort_item *it = malloc(n * sizeof *it);
  g2g_point *moved = malloc(n * sizeof *moved);
  uint32_t *where = malloc(n * sizeof *where);
  if (!it || !moved || !where) {
    free(it);
    free(moved);
    free(where);
    return -1;
  }
  for (size_t k = 0; k < n; k++) {
    uint32_t qx = (uint32_t)((m->pts[k].x - lx) * scale), qy = (uint32_t)((m->pts[k].y - ly) * scale);
    it[k].key = spread(qx) | spread(qy) << 1;
    it[k].index = (uint32_t)k;
  }
  qsort(it, n, sizeof *it, cmp_item);
  for (size_t k = 0; k < n; k++) {
    moved[k] = m->pts[it[k].index];
    where[it[k].index] = (uint32_t)k;
  }
  memcpy(m->pts, moved, n * sizeof *moved);
  for (size_t t = 0; t < m->ntri; t++)
    for (int c = 0; c < 3; c++) m->tri[t][c] = where[m->tri[t][c]];
  free(it);
  free(moved);
  free(where);
  return 0;
}
