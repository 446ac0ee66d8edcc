/* The tyre with the ring of model.md §4 (INTERRADIAL_MODEL = 1, the
 * default), against the first build's literal rule and against itself:
 * k = 0 is the first build, Fz is continuous while the hub is pressed
 * down, the jumps left when rolling over an edge shrink with N, the forces
 * converge with N, a narrow cleat is stiffer than without the ring, a
 * traverse is symmetric, and an undamped drop does not gain energy. The
 * tables printed here are those of docs/model.md §4. */
#include "test_tyre_util.h"

static const double r0 = 0.66655; /* the default tyre's UNLOADED_RADIUS */

static skog_terrain *with_obstacle(int kind, double cz, double s0, double s1, double s2,
                                   int across) {
  skog_terrain *t = flat_plane(0.8);
  skog_obstacle o = SKOG_OBSTACLE_INIT;
  o.kind = kind;
  o.centre[2] = cz;
  o.size[0] = s0, o.size[1] = s1, o.size[2] = s2;
  if (across) o.rotation[0] = sqrt(0.5), o.rotation[1] = -sqrt(0.5); /* own z along world y */
  skog_error err;
  assert_skog_ok(skog_terrain_add_obstacle(t, &o, &err), &err);
  return t;
}
/* A 3 cm box cleat across the tyre, a 15 cm log across it, a 15 cm stone. */
static skog_terrain *cleat(void) { return with_obstacle(SKOG_OBSTACLE_BOX, 0.015, 0.015, 1, 0.015, 0); }
static skog_terrain *log15(void) { return with_obstacle(SKOG_OBSTACLE_CAPSULE, 0.075, 0.075, 0.075, 1, 1); }
static skog_terrain *stone(void) { return with_obstacle(SKOG_OBSTACLE_ELLIPSOID, 0, 0.15, 0.15, 0.15, 0); }

static skog_tyre *tyre_n(int elements, int model, double k) {
  const tyre_key keys[] = {{"ELEMENTS", elements}, {"INTERRADIAL_MODEL", model}, {"K_INTERRADIAL", k}};
  return tyre_with(keys, k >= 0 ? 3 : 2);
}

static skog_tyre_output at(skog_tyre *t, const skog_terrain *g, double x, double z) {
  skog_wheel_state w = wheel_at(x, 0, z);
  return press(t, g, &w);
}

/* K_INTERRADIAL = 0: the ring is the independent springs, and so the same
 * forces as the first build's rule, on every ground, to 1e-12. */
static void no_coupling_is_the_first_build(void **state) {
  (void)state;
  skog_terrain *grounds[3] = {cleat(), log15(), stone()};
  skog_tyre *ring = tyre_n(72, 1, 0), *lit = tyre_n(72, 0, 0);
  for (int g = 0; g < 3; g++)
    for (int mm = 0; mm <= 120; mm += 3)
      for (int dx = -300; dx <= 300; dx += 50) {
        double z = r0 + 0.03 - 1e-3 * mm;
        skog_tyre_output a = at(ring, grounds[g], 1e-3 * dx, z), b = at(lit, grounds[g], 1e-3 * dx, z);
        for (int k = 0; k < 3; k++) {
          assert_near(a.force[k], b.force[k], 1e-12 * (1 + fabs(b.fz)));
          assert_near(a.moment[k], b.moment[k], 1e-12 * (1 + fabs(b.fz)));
        }
        assert_int_equal(a.elements_in_contact, b.elements_in_contact);
      }
  skog_tyre_free(ring);
  skog_tyre_free(lit);
  for (int g = 0; g < 3; g++) skog_terrain_free(grounds[g]);
}

/* The worst step of Fz against the steps around it (two each side), while
 * the hub goes down from top in 0.05 mm steps over 12 cm: 1 means no step
 * is larger than its neighbours. An absolute 1 N keeps a flat start from
 * dividing by nothing. */
