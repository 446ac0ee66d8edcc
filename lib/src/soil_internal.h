/* Private: the soil object shared by soil.c (create, free, reset, stats),
 * soil_tiles.c (the sparse node state), soil_node.c (a node's law and its
 * update under a loaded element), soil_file.c (sinkage queries and the
 * saved grids) and soil_step.c (the step in series with a tyre). The model
 * is model.md §16; docs/soil.md describes what is implemented. */
#ifndef SK_SOIL_INTERNAL_H
#define SK_SOIL_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "skog/soil.h"
#include "soil_params.h"

/* One grid node's memory: the largest total sinkage it has carried and the
 * plastic sinkage that stays (both below the undisturbed surface, m), and
 * z_max^n, so that the next deepening's compaction work needs one power
 * (Z^n) rather than two. An untouched node is all zero. */
typedef struct {
  double z_max, z_p, zn_max;
} sk_soil_node;

/* Nodes are stored in square tiles allocated on first touch and found by
 * an open-addressing hash of the tile's coordinates, so that the memory is
 * proportional to the nodes touched, never to the grid. */
#define SK_SOIL_TILE 16 /* nodes per tile side */
typedef struct {
  size_t ti, tj; /* tile column and row */
  sk_soil_node node[SK_SOIL_TILE * SK_SOIL_TILE];
} sk_soil_tile;

typedef struct {
  sk_soil_tile **slot; /* cap entries, NULL = empty */
  size_t cap, count;   /* cap a power of two (or 0), count tiles */
  size_t touched;      /* nodes whose z_max has become > 0 */
} sk_soil_tiles;

/* The last tile looked up, so that the nodes of one contact patch (which
 * lie in a tile or two) skip the hash: valid while no tile is freed (one
 * press or one law pass; tiles never move when the table grows). */
typedef struct {
  size_t ti, tj;
  sk_soil_tile *tile; /* NULL with valid: that tile does not exist (finds only) */
  int valid;
} sk_soil_cursor;
#define SK_SOIL_CURSOR_INIT {0, 0, NULL, 0}

/* sk_soil_tiles_get_at's quick case, inline for the nodes of a patch: the
 * node (i, j) if the cursor's tile holds it, else NULL (then call
 * sk_soil_tiles_get_at). */
static inline sk_soil_node *sk_soil_cursor_node(const sk_soil_cursor *c, size_t i, size_t j) {
  if (c->tile && c->ti == i / SK_SOIL_TILE && c->tj == j / SK_SOIL_TILE)
    return &c->tile->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE];
  return NULL;
}

/* sk_soil_tiles_find_at's quick case, inline: 1 with *node (NULL: that
 * tile does not exist) if the cursor knows the tile of (i, j), else 0. */
static inline int sk_soil_cursor_find(const sk_soil_cursor *c, size_t i, size_t j,
                                      const sk_soil_node **node) {
  if (!(c->valid && c->ti == i / SK_SOIL_TILE && c->tj == j / SK_SOIL_TILE)) return 0;
  *node = c->tile ? &c->tile->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE] : NULL;
  return 1;
}

/* The node (i, j), or NULL if never touched. */
const sk_soil_node *sk_soil_tiles_find(const sk_soil_tiles *s, size_t i, size_t j);
/* The node (i, j), its tile allocated on first touch; NULL when out of memory. */
sk_soil_node *sk_soil_tiles_get(sk_soil_tiles *s, size_t i, size_t j);
/* The same through a cursor (c NULL: the hash every time, the reference). */
const sk_soil_node *sk_soil_tiles_find_at(const sk_soil_tiles *s, sk_soil_cursor *c, size_t i,
                                          size_t j);
sk_soil_node *sk_soil_tiles_get_at(sk_soil_tiles *s, sk_soil_cursor *c, size_t i, size_t j);
void sk_soil_tiles_clear(sk_soil_tiles *s);
size_t sk_soil_tiles_bytes(const sk_soil_tiles *s);
/* Calls fn on every touched tile (in no particular order). */
void sk_soil_tiles_each(const sk_soil_tiles *s, void (*fn)(void *user, const sk_soil_tile *),
                        void *user);

/* A loaded node of a tyre's last step: its total sinkage then. */
typedef struct {
  size_t i, j;
  double z;
} sk_soil_load;

/* A node that a step on the soil will press (soil_step.c): its total
 * sinkage Z; and, found when the step began (on the fast path), Z^n if Z
 * passed the node's largest sinkage then (else 0), and the node itself if
 * its tile existed then (else NULL: the press allocates it). A node's
 * largest sinkage only grows, so Z^n is there whenever the press needs
 * it; tiles never move, and only a reset frees them. */
