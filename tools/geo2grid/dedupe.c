/* Points at the same plan position: Qhull cannot triangulate two of
 * them, and a survey that measured one point twice should not decide its
 * height by chance. The first is kept; a hash of positions rounded to tol
 * finds the others (points within tol of each other that round to
 * neighbouring cells are left alone: they are legal, if close, input). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

static uint64_t mix(int64_t a, int64_t b) {
  uint64_t h = (uint64_t)a * 0x9E3779B97F4A7C15ull ^ ((uint64_t)b + 0x632BE59BD9B4E019ull);
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 29);
}

#define AHEAD 16

static size_t slot_of(const g2g_point *p, double tol, size_t cap) {
  return (size_t)mix((int64_t)floor(p->x / tol), (int64_t)floor(p->y / tol)) & (cap - 1);
}

size_t g2g_dedupe(g2g_mesh *m, double tol) {
  size_t n = m->npts, cap = 64;
  while (cap < 2 * n) cap *= 2;
  uint32_t *slot = malloc(cap * sizeof *slot);
  uint32_t *map = malloc((n ? n : 1) * sizeof *map);
  if (!slot || !map) {
    free(slot);
    free(map);
    return (size_t)-1;
  }
  memset(slot, 0xff, cap * sizeof *slot);
  size_t kept = 0;
  /* The table is far larger than the caches: each point's slot is
   * worked out AHEAD points early and fetched while the others go in. */
  size_t ring[AHEAD];
  for (size_t i = 0; i < n && i < AHEAD; i++) ring[i] = slot_of(&m->pts[i], tol, cap);
  for (size_t i = 0; i < n; i++) {
    int64_t qx = (int64_t)floor(m->pts[i].x / tol), qy = (int64_t)floor(m->pts[i].y / tol);
    size_t h = ring[i % AHEAD];
    if (i + AHEAD < n) {
      ring[i % AHEAD] = slot_of(&m->pts[i + AHEAD], tol, cap);
      __builtin_prefetch(&slot[ring[i % AHEAD]]);
    }
    uint32_t found = UINT32_MAX;
    while (slot[h] != UINT32_MAX) {
      const g2g_point *p = &m->pts[slot[h]];
      if ((int64_t)floor(p->x / tol) == qx && (int64_t)floor(p->y / tol) == qy) {
        found = slot[h];
        break;
      }
      h = (h + 1) & (cap - 1);
    }
    if (found != UINT32_MAX) {
      map[i] = map[found];
      continue;
    }
    /* Kept points move down in place; the hash holds their old index,
     * which is still valid for reading since i >= kept. */
    slot[h] = (uint32_t)i;
    map[i] = (uint32_t)kept;
    kept++;
  }
  /* Compact: the hash refers to old indices, so copy only now. */
  size_t removed = n - kept;
  if (removed) {
    size_t o = 0;
    for (size_t i = 0; i < n; i++)
      if (map[i] == o) m->pts[o++] = m->pts[i]; /* kept: removed ones map lower */
    m->npts = kept;
    for (size_t t = 0; t < m->ntri; t++)
      for (int c = 0; c < 3; c++) m->tri[t][c] = map[m->tri[t][c]];
  }
  free(slot);
  free(map);
  return removed;
}
