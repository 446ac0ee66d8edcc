/* The conversion, stage by stage: frame, grid extent, local coordinates,
 * merged duplicates, triangles (Qhull's Delaunay, or the input's own),
 * connectivity, vertex gradients, interpolation onto the nodes, the nodes
 * outside, smoothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_pipeline.h"
#include "g2g_tiled.h"
#include "skog/version.h"

/* Points closer than this in plan are one point (far below any survey's
 * precision, far above the rounding of coordinates of millions of metres). */
#define G2G_SAME_POINT 1e-6

#define G2G_STR2(x) #x
#define G2G_STR(x) G2G_STR2(x)

#include <time.h>

/* G2G_TIMINGS in the environment: each stage's start on stderr, in
 * seconds of the process's CPU and wall time (for the bench). */
static void stage(const g2g_options *o, const char *name) {
  if (getenv("G2G_TIMINGS")) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    fprintf(stderr, "g2g timing: %.3f s wall, %.3f s cpu: %s\n", (double)t.tv_sec + 1e-9 * (double)t.tv_nsec,
            (double)clock() / CLOCKS_PER_SEC, name);
  }
  if (o->stage) o->stage(o->user, name);
}

/* Node range along one axis: from lo (rounded up to a multiple of cell
 * unless exact) to at most hi. */
static int axis_nodes(double lo, double hi, double cell, int exact, double *origin, size_t *n,
                      const char *axis, g2g_diag *d) {
  double o = exact ? lo : ceil(lo / cell - 1e-9) * cell + 0.0; /* + 0.0: no -0 */
  double count = floor((hi - o) / cell + 1e-9) + 1;
  if (!(count >= 2))
    return g2g_fail(d, "the grid spans less than two nodes along %s (%.4f to %.4f m at %g m)",
                    axis, lo, hi, cell);
  if (count > (double)(1u << 28))
    return g2g_fail(d, "%.0f nodes along %s are too many (a coarser --cell?)", count, axis);
  *origin = o;
  *n = (size_t)count;
  return 0;
}

void g2g_result_free(g2g_result *r) {
  g2g_grid_free(&r->grid);
  g2g_mesh_free(&r->mesh);
  g2g_topology_free(&r->topo);
  free(r->gx);
  free(r->gy);
  memset(r, 0, sizeof *r);
}

/* The edge limit on Delaunay's triangles (the connectivity handed over
 * by the tiles is rebuilt when some go). */
static int drop_long(g2g_mesh *m, const g2g_options *o, g2g_result *r, g2g_diag *d) {
  if (o->max_edge < 0) return 0;
  r->spacing = g2g_survey_spacing(m);
  if (r->spacing < 0) return g2g_fail(d, "out of memory");
  r->max_edge = o->max_edge > 0 ? o->max_edge : G2G_MAX_EDGE_SPACINGS * r->spacing;
  if (!(r->max_edge > 0)) {
    r->max_edge = 0;
    return 0;
  }
  r->long_dropped = g2g_drop_long_triangles(m, r->max_edge);
  if (r->long_dropped && r->topo.ntri) g2g_topology_free(&r->topo);
  if (!m->ntri)
    return g2g_fail(d, "every triangle has an edge longer than --max-edge %g m", r->max_edge);
  return 0;
}

static int outside_refused(const g2g_options *o, const g2g_result *r, g2g_diag *d) {
  if (!r->grid.outside || o->outside != G2G_OUTSIDE_REFUSE) return 0;
  return g2g_fail(d,
                  "%zu of %zu grid nodes lie outside the surveyed area; --crop inside "
                  "it, or --outside nearest to fill them",
                  r->grid.outside, r->grid.nx * r->grid.ny);
}

static int finish(const g2g_options *o, g2g_result *r, g2g_diag *d) {
  if (o->smooth_eps > 0 && o->smooth_passes > 0 &&
      g2g_smooth(&r->grid, o->smooth_eps, o->smooth_passes, d))
    return -1;
  stage(o, "done");
  return 0;
}

/* A large scattered survey tile by tile (tiled.c): the same grid, with
 * memory for the points, the grid and a tile at a time. */
