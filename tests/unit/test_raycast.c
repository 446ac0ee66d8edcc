/* skog_terrain_raycast on planes and on gridded stones, in both
 * interpolation modes: closed forms on planes; on grids, every hit lies on
 * the interpolated surface that skog_terrain_sample returns, nothing is
 * crossed before it, misses and grazes are decided right, rays from below
 * hit at 0, and the walk handles vertical rays and rays outside the grid.
 * Also the Bernstein form of a cell patch that the search bounds with. */
#include <stdlib.h>
#include <string.h>

#include "patch_bernstein.h"
#include "test_util.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT1_2
#define M_SQRT1_2 0.70710678118654752440
#endif

/* |ray z - sample z| at a reported hit: the search refines to ~1e-12 m, so
 * 1e-9 m leaves room for the steepest flank here (slope ~5) and rounding. */
#define HIT_TOL 1e-9
/* Before the hit the ray must be above the surface; a march point just
 * before the hit may sit within the hit tolerance of it. */
#define ABOVE_TOL 1e-9

/* splitmix64: a seeded, portable sequence. */
static uint64_t rng_state;
static double urand(void) {
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return (double)(z >> 11) * 0x1.0p-53;
}
static double uniform(double a, double b) { return a + (b - a) * urand(); }

/* The test field: a gentle slope with a Gaussian stone (steep flanks, 0.25
 * m high, sigma 6 cm: slope up to 2.5) and a paraboloid stone (0.3 m high,
 * radius 15 cm: slope 4 at its rim, where it kinks onto the ground). */
#define GAUSS_X (-0.4)
#define GAUSS_Y 0.0
#define PARA_X 0.35
#define PARA_Y 0.1
static double field(double x, double y) {
  double z = 0.02 * x - 0.01 * y;
  double rg2 = (x - GAUSS_X) * (x - GAUSS_X) + (y - GAUSS_Y) * (y - GAUSS_Y);
  z += 0.25 * exp(-rg2 / (2 * 0.06 * 0.06));
  double rp2 = (x - PARA_X) * (x - PARA_X) + (y - PARA_Y) * (y - PARA_Y);
  if (rp2 < 0.15 * 0.15) z += 0.3 * (1 - rp2 / (0.15 * 0.15));
  return z;
}

/* Grid over [-1, 1] x [-0.6, 0.6] at 2 cm, slopes left to the library. */
#define GX0 (-1.0)
#define GY0 (-0.6)
#define GH 0.02
#define GNX 101
#define GNY 61
static skog_terrain *stony_grid(int interpolation) {
  static double z[GNX * GNY];
  for (int j = 0; j < GNY; j++)
    for (int i = 0; i < GNX; i++) z[j * GNX + i] = field(GX0 + i * GH, GY0 + j * GH);
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = GNX, d.ny = GNY, d.x0 = GX0, d.y0 = GY0, d.dx = GH, d.dy = GH, d.z = z;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  assert_int_equal(skog_terrain_set_interpolation(t, interpolation), SKOG_OK);
  return t;
}

static void unit(double v[3]) {
  double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  v[0] /= n, v[1] /= n, v[2] /= n;
}

/* Ray z minus surface z at distance s along the unit direction d. */
static double gap(const skog_terrain *t, const double o[3], const double d[3], double s) {
  skog_terrain_point p;
  int rc = skog_terrain_sample(t, o[0] + s * d[0], o[1] + s * d[1], &p);
  assert_true(rc == SKOG_OK || rc == SKOG_EOUTSIDE);
  return o[2] + s * d[2] - p.z;
}

static double worst_residual; /* largest |ray z - sample z| at a hit so far */

/* Raycasts and checks the answer against the sampled surface: a hit lies
 * on it, the ray is above it everywhere before (on a fine march), and a
 * miss stays above it all along. Returns the raycast's code. */
