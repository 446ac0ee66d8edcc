/* Many stones on a ground, sampled at every node without each sample
 * checking every stone: the nodes are cut into square tiles, and each tile
 * is sampled from a terrain holding only the stones whose box reaches it.
 * The reference it is tested against (skog-track --no-index) is one
 * terrain holding every stone, where each sample checks every stone's box:
 * minutes at 10^5 stones. Both give the same bytes (stone_index.c says
 * why). */
#ifndef SKOG_TRACK_STONE_INDEX_H
#define SKOG_TRACK_STONE_INDEX_H

#include <stddef.h>

#include "skog/skog.h"

typedef struct {
  size_t nx, ny; /* nodes along x and y; node (i, j) at (i cell, j cell) */
  double cell;
  double *z, *dzdx, *dzdy; /* nx * ny each, node (i, j) at j * nx + i */
} stone_nodes;

/* Fills the nodes with what skog_terrain_sample says of ground with the
 * stones added to it, in their order. Stones are paraboloids without
 * rotation (skog-track's). 0, or a library status and err filled. */
int stones_sample_indexed(const skog_terrain *ground, const skog_obstacle *stones, size_t count,
                          stone_nodes *nodes, skog_error *err);

#endif
