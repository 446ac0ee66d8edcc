/* The fast path (culling by a height bound, the search started where the
 * element's segment goes below it, the tyre's own grid search, each
 * disc's ring solved by a window) against the reference path (every
 * element raycast from its disc centre with skog_terrain_raycast, the
 * whole ring solved): the same elements in contact, the same deflections
 * and forces, on every kind of ground and wheel pose. */
#include "test_tyre_util.h"

#define PI 3.14159265358979323846

static double stones(double x, double y, const void *ctx) {
  (void)ctx;
  /* Stones 5-15 cm across and up to 9 cm high on a gently rolling base,
   * steep enough that rays meet their flanks. */
  double z = 0.02 * sin(1.3 * x) * cos(0.9 * y);
  for (int k = 0; k < 40; k++) {
    double cx = 0.1 * (k % 10) * 1.7 - 0.2, cy = 0.25 * (k / 10) - 0.45 + 0.03 * (k % 3);
    double R = 0.05 + 0.01 * (k % 11), H = 0.03 + 0.006 * (k % 7);
    double rr = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (R * R);
    if (rr < 1) z = fmax(z, H * (1 - rr) * (1 - rr));
  }
  return z;
}

static int cb_sample(void *user, double x, double y, skog_terrain_point *out) {
  (void)user;
  out->z = 0.03 * sin(2 * x + y);
  out->dzdx = 0.06 * cos(2 * x + y);
  out->dzdy = 0.03 * cos(2 * x + y);
  out->mu = 0.7;
  return SKOG_OK;
}

/* Both paths over the same sequence of wheel states on terrain g. */
static void compare(const char *name, const skog_terrain *g, double camber_deg, double yaw_deg,
                    double x0, double depth) {
  skog_tyre *fast = tyre_with(NULL, 0), *ref = tyre_with(NULL, 0);
  sk_tyre_set_path(ref, SK_TYRE_PATH_REFERENCE);
  const double r0 = param("UNLOADED_RADIUS");
  const double c = camber_deg * PI / 180, psi = yaw_deg * PI / 180;
  size_t n = skog_tyre_element_count(fast);
  skog_tyre_element *ef = calloc(n, sizeof *ef), *er = calloc(n, sizeof *er);
  assert_non_null(ef);
  assert_non_null(er);
  int searched_fast = 0, searched_ref = 0, contacts = 0;
  for (int k = 0; k < 60; k++) {
    double along = 0.02 * k;
    skog_wheel_state w = wheel_at(x0 + along * cos(psi), 0.05 + along * sin(psi),
                                  r0 - depth + 0.03 * sin(0.3 * k));
    /* Axis: the left of the heading, rolled by the camber. */
    w.axis[0] = -sin(psi) * cos(c), w.axis[1] = cos(psi) * cos(c), w.axis[2] = sin(c);
    w.velocity[0] = cos(psi), w.velocity[1] = sin(psi), w.velocity[2] = 0.1 * cos(0.3 * k);
    w.angular_velocity[0] = 1.1 * w.axis[0] / (r0 - depth);
    w.angular_velocity[1] = 1.1 * w.axis[1] / (r0 - depth);
    w.angular_velocity[2] = 0.05;
    skog_tyre_output a = SKOG_TYRE_OUTPUT_INIT, b = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(skog_tyre_step(fast, g, &w, 1e-2, &a), SKOG_OK);
    assert_int_equal(skog_tyre_step(ref, g, &w, 1e-2, &b), SKOG_OK);
    searched_fast += fast->searched, searched_ref += ref->searched;
    contacts += a.elements_in_contact;
    /* The same elements touch, at the same deflections (both searches end
     * within ~1e-12 m of the same first crossing). */
    assert_int_equal(a.elements_in_contact, b.elements_in_contact);
    assert_int_equal(a.flags, b.flags);
    ef[0].struct_size = er[0].struct_size = sizeof ef[0];
    assert_int_equal(skog_tyre_elements(fast, ef, n), (int)n);
    assert_int_equal(skog_tyre_elements(ref, er, n), (int)n);
    for (size_t e = 0; e < n; e++) {
      assert_int_equal(ef[e].in_contact, er[e].in_contact);
      assert_near(ef[e].deflection, er[e].deflection, 1e-9);
    }
    double tol = 1e-6 * (1 + fabs(b.fz)), mtol = tol * r0;
    for (int m = 0; m < 3; m++) {
      assert_near(a.force[m], b.force[m], tol);
      assert_near(a.moment[m], b.moment[m], mtol);
    }
    assert_near(a.slip_ratio, b.slip_ratio, 1e-9);
    assert_near(a.slip_angle, b.slip_angle, 1e-9);
    assert_near(a.area_elements, b.area_elements, 0);
  }
  print_message("%-30s fast path searched %5.1f elements per step, reference %5.1f; %4.1f in contact\n",
                name, searched_fast / 60.0, searched_ref / 60.0, contacts / 60.0);
  assert_true(contacts > 0);
  free(ef);
  free(er);
  skog_tyre_free(fast);
  skog_tyre_free(ref);
}

