/* geo2grid: a large scattered survey tile by tile (tiled.c), so that
 * memory holds the points, the grid and one tile at a time. */
#ifndef G2G_TILED_H
#define G2G_TILED_H

#include "g2g_pipeline.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Scattered surveys from this many points on go tile by tile (unless
 * g2g_options.tiles says otherwise). */
#define G2G_TILES_FROM 250000

typedef struct {
  size_t tiles, runs; /* tiles, and Qhull runs (a tile redone wider is two) */
  size_t uncertain;   /* tiles taken as their last, widest run left them */
  size_t triangles;   /* kept triangles (counted by the tile of their centroid) */
  size_t long_dropped;
  double spacing, max_edge; /* as g2g_result's */
  g2g_limit_stats limits;   /* near the nodes and the boundary only */
  g2g_fill_seg *segs;       /* the boundary, for the nodes outside */
  size_t nsegs;
} g2g_tiled_result;

/* Interpolates the survey m (local coordinates, no duplicates; its points
 * are reordered) onto g, allocated with every owner -1: nodes inside get
 * the tile's index as owner, those outside stay -1 (g->outside counts
 * them; g2g_fill_from(res->segs, ...) fills them). overshoot: the bound
 * (INFINITY: none). Uses o's max_edge, mu_default, progress. */
int g2g_tiled(g2g_mesh *m, const g2g_options *o, int method, double overshoot, g2g_grid *g,
              g2g_tiled_result *res, g2g_diag *d);
void g2g_tiled_result_free(g2g_tiled_result *r);

#ifdef __cplusplus
}
#endif
#endif
