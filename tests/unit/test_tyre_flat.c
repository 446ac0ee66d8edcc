/* The tyre on flat ground: the vertical force against the closed-form sum
 * over the elements, a monotone load-deflection curve, and the
 * discretisation invariance of model.md §4 (ELEMENTS and DISCS). */
#include "test_tyre_util.h"

#define PI 3.14159265358979323846

/* Fz of a wheel whose centre is h above a level plane, summed by hand from
 * (2)-(4), (5) and §2, for the default tyre with the given k1, k2, k,
 * discs, elements and crown drop (already rescaled constants). */
static double fz_closed_form(double r0, double W, int nd, int ne, double drop, double k1,
                             double k2, double k, double h) {
  double total = 0;
  double *d = calloc((size_t)ne, sizeof *d), *phi = calloc((size_t)ne, sizeof *phi);
  assert_non_null(d);
  assert_non_null(phi);
  double y_out = 0.5 * (nd - 1) * W / nd;
  for (int j = 0; j < nd; j++) {
    double y = (j - 0.5 * (nd - 1)) * W / nd, rel = y_out > 0 ? y / y_out : 0;
    double r = r0 - drop * rel * rel;
    for (int i = 0; i < ne; i++) {
      int m = i <= ne / 2 ? i : i - ne;
      phi[i] = 2 * PI * m / ne; /* from straight down */
      double c = cos(phi[i]);
      d[i] = c > 0 ? fmax(0, r - h / c) : 0; /* the element's ray meets the plane at h / cos */
    }
    for (int i = 0; i < ne; i++) {
      if (!(d[i] > 0)) continue;
      double prev = d[(i + ne - 1) % ne], next = d[(i + 1) % ne], coupling = 0;
      if (prev > 0) coupling += d[i] - prev;
      if (next > 0) coupling += d[i] - next;
      double F = fmax(0, k1 * d[i] + k2 * d[i] * d[i] + k * coupling);
      total += F * cos(phi[i]); /* (5): F sin(theta), theta = 90 deg + phi */
    }
  }
  free(d);
  free(phi);
  return total;
}

/* The first build's literal form: test_tyre_flat's closed forms are its own. */
static const tyre_key literal = {"INTERRADIAL_MODEL", 0};

static void fz_equals_the_sum_over_elements(void **state) {
  (void)state;
  /* The default tyre (crown drop 2 cm, interradial 5000 N/m), and one with
   * 7 discs of 60 elements so that the rescaled constants are exercised. */
  const tyre_key variants[2][3] = {{{"DISCS", 5}, {"ELEMENTS", 72}, literal},
                                   {{"DISCS", 7}, {"ELEMENTS", 60}, literal}};
  skog_terrain *g = flat_plane(0.8);
  for (int v = 0; v < 2; v++) {
    skog_tyre *t = tyre_with(variants[v], 3);
    int nd = (int)variants[v][0].value, ne = (int)variants[v][1].value;
    double r0 = param("UNLOADED_RADIUS"), W = param("WIDTH"), drop = param("SHOULDER_DROP");
    double share = (72.0 / ne) * (5.0 / nd), membrane = (ne / 72.0) * (5.0 / nd);
    double k1 = param("K1") * share, k2 = param("K2") * share, k = param("K_INTERRADIAL") * membrane;
    for (double delta = 0.005; delta <= 0.15; delta += 0.0125) {
      skog_wheel_state w = wheel_at(0.3, -0.2, r0 - delta);
      skog_tyre_output o = press(t, g, &w);
      double expect = fz_closed_form(r0, W, nd, ne, drop, k1, k2, k, r0 - delta);
      /* The plane's raycast is closed form: only rounding separates them. */
      assert_near(o.fz, expect, 1e-9 * expect);
      assert_near(o.force[2], expect, 1e-9 * expect);
      /* Fore-aft and side to side symmetric: no horizontal force, no moment. */
      assert_near(o.fx, 0, 1e-9 * expect);
      assert_near(o.fy, 0, 1e-9 * expect);
      assert_near(o.my, 0, 1e-9 * expect);
      assert_near(o.mx, 0, 1e-9 * expect);
      assert_true(o.flags & SKOG_TYRE_CONTACT);
    }
    skog_tyre_free(t);
  }
  skog_terrain_free(g);
}