static int check_ray(const skog_terrain *t, const double o[3], const double dir[3],
                     double max_dist, double *dist_out) {
  double d[3] = {dir[0], dir[1], dir[2]}, dist = -1;
  unit(d);
  skog_terrain_point hit;
  int rc = skog_terrain_raycast(t, o, dir, max_dist, &dist, &hit);
  assert_true(rc == SKOG_OK || rc == SKOG_NOHIT);
  double end = max_dist;
  if (rc == SKOG_OK) {
    assert_true(dist >= 0 && dist <= max_dist);
    double x = o[0] + dist * d[0], y = o[1] + dist * d[1];
    skog_terrain_point p;
    skog_terrain_sample(t, x, y, &p);
    if (dist == 0) /* a ray from on or below the surface */
      assert_true(o[2] - p.z <= HIT_TOL);
    else
      assert_near(o[2] + dist * d[2], p.z, HIT_TOL);
    /* The hit point is the sample there (the same point up to the rounding
     * of the direction's normalisation). */
    assert_near(hit.z, p.z, 1e-12);
    assert_near(hit.mu, p.mu, 1e-12);
    if (dist > 0) worst_residual = fmax(worst_residual, fabs(o[2] + dist * d[2] - p.z));
    end = dist;
  } else {
    assert_near(dist, max_dist, 0);
  }
  const int steps = 1500;
  for (int k = 0; end > 0 && k < steps; k++) {
    double s = end * k / steps;
    double f = gap(t, o, d, s);
    if (f < -ABOVE_TOL) {
      print_error("ray (%g %g %g) dir (%g %g %g): below the surface by %g at %g, before %s %g\n",
                  o[0], o[1], o[2], d[0], d[1], d[2], -f, s, rc == SKOG_OK ? "hit" : "end", end);
      fail();
    }
  }
  if (dist_out) *dist_out = dist;
  return rc;
}

static void plane_matches_closed_form(void **state) {
  (void)state;
  const double slopes[][2] = {{0, 0}, {0.3, -0.2}, {-1.5, 0.7}, {4.0, 3.0}};
  rng_state = 1;
  for (size_t s = 0; s < sizeof slopes / sizeof slopes[0]; s++) {
    double a = slopes[s][0], b = slopes[s][1], z0 = 0.4;
    skog_terrain *t = NULL;
    skog_error err;
    assert_skog_ok(skog_terrain_create_plane(z0, a, b, 0.6, &t, &err), &err);
    for (int k = 0; k < 300; k++) {
      double o[3] = {uniform(-3, 3), uniform(-3, 3), 0}, d[3];
      o[2] = z0 + a * o[0] + b * o[1] + uniform(0.01, 2); /* above */
      d[0] = uniform(-1, 1), d[1] = uniform(-1, 1), d[2] = uniform(-1, 0.5);
      double len = 3.7 * sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]); /* not unit */
      double u[3] = {d[0], d[1], d[2]};
      unit(u);
      double f0 = o[2] - (z0 + a * o[0] + b * o[1]);
      double rate = u[2] - a * u[0] - b * u[1];
      double dist;
      skog_terrain_point hit;
      int rc = skog_terrain_raycast(t, o, d, len, &dist, &hit);
      if (rate < 0 && f0 / -rate <= len) {
        assert_int_equal(rc, SKOG_OK);
        assert_near(dist, f0 / -rate, 1e-9); /* closed form, m */
        assert_near(hit.dzdx, a, 0);
        assert_near(hit.dzdy, b, 0);
        assert_near(hit.mu, 0.6, 0);
      } else {
        assert_int_equal(rc, SKOG_NOHIT);
      }
    }
    /* From below: distance 0, the sample under the origin. */
    double o[3] = {1, 2, z0 + a + 2 * b - 0.1}, d[3] = {0, 0, -1}, dist;
    skog_terrain_point hit;
    assert_int_equal(skog_terrain_raycast(t, o, d, 1, &dist, &hit), SKOG_OK);
    assert_near(dist, 0, 0);
    assert_near(hit.z, z0 + a + 2 * b, 1e-15);
    skog_terrain_free(t);
  }
}

/* Rays from above aimed at random surface points, at every elevation from
 * near horizontal to vertical: they hit on the surface at or before the
 * target, with nothing crossed before. */
