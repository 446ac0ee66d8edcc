/* Callback terrains: a plane given through callbacks samples and raycasts
 * as skog_terrain_create_plane does, with the embedder's raycast and with
 * the library's march; destroy runs once; bad ops are refused; callback
 * failures reach the caller as codes, never as NaN. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

typedef struct {
  double z0, a, b, mu;
  int samples, raycasts, destroyed;
  int fail_sample; /* 0, or the code sample returns */
  int bad_raycast; /* raycast returns a distance out of range */
} plane_user;

static int plane_sample(void *user, double x, double y, skog_terrain_point *out) {
  plane_user *p = user;
  p->samples++;
  if (p->fail_sample == 99) { /* a "success" with a NaN height */
    out->z = NAN, out->dzdx = 0, out->dzdy = 0, out->mu = p->mu;
    return SKOG_OK;
  }
  if (p->fail_sample) return p->fail_sample;
  /* The same expression, in the same order, as terrain.c's plane. */
  out->z = p->z0 + p->a * x + p->b * y;
  out->dzdx = p->a;
  out->dzdy = p->b;
  out->mu = p->mu;
  return SKOG_OK;
}

static int plane_raycast(void *user, const double o[3], const double d[3], double max_dist,
                         double *dist, skog_terrain_point *hit) {
  plane_user *p = user;
  p->raycasts++;
  /* d arrives unit: the library normalises before calling. */
  double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (fabs(len - 1) > 1e-15) return SKOG_EINVAL;
  double f0 = o[2] - (p->z0 + p->a * o[0] + p->b * o[1]);
  double rate = d[2] - p->a * d[0] - p->b * d[1], t;
  if (f0 <= 0)
    t = 0;
  else if (rate < 0 && f0 / -rate <= max_dist)
    t = f0 / -rate;
  else
    return SKOG_NOHIT;
  if (p->bad_raycast) t = max_dist + 1;
  *dist = t;
  hit->z = p->z0 + p->a * (o[0] + t * d[0]) + p->b * (o[1] + t * d[1]);
  hit->dzdx = p->a, hit->dzdy = p->b, hit->mu = p->mu;
  return SKOG_OK;
}

static void plane_destroy(void *user) { ((plane_user *)user)->destroyed++; }

static skog_terrain *callback_plane(plane_user *u, int with_raycast) {
  skog_terrain_ops ops = SKOG_TERRAIN_OPS_INIT;
  ops.sample = plane_sample;
  ops.raycast = with_raycast ? plane_raycast : NULL;
  ops.destroy = plane_destroy;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_callback(&ops, u, &t, &err), &err);
  return t;
}

/* splitmix64 */
static uint64_t rng_state;
static double uniform(double a, double b) {
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return a + (b - a) * (double)(z >> 11) * 0x1.0p-53;
}

static void callback_plane_matches_the_builtin_plane(void **state) {
  (void)state;
  const double slopes[][2] = {{0, 0}, {0.25, -0.4}, {-2.0, 1.0}};
  for (size_t s = 0; s < 3; s++) {
    plane_user u = {0.3, slopes[s][0], slopes[s][1], 0.55, 0, 0, 0, 0, 0};
    skog_terrain *ref = NULL;
    skog_error err;
    assert_skog_ok(skog_terrain_create_plane(u.z0, u.a, u.b, u.mu, &ref, &err), &err);
    for (int with_raycast = 0; with_raycast < 2; with_raycast++) {
      skog_terrain *t = callback_plane(&u, with_raycast);
      rng_state = 3;
      int hits = 0;
      for (int k = 0; k < 300; k++) {
        double x = uniform(-5, 5), y = uniform(-5, 5);
        skog_terrain_point p, q;
        assert_int_equal(skog_terrain_sample(t, x, y, &p), SKOG_OK);
        assert_int_equal(skog_terrain_sample(ref, x, y, &q), SKOG_OK);
        assert_memory_equal(&p, &q, sizeof p); /* the same arithmetic: bit-identical */

        double o[3] = {x, y, q.z + uniform(-0.2, 1.0)};
        double d[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 0.3)};
        double len = uniform(0.1, 2.0), dp = -1, dq = -1;
        int rp = skog_terrain_raycast(t, o, d, len, &dp, &p);
        int rq = skog_terrain_raycast(ref, o, d, len, &dq, &q);
        assert_int_equal(rp, rq);
        if (rq == SKOG_OK) {
          /* The march refines to ~1e-12 m; the closed forms agree to rounding. */
          assert_near(dp, dq, 1e-9);
          assert_near(p.z, q.z, 1e-9);
          assert_near(p.dzdx, q.dzdx, 0);
          assert_near(p.mu, q.mu, 0);
          hits++;
        }
      }
      assert_true(hits > 50 && hits < 290); /* hits and misses both */
      if (with_raycast)
        assert_true(u.raycasts >= 300); /* the embedder's raycast was used */
      skog_terrain_free(t);
      assert_int_equal(u.destroyed, with_raycast + 1); /* once per terrain */
    }
    skog_terrain_free(ref);
  }
}

