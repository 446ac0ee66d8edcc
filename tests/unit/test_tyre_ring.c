/* The ring solve of one disc (model.md §4, tyre_ring.c) against what §4
 * says it must satisfy: k = 0 is independent springs, with k2 = 0 a free
 * stretch follows A rho^m + B rho^-m, every solution meets the KKT
 * conditions, two warm starts give one answer, and a soil in series
 * balances the spring. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "tyre_internal.h"

#define N_MAX 1440

typedef struct {
  double g[N_MAX], d[N_MAX], p[N_MAX], work[12 * N_MAX];
  unsigned char pinned[N_MAX], wpinned[N_MAX];
  const sk_soil_law *wsoil[N_MAX];
  sk_ring_problem pb;
  sk_ring_stats st;
} ring;

static void ring_init(ring *r, int n, double k1, double k2, double k) {
  memset(r, 0, sizeof *r);
  for (int i = 0; i < n; i++) r->g[i] = -INFINITY;
  r->pb.n = n, r->pb.k1 = k1, r->pb.k2 = k2, r->pb.k = k;
  r->pb.g = r->g;
  r->pb.tol = 1e-9 * (k1 + k) * 0.7; /* §4: 1e-9 (k1 + k) r0 */
  r->pb.max_passes = 100, r->pb.max_newton = 50;
}

static int solve(ring *r) { return sk_ring_solve(&r->pb, r->d, r->p, r->pinned, r->work, NULL); }

/* The tyre's way: a window round the ground, the tails in closed form. */
static int solve_window(ring *r) {
  return sk_ring_solve_window(&r->pb, SK_RING_WINDOW_TOL * r->pb.tol, r->d, r->p, r->pinned,
                              r->work, r->wpinned, r->wsoil, &r->st);
}

/* Every condition of §4 (2), to the solver's tolerance. */
static void assert_kkt(const ring *r) {
  const sk_ring_problem *pb = &r->pb;
  const int n = pb->n;
  const double dtol = pb->tol / pb->k1;
  for (int i = 0; i < n; i++) {
    const int im = (i + n - 1) % n, ip = (i + 1) % n;
    double ring_force = pb->k1 * r->d[i] + pb->k2 * r->d[i] * fabs(r->d[i]) +
                        pb->k * (2 * r->d[i] - r->d[im] - r->d[ip]);
    assert_true(r->p[i] >= 0);
    assert_near(ring_force, r->p[i], pb->tol);             /* (2): p_i is the ring's force */
    if (pb->soil && pb->soil[i]) {
      /* a soil in series: d_i >= g_i - D, and the ground pushes with the soil */
      assert_true(r->d[i] >= r->g[i] - pb->soil[i]->depth - dtol);
      continue;
    }
    if (r->g[i] > -INFINITY) assert_true(r->d[i] >= r->g[i] - dtol); /* d_i >= g_i */
    if (r->p[i] > pb->tol) assert_near(r->d[i], r->g[i], dtol);     /* p_i (d_i - g_i) = 0 */
  }
}

/* k = 0: d_i = max(g_i, 0), p_i = f(d_i), exactly the independent springs. */
static void independent_springs(void **state) {
  (void)state;
  ring r;
  ring_init(&r, 72, 2.4e5, 1.1e6, 0);
  for (int i = 0; i < 72; i++)
    if (i < 8 || i > 66) r.g[i] = 0.04 * cos(i * 0.087) - 0.003 * (i % 3);
  assert_int_equal(solve(&r), SKOG_OK);
  for (int i = 0; i < 72; i++) {
    double d = r.g[i] > 0 ? r.g[i] : 0;
    assert_near(r.d[i], d, 1e-15);
    assert_near(r.p[i], 2.4e5 * d + 1.1e6 * d * d, 1e-12 * (1 + r.p[i]));
  }
}

/* k2 = 0, two contacts e and e + M: the free stretch between them is
 * A rho^m + B rho^-m with k rho^2 - (k1 + 2k) rho + k = 0, matching both
 * contacts' deflections; so is the stretch the other way round. */
