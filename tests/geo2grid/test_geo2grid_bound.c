/* geo2grid's surfaces stay with the data (issue 11): a mesh is taken as
 * the surface it describes, a Clough-Tocher patch never leaves its
 * triangle's height range by more than the documented fraction of it,
 * and Delaunay's long triangles across a non-convex survey's gaps are
 * dropped. The two cases that broke the first release are rebuilt here
 * as synthetic inputs: a 150 mm half-round on a 60 m x 6 m strip as an
 * OBJ mesh, and a small clustered survey with a non-convex outline. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#include "g2g.h"
#include "g2g_interp.h"
#include "g2g_pipeline.h"
#include "g2g_read.h"
#include "stone_field.h"

static const double PI = 3.14159265358979323846;

/* Nodes that leave their triangle's bound: for a node in triangle T with
 * heights zmin..zmax (R = zmax - zmin), z must lie within
 * [zmin - a R, zmax + a R], a the overshoot allowed, to rounding. Nodes
 * outside the mesh take a boundary point's height and are checked
 * against the whole survey's range. Also returns the grid's range. */
static size_t over_bound(const g2g_result *r, double a, double *lo, double *hi) {
  double zmin = INFINITY, zmax = -INFINITY;
  for (size_t k = 0; k < r->mesh.npts; k++) {
    zmin = fmin(zmin, r->mesh.pts[k].z);
    zmax = fmax(zmax, r->mesh.pts[k].z);
  }
  size_t bad = 0;
  *lo = INFINITY;
  *hi = -INFINITY;
  for (size_t k = 0; k < r->grid.nx * r->grid.ny; k++) {
    double z = r->grid.z[k], tlo = zmin, thi = zmax;
    if (r->grid.owner[k] >= 0) {
      const uint32_t *t = r->topo.tri[r->grid.owner[k]];
      double f0 = r->mesh.pts[t[0]].z, f1 = r->mesh.pts[t[1]].z, f2 = r->mesh.pts[t[2]].z;
      tlo = fmin(f0, fmin(f1, f2));
      thi = fmax(f0, fmax(f1, f2));
    }
    double range = thi - tlo, tol = 1e-12 * (1 + fabs(tlo) + fabs(thi));
    if (!(z >= tlo - a * range - tol && z <= thi + a * range + tol)) bad++;
    *lo = fmin(*lo, z);
    *hi = fmax(*hi, z);
  }
  return bad;
}

static void options(g2g_options *o, int method, double cell) {
  memset(o, 0, sizeof *o);
  o->cell = cell;
  o->method = method;
  o->mu_default = 0.8;
}

/* --- the half-round on a strip ------------------------------------------ */

/* A 60 m x 6 m flat strip across which lies a half-round of radius
 * 0.15 m at x = 30 (its axis along y), as a modeller exports it: 23
 * profile points (the strip's two ends, the half-round's 21) at y = 0 and
 * y = 6, 46 vertices, two triangles between neighbouring profile points
 * (44); the four triangles on the flat run 29.85 m long. */
#define HR_RADIUS 0.15
static char *half_round_obj(void) {
  size_t cap = 8192, n = 0;
  char *s = malloc(cap);
  n += (size_t)snprintf(s + n, cap - n, "# half-round, 150 mm, on a 60 m x 6 m strip\n");
  for (int row = 0; row < 2; row++) {
    double y = row ? 6.0 : 0.0;
    n += (size_t)snprintf(s + n, cap - n, "v 0 %g 0\n", y);
    for (int k = 0; k <= 20; k++) {
      double th = PI * (1 - k / 20.0);
      double z = k == 0 || k == 20 ? 0 : HR_RADIUS * sin(th);
      n += (size_t)snprintf(s + n, cap - n, "v %.17g %g %.17g\n", 30 + HR_RADIUS * cos(th), y, z);
    }
    n += (size_t)snprintf(s + n, cap - n, "v 60 %g 0\n", y);
  }
  for (int k = 1; k < 23; k++) /* vertex k of row 0 is k, of row 1 is 23 + k (OBJ: from 1) */
    n += (size_t)snprintf(s + n, cap - n, "f %d %d %d\nf %d %d %d\n", k, k + 1, 23 + k, k + 1,
                          24 + k, 23 + k);
  return s;
}

static void read_half_round(g2g_mesh *m) {
  char *obj = half_round_obj();
  g2g_diag d = {.quiet = 1};
  g2g_mesh_init(m);
  int rc = g2g_read_obj("half_round.obj", obj, strlen(obj), 0, m, &d);
  if (rc) print_error("%s\n", d.error);
  assert_int_equal(rc, 0);
  free(obj);
  assert_int_equal(m->npts, 46);
  assert_int_equal(m->ntri, 44);
}

