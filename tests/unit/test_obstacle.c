/* Convex obstacles: the closed-form raycasts of the five primitives against
 * geometry worked out here by hand (sphere, ellipsoid, paraboloid stone,
 * rotated box cleat, cylinder stump, capsule log), the top surface that
 * sampling sees, the bounding boxes, rays from inside and rays that miss;
 * then the closed forms against a generic libccd raycast (bisection on a
 * segment with MPR) over seeded random rays; the tyre's broad-phase query
 * against a brute-force sampled answer; validation; and the same obstacles
 * through the public terrain API (sample and raycast on a plane).
 *
 * Tolerances: the closed forms are double-precision quadratics and slabs
 * on sizes of order 1 m, good to ~1e-15 m; 1e-9 m leaves room for the
 * cancellation of a near-tangent root and is still far below anything the
 * tyre resolves. The libccd reference is good to what MPR's boundary
 * decision resolves at its 1e-12 m tolerance (measured: ~1e-11 m); 1e-9 m
 * is asserted and the measured worst printed. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "obstacle.h"
#include "obstacle_ccd.h"
#include "test_util.h"

#define TOL 1e-9     /* m: closed form against hand geometry */
#define CCD_TOL 1e-9 /* m: closed form against the libccd bisection */
#define PI 3.14159265358979323846