static void free_stretch_closed_form(void **state) {
  (void)state;
  const int ns[] = {72, 288, 1152};
  for (size_t c = 0; c < sizeof ns / sizeof ns[0]; c++) {
    const int n = ns[c];
    const double k1 = 2.4e5 * 72 / n, k = 1.8e5 * n / 72; /* the default's rescaling */
    ring r;
    ring_init(&r, n, k1, 0, k);
    const int e0 = 3, M = n / 6;
    const double g0 = 0.05, g1 = 0.02;
    r.g[e0] = g0, r.g[e0 + M] = g1;
    ring rw = r;
    assert_int_equal(solve(&r), SKOG_OK);
    assert_kkt(&r);
    /* The window (k2 = 0: just the two contacts and the stretch between)
     * with the long stretch filled in as its tails: the same closed form. */
    assert_int_equal(solve_window(&rw), SKOG_OK);
    assert_true(rw.st.elements < n); /* a window, not the ring */
    assert_kkt(&rw);
    double worst_w = 0;
    for (int i = 0; i < n; i++) worst_w = fmax(worst_w, fabs(rw.d[i] - r.d[i]));
    assert_true(worst_w <= 1e-12 * g0);
    assert_true(r.pinned[e0] && r.pinned[e0 + M]);
    const double b = (k1 + 2 * k) / k, rho = 0.5 * (b - sqrt(b * b - 4));
    /* Both stretches: M steps one way, n - M the other. */
    for (int side = 0; side < 2; side++) {
      int len = side == 0 ? M : n - M, start = side == 0 ? e0 : e0 + M;
      double da = side == 0 ? g0 : g1, db = side == 0 ? g1 : g0;
      /* A + B = da, A q + B / q = db with q = rho^len, written with
       * powers of rho <= 1 only. */
      double q = pow(rho, len);
      double worst = 0;
      for (int m = 0; m <= len; m++) {
        double rm = pow(rho, m), rlm = pow(rho, len - m);
        double dm = (da * (rm - q * rlm) + db * (rlm - q * rm)) / (1 - q * q);
        int i = (start + m) % n;
        worst = fmax(worst, fabs(r.d[i] - dm));
      }
      if (worst > 1e-12 * g0) print_error("n %d side %d: worst %.3g\n", n, side, worst);
      assert_true(worst <= 1e-12 * g0);
    }
  }
}

/* Random grounds: the KKT conditions hold, and a cold start (nothing
 * pinned, d = 0) and a hot one (everything with ground pinned, d = g)
 * reach the same answer. */
static void kkt_and_warm_starts(void **state) {
  (void)state;
  srand(12345);
  for (int trial = 0; trial < 300; trial++) {
    const int n = 8 + rand() % 300;
    const double k1 = 1e4 + rand() % 300000, k2 = (rand() % 3) * 1e6, k = (rand() % 100) * 2e4;
    ring a, b;
    ring_init(&a, n, k1, k2, k);
    int span = 1 + rand() % (n / 2);
    for (int m = -span; m <= span; m++) {
      int i = (m + n) % n;
      if (rand() % 5 == 0) continue; /* a ray that finds no ground */
      a.g[i] = 0.06 * cos(m * 3.14159 / (2 * span + 2)) + 0.02 * ((rand() % 100) / 100.0 - 0.5);
    }
    b = a;
    for (int i = 0; i < n; i++)
      if (b.g[i] > -INFINITY) b.pinned[i] = 1, b.d[i] = b.g[i];
    assert_int_equal(solve(&a), SKOG_OK);
    assert_int_equal(solve(&b), SKOG_OK);
    assert_kkt(&a);
    assert_kkt(&b);
    /* Each meets its conditions to tol, so they differ by at most 2 tol
     * over the least curvature k1 in d, and by that times the stiffest
     * row (k1 + 4k) in p. */
    const double dd = 2 * a.pb.tol / k1;
    for (int i = 0; i < n; i++) {
      assert_near(a.d[i], b.d[i], dd);
      assert_near(a.p[i], b.p[i], dd * (k1 + 4 * k));
    }
  }
}

/* The tyre's windows against the whole ring, on the random grounds above
 * (with soils on some): the window's answer meets the conditions on the
 * whole ring, and is the ring's to 1e-2 tol / k1 in d (its tails' k2
 * share is below 1e-2 tol, SK_RING_WINDOW_TOL) and that times the
 * stiffest row in p. Most of them are solved as windows (the rest, where
 * the window would be most of the ring, as the ring). */
static void window_equals_ring(void **state) {
  (void)state;
  srand(777);
  const sk_soil_law law = {.K = 2e6, .n = 0.8, .k_u = 4e7, .depth = 0.3, .area = 0.012};
  int windows = 0, trials = 400;
  double worst = 0;
  for (int trial = 0; trial < trials; trial++) {
    const int n = 16 + rand() % 300;
    const double k1 = 1e4 + rand() % 300000, k2 = (rand() % 3) * 1e6;
    const double k = (rand() % 4 == 0 ? 0 : 1) * (0.2 + (rand() % 100) / 20.0) * k1;
    ring a, b;
    ring_init(&a, n, k1, k2, k);
    const sk_soil_law *soil[N_MAX] = {0};
    if (trial % 3 == 0) a.pb.soil = soil;
    int span = 1 + rand() % (n / 6 + 1), centre = rand() % n;
    for (int m = -span; m <= span; m++) {
      int i = ((centre + m) % n + n) % n;
      if (rand() % 5 == 0) continue; /* a ray that finds no ground */
      a.g[i] = 0.06 * cos(m * 3.14159 / (2 * span + 2)) + 0.02 * ((rand() % 100) / 100.0 - 0.5);
      if (a.pb.soil && rand() % 2) soil[i] = &law;
    }
    b = a;
    assert_int_equal(solve(&a), SKOG_OK);
    assert_int_equal(solve_window(&b), SKOG_OK);
    if (b.st.elements < n) windows++;
    assert_kkt(&b);
    const double dd = 1e-2 * a.pb.tol / k1;
    for (int i = 0; i < n; i++) {
      worst = fmax(worst, fabs(a.d[i] - b.d[i]) / dd);
      assert_near(a.d[i], b.d[i], dd);
      assert_near(a.p[i], b.p[i], dd * (k1 + 4 * k) + 1e-12 * a.p[i]);
      assert_int_equal(a.pinned[i], b.pinned[i]);
    }
  }
  print_message("windows: %d of %d grounds; worst |d_window - d_ring| %.3g of 1e-2 tol / k1\n",
                windows, trials, worst);
  assert_true(windows > trials / 2);
}