/* The height of the mesh itself at (x, y): its facets are planes. */
static double half_round_mesh(const g2g_mesh *m, double x) {
  for (int k = 0; k + 1 < 23; k++) { /* row 0 holds the profile */
    const g2g_point *a = &m->pts[k], *b = &m->pts[k + 1];
    if (x >= a->x && x <= b->x) return a->z + (b->z - a->z) * (x - a->x) / (b->x - a->x);
  }
  return NAN;
}

/* By default a mesh's own facets are interpolated linearly: the grid is
 * the mesh at every node (to rounding), within its heights, with the
 * facet's slope. */
static void test_half_round_mesh_is_the_surface(void **state) {
  (void)state;
  g2g_mesh m;
  read_half_round(&m);
  g2g_options o;
  options(&o, G2G_AUTO, 0.01);
  g2g_result r;
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_run(&m, &o, &r, &d), 0);
  assert_int_equal(r.method, G2G_LINEAR);
  assert_int_equal(r.grid.outside, 0);
  double worst = 0, lo, hi;
  for (size_t j = 0; j < r.grid.ny; j++)
    for (size_t i = 0; i < r.grid.nx; i++) {
      double x = r.x0 + (double)i * r.grid.dx;
      double e = fabs(r.grid.z[j * r.grid.nx + i] - half_round_mesh(&r.mesh, x - r.x0));
      worst = fmax(worst, e);
    }
  assert_int_equal(over_bound(&r, 0, &lo, &hi), 0);
  print_message("half-round mesh, linear: largest difference from the mesh %.3g m, heights %.17g to %.17g m\n", worst, lo, hi);
  assert_true(worst <= 1e-12);
  assert_true(lo >= -1e-12 && hi <= HR_RADIUS + 1e-12);
  g2g_result_free(&r);
}

/* --interp cubic on the same mesh: the patches of the long flat
 * triangles, whose vertices take their gradients from the steep flank,
 * dip below the strip without the bound (the first release, whose
 * gradient fit let the nearest flank points decide, reached -55 m on
 * this mesh, tests/geo2grid/half_round.obj; capped weights alone keep it
 * to -0.16 m), and stay within it with the bound (a flat triangle stays
 * flat). */
static void test_half_round_cubic_bounded(void **state) {
  (void)state;
  double lo[2], hi[2];
  size_t bad[2];
  for (int bounded = 0; bounded < 2; bounded++) {
    g2g_mesh m;
    read_half_round(&m);
    g2g_options o;
    options(&o, G2G_CLOUGH_TOCHER, 0.01);
    o.overshoot = bounded ? 0 : INFINITY; /* the default, or none */
    g2g_result r;
    g2g_diag d = {.quiet = 1};
    assert_int_equal(g2g_run(&m, &o, &r, &d), 0);
    bad[bounded] = over_bound(&r, G2G_OVERSHOOT, &lo[bounded], &hi[bounded]);
    if (bounded) print_message("half-round, cubic, bounded: %zu vertices limited, %zu triangles\n",
                               r.limits.vertices, r.limits.limited);
    g2g_result_free(&r);
  }
  print_message("half-round, cubic: heights %.3f to %.3f m unbounded, %.4f to %.4f m bounded\n",
                lo[0], hi[0], lo[1], hi[1]);
  assert_true(bad[0] > 0); /* without the bound the surface does leave it */
  assert_int_equal(bad[1], 0);
  assert_true(lo[1] >= -G2G_OVERSHOOT * HR_RADIUS - 1e-12);
  assert_true(hi[1] <= (1 + G2G_OVERSHOOT) * HR_RADIUS + 1e-12);
}

/* --- a clustered survey with a non-convex outline ----------------------- */

/* About a hundred points in clusters on a U-shaped site (two 12 m arms
 * 4 m wide, 10 m apart, joined at the bottom), as a total station crew
 * shoots an excavation: each cluster a few points within centimetres of
 * each other (a wall's top and foot) with heights from -1.4 to +3.7 m. */
static void clustered_survey(unsigned long long seed, g2g_mesh *m) {
  g2g_mesh_init(m);
  unsigned long long s = seed;
  while (m->npts < 98) {
    double x = 18 * sf_rand(&s), y = 16 * sf_rand(&s);
    if (x > 4 && x < 14 && y > 4) continue; /* the gap between the arms */
    double base = -1.4 + 5.1 * sf_rand(&s);
    int n = 1 + (int)(4 * sf_rand(&s));
    for (int k = 0; k < n && m->npts < 98; k++) {
      double z = k % 2 ? base : -1.4 + 5.1 * sf_rand(&s);
      g2g_mesh_add_point(m, x + 0.04 * sf_rand(&s), y + 0.04 * sf_rand(&s), z, -1);
    }
  }
}

