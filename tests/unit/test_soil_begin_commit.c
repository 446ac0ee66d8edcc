/* skog_tyre_step_soil in two halves (soil.h): skog_tyre_step_soil_begin,
 * which only reads the soil, and skog_tyre_step_soil_commit, which takes
 * the step into it.
 *  - A begin and its commit are skog_tyre_step_soil, to the bit: the
 *    forces of every step and every node's state.
 *  - Two tyres side by side (apart, as a machine's wheels are), begun on
 *    two threads and committed in order, are the two stepped one after
 *    the other with skog_tyre_step_soil, to the bit.
 *  - Two tyres on the same spot, both begun before either commits: each
 *    sees the soil as the round found it (the second the same forces as a
 *    tyre alone there), and the commits press in order.
 *  - Commit refuses (SKOG_EINVAL) a tyre whose last step was not a begin
 *    on that soil that succeeded, or whose soil was reset since, and takes
 *    a begun step once. */
#include <pthread.h>

#include "test_soil_tyre.h"

#define LOAD 30e3

/* The strip of test_soil_tyre.h, twice as wide: two tyres side by side. */
static skog_terrain *wide_strip(void) {
  return grid_of(flat_height, NULL, STRIP_NX, 2 * STRIP_NY - 1, STRIP_X0, 2 * STRIP_Y0, STRIP_H, 0.8);
}
#define STEPS 1500
#define DT 1e-3

/* A quarter car carrying LOAD along x at (x0, y) from height z. */
typedef struct {
  skog_tyre *t;
  double y, x, z, vz, rr;
} car;

static car car_at(double x0, double y) {
  car c = {tyre_file("tyres/forestry_600_55_26.5_100kPa.tir"), y, x0, 0.62, 0, 0.62};
  return c;
}

static skog_wheel_state car_wheel(const car *c) {
  const double v = 1.0;
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = c->x, w.centre[1] = c->y, w.centre[2] = c->z;
  w.velocity[0] = v, w.velocity[2] = c->vz;
  w.angular_velocity[1] = v / c->rr;
  return w;
}

/* The car moved on by the step's output. */
static void car_advance(car *c, const skog_tyre_output *o) {
  const double m = LOAD / 9.81, damp = 2 * sqrt(1e6 * m);
  if (o->elements_in_contact > 0 && o->rolling_radius > 0.3) c->rr = o->rolling_radius;
  c->vz += DT * (o->force[2] - LOAD - damp * c->vz) / m;
  c->z += DT * c->vz;
  c->x += 1.0 * DT;
}

/* Every field to the bit (the struct has no padding: doubles, then two ints). */
static int same_output(const skog_tyre_output *a, const skog_tyre_output *b) {
  return !memcmp(a, b, sizeof *a);
}

/* Every node of a in b and of b in a, to the bit; the nodes touched. */
static long same_soils(const skog_soil *a, const skog_soil *b) {
  soil_node_diff ab = soil_diff(a, b), ba = soil_diff(b, a);
  assert_int_equal(ab.differ, 0);
  assert_int_equal(ba.differ, 0);
  skog_soil_stats sa = SKOG_SOIL_STATS_INIT, sb = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(a, &sa);
  skog_soil_stats_get(b, &sb);
  assert_int_equal(sa.nodes_touched, sb.nodes_touched);
  assert_memory_equal(&sa.compaction_work, &sb.compaction_work, sizeof(double));
  assert_memory_equal(&sa.rut_depth_max, &sb.rut_depth_max, sizeof(double));
  return ab.nodes;
}

