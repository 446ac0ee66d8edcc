/* A terrain is read-only once built and may be shared: four threads doing
 * many samples and raycasts at once on one stony grid (bicubic and
 * bilinear) get results bit-identical to one thread doing the same. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#define THREADS 4
#define QUERIES 20000

typedef struct {
  double x, y;          /* a sample point */
  double o[3], d[3], L; /* a ray */
} query;

typedef struct {
  int sample_rc, ray_rc;
  skog_terrain_point p, hit;
  double dist;
} answer;

typedef struct {
  const skog_terrain *t;
  const query *q;
  answer *a;
  int start; /* each thread begins at its own offset, so that they differ in order */
} job;

static uint64_t rng_state;
static double uniform(double a, double b) {
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return a + (b - a) * (double)(z >> 11) * 0x1.0p-53;
}

/* 4 m x 2 m at 2 cm with 40 paraboloid stones 5-30 cm high. */
static skog_terrain *stony_grid(int interpolation) {
  const size_t nx = 201, ny = 101;
  const double h = 0.02;
  double *z = calloc(nx * ny, sizeof *z);
  double stones[40][4];
  rng_state = 17;
  for (int s = 0; s < 40; s++)
    stones[s][0] = uniform(0, 4), stones[s][1] = uniform(0, 2), stones[s][2] = uniform(0.05, 0.3),
    stones[s][3] = uniform(0.08, 0.25);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double x = (double)i * h, y = (double)j * h, top = 0.01 * sin(3 * x) * cos(2 * y);
      for (int s = 0; s < 40; s++) {
        double ex = x - stones[s][0], ey = y - stones[s][1], r2 = ex * ex + ey * ey;
        double R = stones[s][3];
        if (r2 < R * R) top = fmax(top, stones[s][2] * (1 - r2 / (R * R)));
      }
      z[j * nx + i] = top;
    }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = h, d.dy = h, d.z = z;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  free(z);
  assert_int_equal(skog_terrain_set_interpolation(t, interpolation), SKOG_OK);
  return t;
}

static void make_queries(query *q) {
  rng_state = 99;
  for (int k = 0; k < QUERIES; k++) {
    q[k].x = uniform(-0.2, 4.2), q[k].y = uniform(-0.2, 2.2); /* some outside */
    q[k].o[0] = uniform(0, 4), q[k].o[1] = uniform(0, 2), q[k].o[2] = uniform(0.05, 0.8);
    if (k % 3 == 0) { /* a tyre element's ray: straight down */
      q[k].d[0] = 0, q[k].d[1] = 0, q[k].d[2] = -1;
    } else {
      q[k].d[0] = uniform(-1, 1), q[k].d[1] = uniform(-1, 1), q[k].d[2] = uniform(-1, 0.1);
    }
    q[k].L = uniform(0.2, 1.5);
  }
}

static void answer_one(const skog_terrain *t, const query *q, answer *a) {
  memset(a, 0, sizeof *a); /* padding too, for memcmp */
  a->sample_rc = skog_terrain_sample(t, q->x, q->y, &a->p);
  a->ray_rc = skog_terrain_raycast(t, q->o, q->d, q->L, &a->dist, &a->hit);
}

static void *run_job(void *arg) {
  job *j = arg;
  for (int n = 0; n < QUERIES; n++) {
    int k = (j->start + n) % QUERIES;
    answer_one(j->t, &j->q[k], &j->a[k]);
  }
  return NULL;
}

static void threads_agree_bit_for_bit_with_one_thread(void **state) {
  (void)state;
  query *q = malloc(QUERIES * sizeof *q);
  answer *ref = malloc(QUERIES * sizeof *ref);
  answer *got = malloc(THREADS * QUERIES * sizeof *got);
  make_queries(q);
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    int hits = 0;
    for (int k = 0; k < QUERIES; k++) {
      answer_one(t, &q[k], &ref[k]);
      hits += ref[k].ray_rc == SKOG_OK;
    }
    assert_true(hits > QUERIES / 4); /* the rays do meet the stones and ground */
    pthread_t th[THREADS];
    job jobs[THREADS];
    for (int i = 0; i < THREADS; i++) {
      jobs[i] = (job){t, q, got + (size_t)i * QUERIES, i * QUERIES / THREADS};
      assert_int_equal(pthread_create(&th[i], NULL, run_job, &jobs[i]), 0);
    }
    for (int i = 0; i < THREADS; i++) assert_int_equal(pthread_join(th[i], NULL), 0);
    for (int i = 0; i < THREADS; i++)
      assert_memory_equal(got + (size_t)i * QUERIES, ref, QUERIES * sizeof *ref);
    printf("%s: %d threads x %d samples and raycasts (%d hits), all bit-identical\n",
           mode ? "bilinear" : "bicubic", THREADS, QUERIES, hits);
    skog_terrain_free(t);
  }
  free(q), free(ref), free(got);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(threads_agree_bit_for_bit_with_one_thread),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
