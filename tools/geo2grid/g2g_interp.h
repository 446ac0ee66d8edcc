/* geo2grid: from a triangulated survey to grid layers. The parts, in the
 * order the tool runs them:
 *   g2g_dedupe      points at the same plan position merged (the first kept)
 *   g2g_spatial_sort  points in Morton order, for the caches
 *   g2g_delaunay    Qhull's Delaunay triangulation of the plan positions
 *   g2g_topology    counter-clockwise triangles, their neighbours, and the
 *                   triangles around each vertex
 *   g2g_gradients   least-squares gradients at the vertices (Eigen)
 *   g2g_limit_gradients  gradients scaled down where a Clough-Tocher
 *                   patch would leave its triangle's data range
 *   g2g_rasterize   heights, slopes and friction at the grid nodes inside
 *                   the triangulation (linear or Clough-Tocher)
 *   g2g_fill        nodes outside it (nearest point of its boundary)
 *   g2g_smooth      the report's epsilon smoothing
 * All coordinates are local: the caller moves the survey so that the
 * grid's first node is at (0, 0), which keeps the arithmetic well away
 * from the rounding of survey coordinates of millions of metres. */
#ifndef G2G_INTERP_H
#define G2G_INTERP_H

#include <stddef.h>
#include <stdint.h>

#include "g2g.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Removes points whose plan positions agree within tol of an earlier
 * point (the first is kept, and triangles are remapped to it); returns
 * the number removed, or (size_t)-1 when out of memory. */
size_t g2g_dedupe(g2g_mesh *m, double tol);

/* Reorders the points along a Morton curve (triangles remapped) so that
 * neighbours are near in memory. -1 when out of memory. */
int g2g_spatial_sort(g2g_mesh *m);

/* Replaces m's triangles by the Delaunay triangulation of its points
 * (in tiles from 40000 points on). */
int g2g_delaunay(g2g_mesh *m, g2g_diag *d);
/* The same with the choice made: tiles 1 always in tiles (if they fit
 * together), 0 one Qhull run, -1 by size. Returns 1 when tiles were tried
 * and did not fit (the result is then one run's). topo (may be NULL):
 * when the tiles fitted, their check's connectivity is handed over here
 * (else topo->ntri is left 0), so that it is not built twice. */
typedef struct g2g_topology g2g_topology;
int g2g_delaunay_tiles(g2g_mesh *m, int tiles, g2g_topology *topo, g2g_diag *d);

/* Delaunay's triangles of n points (xy: x0 y0 x1 y1 ...) from one Qhull
 * run, malloc'd in *tri; -1 with the message in err on failure. */
int g2g_qhull_delaunay(double *xy, size_t n, uint32_t (**tri)[3], size_t *ntri, char *err,
                       size_t errsize);
/* The convex hull of m's points, counter-clockwise and closed (h[k-1] ==
 * h[0]), malloc'd; NULL when out of memory. */
g2g_point *g2g_convex_hull(const g2g_mesh *m, size_t *count);

/* The survey's spacing: the upper quartile of the lengths of m's
 * triangles' edges (-1: out of memory). */
double g2g_survey_spacing(const g2g_mesh *m);
/* The default longest edge of a Delaunay triangle, in spacings. */
#define G2G_MAX_EDGE_SPACINGS 4
/* Drops the triangles with an edge longer than max_edge; how many. */
size_t g2g_drop_long_triangles(g2g_mesh *m, double max_edge);

/* Triangles of a mesh and how they connect. Triangles are made
 * counter-clockwise; those with (almost) no plan area are dropped. */
struct g2g_topology {
  size_t ntri, nverts;
  uint32_t (*tri)[3];
  double *tri_mu;
  int32_t (*nbr)[3];  /* the triangle across the edge opposite vertex k, or -1 */
  size_t *vt_start;   /* triangles around vertex v: vt_list[vt_start[v] .. vt_start[v+1]) */
  uint32_t *vt_list;
  size_t dropped;     /* triangles with no plan area */
  unsigned char *linear; /* per triangle: 1 interpolated linearly whatever the
                          * method (set by g2g_limit_gradients); NULL: none */
};

