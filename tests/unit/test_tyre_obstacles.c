/* The tyre on obstacles: the interradial term on a narrow cleat and on flat
 * ground, a stone under one shoulder, and the enveloping force of a step. */
#include "test_tyre_util.h"

/* A level plane with one box obstacle (centre, half extents). */
static skog_terrain *plane_with_box(double cx, double cy, double cz, double hx, double hy,
                                    double hz) {
  skog_terrain *t = flat_plane(0.8);
  skog_obstacle o = SKOG_OBSTACLE_INIT;
  o.kind = SKOG_OBSTACLE_BOX;
  o.centre[0] = cx, o.centre[1] = cy, o.centre[2] = cz;
  o.size[0] = hx, o.size[1] = hy, o.size[2] = hz;
  skog_error err;
  assert_skog_ok(skog_terrain_add_obstacle(t, &o, &err), &err);
  return t;
}

static void narrow_cleat_is_stiffer_with_interradial_springs(void **state) {
  (void)state;
  /* A cleat 3 cm wide and 5 cm high across the whole tyre under the
   * centre; the wheel pressed 6-9 cm onto it, so that the tread beside it
   * touches the ground too. The cleat's elements are pushed in far more
   * than their neighbours: (2) loads them by k (2 d_i - d_i-1 - d_i+1) and
   * the neighbours' negative terms are clamped at zero (§4), so the wheel
   * needs more force. Measured at N = 72: +50 % at 6 cm, falling to +1 %
   * at 9 cm, where the ground carries most of the load. Asserted: more at
   * every deflection, and more than 5 % more up to 8 cm. (A cleat narrower
   * than the element spacing, touched alone, meets runs of one element and
   * so no interradial term at all.) */
  skog_terrain *g = plane_with_box(0, 0, 0.025, 0.015, 1.0, 0.025);
  const tyre_key with_k[] = {{"K_INTERRADIAL", param("K_INTERRADIAL")}};
  const tyre_key without_k[] = {{"K_INTERRADIAL", 0}};
  skog_tyre *a = tyre_with(with_k, 1), *b = tyre_with(without_k, 1);
  double r0 = param("UNLOADED_RADIUS");
  for (int mm = 60; mm <= 90; mm += 5) {
    skog_wheel_state w = wheel_at(0, 0, r0 + 0.05 - 1e-3 * mm);
    double fa = press(a, g, &w).fz, fb = press(b, g, &w).fz;
    print_message("cleat, centre deflection %d mm: Fz %.0f N with k, %.0f N without (%+.1f %%)\n",
                  mm, fa, fb, 100 * (fa / fb - 1));
    assert_true(fa > fb);
    if (mm <= 80) assert_true(fa > 1.05 * fb);
  }
  skog_tyre_free(a);
  skog_tyre_free(b);
  skog_terrain_free(g);
}

static void interradial_difference_on_flat_ground(void **state) {
  (void)state;
  /* The same comparison on flat ground, every millimetre from 2 to 15 cm.
   * Inside a run the interradial terms sum to zero; what is left is the
   * clamping at the run ends, which jumps as elements enter contact. For
   * the default tyre (whose crown drop gives the shoulder discs short
   * runs) it stays below 11 % (measured 10.5 %, typically 0.2-5 %);
   * without crown drop below 2 % (test_tyre_flat.c). */
  skog_terrain *g = flat_plane(0.8);
  /* The first build's literal form (INTERRADIAL_MODEL = 0); the ring's
   * flat-ground share is test_tyre_ring_tyre.c's. */
  const tyre_key literal[] = {{"INTERRADIAL_MODEL", 0}};
  const tyre_key without_k[] = {{"K_INTERRADIAL", 0}};
  skog_tyre *a = tyre_with(literal, 1), *b = tyre_with(without_k, 1);
  double r0 = param("UNLOADED_RADIUS"), worst = 0, sum = 0;
  int n = 0;
  for (int mm = 20; mm <= 150; mm++) {
    skog_wheel_state w = wheel_at(0, 0, r0 - 1e-3 * mm);
    double e = press(a, g, &w).fz / press(b, g, &w).fz - 1;
    assert_true(e >= -1e-12); /* clamping only ever adds */
    worst = fmax(worst, e);
    sum += e, n++;
  }
  print_message("flat ground, 2-15 cm: interradial share of Fz at most %.2f %%, mean %.2f %%\n",
                100 * worst, 100 * sum / n);
  assert_true(worst < 0.11);
  skog_tyre_free(a);
  skog_tyre_free(b);
  skog_terrain_free(g);
}