static void load_deflection_is_monotone(void **state) {
  (void)state;
  skog_terrain *g = flat_plane(0.8);
  const tyre_key keys[2][1] = {{{"K_INTERRADIAL", 5000}}, {{"K_INTERRADIAL", 0}}};
  for (int v = 0; v < 2; v++) {
    skog_tyre *t = tyre_with(keys[v], 1);
    double r0 = param("UNLOADED_RADIUS"), prev = 0;
    for (int mm = 1; mm <= 150; mm++) {
      skog_wheel_state w = wheel_at(0, 0, r0 - 1e-3 * mm);
      double fz = press(t, g, &w).fz;
      if (!(fz > prev)) {
        print_error("Fz %.6g N at %d mm is not above %.6g N at %d mm\n", fz, mm, prev, mm - 1);
        fail();
      }
      prev = fz;
    }
    skog_tyre_free(t);
  }
  skog_terrain_free(g);
}

/* Fz with interradial stiffness k and no crown drop at centre deflection
 * delta, for the first build's literal (3)-(4) (model 0) or the ring (1). */
static double fz_model_at(int model, double elements, double discs, double k, double delta) {
  const tyre_key keys[] = {{"ELEMENTS", elements},  {"DISCS", discs},
                           {"K_INTERRADIAL", k},    {"SHOULDER_DROP", 0},
                           {"INTERRADIAL_MODEL", model}};
  skog_tyre *t = tyre_with(keys, 5);
  skog_terrain *g = flat_plane(0.8);
  skog_wheel_state w = wheel_at(0, 0, param("UNLOADED_RADIUS") - delta);
  double fz = press(t, g, &w).fz;
  skog_tyre_free(t);
  skog_terrain_free(g);
  return fz;
}

/* k = 0: the two models are the same independent springs. */
static double fz_at(double elements, double discs, double k, double delta) {
  return fz_model_at(1, elements, discs, k, delta);
}

static void fz_converges_with_the_element_count(void **state) {
  (void)state;
  /* §4: k1, k2 rescaled by N_ref/N keep each element's share of the load,
   * so the flat-ground curve converges as N grows (k = 0 here). Measured
   * (docs/model.md): 144 vs 288 within 0.28 %, 72 vs 1440 within 1.3 %,
   * at 2-15 cm. */
  double worst_fine = 0, worst_default = 0;
  for (int cm = 2; cm <= 15; cm++) {
    double delta = 0.01 * cm;
    double f72 = fz_at(72, 5, 0, delta), f144 = fz_at(144, 5, 0, delta);
    double f288 = fz_at(288, 5, 0, delta), f1440 = fz_at(1440, 5, 0, delta);
    worst_fine = fmax(worst_fine, fabs(f144 / f288 - 1));
    worst_default = fmax(worst_default, fabs(f72 / f1440 - 1));
  }
  print_message("k = 0: |Fz(144)/Fz(288) - 1| <= %.3f %%, |Fz(72)/Fz(1440) - 1| <= %.3f %%\n",
                100 * worst_fine, 100 * worst_default);
  assert_true(worst_fine <= 0.01);    /* the 1 % */
  assert_true(worst_default <= 0.03); /* "a few per cent": 3 % */
}

static void fz_is_the_same_for_3_and_5_discs(void **state) {
  (void)state;
  /* Without crown drop every disc deflects alike, and k1, k2 rescaled by
   * n_ref/n_d keep the total: 3 and 5 discs must agree (1 % allowed). */
  double worst = 0;
  for (int cm = 1; cm <= 15; cm++) {
    double delta = 0.01 * cm;
    worst = fmax(worst, fabs(fz_at(72, 3, 0, delta) / fz_at(72, 5, 0, delta) - 1));
    worst = fmax(worst, fabs(fz_at(72, 1, 0, delta) / fz_at(72, 5, 0, delta) - 1));
  }
  print_message("|Fz(3 or 1 discs)/Fz(5 discs) - 1| <= %.2g\n", worst);
  assert_true(worst <= 0.01);
}

