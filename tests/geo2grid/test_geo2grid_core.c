/* geo2grid's core: the triangle patches, the pipeline on an analytic stone
 * field, filling outside the hull, smoothing, and the reduction of raw
 * Geodimeter observations. */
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

/* --- patches ------------------------------------------------------------- */

static void random_triangle(unsigned long long *s, double v[3][2]) {
  for (;;) {
    for (int c = 0; c < 3; c++) {
      v[c][0] = 4 * sf_rand(s) - 2;
      v[c][1] = 4 * sf_rand(s) - 2;
    }
    double a = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) - (v[1][1] - v[0][1]) * (v[2][0] - v[0][0]);
    if (fabs(a) > 0.5) return;
  }
}

/* q(x, y) = 0.3 + 0.7x - 0.4y + 0.9x^2 - 1.1xy + 0.5y^2 */
static double quad(double x, double y, double *qx, double *qy) {
  *qx = 0.7 + 1.8 * x - 1.1 * y;
  *qy = -0.4 - 1.1 * x + 1.0 * y;
  return 0.3 + 0.7 * x - 0.4 * y + 0.9 * x * x - 1.1 * x * y + 0.5 * y * y;
}

/* Clough-Tocher reproduces quadratics exactly (value and gradient) when
 * the vertex gradients are exact; linear reproduces planes. Tolerance:
 * rounding of O(10) operations on O(1) numbers. */
static void test_patch_reproduces_quadratics(void **state) {
  (void)state;
  unsigned long long s = 12345;
  for (int trial = 0; trial < 200; trial++) {
    double v[3][2], f[3], g[3][2], fl[3];
    random_triangle(&s, v);
    for (int c = 0; c < 3; c++) {
      f[c] = quad(v[c][0], v[c][1], &g[c][0], &g[c][1]);
      fl[c] = 0.2 + 0.5 * v[c][0] - 0.3 * v[c][1];
    }
    g2g_patch pc, pl;
    assert_int_equal(g2g_patch_init(&pc, v, f, g, 1), 0);
    assert_int_equal(g2g_patch_init(&pl, v, fl, g, 0), 0);
    for (int k = 0; k < 20; k++) {
      double b[3] = {sf_rand(&s), sf_rand(&s), 0};
      if (b[0] + b[1] > 1) b[0] = 1 - b[0], b[1] = 1 - b[1];
      b[2] = 1 - b[0] - b[1];
      double x = b[0] * v[0][0] + b[1] * v[1][0] + b[2] * v[2][0];
      double y = b[0] * v[0][1] + b[1] * v[1][1] + b[2] * v[2][1];
      double qx, qy, z, zx, zy, bb[3];
      double q = quad(x, y, &qx, &qy);
      g2g_patch_bary(&pc, x, y, bb);
      assert_near(bb[0], b[0], 1e-12);
      g2g_patch_eval(&pc, bb, &z, &zx, &zy);
      assert_near(z, q, 1e-11);
      assert_near(zx, qx, 1e-10);
      assert_near(zy, qy, 1e-10);
      g2g_patch_eval(&pl, bb, &z, &zx, &zy);
      assert_near(z, 0.2 + 0.5 * x - 0.3 * y, 1e-12);
      assert_near(zx, 0.5, 1e-12);
      assert_near(zy, -0.3, 1e-12);
    }
  }
}

/* The gradient a patch returns is the derivative of the height it
 * returns: central differences with step 1e-6 agree to O(step^2 f''') plus
 * rounding 1e-16/1e-6, so 1e-7 is ample. */
static void test_patch_gradient_is_derivative(void **state) {
  (void)state;
  unsigned long long s = 777;
  const double h = 1e-6;
  for (int trial = 0; trial < 200; trial++) {
    double v[3][2], f[3], g[3][2];
    random_triangle(&s, v);
    for (int c = 0; c < 3; c++) {
      f[c] = sf_rand(&s) - 0.5;
      g[c][0] = 2 * sf_rand(&s) - 1;
      g[c][1] = 2 * sf_rand(&s) - 1;
    }
    g2g_patch p;
    assert_int_equal(g2g_patch_init(&p, v, f, g, 1), 0);
    for (int k = 0; k < 20; k++) {
      double b0 = 0.05 + 0.9 * sf_rand(&s), b1 = (1 - b0) * (0.05 + 0.9 * sf_rand(&s));
      double x = b0 * v[0][0] + b1 * v[1][0] + (1 - b0 - b1) * v[2][0];
      double y = b0 * v[0][1] + b1 * v[1][1] + (1 - b0 - b1) * v[2][1];
      double b[3], z, zx, zy, zp, zm, dummy1, dummy2;
      g2g_patch_bary(&p, x, y, b);
      g2g_patch_eval(&p, b, &z, &zx, &zy);
      g2g_patch_bary(&p, x + h, y, b);
      g2g_patch_eval(&p, b, &zp, &dummy1, &dummy2);
      g2g_patch_bary(&p, x - h, y, b);
      g2g_patch_eval(&p, b, &zm, &dummy1, &dummy2);
      assert_near(zx, (zp - zm) / (2 * h), 1e-7);
      g2g_patch_bary(&p, x, y + h, b);
      g2g_patch_eval(&p, b, &zp, &dummy1, &dummy2);
      g2g_patch_bary(&p, x, y - h, b);
      g2g_patch_eval(&p, b, &zm, &dummy1, &dummy2);
      assert_near(zy, (zp - zm) / (2 * h), 1e-7);
    }
  }
}