static void halves_are_the_whole_step(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s1 = soil_over(base, "forest_till_assumed.soil"),
            *s2 = soil_over(base, "forest_till_assumed.soil");
  car a = car_at(0.5, WHEEL_Y), b = car_at(0.5, WHEEL_Y);
  for (int k = 0; k < STEPS; k++) {
    skog_wheel_state wa = car_wheel(&a), wb = car_wheel(&b);
    skog_tyre_output oa = SKOG_TYRE_OUTPUT_INIT, ob = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step_soil(a.t, s1, &wa, DT, &oa), SKOG_OK);
    assert_int_equal(skog_tyre_step_soil_begin(b.t, s2, &wb, DT, &ob), SKOG_OK);
    assert_int_equal(skog_tyre_step_soil_commit(b.t, s2), SKOG_OK);
    if (!same_output(&oa, &ob)) fail_msg("step %d: the halves' output differs", k);
    car_advance(&a, &oa), car_advance(&b, &ob);
  }
  long nodes = same_soils(s1, s2);
  skog_soil_tyre_info ia = SKOG_SOIL_TYRE_INFO_INIT, ib = SKOG_SOIL_TYRE_INFO_INIT;
  assert_int_equal(skog_soil_tyre_info_get(s1, a.t, &ia), SKOG_OK);
  assert_int_equal(skog_soil_tyre_info_get(s2, b.t, &ib), SKOG_OK);
  assert_memory_equal(&ia.compaction_work, &ib.compaction_work, sizeof(double));
  assert_memory_equal(&ia.distance, &ib.distance, sizeof(double));
  print_message("%d steps, %ld nodes touched, the same to the bit; the rut's work %.6g J\n", STEPS,
                nodes, ia.compaction_work);
  assert_true(nodes > 1000 && ia.compaction_work > 0);
  skog_tyre_free(a.t), skog_tyre_free(b.t);
  skog_soil_free(s1), skog_soil_free(s2);
  skog_terrain_free(base);
}

/* One begin on a thread of its own. */
typedef struct {
  skog_tyre *t;
  const skog_soil *s;
  skog_wheel_state w;
  skog_tyre_output o;
  int rc;
} begin_job;

static void *begin_on_thread(void *p) {
  begin_job *j = p;
  j->o = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
  j->rc = skog_tyre_step_soil_begin(j->t, j->s, &j->w, DT, &j->o);
  return NULL;
}

static void threads_apart_are_one_after_another(void **state) {
  (void)state;
  skog_terrain *base = wide_strip();
  skog_soil *serial = soil_over(base, "forest_till_assumed.soil"),
            *round = soil_over(base, "forest_till_assumed.soil");
  /* 0.9 m apart across the strip: a tyre is 0.6 m wide */
  car sa = car_at(0.5, -0.45 + WHEEL_Y), sb = car_at(0.5, 0.45 + WHEEL_Y);
  car ra = car_at(0.5, -0.45 + WHEEL_Y), rb = car_at(0.5, 0.45 + WHEEL_Y);
  for (int k = 0; k < STEPS; k++) {
    skog_tyre_output oa = SKOG_TYRE_OUTPUT_INIT, ob = SKOG_TYRE_OUTPUT_INIT;
    skog_wheel_state wa = car_wheel(&sa), wb = car_wheel(&sb);
    assert_int_equal(skog_tyre_step_soil(sa.t, serial, &wa, DT, &oa), SKOG_OK);
    assert_int_equal(skog_tyre_step_soil(sb.t, serial, &wb, DT, &ob), SKOG_OK);
    begin_job ja = {ra.t, round, car_wheel(&ra), SKOG_TYRE_OUTPUT_INIT, -1};
    begin_job jb = {rb.t, round, car_wheel(&rb), SKOG_TYRE_OUTPUT_INIT, -1};
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, begin_on_thread, &jb), 0);
    begin_on_thread(&ja);
    pthread_join(th, NULL);
    assert_int_equal(ja.rc, SKOG_OK);
    assert_int_equal(jb.rc, SKOG_OK);
    assert_int_equal(skog_tyre_step_soil_commit(ra.t, round), SKOG_OK);
    assert_int_equal(skog_tyre_step_soil_commit(rb.t, round), SKOG_OK);
    if (!same_output(&oa, &ja.o) || !same_output(&ob, &jb.o))
      fail_msg("step %d: the round's output differs from one tyre after the other", k);
    car_advance(&sa, &oa), car_advance(&sb, &ob), car_advance(&ra, &ja.o), car_advance(&rb, &jb.o);
  }
  long nodes = same_soils(serial, round);
  print_message("two tyres %d steps, begun on two threads: %ld nodes touched, the same to the bit\n",
                STEPS, nodes);
  assert_true(nodes > 2000);
  car *cars[4] = {&sa, &sb, &ra, &rb};
  for (int k = 0; k < 4; k++) skog_tyre_free(cars[k]->t);
  skog_soil_free(serial), skog_soil_free(round);
  skog_terrain_free(base);
}

