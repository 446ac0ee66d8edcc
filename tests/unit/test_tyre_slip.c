/* Slip and friction: pure longitudinal slip gives (13)-(14), pure lateral
 * slip (29), combined slip Weber's friction cake (30), in the curves
 * themselves and in the tyre's forces at a steady state. */
#include "test_tyre_util.h"

/* mu(s)/mu0 of (14) written out here, independently of tyre_slip.c. */
static double mu14(double a, double b, double s) {
  double m = 1 - a * fabs(s) - exp(-b * fabs(s));
  return (m > 0 ? m : 0) * (s < 0 ? -1 : 1);
}

static void the_curves_of_14_and_29(void **state) {
  (void)state;
  const double a = param("SLIP_A"), b = param("SLIP_B"), K = param("LATERAL_K");
  for (int k = -200; k <= 200; k++) {
    double s = 0.01 * k;
    assert_near(sk_mu_longitudinal(a, b, s), mu14(a, b, s), 1e-15);
    assert_near(sk_mu_longitudinal(a, b, -s), -sk_mu_longitudinal(a, b, s), 0); /* odd */
    assert_near(sk_mu_lateral(K, s), 1 - exp(-K * fabs(s)), 1e-15);
  }
  /* The peak of (14) sits where d/ds (1 - a s - exp(-b s)) = 0. */
  double s_peak, peak = sk_mu_longitudinal_peak(a, b, &s_peak);
  assert_near(s_peak, log(b / a) / b, 1e-15);
  assert_near(peak, mu14(a, b, s_peak), 1e-15);
  for (int k = 1; k <= 1000; k++) assert_true(sk_mu_longitudinal(a, b, 0.002 * k) <= peak);
}

static void the_friction_cake(void **state) {
  (void)state;
  const double a = param("SLIP_A"), b = param("SLIP_B"), K = param("LATERAL_K");
  unsigned long seed = 7;
  for (int k = 0; k < 20000; k++) {
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    double s = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * 3;
    seed = seed * 6364136223846793005UL + 1442695040888963407UL;
    double alpha = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * 3;
    if (k % 4 == 0) alpha = 0;
    if (k % 4 == 1) s = 0;
    double cx, cy, R = sk_friction_cake(a, b, K, s, alpha, &cx, &cy);
    double kappa = hypot(s, alpha);
    /* (30): along (s, -alpha), i.e. opposite to the sliding velocity of
     * the tread on the ground (-s, alpha), with |F| = R. */
    assert_near(cx * alpha + cy * s, 0, 1e-14);
    assert_true(cx * s - cy * alpha >= 0);
    assert_near(hypot(cx, cy), R, 1e-14);
    /* The resultant blends the two curves, so it never exceeds the larger
     * of them at that kappa, nor the larger peak (1, the limit of (29)). */
    double larger = fmax(fabs(sk_mu_longitudinal(a, b, kappa)), sk_mu_lateral(K, kappa));
    assert_true(R <= larger + 1e-15);
    assert_true(R <= 1.0);
    /* Pure slips give the pure curves exactly. */
    if (alpha == 0) {
      assert_near(cx, mu14(a, b, s), 1e-15);
      assert_near(cy, 0, 0);
    }
    if (s == 0) {
      assert_near(cy, -(alpha < 0 ? -1 : 1) * (1 - exp(-K * fabs(alpha))), 1e-15);
      assert_near(cx, 0, 0);
    }
  }
}

/* The default tyre without crown drop (every disc then rolls on the same
 * radius and sees the same slip), 5 cm into a level plane of mu 0.8,
 * moving at velocity v with spin w until its slip states are steady. */
static skog_tyre_output steady(skog_tyre *t, const skog_terrain *g, double vx, double vy,
                               double spin) {
  skog_wheel_state w = wheel_at(0, 0, param("UNLOADED_RADIUS") - 0.05);
  w.velocity[0] = vx, w.velocity[1] = vy, w.angular_velocity[1] = spin;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  skog_tyre_reset(t);
  /* Backward Euler: each 1 s step shrinks the distance to the steady state
   * by 1 + dt V_ref/sigma (about 4): 40 steps leave ~1e-24 of it. */
  for (int k = 0; k < 40; k++) assert_int_equal(skog_tyre_step(t, g, &w, 1.0, &o), SKOG_OK);
  return o;
}

static double rolling_radius(skog_tyre *t, const skog_terrain *g) {
  return steady(t, g, 1, 0, 1 / 0.62).rolling_radius;
}