typedef struct sk_soil_press {
  size_t i, j;
  double z, zn;
  sk_soil_node *node;
} sk_soil_press;

/* What the soil keeps per tyre that stepped on it (keyed by its address). */
typedef struct {
  const void *tyre;
  skog_soil_tyre_info info;
  sk_soil_load *load; /* the nodes under its last step */
  size_t nload, load_cap;
} sk_soil_record;

struct skog_soil {
  skog_soil_params p;
  const skog_terrain *base;
  size_t nx, ny;
  double x0, y0, dx, dy;
  sk_soil_tiles tiles;
  sk_soil_record *rec;
  size_t nrec, rec_cap;
  double work; /* J: all tyres */
  double rut_max;
  unsigned long resets; /* counted, so that a commit knows its begin's nodes are gone */
  /* 1: the reference path (a hash lookup for every node, each power
   * computed on its own), which the fast one is tested against
   * (tests/unit/test_soil_fast.c); set by sk_soil_set_reference */
  int reference;
};

void sk_soil_set_reference(skog_soil *s, int on);

/* --- soil_node.c ------------------------------------------------------------ */

/* The Bekker modulus k_c/b + k_phi for a contact of width b (m, > 0). */
double sk_soil_modulus(const skog_soil *s, double b);

/* The nearest node to (x, y): 1 with (*i, *j), 0 off the grid. */
int sk_soil_nearest_node(const skog_soil *s, double x, double y, size_t *i, size_t *j);

/* The law at (x, y) for modulus K: the largest sinkage there (bilinear
 * between the nodes, as the profiles that pressed them were), its pressure
 * on the virgin curve of K, the plastic sinkage z_max - p_max / k_u (>= 0)
 * and the reloading slope (k_u, steeper where a shallow sinkage would
 * spring back whole). 0 off the grid (rigid ground there). */
int sk_soil_law_at(const skog_soil *s, double x, double y, double K, double *z_max,
                   double *p_max, double *z_p, double *k_u);
/* The same through a cursor (NULL: none), for the candidates of one step. */
int sk_soil_law_at_cursor(const skog_soil *s, sk_soil_cursor *c, double x, double y, double K,
                          double *z_max, double *p_max, double *z_p, double *k_u);

/* One loaded element of a disc, for sk_soil_disc_loads: its ground point
 * and its total sinkage Z there. */
typedef struct {
  double x, y, z;
  double along; /* filled by sk_soil_disc_loads */
} sk_soil_point;

/* The nodes a disc's loaded elements (m of them, any order) press: every
 * node in the disc's strip (half-width hl across the unit horizontal
 * heading h) between the first and last element (plus hs, half an
 * element's arc, at each end), with the sinkage of the disc's profile at
 * the node, linear between neighbouring elements (or, on a grid coarser
 * than the disc, the deepest element's nearest node), appended to the
 * list *load of *n (room for *cap, grown with realloc). Only reads the
 * soil; sorts pts. SKOG_ENOMEM. */
int sk_soil_disc_loads(const skog_soil *s, sk_soil_point *pts, int m, const double h[2], double hs,
                       double hl, sk_soil_press **load, size_t *n, size_t *cap);

/* The nodes pressed in order: each takes its sinkage as its largest if it
 * is larger, and the plastic sinkage that leaves; the compaction work
 * (virgin loading, J) is added to *work. SKOG_ENOMEM when a tile cannot
 * be had. */
int sk_soil_press_loads(skog_soil *s, double K, const sk_soil_press *load, size_t n, double *work);

/* Both for one disc, its loads recorded in rec (NULL: not recorded). */
int sk_soil_press_disc(skog_soil *s, sk_soil_record *rec, double K, sk_soil_point *pts, int m,
                       const double h[2], double hs, double hl, double *work);

/* --- soil.c ------------------------------------------------------------------- */

/* The record of tyre (created if new); NULL when out of memory. */
sk_soil_record *sk_soil_record_of(skog_soil *s, const void *tyre);
/* The n nodes pressed kept in rec (after those it has if append, else in
 * their place). SKOG_ENOMEM. */
int sk_soil_record_loads(sk_soil_record *rec, const sk_soil_press *load, size_t n, int append);
const sk_soil_record *sk_soil_record_find(const skog_soil *s, const void *tyre);

#endif