static void a_round_sees_the_soil_as_it_found_it(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "forest_till_assumed.soil"),
            *alone = soil_over(base, "forest_till_assumed.soil");
  car a = car_at(0.5, WHEEL_Y), b = car_at(0.5, WHEEL_Y), c = car_at(0.5, WHEEL_Y);
  skog_wheel_state w = car_wheel(&a);
  skog_tyre_output oa = SKOG_TYRE_OUTPUT_INIT, ob = SKOG_TYRE_OUTPUT_INIT,
                   oc = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &oa), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_begin(b.t, s, &w, DT, &ob), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil(c.t, alone, &w, DT, &oc), SKOG_OK);
  assert_true(oa.force[2] > 1e3);
  assert_true(same_output(&oa, &oc) && same_output(&ob, &oc));
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_commit(b.t, s), SKOG_OK);
  /* the second press finds the nodes at the first's sinkage: no more work */
  skog_soil_tyre_info ia = SKOG_SOIL_TYRE_INFO_INIT, ib = SKOG_SOIL_TYRE_INFO_INIT;
  assert_int_equal(skog_soil_tyre_info_get(s, a.t, &ia), SKOG_OK);
  assert_int_equal(skog_soil_tyre_info_get(s, b.t, &ib), SKOG_OK);
  assert_true(ia.compaction_work > 0);
  assert_true(ib.compaction_work == 0);
  same_soils(s, alone);
  skog_tyre_free(a.t), skog_tyre_free(b.t), skog_tyre_free(c.t);
  skog_soil_free(s), skog_soil_free(alone);
  skog_terrain_free(base);
}

static void commit_takes_a_begun_step_once(void **state) {
  (void)state;
  skog_terrain *base = strip();
  skog_soil *s = soil_over(base, "forest_till_assumed.soil"),
            *other = soil_over(base, "forest_till_assumed.soil");
  car a = car_at(0.5, WHEEL_Y);
  skog_wheel_state w = car_wheel(&a);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL); /* never stepped */
  assert_int_equal(skog_tyre_step_soil_commit(NULL, s), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, NULL), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, other), SKOG_EINVAL); /* another soil */
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL); /* once */
  /* a step that is not a begin leaves nothing to commit */
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step(a.t, base, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil(a.t, s, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  /* nor does a begin that failed, or a reset */
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, -1.0, &o), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  skog_tyre_reset(a.t);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  /* a soil reset since the begin: the nodes the begin found are gone */
  assert_int_equal(skog_tyre_step_soil_begin(a.t, s, &w, DT, &o), SKOG_OK);
  skog_soil_reset(s);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_commit(a.t, s), SKOG_EINVAL);
  assert_int_equal(skog_tyre_step_soil_begin(a.t, NULL, &w, DT, &o), SKOG_EINVAL);
  skog_tyre_free(a.t);
  skog_soil_free(s), skog_soil_free(other);
  skog_terrain_free(base);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(halves_are_the_whole_step),
      cmocka_unit_test(threads_apart_are_one_after_another),
      cmocka_unit_test(a_round_sees_the_soil_as_it_found_it),
      cmocka_unit_test(commit_takes_a_begun_step_once),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
