/* A braked wheel at rest on soil (model.md §16, tyre_slip.c): the soil's
 * shear must not switch with the sign of a motion too small to bring a
 * fresh element onto the ground. A braked forwarder's bogie pitching by
 * micro-radians turns the wheel's tread back and forth; when the leading
 * edge of Janosi-Hanamoto's j = x |s| followed the sign of that speed, the
 * shear jumped from one end of the contact to the other each half cycle,
 * a force switching with the motion that kept the machine rocking (skog-sim
 * on soil over track 5 never settled: 60 s of relaxation, 1.2e-2 m/s left).
 *
 * - Held by a slip state (the tread pulled back 20 mm), the tread rocked by
 *   +-0.6 mm/s for one step each way: fx changes by less than 1 % of
 *   itself from one step to the next (it jumped by tens of per cent).
 * - Rolled back by more than one element's arc, the leading edge does
 *   move: fx then takes the rolled-back wheel's value, as a fresh contact
 *   started rolling back gives (the memory is not a lock). */
#include "test_soil_tyre.h"

#define LOAD 30e3 /* N */
#define DT 1e-3
#define ROLLED_TO 1.3 /* m: where the wheel stops */

static skog_tyre_output step_at(skog_tyre *t, skog_soil *s, double x, double zc, double v,
                                 double spin) {
  skog_wheel_state w = soil_wheel(x, zc, v, spin);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(skog_tyre_step_soil(t, s, &w, DT, &o), SKOG_OK);
  return o;
}

static skog_tyre_output step(skog_tyre *t, skog_soil *s, double zc, double v, double spin) {
  return step_at(t, s, ROLLED_TO, zc, v, spin);
}

/* The wheel pressed to LOAD at x = 1, rolled at that height to ROLLED_TO
 * (so that it stops in its rut against the unrolled soil ahead, the
 * contact no longer symmetric fore and aft), its tread then pulled back
 * 20 mm (the wheel centre still): the slip state that holds it, as a brake
 * on a slope leaves it. */
static double held_wheel(skog_tyre *t, skog_soil *s) {
  double zc = press_to(t, s, 1.0, LOAD);
  const double r = t->p.unloaded_radius, v = 0.3;
  for (double x = 1.0; x < ROLLED_TO; x += v * DT) step_at(t, s, x, zc, v, v / r);
  for (int k = 0; k < 1000; k++) step(t, s, zc, 0, -0.02 / r); /* 20 mm/s for 1 s */
  return zc;
}

static void rocking_tread_does_not_switch_shear(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "forest_till_assumed.soil");
  skog_tyre *t = tyre_file("tyres/forestry_600_55_26.5_100kPa.tir");
  const double zc = held_wheel(t, s), r = t->p.unloaded_radius;
  double prev = step(t, s, zc, 0, 0).fx, worst = 0;
  for (int k = 0; k < 40; k++) {
    double fx = step(t, s, zc, 0, (k & 1 ? 1 : -1) * 6e-4 / r).fx;
    double jump = fabs(fx - prev) / fabs(prev);
    if (jump > worst) worst = jump;
    prev = fx;
  }
  print_message("held at fx %.1f N; tread rocked +-0.6 mm/s: fx moves by at most %.3f %% a step\n",
                prev, 100 * worst);
  assert_true(fabs(prev) > 0.05 * LOAD); /* the slip state does hold it */
  assert_true(worst < 0.01);
  skog_tyre_free(t);
  skog_soil_free(s);
  skog_terrain_free(base);
}

static void rolled_back_an_arc_leads_from_behind(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "forest_till_assumed.soil");
  skog_tyre *t = tyre_file("tyres/forestry_600_55_26.5_100kPa.tir");
  const double r = t->p.unloaded_radius, arc = 2.0 * 3.14159265358979 * r / t->ne;
  /* the same history twice, one started forward and turned, one started
   * backward: after the turn the leading edge is behind in both */
  double fx[2];
  for (int m = 0; m < 2; m++) {
    const double zc = press_to(t, s, ROLLED_TO, LOAD);
    skog_tyre_reset(t);
    if (m == 0)
      for (int k = 0; k < 5; k++) step(t, s, zc, 0, 1e-3 / r); /* 5 um forward */
    /* back by three arcs at 10 mm/s */
    int n = (int)ceil(3 * arc / (0.01 * DT));
    for (int k = 0; k < n; k++) fx[m] = step(t, s, zc, 0, -0.01 / r).fx;
  }
  print_message("rolled back 3 arcs: fx %.1f N after a forward start, %.1f N from rest\n", fx[0],
                fx[1]);
  assert_true(fabs(fx[0] - fx[1]) <= 0.01 * fabs(fx[1]));
  skog_tyre_free(t);
  skog_soil_free(s);
  skog_terrain_free(base);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rocking_tread_does_not_switch_shear),
      cmocka_unit_test(rolled_back_an_arc_leads_from_behind),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
