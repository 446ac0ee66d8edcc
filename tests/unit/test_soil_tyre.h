/* Shared by the soil-and-tyre tests: a flat soil strip, a wheel pressed to
 * a load on fresh soil (bisection on its height), rolled at a fixed height,
 * or rolled as a quarter car carrying a load. */
#ifndef SKOG_TEST_SOIL_TYRE_H
#define SKOG_TEST_SOIL_TYRE_H

#include "soil_internal.h"
#include "test_tyre_util.h"

#define STRIP_X0 -1.0
#define STRIP_NX 1001 /* 10 m at 1 cm */
#define STRIP_Y0 -0.6
#define STRIP_NY 121
#define STRIP_H 0.01
/* The wheel's plane between node rows, so that a 0.3 m wide disc covers
 * exactly 30 of them. */
#define WHEEL_Y 0.005

static double flat_height(double x, double y, const void *ctx) {
  (void)x, (void)y, (void)ctx;
  return 0;
}

static inline skog_terrain *strip(void) {
  return grid_of(flat_height, NULL, STRIP_NX, STRIP_NY, STRIP_X0, STRIP_Y0, STRIP_H, 0.8);
}

/* A file of the repository: SKOG_SOURCE_DIR, or where this file was compiled from. */
static inline const char *source_path(const char *rel, char *buf, size_t cap) {
  const char *env = getenv("SKOG_SOURCE_DIR"), *me = __FILE__, *tail = strstr(me, "tests/unit/");
  if (env)
    snprintf(buf, cap, "%s/%s", env, rel);
  else
    snprintf(buf, cap, "%.*s%s", tail ? (int)(tail - me) : 0, me, rel);
  return buf;
}

static inline skog_soil_params *soil_file(const char *name) {
  char rel[256], path[512];
  snprintf(rel, sizeof rel, "soils/%s", name);
  skog_soil_params *p = NULL;
  skog_error err;
  assert_skog_ok(skog_soil_params_load(source_path(rel, path, sizeof path), &p, &err), &err);
  return p;
}

/* A soil of soils/NAME over base. */
static inline skog_soil *soil_over(const skog_terrain *base, const char *name) {
  skog_soil_params *p = soil_file(name);
  skog_soil *s = NULL;
  skog_error err;
  assert_skog_ok(skog_soil_create(base, p, &s, &err), &err);
  skog_soil_params_free(p);
  return s;
}

/* Every node of soil a against the same node of b (an untouched one is
 * all zero): z_max and z_p to the bit. Counts the nodes a has touched
 * and those that differ. */
typedef struct {
  const skog_soil *other;
  long nodes, differ;
} soil_node_diff;

static inline void soil_tile_diff(void *user, const sk_soil_tile *t) {
  soil_node_diff *c = user;
  for (size_t k = 0; k < SK_SOIL_TILE * SK_SOIL_TILE; k++) {
    const sk_soil_node *a = &t->node[k];
    size_t i = t->ti * SK_SOIL_TILE + k % SK_SOIL_TILE, j = t->tj * SK_SOIL_TILE + k / SK_SOIL_TILE;
    const sk_soil_node *b = sk_soil_tiles_find(&c->other->tiles, i, j);
    sk_soil_node zero = {0};
    if (!b) b = &zero;
    if (a->z_max > 0) c->nodes++;
    if (memcmp(&a->z_max, &b->z_max, sizeof a->z_max) || memcmp(&a->z_p, &b->z_p, sizeof a->z_p))
      c->differ++;
  }
}

static inline soil_node_diff soil_diff(const skog_soil *a, const skog_soil *b) {
  soil_node_diff d = {b, 0, 0};
  sk_soil_tiles_each(&a->tiles, soil_tile_diff, &d);
  return d;
}

