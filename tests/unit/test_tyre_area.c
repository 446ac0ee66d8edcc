/* Contact areas (§11): the super-ellipse's closed form and its limits, the
 * element-count area against it on flat ground, and the mean pressure. */
#include "test_tyre_util.h"

#define PI 3.14159265358979323846

static void superellipse_closed_form(void **state) {
  (void)state;
  const double a = 0.31, b = 0.27;
  assert_near(sk_superellipse_area(a, b, 2), PI * a * b, 1e-15 * a * b); /* the ellipse */
  assert_near(sk_superellipse_area(a, b, 1), 2 * a * b, 1e-15 * a * b); /* the diamond */
  /* Growing n fills the rectangle 4ab from below; 1 - A/4ab falls as
   * (pi^2/6)(2/n^2)... so at n = 1e4 it is ~3e-8. */
  double prev = 0;
  for (double n = 1.5; n <= 1e4; n *= 1.5) {
    double A = sk_superellipse_area(a, b, n);
    assert_true(A > prev && A < 4 * a * b);
    prev = A;
  }
  assert_near(sk_superellipse_area(a, b, 1e4), 4 * a * b, 1e-7 * a * b);
  assert_near(sk_superellipse_area(a, b, 1e9), 4 * a * b, 1e-12 * a * b); /* lgamma: no overflow */
  /* Against a direct quadrature of the first quadrant, 4 b (1 - (x/a)^n)^(1/n). */
  for (double n = 1.2; n < 12; n += 1.7) {
    double q = 0;
    const int m = 200000;
    for (int i = 0; i < m; i++) {
      double x = (i + 0.5) * a / m;
      q += 4 * b * pow(1 - pow(x / a, n), 1 / n) * a / m;
    }
    assert_near(sk_superellipse_area(a, b, n), q, 1e-5 * q);
  }
  assert_near(sk_superellipse_area(0, b, 2), 0, 0);
}

static void tyre_reports_the_superellipse(void **state) {
  (void)state;
  const tyre_key keys[] = {{"SUPERELLIPSE_N", 2}};
  skog_tyre *t = tyre_with(keys, 1);
  skog_terrain *g = flat_plane(0.8);
  const double r0 = param("UNLOADED_RADIUS"), b = param("CONTACT_HALF_WIDTH");
  for (double delta = 0.01; delta < 0.15; delta += 0.02) {
    skog_wheel_state w = wheel_at(0, 0, r0 - delta);
    skog_tyre_output o = press(t, g, &w);
    double a = sqrt(r0 * r0 - (r0 - delta) * (r0 - delta));
    assert_near(o.deflection, delta, 1e-12);
    assert_near(o.area_superellipse, PI * a * b, 1e-12);
  }
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void element_count_area_on_flat_ground(void **state) {
  (void)state;
  /* Without crown drop every disc's contact spans phi_c = acos(1 - delta/r0)
   * either side of straight down, and the count of elements within it is
   * 2 phi_c / dphi to within one element. The element-count area (shoulders
   * half, A_e = r0 dphi W/n_d) is then W_eff r0 (2 phi_c +- dphi), with
   * W_eff = W (n_d - 1)/n_d; the super-ellipse is 2 a 2 b G, a = r0 sin(phi_c),
   * G = G(1+1/n)^2/G(1+2/n). Choosing b so that 2 b G = W_eff (the width
   * is a fitted parameter, not a discretisation), the two differ only along
   * the length, by at most
   *   W_eff r0 (dphi + 2 (phi_c - sin phi_c)):
   * one element spacing, plus arc against chord. */
  const double r0 = param("UNLOADED_RADIUS"), W = param("WIDTH"), n = param("SUPERELLIPSE_N");
  const int nd = 5, ne = 72;
  const double W_eff = W * (nd - 1) / nd, G = sk_superellipse_area(1, 1, n) / 4;
  /* The geometric count (40)-(42) of the elements whose rays reach the
   * ground: the literal model keeps them all in contact; the ring lets the
   * outermost lift (test_tyre_ring_tyre.c). */
  const tyre_key keys[] = {{"SHOULDER_DROP", 0}, {"CONTACT_HALF_WIDTH", W_eff / (2 * G)},
                           {"ELEMENT_AREA", 0}, {"INTERRADIAL_MODEL", 0}};
  skog_tyre *t = tyre_with(keys, 4);
  skog_terrain *g = flat_plane(0.8);
  const double dphi = 2 * PI / ne;
  double worst = 0;
  for (int mm = 5; mm <= 150; mm++) {
    double delta = 1e-3 * mm;
    skog_wheel_state w = wheel_at(0, 0, r0 - delta);
    skog_tyre_output o = press(t, g, &w);
    double phic = acos(1 - delta / r0);
    double bound = W_eff * r0 * (dphi + 2 * (phic - sin(phic)));
    double diff = fabs(o.area_elements - o.area_superellipse);
    assert_true(diff <= bound);
    worst = fmax(worst, diff / bound);
    /* Mean pressure is Fz over the element-count area. */
    assert_near(o.mean_pressure, o.fz / o.area_elements, 1e-9 * o.mean_pressure);
  }
  print_message("element-count vs super-ellipse area: at most %.0f %% of the bound\n", 100 * worst);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

static void shoulders_count_half(void **state) {
  (void)state;
  /* A disc count of 1 counts full areas; with 5 discs the two outermost
   * count half: a flat contact of m elements per disc gives 4 m A_e. */
  skog_terrain *g = flat_plane(0.8);
  const double r0 = param("UNLOADED_RADIUS"), W = param("WIDTH");
  const double Ae = 2 * PI * r0 / 72 * W / 5;
  const tyre_key five[] = {{"SHOULDER_DROP", 0}, {"ELEMENT_AREA", 0}};
  skog_tyre *t = tyre_with(five, 2);
  skog_wheel_state w = wheel_at(0, 0, r0 - 0.05);
  skog_tyre_output o = press(t, g, &w);
  assert_int_equal(o.elements_in_contact % 5, 0);
  assert_near(o.area_elements, 4.0 * (o.elements_in_contact / 5) * Ae, 1e-12);
  skog_tyre_free(t);
  const tyre_key one[] = {{"SHOULDER_DROP", 0}, {"ELEMENT_AREA", 0}, {"DISCS", 1}};
  t = tyre_with(one, 3);
  o = press(t, g, &w);
  assert_near(o.area_elements, o.elements_in_contact * (2 * PI * r0 / 72 * W), 1e-12);
  skog_tyre_free(t);
  /* ELEMENT_AREA given: that per element (at the reference counts). */
  const tyre_key given[] = {{"SHOULDER_DROP", 0}, {"ELEMENT_AREA", 0.01}};
  t = tyre_with(given, 2);
  o = press(t, g, &w);
  assert_near(o.area_elements, 4.0 * (o.elements_in_contact / 5) * 0.01, 1e-12);
  /* No contact: no area, no pressure. */
  skog_wheel_state up = wheel_at(0, 0, r0 + 0.01);
  o = press(t, g, &up);
  assert_near(o.area_elements, 0, 0);
  assert_near(o.area_superellipse, 0, 0);
  assert_near(o.mean_pressure, 0, 0);
  skog_tyre_free(t);
  skog_terrain_free(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(superellipse_closed_form),
      cmocka_unit_test(tyre_reports_the_superellipse),
      cmocka_unit_test(element_count_area_on_flat_ground),
      cmocka_unit_test(shoulders_count_half),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
