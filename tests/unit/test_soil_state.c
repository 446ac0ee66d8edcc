/* The soil's node state without a tyre: an undisturbed soil shows no
 * sinkage and holds no memory; a pressed footprint keeps z_max and springs
 * back to z_max - K z_max^n / k_u; nothing sinks below D; the compaction
 * work is the virgin curve's integral over the cells; memory grows with
 * the nodes touched, not with the grid; reset forgets; the saved grids
 * load back with the rut in them. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "soil_internal.h"
#include "test_util.h"

typedef struct {
  skog_terrain *base;
  skog_soil_params *p;
  skog_soil *s;
  double *z;
} fixture;

/* A flat grid of nx x ny nodes at spacing h, height 1 m. */
static void make(fixture *f, size_t nx, size_t ny, double h) {
  skog_error err;
  f->z = malloc(nx * ny * sizeof *f->z);
  assert_non_null(f->z);
  for (size_t k = 0; k < nx * ny; k++) f->z[k] = 1.0;
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = d.dy = h, d.z = f->z, d.mu_default = 0.8;
  assert_skog_ok(skog_terrain_create_grid(&d, &f->base, &err), &err);
  assert_skog_ok(skog_soil_params_default(&f->p, &err), &err);
  assert_skog_ok(skog_soil_create(f->base, f->p, &f->s, &err), &err);
}

static void unmake(fixture *f) {
  skog_soil_free(f->s);
  skog_soil_params_free(f->p);
  skog_terrain_free(f->base);
  free(f->z);
}

/* One element pressing at (x, y): a disc of one. */
static int press(skog_soil *s, sk_soil_record *rec, double K, double x, double y, const double h[2],
                 double hs, double hl, double Z, double *work) {
  sk_soil_point pt = {x, y, Z, 0};
  return sk_soil_press_disc(s, rec, K, &pt, 1, h, hs, hl, work);
}

static void undisturbed_soil_is_empty(void **state) {
  (void)state;
  fixture f;
  make(&f, 101, 51, 0.02);
  double p = -1, t = -1;
  assert_int_equal(skog_soil_sinkage(f.s, 1.0, 0.5, &p, &t), SKOG_OK);
  assert_true(p == 0 && t == 0);
  assert_int_equal(skog_soil_sinkage(f.s, -1.0, 0.5, &p, &t), SKOG_EOUTSIDE);
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  assert_int_equal(skog_soil_stats_get(f.s, &st), SKOG_OK);
  assert_true(st.nodes_touched == 0 && st.state_bytes == 0 && st.rut_depth_max == 0);
  skog_soil_tyre_info info = SKOG_SOIL_TYRE_INFO_INIT;
  assert_int_equal(skog_soil_tyre_info_get(f.s, (const skog_tyre *)&f, &info), SKOG_EKEY);
  /* a plane is no base: its nodes could not hold the state */
  skog_terrain *plane;
  skog_soil *s2 = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.8, &plane, &err), &err);
  assert_int_equal(skog_soil_create(plane, f.p, &s2, &err), SKOG_EUNSUPPORTED);
  assert_null(s2);
  skog_terrain_free(plane);
  unmake(&f);
}

/* A 10 cm x 10 cm footprint at (1, 0.5) pressed to Z = 5 cm. */
static void pressed_footprint_rebounds(void **state) {
  (void)state;
  fixture f;
  make(&f, 101, 51, 0.02);
  const double K = sk_soil_modulus(f.s, 0.5), Z = 0.05, h[2] = {1, 0};
  sk_soil_record *rec = sk_soil_record_of(f.s, &f);
  double work = 0;
  assert_int_equal(press(f.s, rec, K, 1.0, 0.5, h, 0.05, 0.05, Z, &work), SKOG_OK);
  const double n = f.p->n, ku = f.p->k_unload, pmax = K * pow(Z, n);
  double p, t;
  assert_int_equal(skog_soil_sinkage(f.s, 1.0, 0.5, &p, &t), SKOG_OK);
  /* the rebound is p_max / k_u to rounding */
  assert_near(p, Z - pmax / ku, 1e-15);
  assert_near(t, Z, 1e-15);
  /* 5 x 5 nodes inside the footprint (0.96 .. 1.04 at 2 cm spacing) */
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(f.s, &st);
  assert_int_equal(st.nodes_touched, 25);
  /* work: 25 cells of 4 cm^2, each the integral of K z^n from 0 to Z */
  assert_near(work, 25 * 4e-4 * K * pow(Z, n + 1) / (n + 1), 1e-12 * work);
  /* the law the node gives a tyre of the same width */
  double zm, pm, zp, kun;
  assert_true(sk_soil_law_at(f.s, 1.0, 0.5, K, &zm, &pm, &zp, &kun));
  assert_true(kun == f.p->k_unload);
  assert_near(zm, Z, 0);
  assert_near(pm, pmax, 1e-9);
  assert_near(zp, p, 1e-15);
  /* a shallower load changes nothing; outside the footprint nothing moved */
  work = 0;
  press(f.s, rec, K, 1.0, 0.5, h, 0.05, 0.05, 0.01, &work);
  assert_true(work == 0);
  skog_soil_sinkage(f.s, 1.2, 0.5, &p, &t);
  assert_true(p == 0);
  unmake(&f);
}

