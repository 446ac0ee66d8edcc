/* Shared by the tyre tests: the default tyre with a few keys changed,
 * terrains built from functions, and a wheel pressed or rolled over them. */
#ifndef SKOG_TEST_TYRE_UTIL_H
#define SKOG_TEST_TYRE_UTIL_H

#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "tyre_internal.h"

/* A key and a value for tyre_with. */
typedef struct {
  const char *key;
  double value;
} tyre_key;

/* The default tyre's parameter set with the given keys set. */
static inline skog_tyre_params *params_with(const tyre_key *keys, size_t n) {
  skog_tyre_params *p = NULL;
  skog_error err;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  for (size_t k = 0; k < n; k++)
    assert_skog_ok(skog_tyre_params_set(p, keys[k].key, keys[k].value, &err), &err);
  return p;
}

static inline skog_tyre *tyre_with(const tyre_key *keys, size_t n) {
  skog_tyre_params *p = params_with(keys, n);
  skog_tyre *t = NULL;
  skog_error err;
  assert_skog_ok(skog_tyre_create(p, &t, &err), &err);
  skog_tyre_params_free(p);
  return t;
}

static inline double param(const char *key) {
  skog_tyre_params *p = params_with(NULL, 0);
  double v = 0;
  assert_int_equal(skog_tyre_params_get(p, key, &v), SKOG_OK);
  skog_tyre_params_free(p);
  return v;
}

static inline skog_terrain *flat_plane(double mu) {
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, mu, &t, &err), &err);
  return t;
}

typedef double (*height_fn)(double x, double y, const void *ctx);

/* A grid of nx by ny nodes from (x0, y0) spaced h, heights from f, slopes
 * left to the library's differences. */
static inline skog_terrain *grid_of(height_fn f, const void *ctx, size_t nx, size_t ny,
                                    double x0, double y0, double h, double mu) {
  double *z = malloc(nx * ny * sizeof *z);
  assert_non_null(z);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) z[j * nx + i] = f(x0 + (double)i * h, y0 + (double)j * h, ctx);
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.x0 = x0, d.y0 = y0, d.dx = h, d.dy = h, d.z = z, d.mu_default = mu;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  free(z);
  return t;
}

/* A wheel at (x, y, z) with its axis along +y, at rest. */
static inline skog_wheel_state wheel_at(double x, double y, double z) {
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = x, w.centre[1] = y, w.centre[2] = z;
  return w;
}

/* One step of a fresh tyre state (reset first): the static force. */
static inline skog_tyre_output press(skog_tyre *t, const skog_terrain *g,
                                     const skog_wheel_state *w) {
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  skog_tyre_reset(t);
  assert_int_equal(skog_tyre_step(t, g, w, 1e-3, &o), SKOG_OK);
  return o;
}

/* Per-disc sums of the radial force from skog_tyre_elements. */
static inline void disc_loads(const skog_tyre *t, double *load, int nd) {
  size_t n = skog_tyre_element_count(t);
  skog_tyre_element *e = calloc(n, sizeof *e);
  assert_non_null(e);
  e[0].struct_size = sizeof *e;
  assert_int_equal(skog_tyre_elements(t, e, n), (int)n);
  for (int j = 0; j < nd; j++) load[j] = 0;
  for (size_t k = 0; k < n; k++) load[e[k].disc] += e[k].force;
  free(e);
}

#endif
