/* Grid interpolation against closed forms: bilinear reproduces bilinear
 * functions, bicubic Hermite reproduces bicubic polynomials given their
 * exact derivatives, the bicubic error on a smooth hill falls at fourth
 * order, and the bicubic gradient is continuous across cell edges. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

typedef double (*surface_fn)(double x, double y, double *dzdx, double *dzdy, double *dxy);

/* A grid of nx by ny nodes over [x0, x0+(nx-1)dx] x [y0, ...] from f. With
 * exact: derivatives from f; else left to the library's differences. */
static skog_terrain *grid_from(surface_fn f, size_t nx, size_t ny, double x0, double y0,
                               double dx, double dy, int exact) {
  size_t n = nx * ny;
  double *z = malloc(n * sizeof *z), *gx = malloc(n * sizeof *gx), *gy = malloc(n * sizeof *gy);
  double *gxy = malloc(n * sizeof *gxy);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      size_t k = j * nx + i;
      z[k] = f(x0 + (double)i * dx, y0 + (double)j * dy, &gx[k], &gy[k], &gxy[k]);
    }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx;
  d.ny = ny;
  d.x0 = x0;
  d.y0 = y0;
  d.dx = dx;
  d.dy = dy;
  d.z = z;
  if (exact) {
    d.dzdx = gx;
    d.dzdy = gy;
    d.d2zdxdy = gxy;
  }
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  free(z), free(gx), free(gy), free(gxy);
  return t;
}

static double bilinear_fn(double x, double y, double *gx, double *gy, double *gxy) {
  *gx = 0.5 + 0.25 * y;
  *gy = -1.5 + 0.25 * x;
  *gxy = 0.25;
  return 2.0 + 0.5 * x - 1.5 * y + 0.25 * x * y;
}

static void bilinear_is_exact_for_bilinear_functions(void **state) {
  (void)state;
  /* The grid only ever sees node values; derivatives here are for checking. */
  skog_terrain *t = grid_from(bilinear_fn, 7, 5, -1.0, 2.0, 0.3, 0.45, 0);
  assert_int_equal(skog_terrain_set_interpolation(t, SKOG_INTERP_BILINEAR), SKOG_OK);
  for (int s = 0; s < 500; s++) {
    double x = -1.0 + 1.79 * (s % 23) / 22.0, y = 2.0 + 1.79 * (s % 19) / 18.0;
    skog_terrain_point p;
    assert_int_equal(skog_terrain_sample(t, x, y, &p), SKOG_OK);
    double gx, gy, gxy, z = bilinear_fn(x, y, &gx, &gy, &gxy);
    assert_near(p.z, z, 1e-12);
    assert_near(p.dzdx, gx, 1e-12);
    assert_near(p.dzdy, gy, 1e-12);
  }
  skog_terrain_free(t);
}

/* Every monomial x^a y^b with a, b <= 3. */
static const double bicubic_c[4][4] = {
    {0.3, -0.2, 0.15, 0.05}, {0.7, 0.1, -0.12, 0.03}, {-0.4, 0.2, 0.08, -0.02}, {0.06, -0.05, 0.04, 0.01}};

static double bicubic_fn(double x, double y, double *gx, double *gy, double *gxy) {
  double z = 0, zx = 0, zy = 0, zxy = 0;
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++) {
      double c = bicubic_c[a][b];
      z += c * pow(x, a) * pow(y, b);
      if (a) zx += c * a * pow(x, a - 1) * pow(y, b);
      if (b) zy += c * b * pow(x, a) * pow(y, b - 1);
      if (a && b) zxy += c * a * b * pow(x, a - 1) * pow(y, b - 1);
    }
  *gx = zx, *gy = zy, *gxy = zxy;
  return z;
}

static void bicubic_is_exact_for_bicubic_polynomials(void **state) {
  (void)state;
  skog_terrain *t = grid_from(bicubic_fn, 6, 6, -1.2, -0.8, 0.5, 0.4, 1);
  for (int s = 0; s < 600; s++) {
    double x = -1.2 + 2.5 * (s % 29) / 28.0, y = -0.8 + 2.0 * (s % 31) / 30.0;
    skog_terrain_point p;
    assert_int_equal(skog_terrain_sample(t, x, y, &p), SKOG_OK);
    double gx, gy, gxy, z = bicubic_fn(x, y, &gx, &gy, &gxy);
    assert_near(p.z, z, 1e-12);
    assert_near(p.dzdx, gx, 1e-11);
    assert_near(p.dzdy, gy, 1e-11);
  }
  skog_terrain_free(t);
}