/* --- small vector helpers and a seeded generator --------------------------- */

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static double norm3(const double a[3]) { return sqrt(dot3(a, a)); }
static void axpy3(double out[3], const double o[3], double t, const double d[3]) {
  for (int i = 0; i < 3; i++) out[i] = o[i] + t * d[i];
}
static void unit3(double v[3]) {
  double n = norm3(v);
  for (int i = 0; i < 3; i++) v[i] /= n;
}
/* R v and R^T v with the obstacle's row-major body-to-world matrix. */
static void rot_apply(const double m[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
}
static void rot_apply_t(const double m[9], const double v[3], double out[3]) {
  for (int j = 0; j < 3; j++) out[j] = m[j] * v[0] + m[3 + j] * v[1] + m[6 + j] * v[2];
}

static uint64_t rng_state;
static void rng_seed(uint64_t s) { rng_state = s; }
static double rnd(void) { /* splitmix64 -> [0, 1) */
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return (double)(z >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }
static void rnd_unit(double v[3]) {
  do {
    for (int i = 0; i < 3; i++) v[i] = rnd_in(-1, 1);
  } while (dot3(v, v) > 1 || dot3(v, v) < 1e-4);
  unit3(v);
}
static void rnd_ball(double v[3]) {
  do {
    for (int i = 0; i < 3; i++) v[i] = rnd_in(-1, 1);
  } while (dot3(v, v) > 1);
}
static void rnd_quat(double q[4]) {
  double s;
  do {
    s = 0;
    for (int i = 0; i < 4; i++) {
      q[i] = rnd_in(-1, 1);
      s += q[i] * q[i];
    }
  } while (s > 1 || s < 1e-3);
}
/* The quaternion of a rotation by angle about a unit axis. */
static void quat_axis(double q[4], double ax, double ay, double az, double angle) {
  double s = sin(0.5 * angle);
  q[0] = cos(0.5 * angle), q[1] = s * ax, q[2] = s * ay, q[3] = s * az;
}

static skog_obstacle desc_of(int kind, double cx, double cy, double cz, const double q[4],
                             double s0, double s1, double s2) {
  skog_obstacle d = SKOG_OBSTACLE_INIT;
  d.kind = kind;
  d.centre[0] = cx, d.centre[1] = cy, d.centre[2] = cz;
  if (q) memcpy(d.rotation, q, sizeof d.rotation);
  d.size[0] = s0, d.size[1] = s1, d.size[2] = s2;
  return d;
}

static sk_obstacle prepared(int kind, double cx, double cy, double cz, const double q[4],
                            double s0, double s1, double s2) {
  skog_obstacle d = desc_of(kind, cx, cy, cz, q, s0, s1, s2);
  sk_obstacle ob;
  skog_error err;
  assert_skog_ok(sk_obstacle_prepare(&d, &ob, &err), &err);
  return ob;
}

/* The hand-written inside test in the body frame: each solid's defining
 * inequalities, independent of the library's span code. */
static int inside_body(int kind, const double a[3], const double q[3]) {
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID: {
      double s = 0;
      for (int i = 0; i < 3; i++) s += (q[i] / a[i]) * (q[i] / a[i]);
      return s <= 1;
    }
    case SKOG_OBSTACLE_BOX:
      return fabs(q[0]) <= a[0] && fabs(q[1]) <= a[1] && fabs(q[2]) <= a[2];
    case SKOG_OBSTACLE_CYLINDER:
      return q[0] * q[0] + q[1] * q[1] <= a[0] * a[0] && fabs(q[2]) <= a[2];
    case SKOG_OBSTACLE_CAPSULE: {
      double zc = fmax(-a[2], fmin(a[2], q[2]));
      return q[0] * q[0] + q[1] * q[1] + (q[2] - zc) * (q[2] - zc) <= a[0] * a[0];
    }
    case SKOG_OBSTACLE_PARABOLOID:
      return q[2] >= 0 && q[2] <= a[2] * (1 - (q[0] * q[0] + q[1] * q[1]) / (a[0] * a[0]));
  }
  return 0;
}

static int inside_world(const sk_obstacle *ob, const double p[3]) {
  double rel[3], q[3];
  for (int i = 0; i < 3; i++) rel[i] = p[i] - ob->desc.centre[i];
  rot_apply_t(ob->rot, rel, q);
  return inside_body(ob->desc.kind, ob->desc.size, q);
}

static void to_body_point(const sk_obstacle *ob, const double p[3], double q[3]) {
  double rel[3];
  for (int i = 0; i < 3; i++) rel[i] = p[i] - ob->desc.centre[i];
  rot_apply_t(ob->rot, rel, q);
}
static void to_world_point(const sk_obstacle *ob, const double q[3], double p[3]) {
  double w[3];
  rot_apply(ob->rot, q, w);
  for (int i = 0; i < 3; i++) p[i] = ob->desc.centre[i] + w[i];
}

/* --- sphere and ellipsoid -------------------------------------------------- */

static void sphere_hits_match_the_closed_form(void **state) {
  (void)state;
  rng_seed(1);
  const double c[3] = {1.0, -2.0, 0.5}, r = 0.4;
  double q[4];
  rnd_quat(q); /* a sphere's rotation must change nothing */
  sk_obstacle ob = prepared(SKOG_OBSTACLE_ELLIPSOID, c[0], c[1], c[2], q, r, r, r);
  double worst_t = 0, worst_n = 0;
  for (int k = 0; k < 500; k++) {
    double u[3], v[3], o[3], d[3], target[3];
    rnd_unit(u);
    double dist = rnd_in(1.0, 5.0);
    axpy3(o, c, dist, u);
    rnd_ball(v);
    axpy3(target, c, 0.999 * r, v); /* aim through the inside */
    for (int i = 0; i < 3; i++) d[i] = target[i] - o[i];
    unit3(d);
    if (k % 5 == 0) /* head on: t = |o - c| - r exactly */
      for (int i = 0; i < 3; i++) d[i] = -u[i];
    /* Geometry: closest approach tca along the ray, half chord thc. */
    double w[3] = {o[0] - c[0], o[1] - c[1], o[2] - c[2]};
    double tca = -dot3(w, d), d2 = dot3(w, w) - tca * tca;
    double expect = tca - sqrt(r * r - d2);
    double t, n[3], p[3];
    assert_int_equal(sk_obstacle_raycast(&ob, o, d, 10.0, &t, n), 1);
    assert_near(t, expect, TOL);
    if (k % 5 == 0) assert_near(t, dist - r, TOL);
    axpy3(p, o, t, d);
    for (int i = 0; i < 3; i++) {
      double radial = (p[i] - c[i]) / r;
      assert_near(n[i], radial, TOL);
      worst_n = fmax(worst_n, fabs(n[i] - radial));
    }
    worst_t = fmax(worst_t, fabs(t - expect));
  }
  printf("sphere: 500 rays, worst |t - closed form| %.3g m, worst normal error %.3g\n",
         worst_t, worst_n);
}

static void ellipsoid_hits_lie_on_its_surface(void **state) {
  (void)state;
  rng_seed(2);
  double q[4];
  rnd_quat(q);
  const double a[3] = {0.5, 0.3, 0.2};
  sk_obstacle ob = prepared(SKOG_OBSTACLE_ELLIPSOID, 0.3, 0.1, 0.15, q, a[0], a[1], a[2]);
  double worst = 0;
  for (int k = 0; k < 500; k++) {
    double u[3], v[3], o[3], d[3], target[3], tb[3];
    rnd_unit(u);
    axpy3(o, ob.desc.centre, rnd_in(1.0, 4.0), u);
    rnd_ball(v);
    for (int i = 0; i < 3; i++) tb[i] = 0.9 * a[i] * v[i];
    to_world_point(&ob, tb, target);
    for (int i = 0; i < 3; i++) d[i] = target[i] - o[i];
    unit3(d);
    double t, n[3], p[3], pb[3];
    assert_int_equal(sk_obstacle_raycast(&ob, o, d, 10.0, &t, n), 1);
    axpy3(p, o, t, d);
    to_body_point(&ob, p, pb);
    /* The implicit function x^2/a^2 + ... - 1 is zero on the surface; its
     * gradient (2/a) makes 1e-9 in it ~ 1e-10 m. */
    double f = -1, g[3], gw[3];
    for (int i = 0; i < 3; i++) {
      f += (pb[i] / a[i]) * (pb[i] / a[i]);
      g[i] = pb[i] / (a[i] * a[i]);
    }
    assert_near(f, 0, TOL);
    worst = fmax(worst, fabs(f));
    rot_apply(ob.rot, g, gw);
    unit3(gw);
    for (int i = 0; i < 3; i++) assert_near(n[i], gw[i], TOL);
    /* The first crossing: a millimetre before it the ray is still outside. */
    double before[3];
    axpy3(before, o, t - 1e-3, d);
    assert_false(inside_world(&ob, before));
  }
  printf("ellipsoid: 500 rays, worst |implicit| at the hit %.3g\n", worst);
}

/* --- the paraboloid stone -------------------------------------------------- */

static void paraboloid_stone_vertical_and_slanted_rays(void **state) {
  (void)state;
  rng_seed(3);
  /* R and the centre exact in binary, so that the rim test below sits on
   * the rim exactly. */
  const double R = 0.25, h = 0.2, cx = 0.5, cy = 0.5, cz = 0.1;
  sk_obstacle ob = prepared(SKOG_OBSTACLE_PARABOLOID, cx, cy, cz, NULL, R, 0, h);
  for (int k = 0; k < 300; k++) {
    double rho = R * sqrt(rnd()), phi = rnd_in(0, 2 * PI);
    double x = cx + rho * cos(phi), y = cy + rho * sin(phi);
    double top = cz + h * (1 - rho * rho / (R * R));
    /* Straight down from 2 m: meets the cap at h (1 - r^2/R^2). */
    double o[3] = {x, y, 2.0}, d[3] = {0, 0, -1}, t, n[3];
    assert_int_equal(sk_obstacle_raycast(&ob, o, d, 5.0, &t, n), 1);
    assert_near(t, 2.0 - top, TOL);
    /* The top surface sampling sees: the same height, gradient -2h x/R^2. */
    double z, g[2];
    assert_int_equal(sk_obstacle_top(&ob, x, y, &z, g), 1);
    assert_near(z, top, TOL);
    assert_near(g[0], -2 * h * (x - cx) / (R * R), TOL);
    assert_near(g[1], -2 * h * (y - cy) / (R * R), TOL);
    /* The hit normal is the cap's: (2h x/R^2, 2h y/R^2, 1) normalised. */
    double nb[3] = {2 * h * (x - cx) / (R * R), 2 * h * (y - cy) / (R * R), 1};
    unit3(nb);
    for (int i = 0; i < 3; i++) assert_near(n[i], nb[i], TOL);
  }
  /* Slanted rays from above aimed through the inside land on the cap. */
  double worst = 0;
  for (int k = 0; k < 300; k++) {
    double u[3], o[3], d[3], target[3] = {cx + rnd_in(-0.1, 0.1), cy + rnd_in(-0.1, 0.1),
                                          cz + rnd_in(0.02, 0.1)};
    rnd_unit(u);
    u[2] = fabs(u[2]) + 0.3;
    unit3(u);
    axpy3(o, target, 2.0, u);
    for (int i = 0; i < 3; i++) d[i] = -u[i];
    double t, n[3], p[3];
    assert_int_equal(sk_obstacle_raycast(&ob, o, d, 5.0, &t, n), 1);
    axpy3(p, o, t, d);
    double rx = p[0] - cx, ry = p[1] - cy;
    double f = (p[2] - cz) - h * (1 - (rx * rx + ry * ry) / (R * R));
    assert_near(f, 0, TOL);
    worst = fmax(worst, fabs(f));
  }
  /* From below, through the base: the base plane, normal straight down. */
  double o[3] = {cx + 0.1, cy - 0.05, -1.0}, d[3] = {0, 0, 1}, t, n[3];
  assert_int_equal(sk_obstacle_raycast(&ob, o, d, 5.0, &t, n), 1);
  assert_near(t, 1.0 + cz, TOL);
  assert_near(n[2], -1.0, TOL);
  /* Outside the rim the top is not there. */
  double z, g[2];
  assert_int_equal(sk_obstacle_top(&ob, cx + R * 1.001, cy, &z, g), 0);
  /* On the rim: height of the base, the cap's gradient there (-2h/R). */
  assert_int_equal(sk_obstacle_top(&ob, cx + R, cy, &z, g), 1);
  assert_near(z, cz, TOL);
  assert_near(g[0], -2 * h / R, TOL);
  printf("paraboloid: 300 slanted rays, worst |cap implicit| at the hit %.3g m\n", worst);
}

static void tilted_paraboloid_top_matches_a_ray_from_above(void **state) {
  (void)state;
  rng_seed(4);
  double q[4];
  quat_axis(q, 0.6, 0.8, 0, 0.4); /* tilted 23 degrees */
  sk_obstacle ob = prepared(SKOG_OBSTACLE_PARABOLOID, 0, 0, 0, q, 0.3, 0, 0.25);
  int seen = 0;
  for (int k = 0; k < 400; k++) {
    double x = rnd_in(ob.lo[0], ob.hi[0]), y = rnd_in(ob.lo[1], ob.hi[1]);
    double z, g[2], o[3] = {x, y, 5.0}, d[3] = {0, 0, -1}, t, n[3];
    int top = sk_obstacle_top(&ob, x, y, &z, g);
    int hit = sk_obstacle_raycast(&ob, o, d, 10.0, &t, n);
    assert_int_equal(top, hit);
    if (!top) continue;
    seen++;
    assert_near(z, 5.0 - t, TOL);
    /* The gradient is that of the plane normal to the hit normal, until the
     * slope cap; a central difference of the top agrees where smooth. */
    if (n[2] > 0.2) {
      assert_near(g[0], -n[0] / n[2], 1e-9);
      assert_near(g[1], -n[1] / n[2], 1e-9);
      double zp, zm, gg[2], e = 1e-6;
      if (sk_obstacle_top(&ob, x + e, y, &zp, gg) && sk_obstacle_top(&ob, x - e, y, &zm, gg) &&
          fabs(gg[0] - g[0]) < 1e-3)
        assert_near((zp - zm) / (2 * e), g[0], 1e-5); /* O(e^2) + rounding/e */
    }
  }
  assert_true(seen > 100);
}

/* --- the box cleat ----------------------------------------------------------- */

static void rotated_box_cleat_faces_and_distances(void **state) {
  (void)state;
  rng_seed(5);
  const double a[3] = {0.5, 0.1, 0.05}, c[3] = {2.0, 1.0, 0.05};
  double q[4];
  quat_axis(q, 0, 0, 1, PI / 6); /* 30 degrees about z */
  sk_obstacle ob = prepared(SKOG_OBSTACLE_BOX, c[0], c[1], c[2], q, a[0], a[1], a[2]);
  /* The rotation matrix is the one of a 30-degree turn about z. */
  assert_near(ob.rot[0], cos(PI / 6), 1e-15);
  assert_near(ob.rot[3], sin(PI / 6), 1e-15);
  for (int face = 0; face < 6; face++) {
    int ax = face / 2;
    double sgn = face % 2 ? 1.0 : -1.0;
    for (int k = 0; k < 40; k++) {
      /* From D outside the face, towards it with a tangential tilt, aimed
       * at a point well inside the face. */
      double D = rnd_in(0.2, 2.0), pb[3], db[3], aim[3];
      for (int i = 0; i < 3; i++) pb[i] = i == ax ? sgn * (a[i] + D) : rnd_in(-0.5, 0.5) * a[i];
      for (int i = 0; i < 3; i++) aim[i] = i == ax ? sgn * a[i] : rnd_in(-0.5, 0.5) * a[i];
      for (int i = 0; i < 3; i++) db[i] = aim[i] - pb[i];
      double len = norm3(db);
      double o[3], d[3], t, n[3];
      to_world_point(&ob, pb, o);
      rot_apply(ob.rot, db, d);
      unit3(d);
      assert_int_equal(sk_obstacle_raycast(&ob, o, d, 10.0, &t, n), 1);
      assert_near(t, len, TOL); /* the aim point is on the face */
      double nb[3] = {0, 0, 0}, nw[3];
      nb[ax] = sgn;
      rot_apply(ob.rot, nb, nw);
      for (int i = 0; i < 3; i++) assert_near(n[i], nw[i], TOL);
    }
  }
  /* Sampling: the top face is flat at c_z + a_z inside the turned
   * footprint, and absent at a corner of the axis-aligned box that the
   * turned cleat does not cover. */
  double z, g[2];
  assert_int_equal(sk_obstacle_top(&ob, c[0] + 0.3 * cos(PI / 6), c[1] + 0.3 * sin(PI / 6),
                                   &z, g),
                   1);
  assert_near(z, c[2] + a[2], TOL);
  assert_near(g[0], 0, TOL);
  assert_near(g[1], 0, TOL);
  assert_int_equal(sk_obstacle_top(&ob, ob.hi[0] - 0.01, ob.lo[1] + 0.01, &z, g), 0);
  /* On a vertical side face (body x = a, to within the rounding of the
   * turn; exactly for an upright box): the top face, flat. */
  double side_b[3] = {a[0] * (1 - 1e-12), 0.02, 0}, side_w[3];
  to_world_point(&ob, side_b, side_w);
  assert_int_equal(sk_obstacle_top(&ob, side_w[0], side_w[1], &z, g), 1);
  assert_near(z, c[2] + a[2], TOL);
  assert_near(g[0], 0, TOL);
  sk_obstacle upright = prepared(SKOG_OBSTACLE_BOX, 0.5, 0.25, 0.05, NULL, 0.25, 0.125, 0.05);
  assert_int_equal(sk_obstacle_top(&upright, 0.75, 0.375, &z, g), 1); /* the corner */
  assert_near(z, 0.1, TOL);
  assert_near(g[0], 0, 0);
  assert_near(g[1], 0, 0);
}

/* --- the cylinder stump ------------------------------------------------------ */

static void cylinder_stump_side_and_top(void **state) {
  (void)state;
  const double r = 0.25, hh = 0.3, c[3] = {0, 0, 0.3};
  sk_obstacle ob = prepared(SKOG_OBSTACLE_CYLINDER, c[0], c[1], c[2], NULL, r, 0, hh);
  /* Side: a horizontal ray at y = 0.1 meets x = sqrt(r^2 - 0.1^2). */
  double o[3] = {2.0, 0.1, 0.2}, d[3] = {-1, 0, 0}, t, n[3];
  assert_int_equal(sk_obstacle_raycast(&ob, o, d, 10.0, &t, n), 1);
  double xs = sqrt(r * r - 0.01);
  assert_near(t, 2.0 - xs, TOL);
  assert_near(n[0], xs / r, TOL);
  assert_near(n[1], 0.1 / r, TOL);
  assert_near(n[2], 0, TOL);
  /* Top: straight down at (0.1, 0.1) meets the cap at 0.6. */
  double o2[3] = {0.1, 0.1, 3.0}, d2[3] = {0, 0, -1};
  assert_int_equal(sk_obstacle_raycast(&ob, o2, d2, 10.0, &t, n), 1);
  assert_near(t, 3.0 - 0.6, TOL);
  assert_near(n[2], 1.0, TOL);
  /* Slanted, from (1, 0, 1.1) down at 1 in 2: */
  double o3[3] = {1.0, 0.0, 1.1}, d3[3] = {-1.0, 0, -0.5};
  unit3(d3);
  assert_int_equal(sk_obstacle_raycast(&ob, o3, d3, 10.0, &t, n), 1);
  /* The ray crosses z = 0.6 at x = 0; it crosses the rim cylinder x = r
   * above the cap (z = 0.725), so the cap is the entry. */
  assert_near(t, sqrt(1.25), TOL);
  assert_near(n[2], 1.0, TOL);
  /* A lower slanted ray enters through the side: z at x = r is below 0.6. */
  double o4[3] = {1.0, 0.0, 0.9}, d4[3] = {-1.0, 0, -0.5};
  unit3(d4);
  assert_int_equal(sk_obstacle_raycast(&ob, o4, d4, 10.0, &t, n), 1);
  assert_near(t, (1.0 - r) * sqrt(1.25), TOL);
  assert_near(n[0], 1.0, TOL);
  /* Sampling: the cap is the top everywhere over the disc, the rim
   * included (its side is vertical). */
  double z, g[2];
  assert_int_equal(sk_obstacle_top(&ob, r, 0, &z, g), 1);
  assert_near(z, 0.6, TOL);
  assert_near(g[0], 0, 0);
  assert_int_equal(sk_obstacle_top(&ob, r * 1.0001, 0, &z, g), 0);
}

static void lying_cylinder_top_is_its_side(void **state) {
  (void)state;
  /* Turned 90 degrees about y: the axis lies along x; over (x, y) the top
   * is c_z + sqrt(r^2 - y^2), slope -y / sqrt(r^2 - y^2) across it. */
  double q[4];
  quat_axis(q, 0, 1, 0, PI / 2);
  const double r = 0.2, cz = 0.2;
  sk_obstacle ob = prepared(SKOG_OBSTACLE_CYLINDER, 0, 0, cz, q, r, 0, 1.0);
  for (int k = 0; k < 21; k++) {
    double y = -0.19 + 0.019 * k, z, g[2];
    double s = sqrt(r * r - y * y);
    assert_int_equal(sk_obstacle_top(&ob, 0.3, y, &z, g), 1);
    assert_near(z, cz + s, TOL);
    assert_near(g[0], 0, TOL);
    assert_near(g[1], -y / s, 1e-8); /* slope up to ~4.4: the cos of 1e-16 rounding */
  }
  /* Beyond the flat end at x = 1 nothing. */
  double z, g[2];
  assert_int_equal(sk_obstacle_top(&ob, 1.01, 0, &z, g), 0);
}

/* --- the capsule log ---------------------------------------------------------- */

static void lying_capsule_log_vertical_rays(void **state) {
  (void)state;
  double q[4];
  quat_axis(q, 1, 0, 0, PI / 2); /* body z -> world -y: the log lies along y */
  const double r = 0.2, hl = 1.0, cz = 0.2;
  sk_obstacle ob = prepared(SKOG_OBSTACLE_CAPSULE, 0, 0, cz, q, r, 0, hl);
  assert_near(ob.lo[1], -(hl + r), 1e-12);
  assert_near(ob.hi[2], cz + r, 1e-12);
  /* Over the core: the top of the log is c_z + sqrt(r^2 - x^2). */
  double o[3] = {0.05, 0.5, 3.0}, d[3] = {0, 0, -1}, t, n[3];
  assert_int_equal(sk_obstacle_raycast(&ob, o, d, 10.0, &t, n), 1);
  double s = sqrt(r * r - 0.05 * 0.05);
  assert_near(t, 3.0 - (cz + s), TOL);
  assert_near(n[0], 0.05 / r, TOL);
  assert_near(n[1], 0, TOL);
  assert_near(n[2], s / r, TOL);
  /* Straight over the axis: the very top, r above the centre. */
  double o2[3] = {0, -0.7, 3.0};
  assert_int_equal(sk_obstacle_raycast(&ob, o2, d, 10.0, &t, n), 1);
  assert_near(t, 3.0 - (cz + r), TOL);
  /* Over the rounded end at y = 1.1: the sphere about (0, 1, c_z). */
  double x = 0.05, y = 1.1, dz = sqrt(r * r - x * x - 0.01), z, g[2];
  double o3[3] = {x, y, 3.0};
  assert_int_equal(sk_obstacle_raycast(&ob, o3, d, 10.0, &t, n), 1);
  assert_near(t, 3.0 - (cz + dz), TOL);
  assert_near(n[1], 0.1 / r, TOL);
  assert_int_equal(sk_obstacle_top(&ob, x, y, &z, g), 1);
  assert_near(z, cz + dz, TOL);
  assert_near(g[0], -x / dz, TOL);
  assert_near(g[1], -0.1 / dz, TOL);
  /* Along the log from its end: enters the end sphere at y = 1.2. */
  double o4[3] = {0, 3.0, cz}, d4[3] = {0, -1, 0};
  assert_int_equal(sk_obstacle_raycast(&ob, o4, d4, 10.0, &t, n), 1);
  assert_near(t, 3.0 - (hl + r), TOL);
  assert_near(n[1], 1.0, TOL);
}

/* --- misses, max_dist, rays from inside ----------------------------------------- */

static void rays_that_miss(void **state) {
  (void)state;
  sk_obstacle s = prepared(SKOG_OBSTACLE_ELLIPSOID, 0, 0, 0, NULL, 0.5, 0.5, 0.5);
  sk_obstacle b = prepared(SKOG_OBSTACLE_BOX, 0, 0, 0, NULL, 0.5, 0.5, 0.5);
  sk_obstacle* all[2] = {&s, &b};
  for (int k = 0; k < 2; k++) {
    const sk_obstacle *ob = all[k];
    double t, n[3];
    double o[3] = {2, 0, 0}, away[3] = {1, 0, 0}, beside[3] = {0, 1, 0}, towards[3] = {-1, 0, 0};
    assert_int_equal(sk_obstacle_raycast(ob, o, away, 10.0, &t, n), 0);   /* behind the ray */
    assert_int_equal(sk_obstacle_raycast(ob, o, beside, 10.0, &t, n), 0); /* passes beside */
    assert_int_equal(sk_obstacle_raycast(ob, o, towards, 1.49, &t, n), 0); /* short of it */
    assert_int_equal(sk_obstacle_raycast(ob, o, towards, 1.5, &t, n), 1);  /* just reaches */
    assert_near(t, 1.5, TOL);
    double o2[3] = {2, 0.51, 0};
    assert_int_equal(sk_obstacle_raycast(ob, o2, towards, 10.0, &t, n), 0); /* 1 cm off */
    assert_int_equal(sk_obstacle_raycast(ob, o, towards, -1.0, &t, n), 0);
    assert_int_equal(sk_obstacle_raycast(ob, o, towards, NAN, &t, n), 0);
  }
  /* A capsule is missed between its rounded end and the box around it. */
  sk_obstacle c = prepared(SKOG_OBSTACLE_CAPSULE, 0, 0, 0, NULL, 0.2, 0, 0.5);
  double t, n[3], o[3] = {0.19, 0.19, 3}, d[3] = {0, 0, -1};
  assert_int_equal(sk_obstacle_raycast(&c, o, d, 10.0, &t, n), 0);
}

static void rays_from_inside_hit_at_zero(void **state) {
  (void)state;
  double t, n[3], d[3] = {0.3, -0.2, 0.9};
  unit3(d);
  /* Box: the nearest face's normal (near the top: +z, turned with it). */
  double q[4];
  quat_axis(q, 0, 0, 1, 0.7);
  sk_obstacle b = prepared(SKOG_OBSTACLE_BOX, 1, 1, 1, q, 0.5, 0.4, 0.3);
  double ob_[3] = {1.05, 0.98, 1.25};
  assert_int_equal(sk_obstacle_raycast(&b, ob_, d, 10.0, &t, n), 1);
  assert_near(t, 0, 0);
  assert_near(n[2], 1.0, TOL);
  /* Sphere: radial. */
  sk_obstacle s = prepared(SKOG_OBSTACLE_ELLIPSOID, 0, 0, 0, NULL, 1, 1, 1);
  double os[3] = {0.3, 0.4, 0};
  assert_int_equal(sk_obstacle_raycast(&s, os, d, 10.0, &t, n), 1);
  assert_near(t, 0, 0);
  assert_near(n[0], 0.6, TOL);
  assert_near(n[1], 0.8, TOL);
  /* At the very centre no piece is nearest: against the ray. */
  double oc[3] = {0, 0, 0};
  assert_int_equal(sk_obstacle_raycast(&s, oc, d, 10.0, &t, n), 1);
  for (int i = 0; i < 3; i++) assert_near(n[i], -d[i], TOL);
  /* Cylinder: near its side, radial; near its cap, axial. */
  sk_obstacle c = prepared(SKOG_OBSTACLE_CYLINDER, 0, 0, 0, NULL, 0.5, 0, 1.0);
  double oside[3] = {0, -0.45, 0.1}, ocap[3] = {0.1, 0, -0.95};
  assert_int_equal(sk_obstacle_raycast(&c, oside, d, 10.0, &t, n), 1);
  assert_near(n[1], -1.0, TOL);
  assert_int_equal(sk_obstacle_raycast(&c, ocap, d, 10.0, &t, n), 1);
  assert_near(n[2], -1.0, TOL);
  /* Paraboloid: near the base, straight down. Capsule: from its core. */
  sk_obstacle p = prepared(SKOG_OBSTACLE_PARABOLOID, 0, 0, 0, NULL, 0.3, 0, 0.2);
  double op[3] = {0.02, 0.0, 0.01};
  assert_int_equal(sk_obstacle_raycast(&p, op, d, 10.0, &t, n), 1);
  assert_near(t, 0, 0);
  assert_near(n[2], -1.0, TOL);
  sk_obstacle l = prepared(SKOG_OBSTACLE_CAPSULE, 0, 0, 0, NULL, 0.2, 0, 0.5);
  double ol[3] = {0.0, 0.1, 0.6};
  assert_int_equal(sk_obstacle_raycast(&l, ol, d, 10.0, &t, n), 1);
  assert_near(n[1], 0.1 / sqrt(0.02), TOL);
  assert_near(n[2], 0.1 / sqrt(0.02), TOL);
  /* On the surface, leaving: a hit at 0 with the surface's normal. */
  double on[3] = {1, 0, 0}, out[3] = {1, 0, 0};
  assert_int_equal(sk_obstacle_raycast(&s, on, out, 10.0, &t, n), 1);
  assert_near(t, 0, 0);
  assert_near(n[0], 1.0, TOL);
}

/* --- bounding boxes ---------------------------------------------------------------- */

static void bounding_boxes_are_tight(void **state) {
  (void)state;
  double q[4];
  quat_axis(q, 0, 0, 1, PI / 6);
  double cs = cos(PI / 6), sn = sin(PI / 6);
  sk_obstacle b = prepared(SKOG_OBSTACLE_BOX, 0, 0, 0, q, 0.5, 0.1, 0.05);
  assert_near(b.hi[0], 0.5 * cs + 0.1 * sn, 1e-14);
  assert_near(b.hi[1], 0.5 * sn + 0.1 * cs, 1e-14);
  assert_near(b.lo[2], -0.05, 1e-14);
  /* A cylinder tilted by 30 degrees about x: along y, |u_y| h + r cos. */
  quat_axis(q, 1, 0, 0, PI / 6);
  sk_obstacle c = prepared(SKOG_OBSTACLE_CYLINDER, 0, 0, 1, q, 0.2, 0, 0.5);
  assert_near(c.hi[1] - c.lo[1], 2 * (0.5 * sn + 0.2 * cs), 1e-14);
  assert_near(c.hi[2], 1 + 0.5 * cs + 0.2 * sn, 1e-14);
  assert_near(c.hi[0], 0.2, 1e-14);
  /* An ellipsoid: sqrt(sum (R_ij a_j)^2). */
  sk_obstacle e = prepared(SKOG_OBSTACLE_ELLIPSOID, 0, 0, 0, q, 0.5, 0.3, 0.2);
  assert_near(e.hi[1], sqrt(0.3 * 0.3 * cs * cs + 0.2 * 0.2 * sn * sn), 1e-14);
  /* An upright paraboloid: the disc, base to apex. */
  sk_obstacle p = prepared(SKOG_OBSTACLE_PARABOLOID, 1, 2, 3, NULL, 0.3, 0, 0.2);
  assert_near(p.lo[0], 0.7, 1e-14);
  assert_near(p.hi[1], 2.3, 1e-14);
  assert_near(p.lo[2], 3.0, 1e-14);
  assert_near(p.hi[2], 3.2, 1e-14);
  /* Every support point lies in the box and on the solid. */
  rng_seed(6);
  const sk_obstacle *all[4] = {&b, &c, &e, &p};
  for (int k = 0; k < 4; k++)
    for (int s = 0; s < 200; s++) {
      double dir[3], pt[3];
      rnd_unit(dir);
      sk_obstacle_support(all[k], dir, pt);
      for (int i = 0; i < 3; i++) assert_true(pt[i] >= all[k]->lo[i] && pt[i] <= all[k]->hi[i]);
    }
}

/* --- libccd: the generic reference raycast -------------------------------------------- */

typedef struct {
  double a[3], b[3];
} segment;

static void segment_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out) {
  const segment *s = obj;
  double e[3] = {s->b[0] - s->a[0], s->b[1] - s->a[1], s->b[2] - s->a[2]};
  const double *p = dot3(dir->v, e) > 0 ? s->b : s->a;
  for (int i = 0; i < 3; i++) out->v[i] = p[i];
}

