/* skog-rig dynamic's rig (tools/skog-rig/rig_dynamic.c): dropped onto flat
 * ground, the CVODE rig settles to the static deflection that KINSOL finds
 * for the same load (on a smooth part of the curve and on a step of it),
 * rolls freely there, and over a cleat the result barely changes when the
 * tyre's states advance twice as often (the coupling's error). */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

#include "rig_dynamic.h"
#include "rig_kinsol.h"
#include "rig_press.h"

#ifndef RIG_TYRE_DIR
#define RIG_TYRE_DIR "tyres"
#endif

typedef struct {
  skog_tyre_params *p;
  skog_terrain *flat;
  rig_press press;
} fixture;

static int setup(void **state) {
  fixture *f = calloc(1, sizeof *f);
  skog_error err = {0, ""};
  rig_ground g = {RIG_GROUND_FLAT, 0.05, 0, 0.8};
  if (!f || skog_tyre_params_load(RIG_TYRE_DIR "/forestry_600_55_26.5_100kPa.tir", &f->p, &err) ||
      rig_ground_build(&g, &f->flat, &err) || rig_press_init(&f->press, f->p, f->flat, 0, 0, &err)) {
    print_error("setup: %s\n", err.message);
    return -1;
  }
  *state = f;
  return 0;
}

static int teardown(void **state) {
  fixture *f = *state;
  rig_press_free(&f->press);
  skog_terrain_free(f->flat);
  skog_tyre_params_free(f->p);
  free(f);
  return 0;
}

static rig_dyn_config config(const fixture *f, double load, double delta_static) {
  rig_dyn_config c;
  memset(&c, 0, sizeof c);
  c.speed = 1, c.load = load, c.gravity = 9.81, c.mass = load / 9.81, c.inertia = 60;
  c.k_susp = 0, c.c_susp = 20000, c.x_from = 0, c.x_to = 3;
  c.sync_dt = 1e-3, c.out_dt = 5e-3, c.rtol = 1e-6, c.spin_free = 1;
  c.z_ref = f->press.z_touch - delta_static;
  c.z_start = f->press.z_touch; /* dropped from first contact */
  c.omega_start = c.speed / f->press.r0;
  return c;
}

/* Dropped from first contact with a constant load, the hub must come to
 * rest where the static rig's KINSOL puts it: r0 - z = delta_static. */
static void settle(fixture *f, double load, double tol) {
  skog_error err = {0, ""};
  double ds;
  rig_equilibrium_info info;
  assert_skog_ok(rig_equilibrium(&f->press, load, &ds, &info, &err), &err);
  rig_dyn_config c = config(f, load, ds);
  rig_dyn_sample *s = NULL;
  size_t n = 0;
  rig_dyn_stats st;
  assert_skog_ok(rig_dynamic_run(f->p, f->flat, &c, &s, &n, &st, &err), &err);
  assert_true(n > 500);
  double final = f->press.z_touch - s[n - 1].z;
  print_message("load %g N (%s): static %.9f m, rig after 3 s %.9f m; %ld CVODE steps\n", load,
                info.kinsol ? "KINSOL" : "on a step", ds, final, st.steps);
  assert_near(final, ds, tol);
  /* the drop did happen: the hub went well past the static deflection */
  double deepest = 0;
  for (size_t k = 0; k < n; k++) deepest = fmax(deepest, f->press.z_touch - s[k].z);
  assert_true(deepest > 1.3 * ds);
  /* free rolling on flat ground: no longitudinal force left (1 N of 25 kN)
   * and the rim speed at the rolling radius is the carriage's */
  assert_near(s[n - 1].fx, 0, 1.0);
  assert_near(s[n - 1].vz, 0, 1e-4);
  free(s);
}

/* 25 kN lies on a smooth part of the curve: equilibrium to 1 um (the decay
 * after 3 s at a damping rate of about 4 /s leaves under 1e-7 m). */