/* A Gaussian hill, 0.3 m high, 0.4 m wide: smooth everywhere. */
static double hill_fn(double x, double y, double *gx, double *gy, double *gxy) {
  const double h = 0.3, s2 = 0.4 * 0.4;
  double e = h * exp(-(x * x + y * y) / (2 * s2));
  *gx = -x / s2 * e;
  *gy = -y / s2 * e;
  *gxy = x * y / (s2 * s2) * e;
  return e;
}

/* Max height error over a fixed set of points off the nodes, for a grid
 * of spacing h over [-1.5, 1.5]^2. */
static double hill_error(double h, int exact) {
  size_t n = (size_t)lround(3.0 / h) + 1;
  skog_terrain *t = grid_from(hill_fn, n, n, -1.5, -1.5, h, h, exact);
  double worst = 0;
  for (int a = 0; a < 97; a++)
    for (int b = 0; b < 97; b++) {
      double x = -1.4 + 2.8 * (a + 0.37) / 97.0, y = -1.4 + 2.8 * (b + 0.61) / 97.0;
      skog_terrain_point p;
      skog_terrain_sample(t, x, y, &p);
      double gx, gy, gxy;
      double e = fabs(p.z - hill_fn(x, y, &gx, &gy, &gxy));
      if (e > worst) worst = e;
    }
  skog_terrain_free(t);
  return worst;
}

static void bicubic_converges_at_fourth_order(void **state) {
  (void)state;
  /* Exact slopes; the cross derivative left to differences of them (its
   * O(h^2) error enters the patch weighted by h^2: still fourth order). */
  const double hs[] = {0.1, 0.05, 0.025};
  double e[3];
  for (int k = 0; k < 3; k++) e[k] = hill_error(hs[k], 1);
  double order1 = log(e[0] / e[1]) / log(2.0), order2 = log(e[1] / e[2]) / log(2.0);
  printf("bicubic Gaussian hill, max |dz|: h=0.1 %.3g, h=0.05 %.3g, h=0.025 %.3g; "
         "observed order %.2f, %.2f\n", e[0], e[1], e[2], order1, order2);
  assert_true(order1 >= 3.5);
  assert_true(order2 >= 3.5);
  /* With slopes from central differences the order drops to about 3. */
  double d0 = hill_error(0.05, 0), d1 = hill_error(0.025, 0);
  printf("bicubic with differenced slopes: h=0.05 %.3g, h=0.025 %.3g, order %.2f\n", d0, d1,
         log(d0 / d1) / log(2.0));
  assert_true(log(d0 / d1) / log(2.0) >= 2.5);
}

/* The gradient's jump across every interior cell edge along a few lines:
 * each side's limit at the edge, extrapolated linearly from two samples
 * inside that side's cell (which cancels the smooth change to first order). */
static void gradient_limit(skog_terrain *t, double x, double y, double ex, double ey,
                           double g[2]) {
  skog_terrain_point a, b;
  skog_terrain_sample(t, x + ex, y + ey, &a);
  skog_terrain_sample(t, x + 2 * ex, y + 2 * ey, &b);
  g[0] = 2 * a.dzdx - b.dzdx;
  g[1] = 2 * a.dzdy - b.dzdy;
}

static double worst_gradient_jump(skog_terrain *t, double x0, double dx, int edges) {
  double worst = 0;
  const double eps = 1e-6;
  for (int i = 1; i <= edges; i++) {
    double e = x0 + i * dx;
    for (int s = 0; s < 7; s++) {
      double w = -0.93 + 0.27 * s, l[2], r[2], lo[2], hi[2];
      gradient_limit(t, e, w, -eps, 0, l); /* across an edge x = e */
      gradient_limit(t, e, w, eps, 0, r);
      gradient_limit(t, w, e, 0, -eps, lo); /* across an edge y = e */
      gradient_limit(t, w, e, 0, eps, hi);
      worst = fmax(worst, fmax(fabs(l[0] - r[0]), fabs(l[1] - r[1])));
      worst = fmax(worst, fmax(fabs(lo[0] - hi[0]), fabs(lo[1] - hi[1])));
    }
  }
  return worst;
}

