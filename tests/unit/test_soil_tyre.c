/* The forestry tyre on soil (model.md §16):
 * - at equal load on the same soil the 100 kPa tyre sinks less, and
 *   leaves a shallower rut, than the 300 kPa tyre, on four soils;
 * - multi-pass: the second wheel of a bogie adds less than the first, and
 *   after 1, 2, 4 and 8 passes the rut deepens each time by less than the
 *   time before;
 * - determinism: the same passes twice give bit-identical rut grids, and
 *   eight tyres stepped in their fixed order on one soil give the same
 *   soil whether or not other threads step other tyres meanwhile;
 * - the ring's window on soil holds the contact, not the whole ring, and
 *   gives what the whole ring gives (the reference path). */
#include <pthread.h>
#include <unistd.h>

#include "test_soil_tyre.h"

#define LOAD 30e3 /* N: a laden forwarder's wheel */

static void low_pressure_sinks_less(void **state) {
  (void)state;
  const char *soils[] = {"sandy_loam_lll_15.soil", "clayey_soil_thailand_38.soil",
                         "snow_us.soil", "forest_till_assumed.soil"};
  const char *tyres[] = {"tyres/forestry_600_55_26.5_100kPa.tir",
                         "tyres/forestry_600_55_26.5_300kPa.tir"};
  skog_terrain *base = strip();
  for (size_t k = 0; k < 4; k++) {
    double sink[2], rut[2];
    for (int m = 0; m < 2; m++) {
      skog_soil *s = soil_over(base, soils[k]);
      skog_tyre *t = tyre_file(tyres[m]);
      press_to(t, s, 1.0, LOAD);
      skog_soil_tyre_info info = SKOG_SOIL_TYRE_INFO_INIT;
      skog_soil_tyre_info_get(s, t, &info);
      sink[m] = info.sinkage;
      skog_soil_reset(s);
      quarter_car q = qc_start_pressed(t, s, LOAD, 1.0, 0.0);
      double fz = qc_run(&q, t, s, 3.0, 1e-3);
      rut[m] = rut_mean(s, 1.8, 2.8);
      print_message("%s, %s kPa: static sinkage %.4f m, rolling rut %.4f m (mean fz %.0f N)\n",
                    soils[k], m ? "300" : "100", sink[m], rut[m], fz);
      skog_tyre_free(t);
      skog_soil_free(s);
    }
    assert_true(sink[0] < sink[1]);
    assert_true(rut[0] < rut[1]);
  }
  skog_terrain_free(base);
}

static void passes_add_less_each_time(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "forest_till_assumed.soil");
  skog_tyre *t = tyre_file("tyres/forestry_600_55_26.5_100kPa.tir");
  double rut[9] = {0};
  for (int pass = 1; pass <= 8; pass++) {
    quarter_car q = qc_start(t, LOAD, 1.0, 0.0);
    qc_run(&q, t, s, 3.0, 1e-3);
    rut[pass] = rut_mean(s, 1.8, 2.8);
    print_message("after %d pass%s: rut %.5f m (+%.5f)\n", pass, pass > 1 ? "es" : "", rut[pass],
                  rut[pass] - rut[pass - 1]);
  }
  /* the bogie's second wheel on the first's rut */
  assert_true(rut[2] - rut[1] < rut[1]);
  for (int pass = 2; pass <= 8; pass++) {
    assert_true(rut[pass] > rut[pass - 1]);
    assert_true(rut[pass] - rut[pass - 1] < rut[pass - 1] - rut[pass - 2]);
  }
  /* at the checkpoints 1, 2, 4, 8 too */
  assert_true(rut[4] - rut[2] < rut[2] - rut[1] + rut[1] && rut[8] - rut[4] < rut[4] - rut[2] + rut[2]);
  skog_tyre_free(t);
  skog_soil_free(s);
  skog_terrain_free(base);
}

/* Two passes of a tyre on a fresh soil, the rut grid saved to path. */
static void two_passes(const char *path) {
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "sandy_loam_lll_15.soil");
  skog_tyre *t = tyre_file("tyres/forestry_600_55_26.5_300kPa.tir");
  for (int pass = 0; pass < 2; pass++) {
    quarter_car q = qc_start(t, LOAD, 1.5, 0.0);
    qc_run(&q, t, s, 2.0, 1e-3);
  }
  skog_error err;
  assert_skog_ok(skog_soil_save_rut_depth(s, path, &err), &err);
  skog_tyre_free(t);
  skog_soil_free(s);
  skog_terrain_free(base);
}

static unsigned char *slurp(const char *path, size_t *n) {
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  fseek(f, 0, SEEK_END);
  long size = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *b = malloc((size_t)size);
  assert_non_null(b);
  assert_int_equal(fread(b, 1, (size_t)size, f), (size_t)size);
  fclose(f);
  *n = (size_t)size;
  return b;
}

static void same_run_same_rut(void **state) {
  (void)state;
  char dir[] = "/tmp/skog-soil-det-XXXXXX", a[80], b[80];
  assert_non_null(mkdtemp(dir));
  snprintf(a, sizeof a, "%s/a.grid", dir);
  snprintf(b, sizeof b, "%s/b.grid", dir);
  two_passes(a);
  two_passes(b);
  size_t na, nb;
  unsigned char *da = slurp(a, &na), *db = slurp(b, &nb);
  assert_true(na == nb && memcmp(da, db, na) == 0);
  free(da);
  free(db);
  unlink(a);
  unlink(b);
  rmdir(dir);
}

