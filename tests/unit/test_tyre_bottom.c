/* Bottoming: the hub pressed down to the ground and below. Until a disc
 * centre reaches the ground the force rises with every millimetre; from
 * there on the step refuses (SKOG_ERANGE, output zeroed) rather than give
 * a force: the first build fell from 6.3 MN at 2 cm above the ground to
 * 0 N at 0 m with all its elements "in contact", status OK. */
#include "test_tyre_util.h"

static int step_at(skog_tyre *t, const skog_terrain *g, skog_wheel_state w, skog_tyre_output *o) {
  *o = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
  skog_tyre_reset(t);
  return skog_tyre_step(t, g, &w, 1e-3, o);
}

static void force_rises_to_the_ground_then_is_refused(void **state) {
  (void)state;
  skog_terrain *g = flat_plane(0.8);
  skog_tyre *t = tyre_with(NULL, 0);
  double r0 = param("UNLOADED_RADIUS"), prev = 0;
  skog_tyre_output o;
  /* hub heights from r0 - 5 cm down to 1 mm above the ground */
  for (int mm = (int)(1000 * r0) - 50; mm >= 1; mm--) {
    assert_int_equal(step_at(t, g, wheel_at(0, 0, 1e-3 * mm), &o), SKOG_OK);
    if (!(o.fz >= prev)) {
      print_error("Fz %.6g N at hub height %d mm is below %.6g N a millimetre higher\n", o.fz, mm, prev);
      fail();
    }
    prev = o.fz;
  }
  assert_true(prev > 1e6); /* meganewtons near the ground: nothing near zero */
  for (int k = 0; k <= 2; k++) {
    double z[3] = {0, -0.02, -0.3};
    assert_int_equal(step_at(t, g, wheel_at(0, 0, z[k]), &o), SKOG_ERANGE);
    assert_true(o.fz == 0 && o.force[2] == 0 && o.elements_in_contact == 0);
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

/* A cambered wheel bottoms when its lowest disc centre reaches the ground,
 * though the wheel centre is still above it. */
static void a_tilted_wheel_bottoms_on_its_lowest_disc(void **state) {
  (void)state;
  skog_terrain *g = flat_plane(0.8);
  skog_tyre *t = tyre_with(NULL, 0);
  double W = param("WIDTH"), y_out = 0.5 * 4 * W / 5; /* the outer disc's offset, 5 discs */
  skog_wheel_state w = wheel_at(0, 0, 0.5 * y_out);
  double tilt = 3.14159265358979323846 / 4; /* axis 45 degrees from the horizontal */
  w.axis[0] = 0, w.axis[1] = cos(tilt), w.axis[2] = sin(tilt);
  skog_tyre_output o;
  /* the disc at -y_out sits y_out sin(45) ~ 0.7 y_out lower: below ground */
  assert_int_equal(step_at(t, g, w, &o), SKOG_ERANGE);
  w.centre[2] = 1.0 * y_out; /* now every disc centre is above the ground */
  assert_int_equal(step_at(t, g, w, &o), SKOG_OK);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(force_rises_to_the_ground_then_is_refused),
      cmocka_unit_test(a_tilted_wheel_bottoms_on_its_lowest_disc),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