/* Across every inner edge of a Delaunay mesh with arbitrary vertex data,
 * both triangles give the same height and gradient (C1): differences are
 * rounding only. */
static void test_clough_tocher_is_c1(void **state) {
  (void)state;
  unsigned long long s = 4242;
  g2g_mesh m;
  g2g_mesh_init(&m);
  for (int k = 0; k < 300; k++)
    assert_int_equal(g2g_mesh_add_point(&m, sf_rand(&s), sf_rand(&s), sf_rand(&s), -1), 0);
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_delaunay(&m, &d), 0);
  g2g_topology t;
  assert_int_equal(g2g_topology_build(&m, &t, &d), 0);
  double *gx = calloc(m.npts, sizeof *gx), *gy = calloc(m.npts, sizeof *gy);
  for (size_t v = 0; v < m.npts; v++) gx[v] = 2 * sf_rand(&s) - 1, gy[v] = 2 * sf_rand(&s) - 1;
  size_t checked = 0;
  for (size_t i = 0; i < t.ntri; i++)
    for (int c = 0; c < 3; c++) {
      int32_t j = t.nbr[i][c];
      if (j < 0 || (size_t)j < i) continue;
      g2g_patch pi, pj;
      assert_int_equal(g2g_triangle_patch(&m, &t, gx, gy, G2G_CLOUGH_TOCHER, i, &pi), 0);
      assert_int_equal(g2g_triangle_patch(&m, &t, gx, gy, G2G_CLOUGH_TOCHER, (size_t)j, &pj), 0);
      const g2g_point *a = &m.pts[t.tri[i][(c + 1) % 3]], *b = &m.pts[t.tri[i][(c + 2) % 3]];
      for (int q = 1; q < 4; q++) {
        double u = q / 4.0, x = a->x + u * (b->x - a->x), y = a->y + u * (b->y - a->y);
        double bi[3], bj[3], zi, zix, ziy, zj, zjx, zjy;
        g2g_patch_bary(&pi, x, y, bi);
        g2g_patch_bary(&pj, x, y, bj);
        g2g_patch_eval(&pi, bi, &zi, &zix, &ziy);
        g2g_patch_eval(&pj, bj, &zj, &zjx, &zjy);
        assert_near(zi, zj, 1e-9);
        assert_near(zix, zjx, 1e-7);
        assert_near(ziy, zjy, 1e-7);
        checked++;
      }
    }
  assert_true(checked > 500);
  free(gx);
  free(gy);
  g2g_topology_free(&t);
  g2g_mesh_free(&m);
}

static int cmp_tri(const void *a, const void *b) {
  const uint32_t *x = a, *y = b;
  for (int c = 0; c < 3; c++)
    if (x[c] != y[c]) return x[c] < y[c] ? -1 : 1;
  return 0;
}

/* Triangles as sorted lists of sorted vertex triples. */
static uint32_t (*canonical(const g2g_mesh *m))[3] {
  uint32_t (*t)[3] = malloc(m->ntri * sizeof *t);
  for (size_t i = 0; i < m->ntri; i++) {
    uint32_t a = m->tri[i][0], b = m->tri[i][1], c = m->tri[i][2], s;
    if (a > b) s = a, a = b, b = s;
    if (b > c) s = b, b = c, c = s;
    if (a > b) s = a, a = b, b = s;
    t[i][0] = a, t[i][1] = b, t[i][2] = c;
  }
  qsort(t, m->ntri, sizeof *t, cmp_tri);
  return t;
}

/* The tiled triangulation is the same set of triangles as one Qhull run
 * over all the points: uniform random points with the box's edges walked
 * (as a crew does; sf_random's points), points denser in patches, as
 * surveys of stones are, and uniform random points with no points on the
 * edges, whose hull has metres-long slivers (kept by the tiles nearest to
 * them and the hull band's run): in every case the tiles must fit
 * together (no fallback to one run) and give the same triangles. */