/* The default: no node leaves its triangle's bound, the triangles across
 * the U's gap are dropped (its middle is outside the survey), the grid
 * stays near the data's range. Without the bound and the edge limit the
 * same survey swings far beyond its data. */
static void test_clustered_nonconvex_survey(void **state) {
  (void)state;
  double lo[2], hi[2];
  for (int fixed = 0; fixed < 2; fixed++) {
    g2g_mesh m;
    clustered_survey(20261217, &m);
    g2g_options o;
    options(&o, G2G_AUTO, 0.05);
    if (!fixed) {
      o.overshoot = INFINITY;
      o.max_edge = -1;
    }
    g2g_result r;
    g2g_diag d = {.quiet = 1};
    assert_int_equal(g2g_run(&m, &o, &r, &d), 0);
    assert_int_equal(r.method, G2G_CLOUGH_TOCHER);
    size_t bad = over_bound(&r, G2G_OVERSHOOT, &lo[fixed], &hi[fixed]);
    if (fixed) {
      assert_int_equal(bad, 0);
      assert_true(r.long_dropped > 0);
      /* the middle of the gap, (9, 12) */
      size_t i = (size_t)lround((9 - r.x0) / r.grid.dx), j = (size_t)lround((12 - r.y0) / r.grid.dy);
      assert_true(r.grid.owner[j * r.grid.nx + i] < 0);
      print_message("clustered survey: spacing %.3f m, edge limit %.3f m, %zu triangles dropped, "
                    "%zu of %zu nodes outside; %zu vertices limited\n",
                    r.spacing, r.max_edge, r.long_dropped, r.grid.outside,
                    r.grid.nx * r.grid.ny, r.limits.vertices);
    }
    g2g_result_free(&r);
  }
  print_message("clustered survey (data -1.4 to 3.7 m): grid %.2f to %.2f m unbounded, "
                "%.2f to %.2f m now\n", lo[0], hi[0], lo[1], hi[1]);
  double a = G2G_OVERSHOOT * 5.1;
  assert_true(lo[1] >= -1.4 - a && hi[1] <= 3.7 + a);
}

/* --- random surveys ------------------------------------------------------ */

/* 1000 random surveys of 8 to 60 points on a unit square, rough heights,
 * some points doubled a millimetre away with another height: the bound
 * holds at every node of every one. */
static void test_random_surveys_keep_the_bound(void **state) {
  (void)state;
  size_t nodes = 0, limited = 0, linear = 0;
  for (unsigned seed = 1; seed <= 1000; seed++) {
    unsigned long long s = 0x9e3779b97f4a7c15ull * seed;
    g2g_mesh m;
    g2g_mesh_init(&m);
    int n = 8 + (int)(53 * sf_rand(&s));
    for (int k = 0; k < n; k++) {
      double x = sf_rand(&s), y = sf_rand(&s), z = sf_rand(&s) < 0.3 ? 10 * sf_rand(&s) : sf_rand(&s);
      g2g_mesh_add_point(&m, x, y, z, -1);
      if (sf_rand(&s) < 0.1)
        g2g_mesh_add_point(&m, x + 1e-3 * sf_rand(&s), y + 1e-3 * sf_rand(&s), 5 * sf_rand(&s), -1);
    }
    g2g_options o;
    options(&o, G2G_CLOUGH_TOCHER, 0.04);
    o.max_edge = -1; /* the bound alone: every Delaunay triangle kept */
    g2g_result r;
    g2g_diag d = {.quiet = 1};
    int rc = g2g_run(&m, &o, &r, &d);
    if (rc) print_error("seed %u: %s\n", seed, d.error);
    assert_int_equal(rc, 0);
    double lo, hi;
    size_t bad = over_bound(&r, G2G_OVERSHOOT, &lo, &hi);
    if (bad) print_error("seed %u: %zu nodes out of bound\n", seed, bad);
    assert_int_equal(bad, 0);
    nodes += r.grid.nx * r.grid.ny;
    limited += r.limits.limited;
    linear += r.limits.linear;
    g2g_result_free(&r);
  }
  print_message("1000 random surveys: %zu nodes in bound; %zu triangles limited, %zu linear\n",
                nodes, limited, linear);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_half_round_mesh_is_the_surface),
      cmocka_unit_test(test_half_round_cubic_bounded),
      cmocka_unit_test(test_clustered_nonconvex_survey),
      cmocka_unit_test(test_random_surveys_keep_the_bound),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