static void pure_longitudinal_slip_reproduces_13_14(void **state) {
  (void)state;
  const tyre_key keys[] = {{"SHOULDER_DROP", 0}};
  skog_tyre *t = tyre_with(keys, 1);
  skog_terrain *g = flat_plane(0.8);
  const double a = param("SLIP_A"), b = param("SLIP_B"), mu0 = 0.8 * param("MU_SCALE");
  const double rr = rolling_radius(t, g), v = 1.0;
  const double slips[] = {-1.0, -0.6, -0.25, -0.08, -0.01, 0.0, 0.01, 0.08, 0.25, 0.6, 0.95};
  for (size_t k = 0; k < sizeof slips / sizeof slips[0]; k++) {
    double s = slips[k];
    /* s = (V - v) / max(|V|, |v|): traction V = v / (1 - s), braking V = v (1 + s). */
    double V = s > 0 ? v / (1 - s) : v * (1 + s);
    skog_tyre_output o = steady(t, g, v, 0, V / rr);
    print_message("s %+.2f: slip_ratio %+.6f, Fx/Fz %+.6f, mu(s) %+.6f\n", s, o.slip_ratio,
                  o.fx / o.fz, mu0 * mu14(a, b, s));
    assert_near(o.slip_ratio, s, 1e-12);
    assert_near(o.fx, mu0 * mu14(a, b, s) * o.fz, 1e-9 * o.fz); /* (13) */
    assert_near(o.fy, 0, 1e-9 * o.fz);
    assert_near(o.slip_angle, 0, 1e-15);
    assert_true(o.fz > 20000);
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void pure_lateral_slip_reproduces_29(void **state) {
  (void)state;
  const tyre_key keys[] = {{"SHOULDER_DROP", 0}};
  skog_tyre *t = tyre_with(keys, 1);
  skog_terrain *g = flat_plane(0.8);
  const double K = param("LATERAL_K"), mu0 = 0.8 * param("MU_SCALE");
  const double rr = rolling_radius(t, g);
  const double angles_deg[] = {-40, -10, -3, -0.5, 0.5, 3, 10, 40};
  for (size_t k = 0; k < sizeof angles_deg / sizeof angles_deg[0]; k++) {
    double alpha = angles_deg[k] * 3.14159265358979323846 / 180;
    /* Free rolling (V = v along the wheel), drifting sideways at alpha. */
    double vx = cos(alpha), vy = sin(alpha);
    skog_tyre_output o = steady(t, g, vx, vy, vx / rr);
    double expect = -(alpha < 0 ? -1 : 1) * mu0 * o.fz * (1 - exp(-K * fabs(alpha))); /* (29) */
    print_message("alpha %+5.1f deg: slip_angle %+.6f rad, Fy/Fz %+.6f, (29) %+.6f\n",
                  angles_deg[k], o.slip_angle, o.fy / o.fz, expect / o.fz);
    assert_near(o.slip_angle, alpha, 1e-12);
    assert_near(o.slip_ratio, 0, 1e-12);
    assert_near(o.fy, expect, 1e-9 * o.fz);
    assert_near(o.fx, 0, 1e-9 * o.fz);
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void combined_slip_in_the_tyre(void **state) {
  (void)state;
  /* Slip and drift together: the tangential force never exceeds the
   * larger peak times mu0 Fz and points opposite to the tread's sliding
   * velocity (-s, alpha), i.e. along (s, -alpha). */
  const tyre_key keys[] = {{"SHOULDER_DROP", 0}};
  skog_tyre *t = tyre_with(keys, 1);
  skog_terrain *g = flat_plane(0.8);
  const double mu0 = 0.8 * param("MU_SCALE"), rr = rolling_radius(t, g);
  for (int is = -3; is <= 3; is++)
    for (int ia = -3; ia <= 3; ia++) {
      double s = 0.15 * is, alpha = 0.12 * ia;
      double vx = cos(alpha), vy = sin(alpha);
      double V = s > 0 ? vx / (1 - s) : vx * (1 + s);
      skog_tyre_output o = steady(t, g, vx, vy, V / rr);
      /* The steady angle of §9: atan(v_y / V_ref), V_ref = max(|V|, |v|):
       * the drift angle itself unless the wheel spins faster than it rolls. */
      assert_near(o.slip_ratio, s, 1e-12);
      assert_near(o.slip_angle, atan(vy / fmax(fabs(V), fabs(vx))), 1e-12);
      alpha = o.slip_angle;
      double ft = hypot(o.fx, o.fy);
      assert_true(ft <= mu0 * o.fz * (1 + 1e-12));
      assert_near(o.fx * alpha + o.fy * s, 0, 1e-9 * o.fz);
      assert_true(o.fx * s - o.fy * alpha >= -1e-9 * o.fz);
      if (is == 0 && ia == 0) assert_near(ft, 0, 1e-9 * o.fz);
    }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void sliding_flag(void **state) {
  (void)state;
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *g = flat_plane(0.8);
  double rr = rolling_radius(t, g);
  /* A locked wheel slides, so does one drifting at 60 degrees; one rolling
   * freely or at 5 % slip does not. */
  assert_true(steady(t, g, 1, 0, 0).flags & SKOG_TYRE_SLIDING);
  assert_true(steady(t, g, 0.5, 0.866, 0.5 / rr).flags & SKOG_TYRE_SLIDING);
  assert_false(steady(t, g, 1, 0, 1 / rr).flags & SKOG_TYRE_SLIDING);
  assert_false(steady(t, g, 1, 0, 1 / 0.95 / rr).flags & SKOG_TYRE_SLIDING);
  assert_true(steady(t, g, 1, 0, 1 / rr).flags & SKOG_TYRE_CONTACT);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(the_curves_of_14_and_29),
      cmocka_unit_test(the_friction_cake),
      cmocka_unit_test(pure_longitudinal_slip_reproduces_13_14),
      cmocka_unit_test(pure_lateral_slip_reproduces_29),
      cmocka_unit_test(combined_slip_in_the_tyre),
      cmocka_unit_test(sliding_flag),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