static void stones_rays_from_above(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    rng_state = 7;
    int hits = 0;
    for (int k = 0; k < 600; k++) {
      /* Half of the targets on the stones' flanks, where rays are hardest. */
      double cx = k % 2 ? GAUSS_X : PARA_X, cy = k % 2 ? GAUSS_Y : PARA_Y;
      double r = uniform(0.0, 0.2), phi = uniform(0, 2 * M_PI);
      double tx = k % 4 < 2 ? cx + r * cos(phi) : uniform(-0.95, 0.95);
      double ty = k % 4 < 2 ? cy + r * sin(phi) : uniform(-0.55, 0.55);
      skog_terrain_point p;
      skog_terrain_sample(t, tx, ty, &p);
      double elev = k % 5 == 0 ? uniform(-0.02, -0.001) : uniform(-M_PI / 2, -0.01);
      double az = uniform(0, 2 * M_PI);
      double d[3] = {cos(elev) * cos(az), cos(elev) * sin(az), sin(elev)};
      double back = uniform(0.05, 0.8);
      double o[3] = {tx - back * d[0], ty - back * d[1], p.z - back * d[2] - 1e-6};
      double dist;
      int rc = check_ray(t, o, d, back + 0.1, &dist);
      /* The ray is 1 um below the surface at the target: a hit by then. */
      assert_int_equal(rc, SKOG_OK);
      assert_true(dist <= back + 1e-6);
      hits++;
    }
    assert_int_equal(hits, 600);
    printf("rays from above (%s): worst |ray z - sample z| at a hit %.2g m\n",
           mode ? "bilinear" : "bicubic", worst_residual);
    skog_terrain_free(t);
  }
}

static void stones_rays_from_below_vertical_and_missing(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    rng_state = 11;
    for (int k = 0; k < 200; k++) {
      double x = uniform(-0.95, 0.95), y = uniform(-0.55, 0.55);
      skog_terrain_point p;
      skog_terrain_sample(t, x, y, &p);
      /* From below, in any direction: distance 0, the sample there. */
      double below[3] = {x, y, p.z - uniform(1e-6, 0.5)};
      double d[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}, dist = -1;
      skog_terrain_point hit;
      assert_int_equal(skog_terrain_raycast(t, below, d, 1.0, &dist, &hit), SKOG_OK);
      assert_near(dist, 0, 0);
      assert_near(hit.z, p.z, 0);
      /* Vertical down from above: the height difference, exactly a sample. */
      double h = uniform(0.001, 1.0), above[3] = {x, y, p.z + h}, down[3] = {0, 0, -2};
      assert_int_equal(skog_terrain_raycast(t, above, down, 2.0, &dist, &hit), SKOG_OK);
      assert_near(dist, h, 1e-12);
      /* ... and too short to reach it, or straight up: no hit. */
      assert_int_equal(skog_terrain_raycast(t, above, down, 0.999 * h, &dist, &hit), SKOG_NOHIT);
      double up[3] = {0, 0, 1};
      assert_int_equal(skog_terrain_raycast(t, above, up, 5.0, &dist, &hit), SKOG_NOHIT);
      /* Rising away above everything: no hit (the stones top out at 0.32 m). */
      double high[3] = {x, y, 0.4}, rising[3] = {uniform(-1, 1), uniform(-1, 1), 0.05};
      assert_int_equal(check_ray(t, high, rising, 3.0, NULL), SKOG_NOHIT);
    }
    skog_terrain_free(t);
  }
}

/* Near-horizontal rays from outside the grid at low heights, across the
 * stones and out the other side: a hit on a flank or on the edge-held
 * ground outside, or a miss, each checked against the samples. */
static void stones_near_horizontal_rays_across_the_grid(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    rng_state = 23;
    int hits = 0, misses = 0;
    for (int k = 0; k < 400; k++) {
      double o[3] = {-1.3, uniform(-0.3, 0.3), uniform(0.0, 0.35)};
      double d[3] = {1, uniform(-0.2, 0.2), uniform(-0.03, 0.01)};
      int rc = check_ray(t, o, d, 3.0, NULL);
      if (rc == SKOG_OK)
        hits++;
      else
        misses++;
    }
    printf("near-horizontal rays (%s): %d hits, %d misses\n", mode ? "bilinear" : "bicubic",
           hits, misses);
    assert_true(hits > 50 && misses > 50); /* both outcomes exercised */
    skog_terrain_free(t);
  }
}

/* Outside the footprint the ground is edge-held: a ray that comes down
 * beyond the edge meets the held height there. */