static void test_tiled_delaunay_is_global(void **state) {
  (void)state;
  for (int kind = 0; kind < 3; kind++) {
    unsigned long long s = 31337 + (unsigned long long)kind;
    g2g_mesh a, b;
    g2g_mesh_init(&a);
    g2g_mesh_init(&b);
    sf_field f;
    sf_make(&f, 3, 25, 5, 0);
    if (kind < 2) {
      assert_int_equal(sf_random(&f, 17, 60000, &a), 0);
    } else {
      for (int k = 0; k < 60000; k++) g2g_mesh_add_point(&a, 25 * sf_rand(&s), 5 * sf_rand(&s), 0, -1);
    }
    if (kind == 1) /* half the inside points into ten small patches */
      for (size_t k = 0; k < a.npts; k += 2) {
        g2g_point *p = &a.pts[k];
        if (p->x == 0 || p->x == 25 || p->y == 0 || p->y == 5) continue; /* the edges stay */
        double r = 0.3 * sqrt(sf_rand(&s)), t = 6.283 * sf_rand(&s);
        p->x = 1.25 + 2.5 * (double)(k / 2 % 10) + r * cos(t);
        p->y = 2.5 + r * sin(t);
      }
    for (size_t k = 0; k < a.npts; k++) g2g_mesh_add_point(&b, a.pts[k].x, a.pts[k].y, 0, -1);
    g2g_diag d = {.quiet = 1};
    int tiled = g2g_delaunay_tiles(&a, 1, NULL, &d);
    if (kind < 2) assert_int_equal(tiled, 0); /* 0: the tiles fitted together */
    else assert_int_equal(tiled, 0); /* also without points on the box: the lenses searched */
    assert_int_equal(g2g_delaunay_tiles(&b, 0, NULL, &d), 0);
    assert_int_equal(a.ntri, b.ntri);
    uint32_t (*ta)[3] = canonical(&a), (*tb)[3] = canonical(&b);
    assert_memory_equal(ta, tb, a.ntri * sizeof *ta);
    free(ta);
    free(tb);
    g2g_mesh_free(&a);
    g2g_mesh_free(&b);
  }
}

/* --- the stone field -------------------------------------------------------- */

typedef struct {
  double rms_z, max_z, rms_g, max_g;
  size_t nodes, over_bound_z, over_bound_g;
} errors;

static double circumradius(const g2g_point *a, const g2g_point *b, const g2g_point *c) {
  double ab = hypot(b->x - a->x, b->y - a->y), bc = hypot(c->x - b->x, c->y - b->y);
  double ca = hypot(a->x - c->x, a->y - c->y);
  double area2 = fabs((b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x));
  return ab * bc * ca / (2 * area2);
}

/* Runs the pipeline on the survey and measures the grid against the
 * field. The bounds, for a node in triangle T with curvature bound M2
 * (the largest |second derivative| of the field anywhere, since T may
 * straddle a stone's curvature change):
 *   height    |e| <= M2 Rc^2 / 2, Rc the circumradius of T: the
 *             interpolation error of a linear interpolant on a triangle
 *             (Waldron, SIAM J. Numer. Anal. 35, 1998: the radius of the
 *             smallest circle holding T, which Rc bounds, is sharp);
 *   gradient  |e| <= M2 D^2 (l1 + l2) / (2 A), D the longest edge, l1, l2
 *             two edges and A the area: each edge's difference quotient
 *             is within M2 D^2 of the true derivative along it (Taylor),
 *             and two edges fix the gradient. */