static void bicubic_gradient_is_continuous_across_cell_edges(void **state) {
  (void)state;
  skog_terrain *t = grid_from(hill_fn, 31, 31, -1.5, -1.5, 0.1, 0.1, 0);
  double cubic = worst_gradient_jump(t, -1.5, 0.1, 29);
  skog_terrain_set_interpolation(t, SKOG_INTERP_BILINEAR);
  double linear = worst_gradient_jump(t, -1.5, 0.1, 29);
  printf("gradient jump at cell edges: bicubic %.3g, bilinear %.3g (slope units)\n", cubic,
         linear);
  assert_true(cubic < 1e-9);
  /* The bilinear surface kinks at every edge: its jump is of order h*z''. */
  assert_true(linear > 1e-2);
  skog_terrain_free(t);
}

static void outside_is_reported_and_edge_held(void **state) {
  (void)state;
  skog_terrain *t = grid_from(hill_fn, 31, 31, -1.5, -1.5, 0.1, 0.1, 1);
  skog_terrain_point in, out;
  assert_int_equal(skog_terrain_sample(t, 1.5, 0.3, &in), SKOG_OK);
  assert_int_equal(skog_terrain_sample(t, 7.0, 0.3, &out), SKOG_EOUTSIDE);
  assert_near(out.z, in.z, 0);
  assert_near(out.dzdx, in.dzdx, 0);
  assert_near(out.dzdy, in.dzdy, 0);
  assert_int_equal(skog_terrain_sample(t, -9.0, -9.0, &out), SKOG_EOUTSIDE);
  assert_int_equal(skog_terrain_sample(t, -1.5, -1.5, &in), SKOG_OK);
  assert_near(out.z, in.z, 0);
  assert_int_equal(skog_terrain_sample(t, NAN, 0, &out), SKOG_EINVAL);
  assert_near(out.z, 0, 0);
  skog_terrain_free(t);
}

static void plane_samples_its_closed_form(void **state) {
  (void)state;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(1.0, 0.2, -0.1, 0.7, &t, &err), &err);
  skog_terrain_point p;
  assert_int_equal(skog_terrain_sample(t, 3.0, 4.0, &p), SKOG_OK);
  assert_near(p.z, 1.0 + 0.6 - 0.4, 1e-15);
  assert_near(p.dzdx, 0.2, 0);
  assert_near(p.dzdy, -0.1, 0);
  assert_near(p.mu, 0.7, 0);
  skog_terrain_free(t);
  assert_int_equal(skog_terrain_create_plane(NAN, 0, 0, 0.7, &t, &err), SKOG_EINVAL);
  assert_null(t);
  assert_int_equal(skog_terrain_create_plane(0, 0, 0, -1, &t, &err), SKOG_ERANGE);
}

static void grid_description_is_validated(void **state) {
  (void)state;
  double z[6] = {0, 1, 2, 3, 4, 5};
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = 3, d.ny = 2, d.dx = 1, d.dy = 1, d.z = z;
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  skog_terrain_free(t);
  d.dx = 0;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "spacing"));
  d.dx = 1, d.nx = 1;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_EINVAL);
  d.nx = 3;
  z[4] = INFINITY;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "node 4"));
  z[4] = 4;
  /* The limits within which sampling stays finite (terrain_impl.h). */
  z[2] = 1e300;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "layer z: node 2"));
  z[2] = 2;
  d.dx = 1e-300;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "spacing"));
  d.dx = 1;
  d.struct_size = 8;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_EINVAL);
  assert_null(t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bilinear_is_exact_for_bilinear_functions),
      cmocka_unit_test(bicubic_is_exact_for_bicubic_polynomials),
      cmocka_unit_test(bicubic_converges_at_fourth_order),
      cmocka_unit_test(bicubic_gradient_is_continuous_across_cell_edges),
      cmocka_unit_test(outside_is_reported_and_edge_held),
      cmocka_unit_test(plane_samples_its_closed_form),
      cmocka_unit_test(grid_description_is_validated),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