static int run_tiled(g2g_mesh *m, const g2g_options *o, g2g_result *r, size_t nx, size_t ny,
                     g2g_diag *d) {
  r->triangulated = 1;
  m->ntri = 0;
  r->method = o->method == G2G_AUTO ? G2G_CLOUGH_TOCHER : o->method;
  double overshoot = INFINITY;
  if (r->method == G2G_CLOUGH_TOCHER) {
    r->overshoot = o->overshoot > 0 ? o->overshoot : o->overshoot < 0 ? 0 : G2G_OVERSHOOT;
    overshoot = r->overshoot;
  }
  if (g2g_grid_alloc(&r->grid, nx, ny, o->cell, o->cell, d)) return -1;
  stage(o, "triangulating (Qhull) and interpolating, tile by tile");
  g2g_tiled_result tr;
  int rc = g2g_tiled(m, o, r->method, overshoot, &r->grid, &tr, d);
  if (!rc) {
    r->tiles = tr.tiles;
    r->tile_runs = tr.runs;
    r->tiled_triangles = tr.triangles;
    r->long_dropped = tr.long_dropped;
    r->spacing = tr.spacing;
    r->max_edge = tr.max_edge;
    r->limits = tr.limits;
    if (tr.uncertain)
      g2g_warn(d, "%zu of %zu tiles were taken as their widest run left them, not certified "
               "against the whole survey's triangulation", tr.uncertain, tr.tiles);
    if (!tr.triangles)
      rc = g2g_fail(d, r->max_edge > 0 ? "every triangle has an edge longer than --max-edge %g m"
                                       : "no triangle has a plan area (%g)", r->max_edge);
  }
  if (!rc) rc = outside_refused(o, r, d);
  if (!rc && r->grid.outside) {
    stage(o, "filling nodes outside the survey");
    rc = g2g_fill_from(tr.segs, tr.nsegs, o->mu_default, &r->grid, d);
  }
  g2g_tiled_result_free(&tr);
  return rc ? -1 : finish(o, r, d);
}

int g2g_run(g2g_mesh *survey, const g2g_options *o, g2g_result *r, g2g_diag *d) {
  memset(r, 0, sizeof *r);
  r->mesh = *survey;
  g2g_mesh_init(survey);
  g2g_mesh *m = &r->mesh;
  r->points_in = m->npts;
  if (m->npts < 3) return g2g_fail(d, "%zu points: a surface needs at least 3", m->npts);
  if (!(o->cell > 0 && isfinite(o->cell)))
    return g2g_fail(d, "--cell: %g is not a positive spacing", o->cell);

  double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
  for (size_t k = 0; k < m->npts; k++) {
    g2g_point *p = &m->pts[k];
    g2g_frame_apply(&o->frame, p->x, p->y, &p->x, &p->y);
    lx = fmin(lx, p->x);
    hx = fmax(hx, p->x);
    ly = fmin(ly, p->y);
    hy = fmax(hy, p->y);
  }
  const g2g_frame *f = &o->frame;
  size_t nx, ny;
  if (f->crop) {
    if (!(f->cx1 > f->cx0 && f->cy1 > f->cy0))
      return g2g_fail(d, "--crop: x %g..%g, y %g..%g is empty", f->cx0, f->cx1, f->cy0,
                      f->cy1);
    if (axis_nodes(f->cx0, f->cx1, o->cell, 1, &r->x0, &nx, "x", d) ||
        axis_nodes(f->cy0, f->cy1, o->cell, 1, &r->y0, &ny, "y", d))
      return -1;
  } else if (axis_nodes(lx, hx, o->cell, 0, &r->x0, &nx, "x", d) ||
             axis_nodes(ly, hy, o->cell, 0, &r->y0, &ny, "y", d)) {
    return -1;
  }
  for (size_t k = 0; k < m->npts; k++) {
    m->pts[k].x -= r->x0;
    m->pts[k].y -= r->y0;
  }

  stage(o, "merging duplicates");
  size_t dup = g2g_dedupe(m, G2G_SAME_POINT);
  if (dup == (size_t)-1) return g2g_fail(d, "out of memory");
  r->duplicates = dup;
  if (dup)
    g2g_warn(d, "%zu points at the plan position of an earlier point were merged into it (the first kept)",
             dup);
  if ((m->ntri == 0 || o->delaunay) &&
      (o->tiles > 0 || (o->tiles == 0 && m->npts >= G2G_TILES_FROM)))
    return run_tiled(m, o, r, nx, ny, d);
  if (g2g_spatial_sort(m)) return g2g_fail(d, "out of memory");
  r->triangulated = m->ntri == 0 || o->delaunay;
  if (r->triangulated) {
    stage(o, "triangulating (Qhull)");
    m->ntri = 0;
    if (g2g_delaunay_tiles(m, -1, &r->topo, d) < 0) return -1;
    if (drop_long(m, o, r, d)) return -1;
  }
  r->method = o->method == G2G_AUTO ? (r->triangulated ? G2G_CLOUGH_TOCHER : G2G_LINEAR) : o->method;
  stage(o, "connecting triangles");
  if (!r->topo.ntri && g2g_topology_build(m, &r->topo, d)) return -1;
  if (r->topo.dropped)
    g2g_warn(d, "%zu triangles with no plan area (vertical or degenerate) were left out",
             r->topo.dropped);
  if (!r->topo.ntri) return g2g_fail(d, "no triangle has a plan area");
  if (r->method == G2G_CLOUGH_TOCHER) {
    stage(o, "estimating gradients");
    r->gx = malloc(m->npts * sizeof *r->gx);
    r->gy = malloc(m->npts * sizeof *r->gy);
    unsigned char *need = malloc(m->npts ? m->npts : 1);
    if (!r->gx || !r->gy || !need) {
      free(need);
      return g2g_fail(d, "out of memory for the gradients");
    }
    /* Only vertices whose triangles give a node (all of them on a grid
     * as fine as the survey; a fraction on a coarse one). */
    g2g_needed_vertices(m, &r->topo, nx, ny, o->cell, o->cell, need);
    int rc = g2g_gradients(m, &r->topo, need, r->gx, r->gy, d);
    free(need);
    if (rc) return -1;
    stage(o, "bounding the surface");
    r->overshoot = o->overshoot > 0 ? o->overshoot : o->overshoot < 0 ? 0 : G2G_OVERSHOOT;
    if (!isinf(r->overshoot) &&
        g2g_limit_gradients(m, &r->topo, r->overshoot, r->gx, r->gy, &r->limits, d))
      return -1;
  }
  if (g2g_grid_alloc(&r->grid, nx, ny, o->cell, o->cell, d)) return -1;
  stage(o, "interpolating");
  if (g2g_rasterize(m, &r->topo, r->gx, r->gy, r->method, o->mu_default, &r->grid, o->progress,
                    o->user, d))
    return -1;
  if (outside_refused(o, r, d)) return -1;
  if (r->grid.outside) {
    stage(o, "filling nodes outside the survey");
    if (g2g_fill(m, &r->topo, r->gx, r->gy, r->method, o->mu_default, &r->grid, d)) return -1;
  }
  return finish(o, r, d);
}