static errors measure(const sf_field *f, int method, double cell) {
  g2g_mesh m;
  g2g_mesh_init(&m);
  assert_int_equal(sf_survey(f, 7, 0.3, 12, &m), 0);
  g2g_options o;
  memset(&o, 0, sizeof o);
  o.cell = cell;
  o.method = method;
  o.mu_default = 0.8;
  g2g_result r;
  g2g_diag d = {.quiet = 1};
  int rc = g2g_run(&m, &o, &r, &d);
  if (rc) print_error("%s\n", d.error);
  assert_int_equal(rc, 0);
  assert_int_equal(r.grid.outside, 0); /* the survey's hull is the field */
  double m2 = sf_max_curvature(f);
  errors e;
  memset(&e, 0, sizeof e);
  for (size_t j = 0; j < r.grid.ny; j++)
    for (size_t i = 0; i < r.grid.nx; i++) {
      size_t k = j * r.grid.nx + i;
      double x = r.x0 + (double)i * cell, y = r.y0 + (double)j * cell, zx, zy;
      double z = sf_eval(f, x, y, &zx, &zy, NULL);
      double ez = fabs(r.grid.z[k] - z);
      double eg = hypot(r.grid.dzdx[k] - zx, r.grid.dzdy[k] - zy);
      const uint32_t *t = r.topo.tri[r.grid.owner[k]];
      const g2g_point *a = &r.mesh.pts[t[0]], *b = &r.mesh.pts[t[1]], *c = &r.mesh.pts[t[2]];
      double rc2 = circumradius(a, b, c);
      double l1 = hypot(b->x - a->x, b->y - a->y), l2 = hypot(c->x - a->x, c->y - a->y);
      double l3 = hypot(c->x - b->x, c->y - b->y), dmax = fmax(l1, fmax(l2, l3));
      double area = 0.5 * fabs((b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x));
      if (ez > 0.5 * m2 * rc2 * rc2) e.over_bound_z++;
      if (eg > m2 * dmax * dmax * (l1 + l2) / (2 * area)) e.over_bound_g++;
      e.rms_z += ez * ez;
      e.rms_g += eg * eg;
      e.max_z = fmax(e.max_z, ez);
      e.max_g = fmax(e.max_g, eg);
      e.nodes++;
    }
  e.rms_z = sqrt(e.rms_z / (double)e.nodes);
  e.rms_g = sqrt(e.rms_g / (double)e.nodes);
  g2g_result_free(&r);
  return e;
}

/* A 10 m x 4.5 m field, 12 stones, surveyed at 0.3 m on the ground and on
 * rings of 12 points on each stone; a 2 cm grid. Linear must keep within
 * its error bounds at every node; Clough-Tocher within the same bounds
 * (it is exact for quadratics, so its error is of higher order where the
 * field is smooth) and at least twice as accurate in RMS height and
 * gradient, and better at the worst node. */
static void test_stone_field_errors(void **state) {
  (void)state;
  sf_field f;
  sf_make(&f, 5, 10, 4.5, 12);
  assert_true(f.nstones >= 10);
  errors lin = measure(&f, G2G_LINEAR, 0.02);
  errors ct = measure(&f, G2G_CLOUGH_TOCHER, 0.02);
  print_message("stone field, %zu nodes: linear   height rms %.2f mm max %.2f mm, gradient rms %.4f max %.4f\n",
                lin.nodes, lin.rms_z * 1e3, lin.max_z * 1e3, lin.rms_g, lin.max_g);
  print_message("stone field, %zu nodes: C-T      height rms %.2f mm max %.2f mm, gradient rms %.4f max %.4f\n",
                ct.nodes, ct.rms_z * 1e3, ct.max_z * 1e3, ct.rms_g, ct.max_g);
  print_message("nodes over the bounds: linear %zu z, %zu gradient; C-T %zu z, %zu gradient\n",
                lin.over_bound_z, lin.over_bound_g, ct.over_bound_z, ct.over_bound_g);
  assert_int_equal(lin.over_bound_z, 0);
  assert_int_equal(lin.over_bound_g, 0);
  assert_int_equal(ct.over_bound_z, 0);
  assert_int_equal(ct.over_bound_g, 0);
  assert_true(ct.rms_z < 0.5 * lin.rms_z);
  /* The bound on the surface (issue 11) costs no accuracy: the first
   * release's unbounded surface had 1.06 mm. */
  assert_true(ct.rms_z <= 1.06e-3);
  assert_true(ct.rms_g < 0.5 * lin.rms_g);
  assert_true(ct.max_z < lin.max_z);
  assert_true(ct.max_g < lin.max_g);
}

/* --- outside the hull, smoothing ---------------------------------------- */

/* A survey of the plane z = x over the unit square, a grid from -0.5 to
 * 1.5: beside an edge a node takes the height at its foot on the edge and
 * the along-edge slope; beyond a corner the corner's height and no slope. */