static void segment_center(const void *obj, ccd_vec3_t *out) {
  const segment *s = obj;
  for (int i = 0; i < 3; i++) out->v[i] = 0.5 * (s->a[i] + s->b[i]);
}

/* Does the segment [o, o + t d] meet the obstacle? libccd's MPR, refined
 * to 1e-12 m. (libccd's ccdGJKIntersect was tried first: it reports
 * "apart" for a segment that enters a sphere by up to ~1e-4 m, so that a
 * bisection on it is good to only 1e-4.) */
static int segment_meets(const sk_obstacle *ob, const double o[3], const double d[3], double t) {
  segment s;
  for (int i = 0; i < 3; i++) s.a[i] = o[i], s.b[i] = o[i] + t * d[i];
  ccd_t ccd;
  sk_ccd_setup(&ccd, 1e-12);
  ccd.support1 = sk_obstacle_ccd_support;
  ccd.center1 = sk_obstacle_ccd_center;
  ccd.support2 = segment_support;
  ccd.center2 = segment_center;
  return ccdMPRIntersect(ob, &s, &ccd);
}

/* The first hit as the smallest t at which the segment meets the solid:
 * monotone in t, so bisection (to 1e-13 m) finds it. */
static int reference_raycast(const sk_obstacle *ob, const double o[3], const double d[3],
                             double max_dist, double *t) {
  if (!segment_meets(ob, o, d, max_dist)) return 0;
  if (segment_meets(ob, o, d, 0)) {
    *t = 0;
    return 1;
  }
  double lo = 0, hi = max_dist;
  while (hi - lo > 1e-13) {
    double mid = 0.5 * (lo + hi);
    if (segment_meets(ob, o, d, mid))
      hi = mid;
    else
      lo = mid;
  }
  *t = hi;
  return 1;
}