static inline skog_tyre *tyre_file(const char *rel) {
  char path[512];
  skog_tyre_params *p = NULL;
  skog_tyre *t = NULL;
  skog_error err;
  assert_skog_ok(skog_tyre_params_load(source_path(rel, path, sizeof path), &p, &err), &err);
  assert_skog_ok(skog_tyre_create(p, &t, &err), &err);
  skog_tyre_params_free(p);
  return t;
}

static inline skog_wheel_state soil_wheel(double x, double zc, double v, double spin) {
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = x, w.centre[1] = WHEEL_Y, w.centre[2] = zc;
  w.velocity[0] = v;
  w.angular_velocity[1] = spin;
  return w;
}

/* One step at rest at height zc on fresh soil: the load fz. */
static inline double fz_fresh(skog_tyre *t, skog_soil *s, double x, double zc) {
  skog_soil_reset(s);
  skog_tyre_reset(t);
  skog_wheel_state w = soil_wheel(x, zc, 0, 0);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(skog_tyre_step_soil(t, s, &w, 1e-3, &o), SKOG_OK);
  return o.fz;
}

/* The height at which the wheel at rest carries W on fresh soil; the soil
 * is left as that step left it. */
static inline double press_to(skog_tyre *t, skog_soil *s, double x, double W) {
  const double r = t->p.unloaded_radius;
  double lo = r - s->p.depth - 0.2, hi = r; /* fz(lo) > W > fz(hi) = 0 */
  for (int k = 0; k < 40; k++) { /* 0.9 m / 2^40: below a nanometre */
    double mid = 0.5 * (lo + hi);
    if (fz_fresh(t, s, x, mid) > W)
      lo = mid;
    else
      hi = mid;
  }
  fz_fresh(t, s, x, 0.5 * (lo + hi));
  return 0.5 * (lo + hi);
}

/* A quarter car: the wheel carries W (mass W/g) at speed v, free-rolling
 * (spin v over the tyre's rolling radius), with a damper to the ground's
 * frame that keeps it from bouncing. qc_start sets it down just touching
 * at x (on a rut: it finds its way down); qc_run rolls it on to x1 and returns the mean fz over that run. */
typedef struct {
  double W, v, z, vz, x, rr;
} quarter_car;

static inline quarter_car qc_start(skog_tyre *t, double W, double v, double x) {
  skog_tyre_reset(t);
  quarter_car q = {W, v, t->p.unloaded_radius, 0, x, t->p.unloaded_radius};
  return q;
}

/* The same, set down at rest where it carries W (press_to: the soil under
 * x is pressed), so that it starts near its rolling height. */
static inline quarter_car qc_start_pressed(skog_tyre *t, skog_soil *s, double W, double v,
                                           double x) {
  quarter_car q = qc_start(t, W, v, x);
  q.z = press_to(t, s, x, W);
  return q;
}

static inline double qc_run(quarter_car *q, skog_tyre *t, skog_soil *s, double x1, double dt) {
  const double r = t->p.unloaded_radius, m = q->W / 9.81, c = 2.0 * sqrt(1e6 * m);
  double sum = 0;
  long n = 0;
  while (q->x < x1) {
    skog_wheel_state w = soil_wheel(q->x, q->z, q->v, q->v / q->rr);
    w.velocity[2] = q->vz;
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step_soil(t, s, &w, dt, &o), SKOG_OK);
    if (o.elements_in_contact > 0 && o.rolling_radius > 0.3 * r) q->rr = o.rolling_radius;
    q->vz += dt * (o.force[2] - q->W - c * q->vz) / m;
    q->z += dt * q->vz;
    q->x += q->v * dt;
    sum += o.force[2], n++;
  }
  return n ? sum / n : 0;
}

/* The mean plastic sinkage along the wheel's centreline over [a, b]. */
static inline double rut_mean(const skog_soil *s, double a, double b) {
  double sum = 0;
  int n = 0;
  for (double x = a; x <= b; x += 0.05, n++) {
    double p;
    assert_int_equal(skog_soil_sinkage(s, x, WHEEL_Y, &p, NULL), SKOG_OK);
    sum += p;
  }
  return sum / n;
}

#endif