static void fast_path_equals_reference(void **state) {
  (void)state;
  skog_terrain *plane = flat_plane(0.8), *slope = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0.1, 0.35, -0.2, 0.8, &slope, &err), &err);
  skog_terrain *grid = grid_of(stones, NULL, 181, 71, -0.6, -0.7, 0.01, 0.8);
  skog_terrain *coarse = grid_of(stones, NULL, 46, 19, -0.6, -0.7, 0.04, 0.8);
  skog_terrain *linear = grid_of(stones, NULL, 181, 71, -0.6, -0.7, 0.01, 0.8);
  assert_int_equal(skog_terrain_set_interpolation(linear, SKOG_INTERP_BILINEAR), SKOG_OK);
  skog_terrain *with_obstacles = grid_of(stones, NULL, 181, 71, -0.6, -0.7, 0.01, 0.8);
  skog_obstacle ob = SKOG_OBSTACLE_INIT;
  ob.kind = SKOG_OBSTACLE_BOX;
  ob.centre[0] = 0.5, ob.centre[1] = 0.1, ob.centre[2] = 0.03;
  ob.size[0] = 0.02, ob.size[1] = 0.4, ob.size[2] = 0.05;
  assert_skog_ok(skog_terrain_add_obstacle(with_obstacles, &ob, &err), &err);
  skog_terrain_ops ops = SKOG_TERRAIN_OPS_INIT;
  ops.sample = cb_sample;
  skog_terrain *callback = NULL;
  assert_skog_ok(skog_terrain_create_callback(&ops, NULL, &callback, &err), &err);

  compare("plane", plane, 0, 0, 0, 0.05);
  compare("sloped plane, cambered, yawed", slope, 6, 25, 0, 0.05);
  compare("stony grid", grid, 0, 0, -0.2, 0.04);
  compare("stony grid, cambered 8 deg", grid, 8, 0, -0.2, 0.04);
  compare("stony grid, yawed 35 deg", grid, 0, 35, -0.2, 0.04);
  compare("stony grid, deep (hub low)", grid, -5, 10, -0.2, 0.25);
  compare("stony grid, over the edge", grid, 0, 90, 0.3, 0.04);
  compare("coarse grid (4 cm)", coarse, 3, -20, -0.2, 0.05);
  compare("bilinear grid", linear, 0, 0, -0.2, 0.04);
  compare("grid with a cleat", with_obstacles, 2, 5, -0.2, 0.04);
  compare("callback terrain", callback, 4, 15, 0, 0.05);
  /* Hub high: only stone tops reach the tips, many of them barely (grazes). */
  compare("stony grid, grazing (hub high)", grid, 0, 0, -0.2, -0.04);
  compare("stony grid, grazing, cambered", grid, 3, 12, -0.2, -0.03);
  /* Rays along grid lines (v = 0 or 1 all the way) and through cell
   * corners (45 deg on a square grid), centres on nodes. */
  skog_terrain *lines = grid_of(stones, NULL, 91, 36, -0.6, -0.65, 0.02, 0.8);
  compare("rays along grid lines", lines, 0, 0, -0.2, 0.04);
  compare("rays through cell corners", lines, 0, 45, -0.2, 0.04);
  compare("bilinear, cambered, yawed", linear, 5, 30, -0.2, 0.04);
  /* Narrower than the tyre, 13 nodes a row (a short last row block): the
   * footprint reaches past both ends. */
  skog_terrain *tiny = grid_of(stones, NULL, 13, 9, -0.25, -0.1, 0.04, 0.8);
  compare("tiny grid, tyre past its ends", tiny, 2, 8, -0.1, 0.05);
  skog_terrain_free(lines);
  skog_terrain_free(tiny);

  skog_terrain_free(plane);
  skog_terrain_free(slope);
  skog_terrain_free(grid);
  skog_terrain_free(coarse);
  skog_terrain_free(linear);
  skog_terrain_free(with_obstacles);
  skog_terrain_free(callback);
}

