/* geo2grid: a table of named points (Geodimeter point and station
 * numbers), so that a job can look up station and reference coordinates
 * that an area file or an earlier block gave, and duplicates are found. */
#ifndef G2G_NAMES_H
#define G2G_NAMES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  const char *name; /* NUL-terminated copy owned by the table */
  double x, y, z;   /* easting, northing, elevation */
  int has_z;
  const char *file; /* the input that defined it (the caller keeps it alive) */
  size_t line;
  size_t index; /* index of its point in the survey, or (size_t)-1 if it is not a terrain point */
} g2g_named;

typedef struct {
  g2g_named *slots; /* open addressing; name == NULL: empty */
  size_t cap, count;
} g2g_names;

void g2g_names_init(g2g_names *t);
void g2g_names_free(g2g_names *t);
/* The entry named [s, s+n), or NULL. */
g2g_named *g2g_names_find(const g2g_names *t, const char *s, size_t n);
/* Adds a new, zeroed entry named [s, s+n) (which must not exist yet);
 * NULL when out of memory. */
g2g_named *g2g_names_add(g2g_names *t, const char *s, size_t n);

#ifdef __cplusplus
}
#endif
#endif
