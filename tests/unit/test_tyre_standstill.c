/* Low speed and standstill (§9): a braked wheel parked on a 20 degree
 * slope holds, and a start from rest stays within the friction limit. */
#include "test_tyre_util.h"

#define PI 3.14159265358979323846

/* The normal force of a wheel at rest whose centre is at distance h from
 * the slope (measured along the slope's normal), at x = 0. */
static double normal_force(skog_tyre *t, const skog_terrain *g, double slope, double h) {
  skog_wheel_state w = wheel_at(-h * sin(slope), 0, h * cos(slope));
  return press(t, g, &w).fz;
}

static void braked_wheel_holds_on_a_slope(void **state) {
  (void)state;
  /* A wheel carrying m = 2500 kg, braked (no spin), on a plane rising at
   * 20 degrees along x with mu0 = 0.8 (tan 20 = 0.36: it must hold). The
   * test integrates the wheel's mass in the slope's vertical plane,
   * semi-implicit Euler at dt = 1 ms, under gravity and the tyre force.
   * It starts at rest at the static normal deflection, with relaxed slip
   * states, so at first nothing holds it along the slope: it slides until
   * the states (a tangential spring of ~300 kN/m here) take up m g sin 20,
   * about 3 cm, and rings down at ~11 rad/s with the damping ratio of
   * about 0.4 that the default C_TANGENTIAL gives (docs/formats/tyre.md).
   *
   * Creep is the slow drift of a parked wheel, so it is measured once the
   * start is over: the displacement along the slope from t = 2 s to
   * t = 62 s, 60 s of parking. Held means below 1 mm; the wheel must also
   * be nearly at rest after 10 s (below 0.1 mm/s). The figure from 10 s to
   * 70 s is printed beside it. */
  const double slope = 20 * PI / 180, m = 2500, g0 = 9.81, dt = 1e-3;
  skog_terrain *g = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, tan(slope), 0, 0.8, &g, &err), &err);
  skog_tyre *t = tyre_with(NULL, 0);

  /* The static height: normal force = m g cos 20 (bisection). */
  double lo = 0.45, hi = param("UNLOADED_RADIUS");
  for (int k = 0; k < 60; k++) {
    double mid = 0.5 * (lo + hi);
    if (normal_force(t, g, slope, mid) > m * g0 * cos(slope))
      lo = mid;
    else
      hi = mid;
  }
  double h = 0.5 * (lo + hi);
  skog_tyre_reset(t);

  double pos[2] = {-h * sin(slope), h * cos(slope)}, vel[2] = {0, 0}; /* x, z */
  const double along[2] = {cos(slope), sin(slope)};
  double s_at_2 = 0, s_at_10 = 0, s_at_62 = 0, peak_ratio = 0, vmax_late = 0;
  int sliding = 0;
  for (int k = 1; k <= 70000; k++) {
    skog_wheel_state w = wheel_at(pos[0], 0, pos[1]);
    w.velocity[0] = vel[0], w.velocity[2] = vel[1];
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(t, g, &w, dt, &o), SKOG_OK);
    vel[0] += dt * o.force[0] / m;
    vel[1] += dt * (o.force[2] / m - g0);
    pos[0] += dt * vel[0];
    pos[1] += dt * vel[1];
    double s = pos[0] * along[0] + pos[1] * along[1];
    if (k == 2000) s_at_2 = s;
    if (k == 10000) s_at_10 = s;
    if (k == 62000) s_at_62 = s;
    if (k > 10000) {
      vmax_late = fmax(vmax_late, fabs(vel[0] * along[0] + vel[1] * along[1]));
      peak_ratio = fmax(peak_ratio, hypot(o.fx, o.fy) / o.fz);
      if (o.flags & SKOG_TYRE_SLIDING) sliding++;
    }
    if (k == 70000) {
      double creep = s_at_62 - s_at_2;
      print_message("parked on 20 deg: rests %.2f mm down the slope; creep from 2 s to 62 s "
                    "%.2e mm, speed after 10 s below %.1e m/s, |F_t|/F_n %.4f (tan 20 = %.4f); "
                    "from 10 s to 70 s %.2e mm\n",
                    -1e3 * s, 1e3 * creep, vmax_late, peak_ratio, tan(slope),
                    1e3 * (s - s_at_10));
      assert_true(fabs(creep) < 1e-3);
      assert_true(vmax_late < 1e-4); /* what is left of the ringing at 10 s */
      assert_true(s < 0 && s > -0.05); /* it took up the load a little way down */
      assert_near(peak_ratio, tan(slope), 1e-3); /* at rest: friction carries m g sin 20 */
    }
  }
  assert_int_equal(sliding, 0);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void start_from_rest_stays_within_friction(void **state) {
  (void)state;
  /* From rest to 1 m/s in 1 s on level ground under a constant load,
   * rolling freely, then driven at 20 % more spin, and once more from rest
   * with the wheel spun up at once (a jolt in the input): the tangential
   * force never exceeds the friction limit, mu0 times the larger peak of
   * the two curves times the normal force. */
  const double r0 = param("UNLOADED_RADIUS"), mu0 = 0.8, dt = 1e-3;
  skog_terrain *g = flat_plane(mu0);
  skog_tyre *t = tyre_with(NULL, 0);
  double peak_x = sk_mu_longitudinal_peak(param("SLIP_A"), param("SLIP_B"), NULL);
  const double rr = r0 - 0.05;
  for (int run = 0; run < 3; run++) {
    skog_tyre_reset(t);
    double x = 0, worst = 0;
    for (int k = 0; k < 3000; k++) {
      double time = k * dt, v = fmin(time, 1.0);
      double spin = run == 0 ? v / rr : run == 1 ? 1.2 * v / rr : 1.0 / rr;
      skog_wheel_state w = wheel_at(x, 0, r0 - 0.05);
      w.velocity[0] = v, w.angular_velocity[1] = spin;
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      assert_int_equal(skog_tyre_step(t, g, &w, dt, &o), SKOG_OK);
      x += v * dt;
      double ratio = hypot(o.fx, o.fy) / (mu0 * o.fz);
      worst = fmax(worst, ratio);
      assert_true(fabs(o.fx) <= mu0 * peak_x * o.fz * (1 + 1e-12)); /* the longitudinal peak */
      assert_true(ratio <= 1 + 1e-12);
    }
    print_message("start from rest, run %d: |F_t| / (mu0 F_n) at most %.3f (peak of (14): %.3f)\n",
                  run, worst, peak_x);
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void large_steps_stay_stable(void **state) {
  (void)state;
  /* The implicit slip states: steps of 0.1 s at 10 m/s (dt V / sigma ~ 3)
   * converge to the steady slip without overshoot or sign flips. This is
   * the lag's integration alone, so the tangential damper is off: its
   * Kelvin-Voigt term C_TANGENTIAL sigma ds/dt adds to the reported slip
   * a rate that, over one coarse step, overshoots by design. */
  const double r0 = param("UNLOADED_RADIUS");
  skog_terrain *g = flat_plane(0.8);
  const tyre_key undamped[] = {{"C_TANGENTIAL", 0}};
  skog_tyre *t = tyre_with(undamped, 1);
  skog_wheel_state w = wheel_at(0, 0, r0 - 0.05);
  w.velocity[0] = 10, w.angular_velocity[1] = 0.9 * 10 / (r0 - 0.05);
  double prev = 0;
  for (int k = 0; k < 50; k++) {
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(t, g, &w, 0.1, &o), SKOG_OK);
    assert_true(o.slip_ratio <= 0 && o.slip_ratio <= prev + 1e-15); /* monotone towards steady */
    prev = o.slip_ratio;
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(braked_wheel_holds_on_a_slope),
      cmocka_unit_test(start_from_rest_stays_within_friction),
      cmocka_unit_test(large_steps_stay_stable),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