static void test_fill_outside(void **state) {
  (void)state;
  g2g_mesh m;
  g2g_mesh_init(&m);
  for (int j = 0; j <= 4; j++)
    for (int i = 0; i <= 4; i++) g2g_mesh_add_point(&m, i / 4.0, j / 4.0, i / 4.0, -1);
  for (int method = 0; method < 2; method++) {
    g2g_mesh copy;
    g2g_mesh_init(&copy);
    for (size_t k = 0; k < m.npts; k++)
      g2g_mesh_add_point(&copy, m.pts[k].x, m.pts[k].y, m.pts[k].z, -1);
    g2g_options o;
    memset(&o, 0, sizeof o);
    o.cell = 0.1;
    o.method = method;
    o.frame.crop = 1;
    o.frame.cx0 = o.frame.cy0 = -0.5;
    o.frame.cx1 = o.frame.cy1 = 1.5;
    g2g_result r;
    g2g_diag d = {.quiet = 1};
    assert_int_equal(g2g_run(&copy, &o, &r, &d), 0);
    assert_int_equal(r.grid.nx, 21);
    /* nodes at x or y < 0 or > 1: 21^2 - 11^2 */
    assert_int_equal(r.grid.outside, 21 * 21 - 11 * 11);
    size_t nx = r.grid.nx;
    size_t west = 5 * nx + 2, south = 2 * nx + 10, corner = 2 * nx + 2, inside = 10 * nx + 10;
    /* (-0.3, 0.0): west of the edge x = 0 */
    assert_near(r.grid.z[west], 0, 1e-12);
    assert_near(r.grid.dzdx[west], 0, 1e-12);
    assert_near(r.grid.dzdy[west], 0, 1e-12);
    /* (0.5, -0.3): south of the edge y = 0, slope along it */
    assert_near(r.grid.z[south], 0.5, 1e-12);
    assert_near(r.grid.dzdx[south], 1, 1e-9);
    assert_near(r.grid.dzdy[south], 0, 1e-9);
    /* (-0.3, -0.3): beyond the corner */
    assert_near(r.grid.z[corner], 0, 1e-12);
    assert_near(r.grid.dzdx[corner], 0, 1e-12);
    assert_near(r.grid.dzdy[corner], 0, 1e-12);
    assert_near(r.grid.z[inside], 0.5, 1e-12);
    assert_near(r.grid.dzdx[inside], 1, 1e-9);
    g2g_result_free(&r);
  }
  g2g_mesh_free(&m);
}

/* Smoothing keeps a constant (every node) and a plane (inner nodes), and
 * moves a spike by the documented weights. */
static void test_smoothing(void **state) {
  (void)state;
  g2g_grid g;
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_grid_alloc(&g, 6, 5, 1, 1, &d), 0);
  for (size_t k = 0; k < 30; k++) g.z[k] = 100 + 0.5 * (double)(k % 6) - 0.25 * (double)(k / 6);
  assert_int_equal(g2g_smooth(&g, 0.3, 2, &d), 0);
  for (size_t j = 2; j < 3; j++)
    for (size_t i = 2; i < 4; i++)
      assert_near(g.z[j * 6 + i], 100 + 0.5 * (double)i - 0.25 * (double)j, 1e-12);
  for (size_t k = 0; k < 30; k++) g.z[k] = 7;
  assert_int_equal(g2g_smooth(&g, 0.9, 3, &d), 0);
  for (size_t k = 0; k < 30; k++) assert_near(g.z[k], 7, 1e-12);
  for (size_t k = 0; k < 30; k++) g.z[k] = 0;
  g.z[2 * 6 + 2] = 1;
  assert_int_equal(g2g_smooth(&g, 0.5, 1, &d), 0);
  /* centre: 0.5 / (0.5 + 8 * 1.5); a neighbour (8 neighbours too): 1.5 / 12.5 */
  assert_near(g.z[2 * 6 + 2], 0.5 / 12.5, 1e-15);
  assert_near(g.z[2 * 6 + 3], 1.5 / 12.5, 1e-15);
  assert_int_equal(g2g_smooth(&g, 1.0, 1, &d), -1);
  g2g_grid_free(&g);
}

/* --- Geodimeter reduction ------------------------------------------------ */

/* An angle (radians, made positive) as the instrument writes it. */
static const char *fmt_angle(double rad, int unit, char *buf, size_t size) {
  rad = fmod(fmod(rad, 2 * PI) + 2 * PI, 2 * PI);
  if (unit == G2G_ANGLE_DMS) {
    long long t = llround(rad * 180 / PI * 3600 * 1e5); /* 1e-5 seconds */
    long long deg = t / 360000000LL, rem = t % 360000000LL;
    long long mm = rem / 6000000LL, ss = rem % 6000000LL;
    snprintf(buf, size, "%lld.%02lld%02lld%05lld", deg, mm, ss / 100000, ss % 100000);
  } else {
    snprintf(buf, size, "%.9f", rad * (unit == G2G_ANGLE_GON ? 200 / PI : 180 / PI));
  }
  return buf;
}

/* Writes the observations of point (e, n, z) from station (se, sn, sz) with
 * instrument height ih, target height th and orientation w (bearing =
 * reading + w); style 0: 7/8/9, 1: faces I and II with 9, 2: 7 with 11 and
 * 10 and CRLF line ends. */
