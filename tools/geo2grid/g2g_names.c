/* The named-point table: open addressing with FNV-1a hashing. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_names.h"

static uint64_t hash(const char *s, size_t n) {
  uint64_t h = 1469598103934665603ull;
  for (size_t k = 0; k < n; k++) {
    h ^= (unsigned char)s[k];
    h *= 1099511628211ull;
  }
  return h;
}

void g2g_names_init(g2g_names *t) { memset(t, 0, sizeof *t); }

void g2g_names_free(g2g_names *t) {
  for (size_t k = 0; k < t->cap; k++) free((char *)t->slots[k].name);
  free(t->slots);
  g2g_names_init(t);
}

static g2g_named *slot_for(const g2g_named *slots, size_t cap, const char *s, size_t n) {
  size_t k = (size_t)hash(s, n) & (cap - 1);
  for (;;) {
    const g2g_named *e = &slots[k];
    if (!e->name || (strlen(e->name) == n && memcmp(e->name, s, n) == 0)) return (g2g_named *)e;
    k = (k + 1) & (cap - 1);
  }
}

/* A name is the C string it is stored as: a NUL inside the n bytes (a
 * damaged file can have one) ends it. Otherwise "A" and "A\0B" would be two
 * entries that the rehash, which only has the stored strings, puts in one
 * slot, losing one (fuzz_geo2grid_geodimeter found the leak). */
static size_t key_length(const char *s, size_t n) {
  const char *nul = memchr(s, '\0', n);
  return nul ? (size_t)(nul - s) : n;
}

g2g_named *g2g_names_find(const g2g_names *t, const char *s, size_t n) {
  if (!t->cap) return NULL;
  n = key_length(s, n);
  g2g_named *e = slot_for(t->slots, t->cap, s, n);
  return e->name ? e : NULL;
}

g2g_named *g2g_names_add(g2g_names *t, const char *s, size_t n) {
  n = key_length(s, n);
  if (2 * (t->count + 1) > t->cap) { /* keep the load at most one half */
    size_t cap = t->cap ? 2 * t->cap : 64;
    g2g_named *slots = calloc(cap, sizeof *slots);
    if (!slots) return NULL;
    for (size_t k = 0; k < t->cap; k++)
      if (t->slots[k].name) {
        const char *nm = t->slots[k].name;
        *slot_for(slots, cap, nm, strlen(nm)) = t->slots[k];
      }
    free(t->slots);
    t->slots = slots;
    t->cap = cap;
  }
  char *copy = malloc(n + 1);
  if (!copy) return NULL;
  memcpy(copy, s, n);
  copy[n] = '\0';
  g2g_named *e = slot_for(t->slots, t->cap, s, n);
  memset(e, 0, sizeof *e);
  e->name = copy;
  e->index = (size_t)-1;
  t->count++;
  return e;
}