/* A rounded bump through callbacks, with no raycast: the march finds the
 * first crossing on the sampled surface. */
static int bump_sample(void *user, double x, double y, skog_terrain_point *out) {
  const double *w = user; /* w[0]: the bump's sigma */
  double s2 = w[0] * w[0], e = 0.1 * exp(-(x * x + y * y) / (2 * s2));
  out->z = e;
  out->dzdx = -x / s2 * e;
  out->dzdy = -y / s2 * e;
  out->mu = 0.7;
  return SKOG_OK;
}

static void march_finds_the_first_crossing_on_a_bump(void **state) {
  (void)state;
  double sigma = 0.05;
  skog_terrain_ops ops = SKOG_TERRAIN_OPS_INIT;
  ops.sample = bump_sample;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_callback(&ops, &sigma, &t, &err), &err);
  rng_state = 9;
  for (int k = 0; k < 200; k++) {
    /* Level rays below the top, towards the bump: they meet its near flank. */
    double h = uniform(0.001, 0.099), y = uniform(-0.02, 0.02);
    double o[3] = {-0.5, y, h}, d[3] = {1, 0, 0}, dist;
    skog_terrain_point hit;
    assert_int_equal(skog_terrain_raycast(t, o, d, 1.0, &dist, &hit), SKOG_OK);
    /* The near flank in closed form: 0.1 exp(-(x^2+y^2)/2s^2) = h, x < 0. */
    double x = -sqrt(-2 * sigma * sigma * log(h / 0.1) - y * y);
    if (!isnan(x)) assert_near(o[0] + dist, x, 1e-9);
    assert_near(hit.z, h, 1e-9);
  }
  /* Above the top: no hit. */
  double o[3] = {-0.5, 0, 0.1001}, d[3] = {1, 0, 0}, dist;
  assert_int_equal(skog_terrain_raycast(t, o, d, 1.0, &dist, NULL), SKOG_NOHIT);
  /* A bump (sigma 1 cm) met level 0.5 mm under its top, its peak midway
   * between two of the march's 5 mm steps: both steps are above the ray,
   * but the sampled gradients announce the dip between them. */
  sigma = 0.01;
  double low[3] = {-0.5025, 0, 0.0995};
  skog_terrain_point before, after;
  bump_sample(&sigma, -0.0025, 0, &before);
  bump_sample(&sigma, 0.0025, 0, &after);
  assert_true(before.z < low[2] && after.z < low[2]); /* a plain march steps over it */
  assert_int_equal(skog_terrain_raycast(t, low, d, 1.0, &dist, NULL), SKOG_OK);
  assert_near(low[0] + dist, -sqrt(-2 * sigma * sigma * log(0.995)), 1e-9);
  skog_terrain_free(t);
}