static int observe(char *buf, size_t size, int unit, int style, const char *name, double se,
                   double sn, double sz, double ih, double w, double e, double n, double z,
                   double th) {
  double de = e - se, dn = n - sn, dh = z + th - (sz + ih);
  double hd = hypot(de, dn), sd = hypot(hd, dh);
  double ha = atan2(de, dn) - w, va = atan2(hd, dh);
  char hs[32], vs[32], h2[32], v2[32];
  fmt_angle(ha, unit, hs, sizeof hs);
  fmt_angle(va, unit, vs, sizeof vs);
  fmt_angle(ha + PI, unit, h2, sizeof h2);
  fmt_angle(2 * PI - va, unit, v2, sizeof v2);
  switch (style) {
    case 0: return snprintf(buf, size, "5=%s\n6=%.4f\n7=%s\n8=%s\n9=%.6f\n", name, th, hs, vs, sd);
    case 1:
      return snprintf(buf, size, "5=%s\n9=%.6f\n24=%s\n25=%s\n17=%s\n18=%s\n6=%.4f\n", name, sd, hs,
                      vs, h2, v2, th);
    default:
      return snprintf(buf, size, "5=%s\r\n6=%.4f\r\n11=%.6f\r\n10=%.6f\r\n7=%s\r\n", name, th, hd,
                      dh, hs);
  }
}

/* Observations made up from known coordinates, in every angle unit and
 * observation style, reduce back to them: to 1e-5 m, the rounding of the
 * written angles (1e-9 gon at 60 m is 1e-9 m; 1e-5" is 3e-9 m) and
 * distances (1e-6 m). Orientation by a 21= bearing with a reading, and by
 * the reference object's coordinates. */
static void test_reduction(void **state) {
  (void)state;
  static const int units[3] = {G2G_ANGLE_GON, G2G_ANGLE_DMS, G2G_ANGLE_DEG};
  static const char *unit_code[3] = {"0011", "0012", "0013"};
  const double se = 1000, sn = 2000, sz = 100, ih = 1.55;
  const double re = 1040, rn = 2030; /* reference object */
  unsigned long long s = 99;
  for (int u = 0; u < 3; u++)
    for (int orient = 0; orient < 2; orient++) {
      char buf[16384], t1[32], t2[32];
      size_t o = 0;
      double w = 0.3 + u; /* the instrument's circle zero, off north */
      double rbear = atan2(re - se, rn - sn);
      o += (size_t)snprintf(buf + o, sizeof buf - o,
                            "50=TEST\n2=ST1\n23=%s\n3=%.4f\n37=%.4f\n38=%.4f\n39=%.4f\n",
                            unit_code[u], ih, sn, se, sz);
      if (orient == 0)
        o += (size_t)snprintf(buf + o, sizeof buf - o, "62=R\n7=%s\n21=%s\n",
                              fmt_angle(rbear - w, units[u], t1, sizeof t1),
                              fmt_angle(rbear, units[u], t2, sizeof t2));
      else
        o += (size_t)snprintf(buf + o, sizeof buf - o, "62=R\n38=%.4f\n37=%.4f\n7=%s\n", re, rn,
                              fmt_angle(rbear - w, units[u], t1, sizeof t1));
      double truth[30][3];
      for (int p = 0; p < 30; p++) {
        double a = 2 * PI * sf_rand(&s), r = 3 + 60 * sf_rand(&s);
        truth[p][0] = se + r * sin(a);
        truth[p][1] = sn + r * cos(a);
        truth[p][2] = sz - 2 + 4 * sf_rand(&s);
        char name[16];
        snprintf(name, sizeof name, "P%d", p);
        o += (size_t)observe(buf + o, sizeof buf - o, units[u], p % 3, name, se, sn, sz, ih, w,
                             truth[p][0], truth[p][1], truth[p][2], 1.3 + 0.01 * p);
      }
      g2g_geodimeter_opts go;
      memset(&go, 0, sizeof go);
      g2g_names names;
      g2g_names_init(&names);
      g2g_mesh m;
      g2g_mesh_init(&m);
      g2g_diag d = {.quiet = 1};
      int rc = g2g_read_geodimeter("test.job", buf, o, &go, &names, &m, &d);
      if (rc) print_error("%s\n", d.error);
      assert_int_equal(rc, 0);
      assert_int_equal(m.npts, 30);
      for (int p = 0; p < 30; p++) {
        char name[16];
        snprintf(name, sizeof name, "P%d", p);
        const g2g_named *e = g2g_names_find(&names, name, strlen(name));
        assert_non_null(e);
        assert_near(m.pts[e->index].x, truth[p][0], 1e-5);
        assert_near(m.pts[e->index].y, truth[p][1], 1e-5);
        assert_near(m.pts[e->index].z, truth[p][2], 1e-5);
      }
      g2g_mesh_free(&m);
      g2g_names_free(&names);
    }
}

