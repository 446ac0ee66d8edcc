/* Robustness: invalid input gives SKOG_EINVAL with the output zeroed and
 * the states untouched; nothing non-finite ever comes out; no contact far
 * above the ground; the outside flag off the grid; the struct_size rules
 * of the output and of the element accessor. */
#include "test_tyre_util.h"

/* Every byte of the output after struct_size is zero. */
static int output_is_zero(const skog_tyre_output *o) {
  const unsigned char *b = (const unsigned char *)o;
  for (size_t k = sizeof o->struct_size; k < sizeof *o; k++)
    if (b[k] != 0) return 0;
  return 1;
}

static int output_is_finite(const skog_tyre_output *o) {
  const double *d = (const double *)(const void *)&o->force[0];
  const double *end = (const double *)(const void *)&o->elements_in_contact;
  for (; d < end; d++)
    if (!isfinite(*d)) return 0;
  return 1;
}

static skog_tyre_output garbage_output(void) {
  skog_tyre_output o;
  memset(&o, 0x5a, sizeof o);
  o.struct_size = sizeof o;
  return o;
}

static void non_finite_input_is_refused(void **state) {
  (void)state;
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *g = flat_plane(0.8);
  const double r0 = param("UNLOADED_RADIUS");
  const double bad[3] = {NAN, INFINITY, -INFINITY};
  skog_wheel_state good = wheel_at(0, 0, r0 - 0.05);
  good.velocity[0] = 1, good.angular_velocity[1] = 1.1 / (r0 - 0.05);
  for (int b = 0; b < 3; b++)
    for (int field = 0; field < 4; field++)
      for (int k = 0; k < 3; k++) {
        /* A reference run: two good steps. */
        skog_tyre_output ref = SKOG_TYRE_OUTPUT_INIT, o = SKOG_TYRE_OUTPUT_INIT;
        skog_tyre_reset(t);
        assert_int_equal(skog_tyre_step(t, g, &good, 1e-3, &ref), SKOG_OK);
        assert_int_equal(skog_tyre_step(t, g, &good, 1e-3, &ref), SKOG_OK);
        /* The same with a bad step between: refused, zeroed, no effect. */
        skog_tyre_reset(t);
        assert_int_equal(skog_tyre_step(t, g, &good, 1e-3, &o), SKOG_OK);
        skog_wheel_state w = good;
        double *v[4] = {w.centre, w.axis, w.velocity, w.angular_velocity};
        v[field][k] = bad[b];
        skog_tyre_output z = garbage_output();
        assert_int_equal(skog_tyre_step(t, g, &w, 1e-3, &z), SKOG_EINVAL);
        assert_true(output_is_zero(&z));
        assert_int_equal(z.struct_size, sizeof z);
        assert_int_equal(skog_tyre_step(t, g, &good, 1e-3, &o), SKOG_OK);
        assert_memory_equal(&o, &ref, sizeof o);
      }
  const double bad_dt[] = {NAN, INFINITY, -INFINITY, 0, -1e-3};
  for (size_t k = 0; k < sizeof bad_dt / sizeof bad_dt[0]; k++) {
    skog_tyre_output z = garbage_output();
    assert_int_equal(skog_tyre_step(t, g, &good, bad_dt[k], &z), SKOG_EINVAL);
    assert_true(output_is_zero(&z));
  }
  /* NULLs, a zero axis, a wheel state too small to be one. */
  skog_tyre_output z = garbage_output();
  assert_int_equal(skog_tyre_step(NULL, g, &good, 1e-3, &z), SKOG_EINVAL);
  assert_true(output_is_zero(&z));
  z = garbage_output();
  assert_int_equal(skog_tyre_step(t, NULL, &good, 1e-3, &z), SKOG_EINVAL);
  assert_true(output_is_zero(&z));
  z = garbage_output();
  assert_int_equal(skog_tyre_step(t, g, NULL, 1e-3, &z), SKOG_EINVAL);
  assert_true(output_is_zero(&z));
  assert_int_equal(skog_tyre_step(t, g, &good, 1e-3, NULL), SKOG_EINVAL);
  skog_wheel_state w = good;
  w.axis[0] = w.axis[1] = w.axis[2] = 0;
  z = garbage_output();
  assert_int_equal(skog_tyre_step(t, g, &w, 1e-3, &z), SKOG_EINVAL);
  assert_true(output_is_zero(&z));
  w = good;
  w.struct_size = 0;
  assert_int_equal(skog_tyre_step(t, g, &w, 1e-3, &z), SKOG_EINVAL);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void nothing_non_finite_comes_out(void **state) {
  (void)state;
  /* Random wheels, some absurd (1e6 m away, 1e3 m/s, any axis), over a
   * plane, a sloped plane and a stony grid: every step either succeeds with
   * finite numbers or refuses. */
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *ground[3] = {flat_plane(0.8), NULL, NULL};
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0.3, 0.7, -0.4, 0.6, &ground[1], &err), &err);
  double z[64 * 64];
  for (int k = 0; k < 64 * 64; k++) z[k] = 0.05 * sin(k * 0.37) * cos(k * 0.11);
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = d.ny = 64, d.x0 = d.y0 = -0.64, d.dx = d.dy = 0.02, d.z = z;
  assert_skog_ok(skog_terrain_create_grid(&d, &ground[2], &err), &err);
  unsigned long seed = 99;
  int ok = 0, bottomed = 0;
  for (int k = 0; k < 3000; k++) {
    double r[13];
    for (int m = 0; m < 13; m++) {
      seed = seed * 6364136223846793005UL + 1442695040888963407UL;
      r[m] = (double)(seed >> 11) / 9007199254740992.0 * 2 - 1;
    }
    double scale = k % 10 == 0 ? 1e6 : k % 10 == 1 ? 1e3 : 1;
    skog_wheel_state w = wheel_at(0.5 * r[0] * scale, 0.5 * r[1] * scale, 0.7 + 0.4 * r[2]);
    w.axis[0] = r[3], w.axis[1] = r[4], w.axis[2] = r[5];
    for (int m = 0; m < 3; m++) {
      w.velocity[m] = 5 * r[6 + m] * scale;
      w.angular_velocity[m] = 10 * r[9 + m] * scale;
    }
    double dt = k % 7 == 0 ? 10 : 1e-3 * (1.5 + r[12]);
    skog_tyre_output o = garbage_output();
    int rc = skog_tyre_step(t, ground[k % 3], &w, dt, &o);
    if (rc == SKOG_OK) {
      ok++;
      assert_true(output_is_finite(&o));
    } else {
      assert_true(rc < 0);
      assert_true(output_is_zero(&o));
      /* a hub at or below the ground (the sloped plane far out): bottomed */
      bottomed += rc == SKOG_ERANGE;
    }
  }
  print_message("%d of 3000 steps succeeded, %d bottomed\n", ok, bottomed);
  assert_true(ok + bottomed > 2900);
  assert_true(ok > 2000);
  for (int k = 0; k < 3; k++) skog_terrain_free(ground[k]);
  skog_tyre_free(t);
}

