/* A rigid wheel on soil (model.md §16), held against closed forms:
 * - at rest, the sinkage that carries the load balances the quadrature of
 *   sigma over the wheel's arc to 1 %, and Bekker's z0 to within the margin
 *   its approximations allow (stated below);
 * - rolled at that height over fresh soil, its compaction resistance is
 *   b (k_c/b + k_phi) z0^(n+1)/(n+1), and the rut behind it is z0 less the
 *   rebound p_max/k_u;
 * - nothing sinks below D; nothing sinks on an obstacle; a soil under no
 *   load never moves; c = 0 sand's thrust tends to W tan(phi). */
#include "test_soil_tyre.h"

#define R 0.5
#define B 0.3
#define LOAD 10e3

/* One disc 0.3 m wide of 360 elements, 2e8 N/m each: a rigid wheel. */
static skog_tyre *rigid_wheel(void) {
  const tyre_key keys[] = {{"UNLOADED_RADIUS", R}, {"WIDTH", B},        {"CONTACT_HALF_WIDTH", B / 2},
                           {"SHOULDER_DROP", 0},   {"DISCS", 1},        {"ELEMENTS", 360},
                           {"K1", 1e9},            {"K2", 0},           {"K_INTERRADIAL", 0},
                           {"C_RADIAL", 0},        {"REFERENCE_ELEMENTS", 72}};
  return tyre_with(keys, sizeof keys / sizeof keys[0]);
}

typedef struct {
  skog_terrain *base;
  skog_soil_params *p;
  skog_soil *s;
  skog_tyre *t;
} rig;

static void rig_make(rig *g, const char *soil) {
  skog_error err;
  g->base = strip();
  g->p = soil_file(soil);
  assert_skog_ok(skog_soil_create(g->base, g->p, &g->s, &err), &err);
  g->t = rigid_wheel();
}
static void rig_free(rig *g) {
  skog_tyre_free(g->t);
  skog_soil_free(g->s);
  skog_soil_params_free(g->p);
  skog_terrain_free(g->base);
}

/* W(h) = b r int sigma(Z(theta)) cos(theta) dtheta, Z(theta) = r - h/cos(theta)
 * the sinkage along the element's ray, by Simpson's rule on 20000 panels. */
static double arc_load(double K, double n, double h) {
  double th0 = acos(h / R), sum = 0;
  const int N = 20000;
  for (int k = 0; k <= N; k++) {
    double th = -th0 + 2 * th0 * k / N, Z = R - h / cos(th);
    double f = Z > 0 ? K * pow(Z, n) * cos(th) : 0;
    sum += f * (k == 0 || k == N ? 1 : (k % 2 ? 4 : 2));
  }
  return B * R * sum * (2 * th0 / N) / 3;
}

static void rigid_wheel_at_rest_balances_the_arc(void **state) {
  (void)state;
  const char *soils[] = {"sandy_loam_lll_15.soil", "clayey_soil_thailand_38.soil",
                         "dry_sand_lll.soil"};
  for (size_t k = 0; k < 3; k++) {
    rig g;
    rig_make(&g, soils[k]);
    double h = press_to(g.t, g.s, 2.0, LOAD);
    skog_soil_tyre_info info = SKOG_SOIL_TYRE_INFO_INIT;
    assert_int_equal(skog_soil_tyre_info_get(g.s, g.t, &info), SKOG_OK);
    const double n = g.p->n, K = g.p->k_c / B + g.p->k_phi, z0 = info.sinkage;
    /* the deepest element is straight down: its sinkage is r - h less its
     * deflection (a rigid wheel's is microns) */
    assert_near(z0, R - h, 1e-4);
    double W = arc_load(K, n, h);
    print_message("%s at rest: z0 %.5f m, quadrature load %.1f N for %.0f N (%+.3f %%)\n",
                  soils[k], z0, W, LOAD, 100 * (W / LOAD - 1));
    assert_true(fabs(W / LOAD - 1) < 0.01);
    rig_free(&g);
  }
}