static void rays_outside_meet_the_edge_held_ground(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    /* Past the +x edge, then past a corner, then along the -y edge. */
    const double o[][3] = {{1.5, 0.1, 0.5}, {1.4, 0.9, 0.3}, {-0.8, -1.0, 0.5}, {-1.2, 0.3, 0.2}};
    const double d[][3] = {{0.3, 0.1, -1}, {1, 1, -0.5}, {1, 0, -0.2}, {1, 0.2, -0.05}};
    for (int k = 0; k < 4; k++) {
      double dist;
      assert_int_equal(check_ray(t, o[k], d[k], 5.0, &dist), SKOG_OK);
    }
    /* From a kilometre away, coming in low over the edge-held ground. */
    const double far[3] = {-1000, 0.1, 5}, inward[3] = {1000, 0, -5};
    double dist_far;
    assert_int_equal(check_ray(t, far, inward, 2000, &dist_far), SKOG_OK);
    assert_true(dist_far > 999);
    /* Nearly level over the held ground beyond +x (z 0.02 there): the walk
     * ends at the footprint, so a 1e7 m ray costs no more than a short one. */
    const double o_level[3] = {0, 0, 1}, level[3] = {1, 0, -1e-6};
    assert_int_equal(skog_terrain_raycast(t, o_level, level, 1e5, &dist_far, NULL), SKOG_NOHIT);
    assert_int_equal(skog_terrain_raycast(t, o_level, level, 1e7, &dist_far, NULL), SKOG_OK);
    skog_terrain_point held;
    skog_terrain_sample(t, 5.0, 0.0, &held);
    assert_near(dist_far, (1 - held.z) / 1e-6, 1e-3); /* 9.8e5 m, to 1e-9 relative */
    /* From as far away as doubles go: the walk's indices stay in range. */
    const double remote[3] = {1e300, -1e300, 1}, back_in[3] = {-1, 1, -1e-6};
    assert_int_equal(skog_terrain_raycast(t, remote, back_in, 1e3, &dist_far, NULL), SKOG_NOHIT);
    const double remote_low[3] = {1e300, -1e300, -1}; /* below the held ground */
    assert_int_equal(skog_terrain_raycast(t, remote_low, back_in, 1e3, &dist_far, NULL), SKOG_OK);
    assert_near(dist_far, 0, 0);
    /* Straight down at a point outside: the edge-held height. */
    skog_terrain_point edge;
    assert_int_equal(skog_terrain_sample(t, 1.0, 0.1, &edge), SKOG_OK);
    double at[3] = {3.0, 0.1, 1.0}, down[3] = {0, 0, -1}, dist;
    assert_int_equal(skog_terrain_raycast(t, at, down, 2.0, &dist, NULL), SKOG_OK);
    assert_near(dist, 1.0 - edge.z, 1e-12);
    skog_terrain_free(t);
  }
}

/* The largest surface-minus-ray value along a ray (its closest approach
 * from above when negative): a fine scan, then golden-section refinement. */
static double closest_gap(const skog_terrain *t, const double o[3], const double d[3],
                          double len, double *where) {
  const int n = 4000;
  double best = INFINITY, at = 0;
  for (int k = 0; k <= n; k++) {
    double s = len * k / n, f = gap(t, o, d, s);
    if (f < best) best = f, at = s;
  }
  double a = fmax(0, at - len / n), b = fmin(len, at + len / n);
  const double g = 0.5 * (sqrt(5.0) - 1);
  for (int it = 0; it < 80; it++) {
    double c = b - g * (b - a), e = a + g * (b - a);
    if (gap(t, o, d, c) < gap(t, o, d, e))
      b = e;
    else
      a = c;
  }
  *where = 0.5 * (a + b);
  return gap(t, o, d, *where);
}

/* Rays that pass just above or just below a stone's top, level or slanted:
 * the answer follows the sampled surface at the closest approach. */
