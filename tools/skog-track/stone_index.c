/* Stones sampled tile by tile (stone_index.h).
 *
 * Why the bytes are the reference's: skog_terrain_sample starts from the
 * ground's sample and takes, obstacle by obstacle in the order they were
 * added, a top strictly higher than the best so far. Its result is the
 * ground, or the first stone (in that order) reaching the highest top
 * when that top is above the ground. A tile's terrain holds, in the same
 * order, every stone whose box can reach one of its nodes (the others
 * leave a node alone: their box excludes it), over a plane far below
 * anything: its sample is that first highest stone, computed from the same
 * stone and the same x, y, so the same bits. A node is then the tile's
 * sample where it is above the ground's, else the ground's. Friction is
 * not taken from the stones: they have none of their own (mu 0), and the
 * grid's friction layer is the ground's. */
#include "stone_index.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* Nodes along a tile's side: at 2 cm, 0.64 m, about a stone's diameter;
 * smaller tiles repeat each stone in more terrains, larger ones make each
 * sample check more boxes. */
#define TILE_NODES 32
/* Below any ground a grid file holds. */
#define FAR_BELOW (-1e30)

typedef struct {
  size_t tx, ty;   /* tiles along x and y */
  double side;     /* a tile's side in metres */
  size_t *start;   /* tile k's stones are list[start[k] .. start[k + 1]) */
  uint32_t *list;  /* stone indices, ascending within a tile */
} tiles;

/* The tiles along one axis that a box from lo to hi may touch. */
static void tile_span(double lo, double hi, double side, size_t ntiles, size_t *first, size_t *last) {
  double top = (double)(ntiles - 1);
  *first = (size_t)fmin(fmax(floor(lo / side), 0.0), top);
  *last = (size_t)fmin(fmax(floor(hi / side), 0.0), top);
}

/* The tiles stone o may reach, i0..i1 along x and j0..j1 along y: its base
 * radius widened by a node's spacing, so that rounding never leaves a tile
 * out (a tile too many only costs a box check). */
static void stone_tiles(const tiles *t, const skog_obstacle *o, double cell, size_t span[4]) {
  double reach = o->size[0] * (1 + 1e-9) + cell;
  tile_span(o->centre[0] - reach, o->centre[0] + reach, t->side, t->tx, &span[0], &span[1]);
  tile_span(o->centre[1] - reach, o->centre[1] + reach, t->side, t->ty, &span[2], &span[3]);
}

static int bin_stones(const skog_obstacle *stones, size_t count, const stone_nodes *nodes, tiles *t) {
  t->tx = (nodes->nx + TILE_NODES - 1) / TILE_NODES;
  t->ty = (nodes->ny + TILE_NODES - 1) / TILE_NODES;
  t->side = TILE_NODES * nodes->cell;
  size_t n = t->tx * t->ty, span[4];
  t->start = calloc(n + 1, sizeof *t->start);
  size_t *next = malloc(n * sizeof *next);
  if (!t->start || !next) goto fail;
  for (size_t s = 0; s < count; s++) {
    stone_tiles(t, &stones[s], nodes->cell, span);
    for (size_t j = span[2]; j <= span[3]; j++)
      for (size_t i = span[0]; i <= span[1]; i++) t->start[j * t->tx + i + 1]++;
  }
  for (size_t k = 0; k < n; k++) t->start[k + 1] += t->start[k];
  t->list = malloc((t->start[n] ? t->start[n] : 1) * sizeof *t->list);
  if (!t->list) goto fail;
  for (size_t k = 0; k < n; k++) next[k] = t->start[k];
  for (size_t s = 0; s < count; s++) {
    stone_tiles(t, &stones[s], nodes->cell, span);
    for (size_t j = span[2]; j <= span[3]; j++)
      for (size_t i = span[0]; i <= span[1]; i++) t->list[next[j * t->tx + i]++] = (uint32_t)s;
  }
  free(next);
  return 0;
fail:
  free(next);
  return -1;
}

static int sample_tile(const skog_terrain *ground, const skog_obstacle *stones, const tiles *t, size_t ti, size_t tj,
                       stone_nodes *nodes, skog_error *err) {
  size_t k = tj * t->tx + ti;
  skog_terrain *tile = NULL;
  int rc = skog_terrain_create_plane(FAR_BELOW, 0, 0, 0, &tile, err);
  for (size_t m = t->start[k]; m < t->start[k + 1] && !rc; m++)
    rc = skog_terrain_add_obstacle(tile, &stones[t->list[m]], err);
  size_t i_end = (ti + 1) * TILE_NODES, j_end = (tj + 1) * TILE_NODES;
  if (i_end > nodes->nx) i_end = nodes->nx;
  if (j_end > nodes->ny) j_end = nodes->ny;
  for (size_t j = tj * TILE_NODES; j < j_end && !rc; j++)
    for (size_t i = ti * TILE_NODES; i < i_end; i++) {
      double x = (double)i * nodes->cell, y = (double)j * nodes->cell;
      skog_terrain_point g, s;
      skog_terrain_sample(ground, x, y, &g);
      skog_terrain_sample(tile, x, y, &s);
      const skog_terrain_point *p = s.z > g.z ? &s : &g;
      size_t n = j * nodes->nx + i;
      nodes->z[n] = p->z, nodes->dzdx[n] = p->dzdx, nodes->dzdy[n] = p->dzdy;
    }
  skog_terrain_free(tile);
  return rc;
}

int stones_sample_indexed(const skog_terrain *ground, const skog_obstacle *stones, size_t count,
                          stone_nodes *nodes, skog_error *err) {
  tiles t = {0};
  int rc = 0;
  if (bin_stones(stones, count, nodes, &t)) {
    err->code = rc = SKOG_ENOMEM;
    snprintf(err->message, sizeof err->message, "out of memory for the stones' tiles");
  }
  for (size_t tj = 0; tj < t.ty && !rc; tj++)
    for (size_t ti = 0; ti < t.tx && !rc; ti++) rc = sample_tile(ground, stones, &t, ti, tj, nodes, err);
  free(t.start), free(t.list);
  return rc;
}