/* --units overrides label 23; feet are international feet. */
static void test_units_override_and_feet(void **state) {
  (void)state;
  const char *job = "2=S\n23=0011\n3=0\n37=0\n38=0\n39=0\n62=R\n21=0\n5=A\n7=90\n8=90\n9=10\n";
  g2g_geodimeter_opts go;
  memset(&go, 0, sizeof go);
  go.angle_unit = G2G_ANGLE_DEG;
  go.dist_unit = G2G_DIST_FT;
  g2g_names names;
  g2g_names_init(&names);
  g2g_mesh m;
  g2g_mesh_init(&m);
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_read_geodimeter("u.job", job, strlen(job), &go, &names, &m, &d), 0);
  assert_int_equal(m.npts, 1);
  assert_near(m.pts[0].x, 3.048, 1e-12); /* 90 deg = east, 10 ft */
  assert_near(m.pts[0].y, 0, 1e-12);
  assert_near(m.pts[0].z, 0, 1e-12);
  g2g_mesh_free(&m);
  g2g_names_free(&names);
  /* The same file read by its own label 23: 90 gon, metres. */
  memset(&go, 0, sizeof go);
  g2g_names_init(&names);
  g2g_mesh_init(&m);
  assert_int_equal(g2g_read_geodimeter("u.job", job, strlen(job), &go, &names, &m, &d), 0);
  assert_near(m.pts[0].x, 10 * sin(0.45 * PI) * sin(0.45 * PI), 1e-12);
  assert_near(m.pts[0].y, 10 * sin(0.45 * PI) * cos(0.45 * PI), 1e-12);
  assert_near(m.pts[0].z, 10 * cos(0.45 * PI), 1e-12);
  g2g_mesh_free(&m);
  g2g_names_free(&names);
}

/* A point surveyed twice: a warning, and the first is kept; codes map to
 * friction. */
static void test_duplicates_and_codes(void **state) {
  (void)state;
  const char *are = "5=1\n4=STONE\n37=1\n38=2\n39=3\n5=2\n37=4\n38=5\n39=6\n4=GRASS\n5=1\n37=9\n38=9\n39=9\n";
  g2g_friction_code codes[2] = {{"STONE", 0.6}, {"GRASS", 0.4}};
  g2g_geodimeter_opts go;
  memset(&go, 0, sizeof go);
  go.codes = codes;
  go.ncodes = 2;
  g2g_names names;
  g2g_names_init(&names);
  g2g_mesh m;
  g2g_mesh_init(&m);
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_read_geodimeter("d.are", are, strlen(are), &go, &names, &m, &d), 0);
  assert_int_equal(m.npts, 2);
  assert_int_equal(d.warnings, 1);
  assert_near(m.pts[0].x, 2, 0);
  assert_near(m.pts[0].y, 1, 0);
  assert_near(m.pts[0].mu, 0.6, 0);
  assert_near(m.pts[1].mu, 0.4, 0);
  g2g_mesh_free(&m);
  g2g_names_free(&names);
}

/* --- reading ---------------------------------------------------------------- */

static unsigned long long lcg_next(unsigned long long *r) {
  *r = *r * 6364136223846793005ull + 1442695040888963407ull;
  return *r >> 17;
}

/* Numbers as strtod reads them (bit for bit), the common ones by the
 * reader's fast path and the rest by strtod itself; and what is not a
 * number refused. */
static void test_numbers_as_strtod(void **state) {
  (void)state;
  unsigned long long r = 12345;
  char buf[40];
  for (int it = 0; it < 200000; it++) {
    int k = 0, len = 1 + (int)(lcg_next(&r) % 19), point = (int)(lcg_next(&r) % (unsigned)(len + 2));
    unsigned long long sign = lcg_next(&r) % 4;
    if (sign == 0) buf[k++] = '-';
    if (sign == 1) buf[k++] = '+';
    for (int i = 0; i < len; i++) {
      if (i == point) buf[k++] = '.';
      buf[k++] = (char)('0' + lcg_next(&r) % 10);
    }
    if (point == len) buf[k++] = '.';
    if (it % 7 == 0) k += sprintf(buf + k, "e%d", (int)(lcg_next(&r) % 41) - 20);
    buf[k] = '\0';
    double v = -1, w = strtod(buf, NULL);
    assert_int_equal(g2g_parse_number(buf, (size_t)k, &v), 0);
    if (memcmp(&v, &w, sizeof v) != 0) fail_msg("%s: %.17g, strtod %.17g", buf, v, w);
  }
  const char *bad[] = {"", "+", "-", ".", "1.2.3", "1e", "--1", "1-", " 1", "0x10", "nan", "inf", "1,5"};
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    double v;
    if (g2g_parse_number(bad[i], strlen(bad[i]), &v) == 0) fail_msg("'%s' read as %g", bad[i], v);
  }
}