static void grazing_rays_are_decided_by_the_closest_approach(void **state) {
  (void)state;
  const double deltas[] = {1e-4, 1e-6, 1e-8}; /* m above (+) or below (-) the top */
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    rng_state = 31;
    int checked = 0;
    for (int k = 0; k < 40; k++) {
      double cx = k % 2 ? GAUSS_X : PARA_X, cy = k % 2 ? GAUSS_Y : PARA_Y;
      double az = uniform(0, 2 * M_PI), tilt = k % 3 == 0 ? 0 : uniform(-0.3, 0.3);
      double d[3] = {cos(az), sin(az), tilt};
      unit(d);
      /* Through the stone's crest, offset sideways a little. */
      double off = uniform(-0.03, 0.03), px = cx - off * sin(az), py = cy + off * cos(az);
      double o[3] = {px - 0.4 * d[0], py - 0.4 * d[1], 0.5 - 0.4 * d[2]};
      double where, g = closest_gap(t, o, d, 0.8, &where);
      /* Put the ray at its closest approach delta above or below the top.
       * Only the stone's crest may be the closest approach, and it must be
       * a clean maximum inside the segment. */
      if (!(where > 0.1 && where < 0.7)) continue;
      for (size_t s = 0; s < sizeof deltas / sizeof deltas[0]; s++)
        for (int side = -1; side <= 1; side += 2) {
          double delta = side * deltas[s];
          double shifted[3] = {o[0], o[1], o[2] - g + delta};
          double dist;
          skog_terrain_point hit;
          int rc = skog_terrain_raycast(t, shifted, d, 0.8, &dist, &hit);
          double w2, g2 = closest_gap(t, shifted, d, 0.8, &w2);
          assert_near(g2, delta, 1e-12); /* the shift is what we meant */
          if (delta > 0) {
            assert_int_equal(rc, SKOG_NOHIT);
          } else {
            assert_int_equal(rc, SKOG_OK);
            assert_near(gap(t, shifted, d, dist), 0, HIT_TOL);
            assert_true(dist <= w2 + 1e-9); /* reached by the crest */
          }
          checked++;
        }
    }
    printf("grazing rays (%s): %d checked\n", mode ? "bilinear" : "bicubic", checked);
    assert_true(checked >= 60);
    skog_terrain_free(t);
  }
}

/* A level ray through both stones below their tops hits the nearer one,
 * from either side. */
static void first_crossing_is_the_nearer_stone(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain *t = stony_grid(mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    /* The line through both stone centres, at 0.15 m: inside both. */
    double d[3] = {PARA_X - GAUSS_X, PARA_Y - GAUSS_Y, 0};
    unit(d);
    double o[3] = {GAUSS_X - 0.5 * d[0], GAUSS_Y - 0.5 * d[1], 0.15}, dist;
    assert_int_equal(check_ray(t, o, d, 2.0, &dist), SKOG_OK);
    assert_true(dist < 0.5); /* the Gaussian stone, before its centre */
    assert_true(dist > 0.4);
    double back[3] = {-d[0], -d[1], 0};
    double o2[3] = {PARA_X + 0.5 * d[0], PARA_Y + 0.5 * d[1], 0.15};
    assert_int_equal(check_ray(t, o2, back, 2.0, &dist), SKOG_OK);
    assert_true(dist < 0.5 && dist > 0.35); /* the paraboloid's rim at 0.35 */
    skog_terrain_free(t);
  }
}

/* Bicubic Hermite data given exactly for a bicubic polynomial: the patch is
 * that polynomial, so a level ray hits it where the closed form crosses. */
static double cubic_surface(double x, double y) { return 0.1 + 0.05 * x * x * x - 0.08 * y * y; }

static void exact_bicubic_hit_matches_the_polynomial(void **state) {
  (void)state;
  const size_t nx = 9, ny = 7;
  double z[63], gx[63], gy[63], gxy[63];
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double x = -1 + 0.25 * (double)i, y = -0.75 + 0.25 * (double)j;
      size_t k = j * nx + i;
      z[k] = cubic_surface(x, y), gx[k] = 0.15 * x * x, gy[k] = -0.16 * y, gxy[k] = 0;
    }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.x0 = -1, d.y0 = -0.75, d.dx = 0.25, d.dy = 0.25;
  d.z = z, d.dzdx = gx, d.dzdy = gy, d.d2zdxdy = gxy;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  /* Along y = 0.2 at height h the crossing is 0.05 x^3 = h - 0.1 + 0.0032. */
  for (int k = 0; k < 20; k++) {
    /* Offset so that no case crosses at x = 0, where the slope vanishes. */
    double h = 0.1 - 0.0032 - 0.045 + 0.0045 * k + 0.002;
    double xs = cbrt((h - 0.1 + 0.0032) / 0.05);
    double o[3] = {-1, 0.2, h}, dir[3] = {1, 0, 0}, dist;
    assert_int_equal(skog_terrain_raycast(t, o, dir, 2.0, &dist, NULL), SKOG_OK);
    assert_near(-1 + dist, xs, 1e-9); /* closed form, m; the slope is >= 0.017 here */
  }
  skog_terrain_free(t);
}