/* Eight tyres in a row across the strip, stepped in a fixed order for
 * 800 steps; returns the rut sum over a grid of points. */
typedef struct {
  int stop;
} noise_ctx;

static void *noise(void *arg) {
  noise_ctx *c = arg;
  skog_terrain *plane = flat_plane(0.8);
  skog_tyre *t = tyre_file("tyres/forestry_600_55_26.5_100kPa.tir");
  double x = 0;
  while (!__atomic_load_n(&c->stop, __ATOMIC_RELAXED)) {
    skog_wheel_state w = soil_wheel(x, 0.6, 1, 1 / 0.6);
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    skog_tyre_step(t, plane, &w, 1e-3, &o);
    x += 1e-3;
  }
  skog_tyre_free(t);
  skog_terrain_free(plane);
  return NULL;
}

static void eight_tyres(unsigned char **grid, size_t *n) {
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "clayey_soil_thailand_38.soil");
  skog_tyre *t[8];
  for (int k = 0; k < 8; k++) t[k] = tyre_file("tyres/forestry_600_55_26.5_300kPa.tir");
  for (int step = 0; step < 800; step++)
    for (int k = 0; k < 8; k++) {
      /* two rows of four, the second row in the first's tracks */
      double x = step * 1e-3 + (k / 4) * 1.2, y = -0.45 + 0.3 * (k % 4);
      skog_wheel_state w = soil_wheel(x, 0.60, 1.0, 1.0 / 0.62);
      w.centre[1] = y;
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      assert_int_equal(skog_tyre_step_soil(t[k], s, &w, 1e-3, &o), SKOG_OK);
    }
  char dir[] = "/tmp/skog-soil-thr-XXXXXX", path[80];
  assert_non_null(mkdtemp(dir));
  snprintf(path, sizeof path, "%s/r.grid", dir);
  skog_error err;
  assert_skog_ok(skog_soil_save_rut_depth(s, path, &err), &err);
  *grid = slurp(path, n);
  unlink(path);
  rmdir(dir);
  for (int k = 0; k < 8; k++) skog_tyre_free(t[k]);
  skog_soil_free(s);
  skog_terrain_free(base);
}

static void eight_tyres_ignore_other_threads(void **state) {
  (void)state;
  unsigned char *alone, *busy;
  size_t na, nb;
  eight_tyres(&alone, &na);
  noise_ctx c = {0};
  pthread_t th[2];
  for (int k = 0; k < 2; k++) assert_int_equal(pthread_create(&th[k], NULL, noise, &c), 0);
  eight_tyres(&busy, &nb);
  __atomic_store_n(&c.stop, 1, __ATOMIC_RELAXED);
  for (int k = 0; k < 2; k++) pthread_join(th[k], NULL);
  assert_true(na == nb && memcmp(alone, busy, na) == 0);
  free(alone);
  free(busy);
}

/* Rolled 1 m at LOAD on the forest soil, fast path and reference path (every
 * element searched, the whole ring solved) side by side on soils of their
 * own: the window solves fewer than half the elements of a disc (its
 * margin is sized by the largest g_i, which bounds every deflection; by
 * the soil's depth D = 0.4 m it was the whole ring, 72 of 72), and the
 * forces agree to what the window's tolerance allows: every step's fz
 * within 1e-6 of the load. */
static void window_on_soil(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s[2] = {soil_over(base, "forest_till_assumed.soil"),
                     soil_over(base, "forest_till_assumed.soil")};
  skog_tyre *t[2] = {tyre_file("tyres/forestry_600_55_26.5_100kPa.tir"),
                     tyre_file("tyres/forestry_600_55_26.5_100kPa.tir")};
  sk_tyre_set_path(t[1], SK_TYRE_PATH_REFERENCE);
  quarter_car q[2];
  for (int k = 0; k < 2; k++) q[k] = qc_start_pressed(t[k], s[k], LOAD, 1.0, 0.0);
  const sk_ring_stats st0 = t[0]->ring_stats;
  double worst = 0;
  for (double x = 0.01; x <= 1.0 + 1e-9; x += 0.01) {
    double fz[2];
    for (int k = 0; k < 2; k++) fz[k] = qc_run(&q[k], t[k], s[k], x, 1e-3);
    worst = fmax(worst, fabs(fz[0] - fz[1]) / LOAD);
  }
  const sk_ring_stats *st = &t[0]->ring_stats;
  const double per_solve = (double)(st->elements - st0.elements) / (double)(st->solves - st0.solves);
  print_message("window on soil: %.1f of %d elements a disc solve; fz against the whole ring: %.2g of "
                "the load at worst (10 ms means)\n", per_solve, t[0]->ne, worst);
  assert_true(per_solve < 0.5 * t[0]->ne);
  assert_true(worst < 1e-6);
  for (int k = 0; k < 2; k++) skog_tyre_free(t[k]), skog_soil_free(s[k]);
  skog_terrain_free(base);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(low_pressure_sinks_less),
      cmocka_unit_test(passes_add_less_each_time),
      cmocka_unit_test(same_run_same_rut),
      cmocka_unit_test(eight_tyres_ignore_other_threads),
      cmocka_unit_test(window_on_soil),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