static double worst_step_ratio(skog_tyre *t, const skog_terrain *g, double top, double *where) {
  enum { STEPS = 2400 };
  static double F[STEPS + 1];
  for (int k = 0; k <= STEPS; k++) F[k] = at(t, g, 0, r0 + top - 5e-5 * k).fz;
  double worst = 0;
  for (int k = 3; k < STEPS - 2; k++) {
    double step = fabs(F[k] - F[k - 1]);
    double around = fmax(fmax(fabs(F[k - 1] - F[k - 2]), fabs(F[k - 2] - F[k - 3])),
                         fmax(fabs(F[k + 1] - F[k]), fabs(F[k + 2] - F[k + 1])));
    double r = step / (around + 1.0);
    if (r > worst) worst = r, *where = 5e-5 * k;
  }
  return worst;
}

static void pressing_down_is_continuous(void **state) {
  (void)state;
  skog_terrain *grounds[4] = {flat_plane(0.8), cleat(), log15(), stone()};
  const char *names[4] = {"flat", "3 cm cleat", "15 cm log", "15 cm stone"};
  const double tops[4] = {0, 0.03, 0.15, 0.15};
  skog_tyre *ring = tyre_n(72, 1, -1), *lit = tyre_n(72, 0, -1);
  for (int g = 0; g < 4; g++) {
    double wr = 0, wl = 0;
    double rr = worst_step_ratio(ring, grounds[g], tops[g], &wr);
    double rl = worst_step_ratio(lit, grounds[g], tops[g], &wl);
    print_message("pressed on %-11s worst step / steps around: ring %.2f, first build %.1f (at %.2f mm)\n",
                  names[g], rr, rl, 1e3 * wl);
    /* Bound: no step more than twice the largest of its neighbours (the
     * ring measured at most 0.99; the first build 30-250 at each element
     * entry). */
    assert_true(rr <= 2.0);
    assert_true(rl > 10.0); /* the test would catch the first build's jumps */
  }
  skog_tyre_free(ring);
  skog_tyre_free(lit);
  for (int g = 0; g < 4; g++) skog_terrain_free(grounds[g]);
}

/* Rolled over at fixed hub height in 1 mm steps: what jumps is a ray
 * sweeping off an edge, one element's share, shrinking with N. */
static double worst_rolling_jump(int n, const skog_terrain *g, double z) {
  skog_tyre *t = tyre_n(n, 1, -1);
  double prev = 0, worst = 0;
  for (int k = -400; k <= 400; k++) {
    double f = at(t, g, 1e-3 * k, z).fz;
    if (k > -400) worst = fmax(worst, fabs(f - prev));
    prev = f;
  }
  skog_tyre_free(t);
  return worst;
}

static void rolling_jumps_shrink_with_n(void **state) {
  (void)state;
  skog_terrain *c = cleat(), *l = log15();
  const int ns[] = {72, 144, 288, 576};
  double jc[4], jl[4];
  for (int m = 0; m < 4; m++) {
    jc[m] = worst_rolling_jump(ns[m], c, r0 + 0.03 - 0.05); /* 5 cm onto the cleat's top */
    jl[m] = worst_rolling_jump(ns[m], l, r0 + 0.15 - 0.05);
    print_message("rolled over, N = %3d: worst 1 mm jump of Fz: cleat %7.1f N, log %7.1f N\n",
                  ns[m], jc[m], jl[m]);
  }
  for (int m = 1; m < 4; m++) assert_true(jc[m] < jc[m - 1]);
  assert_true(jc[3] < 0.25 * jc[0]);
  assert_true(jl[3] <= jl[0]);
  skog_terrain_free(c);
  skog_terrain_free(l);
}

/* Fz at a fixed centre deflection against N = 72 ... 1152; the observed
 * order between successive differences, log2(|F_N - F_2N| / |F_2N - F_4N|). */