/* The continuum limit (N -> infinity) of the interradial share of Fz on
 * flat ground, for one disc of radius r0 at centre height h, no crown drop.
 * With k rescaled as N (§4) the interior terms k (2 d_i - d_i-1 - d_i+1)
 * become -T d''(phi) per element spacing and the end terms (3)-(4) a point
 * force -T |d'(phi_e)| on the end element, T = 2 pi k / N_ref. Clamped at
 * zero (the ground never pulls) the end terms vanish, so what is added to
 * the vertical force is -T times the integral of d'' cos(phi) over the
 * contact, which for d = r0 - h / cos(phi) is 2 T h (2 tan(phi_e) - phi_e).
 * The radial part is (N_ref / 2 pi) times the integral of
 * (k1 d + k2 d^2) cos(phi). Returns the ratio of the two. */
static double interradial_limit(double r0, double k1, double k2, double k, double N_ref,
                                double h) {
  double pe = acos(h / r0), radial = 0;
  const int n = 20000; /* midpoint rule: far below the 1e-3 compared */
  for (int i = 0; i < n; i++) {
    double phi = -pe + (i + 0.5) * 2 * pe / n, d = r0 - h / cos(phi);
    radial += (k1 * d + k2 * d * d) * cos(phi) * 2 * pe / n;
  }
  radial *= N_ref / (2 * PI);
  double T = 2 * PI * k / N_ref;
  return 2 * T * h * (2 * tan(pe) - pe) / radial;
}

static void interradial_end_terms_converge_slowly(void **state) {
  (void)state;
  /* The first build's literal (3)-(4), INTERRADIAL_MODEL = 0: kept beside
   * the ring for the report's form (docs/model.md §4). */
  /* The interradial share of Fz on flat ground, e(N) = Fz(k)/Fz(0) - 1,
   * against N, beside its continuum limit (above). It rises from a few
   * tenths of a per cent at the default N = 72 towards the limit, which is
   * 3 (k/k1) (2 pi/N_ref)^2 / phi_e^2 of the load to first order: large for
   * a small contact. How fast: the table printed here and in
   * docs/model.md. Asserted: e(72) is below 2 % (measured 0.2-1.5 % at
   * 2-14 cm, without crown drop); e(N) approaches the limit from below,
   * within 15 % of it at N = 1440 and nearer than at N = 144. */
  const double Ns[] = {72, 144, 288, 576, 1440};
  const double r0 = param("UNLOADED_RADIUS"), k = param("K_INTERRADIAL");
  const double k1 = param("K1"), k2 = param("K2"), N_ref = param("REFERENCE_ELEMENTS");
  for (int cm = 2; cm <= 14; cm += 2) {
    double delta = 0.01 * cm, e[5];
    double limit = interradial_limit(r0, k1, k2, k, N_ref, r0 - delta);
    char line[256];
    int at = snprintf(line, sizeof line, "delta %2d cm:", cm);
    for (int m = 0; m < 5; m++) {
      e[m] = fz_model_at(0, Ns[m], 5, k, delta) / fz_at(Ns[m], 5, 0, delta) - 1;
      at += snprintf(line + at, sizeof line - (size_t)at, " N=%4.0f %6.2f%%", Ns[m], 100 * e[m]);
    }
    print_message("%s  limit %6.2f%%\n", line, 100 * limit);
    assert_true(e[0] >= 0 && e[0] < 0.02);
    assert_true(e[4] <= limit * 1.02);
    assert_true(fabs(e[4] - limit) <= 0.15 * limit);
    assert_true(fabs(e[4] - limit) < fabs(e[1] - limit));
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fz_equals_the_sum_over_elements),
      cmocka_unit_test(load_deflection_is_monotone),
      cmocka_unit_test(fz_converges_with_the_element_count),
      cmocka_unit_test(fz_is_the_same_for_3_and_5_discs),
      cmocka_unit_test(interradial_end_terms_converge_slowly),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
