/* The tile-by-tile pipeline (tiled.c) against the whole-survey one
 * (pipeline.c), which stays the reference: the same survey through both
 * must give the same grid to rounding, inside the survey and outside it
 * (the fill from the boundary the tiles handed over), for the
 * Clough-Tocher and the linear surface, on
 *   - the bench's survey of the stone field (points on the field's edges,
 *     so the hull has collinear points),
 *   - uniform random points with none on the bounding box (the hull has
 *     slivers, the nodes beside the box are outside),
 *   - a clustered survey with gaps (the edge limit drops triangles inside,
 *     so the boundary has holes).
 * The edge limit is the reference's (its spacing comes from a sample of
 * its triangles, the tiles' from a sample of tiles: they are compared on
 * their own, within 5 %).
 *
 * Tolerances: heights 1e-8 m and slopes 1e-6 (the gradient fits sum the
 * same neighbours in another order, and in the clusters, with points a
 * few centimetres apart, their conditioning turns that rounding into up
 * to 1e-9 m; elsewhere the differences are 1e-13 m), friction exactly,
 * and the same nodes inside. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#include "g2g.h"
#include "g2g_interp.h"
#include "g2g_pipeline.h"
#include "g2g_tiled.h"
#include "stone_field.h"

#define Z_TOL 1e-8
#define SLOPE_TOL 1e-6

static void copy_mesh(const g2g_mesh *a, g2g_mesh *b) {
  g2g_mesh_init(b);
  for (size_t k = 0; k < a->npts; k++)
    assert_int_equal(g2g_mesh_add_point(b, a->pts[k].x, a->pts[k].y, a->pts[k].z, a->pts[k].mu), 0);
}

/* Runs both and compares; returns the largest height difference. */
static double compare(const g2g_mesh *survey, int method, double cell, const double crop[4],
                      const char *what) {
  g2g_options o;
  memset(&o, 0, sizeof o);
  o.cell = cell;
  o.method = method;
  o.mu_default = 0.8;
  if (crop) {
    o.frame.crop = 1;
    o.frame.cx0 = crop[0];
    o.frame.cx1 = crop[1];
    o.frame.cy0 = crop[2];
    o.frame.cy1 = crop[3];
  }
  g2g_mesh a, b;
  copy_mesh(survey, &a);
  copy_mesh(survey, &b);
  g2g_diag d;
  memset(&d, 0, sizeof d);
  d.quiet = 1;
  g2g_result whole, tiled;
  o.tiles = -1;
  int rc = g2g_run(&a, &o, &whole, &d);
  if (rc) fprintf(stderr, "%s: %s\n", what, d.error);
  assert_int_equal(rc, 0);
  assert_int_equal(whole.tiles, 0);
  double spacing = whole.spacing;
  o.tiles = 1;
  o.max_edge = whole.max_edge > 0 ? whole.max_edge : -1;
  rc = g2g_run(&b, &o, &tiled, &d);
  if (rc) fprintf(stderr, "%s: %s\n", what, d.error);
  assert_int_equal(rc, 0);
  assert_true(tiled.tiles > 1);
  /* The tiles' own estimate of the spacing. */
  g2g_mesh c;
  copy_mesh(survey, &c);
  g2g_result est;
  o.max_edge = 0;
  assert_int_equal(g2g_run(&c, &o, &est, &d), 0);
  assert_true(fabs(est.spacing - spacing) <= 0.05 * spacing);

  assert_int_equal(whole.grid.nx, tiled.grid.nx);
  assert_int_equal(whole.grid.ny, tiled.grid.ny);
  size_t n = whole.grid.nx * whole.grid.ny, inside = 0;
  double dz = 0, ds = 0;
  for (size_t k = 0; k < n; k++) {
    assert_int_equal(whole.grid.owner[k] >= 0, tiled.grid.owner[k] >= 0);
    inside += whole.grid.owner[k] >= 0;
    dz = fmax(dz, fabs(whole.grid.z[k] - tiled.grid.z[k]));
    ds = fmax(ds, fabs(whole.grid.dzdx[k] - tiled.grid.dzdx[k]));
    ds = fmax(ds, fabs(whole.grid.dzdy[k] - tiled.grid.dzdy[k]));
    assert_true(whole.grid.mu[k] == tiled.grid.mu[k]);
  }
  printf("%s, %s: %zu points in %zu tiles (%zu runs), %zu of %zu nodes inside, %zu dropped / %zu; "
         "spacing %.5g (tiles' estimate %.5g); largest differences %.2g m, slope %.2g\n",
         what, method == G2G_LINEAR ? "linear" : "Clough-Tocher", tiled.mesh.npts, tiled.tiles,
         tiled.tile_runs, inside, n, whole.long_dropped, tiled.long_dropped, spacing, est.spacing,
         dz, ds);
  assert_true(dz <= Z_TOL);
  assert_true(ds <= SLOPE_TOL);
  g2g_result_free(&whole);
  g2g_result_free(&tiled);
  g2g_result_free(&est);
  return dz;
}

