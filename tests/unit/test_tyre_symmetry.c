/* Symmetries: mirrored terrain (y -> -y) mirrors Fy, Mx and Mz and keeps
 * the rest; reversed travel reverses Fx; turning the whole scene about the
 * vertical leaves the tyre-frame forces alone. Each over a sequence of
 * steps, so that the slip states' history is mirrored too. */
#include "test_tyre_util.h"

/* Stones on a grid that is laid out symmetrically about y = 0; ctx[0] is
 * +1 for the terrain, -1 for its mirror image. */
static double stones(double x, double y, const void *ctx) {
  double m = *(const double *)ctx;
  y *= m;
  const double st[4][4] = {{0.2, 0.18, 0.09, 0.06}, {0.7, -0.05, 0.12, 0.08},
                           {1.1, 0.25, 0.07, 0.05}, {1.5, -0.2, 0.15, 0.07}};
  double z = 0.01 * sin(2 * x) * (1 + 0.3 * y);
  for (int k = 0; k < 4; k++) {
    double rr = ((x - st[k][0]) * (x - st[k][0]) + (y - st[k][1]) * (y - st[k][1])) /
                (st[k][2] * st[k][2]);
    if (rr < 1) z = fmax(z, st[k][3] * (1 - rr));
  }
  return z;
}

static skog_terrain *stony(double mirror) {
  /* y0 = -(ny-1) h / 2: node j and node ny-1-j are mirror images. */
  return grid_of(stones, &mirror, 241, 81, -0.6, -0.4, 0.01, 0.8);
}

/* |a - b| within a millionth of the force scale: both results come from
 * bicubic patches evaluated at mirrored local coordinates and raycasts
 * refined to ~1e-12 m, so they agree to rounding, not bit for bit. */
#define SCALE_TOL(scale) (1e-6 * (scale) + 1e-6)

static void mirrored_terrain_mirrors_fy_mx_mz(void **state) {
  (void)state;
  skog_terrain *g = stony(1), *m = stony(-1);
  skog_tyre *a = tyre_with(NULL, 0), *b = tyre_with(NULL, 0);
  const double r0 = param("UNLOADED_RADIUS");
  skog_wheel_state w = wheel_at(0, 0.02, r0 - 0.04), wm;
  /* Driving, drifting left, yawing and rolling a little: no symmetry of
   * the wheel's own motion hides an error. */
  w.velocity[0] = 1.0, w.velocity[1] = 0.08, w.velocity[2] = -0.02;
  w.angular_velocity[0] = 0.05, w.angular_velocity[1] = 1.08 / (r0 - 0.05);
  w.angular_velocity[2] = 0.2;
  double worst = 0;
  int touched_stones = 0;
  for (int k = 0; k < 150; k++) {
    w.centre[0] = 0.01 * k;
    wm = w;
    wm.centre[1] = -w.centre[1];
    wm.velocity[1] = -w.velocity[1];
    /* Angular velocity is a pseudovector: under y -> -y its x and z flip. */
    wm.angular_velocity[0] = -w.angular_velocity[0];
    wm.angular_velocity[2] = -w.angular_velocity[2];
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT, p = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(a, g, &w, 1e-2, &o), SKOG_OK);
    assert_int_equal(skog_tyre_step(b, m, &wm, 1e-2, &p), SKOG_OK);
    double tol = SCALE_TOL(o.fz), mtol = SCALE_TOL(o.fz * r0);
    assert_near(p.fx, o.fx, tol);
    assert_near(p.fy, -o.fy, tol);
    assert_near(p.fz, o.fz, tol);
    assert_near(p.mx, -o.mx, mtol);
    assert_near(p.my, o.my, mtol);
    assert_near(p.mz, -o.mz, mtol);
    assert_near(p.force[1], -o.force[1], tol);
    assert_near(p.slip_angle, -o.slip_angle, 1e-9);
    assert_near(p.slip_ratio, o.slip_ratio, 1e-9);
    assert_int_equal(p.elements_in_contact, o.elements_in_contact);
    worst = fmax(worst, fabs(p.fy + o.fy));
    /* The mirror image carries the right shoulder's load on the left. */
    double la[5], lb[5];
    disc_loads(a, la, 5);
    disc_loads(b, lb, 5);
    for (int j = 0; j < 5; j++) assert_near(lb[4 - j], la[j], SCALE_TOL(o.fz));
    if (fabs(la[0] - la[4]) > 0.1 * (la[0] + la[4]) + 100) touched_stones++;
  }
  print_message("mirror: worst |Fy + Fy'| %.3g N over 150 steps; %d steps with the shoulders' "
                "loads more than 10 %% apart\n",
                worst, touched_stones);
  assert_true(touched_stones > 20); /* the stones did make it asymmetric */
  skog_tyre_free(a);
  skog_tyre_free(b);
  skog_terrain_free(g);
  skog_terrain_free(m);
}