static void never_below_the_depth(void **state) {
  (void)state;
  fixture f;
  make(&f, 51, 51, 0.02);
  const double h[2] = {0.6, 0.8}, K = sk_soil_modulus(f.s, 0.5);
  double work = 0;
  press(f.s, NULL, K, 0.5, 0.5, h, 0.03, 0.03, 3.0, &work);
  double zm, pm, zp, ku;
  sk_soil_law_at(f.s, 0.5, 0.5, K, &zm, &pm, &zp, &ku);
  assert_true(zm == f.p->depth);
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(f.s, &st);
  assert_true(st.rut_depth_max <= f.p->depth);
  unmake(&f);
}

/* A 4 M-node grid: a 10 m strip 0.6 m wide touches ~ 15 k nodes; the state
 * stays within a few tiles' rounding of those, far from a node's bytes
 * (24) x 4 M. */
static void memory_follows_the_nodes_touched(void **state) {
  (void)state;
  fixture f;
  make(&f, 2001, 2001, 0.02);
  const double h[2] = {1, 0}, K = sk_soil_modulus(f.s, 0.5);
  double work = 0;
  for (double x = 5; x < 15; x += 0.05)
    assert_int_equal(press(f.s, NULL, K, x, 20, h, 0.025, 0.3, 0.04, &work), SKOG_OK);
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  skog_soil_stats_get(f.s, &st);
  print_message("strip: %zu nodes touched, %zu bytes of state; the grid has %d nodes\n",
                st.nodes_touched, st.state_bytes, 2001 * 2001);
  assert_true(st.nodes_touched > 14000 && st.nodes_touched < 16500);
  /* tiles of 16 x 16 nodes over a 31-node-wide strip: at most 3 tile rows
   * of 48 nodes cover 31, so < 2 nodes' bytes per node touched, plus the
   * index (8 bytes a node at most) */
  assert_true(st.state_bytes < (2 * sizeof(sk_soil_node) + 8) * st.nodes_touched);
  skog_soil_reset(f.s);
  skog_soil_stats_get(f.s, &st);
  assert_true(st.nodes_touched == 0 && st.state_bytes == 0);
  unmake(&f);
}

static void saved_grids_hold_the_rut(void **state) {
  (void)state;
  fixture f;
  make(&f, 51, 51, 0.02);
  const double h[2] = {1, 0}, K = sk_soil_modulus(f.s, 0.5);
  double work = 0;
  press(f.s, NULL, K, 0.5, 0.5, h, 0.1, 0.1, 0.05, &work);
  char dir[] = "/tmp/skog-soil-XXXXXX", a[64], b[64];
  assert_non_null(mkdtemp(dir));
  snprintf(a, sizeof a, "%s/surface.grid", dir);
  snprintf(b, sizeof b, "%s/rut.grid", dir);
  skog_error err;
  assert_skog_ok(skog_soil_save(f.s, a, &err), &err);
  assert_skog_ok(skog_soil_save_rut_depth(f.s, b, &err), &err);
  skog_terrain *ta, *tb;
  assert_skog_ok(skog_terrain_load(a, &ta, &err), &err);
  assert_skog_ok(skog_terrain_load(b, &tb, &err), &err);
  double p;
  skog_soil_sinkage(f.s, 0.5, 0.5, &p, NULL);
  skog_grid_desc ga = SKOG_GRID_DESC_INIT, gb = SKOG_GRID_DESC_INIT;
  skog_terrain_get_grid(ta, &ga);
  skog_terrain_get_grid(tb, &gb);
  size_t k = 25 * 51 + 25;
  assert_near(ga.z[k], 1.0 - p, 1e-15);
  assert_near(gb.z[k], p, 0);
  assert_true(ga.z[0] == 1.0 && gb.z[0] == 0.0);
  assert_non_null(strstr(skog_terrain_provenance(tb), "rut depth"));
  skog_terrain_free(ta);
  skog_terrain_free(tb);
  unlink(a);
  unlink(b);
  rmdir(dir);
  unmake(&f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(undisturbed_soil_is_empty),
      cmocka_unit_test(pressed_footprint_rebounds),
      cmocka_unit_test(never_below_the_depth),
      cmocka_unit_test(memory_follows_the_nodes_touched),
      cmocka_unit_test(saved_grids_hold_the_rut),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
