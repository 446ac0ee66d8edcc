/* Eight tyres on two threads, sharing one terrain (a stony grid with
 * obstacles on it), give results identical to the same eight on one
 * thread: the terrain is read-only, each tyre keeps its own state, and the
 * library has no global mutable state. */
#include <pthread.h>

#include "test_tyre_util.h"

#define TYRES 8
#define STEPS 400

static double bumps(double x, double y, const void *ctx) {
  (void)ctx;
  return 0.03 * sin(3 * x) * cos(2 * y) + 0.02 * fmax(0, 1 - 30 * ((x - 2) * (x - 2) + y * y));
}

typedef struct {
  const skog_terrain *terrain;
  skog_tyre *tyre[TYRES];
  skog_tyre_output out[TYRES][STEPS];
  int first, count;
  int failures; /* steps that did not return SKOG_OK (asserted by the main thread) */
} job;

/* Tyre k's own path: its own lane, speed, slip and drift. */
static void run_tyre(job *j, int k) {
  const double r0 = 0.6666;
  for (int s = 0; s < STEPS; s++) {
    skog_wheel_state w = wheel_at(0.2 + 0.005 * (1 + 0.1 * k) * s, -1.2 + 0.3 * k, r0 - 0.03);
    w.velocity[0] = 0.5 * (1 + 0.1 * k), w.velocity[1] = 0.02 * (k - 4);
    w.angular_velocity[1] = (1 + 0.02 * k) * w.velocity[0] / (r0 - 0.04);
    j->out[k][s].struct_size = sizeof j->out[k][s];
    if (skog_tyre_step(j->tyre[k], j->terrain, &w, 1e-2, &j->out[k][s]) != SKOG_OK) j->failures++;
  }
}

static void *worker(void *arg) {
  job *j = arg;
  for (int k = j->first; k < j->first + j->count; k++) run_tyre(j, k);
  return NULL;
}

static void eight_tyres_two_threads(void **state) {
  (void)state;
  skog_terrain *g = grid_of(bumps, NULL, 301, 161, -0.5, -1.6, 0.02, 0.7);
  skog_obstacle ob = SKOG_OBSTACLE_INIT;
  ob.kind = SKOG_OBSTACLE_ELLIPSOID;
  ob.centre[0] = 1.2, ob.centre[1] = -0.3, ob.centre[2] = 0.0;
  ob.size[0] = ob.size[1] = 0.12, ob.size[2] = 0.07;
  skog_error err;
  assert_skog_ok(skog_terrain_add_obstacle(g, &ob, &err), &err);

  job *one = calloc(1, sizeof *one), *two = calloc(1, sizeof *two);
  assert_non_null(one);
  assert_non_null(two);
  one->terrain = two->terrain = g;
  for (int k = 0; k < TYRES; k++) {
    one->tyre[k] = tyre_with(NULL, 0);
    two->tyre[k] = tyre_with(NULL, 0);
  }
  /* One thread, all eight in turn. */
  one->first = 0, one->count = TYRES;
  worker(one);
  /* Two threads, four each, at the same time, on the shared terrain; each
   * thread has its own job (the same fresh tyres, its own outputs). */
  job *part[2];
  pthread_t th[2];
  for (int h = 0; h < 2; h++) {
    part[h] = calloc(1, sizeof *part[h]);
    assert_non_null(part[h]);
    part[h]->terrain = g;
    for (int k = 0; k < TYRES; k++) part[h]->tyre[k] = two->tyre[k];
    part[h]->first = 4 * h, part[h]->count = 4;
  }
  for (int h = 0; h < 2; h++) assert_int_equal(pthread_create(&th[h], NULL, worker, part[h]), 0);
  for (int h = 0; h < 2; h++) assert_int_equal(pthread_join(th[h], NULL), 0);
  assert_int_equal(one->failures + part[0]->failures + part[1]->failures, 0);
  int touched = 0;
  for (int k = 0; k < TYRES; k++) {
    const job *src = part[k / 4];
    assert_memory_equal(src->out[k], one->out[k], sizeof one->out[k]);
    for (int s = 0; s < STEPS; s++) touched += one->out[k][s].elements_in_contact > 0;
  }
  assert_true(touched > TYRES * STEPS / 2); /* they did stand on the ground */
  for (int k = 0; k < TYRES; k++) {
    skog_tyre_free(one->tyre[k]);
    skog_tyre_free(two->tyre[k]);
  }
  free(part[0]);
  free(part[1]);
  free(one);
  free(two);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(eight_tyres_two_threads),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