/* An xyz file of n data lines (with comments, blank lines and CRLF among
 * them), line `bad` (0: none) with a y that is no number; line_of[i]: the
 * line of point i. */
static char *xyz_text(size_t n, size_t bad, size_t *len, size_t *line_of) {
  size_t cap = 48 * n + 64, o = 0, line = 0, i = 0;
  char *t = malloc(cap);
  assert_non_null(t);
  unsigned long long r = 99;
  o += (size_t)sprintf(t + o, "# x y z\n");
  line++;
  while (i < n) {
    line++;
    if (line % 1009 == 0) {
      o += (size_t)sprintf(t + o, "%s", line % 2 ? "\n" : "  # a remark\n");
      continue;
    }
    double x = (double)(lcg_next(&r) % 100000000) / 1000, y = (double)(lcg_next(&r) % 1000000) / 1e4;
    double z = ((double)(lcg_next(&r) % 2000000) - 1e6) * 1.234567e-7;
    if (line == bad)
      o += (size_t)sprintf(t + o, "%.3f 1.2.3 %.9g\n", x, z);
    else
      o += (size_t)sprintf(t + o, "%.3f %.4f %.9g%s", x, y, z, line % 13 == 0 ? "\r\n" : "\n");
    line_of[i++] = line;
  }
  *len = o;
  return t;
}

/* A file large enough to be parsed in parallel: the same points as read
 * line by line, and the first bad line named by its number in the file. */
static void test_xyz_in_parallel(void **state) {
  (void)state;
  size_t n = 300000, len;
  size_t *line_of = malloc(n * sizeof *line_of);
  assert_non_null(line_of);
  char *t = xyz_text(n, 0, &len, line_of);
  assert_true(len > (8u << 20)); /* above the reader's threshold */
  g2g_mesh m;
  g2g_mesh_init(&m);
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_read_xyz("big.xyz", t, len, &m, &d), 0);
  assert_int_equal(m.npts, n);
  /* Each point as strtod reads its line. */
  const char *p = t;
  size_t i = 0;
  for (size_t line = 1; i < n; line++) {
    const char *nl = strchr(p, '\n');
    if (line == line_of[i]) {
      char *e;
      double x = strtod(p, &e), y = strtod(e, &e), z = strtod(e, &e);
      if (m.pts[i].x != x || m.pts[i].y != y || m.pts[i].z != z || m.pts[i].mu != -1)
        fail_msg("point %zu (line %zu) read as %.17g %.17g %.17g", i, line, m.pts[i].x,
                 m.pts[i].y, m.pts[i].z);
      i++;
    }
    p = nl + 1;
  }
  g2g_mesh_free(&m);
  free(t);
  /* A bad line early and one late: each named, as the only one. */
  size_t bads[2] = {line_of[n / 50], line_of[n - 3]};
  for (int k = 0; k < 2; k++) {
    t = xyz_text(n, bads[k], &len, line_of);
    g2g_mesh_init(&m);
    memset(&d, 0, sizeof d);
    d.quiet = 1;
    assert_int_equal(g2g_read_xyz("big.xyz", t, len, &m, &d), -1);
    char want[128];
    snprintf(want, sizeof want, "big.xyz:%zu: column 2 (y): '1.2.3' is not a number", bads[k]);
    assert_string_equal(d.error, want);
    g2g_mesh_free(&m);
    free(t);
  }
  free(line_of);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_patch_reproduces_quadratics),
      cmocka_unit_test(test_patch_gradient_is_derivative),
      cmocka_unit_test(test_clough_tocher_is_c1),
      cmocka_unit_test(test_tiled_delaunay_is_global),
      cmocka_unit_test(test_stone_field_errors),
      cmocka_unit_test(test_fill_outside),
      cmocka_unit_test(test_smoothing),
      cmocka_unit_test(test_reduction),
      cmocka_unit_test(test_units_override_and_feet),
      cmocka_unit_test(test_duplicates_and_codes),
      cmocka_unit_test(test_numbers_as_strtod),
      cmocka_unit_test(test_xyz_in_parallel),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