/* A point deep inside each solid and a radius of a ball about it that the
 * solid holds (body frame). */
static void deep_inside(int kind, const double a[3], double p[3], double *rad) {
  p[0] = p[1] = p[2] = 0;
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID:
    case SKOG_OBSTACLE_BOX: *rad = 0.6 * fmin(a[0], fmin(a[1], a[2])); return;
    case SKOG_OBSTACLE_CYLINDER: *rad = 0.6 * fmin(a[0], a[2]); return;
    case SKOG_OBSTACLE_CAPSULE: p[2] = rnd_in(-a[2], a[2]); *rad = 0.6 * a[0]; return;
    case SKOG_OBSTACLE_PARABOLOID: p[2] = a[2] / 3; *rad = 0.2 * fmin(a[0], a[2]); return;
  }
}

static void closed_forms_agree_with_libccd(void **state) {
  (void)state;
  rng_seed(7);
  struct { int kind; double s[3]; const char *name; } shapes[] = {
      {SKOG_OBSTACLE_ELLIPSOID, {0.4, 0.4, 0.4}, "sphere"},
      {SKOG_OBSTACLE_ELLIPSOID, {0.6, 0.35, 0.2}, "ellipsoid"},
      {SKOG_OBSTACLE_PARABOLOID, {0.3, 0.3, 0.2}, "paraboloid"},
      {SKOG_OBSTACLE_CYLINDER, {0.25, 0.25, 0.4}, "cylinder"},
      {SKOG_OBSTACLE_CAPSULE, {0.15, 0.15, 0.8}, "capsule"},
      {SKOG_OBSTACLE_BOX, {0.5, 0.1, 0.06}, "box"},
  };
  for (size_t k = 0; k < sizeof shapes / sizeof shapes[0]; k++) {
    double q[4];
    rnd_quat(q);
    sk_obstacle ob = prepared(shapes[k].kind, rnd_in(-2, 2), rnd_in(-2, 2), rnd_in(0, 1), q,
                              shapes[k].s[0], shapes[k].s[1], shapes[k].s[2]);
    double bound = 0; /* a ball about the centre that holds the solid */
    for (int i = 0; i < 3; i++)
      bound += fmax(fabs(ob.hi[i] - ob.desc.centre[i]), fabs(ob.lo[i] - ob.desc.centre[i])) *
               fmax(fabs(ob.hi[i] - ob.desc.centre[i]), fabs(ob.lo[i] - ob.desc.centre[i]));
    bound = sqrt(bound);
    double worst = 0;
    int hits = 0, misses = 0, insides = 0;
    for (int s = 0; s < 300; s++) {
      double u[3], o[3], d[3], tb[3], target[3], v[3], rad = 0;
      rnd_unit(u);
      axpy3(o, ob.desc.centre, rnd_in(1.5, 3.0) * bound, u);
      deep_inside(shapes[k].kind, ob.desc.size, tb, &rad);
      rnd_ball(v);
      for (int i = 0; i < 3; i++) tb[i] += rad * v[i];
      to_world_point(&ob, tb, target);
      assert_true(inside_world(&ob, target));
      int mode = s % 6; /* 0-3: through the inside, 4: clear miss, 5: from inside */
      if (mode == 5) memcpy(o, target, sizeof o);
      for (int i = 0; i < 3; i++) d[i] = target[i] - o[i];
      if (mode == 5) rnd_unit(d);
      if (mode == 4) { /* a line whose nearest point to the centre is 5 % outside the ball */
        double w[3], side[3], across[3], pass[3], beta = rnd_in(-1, 1);
        rnd_unit(w);
        for (int i = 0; i < 3; i++) side[i] = w[i] - dot3(w, u) * u[i];
        unit3(side);
        across[0] = u[1] * side[2] - u[2] * side[1];
        across[1] = u[2] * side[0] - u[0] * side[2];
        across[2] = u[0] * side[1] - u[1] * side[0];
        for (int i = 0; i < 3; i++) d[i] = -u[i] * cos(beta) + across[i] * sin(beta);
        axpy3(pass, ob.desc.centre, 1.05 * bound, side);
        axpy3(o, pass, -rnd_in(1.0, 3.0) * bound, d);
      }
      unit3(d);
      double t = -1, n[3], tr = -2;
      int hit = sk_obstacle_raycast(&ob, o, d, 10.0, &t, n);
      int ref = reference_raycast(&ob, o, d, 10.0, &tr);
      assert_int_equal(hit, mode != 4);
      assert_int_equal(ref, hit);
      if (!hit) {
        misses++;
        continue;
      }
      if (mode == 5) {
        insides++;
        assert_near(t, 0, 0);
        assert_near(tr, 0, 0);
        continue;
      }
      hits++;
      assert_near(t, tr, CCD_TOL);
      worst = fmax(worst, fabs(t - tr));
    }
    printf("libccd reference, %-10s: %d hits (worst |t - t_ccd| %.3g m), %d misses, %d from "
           "inside\n",
           shapes[k].name, hits, worst, misses, insides);
  }
}