static void far_above_the_ground(void **state) {
  (void)state;
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *g = flat_plane(0.8);
  skog_wheel_state w = wheel_at(1, 2, 3.0);
  w.velocity[0] = 2, w.angular_velocity[1] = 5;
  skog_tyre_output o = press(t, g, &w);
  for (int k = 0; k < 3; k++) {
    assert_true(o.force[k] == 0 && o.moment[k] == 0);
  }
  assert_int_equal(o.flags & SKOG_TYRE_CONTACT, 0);
  assert_int_equal(o.elements_in_contact, 0);
  assert_true(o.area_elements == 0 && o.area_superellipse == 0 && o.mean_pressure == 0);
  assert_near(o.rolling_radius, param("UNLOADED_RADIUS"), 0);
  /* Just touching: the contact flag comes on with the first element. */
  w.centre[2] = param("UNLOADED_RADIUS") - 1e-4;
  o = press(t, g, &w);
  assert_true(o.flags & SKOG_TYRE_CONTACT);
  assert_true(o.elements_in_contact >= 1 && o.fz > 0);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static double gentle(double x, double y, const void *ctx) {
  (void)ctx;
  return 0.02 * sin(x) * cos(y);
}

static void leaving_the_grid_sets_outside(void **state) {
  (void)state;
  /* A 2 m x 2 m grid from (0, 0). */
  skog_terrain *g = grid_of(gentle, NULL, 101, 101, 0, 0, 0.02, 0.8);
  const double r0 = param("UNLOADED_RADIUS");
  for (int mode = 0; mode <= 1; mode++) {
    const tyre_key keys[] = {{"OUTSIDE_MODE", mode}};
    skog_tyre *t = tyre_with(keys, 1);
    skog_wheel_state in = wheel_at(1, 1, r0 - 0.04);
    skog_tyre_output o = press(t, g, &in);
    assert_int_equal(o.flags & SKOG_TYRE_OUTSIDE, 0);
    assert_true(o.flags & SKOG_TYRE_CONTACT);
    /* Half over the edge, then wholly beyond it. */
    skog_wheel_state edge = wheel_at(2.0, 1, r0 - 0.04), off = wheel_at(3.5, 1, r0 - 0.04);
    o = press(t, g, &edge);
    assert_true(o.flags & SKOG_TYRE_OUTSIDE);
    assert_true(o.flags & SKOG_TYRE_CONTACT);
    o = press(t, g, &off);
    assert_true(o.flags & SKOG_TYRE_OUTSIDE);
    if (mode == 0) {
      /* Edge height held: the wheel still stands on the held surface. */
      assert_true(o.flags & SKOG_TYRE_CONTACT);
      assert_true(o.fz > 1000);
    } else {
      /* No contact off the grid. */
      assert_int_equal(o.flags & SKOG_TYRE_CONTACT, 0);
      assert_true(o.fz == 0);
    }
    skog_tyre_free(t);
  }
  skog_terrain_free(g);
}

static void output_struct_size_is_respected(void **state) {
  (void)state;
  /* A caller with an older, shorter output struct gets only that much. */
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *g = flat_plane(0.8);
  skog_wheel_state w = wheel_at(0, 0, param("UNLOADED_RADIUS") - 0.05);
  skog_tyre_output full = press(t, g, &w);
  unsigned char buf[sizeof(skog_tyre_output) + 16];
  memset(buf, 0xa5, sizeof buf);
  size_t size = offsetof(skog_tyre_output, slip_ratio);
  memcpy(buf, &size, sizeof size);
  skog_tyre_reset(t);
  assert_int_equal(skog_tyre_step(t, g, &w, 1e-3, (skog_tyre_output *)(void *)buf), SKOG_OK);
  assert_memory_equal(buf + sizeof size, (unsigned char *)&full + sizeof size, size - sizeof size);
  for (size_t k = size; k < sizeof buf; k++) assert_int_equal(buf[k], 0xa5);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void elements_accessor(void **state) {
  (void)state;
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *g = flat_plane(0.8);
  const double r0 = param("UNLOADED_RADIUS");
  skog_wheel_state w = wheel_at(0.4, -0.3, r0 - 0.05);
  skog_tyre_output o = press(t, g, &w);
  size_t n = skog_tyre_element_count(t);
  assert_int_equal(n, 5 * 72);
  assert_int_equal(skog_tyre_element_count(NULL), 0);

  /* A stride larger than the struct: the library writes each element's
   * own size and leaves the rest of each slot alone. */
  const size_t stride = sizeof(skog_tyre_element) + 24;
  unsigned char *buf = malloc(n * stride);
  assert_non_null(buf);
  memset(buf, 0x77, n * stride);
  memcpy(buf, &stride, sizeof stride);
  assert_int_equal(skog_tyre_elements(t, (skog_tyre_element *)(void *)buf, n), (int)n);
  int in_contact = 0;
  double force = 0;
  for (size_t k = 0; k < n; k++) {
    skog_tyre_element e;
    memcpy(&e, buf + k * stride, sizeof e);
    assert_int_equal(e.struct_size, stride);
    assert_int_equal(e.disc, (int)(k / 72));
    assert_int_equal(e.index, (int)(k % 72));
    for (size_t b = sizeof e; b < stride; b++) assert_int_equal(buf[k * stride + b], 0x77);
    if (e.index == 0) {
      assert_near(e.theta, 0.5 * 3.14159265358979323846, 1e-15); /* straight down */
    }
    if (e.in_contact) {
      in_contact++;
      force += e.force * cos(e.theta - 0.5 * 3.14159265358979323846);
      /* In contact means d > 0 and the ground pushing (§4). */
      assert_true(e.deflection > 0 && e.force >= 0 && e.pressure >= 0);
      assert_near(e.tip[2], 0, 1e-9); /* contact points lie on the plane */
    } else {
      /* Free: no force; the ring may deflect it, never below the ground. */
      assert_true(e.deflection >= 0 && e.force == 0);
      assert_true(e.tip[2] > -1e-9);
    }
  }
  assert_int_equal(in_contact, o.elements_in_contact);
  assert_near(force, o.fz, 1e-9 * o.fz);
  free(buf);

  /* Fewer than all: only those. A NULL buffer: refused. */
  skog_tyre_element few[3];
  memset(few, 0, sizeof few);
  few[0].struct_size = sizeof few[0];
  assert_int_equal(skog_tyre_elements(t, few, 3), 3);
  assert_int_equal(few[2].index, 2);
  assert_int_equal(skog_tyre_elements(t, NULL, 3), SKOG_EINVAL);
  assert_int_equal(skog_tyre_elements(NULL, few, 3), SKOG_EINVAL);
  assert_int_equal(skog_tyre_elements(t, few, 0), 0);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static int failing_sample(void *user, double x, double y, skog_terrain_point *out) {
  (void)user, (void)x, (void)y;
  out->z = out->dzdx = out->dzdy = 0, out->mu = 0.8;
  return SKOG_ECALLBACK;
}

static void callback_errors_come_through(void **state) {
  (void)state;
  skog_terrain_ops ops = SKOG_TERRAIN_OPS_INIT;
  ops.sample = failing_sample;
  skog_terrain *g = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_callback(&ops, NULL, &g, &err), &err);
  skog_tyre *t = tyre_with(NULL, 0);
  skog_wheel_state w = wheel_at(0, 0, 0.6);
  skog_tyre_output o = garbage_output();
  int rc = skog_tyre_step(t, g, &w, 1e-3, &o);
  assert_true(rc < 0);
  assert_true(output_is_zero(&o));
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void create_refuses_bad_params(void **state) {
  (void)state;
  skog_tyre *t = (skog_tyre *)(void *)1;
  skog_error err;
  assert_int_equal(skog_tyre_create(NULL, &t, &err), SKOG_EINVAL);
  assert_null(t);
  skog_tyre_params *p = params_with(NULL, 0);
  assert_int_equal(skog_tyre_create(p, NULL, &err), SKOG_EINVAL);
  /* A struct filled by hand with an even disc count. */
  struct skog_tyre_params copy = *p;
  copy.discs = 4;
  assert_int_equal(skog_tyre_create(&copy, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "DISCS"));
  copy = *p;
  copy.k1 = NAN;
  assert_int_equal(skog_tyre_create(&copy, &t, &err), SKOG_EINVAL);
  skog_tyre_params_free(p);
  skog_tyre_free(NULL);
  skog_tyre_reset(NULL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(non_finite_input_is_refused),
      cmocka_unit_test(nothing_non_finite_comes_out),
      cmocka_unit_test(far_above_the_ground),
      cmocka_unit_test(leaving_the_grid_sets_outside),
      cmocka_unit_test(output_struct_size_is_respected),
      cmocka_unit_test(elements_accessor),
      cmocka_unit_test(callback_errors_come_through),
      cmocka_unit_test(create_refuses_bad_params),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
