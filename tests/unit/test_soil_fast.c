/* The soil's fast path against its reference (soil_internal.h,
 * sk_soil_set_reference): the fast one keeps the last tile it looked up
 * (no hash for the nodes of one patch) and takes Z^(n+1) as Z Z^n; the
 * reference looks every node up and computes each power on its own.
 * The same runs on both, on a bumpy grid, a heading askew to the grid
 * (strips that cross tile edges diagonally) and a second pass over the
 * rut (unloading and reloading): every node's state (z_max and z_p) is
 * bit-identical, so are the tyre's forces at every step; the compaction
 * work agrees to 1e-12 of itself (only the rounding of Z^(n+1) differs). */
#include "test_soil_tyre.h"

#define LOAD 30e3

static double bumps(double x, double y, const void *ctx) {
  (void)ctx;
  return 0.03 * sin(1.7 * x) * cos(2.3 * y) + 0.01 * sin(7.1 * x + 3.3 * y);
}

typedef struct {
  skog_terrain *base;
  skog_soil *s;
  skog_tyre *t;
  double fz[6000];
  int n;
} run;

/* A free-rolling wheel carrying LOAD along heading a from (x, y), two
 * passes over the same line. */
static void roll(run *r, int reference) {
  r->s = soil_over(r->base, "forest_till_assumed.soil");
  sk_soil_set_reference(r->s, reference);
  r->t = tyre_file("tyres/forestry_600_55_26.5_100kPa.tir");
  const double a = 0.5, v = 1.0, dt = 1e-3, m = LOAD / 9.81, c = 2 * sqrt(1e6 * m);
  const double hx = cos(a), hy = sin(a);
  r->n = 0;
  for (int pass = 0; pass < 2; pass++) {
    skog_tyre_reset(r->t);
    double z = 0.62, vz = 0, rr = 0.62;
    for (int k = 0; k < 2500; k++) {
      const double d = 0.5 + v * dt * k;
      skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
      w.centre[0] = 1.0 + d * hx, w.centre[1] = -1.0 + d * hy, w.centre[2] = z;
      w.axis[0] = -hy, w.axis[1] = hx, w.axis[2] = 0;
      w.velocity[0] = v * hx, w.velocity[1] = v * hy, w.velocity[2] = vz;
      w.angular_velocity[0] = -hy * v / rr, w.angular_velocity[1] = hx * v / rr;
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      assert_int_equal(skog_tyre_step_soil(r->t, r->s, &w, dt, &o), SKOG_OK);
      if (o.elements_in_contact > 0 && o.rolling_radius > 0.3) rr = o.rolling_radius;
      vz += dt * (o.force[2] - LOAD - c * vz) / m;
      z += dt * vz;
      r->fz[r->n++] = o.force[2];
    }
  }
}

static void fast_path_matches_reference(void **state) {
  (void)state;
  skog_terrain *base = grid_of(bumps, NULL, 501, 301, -1.0, -1.5, 0.01, 0.8);
  static run ref, fast;
  ref.base = fast.base = base;
  roll(&ref, 1);
  roll(&fast, 0);
  assert_int_equal(ref.n, fast.n);
  for (int k = 0; k < ref.n; k++)
    if (memcmp(&ref.fz[k], &fast.fz[k], sizeof ref.fz[k])) fail_msg("fz differs at step %d", k);
  soil_node_diff a = soil_diff(ref.s, fast.s), b = soil_diff(fast.s, ref.s);
  skog_soil_stats sr = SKOG_SOIL_STATS_INIT, sf = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(ref.s, &sr);
  skog_soil_stats_get(fast.s, &sf);
  print_message("%ld nodes touched, %ld and %ld differ; work %.17g J against %.17g J (%.2g)\n",
                a.nodes, a.differ, b.differ, sf.compaction_work, sr.compaction_work,
                sf.compaction_work / sr.compaction_work - 1);
  assert_true(a.nodes > 5000);
  assert_int_equal(a.differ, 0);
  assert_int_equal(b.differ, 0);
  assert_int_equal(sr.nodes_touched, sf.nodes_touched);
  assert_true(sr.rut_depth_max == sf.rut_depth_max && sr.rut_depth_max > 0.01);
  assert_true(fabs(sf.compaction_work / sr.compaction_work - 1) < 1e-12);
  run *rs[2] = {&ref, &fast};
  for (int k = 0; k < 2; k++) {
    skog_tyre_free(rs[k]->t);
    skog_soil_free(rs[k]->s);
  }
  skog_terrain_free(base);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fast_path_matches_reference),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