/* --- the tyre's broad phase ------------------------------------------------------------- */

/* Signed distance from p to the solid cylinder (centre c, unit axis u,
 * radius r, half width w): negative inside. */
static double cylinder_distance(const double c[3], const double u[3], double r, double w,
                                const double p[3]) {
  double rel[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  double ax = dot3(rel, u), perp[3];
  for (int i = 0; i < 3; i++) perp[i] = rel[i] - ax * u[i];
  double da = fabs(ax) - w, dr = norm3(perp) - r;
  if (da <= 0 && dr <= 0) return fmax(da, dr);
  return sqrt(fmax(da, 0) * fmax(da, 0) + fmax(dr, 0) * fmax(dr, 0));
}

static void touches_cylinder_agrees_with_brute_force(void **state) {
  (void)state;
  rng_seed(8);
  int kinds[5] = {SKOG_OBSTACLE_ELLIPSOID, SKOG_OBSTACLE_PARABOLOID, SKOG_OBSTACLE_CYLINDER,
                  SKOG_OBSTACLE_CAPSULE, SKOG_OBSTACLE_BOX};
  double sizes[5][3] = {{0.4, 0.25, 0.2}, {0.3, 0.3, 0.2}, {0.25, 0.25, 0.3},
                        {0.15, 0.15, 0.6}, {0.5, 0.1, 0.06}};
  const double r0 = 0.5, hw = 0.3;
  int overlap = 0, apart = 0, unclear = 0;
  for (int k = 0; k < 5; k++) {
    double q[4];
    rnd_quat(q);
    sk_obstacle ob = prepared(kinds[k], 0, 0, 0, q, sizes[k][0], sizes[k][1], sizes[k][2]);
    /* The solid sampled on a body-frame grid of spacing h: every point of
     * it lies within sqrt(3) h of a sample (h < 0.03 m here). */
    enum { N = 24 };
    double ext[3] = {sizes[k][0], kinds[k] == SKOG_OBSTACLE_ELLIPSOID ||
                                          kinds[k] == SKOG_OBSTACLE_BOX
                                      ? sizes[k][1]
                                      : sizes[k][0],
                     sizes[k][2] + (kinds[k] == SKOG_OBSTACLE_CAPSULE ? sizes[k][0] : 0)};
    double h = 0;
    for (int i = 0; i < 3; i++) h = fmax(h, 2 * ext[i] / (N - 1));
    double margin = 2 * sqrt(3.0) * h;
    for (int s = 0; s < 60; s++) {
      double c[3], u[3];
      for (int i = 0; i < 3; i++) c[i] = rnd_in(-0.9, 0.9);
      rnd_unit(u);
      double dmin = INFINITY;
      for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++)
          for (int l = 0; l < N; l++) {
            double qb[3] = {-ext[0] + 2 * ext[0] * i / (N - 1), -ext[1] + 2 * ext[1] * j / (N - 1),
                            -ext[2] + 2 * ext[2] * l / (N - 1)};
            if (!inside_body(kinds[k], ob.desc.size, qb)) continue;
            double pw[3];
            to_world_point(&ob, qb, pw);
            dmin = fmin(dmin, cylinder_distance(c, u, r0, hw, pw));
          }
      int got = sk_obstacle_touches_cylinder(&ob, c, u, r0, hw);
      if (dmin < -margin) { /* a sample lies deep inside the tyre */
        assert_int_equal(got, 1);
        overlap++;
      } else if (dmin > margin) { /* every point of the solid is clear */
        assert_int_equal(got, 0);
        apart++;
      } else {
        unclear++;
      }
    }
  }
  printf("touches_cylinder: %d overlapping and %d apart agree; %d too close to call\n", overlap,
         apart, unclear);
  assert_true(overlap > 30 && apart > 30);
  /* Arguments that make no cylinder. */
  sk_obstacle ob = prepared(SKOG_OBSTACLE_ELLIPSOID, 0, 0, 0, NULL, 1, 1, 1);
  double c[3] = {0, 0, 0}, zero[3] = {0, 0, 0}, u[3] = {0, 1, 0}, bad[3] = {0, NAN, 0};
  assert_int_equal(sk_obstacle_touches_cylinder(&ob, c, zero, 0.5, 0.3), SKOG_EINVAL);
  assert_int_equal(sk_obstacle_touches_cylinder(&ob, bad, u, 0.5, 0.3), SKOG_EINVAL);
  assert_int_equal(sk_obstacle_touches_cylinder(&ob, c, u, -0.5, 0.3), SKOG_EINVAL);
  assert_int_equal(sk_obstacle_touches_cylinder(&ob, c, u, 0.5, NAN), SKOG_EINVAL);
}

