/* The soil's node state, sparse (soil_internal.h): 16 x 16 node tiles,
 * allocated on first touch, in an open-addressing hash table of tile
 * coordinates that doubles when half full. A 100 m x 100 m site at 2 cm
 * has 25 M nodes; a forwarder's tracks touch a few per cent of them. */
#include <stdlib.h>
#include <string.h>

#include "soil_internal.h"

static size_t slot_of(size_t ti, size_t tj, size_t cap) {
  uint64_t h = (uint64_t)ti * 0x9E3779B97F4A7C15ull ^ ((uint64_t)tj + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 29;
  return (size_t)(h & (uint64_t)(cap - 1));
}

static sk_soil_tile *find_tile(const sk_soil_tiles *s, size_t ti, size_t tj) {
  if (s->cap == 0) return NULL;
  for (size_t k = slot_of(ti, tj, s->cap);; k = (k + 1) & (s->cap - 1)) {
    sk_soil_tile *t = s->slot[k];
    if (!t) return NULL;
    if (t->ti == ti && t->tj == tj) return t;
  }
}

const sk_soil_node *sk_soil_tiles_find(const sk_soil_tiles *s, size_t i, size_t j) {
  const sk_soil_tile *t = find_tile(s, i / SK_SOIL_TILE, j / SK_SOIL_TILE);
  return t ? &t->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE] : NULL;
}

const sk_soil_node *sk_soil_tiles_find_at(const sk_soil_tiles *s, sk_soil_cursor *c, size_t i,
                                          size_t j) {
  if (!c) return sk_soil_tiles_find(s, i, j);
  size_t ti = i / SK_SOIL_TILE, tj = j / SK_SOIL_TILE;
  if (!c->valid || c->ti != ti || c->tj != tj) {
    c->tile = find_tile(s, ti, tj);
    c->ti = ti, c->tj = tj, c->valid = 1;
  }
  return c->tile ? &c->tile->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE] : NULL;
}

static int grow(sk_soil_tiles *s) {
  size_t cap = s->cap ? 2 * s->cap : 64;
  sk_soil_tile **slot = calloc(cap, sizeof *slot);
  if (!slot) return 0;
  for (size_t k = 0; k < s->cap; k++) {
    sk_soil_tile *t = s->slot[k];
    if (!t) continue;
    size_t m = slot_of(t->ti, t->tj, cap);
    while (slot[m]) m = (m + 1) & (cap - 1);
    slot[m] = t;
  }
  free(s->slot);
  s->slot = slot;
  s->cap = cap;
  return 1;
}

/* The tile (ti, tj), allocated on first touch; NULL when out of memory. */
static sk_soil_tile *get_tile(sk_soil_tiles *s, size_t ti, size_t tj) {
  sk_soil_tile *t = find_tile(s, ti, tj);
  if (t) return t;
  if (2 * (s->count + 1) > s->cap && !grow(s)) return NULL;
  t = calloc(1, sizeof *t);
  if (!t) return NULL;
  t->ti = ti, t->tj = tj;
  size_t k = slot_of(ti, tj, s->cap);
  while (s->slot[k]) k = (k + 1) & (s->cap - 1);
  s->slot[k] = t;
  s->count++;
  return t;
}

sk_soil_node *sk_soil_tiles_get(sk_soil_tiles *s, size_t i, size_t j) {
  sk_soil_tile *t = get_tile(s, i / SK_SOIL_TILE, j / SK_SOIL_TILE);
  return t ? &t->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE] : NULL;
}

sk_soil_node *sk_soil_tiles_get_at(sk_soil_tiles *s, sk_soil_cursor *c, size_t i, size_t j) {
  if (!c) return sk_soil_tiles_get(s, i, j);
  size_t ti = i / SK_SOIL_TILE, tj = j / SK_SOIL_TILE;
  if (!c->valid || !c->tile || c->ti != ti || c->tj != tj) {
    sk_soil_tile *t = get_tile(s, ti, tj);
    if (!t) return NULL;
    c->tile = t, c->ti = ti, c->tj = tj, c->valid = 1;
  }
  return &c->tile->node[(j % SK_SOIL_TILE) * SK_SOIL_TILE + i % SK_SOIL_TILE];
}

void sk_soil_tiles_clear(sk_soil_tiles *s) {
  for (size_t k = 0; k < s->cap; k++) free(s->slot[k]);
  free(s->slot);
  memset(s, 0, sizeof *s);
}

size_t sk_soil_tiles_bytes(const sk_soil_tiles *s) {
  return s->count * sizeof(sk_soil_tile) + s->cap * sizeof(sk_soil_tile *);
}

void sk_soil_tiles_each(const sk_soil_tiles *s, void (*fn)(void *user, const sk_soil_tile *),
                        void *user) {
  for (size_t k = 0; k < s->cap; k++)
    if (s->slot[k]) fn(user, s->slot[k]);
}