static void convergence_table(const char *name, const skog_terrain *g, double z, double *err,
                              double *order) {
  const int ns[] = {72, 144, 288, 576, 1152};
  double F[5];
  for (int m = 0; m < 5; m++) {
    skog_tyre *t = tyre_n(ns[m], 1, -1);
    F[m] = at(t, g, 0, z).fz;
    skog_tyre_free(t);
  }
  for (int m = 0; m < 4; m++) err[m] = fabs(F[m] / F[4] - 1);
  order[0] = log2(fabs(F[0] - F[1]) / fabs(F[1] - F[2]));
  order[1] = log2(fabs(F[1] - F[2]) / fabs(F[2] - F[3]));
  print_message("%-11s Fz %8.1f .. %8.1f N; error against N = 1152 at N = 72, 144, 288, 576: "
                "%.2e %.2e %.2e %.2e; orders %.2f %.2f\n",
                name, F[0], F[4], err[0], err[1], err[2], err[3], order[0], order[1]);
}

static void forces_converge_with_n(void **state) {
  (void)state;
  double err[4], order[2];
  skog_terrain *flat = flat_plane(0.8), *c = cleat(), *l = log15(), *s = stone();
  /* Flat ground, 5 cm: second order. */
  convergence_table("flat", flat, r0 - 0.05, err, order);
  assert_true(order[0] > 1.5 && order[0] < 2.6);
  assert_true(err[2] < 1e-3);
  /* The log across the tyre, 5 cm onto it: at least first order. */
  convergence_table("15 cm log", l, r0 + 0.15 - 0.05, err, order);
  assert_true(order[0] >= 0.9);
  assert_true(err[1] < err[0] && err[2] < err[1]);
  /* The 3 cm cleat aliases its edges at coarse N; the error falls. */
  convergence_table("3 cm cleat", c, r0 + 0.03 - 0.04, err, order);
  assert_true(err[3] < err[2] && err[2] < err[0]);
  assert_true(err[3] < 0.01);
  convergence_table("15 cm stone", s, r0 + 0.15 - 0.05, err, order);
  assert_true(err[3] < err[2] && err[2] < err[0]);
  skog_terrain_free(flat);
  skog_terrain_free(c);
  skog_terrain_free(l);
  skog_terrain_free(s);
}

/* Enveloping: on a narrow cleat the ring is stiffer than without coupling
 * at equal centre deflection; traversed at a fixed hub height, Fz is
 * symmetric about the cleat and Fx antisymmetric. */
static void enveloping_a_narrow_cleat(void **state) {
  (void)state;
  skog_terrain *c = cleat();
  skog_tyre *ring = tyre_n(144, 1, -1), *none = tyre_n(144, 1, 0);
  for (int mm = 10; mm <= 60; mm += 10) {
    double z = r0 + 0.03 - 1e-3 * mm;
    double a = at(ring, c, 0, z).fz, b = at(none, c, 0, z).fz;
    print_message("3 cm cleat, %2d mm onto it: Fz %7.0f N with the ring, %7.0f N without (+%.0f %%)\n",
                  mm, a, b, 100 * (a / b - 1));
    assert_true(a > (mm <= 30 ? 2.0 : 1.1) * b);
  }
  const double z = r0 + 0.03 - 0.04;
  double worst_z = 0, worst_x = 0, peak = 0;
  for (int mm = 0; mm <= 300; mm += 5) {
    skog_tyre_output f = at(ring, c, 1e-3 * mm, z), b = at(ring, c, -1e-3 * mm, z);
    worst_z = fmax(worst_z, fabs(f.fz - b.fz));
    worst_x = fmax(worst_x, fabs(f.fx + b.fx));
    peak = fmax(peak, f.fz);
  }
  print_message("cleat traverse: Fz asymmetry %.2e N, Fx antisymmetry %.2e N of peak %.0f N\n",
                worst_z, worst_x, peak);
  assert_true(worst_z <= 1e-9 * peak);
  assert_true(worst_x <= 1e-9 * peak);
  skog_tyre_free(ring);
  skog_tyre_free(none);
  skog_terrain_free(c);
}