char *g2g_provenance(const g2g_result *r, const g2g_options *o, const char *inputs,
                     const char *codes) {
  char frame[512];
  g2g_frame_describe(&o->frame, frame, sizeof frame);
  char method[256];
  if (r->method == G2G_CLOUGH_TOCHER)
    snprintf(method, sizeof method,
             "Clough-Tocher (C1 cubic; vertex gradients by least squares), within %g of each "
             "triangle's height range beyond it; gradients limited at %zu vertices (%zu "
             "triangles), %zu slivers linear%s",
             r->overshoot, r->limits.vertices, r->limits.limited, r->limits.linear,
             r->tiles ? " (counted near the nodes, tile by tile)" : "");
  else
    snprintf(method, sizeof method, "linear on triangles%s",
             o->method == G2G_AUTO ? " (a mesh's own facets: the default)" : "");
  char tris[256];
  if (!r->triangulated)
    snprintf(tris, sizeof tris, "the input's own");
  else {
    char how[96] = "Delaunay, Qhull";
    if (r->tiles)
      snprintf(how, sizeof how, "Delaunay, Qhull, tile by tile: %zu tiles in %zu runs", r->tiles,
               r->tile_runs);
    if (r->max_edge > 0)
      snprintf(tris, sizeof tris, "%s; %zu with an edge over %.6g m dropped (%s; survey spacing %.6g m)",
               how, r->long_dropped, r->max_edge, o->max_edge > 0 ? "--max-edge" : "the default, "
               G2G_STR(G2G_MAX_EDGE_SPACINGS) " spacings", r->spacing);
    else
      snprintf(tris, sizeof tris, "%s; no edge limit", how);
  }
  char smooth[96] = "none";
  if (o->smooth_eps > 0 && o->smooth_passes > 0)
    snprintf(smooth, sizeof smooth, "epsilon %g, %d pass%s (report Fig. 32, normalised)",
             o->smooth_eps, o->smooth_passes, o->smooth_passes == 1 ? "" : "es");
  const char *fmt =
      "geo2grid " SKOG_VERSION_STRING "\n"
      "inputs: %s\n"
      "points: %zu read, %zu merged as duplicates, %zu used\n"
      "triangles: %zu (%s)\n"
      "interpolation: %s\n"
      "frame: %s\n"
      "grid: %zu x %zu nodes, spacing %g m, first node at x %.4f, y %.4f\n"
      "outside: %zu nodes outside the surveyed area%s\n"
      "smoothing: %s\n"
      "friction: default %g%s%s\n";
  const char *out_rule = r->grid.outside ? ", filled from the nearest boundary point" : "";
  size_t used = r->mesh.npts, ntri = r->tiles ? r->tiled_triangles : r->topo.ntri;
  int n = snprintf(NULL, 0, fmt, inputs, r->points_in, r->duplicates, used, ntri,
                   tris, method, frame,
                   r->grid.nx, r->grid.ny, o->cell, r->x0, r->y0, r->grid.outside, out_rule, smooth,
                   o->mu_default, *codes ? "; point codes " : "", codes);
  if (n < 0) return NULL;
  char *s = malloc((size_t)n + 1);
  if (s)
    snprintf(s, (size_t)n + 1, fmt, inputs, r->points_in, r->duplicates, used, ntri,
             tris, method, frame, r->grid.nx,
             r->grid.ny, o->cell, r->x0, r->y0, r->grid.outside, out_rule, smooth, o->mu_default,
             *codes ? "; point codes " : "", codes);
  return s;
}