static void test_stone_field_bench_survey(void **state) {
  (void)state;
  sf_field f;
  sf_make(&f, 7, 25, 5, 20);
  g2g_mesh m;
  g2g_mesh_init(&m);
  assert_int_equal(sf_random(&f, 11, 60000, &m), 0);
  const double crop[4] = {0, 25, 0, 5};
  compare(&m, G2G_CLOUGH_TOCHER, 0.02, crop, "stone field");
  compare(&m, G2G_LINEAR, 0.02, crop, "stone field");
  g2g_mesh_free(&m);
}

static void test_uniform_none_on_the_box(void **state) {
  (void)state;
  unsigned long long s = 12345;
  g2g_mesh m;
  g2g_mesh_init(&m);
  for (int k = 0; k < 50000; k++) {
    double x = 0.01 + 39.98 * sf_rand(&s), y = 0.01 + 9.98 * sf_rand(&s);
    assert_int_equal(g2g_mesh_add_point(&m, x, y, 0.3 * sin(x) * cos(1.7 * y) + 0.05 * sf_rand(&s), -1), 0);
  }
  const double crop[4] = {0, 40, 0, 10};
  compare(&m, G2G_CLOUGH_TOCHER, 0.05, crop, "uniform, none on the box");
  compare(&m, G2G_LINEAR, 0.05, crop, "uniform, none on the box");
  g2g_mesh_free(&m);
}

static void test_clustered_with_gaps(void **state) {
  (void)state;
  unsigned long long s = 777;
  g2g_mesh m;
  g2g_mesh_init(&m);
  /* Clusters of points a few centimetres apart, with friction on some,
   * and a sparse background: wide gaps between the clusters. */
  for (int c = 0; c < 300; c++) {
    double cx = 60 * sf_rand(&s), cy = 20 * sf_rand(&s), r = 0.3 + 0.7 * sf_rand(&s);
    int np = 50 + (int)(250 * sf_rand(&s));
    double mu = c % 3 == 0 ? 0.5 + 0.1 * (c % 4) : -1;
    for (int k = 0; k < np; k++) {
      double a = 6.283185307179586 * sf_rand(&s), q = r * sqrt(sf_rand(&s));
      double x = cx + q * cos(a), y = cy + q * sin(a);
      assert_int_equal(g2g_mesh_add_point(&m, x, y, 0.2 * sin(0.5 * x) + 0.4 * (r - q), mu), 0);
    }
  }
  for (int k = 0; k < 2000; k++) {
    double x = 60 * sf_rand(&s), y = 20 * sf_rand(&s);
    assert_int_equal(g2g_mesh_add_point(&m, x, y, 0.2 * sin(0.5 * x), -1), 0);
  }
  compare(&m, G2G_CLOUGH_TOCHER, 0.1, NULL, "clustered");
  compare(&m, G2G_LINEAR, 0.1, NULL, "clustered");
  g2g_mesh_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_stone_field_bench_survey),
      cmocka_unit_test(test_uniform_none_on_the_box),
      cmocka_unit_test(test_clustered_with_gaps),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