/* An undamped drop (no radial, no tangential damping) of a 2.5 t wheel
 * from 5 cm onto a plane, ten bounces, symplectic Euler: the energy error
 * shrinks with dt and there is no gain at dt = 1 ms. */
static double drop_energy_error(double dt, double *gain) {
  const tyre_key keys[] = {{"C_RADIAL", 0}, {"C_TANGENTIAL", 0}};
  skog_tyre *t = tyre_with(keys, 2);
  skog_terrain *g = flat_plane(0.8);
  const double m = 2500, grav = 9.81;
  /* The potential of the tyre: the work of Fz from first touch down to z,
   * by the trapezoid rule on a fine table (the ring is conservative: Fz
   * is the derivative of the minimum of E). */
  enum { TABLE = 4000 };
  static double zt[TABLE + 1], ut[TABLE + 1];
  for (int k = 0; k <= TABLE; k++) {
    zt[k] = r0 - 0.2 * k / TABLE;
    double f = at(t, g, 0, zt[k]).fz;
    static double fprev;
    ut[k] = k == 0 ? 0 : ut[k - 1] + 0.5 * (f + fprev) * (zt[k - 1] - zt[k]);
    fprev = f;
  }
  double z = r0 + 0.05, v = 0, e0 = m * grav * z, worst = 0, first = NAN, last = 0;
  skog_wheel_state w = wheel_at(0, 0, z);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  int bounces = 0, was_in = 0;
  skog_tyre_reset(t);
  for (long k = 0; bounces < 10 && k < (long)(20 / dt); k++) {
    w.centre[2] = z, w.velocity[2] = v;
    assert_int_equal(skog_tyre_step(t, g, &w, dt, &o), SKOG_OK);
    v += dt * (o.force[2] / m - grav);
    z += dt * v;
    int in = o.fz > 0;
    if (was_in && !in) bounces++;
    was_in = in;
    double u = 0;
    if (z < r0) {
      double pos = (r0 - z) / 0.2 * TABLE;
      int i = (int)pos;
      if (i >= TABLE) i = TABLE - 1;
      u = ut[i] + (ut[i + 1] - ut[i]) * (pos - i);
    }
    double e = 0.5 * m * v * v + m * grav * z + u;
    worst = fmax(worst, fabs(e - e0) / e0);
    if (!in && bounces > 0) { /* in flight the energy is exact: what the bounces left */
      if (isnan(first)) first = (e - e0) / e0;
      last = (e - e0) / e0;
    }
  }
  assert_int_equal(bounces, 10);
  *gain = last - first; /* the drift from the first bounce to the tenth */
  skog_tyre_free(t);
  skog_terrain_free(g);
  return worst;
}

static void undamped_drop_keeps_its_energy(void **state) {
  /* The ring's Fz is the derivative of the minimum of E with respect to
   * the hub's height (the envelope theorem): a conservative force, whose
   * only energy error here is the integrator's, first order in dt and not
   * growing from bounce to bounce. */
  (void)state;
  const double dts[] = {2e-3, 1e-3, 5e-4, 2.5e-4};
  double err[4], gain[4];
  for (int m = 0; m < 4; m++) {
    err[m] = drop_energy_error(dts[m], &gain[m]);
    print_message("undamped drop, dt %.2g ms: worst energy error %.3e, drift over bounces 1-10 "
                  "%+.3e\n", 1e3 * dts[m], err[m], gain[m]);
  }
  for (int m = 1; m < 4; m++) assert_true(err[m] < err[m - 1]);
  /* No gain at 1 ms over ten bounces: the error of the first contact (first
   * order in dt) stays, and what follows adds less than 1e-5 of it. */
  assert_true(gain[1] <= 1e-5);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(no_coupling_is_the_first_build),
      cmocka_unit_test(pressing_down_is_continuous),
      cmocka_unit_test(rolling_jumps_shrink_with_n),
      cmocka_unit_test(forces_converge_with_n),
      cmocka_unit_test(enveloping_a_narrow_cleat),
      cmocka_unit_test(undamped_drop_keeps_its_energy),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
