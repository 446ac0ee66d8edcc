/* skog-rig static's equilibrium (tools/skog-rig/rig_kinsol.c): KINSOL's
 * Newton against a closed form on a one-disc linear tyre, and against
 * bisection on the same force-deflection curve of the shipped tyre on flat
 * ground, a step and a cleat. */
#include "test_util.h"

#include <string.h>

#include "rig_kinsol.h"
#include "rig_press.h"

#ifndef RIG_TYRE_DIR
#define RIG_TYRE_DIR "tyres"
#endif

static skog_tyre_params *shipped(void) {
  skog_error err = {0, ""};
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_load(RIG_TYRE_DIR "/forestry_600_55_26.5_100kPa.tir", &p, &err), &err);
  return p;
}

static skog_terrain *ground(int kind, double offset) {
  skog_error err = {0, ""};
  skog_terrain *t = NULL;
  rig_ground g = {kind, RIG_GROUND_DEFAULT_HEIGHT, offset, 0.8};
  assert_skog_ok(rig_ground_build(&g, &t, &err), &err);
  return t;
}

/* One disc, no crown, linear springs, no coupling: below 2 r0 (1 - cos 5 deg)
 * only the element pointing down touches and fz = k1 delta; with it and
 * its two neighbours, fz = k1 (3 delta - 2 r0 (1 - cos 5 deg)) (each
 * neighbour pushes k1 d along its own direction; its vertical part is
 * k1 (r0 cos 5 deg - h)). */
static void test_closed_form(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  const char *keys[] = {"SHOULDER_DROP", "DISCS", "REFERENCE_DISCS", "K1", "K2", "K_INTERRADIAL"};
  const double vals[] = {0, 1, 1, 1e6, 0, 0};
  for (int k = 0; k < 6; k++) assert_skog_ok(skog_tyre_params_set(p, keys[k], vals[k], &err), &err);
  double r0;
  skog_tyre_params_get(p, "UNLOADED_RADIUS", &r0);
  skog_terrain *flat = ground(RIG_GROUND_FLAT, 0);
  rig_press press;
  assert_skog_ok(rig_press_init(&press, p, flat, 0, 0, &err), &err);
  assert_near(press.z_touch, r0, 1e-12); /* first contact: the element straight down */
  const double c5 = cos(5 * 3.14159265358979323846 / 180);
  struct { double load, delta; } cases[] = {
      {1000, 1e-3},                                  /* one element */
      {2000, 2e-3},
      {5000, (5000 / 1e6 + 2 * r0 * (1 - c5)) / 3},  /* three elements */
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    double d;
    rig_equilibrium_info info;
    assert_skog_ok(rig_equilibrium(&press, cases[k].load, &d, &info, &err), &err);
    assert_int_equal(info.kinsol, 1); /* smooth there: Newton converges */
    /* 1e-12 m: KINSOL's residual tolerance 1e-11 of the load over the
     * stiffness (1e6 to 3e6 N/m) is under 1e-13 m; the rest is rounding */
    assert_near(d, cases[k].delta, 1e-12);
    assert_true(info.iterations <= 10);
  }
  rig_press_free(&press);
  skog_terrain_free(flat);
  skog_tyre_params_free(p);
}

/* KINSOL and bisection on the shipped tyre: the same deflection wherever
 * Newton converges; where it does not, the load is inside a step of the
 * curve (an element entering contact adds its neighbour's interradial
 * term at once) and the bisection brackets the step. */
static void agree_on(int kind, double offset, int min_kinsol) {
  skog_error err = {0, ""};
  skog_tyre_params *p = shipped();
  skog_terrain *t = ground(kind, offset);
  rig_press press;
  assert_skog_ok(rig_press_init(&press, p, t, kind == RIG_GROUND_FLAT ? 0 : RIG_GROUND_DEFAULT_HEIGHT, 0, &err), &err);
  int converged = 0, n = 0;
  double worst = 0;
  for (double load = 2500; load <= 60000; load += 2500, n++) {
    double dk, db, gap, f_lo, f_hi;
    rig_equilibrium_info info;
    assert_skog_ok(rig_equilibrium(&press, load, &dk, &info, &err), &err);
    assert_skog_ok(rig_press_bisect(&press, load, 1e-10, &db, &gap, &err), &err);
    if (info.kinsol) {
      converged++;
      /* 1e-9 m: bisection to 1e-10 m plus its interpolation, KINSOL to a
       * force residual of 1e-11 of the load */
      assert_near(dk, db, 1e-9);
      worst = fmax(worst, fabs(dk - db));
      double fz;
      assert_skog_ok(rig_press_force(&press, dk, &fz, NULL, &err), &err);
      assert_near(fz, load, 1e-9 * load);
      assert_near(gap, 0, 0);
    } else {
      /* in a step: below it the tyre carries less, above it more */
      assert_true(gap > 0);
      assert_skog_ok(rig_press_force(&press, db - 1e-8, &f_lo, NULL, &err), &err);
      assert_skog_ok(rig_press_force(&press, db + 1e-8, &f_hi, NULL, &err), &err);
      assert_true(f_lo < load && load <= f_hi);
      assert_near(dk, db, 0); /* the answer is the bisection's */
    }
  }
  print_message("%s: KINSOL converged at %d of %d loads, max |KINSOL - bisection| %.3g m\n",
                rig_ground_name(kind), converged, n, worst);
  assert_true(converged >= min_kinsol);
  rig_press_free(&press);
  skog_terrain_free(t);
  skog_tyre_params_free(p);
}

/* The minimum counts: what the shipped tyre gives (flat 21, cleat 21,
 * step 19 of 24), less a margin for a retuned tyre; most loads must be
 * KINSOL's, or the comparison would test bisection against itself. */
static void test_flat(void **state) { (void)state; agree_on(RIG_GROUND_FLAT, 0, 18); }
static void test_cleat(void **state) { (void)state; agree_on(RIG_GROUND_CLEAT, 0, 18); }
static void test_step(void **state) { (void)state; agree_on(RIG_GROUND_STEP, 0.1, 12); }

/* Loads the tyre cannot carry, and nonsense loads, are errors. */
static void test_out_of_range(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_tyre_params *p = shipped();
  skog_terrain *t = ground(RIG_GROUND_FLAT, 0);
  rig_press press;
  assert_skog_ok(rig_press_init(&press, p, t, 0, 0, &err), &err);
  double d;
  rig_equilibrium_info info;
  assert_int_equal(rig_equilibrium(&press, 1e9, &d, &info, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "more than the tyre carries"));
  assert_int_equal(rig_equilibrium(&press, -5, &d, &info, &err), SKOG_ERANGE);
  assert_int_equal(rig_equilibrium(&press, NAN, &d, &info, &err), SKOG_ERANGE);
  rig_press_free(&press);
  skog_terrain_free(t);
  skog_tyre_params_free(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_closed_form),
      cmocka_unit_test(test_flat),
      cmocka_unit_test(test_cleat),
      cmocka_unit_test(test_step),
      cmocka_unit_test(test_out_of_range),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