static void test_settles_smooth(void **state) { settle(*state, 25000, 1e-6); }
/* 30 kN lies in a step of the curve (at 49.59 mm, 29.2 to 30.2 kN): the hub
 * sits on the step, where the bisection puts the equilibrium; 1e-5 m. */
static void test_settles_on_step(void **state) { settle(*state, 30000, 1e-5); }

/* Over a 50 mm cleat at 1 m/s: halving the interval of the tyre's state
 * updates moves the hub by under 0.05 mm, and Fx (the friction force is the
 * part the hold delays) by an RMS under 0.5 % of its peak and a peak change
 * under 1 %: the coupling's error. The largest single difference is no
 * measure: where an element enters contact the force steps, and a hub a
 * micrometre higher meets the step one sample later. */
static void test_coupling_error(void **state) {
  fixture *f = *state;
  skog_error err = {0, ""};
  skog_terrain *cleat = NULL;
  rig_ground g = {RIG_GROUND_CLEAT, 0.05, 0, 0.8};
  assert_skog_ok(rig_ground_build(&g, &cleat, &err), &err);
  double ds;
  rig_equilibrium_info info;
  assert_skog_ok(rig_equilibrium(&f->press, 25000, &ds, &info, &err), &err);
  rig_dyn_config c = config(f, 25000, ds);
  c.x_from = -1, c.x_to = 1, c.z_start = c.z_ref;
  rig_dyn_sample *a = NULL, *b = NULL;
  size_t na, nb;
  rig_dyn_stats st;
  assert_skog_ok(rig_dynamic_run(f->p, cleat, &c, &a, &na, &st, &err), &err);
  c.sync_dt = 0.5e-3;
  assert_skog_ok(rig_dynamic_run(f->p, cleat, &c, &b, &nb, &st, &err), &err);
  assert_int_equal(na, nb); /* both sample every 5 ms */
  double dz = 0, ss = 0, fx_peak = 0, fx_peak_b = 0, fz_peak = 0;
  for (size_t k = 0; k < na; k++) {
    assert_near(a[k].t, b[k].t, 1e-9);
    dz = fmax(dz, fabs(a[k].z - b[k].z));
    ss += (a[k].fx - b[k].fx) * (a[k].fx - b[k].fx);
    fx_peak = fmax(fx_peak, fabs(a[k].fx));
    fx_peak_b = fmax(fx_peak_b, fabs(b[k].fx));
    fz_peak = fmax(fz_peak, a[k].fz);
  }
  double rms = sqrt(ss / (double)na);
  print_message("cleat: peak Fz %.0f N, peak |Fx| %.0f N; h/2 moves the hub by %.2g m, Fx by "
                "%.2g N RMS and its peak by %.2g N\n",
                fz_peak, fx_peak, dz, rms, fabs(fx_peak - fx_peak_b));
  assert_true(fx_peak > 1000);    /* the cleat was met */
  assert_true(fz_peak > 26000);
  assert_true(dz < 5e-5);
  assert_true(rms < 0.005 * fx_peak);
  assert_true(fabs(fx_peak - fx_peak_b) < 0.01 * fx_peak);
  free(a);
  free(b);
  skog_terrain_free(cleat);
}

static void test_bad_config(void **state) {
  fixture *f = *state;
  skog_error err = {0, ""};
  rig_dyn_config c = config(f, 25000, 0.045);
  rig_dyn_sample *s = (rig_dyn_sample *)1;
  size_t n = 7;
  rig_dyn_stats st;
  c.x_to = c.x_from;
  assert_int_equal(rig_dynamic_run(f->p, f->flat, &c, &s, &n, &st, &err), SKOG_ERANGE);
  assert_null(s);
  assert_int_equal((int)n, 0);
  c = config(f, 25000, 0.045);
  c.sync_dt = 0.1;
  assert_int_equal(rig_dynamic_run(f->p, f->flat, &c, &s, &n, &st, &err), SKOG_ERANGE);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_settles_smooth),
      cmocka_unit_test(test_settles_on_step),
      cmocka_unit_test(test_coupling_error),
      cmocka_unit_test(test_bad_config),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
