/* geo2grid: the whole conversion from a survey (in survey coordinates) to
 * grid layers in the chosen frame, and the text of its provenance. The
 * command line, the tests and the bench all run it. */
#ifndef G2G_PIPELINE_H
#define G2G_PIPELINE_H

#include "g2g.h"
#include "g2g_interp.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The grid's frame. Survey frame (track == 0): x = easting, y = northing.
 * Track frame: origin (oe, on) in survey coordinates, x axis at angle
 * (radians, counter-clockwise from easting), y to its left:
 *   x =  cos a (E - oe) + sin a (N - on),   y = -sin a (E - oe) + cos a (N - on). */
typedef struct {
  int track;
  double oe, on, angle;
  int crop; /* grid limited to [cx0, cx1] x [cy0, cy1] of the frame */
  double cx0, cx1, cy0, cy1;
} g2g_frame;

void g2g_frame_apply(const g2g_frame *f, double e, double n, double *x, double *y);
/* The frame in words, for the provenance. */
void g2g_frame_describe(const g2g_frame *f, char *buf, size_t size);

enum { G2G_OUTSIDE_NEAREST = 0, G2G_OUTSIDE_REFUSE = 1 };
enum { G2G_AUTO = 2 };

typedef struct {
  double cell;        /* grid spacing, dx = dy (m) */
  int method;         /* G2G_LINEAR, G2G_CLOUGH_TOCHER, or G2G_AUTO: linear on a
                       * mesh's own triangles, Clough-Tocher on Delaunay's */
  double overshoot;   /* the Clough-Tocher bound, a fraction of each triangle's
                       * height range; 0: G2G_OVERSHOOT, < 0: none allowed,
                       * INFINITY: unbounded (the first release's surface) */
  double max_edge;    /* Delaunay triangles with a longer edge are dropped;
                       * 0: G2G_MAX_EDGE_SPACINGS x the spacing, < 0: none */
  int outside;        /* G2G_OUTSIDE_* */
  double mu_default;  /* friction where none is given */
  double smooth_eps;  /* > 0: the report's smoothing */
  int smooth_passes;
  int delaunay;       /* triangulate mesh inputs anew */
  int tiles;          /* scattered surveys: 0 tile by tile from G2G_TILES_FROM
                       * points (tiled.c), 1 always, -1 never (the whole
                       * triangulation is kept, as --adams needs) */
  g2g_frame frame;
  g2g_progress_fn progress; /* (user, fraction of the stage); stage names below */
  void (*stage)(void *user, const char *name);
  void *user;
} g2g_options;

typedef struct {
  g2g_grid grid;       /* layers; node (i, j) at (x0 + i dx, y0 + j dy) of the frame */
  double x0, y0;
  g2g_mesh mesh;       /* the triangulated survey, in the frame, local to (x0, y0) */
  g2g_topology topo;
  double *gx, *gy;     /* vertex gradients (Clough-Tocher) */
  size_t points_in, duplicates;
  int triangulated;    /* 1: Delaunay here, 0: the input's own triangles */
  int method;          /* the method used (G2G_LINEAR or G2G_CLOUGH_TOCHER) */
  double spacing, max_edge; /* the survey's spacing; the edge limit (0: none) */
  size_t long_dropped; /* Delaunay triangles longer than max_edge */
  double overshoot;    /* the Clough-Tocher surface's bound, and what it took */
  g2g_limit_stats limits;
  size_t tiles, tile_runs; /* tile by tile: tiles and Qhull runs (0: the whole
                            * survey at once; mesh and topo then hold no triangles) */
  size_t tiled_triangles;
} g2g_result;

/* Runs it all. survey: points (and triangles of mesh inputs) in survey
 * coordinates; it is consumed (moved into the result). */
int g2g_run(g2g_mesh *survey, const g2g_options *o, g2g_result *r, g2g_diag *d);
void g2g_result_free(g2g_result *r);

/* Provenance text: what the grid came from and how (malloc'd). inputs:
 * one line describing the inputs; codes: the point codes' friction
 * ("" if none). */
char *g2g_provenance(const g2g_result *r, const g2g_options *o, const char *inputs,
                     const char *codes);

#ifdef __cplusplus
}
#endif
#endif