/* Bekker's z0 is a towed wheel's: only the front of the arc loads the
 * soil (behind the bottom it springs back). The rigid wheel rolled as a
 * quarter car carrying LOAD on fresh soil, at 1 m/s. */
static void rolled_rigid_wheel_against_bekker(void **state) {
  (void)state;
  const char *soils[] = {"sandy_loam_lll_15.soil", "clayey_soil_thailand_38.soil",
                         "dry_sand_lll.soil"};
  for (size_t k = 0; k < 6; k++) {
    rig g;
    rig_make(&g, soils[k % 3]);
    /* the second three: no rebound, so that only the geometry differs */
    const int stiff = k >= 3;
    if (stiff) {
      skog_error err;
      assert_skog_ok(skog_soil_params_set(g.p, "K_UNLOAD", 1e11, &err), &err);
      skog_soil_free(g.s);
      assert_skog_ok(skog_soil_create(g.base, g.p, &g.s, &err), &err);
    }
    const double dt = 1e-3;
    quarter_car q = qc_start_pressed(g.t, g.s, LOAD, 1.0, 0.0);
    qc_run(&q, g.t, g.s, 1.5, dt);
    skog_soil_tyre_info a = SKOG_SOIL_TYRE_INFO_INIT, b = SKOG_SOIL_TYRE_INFO_INIT;
    skog_soil_tyre_info_get(g.s, g.t, &a);
    double fz = qc_run(&q, g.t, g.s, 3.5, dt);
    skog_soil_tyre_info_get(g.s, g.t, &b);
    const double n = g.p->n, K = g.p->k_c / B + g.p->k_phi;
    /* the rut at the middle, and the sinkage that made it */
    double p;
    assert_int_equal(skog_soil_sinkage(g.s, 2.5, WHEEL_Y, &p, NULL), SKOG_OK);
    size_t i, j;
    sk_soil_nearest_node(g.s, 2.5, WHEEL_Y, &i, &j);
    const double z0 = sk_soil_tiles_find(&g.s->tiles, i, j)->z_max;
    const double bekker = pow(3 * LOAD / ((3 - n) * (g.p->k_c + B * g.p->k_phi) * sqrt(2 * R)),
                              2 / (2 * n + 1));
    const double Rc = B * K * pow(z0, n + 1) / (n + 1);
    const double Rc_bekker = B * K * pow(bekker, n + 1) / (n + 1);
    const double measured = (b.compaction_work - a.compaction_work) / (b.distance - a.distance);
    const double rebound = K * pow(z0, n) / g.p->k_unload;
    print_message("%s%s rolling: fz %.1f N, z0 %.5f m, Bekker z0 %.5f m (%+.2f %%); compaction "
                  "resistance %.2f N, at z0 %.2f N (%+.3f %%), Bekker's %.2f N (%+.2f %%); rut "
                  "%.5f m = z0 - rebound %.5f (%.2g)\n",
                  soils[k % 3], stiff ? " (k_u 1e11)" : "", fz, z0, bekker, 100 * (bekker / z0 - 1), measured, Rc,
                  100 * (measured / Rc - 1), Rc_bekker, 100 * (Rc_bekker / measured - 1), p,
                  rebound, p - (z0 - rebound));
    assert_true(fabs(fz / LOAD - 1) < 0.015); /* the quarter car still settling */
    /* the work is the virgin curve's over 30 node rows 0.3 m wide */
    assert_true(fabs(measured / Rc - 1) < 0.01);
    /* Bekker's z0 takes the arc as a parabola, the sinkage as vertical (the
     * model's is along each element's ray, 1/cos(theta) deeper off the
     * bottom) and the pressure as acting vertically over the chord: errors
     * of order z0/r, up to 0.2 here, partly cancelling; measured within 6 %
     * when nothing springs back (k_u 1e11), so 10 % is the margin, for z0
     * and for R_c at Bekker's z0. His wheel also leaves nothing under the
     * rear of the arc; the model's rear reloads the rebound p_max/k_u and
     * carries part of the load, so the wheel sinks less than Bekker says:
     * 25-29 % less with the files' k_u (a 15 % rebound), a margin of 35 %. */
    assert_true(fabs(bekker / z0 - 1) < (stiff ? 0.10 : 0.35));
    if (stiff) assert_true(fabs(Rc_bekker / measured - 1) < 0.10);
    /* behind the wheel the surface sprang back by p_max/k_u */
    assert_near(p, z0 - rebound, 1e-6); /* 1 um of a rebound of mm */
    rig_free(&g);
  }
}