/* What a node adds to the bound (tyre_search_grid.c): its height, plus its
 * slopes' shares of the Bezier control points for bicubic. */
static double node_top(const skog_grid_desc *d, size_t k, int bicubic) {
  if (!bicubic) return d->z[k];
  return d->z[k] + d->dx / 3.0 * fabs(d->dzdx[k]) + d->dy / 3.0 * fabs(d->dzdy[k]) +
         d->dx * d->dy / 9.0 * fabs(d->d2zdxdy[k]);
}

static void height_bound_is_an_upper_bound(void **state) {
  (void)state;
  /* sk_height_bound over random rectangles is never below the terrain
   * sampled densely inside them (edge-held beyond the grid), and, for
   * rectangles well inside, never above the largest node bound within
   * three cells of them: the row-block maxima give the bound of the nodes
   * the rectangle needs, no more (a wrong block would show here). Row
   * widths 5..181 nodes: no whole block, a short last block, several. */
  const size_t widths[] = {5, 9, 16, 17, 46, 181};
  int all_tight = 0;
  for (size_t w = 0; w < sizeof widths / sizeof widths[0]; w++) {
    const size_t nx = widths[w], ny = 71;
    const double h = 1.4 / (double)(nx - 1), x0 = -0.6, y0 = -0.7;
    skog_terrain *grid = grid_of(stones, NULL, nx, ny, x0, y0, h, 0.8);
    skog_grid_desc d = SKOG_GRID_DESC_INIT;
    assert_int_equal(skog_terrain_get_grid(grid, &d), SKOG_OK);
    unsigned long seed = 3 + w;
    int tight_checks = 0;
    for (int k = 0; k < 1000; k++) {
      double r[6];
      for (int m = 0; m < 6; m++) {
        seed = seed * 6364136223846793005UL + 1442695040888963407UL;
        r[m] = (double)(seed >> 11) / 9007199254740992.0;
      }
      double c[2] = {-0.8 + 2.2 * r[0], -0.8 + 1.0 * r[1]}, ang = 2 * PI * r[2];
      double hv[2] = {cos(ang), sin(ang)}, g[2] = {-sin(ang), cos(ang)};
      double hs = 0.7 * r[3], hl = 0.1 * r[4] * r[4];
      int bicubic = k % 2 == 0;
      skog_terrain_set_interpolation(grid, bicubic ? SKOG_INTERP_BICUBIC : SKOG_INTERP_BILINEAR);
      double zb = sk_height_bound(grid, c, hv, g, hs, hl);
      for (int a = 0; a <= 40; a++)
        for (int b = 0; b <= 4; b++) {
          double s = hs * (2.0 * a / 40 - 1), l = hl * (2.0 * b / 4 - 1);
          skog_terrain_point p;
          skog_terrain_sample(grid, c[0] + s * hv[0] + l * g[0], c[1] + s * hv[1] + l * g[1], &p);
          assert_true(p.z <= zb);
        }
      /* Tightness, for rectangles at least 3 cells inside the grid. */
      double ex = hs * fabs(hv[0]) + hl * fabs(g[0]), ey = hs * fabs(hv[1]) + hl * fabs(g[1]);
      double margin = 3 * fmax(h, h);
      if (c[0] - ex < x0 + margin || c[0] + ex > x0 + (double)(nx - 1) * h - margin ||
          c[1] - ey < y0 + margin || c[1] + ey > y0 + (double)(ny - 1) * h - margin)
        continue;
      double best = -INFINITY;
      for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
          double px = x0 + (double)i * h - c[0], py = y0 + (double)j * h - c[1];
          double s = px * hv[0] + py * hv[1], l = px * g[0] + py * g[1];
          if (fabs(s) <= hs + margin && fabs(l) <= hl + margin)
            best = fmax(best, node_top(&d, j * nx + i, bicubic));
        }
      /* sk_height_bound adds 1e-9 (1 + |z|) against rounding. */
      assert_true(zb <= best + 2e-9 * (1 + fabs(best)));
      tight_checks++;
    }
    print_message("%3zu nodes a row: %d rectangles checked for tightness\n", nx, tight_checks);
    all_tight += tight_checks;
    skog_terrain_free(grid);
  }
  assert_true(all_tight > 100);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fast_path_equals_reference),
      cmocka_unit_test(height_bound_is_an_upper_bound),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