/* A tyre resting on a stone, lowered in millimetre steps: the answer flips
 * once, within libccd's tolerance of where the geometry says. */
static void touches_cylinder_flips_where_the_tyre_meets_a_sphere(void **state) {
  (void)state;
  sk_obstacle ob = prepared(SKOG_OBSTACLE_ELLIPSOID, 0, 0, 0.1, NULL, 0.1, 0.1, 0.1);
  double u[3] = {0, 1, 0}, r0 = 0.6, hw = 0.3;
  /* The rim touches the stone's top when the centre is at 0.2 + r0. */
  for (int k = -20; k <= 20; k++) {
    double zc = 0.2 + r0 + 1e-3 * k, c[3] = {0, 0.1, zc};
    if (k == 0) continue; /* touching: libccd may say either */
    assert_int_equal(sk_obstacle_touches_cylinder(&ob, c, u, r0, hw), k < 0 ? 1 : 0);
  }
}

/* libccd's MPR test has no iteration bound of its own; the support
 * budget cuts a runaway call short and answers "overlap", never "apart". */
static void touches_cylinder_budget_errs_on_the_side_of_overlap(void **state) {
  (void)state;
  rng_seed(10);
  int cut = 0;
  for (int k = 0; k < 200; k++) {
    double q[4], c[3], u[3];
    rnd_quat(q);
    sk_obstacle ob = prepared(1 + k % 5, 0, 0, 0, q, 0.3, 0.2, 0.25);
    for (int i = 0; i < 3; i++) c[i] = rnd_in(-0.8, 0.8);
    rnd_unit(u);
    int full = sk_obstacle_touches_cylinder(&ob, c, u, 0.5, 0.3);
    for (unsigned long b = 0; b < 8; b++) {
      int got = sk_obstacle_touches_cylinder_budget(&ob, c, u, 0.5, 0.3, b);
      assert_true(got == full || got == 1);
      cut += got != full;
    }
  }
  printf("support budget: %d cut-short queries, all answered overlap\n", cut);
  assert_true(cut > 0); /* the guard was exercised */
}