static void never_below_the_firm_base(void **state) {
  (void)state;
  rig g;
  rig_make(&g, "snow_us.soil");
  skog_error err;
  assert_skog_ok(skog_soil_params_set(g.p, "DEPTH", 0.02, &err), &err);
  skog_soil_free(g.s);
  assert_skog_ok(skog_soil_create(g.base, g.p, &g.s, &err), &err);
  /* pressed 3 cm into 2 cm of snow: the wheel stands on the base */
  double fz = fz_fresh(g.t, g.s, 2.0, R - 0.03);
  skog_soil_tyre_info info = SKOG_SOIL_TYRE_INFO_INIT;
  skog_soil_tyre_info_get(g.s, g.t, &info);
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(g.s, &st);
  print_message("3 cm into 2 cm of snow: fz %.0f N, sinkage %.6f m, rut max %.6f m\n", fz,
                info.sinkage, st.rut_depth_max);
  assert_true(info.sinkage <= 0.02 + 1e-12 && st.rut_depth_max <= 0.02);
  /* the base carries what the snow cannot: far more than the snow alone */
  assert_true(fz > 10 * arc_load(g.p->k_c / B + g.p->k_phi, g.p->n, R - 0.02));
  rig_free(&g);
}

static void nothing_sinks_on_an_obstacle(void **state) {
  (void)state;
  rig g;
  rig_make(&g, "sandy_loam_lll_15.soil");
  skog_terrain *base = strip();
  skog_obstacle o = SKOG_OBSTACLE_INIT;
  o.kind = SKOG_OBSTACLE_BOX;
  o.centre[0] = 2.0, o.centre[1] = 0, o.centre[2] = 0.0;
  o.size[0] = 0.5, o.size[1] = 0.5, o.size[2] = 0.1; /* top at 0.1 m */
  skog_error err;
  assert_skog_ok(skog_terrain_add_obstacle(base, &o, &err), &err);
  skog_soil *s;
  assert_skog_ok(skog_soil_create(base, g.p, &s, &err), &err);
  double fz = fz_fresh(g.t, s, 2.0, R + 0.1 - 0.0005);
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(s, &st);
  skog_soil_tyre_info info = SKOG_SOIL_TYRE_INFO_INIT;
  skog_soil_tyre_info_get(s, g.t, &info);
  print_message("on the cleat: fz %.0f N, %zu nodes touched\n", fz, st.nodes_touched);
  assert_true(fz > 1000);
  assert_true(st.nodes_touched == 0 && info.elements_on_soil == 0 && info.sinkage == 0);
  skog_soil_free(s);
  skog_terrain_free(base);
  rig_free(&g);
}

static void unloaded_soil_never_moves(void **state) {
  (void)state;
  rig g;
  rig_make(&g, "sandy_loam_lll_15.soil");
  skog_tyre_reset(g.t);
  for (int k = 0; k < 2000; k++) {
    skog_wheel_state w = soil_wheel(2.0, R + 0.001, 0, 0); /* 1 mm above */
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step_soil(g.t, g.s, &w, 1e-3, &o), SKOG_OK);
  }
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(g.s, &st);
  assert_true(st.nodes_touched == 0 && st.state_bytes == 0 && st.compaction_work == 0);
  /* and a wheel at rest on it, once sunk, sinks no further */
  double h = press_to(g.t, g.s, 2.0, LOAD), p0, p1;
  skog_soil_sinkage(g.s, 2.0, WHEEL_Y, &p0, NULL);
  for (int k = 0; k < 2000; k++) {
    skog_wheel_state w = soil_wheel(2.0, h, 0, 0);
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step_soil(g.t, g.s, &w, 1e-3, &o), SKOG_OK);
  }
  skog_soil_sinkage(g.s, 2.0, WHEEL_Y, &p1, NULL);
  assert_true(p0 == p1);
  rig_free(&g);
}