int g2g_topology_build(const g2g_mesh *m, g2g_topology *t, g2g_diag *d);
void g2g_topology_free(g2g_topology *t);

/* Gradients at the vertices: a weighted least-squares cubic through each
 * vertex over its neighbours within two rings (a quadratic or a plane
 * where the cubic is ill-posed). need: only vertices with need[v] != 0
 * (NULL: all); the others, and vertices in no triangle, get 0. */
int g2g_gradients(const g2g_mesh *m, const g2g_topology *t, const unsigned char *need, double *gx,
                  double *gy, g2g_diag *d);

/* need[v] = 1 for the vertices of the triangles that can give a node of a
 * grid of nx x ny nodes spaced dx, dy from (0, 0) (their box holds one),
 * and of the triangles on the mesh's boundary (which fill the nodes
 * outside), and for their neighbours (whose gradients bound theirs);
 * 0 for the others. */
void g2g_needed_vertices(const g2g_mesh *m, const g2g_topology *t, size_t nx, size_t ny, double dx,
                         double dy, unsigned char *need);

enum { G2G_LINEAR = 0, G2G_CLOUGH_TOCHER = 1 };

/* How far a Clough-Tocher patch may leave the range of its triangle's
 * three heights, as a fraction of that range (docs/geo2grid.md). */
#define G2G_OVERSHOOT 0.75

typedef struct {
  size_t vertices; /* vertices whose gradient was scaled down */
  size_t limited;  /* cubic triangles with such a vertex */
  size_t linear;   /* triangles made linear (obtuse slivers) */
} g2g_limit_stats;

/* Scales the vertex gradients down (each by the smallest factor its
 * triangles allow) so that every Clough-Tocher patch stays within
 * [zmin - overshoot R, zmax + overshoot R] of its triangle's heights,
 * R = zmax - zmin; triangles that cannot are marked linear in t. */
int g2g_limit_gradients(const g2g_mesh *m, g2g_topology *t, double overshoot, double *gx,
                        double *gy, g2g_limit_stats *st, g2g_diag *d);
/* The same for the vertices with near[v] != 0 only (a tile's): the
 * triangles around them give factors, those with three such vertices are
 * checked and counted; the other vertices' gradients are left wrong. */
int g2g_limit_gradients_near(const g2g_mesh *m, g2g_topology *t, double overshoot, double *gx,
                             double *gy, const unsigned char *near, g2g_limit_stats *st,
                             g2g_diag *d);

/* One triangle's interpolant, ready to evaluate. */
typedef struct {
  double p2[2];       /* the third vertex, origin of the affine map */
  double a[2][2];     /* b0, b1 = a * (x - p2); b2 = 1 - b0 - b1 */
  double f[3];        /* vertex heights (linear) */
  double c[19];       /* Bezier ordinates of the Clough-Tocher split */
  int cubic;
} g2g_patch;

/* Sets a patch up from the triangle's vertices, heights and (for the cubic)
 * gradients. Returns -1 if the triangle has no area. */
int g2g_patch_init(g2g_patch *p, const double v[3][2], const double f[3], const double g[3][2],
                   int cubic);
/* Barycentric coordinates of (x, y). */
void g2g_patch_bary(const g2g_patch *p, double x, double y, double b[3]);
/* Value and gradient at the point of barycentric coordinates b. */
void g2g_patch_eval(const g2g_patch *p, const double b[3], double *z, double *zx, double *zy);

/* The patch of triangle t of the topology (its vertices' heights and, for
 * the cubic, gradients gx, gy). -1 if it has no area. */