static void ops_are_validated(void **state) {
  (void)state;
  plane_user u = {0, 0, 0, 0.5, 0, 0, 0, 0, 0};
  skog_terrain_ops ops = SKOG_TERRAIN_OPS_INIT;
  ops.sample = plane_sample;
  ops.destroy = plane_destroy;
  skog_terrain *t = (skog_terrain *)&u; /* must be reset to NULL on failure */
  skog_error err;
  assert_int_equal(skog_terrain_create_callback(NULL, &u, &t, &err), SKOG_EINVAL);
  assert_null(t);
  assert_non_null(strstr(err.message, "ops"));
  assert_int_equal(skog_terrain_create_callback(&ops, &u, NULL, &err), SKOG_EINVAL);
  ops.struct_size = sizeof(size_t) + sizeof(void *); /* sample only: too old */
  assert_int_equal(skog_terrain_create_callback(&ops, &u, &t, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "struct_size"));
  ops.struct_size = sizeof ops;
  ops.sample = NULL;
  assert_int_equal(skog_terrain_create_callback(&ops, &u, &t, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "sample"));
  assert_null(t);
  assert_int_equal(u.destroyed, 0); /* nothing created, nothing destroyed */

  /* A newer caller's larger struct: read only what this library knows. */
  struct {
    skog_terrain_ops ops;
    void (*from_the_future)(void);
  } big;
  memset(&big, 0, sizeof big);
  big.ops.struct_size = sizeof big;
  big.ops.sample = plane_sample;
  assert_skog_ok(skog_terrain_create_callback(&big.ops, &u, &t, &err), &err);
  skog_terrain_point p;
  assert_int_equal(skog_terrain_sample(t, 1, 2, &p), SKOG_OK);
  assert_near(p.mu, 0.5, 0);
  skog_terrain_free(t); /* no destroy given: nothing called */
  assert_int_equal(u.destroyed, 0);
  /* The library copied the ops: changing the caller's struct later is harmless. */
  ops.sample = plane_sample;
  ops.destroy = plane_destroy;
  assert_skog_ok(skog_terrain_create_callback(&ops, &u, &t, &err), &err);
  ops.sample = NULL;
  ops.destroy = NULL;
  assert_int_equal(skog_terrain_sample(t, 0, 0, &p), SKOG_OK);
  skog_terrain_free(t);
  assert_int_equal(u.destroyed, 1);
}

static void callback_failures_reach_the_caller(void **state) {
  (void)state;
  plane_user u = {0, 0, 0, 0.5, 0, 0, 0, 0, 0};
  skog_terrain_point p;
  double o[3] = {0, 0, 1}, d[3] = {0.3, 0, -1}, dist;
  for (int with_raycast = 0; with_raycast < 2; with_raycast++) {
    skog_terrain *t = callback_plane(&u, with_raycast);
    u.fail_sample = SKOG_EIO; /* a negative code passes through */
    assert_int_equal(skog_terrain_sample(t, 0, 0, &p), SKOG_EIO);
    assert_near(p.z, 0, 0);
    if (!with_raycast) {
      assert_int_equal(skog_terrain_raycast(t, o, d, 2, &dist, &p), SKOG_EIO);
      assert_near(dist, 0, 0);
    }
    u.fail_sample = 7; /* a positive code that means nothing: ECALLBACK */
    assert_int_equal(skog_terrain_sample(t, 0, 0, &p), SKOG_ECALLBACK);
    u.fail_sample = 99; /* NaN height */
    assert_int_equal(skog_terrain_sample(t, 0, 0, &p), SKOG_ECALLBACK);
    if (!with_raycast)
      assert_int_equal(skog_terrain_raycast(t, o, d, 2, &dist, &p), SKOG_ECALLBACK);
    assert_true(isfinite(p.z) && isfinite(dist));
    u.fail_sample = 0;
    if (with_raycast) {
      u.bad_raycast = 1; /* a distance beyond max_dist */
      assert_int_equal(skog_terrain_raycast(t, o, d, 2, &dist, &p), SKOG_ECALLBACK);
      u.bad_raycast = 0;
      assert_int_equal(skog_terrain_raycast(t, o, d, 2, &dist, &p), SKOG_OK);
    }
    skog_terrain_free(t);
  }
  assert_int_equal(u.destroyed, 2);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(callback_plane_matches_the_builtin_plane),
      cmocka_unit_test(march_finds_the_first_crossing_on_a_bump),
      cmocka_unit_test(ops_are_validated),
      cmocka_unit_test(callback_failures_reach_the_caller),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