/* The Bernstein form that bounds the search is the patch interp.c samples:
 * along any segment of a cell it evaluates to the sample, and the control
 * net bounds every sample of the cell. */
static void bernstein_patch_reproduces_the_samples(void **state) {
  (void)state;
  for (int mode = 0; mode < 2; mode++) {
    int interp = mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC;
    skog_terrain *t = stony_grid(interp);
    const sk_grid *g = &t->grid;
    rng_state = 5;
    for (int k = 0; k < 300; k++) {
      size_t i = (size_t)(urand() * (GNX - 1)), j = (size_t)(urand() * (GNY - 1));
      if (k % 3 == 0) i = 65 + (size_t)(urand() * 5), j = 33 + (size_t)(urand() * 5); /* a stone */
      double c[4][4], lo = INFINITY, hi = -INFINITY;
      sk_patch_control_net(g, i, j, interp, c);
      for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) lo = fmin(lo, c[a][b]), hi = fmax(hi, c[a][b]);
      double ua = urand(), va = urand(), ub = urand(), vb = urand();
      if (k % 4 == 0) ub = ua; /* standing still along x */
      double P[SK_SEG_DEGREE + 1];
      sk_patch_along_segment(c, ua, va, ub, vb, P);
      for (int s = 0; s <= 10; s++) {
        double q = s / 10.0, u = ua + q * (ub - ua), v = va + q * (vb - va);
        double x = g->x0 + ((double)i + u) * g->dx, y = g->y0 + ((double)j + v) * g->dy;
        skog_terrain_point p;
        if (interp == SKOG_INTERP_BILINEAR)
          sk_grid_sample_bilinear(g, x, y, &p);
        else
          sk_grid_sample_bicubic(g, x, y, &p);
        assert_near(sk_bernstein_eval(P, q, NULL), p.z, 1e-13); /* same polynomial, rounding */
        assert_true(p.z >= lo - 1e-13 && p.z <= hi + 1e-13); /* convex hull */
      }
      /* Subdivision halves evaluate to the whole. */
      double left[SK_SEG_DEGREE + 1], right[SK_SEG_DEGREE + 1];
      sk_bernstein_split(P, left, right);
      assert_near(sk_bernstein_eval(left, 0.6, NULL), sk_bernstein_eval(P, 0.3, NULL), 1e-14);
      assert_near(sk_bernstein_eval(right, 0.4, NULL), sk_bernstein_eval(P, 0.7, NULL), 1e-14);
    }
    skog_terrain_free(t);
  }
}

static void bad_arguments_are_refused(void **state) {
  (void)state;
  skog_terrain *t = stony_grid(SKOG_INTERP_BICUBIC);
  double o[3] = {0, 0, 1}, d[3] = {0, 0, -1}, dist = 7;
  skog_terrain_point hit;
  assert_int_equal(skog_terrain_raycast(NULL, o, d, 1, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, NULL, d, 1, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, NULL, 1, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, d, 1, NULL, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, d, -1e-9, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, d, NAN, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, d, INFINITY, &dist, &hit), SKOG_EINVAL);
  double zero[3] = {0, 0, 0}, nan_dir[3] = {0, NAN, -1}, inf_o[3] = {INFINITY, 0, 1};
  assert_int_equal(skog_terrain_raycast(t, o, zero, 1, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, o, nan_dir, 1, &dist, &hit), SKOG_EINVAL);
  assert_int_equal(skog_terrain_raycast(t, inf_o, d, 1, &dist, &hit), SKOG_EINVAL);
  assert_near(dist, 0, 0); /* never left undefined, never NaN */
  assert_near(hit.z, 0, 0);
  /* A tiny or huge direction is normalised without overflow. */
  double tiny[3] = {0, 0, -1e-310}, huge[3] = {1e300, 0, -1e300};
  assert_int_equal(skog_terrain_raycast(t, o, tiny, 2, &dist, NULL), SKOG_OK);
  assert_int_equal(skog_terrain_raycast(t, o, huge, 3, &dist, NULL), SKOG_OK);
  /* max_dist 0: a hit only from on or below the surface. */
  assert_int_equal(skog_terrain_raycast(t, o, d, 0, &dist, NULL), SKOG_NOHIT);
  skog_terrain_free(t);
}