/* Summed over the ring the interradial terms cancel: sum p_i = sum f(d_i). */
static void interradial_sum_cancels(void **state) {
  (void)state;
  ring r;
  ring_init(&r, 144, 1.2e5, 5.5e5, 3.6e5);
  for (int m = -4; m <= 4; m++) r.g[(m + 144) % 144] = 0.03 + 0.002 * m;
  assert_int_equal(solve(&r), SKOG_OK);
  double sp = 0, sf = 0;
  for (int i = 0; i < 144; i++) {
    sp += r.p[i];
    sf += 1.2e5 * r.d[i] + 5.5e5 * r.d[i] * fabs(r.d[i]);
  }
  assert_near(sp, sf, 1e-9 * sf + 144 * r.pb.tol);
  /* Free neighbours carry load into the contact: more than the springs
   * in contact alone. */
  double contact_only = 0;
  for (int i = 0; i < 144; i++)
    if (r.p[i] > 0) contact_only += 1.2e5 * r.d[i] + 5.5e5 * r.d[i] * r.d[i];
  assert_true(sp > 1.05 * contact_only);
}

/* One element on a soil (k = 0): k1 d + k2 d^2 = A sigma(g - d), found by
 * bisection, on virgin soil, on reloading and at the firm base. */
static double bisect_soil(double k1, double k2, double g, const sk_soil_law *s) {
  double lo = g - s->depth, hi = g; /* d in [g - D, g] */
  if (lo < 0) lo = 0;
  double ds;
  if (k1 * lo + k2 * lo * lo >= s->area * sk_soil_pressure(s, g - lo, &ds)) return lo;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    double f = k1 * mid + k2 * mid * mid - s->area * sk_soil_pressure(s, g - mid, &ds);
    if (f < 0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static void soil_in_series(void **state) {
  (void)state;
  const sk_soil_law laws[] = {
      {.K = 5.2e5 / 0.3 + 1.5e6, .n = 1.1, .k_u = 8e7, .depth = 0.5, .area = 0.012},     /* virgin */
      {.K = 2e6, .n = 0.5, .k_u = 4e7, .z_p = 0.04, .z_max = 0.05, .p_max = 2e6 * sqrt(0.05),
       .depth = 0.5, .area = 0.012},                                                     /* reloading */
      {.K = 1e5, .n = 1.0, .k_u = 1e7, .depth = 0.02, .area = 0.012},                    /* the base */
  };
  for (size_t c = 0; c < sizeof laws / sizeof laws[0]; c++) {
    ring r;
    ring_init(&r, 36, 2.4e5, 1.1e6, 0);
    const sk_soil_law *soil[36] = {0};
    r.pb.soil = soil;
    r.g[0] = 0.09;
    soil[0] = &laws[c];
    assert_int_equal(solve(&r), SKOG_OK);
    double want = bisect_soil(2.4e5, 1.1e6, 0.09, &laws[c]);
    assert_near(r.d[0], want, 1e-9);
    double f = 2.4e5 * r.d[0] + 1.1e6 * r.d[0] * r.d[0];
    assert_near(r.p[0], f, 1e-6 * f + r.pb.tol);
    if (c == 2) assert_near(r.d[0], 0.09 - 0.02, 1e-12); /* on the base: Z = D */
  }
}

/* A budget too small to converge: SKOG_ENOCONV, never NaN or a crash. */
static void budget_exhausted(void **state) {
  (void)state;
  ring r;
  ring_init(&r, 72, 2.4e5, 1.1e6, 1.8e5);
  for (int m = -10; m <= 10; m++) r.g[(m + 72) % 72] = 0.05 + 0.01 * ((m * 7) % 3);
  r.pb.max_newton = 0;
  r.pb.tol = 0; /* nothing meets a zero tolerance in zero steps */
  assert_int_equal(solve(&r), SKOG_ENOCONV);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(independent_springs),   cmocka_unit_test(free_stretch_closed_form),
      cmocka_unit_test(kkt_and_warm_starts),   cmocka_unit_test(interradial_sum_cancels),
      cmocka_unit_test(soil_in_series),        cmocka_unit_test(budget_exhausted),
      cmocka_unit_test(window_equals_ring),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