/* c = 0 sand at a fixed height: the thrust fx(s) - fx(0) (the friction is
 * added after the ring's normal solve, so fx(0) is the rolling resistance)
 * approaches W tan(phi) as the slip grows, short of it by the shear not yet
 * mobilised near the leading edge. */
/* Rolled at a fixed height on c = 0 sand at a slip s: fx and the slip. */
static double sand_fx(rig *g, double h, double slip, double *fz, double *s_out) {
  skog_soil_reset(g->s);
  skog_tyre_reset(g->t);
  const double v = 0.5, dt = 1e-3, spin = v / (h * (1 - slip));
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  for (int k = 0; k * v * dt < 2.0; k++) {
    skog_wheel_state w = soil_wheel(k * v * dt, h, v, spin);
    assert_int_equal(skog_tyre_step_soil(g->t, g->s, &w, dt, &o), SKOG_OK);
  }
  *fz = o.fz;
  *s_out = o.slip_ratio;
  return o.fx;
}

/* The thrust is fx less what the radial forces alone give (the same run
 * with no shear strength: the ring's normal solve does not see the
 * friction); it approaches W tan(phi) as the slip grows, short of it by
 * the shear not yet mobilised near the leading edge. */
static void sand_thrust_tends_to_w_tan_phi(void **state) {
  (void)state;
  rig g;
  rig_make(&g, "dry_sand_lll.soil");
  skog_error err;
  const double phi = g.p->friction_angle;
  assert_skog_ok(skog_soil_params_set(g.p, "COHESION", 0, &err), &err);
  assert_skog_ok(skog_soil_params_set(g.p, "FRICTION_ANGLE", 0, &err), &err);
  skog_soil_free(g.s);
  assert_skog_ok(skog_soil_create(g.base, g.p, &g.s, &err), &err);
  double h = press_to(g.t, g.s, 0.0, LOAD), fz0, s0;
  const double slips[] = {0.02, 0.1, 0.3, 0.6, 0.95};
  double radial[5], ratio[5], fz, s;
  for (int m = 0; m < 5; m++) radial[m] = sand_fx(&g, h, slips[m], &fz0, &s0);
  assert_skog_ok(skog_soil_params_set(g.p, "FRICTION_ANGLE", phi, &err), &err);
  skog_soil_free(g.s);
  assert_skog_ok(skog_soil_create(g.base, g.p, &g.s, &err), &err);
  for (int m = 0; m < 5; m++) {
    double fx = sand_fx(&g, h, slips[m], &fz, &s);
    ratio[m] = (fx - radial[m]) / (fz * tan(phi));
    print_message("slip %.3f: fx %.1f N, radial part %.1f N, fz %.1f N (%.1f without shear), "
                  "thrust / (W tan phi) %.4f\n",
                  s, fx, radial[m], fz, fz0, ratio[m]);
    assert_near(fz, fz0, 1e-6 * fz0);
  }
  for (int m = 1; m < 5; m++) assert_true(ratio[m] > ratio[m - 1]);
  assert_true(ratio[4] > 0.95 && ratio[4] < 1.0 + 1e-9);
  rig_free(&g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rigid_wheel_at_rest_balances_the_arc),
      cmocka_unit_test(rolled_rigid_wheel_against_bekker),
      cmocka_unit_test(never_below_the_firm_base),
      cmocka_unit_test(nothing_sinks_on_an_obstacle),
      cmocka_unit_test(unloaded_soil_never_moves),
      cmocka_unit_test(sand_thrust_tends_to_w_tan_phi),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