/* Convex obstacles on a plane (their own tests are elsewhere): the raycast
 * takes the nearer of obstacle and ground and reports the obstacle's
 * normal as slopes. Skipped while obstacles are not built in. */
static void raycast_takes_the_nearer_of_obstacle_and_ground(void **state) {
  (void)state;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.5, &t, &err), &err);
  skog_obstacle sphere = SKOG_OBSTACLE_INIT;
  sphere.kind = SKOG_OBSTACLE_ELLIPSOID;
  sphere.centre[0] = 1, sphere.centre[1] = 0, sphere.centre[2] = 0.1;
  sphere.size[0] = sphere.size[1] = sphere.size[2] = 0.2;
  sphere.mu = 0.9;
  int rc = skog_terrain_add_obstacle(t, &sphere, &err);
  if (rc == SKOG_EUNSUPPORTED) {
    skog_terrain_free(t);
    skip();
  }
  assert_skog_ok(rc, &err);
  double dist;
  skog_terrain_point hit;
  /* Straight down onto the top: z 0.3, level, the sphere's mu. */
  double top[3] = {1, 0, 1}, down[3] = {0, 0, -1};
  assert_int_equal(skog_terrain_raycast(t, top, down, 2, &dist, &hit), SKOG_OK);
  assert_near(dist, 0.7, 1e-9);
  assert_near(hit.z, 0.3, 1e-9);
  assert_near(hit.dzdx, 0, 1e-9);
  assert_near(hit.mu, 0.9, 0);
  /* Down beside it: the ground. */
  double beside[3] = {1.5, 0, 1};
  assert_int_equal(skog_terrain_raycast(t, beside, down, 2, &dist, &hit), SKOG_OK);
  assert_near(dist, 1.0, 1e-12);
  assert_near(hit.mu, 0.5, 0);
  /* Level at the centre's height: the sphere's side, its slope capped. */
  double side[3] = {0, 0, 0.1}, ahead[3] = {1, 0, 0};
  assert_int_equal(skog_terrain_raycast(t, side, ahead, 2, &dist, &hit), SKOG_OK);
  assert_near(dist, 0.8, 1e-9);
  assert_true(isfinite(hit.dzdx) && hit.dzdx >= 999);
  /* On 45 degrees of the sphere: slope 1 facing the ray. */
  double o45[3] = {0, 0, 0.1 + 0.2 * M_SQRT1_2};
  assert_int_equal(skog_terrain_raycast(t, o45, ahead, 2, &dist, &hit), SKOG_OK);
  assert_near(dist, 1 - 0.2 * M_SQRT1_2, 1e-9);
  assert_near(hit.dzdx, 1, 1e-6);
  skog_terrain_free(t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(plane_matches_closed_form),
      cmocka_unit_test(stones_rays_from_above),
      cmocka_unit_test(stones_rays_from_below_vertical_and_missing),
      cmocka_unit_test(stones_near_horizontal_rays_across_the_grid),
      cmocka_unit_test(rays_outside_meet_the_edge_held_ground),
      cmocka_unit_test(grazing_rays_are_decided_by_the_closest_approach),
      cmocka_unit_test(first_crossing_is_the_nearer_stone),
      cmocka_unit_test(exact_bicubic_hit_matches_the_polynomial),
      cmocka_unit_test(bernstein_patch_reproduces_the_samples),
      cmocka_unit_test(bad_arguments_are_refused),
      cmocka_unit_test(raycast_takes_the_nearer_of_obstacle_and_ground),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