int g2g_triangle_patch(const g2g_mesh *m, const g2g_topology *t, const double *gx,
                       const double *gy, int method, size_t tri, g2g_patch *p);
/* Friction at barycentric b of triangle tri (the rule of g2g_rasterize). */
double g2g_triangle_mu(const g2g_mesh *m, const g2g_topology *t, size_t tri, const double b[3],
                       double mu_default);
/* The rule itself: the triangle's own tri_mu if >= 0, else that of the
 * vertex with the largest b among those with vmu >= 0, else mu_default. */
double g2g_mu_rule(double tri_mu, const double vmu[3], const double b[3], double mu_default);

/* A node held by two triangles (on the edge or the vertex they share)
 * goes to the one whose vertices, each ordered by x then y and compared
 * in that order, come first: a rule of the geometry alone, so that the
 * tiles and the whole survey agree whatever the order of the triangles.
 * 1 if triangle (a0, a1, a2) comes before (b0, b1, b2). */
int g2g_triangle_before(const g2g_point *const a[3], const g2g_point *const b[3]);

/* The grid, in local coordinates: node (i, j) at (i*dx, j*dy), element
 * j*nx + i of each layer. */
typedef struct {
  size_t nx, ny;
  double dx, dy;
  double *z, *dzdx, *dzdy, *mu;
  int32_t *owner;    /* triangle that gave the node (tile by tile: the tile),
                      * -1: outside the mesh */
  size_t outside;    /* nodes outside the mesh */
} g2g_grid;

int g2g_grid_alloc(g2g_grid *g, size_t nx, size_t ny, double dx, double dy, g2g_diag *d);
void g2g_grid_free(g2g_grid *g);

/* progress(user, fraction) is called now and then if not NULL. */
typedef void (*g2g_progress_fn)(void *user, double fraction);

/* Interpolates inside the mesh; counts and marks the nodes outside. mu of
 * a node: its triangle's, else that of the triangle's vertex nearest to it
 * (its largest barycentric coordinate) among those that have one, else
 * mu_default. gx, gy: vertex gradients (only for the cubic). */
int g2g_rasterize(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
                  int method, double mu_default, g2g_grid *g, g2g_progress_fn progress,
                  void *user, g2g_diag *d);

/* Fills every node outside the mesh from the nearest point of the mesh's
 * boundary: the height there, and the gradient of that extension (the
 * along-edge part of the boundary gradient, or 0 in a corner's wedge). */
int g2g_fill(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
             int method, double mu_default, g2g_grid *g, g2g_diag *d);

/* One edge of the boundary with what the fill needs of its triangle, so
 * that the tiles can hand their part of the boundary over and free the
 * rest. */
typedef struct {
  double ax, ay, bx, by; /* the edge, from vertex (edge + 1) % 3 to (edge + 2) % 3 */
  int edge;              /* the vertex of the triangle opposite it */
  g2g_patch patch;       /* the triangle's surface */
  double tri_mu, vmu[3]; /* friction: the triangle's, its vertices' */
} g2g_fill_seg;

/* Edge c of triangle tri as a boundary segment. -1 if it has no area. */
int g2g_fill_segment(const g2g_mesh *m, const g2g_topology *t, const double *gx, const double *gy,
                     int method, size_t tri, int c, g2g_fill_seg *s);
/* g2g_fill from the segments. */
int g2g_fill_from(const g2g_fill_seg *s, size_t ns, double mu_default, g2g_grid *g, g2g_diag *d);

/* The report's smoothing (Fig. 32), passes times: each node's weight
 * 1 - eps and each of its 3, 5 or 8 neighbours' 1 + eps, normalised so
 * that a constant stays constant. Applied alike to z, dzdx and dzdy (the
 * filter is linear, so the slopes stay those of the smoothed heights
 * inside the grid). */
int g2g_smooth(g2g_grid *g, double eps, int passes, g2g_diag *d);

#ifdef __cplusplus
}
#endif
#endif