/* --- validation --------------------------------------------------------------------- */

static void expect_rejected(skog_terrain *t, skog_obstacle d, int code, const char *needle) {
  skog_error err;
  int rc = skog_terrain_add_obstacle(t, &d, &err);
  if (rc != code || !strstr(err.message, needle)) {
    print_error("got %d '%s', expected %d with '%s'\n", rc, err.message, code, needle);
    fail();
  }
}

static void invalid_obstacles_are_rejected(void **state) {
  (void)state;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.8, &t, &err), &err);
  skog_obstacle ok = desc_of(SKOG_OBSTACLE_BOX, 0, 0, 0, NULL, 0.5, 0.1, 0.05), d;
  d = ok, d.kind = 0;
  expect_rejected(t, d, SKOG_EINVAL, "kind 0 is unknown");
  d = ok, d.kind = 6;
  expect_rejected(t, d, SKOG_EINVAL, "kind 6 is unknown");
  d = ok, d.centre[1] = NAN;
  expect_rejected(t, d, SKOG_EINVAL, "centre[1]");
  d = ok, d.size[0] = 0;
  expect_rejected(t, d, SKOG_EINVAL, "box obstacle: size[0] = 0 must be finite and > 0");
  d = ok, d.size[1] = -0.1;
  expect_rejected(t, d, SKOG_EINVAL, "size[1]");
  d = ok, d.size[2] = INFINITY;
  expect_rejected(t, d, SKOG_EINVAL, "size[2]");
  d = ok, d.size[2] = 2e6;
  expect_rejected(t, d, SKOG_ERANGE, "size[2] = 2e+06 m is outside");
  d = ok, d.rotation[2] = INFINITY;
  expect_rejected(t, d, SKOG_EINVAL, "rotation[2]");
  d = ok, d.mu = NAN;
  expect_rejected(t, d, SKOG_EINVAL, "mu");
  d = ok, d.struct_size = offsetof(skog_obstacle, mu);
  expect_rejected(t, d, SKOG_EINVAL, "struct_size");
  assert_int_equal(skog_terrain_add_obstacle(t, NULL, &err), SKOG_EINVAL);
  assert_int_equal(skog_terrain_obstacle_count(t), 0);

  /* Accepted: a cylinder's size[1] is ignored (NaN too); the all-zero
   * quaternion is no rotation; a non-unit one is normalised; an obstacle
   * wholly below the ground is allowed (it is simply never seen). */
  d = desc_of(SKOG_OBSTACLE_CYLINDER, 5, 0, 0, NULL, 0.2, NAN, 0.3);
  assert_skog_ok(skog_terrain_add_obstacle(t, &d, &err), &err);
  sk_obstacle ob;
  double zero[4] = {0, 0, 0, 0}, scaled[4] = {0, 0, 0, 3};
  d = desc_of(SKOG_OBSTACLE_BOX, 0, 0, 0, zero, 0.5, 0.1, 0.05);
  assert_skog_ok(sk_obstacle_prepare(&d, &ob, &err), &err);
  assert_near(ob.rot[0], 1, 0);
  assert_near(ob.rot[4], 1, 0);
  assert_near(ob.desc.rotation[0], 1, 0);
  d = desc_of(SKOG_OBSTACLE_BOX, 0, 0, 0, scaled, 0.5, 0.1, 0.05);
  assert_skog_ok(sk_obstacle_prepare(&d, &ob, &err), &err); /* 180 degrees about z */
  assert_near(ob.rot[0], -1, 1e-15);
  assert_near(ob.rot[4], -1, 1e-15);
  assert_near(ob.rot[8], 1, 1e-15);
  assert_near(ob.desc.rotation[3], 1, 1e-15);
  d = desc_of(SKOG_OBSTACLE_ELLIPSOID, 0, 0, -5, NULL, 0.5, 0.5, 0.5);
  assert_skog_ok(skog_terrain_add_obstacle(t, &d, &err), &err);
  assert_int_equal(skog_terrain_obstacle_count(t), 2);
  skog_terrain_point p;
  assert_int_equal(skog_terrain_sample(t, 0, 0, &p), SKOG_OK);
  assert_near(p.z, 0, 0); /* the buried sphere stays below */
  assert_int_equal(skog_terrain_sample(t, 5, 0, &p), SKOG_OK);
  assert_near(p.z, 0.3, 0); /* the cylinder's cap */
  skog_terrain_free(t);
}

/* --- through the public terrain API --------------------------------------------------- */

static skog_terrain *plane_with(const skog_obstacle *obs, int n) {
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0.0, 0.0, 0.0, 0.7, &t, &err), &err);
  for (int k = 0; k < n; k++) assert_skog_ok(skog_terrain_add_obstacle(t, &obs[k], &err), &err);
  return t;
}