static void reversed_travel_reverses_fx(void **state) {
  (void)state;
  skog_terrain *g = flat_plane(0.8);
  skog_tyre *a = tyre_with(NULL, 0), *b = tyre_with(NULL, 0);
  const double r0 = param("UNLOADED_RADIUS");
  skog_wheel_state w = wheel_at(0, 0, r0 - 0.05), wr;
  for (int k = 0; k < 200; k++) {
    /* Accelerating with growing traction slip, then braking. */
    double v = 0.01 * k, spin = (k < 100 ? 1.0 + 0.002 * k : 0.8) * v / (r0 - 0.05);
    w.velocity[0] = v, w.angular_velocity[1] = spin;
    w.centre[0] = 0.5 * 0.01 * k * 0.01 * k;
    wr = w;
    wr.centre[0] = -w.centre[0];
    wr.velocity[0] = -v, wr.angular_velocity[1] = -spin;
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT, p = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(a, g, &w, 1e-2, &o), SKOG_OK);
    assert_int_equal(skog_tyre_step(b, g, &wr, 1e-2, &p), SKOG_OK);
    assert_near(p.fx, -o.fx, 1e-9 * o.fz);
    assert_near(p.fz, o.fz, 1e-9 * o.fz);
    assert_near(p.my, -o.my, 1e-9 * o.fz * r0);
    /* s = (V - v) / max(|V|, |v|) is odd in the direction of travel. */
    assert_near(p.slip_ratio, -o.slip_ratio, 1e-12);
    if (k == 50) assert_true(fabs(o.fx) > 0.05 * o.fz); /* there was a force to reverse */
  }
  skog_tyre_free(a);
  skog_tyre_free(b);
  skog_terrain_free(g);
}

static void turning_the_scene_leaves_tyre_frame_forces(void **state) {
  (void)state;
  /* A wheel heading along x and the same wheel heading 37 degrees to the
   * left, on a level plane: the same tyre-frame forces. */
  skog_terrain *g = flat_plane(0.8);
  skog_tyre *a = tyre_with(NULL, 0), *b = tyre_with(NULL, 0);
  const double r0 = param("UNLOADED_RADIUS"), psi = 37 * 3.14159265358979323846 / 180;
  const double c = cos(psi), s = sin(psi);
  for (int k = 0; k < 100; k++) {
    skog_wheel_state w = wheel_at(0.3, 0.1, r0 - 0.04 - 0.0002 * k);
    w.velocity[0] = 1.2, w.velocity[1] = -0.1, w.velocity[2] = -0.02;
    w.angular_velocity[1] = 1.1 / (r0 - 0.04), w.angular_velocity[2] = 0.1;
    skog_wheel_state v = w;
    for (int a3 = 0; a3 < 4; a3++) {
      double *src[4] = {w.centre, w.axis, w.velocity, w.angular_velocity};
      double *dst[4] = {v.centre, v.axis, v.velocity, v.angular_velocity};
      dst[a3][0] = c * src[a3][0] - s * src[a3][1];
      dst[a3][1] = s * src[a3][0] + c * src[a3][1];
    }
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT, p = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(a, g, &w, 1e-2, &o), SKOG_OK);
    assert_int_equal(skog_tyre_step(b, g, &v, 1e-2, &p), SKOG_OK);
    double tol = 1e-9 * o.fz;
    assert_near(p.fx, o.fx, tol);
    assert_near(p.fy, o.fy, tol);
    assert_near(p.fz, o.fz, tol);
    assert_near(p.mx, o.mx, tol * r0);
    assert_near(p.my, o.my, tol * r0);
    assert_near(p.mz, o.mz, tol * r0);
    /* The world-frame force turned with the scene. */
    assert_near(p.force[0], c * o.force[0] - s * o.force[1], tol);
    assert_near(p.force[1], s * o.force[0] + c * o.force[1], tol);
  }
  skog_tyre_free(a);
  skog_tyre_free(b);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(mirrored_terrain_mirrors_fy_mx_mz),
      cmocka_unit_test(reversed_travel_reverses_fx),
      cmocka_unit_test(turning_the_scene_leaves_tyre_frame_forces),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