static void stone_under_one_shoulder(void **state) {
  (void)state;
  /* A stone (a box 30 x 10 cm, 8 cm high) under the left shoulder only,
   * the wheel held so that nothing else touches. The load is carried by
   * the discs over it, and the moment about the forward axis lifts the
   * left side: Mx > 0 tips the wheel away from the stone. Mirrored, the
   * other way. */
  const double W = param("WIDTH"), r0 = param("UNLOADED_RADIUS");
  skog_tyre *t = tyre_with(NULL, 0);
  for (int side = -1; side <= 1; side += 2) {
    double ys = side * (0.5 * W - 0.5 * W / 5); /* under the outermost disc */
    skog_terrain *g = plane_with_box(0, ys, 0.04, 0.15, 0.05, 0.04);
    skog_wheel_state w = wheel_at(0, 0, r0 + 0.08 - 0.03);
    skog_tyre_output o = press(t, g, &w);
    double load[5];
    disc_loads(t, load, 5);
    print_message("stone at y = %+.2f m: Fz %.0f N, Mx %.0f N m, disc loads %.0f %.0f %.0f %.0f %.0f\n",
                  ys, o.fz, o.mx, load[0], load[1], load[2], load[3], load[4]);
    assert_true(o.fz > 1000);
    /* Disc 0 is the rightmost (y < 0). */
    int over = side > 0 ? 4 : 0;
    assert_true(load[over] > 0.5 * (load[0] + load[1] + load[2] + load[3] + load[4]));
    for (int j = 0; j < 5; j++)
      if (side * (j - 2) < 0) assert_true(load[j] == 0); /* the far side carries nothing */
    if (side > 0)
      assert_true(o.mx > 0.8 * o.fz * 0.5 * W * 0.6); /* about Fz times the arm, with margin */
    else
      assert_true(o.mx < -0.8 * o.fz * 0.5 * W * 0.6);
    assert_true(o.flags & SKOG_TYRE_CONTACT);
    skog_terrain_free(g);
  }
  skog_tyre_free(t);
}

/* A smooth step up of height H at x = x_step, 2 cm rise, on a grid. */
static double step_height(double x, double y, const void *ctx) {
  (void)y;
  const double *s = ctx;
  return s[1] * 0.5 * (1 + tanh((x - s[0]) / 0.01));
}

static void step_ahead_pushes_the_wheel_back(void **state) {
  (void)state;
  /* A step 8 cm high 25 cm ahead of the wheel centre, the wheel resting on
   * the lower ground with 3 cm of deflection: the front elements meet the
   * step's edge and push the centre back and up (§5, the enveloping force
   * that (6) alone leaves out). Once on a box obstacle, once on a grid. */
  const double r0 = param("UNLOADED_RADIUS");
  skog_tyre *t = tyre_with(NULL, 0);
  skog_terrain *box = plane_with_box(0.25 + 1.0, 0, 0.04, 1.0, 1.0, 0.04);
  const double s[2] = {0.25, 0.08};
  skog_terrain *grid = grid_of(step_height, s, 201, 81, -1.0, -0.8, 0.01, 0.8);
  skog_terrain *terrains[2] = {box, grid};
  for (int k = 0; k < 2; k++) {
    skog_wheel_state w = wheel_at(0, 0, r0 - 0.03);
    skog_tyre_output o = press(t, terrains[k], &w);
    print_message("%s step: Fx %.0f N, Fz %.0f N, %d elements in contact\n", k ? "grid" : "box",
                  o.force[0], o.force[2], o.elements_in_contact);
    assert_true(o.force[0] < -0.1 * o.force[2]); /* clearly backwards, away from the step */
    assert_true(o.force[2] > 0);
    /* Without the step the same wheel feels no horizontal force. */
    skog_terrain *flat = flat_plane(0.8);
    skog_tyre_output f = press(t, flat, &w);
    assert_near(f.force[0], 0, 1e-9 * f.force[2]);
    skog_terrain_free(flat);
  }
  skog_terrain_free(box);
  skog_terrain_free(grid);
  skog_tyre_free(t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(narrow_cleat_is_stiffer_with_interradial_springs),
      cmocka_unit_test(interradial_difference_on_flat_ground),
      cmocka_unit_test(stone_under_one_shoulder),
      cmocka_unit_test(step_ahead_pushes_the_wheel_back),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