static void terrain_sees_a_sphere_stone(void **state) {
  (void)state;
  rng_seed(9);
  /* A stone of radius 0.3 sunk 0.1 into flat ground at z = 0. */
  const double r = 0.3, c[3] = {1.0, 2.0, 0.2};
  skog_obstacle d = desc_of(SKOG_OBSTACLE_ELLIPSOID, c[0], c[1], c[2], NULL, r, r, r);
  d.mu = 0.5;
  skog_terrain *t = plane_with(&d, 1);
  /* Sample: the stone's top where it stands above the ground. */
  for (int k = 0; k < 200; k++) {
    double rho = 0.28 * sqrt(rnd()), phi = rnd_in(0, 2 * PI);
    double x = c[0] + rho * cos(phi), y = c[1] + rho * sin(phi), s = sqrt(r * r - rho * rho);
    skog_terrain_point p;
    assert_int_equal(skog_terrain_sample(t, x, y, &p), SKOG_OK);
    assert_near(p.z, c[2] + s, TOL);
    assert_near(p.dzdx, -(x - c[0]) / s, 1e-8); /* slopes up to ~2.7 */
    assert_near(p.dzdy, -(y - c[1]) / s, 1e-8);
    assert_near(p.mu, 0.5, 0);
  }
  skog_terrain_point p;
  assert_int_equal(skog_terrain_sample(t, c[0] + 0.5, c[1], &p), SKOG_OK);
  assert_near(p.z, 0, 0);
  assert_near(p.mu, 0.7, 0);
  /* Raycast: rays aimed at the stone's upper half hit it where the
   * closed form says; rays that pass beside it hit the plane. */
  double worst = 0;
  for (int k = 0; k < 300; k++) {
    double u[3], o[3], dir[3], target[3], v[3];
    rnd_unit(u);
    u[2] = fabs(u[2]) + 0.2;
    unit3(u);
    axpy3(o, c, 3.0, u);
    rnd_ball(v);
    v[2] = fabs(v[2]);
    axpy3(target, c, 0.95 * r, v); /* upper half: above the ground */
    for (int i = 0; i < 3; i++) dir[i] = target[i] - o[i];
    unit3(dir);
    double w[3] = {o[0] - c[0], o[1] - c[1], o[2] - c[2]};
    double tca = -dot3(w, dir), d2 = dot3(w, w) - tca * tca, expect = tca - sqrt(r * r - d2);
    double dist;
    skog_terrain_point hit;
    assert_int_equal(skog_terrain_raycast(t, o, dir, 10.0, &dist, &hit), SKOG_OK);
    assert_near(dist, expect, TOL);
    assert_near(hit.z, o[2] + expect * dir[2], TOL);
    assert_near(hit.mu, 0.5, 0);
    worst = fmax(worst, fabs(dist - expect));
  }
  printf("terrain raycast onto a sphere stone: 300 rays, worst |t - closed form| %.3g m\n", worst);
  /* Beside it: the plane, at the distance the plane says. */
  double o[3] = {c[0] + 1.0, c[1], 1.0}, dir[3] = {0.6, 0, -0.8}, dist;
  skog_terrain_point hit;
  assert_int_equal(skog_terrain_raycast(t, o, dir, 10.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 1.25, TOL);
  assert_near(hit.z, 0, TOL);
  assert_near(hit.mu, 0.7, 0);
  /* Grazing over the top: passes 1 cm above, lands on the plane beyond. */
  double og[3] = {c[0] - 2.0, c[1], c[2] + r + 0.01 + 2.0 * 0.1}, dg[3] = {1, 0, -0.1};
  unit3(dg);
  assert_int_equal(skog_terrain_raycast(t, og, dg, 10.0, &dist, &hit), SKOG_OK);
  assert_near(og[2] + dist * dg[2], 0, TOL);
  skog_terrain_free(t);
}

static void terrain_raycast_onto_a_cleat_and_a_stump(void **state) {
  (void)state;
  double q[4];
  quat_axis(q, 0, 0, 1, PI / 6);
  skog_obstacle obs[2] = {
      desc_of(SKOG_OBSTACLE_BOX, 0.0, 0.0, 0.05, q, 0.5, 0.1, 0.05),      /* cleat, 10 cm tall */
      desc_of(SKOG_OBSTACLE_CYLINDER, 3.0, 0.0, 0.25, NULL, 0.2, 0, 0.25) /* stump, 50 cm */
  };
  skog_terrain *t = plane_with(obs, 2);
  double dist;
  skog_terrain_point hit;
  /* Down onto the cleat's top face: z = 0.1, flat. */
  double o[3] = {0.2 * cos(PI / 6), 0.2 * sin(PI / 6), 1.0}, down[3] = {0, 0, -1};
  assert_int_equal(skog_terrain_raycast(t, o, down, 5.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 0.9, TOL);
  assert_near(hit.z, 0.1, TOL);
  assert_near(hit.dzdx, 0, TOL);
  /* Horizontally at 5 cm height along the cleat's across direction (body
   * -y, world (sin 30, -cos 30)): hits its long face at 0.1 from the axis. */
  double across[3] = {sin(PI / 6), -cos(PI / 6), 0};
  double o2[3] = {-2.0 * across[0], -2.0 * across[1], 0.05};
  assert_int_equal(skog_terrain_raycast(t, o2, across, 5.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 2.0 - 0.1, TOL);
  /* Horizontally at 30 cm onto the stump's side from x = 1: 3 - 0.2 - 1. */
  double o3[3] = {1.0, 0.0, 0.3}, east[3] = {1, 0, 0};
  assert_int_equal(skog_terrain_raycast(t, o3, east, 5.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 1.8, TOL);
  /* Slanted onto the stump's cap and off-centre onto its side. */
  double o4[3] = {3.1, 0.1, 2.0};
  assert_int_equal(skog_terrain_raycast(t, o4, down, 5.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 1.5, TOL);
  assert_near(hit.z, 0.5, TOL);
  double o5[3] = {1.0, 0.12, 0.2};
  assert_int_equal(skog_terrain_raycast(t, o5, east, 5.0, &dist, &hit), SKOG_OK);
  assert_near(dist, 2.0 - sqrt(0.04 - 0.0144), TOL);
  /* Over the stump at 60 cm horizontally: misses everything. */
  double o6[3] = {1.0, 0.0, 0.6};
  assert_int_equal(skog_terrain_raycast(t, o6, east, 5.0, &dist, &hit), SKOG_NOHIT);
  /* Sampling sees both tops. */
  skog_terrain_point p;
  assert_int_equal(skog_terrain_sample(t, 3.05, -0.05, &p), SKOG_OK);
  assert_near(p.z, 0.5, TOL);
  assert_int_equal(skog_terrain_sample(t, -0.4 * cos(PI / 6), -0.4 * sin(PI / 6), &p),
                   SKOG_OK);
  assert_near(p.z, 0.1, TOL);
  skog_terrain_free(t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sphere_hits_match_the_closed_form),
      cmocka_unit_test(ellipsoid_hits_lie_on_its_surface),
      cmocka_unit_test(paraboloid_stone_vertical_and_slanted_rays),
      cmocka_unit_test(tilted_paraboloid_top_matches_a_ray_from_above),
      cmocka_unit_test(rotated_box_cleat_faces_and_distances),
      cmocka_unit_test(cylinder_stump_side_and_top),
      cmocka_unit_test(lying_cylinder_top_is_its_side),
      cmocka_unit_test(lying_capsule_log_vertical_rays),
      cmocka_unit_test(rays_that_miss),
      cmocka_unit_test(rays_from_inside_hit_at_zero),
      cmocka_unit_test(bounding_boxes_are_tight),
      cmocka_unit_test(closed_forms_agree_with_libccd),
      cmocka_unit_test(touches_cylinder_agrees_with_brute_force),
      cmocka_unit_test(touches_cylinder_flips_where_the_tyre_meets_a_sphere),
      cmocka_unit_test(touches_cylinder_budget_errs_on_the_side_of_overlap),
      cmocka_unit_test(invalid_obstacles_are_rejected),
      cmocka_unit_test(terrain_sees_a_sphere_stone),
      cmocka_unit_test(terrain_raycast_onto_a_cleat_and_a_stump),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
