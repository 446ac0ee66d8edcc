/* The radial–interradial ring of one disc (model.md §4, revised): the
 * deflections d_i that minimise
 *
 *   E(d) = sum_i [k1 d_i^2/2 + k2 |d_i|^3/3] + (k/2) sum_i (d_{i+1} - d_i)^2
 *          + sum_i Phi_i(g_i - d_i)
 *
 * subject to d_i >= lb_i, where the ground under element i is rigid
 * (Phi = 0, lb = g_i), a soil in series (§16: Phi' = A sigma(Z) at the
 * sinkage Z = g_i - d_i, lb = g_i - D), or absent (no constraint).
 *
 * The method is a primal-dual active set: the elements pinned at their
 * bound are held there, the others are solved by Newton's method (each
 * step one tridiagonal solve, the ring cut at a pinned element, or
 * Sherman–Morrison when none is), and the set is updated from the signs of
 * the pinned elements' ground forces and the free ones' violations. The
 * ring's matrix is an M-matrix, so the set settles in a few passes; the
 * previous step's set is the warm start.
 *
 * The tyre's discs solve only a window of the ring (sk_ring_contacts): far
 * from the ground the free deflections decay like rho^m, and once they are
 * small enough that k2's term is below the tolerance, the rest of the ring
 * is a linear free stretch whose answer is known in closed form. The
 * window is then an open chain whose two ends continue into those tails
 * (each end's missing neighbour is rho times the end), and the tails are
 * filled in afterwards. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "tyre_internal.h"

double sk_soil_pressure(const sk_soil_law *s, double Z, double *dsigma) {
  if (!(Z > s->z_p)) {
    *dsigma = 0;
    return 0;
  }
  if (Z < s->z_max) {
    *dsigma = s->k_u;
    return s->k_u * (Z - s->z_p);
  }
  /* Virgin loading. At Z -> 0 with n < 1 Bekker's slope is unbounded and
   * stalls Newton's method: the soil (soil_node.c) gives virgin ground a
   * linear toe below 0.1 mm, as an unloading line from z_max = 0.1 mm. */
  double sigma = s->K * pow(Z, s->n);
  double slope = s->n * sigma / Z;
  *dsigma = isfinite(slope) ? slope : s->K;
  return sigma;
}

/* A * integral of sigma from 0 to Z: the soil's share of the energy, with
 * sigma = sk_soil_pressure(s, Z): on the virgin curve K Z^(n+1) is Z sigma
 * and K z_max^(n+1) is z_max p_max, so no power is taken. */
static double soil_energy(const sk_soil_law *s, double Z, double sigma) {
  if (!(Z > s->z_p)) return 0;
  if (Z < s->z_max) return s->area * 0.5 * s->k_u * (Z - s->z_p) * (Z - s->z_p);
  double reload = 0.5 * s->k_u * (s->z_max - s->z_p) * (s->z_max - s->z_p);
  return s->area * (reload + (Z * sigma - s->z_max * s->p_max) / (s->n + 1));
}

static inline double spring(double k1, double k2, double d) { return k1 * d + k2 * d * fabs(d); }

/* The element's residual: the ring's force on its tip less the ground's
 * (soil) push; zero at equilibrium for a free element. */
static inline double residual(const sk_ring_problem *pb, const double *d, int i) {
  const int n = pb->n;
  const double dm = i > 0 ? d[i - 1] : pb->chain ? pb->rho * d[0] : d[n - 1];
  const double dp = i < n - 1 ? d[i + 1] : pb->chain ? pb->rho * d[n - 1] : d[0];
  double r = spring(pb->k1, pb->k2, d[i]) + pb->k * (2 * d[i] - dm - dp);
  if (pb->soil && pb->soil[i]) {
    double ds;
    r -= pb->soil[i]->area * sk_soil_pressure(pb->soil[i], pb->g[i] - d[i], &ds);
  }
  return r;
}

/* The ring's elastic energy (springs and neighbours, a chain's tails too);
 * the soil's is summed apart, in the order residuals() sums it. */
static double elastic_energy(const sk_ring_problem *pb, const double *d) {
  const int n = pb->n;
  double e = 0;
  for (int i = 0; i < n; i++) {
    double a = fabs(d[i]);
    e += 0.5 * pb->k1 * a * a + pb->k2 * a * a * a / 3.0;
    if (i < n - 1 || !pb->chain) {
      double diff = d[i == n - 1 ? 0 : i + 1] - d[i];
      e += 0.5 * pb->k * diff * diff;
    }
  }
  /* A chain's tails: a linear free stretch from an end at d holds
   * k (1 - rho) d^2 / 2 (its gradient is the ghost neighbour's pull). */
  if (pb->chain) e += 0.5 * pb->k * (1 - pb->rho) * (d[0] * d[0] + d[n - 1] * d[n - 1]);
  return e;
}

/* E(d): what residuals() gives in *energy, to the bit. */
static double energy(const sk_ring_problem *pb, const double *d) {
  double e = elastic_energy(pb, d), es = 0;
  if (pb->soil)
    for (int i = 0; i < pb->n; i++)
      if (pb->soil[i]) {
        double ds, Z = pb->g[i] - d[i];
        es += soil_energy(pb->soil[i], Z, sk_soil_pressure(pb->soil[i], Z, &ds));
      }
  return e + es;
}

/* The Thomas algorithm along len rows of the ring from row `start` on
 * (wrapping round), as an open chain: no neighbour before its first row or
 * after its last. Diagonal b, off-diagonals -k, right side r, solved in
 * place into r; a pinned row is the identity with zero right side and
 * cuts the chain again. w is scratch of 2n. */
static void chain_solve(int n, int start, int len, double k, const double *b,
                        const unsigned char *pinned, double *r, double *w) {
  double *cp = w, *dp = w + n;
  double prev_c = 0, prev_d = 0;
  int prev_pinned = 1;
  int i = start;
  for (int m = 0; m < len; m++, i = i == n - 1 ? 0 : i + 1) {
    if (pinned[i]) {
      r[i] = 0;
      prev_c = 0, prev_d = 0, prev_pinned = 1;
      continue;
    }
    /* row: -k x_{i-1} + b_i x_i - k x_{i+1} = r_i, x_{i-1} = prev_d - prev_c x_i */
    const int ip = i == n - 1 ? 0 : i + 1;
    const double inv = 1.0 / (prev_pinned ? b[i] : b[i] + k * prev_c); /* one division */
    const double c = m == len - 1 || pinned[ip] ? 0 : -k * inv;
    const double dd = (prev_pinned ? r[i] : r[i] + k * prev_d) * inv;
    cp[i] = c, dp[i] = dd;
    prev_c = c, prev_d = dd, prev_pinned = 0;
  }
  /* Back substitution (i is now one past the last row). */
  double next = 0;
  for (int m = len - 1; m >= 0; m--) {
    i = i == 0 ? n - 1 : i - 1;
    if (pinned[i]) {
      next = 0;
    } else {
      r[i] = dp[i] - cp[i] * next;
      next = r[i];
    }
  }
}

/* Solves the tridiagonal system with diagonal b, off-diagonals -k between
 * ring neighbours, right side r, in place into r; rows with pinned[i] are
 * the identity with zero right side. w is scratch of 3n. */
static void ring_linear_solve(int n, double k, const double *b, const unsigned char *pinned,
                              double *r, double *w) {
  int cut = -1;
  for (int i = 0; i < n && cut < 0; i++)
    if (pinned[i]) cut = i;
  double *cp = w;
  if (cut >= 0) {
    /* A chain from after the pinned element `cut` round to before it. */
    r[cut] = 0;
    chain_solve(n, cut == n - 1 ? 0 : cut + 1, n - 1, k, b, pinned, r, w);
    return;
  }
  /* No pinned element: a cyclic system, A = T + u v^T with T tridiagonal
   * (Sherman–Morrison, as in Numerical Recipes' cyclic). */
  if (n == 1) {
    r[0] /= b[0]; /* the ring of one: its neighbour terms cancel */
    return;
  }
  double *z = w + 2 * n;
  const double alpha = -k, beta = -k; /* A[n-1][0], A[0][n-1] */
  const double gamma = -b[0];
  double bb0 = b[0] - gamma, bbn = b[n - 1] - alpha * beta / gamma;
  /* T x = r and T z = u, u = (gamma, 0, ..., alpha). */
  for (int pass = 0; pass < 2; pass++) {
    double *x = pass == 0 ? r : z;
    if (pass == 1) {
      for (int i = 0; i < n; i++) z[i] = 0;
      z[0] = gamma, z[n - 1] = alpha;
    }
    double denom = bb0;
    cp[0] = 0;
    x[0] /= denom;
    for (int i = 1; i < n; i++) {
      double bi = i == n - 1 ? bbn : b[i];
      cp[i] = -k / denom;
      denom = bi - (-k) * cp[i];
      x[i] = (x[i] - (-k) * x[i - 1]) / denom;
    }
    for (int i = n - 2; i >= 0; i--) x[i] -= cp[i + 1] * x[i + 1];
  }
  double fact = (r[0] + beta * r[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  for (int i = 0; i < n; i++) r[i] -= fact * z[i];
}

static void linear_solve(const sk_ring_problem *pb, const double *b, const unsigned char *pinned,
                         double *r, double *w) {
  if (pb->chain)
    chain_solve(pb->n, 0, pb->n, pb->k, b, pinned, r, w);
  else
    ring_linear_solve(pb->n, pb->k, b, pinned, r, w);
}

/* Every element's residual into rhs (negated, the Newton right side; the
 * linear solves zero the pinned rows, whose residuals the active-set
 * update reads first) and the Jacobian's diagonal into diag (1 on pinned
 * rows). Returns the largest |residual| of a free element. On soil also
 * E(d) into *e (from the pressures found here: energy() to the bit). */
static double residuals(const sk_ring_problem *pb, const double *d, const unsigned char *pinned,
                        double *rhs, double *diag, double *e) {
  const int n = pb->n;
  const double k1 = pb->k1, k2 = pb->k2, k = pb->k;
  /* The neighbours beyond the ends: the ring's own, or a chain's tails. */
  const double before = pb->chain ? pb->rho * d[0] : d[n - 1];
  const double after = pb->chain ? pb->rho * d[n - 1] : d[0];
  double worst = 0;
  for (int i = 0; i < n; i++) {
    const double di = d[i], dm = i == 0 ? before : d[i - 1], dp = i == n - 1 ? after : d[i + 1];
    const double a = fabs(di);
    const double r = k1 * di + k2 * di * a + k * (2 * di - dm - dp);
    const double free_row = pinned[i] ? 0.0 : 1.0;
    rhs[i] = -r;
    diag[i] = pinned[i] ? 1.0 : k1 + 2 * k2 * a + 2 * k;
    const double ar = fabs(r) * free_row;
    worst = ar > worst ? ar : worst;
  }
  if (pb->chain) {
    if (!pinned[0]) diag[0] -= k * pb->rho;
    if (!pinned[n - 1]) diag[n - 1] -= k * pb->rho;
  }
  if (pb->soil) {
    /* The soil's push (§16), and on free elements its slope. */
    worst = 0;
    double es = 0;
    for (int i = 0; i < n; i++) {
      if (pb->soil[i]) {
        double ds, Z = pb->g[i] - d[i];
        const double sigma = sk_soil_pressure(pb->soil[i], Z, &ds);
        rhs[i] += pb->soil[i]->area * sigma;
        if (!pinned[i]) diag[i] += pb->soil[i]->area * ds;
        es += soil_energy(pb->soil[i], Z, sigma);
      }
      if (!pinned[i]) worst = fabs(rhs[i]) > worst ? fabs(rhs[i]) : worst;
    }
    *e = elastic_energy(pb, d) + es;
  }
  return worst;
}

/* Newton's method on the free elements with the pinned ones held, until
 * every residual is within tol. A full step is taken when it lowers the
 * largest residual (on soil, and the energy); otherwise the step is halved
 * until the energy falls.
 * Returns the steps taken, or -1 if the budget ran out; work then holds
 * the residuals' Newton right side (n) and the Jacobian's diagonal (n) at
 * the final d, for the polishing step. */
static int newton(const sk_ring_problem *pb, double *d, const unsigned char *pinned,
                  double *work, int budget, double tol, double *worst_out) {
  const int n = pb->n;
  double *rhs = work, *diag = work + n, *trial = work + 2 * n, *scratch = work + 3 * n;
  double *rhs_t = work + 6 * n, *diag_t = work + 7 * n;
  double e = 0, e_t = 0; /* on soil, E(d) and E(trial) */
  double worst = residuals(pb, d, pinned, rhs, diag, &e);
  int steps = 0;
  while (worst > tol) {
    if (steps == budget) return -1;
    steps++;
    linear_solve(pb, diag, pinned, rhs, scratch);
    for (int i = 0; i < n; i++) trial[i] = d[i] + rhs[i];
    double worst_t = residuals(pb, trial, pinned, rhs_t, diag_t, &e_t);
    /* On soil the law has kinks (lifted off below z_p, the reloading line,
     * the virgin curve): a full step that lowers the largest residual may
     * still raise the energy, and then the next step's halving can land
     * exactly where this one started, a cycle of two points for ever (an
     * element on the virgin curve and lifted off its rebounded surface,
     * sandy loam under a laden forwarder). There the energy must fall too. */
    int backtrack = !(worst_t < worst) && !(worst_t <= tol);
    double e0 = 0, slack = 0;
    if (backtrack || pb->soil) {
      e0 = pb->soil ? e : energy(pb, d);
      slack = 64 * DBL_EPSILON * (fabs(e0) + 1e-300) * n;
      if (pb->soil && e_t > e0 + slack) backtrack = 1;
    }
    if (backtrack) {
      /* Backtrack on the energy, which a Newton step of a convex problem
       * lowers when short enough; near the answer its fall is below its
       * rounding, which is allowed. */
      double t = 1;
      for (int ls = 0; ls < 40; ls++) {
        t *= 0.5;
        for (int i = 0; i < n; i++) trial[i] = d[i] + t * rhs[i];
        if (energy(pb, trial) <= e0 + slack) break;
      }
      worst_t = residuals(pb, trial, pinned, rhs_t, diag_t, &e_t);
    }
    memcpy(d, trial, (size_t)n * sizeof *d);
    memcpy(rhs, rhs_t, (size_t)n * sizeof *rhs);
    memcpy(diag, diag_t, (size_t)n * sizeof *diag);
    worst = worst_t;
    e = e_t;
  }
  *worst_out = worst;
  return steps;
}

int sk_ring_solve(const sk_ring_problem *pb, double *d, double *p, unsigned char *pinned,
                  double *work, sk_ring_stats *st) {
  const int n = pb->n;
  const double tol = pb->tol;
  /* The bound of each element, -INFINITY for none. */
  double *lb = work;
  double *nwork = work + n;
  int constrained = 0;
  for (int i = 0; i < n; i++) {
    double g = pb->g[i];
    if (!(g > -INFINITY)) {
      lb[i] = -INFINITY;
    } else if (pb->soil && pb->soil[i]) {
      lb[i] = g - pb->soil[i]->depth;
      constrained = 1;
    } else {
      lb[i] = g;
      constrained = 1;
    }
    if (!(lb[i] > -INFINITY)) pinned[i] = 0;
    if (pinned[i]) d[i] = lb[i];
  }
  if (!constrained) {
    /* Nothing touches: the ring is at rest. */
    for (int i = 0; i < n; i++) d[i] = p[i] = pinned[i] = 0;
    return SKOG_OK;
  }
  /* A warm start may leave free elements below their bounds; the first
   * pass pins them. A free element below its bound by any amount is pinned
   * (a pinned one sits exactly on it), so that contact begins exactly where
   * the ground is. */
  int passes = 0;
  double worst = 0;
  for (; passes < pb->max_passes; passes++) {
    int used = newton(pb, d, pinned, nwork, pb->max_newton, tol, &worst);
    if (st) st->newton_steps += used < 0 ? pb->max_newton : used;
    if (used < 0) return SKOG_ENOCONV;
    int changed = 0;
    const double *rhs = nwork; /* Newton's last residuals, those of d */
    for (int i = 0; i < n; i++) {
      if (pinned[i]) {
        /* The ground force must push: release a pull. */
        if (-rhs[i] < -tol) pinned[i] = 0, changed = 1;
      } else if (d[i] < lb[i]) {
        pinned[i] = 1, d[i] = lb[i], changed = 1;
      }
    }
    if (!changed) break;
  }
  if (st) st->active_set_passes += passes + 1, st->solves++, st->elements += n;
  if (passes == pb->max_passes) return SKOG_ENOCONV;
  /* The set has settled and Newton's last residuals are those of d: one
   * step more, which quadratic convergence takes to rounding, so that the
   * answer does not depend on the warm start (a host's integrator
   * differentiates the force by the hub's state). Not needed when the
   * residual is already a millionth of the tolerance (a warm start
   * polished the step before, on ground that has not changed). */
  double *rhs = nwork;
  const int polish = worst > 1e-6 * tol;
  if (polish) {
    double *diag = nwork + n;
    linear_solve(pb, diag, pinned, rhs, nwork + 3 * n);
    for (int i = 0; i < n; i++) d[i] += rhs[i];
  }
  double check = 0;
  for (int i = 0; i < n; i++) {
    double total = 0;
    if (pinned[i]) {
      /* the ring's push less the soil's: Newton's last, unless polished */
      total = polish ? residual(pb, d, i) : -rhs[i];
      if (pb->soil && pb->soil[i]) {
        double ds;
        total += pb->soil[i]->area * sk_soil_pressure(pb->soil[i], pb->g[i] - d[i], &ds);
      }
    } else if (pb->soil && pb->soil[i]) {
      double ds;
      total = pb->soil[i]->area * sk_soil_pressure(pb->soil[i], pb->g[i] - d[i], &ds);
    }
    /* p_i: what the ground pushes with, the soil's and the bound's. */
    p[i] = total > 0 ? total : 0;
    check += d[i] + p[i]; /* a NaN or an infinity anywhere stays in the sum */
  }
  return isfinite(check) ? SKOG_OK : SKOG_ENOCONV;
}

/* --- a window of the ring -------------------------------------------------- */

double sk_ring_decay(double k1, double k) {
  if (!(k > 0)) return 0;
  if (!(k1 > 0)) return 1;
  const double b = (k1 + 2 * k) / k;
  return 2.0 / (b + sqrt(b * b - 4)); /* the smaller root, 1 / the larger: no cancellation */
}

/* The smallest arc of the ring that holds every constrained element:
 * the complement of the longest cyclic run without one. Its first element
 * in *start, its length returned (0: none constrained); in *bound the
 * largest g_i over it, which no deflection exceeds: an element the ground
 * pushes sits at d_i = g_i (rigid), or short of it (a soil pushes only
 * while Z = g_i - d_i > z_p >= 0, and its firm base holds d_i at
 * g_i - D), and a free one, pushed by nobody, deflects less than its
 * neighbours (the ring's maximum principle). */
static int constrained_arc(const sk_ring_problem *pb, int *start, double *bound) {
  const int n = pb->n;
  int first = -1, prev = -1, longest = -1, after = 0;
  double b = 0;
  for (int i = 0; i < n; i++) {
    const double g = pb->g[i];
    if (!(g > -INFINITY)) continue;
    const double a = fabs(g);
    b = a > b ? a : b;
    if (first < 0)
      first = i;
    else if (i - prev - 1 > longest)
      longest = i - prev - 1, after = i;
    prev = i;
  }
  if (first < 0) return 0;
  if (n - 1 - prev + first > longest) longest = n - 1 - prev + first, after = first;
  *start = after;
  *bound = b;
  return n - longest;
}

/* Copies len items of size `size` from the ring src, starting at item
 * `from`, into the contiguous dst (to_ring = 0), or back (to_ring = 1):
 * at most two pieces, the ring's end wrapping to its start. */
static void ring_copy(void *ring, void *flat, size_t size, int n, int from, int len, int to_ring) {
  const int first_piece = len < n - from ? len : n - from;
  char *r = ring, *f = flat;
  if (to_ring) {
    memcpy(r + (size_t)from * size, f, (size_t)first_piece * size);
    memcpy(r, f + (size_t)first_piece * size, (size_t)(len - first_piece) * size);
  } else {
    memcpy(f, r + (size_t)from * size, (size_t)first_piece * size);
    memcpy(f + (size_t)first_piece * size, r, (size_t)(len - first_piece) * size);
  }
}

int sk_ring_solve_window(const sk_ring_problem *pb, double tol_window, double *d, double *p,
                         unsigned char *pinned, double *work, unsigned char *wpinned,
                         const sk_soil_law **wsoil, sk_ring_stats *st) {
  const int n = pb->n;
  const double rho = sk_ring_decay(pb->k1, pb->k);
  int start = 0;
  double bound = 0;
  const int span = constrained_arc(pb, &start, &bound);
  const double log_rho = rho > 0 && rho < 1 ? log(rho) : -INFINITY;
  /* Beyond an end at e the tail is linear to k2 rho^2 e^2 (its first
   * element's residual): the end may be at most e_max. No free deflection
   * exceeds the largest bound, and it falls by rho an element past the
   * arc: the margin that reaches e_max, checked after the solve. */
  const double e_max = pb->k2 > 0 && rho > 0 ? sqrt(tol_window / pb->k2) / rho : INFINITY;
  /* Round the back, the two tails (L = n - w elements) meet: the
   * neighbour each end's solve takes as rho e is off by the other end's
   * e rho^L, a force k e rho^L. With k2 > 0 the window is good to
   * tol_window anyway, so L need only bring that force to a quarter of it
   * for the largest end the check after the solve admits, e_max. A linear
   * ring's window is exact: its tails are kept apart to rounding, rho^L
   * below 2^-60. */
  const double tail_force = pb->k * e_max, tail_tol = 0.25 * tol_window;
  int tail_min = 1;
  if (rho > 0 && log_rho > -INFINITY) {
    if (pb->k2 > 0)
      tail_min = tail_force > tail_tol ? (int)ceil(log(tail_tol / tail_force) / log_rho) : 1;
    else
      tail_min = (int)ceil(-60 * 0.69314718055994531 / log_rho);
  }
  if (span == 0 || !(rho < 1) || span + tail_min > n) return sk_ring_solve(pb, d, p, pinned, work, st);
  int margin = bound > e_max ? (int)ceil(log(e_max / bound) / log_rho) : 0;
  double *gw = work + 9 * n, *dw = work + 10 * n, *pw = work + 11 * n;
  sk_ring_problem sub = *pb;
  sub.chain = 1, sub.rho = rho, sub.g = gw, sub.soil = pb->soil ? wsoil : NULL;
  int w, first;
  for (;;) {
    w = span + 2 * margin;
    if (w + tail_min > n) return sk_ring_solve(pb, d, p, pinned, work, st);
    first = start - margin;
    if (first < 0) first += n;
    ring_copy((void *)pb->g, gw, sizeof *gw, n, first, w, 0);
    ring_copy(d, dw, sizeof *dw, n, first, w, 0);
    ring_copy(pinned, wpinned, sizeof *wpinned, n, first, w, 0);
    if (pb->soil) ring_copy((void *)pb->soil, wsoil, sizeof *wsoil, n, first, w, 0);
    sub.n = w;
    int rc = sk_ring_solve(&sub, dw, pw, wpinned, work, st);
    if (rc != SKOG_OK) return rc;
    const double e = fmax(fabs(dw[0]), fabs(dw[w - 1]));
    /* e <= e_max here, and L >= tail_min: the tails' meeting is within
     * tail_tol too */
    if (pb->k2 * rho * rho * e * e <= tol_window) break;
    margin += margin / 2 + 2; /* the guess was short (rare): wider */
  }
  ring_copy(d, dw, sizeof *dw, n, first, w, 1);
  ring_copy(p, pw, sizeof *pw, n, first, w, 1);
  ring_copy(pinned, wpinned, sizeof *wpinned, n, first, w, 1);
  /* The tails, the rest of the ring from the window's end round to its
   * start: the linear free stretch from each end, A rho^m + B rho^(L+1-m),
   * built in gw (free now), stopped where it falls below 1e-290 (no
   * subnormals). */
  const int tail = n - w, from = first + w < n ? first + w : first + w - n;
  double vb = dw[w - 1], va = dw[0];
  int m = 0;
  for (; m < tail && fabs(vb) >= 1e-290; m++) gw[m] = vb *= rho;
  for (; m < tail; m++) gw[m] = 0;
  for (m = tail - 1; m >= 0 && fabs(va) >= 1e-290; m--) gw[m] += va *= rho;
  ring_copy(d, gw, sizeof *gw, n, from, tail, 1);
  /* nothing pushes on the tails, nothing pins them: zeros in place */
  const int first_piece = tail < n - from ? tail : n - from;
  memset(p + from, 0, (size_t)first_piece * sizeof *p);
  memset(p, 0, (size_t)(tail - first_piece) * sizeof *p);
  memset(pinned + from, 0, (size_t)first_piece);
  memset(pinned, 0, (size_t)(tail - first_piece));
  return SKOG_OK;
}

/* --- the tyre's discs ------------------------------------------------------ */

int sk_ring_contacts(skog_tyre *t) {
  const int ne = t->ne;
  sk_ring_problem pb;
  pb.n = ne;
  pb.k1 = t->k1, pb.k2 = t->k2, pb.k = t->k;
  pb.tol = 1e-9 * (t->k1 + t->k) * t->p.unloaded_radius; /* §4 */
  pb.max_passes = SK_RING_MAX_PASSES, pb.max_newton = SK_RING_MAX_NEWTON;
  pb.chain = 0, pb.rho = 0;
  int kept = 0;
  for (int j = 0; j < t->nd; j++) {
    sk_disc_result *dr = &t->dres[j];
    double *gap = t->gap + (size_t)j * ne, *d = t->ring_d + (size_t)j * ne;
    double *p = t->ring_p + (size_t)j * ne, *defl = t->defl + (size_t)j * ne;
    unsigned char *pinned = t->pinned + (size_t)j * ne;
    sk_contact *cs = t->contact + dr->first;
    const int first = kept;
    if (dr->count == 0) {
      /* No ground under the disc: the ring is at rest. */
      for (int i = 0; i < ne; i++) d[i] = p[i] = defl[i] = 0, pinned[i] = 0;
      dr->first = first;
      continue;
    }
    /* gap is -INFINITY and ring_soil NULL between steps (tyre.c): only the
     * contacts are set, and put back after the solve. */
    int any_soil = 0;
    for (int m = 0; m < dr->count; m++) {
      gap[cs[m].index] = cs[m].g;
      if (cs[m].soil) t->ring_soil[cs[m].index] = &cs[m].law, any_soil = 1;
    }
    pb.g = gap;
    pb.soil = any_soil ? t->ring_soil : NULL;
    int rc = t->path == SK_TYRE_PATH_REFERENCE
                 ? sk_ring_solve(&pb, d, p, pinned, t->ring_work, &t->ring_stats)
                 : sk_ring_solve_window(&pb, SK_RING_WINDOW_TOL * pb.tol, d, p, pinned,
                                        t->ring_work, t->ring_window_pinned, t->ring_soil + ne,
                                        &t->ring_stats);
    for (int m = 0; m < dr->count; m++) {
      gap[cs[m].index] = -INFINITY;
      t->ring_soil[cs[m].index] = NULL;
    }
    if (rc != SKOG_OK) return rc;
    memcpy(defl, d, (size_t)ne * sizeof *d);
    /* In contact: the ground pushes (§4); the others are free, deflected
     * or not, and leave the list. The order stays that of the search. */
    for (int m = 0; m < dr->count; m++) {
      sk_contact *c = &cs[m];
      const int e = j * ne + c->index;
      t->contact_of[e] = -1;
      if (!(p[c->index] > 0)) continue;
      c->d = d[c->index];
      c->p = p[c->index];
      c->z = c->soil ? c->g - c->d : 0;
      /* kept never passes m: the list closes up in place */
      if (t->contact + kept != c) t->contact[kept] = *c;
      t->contact_of[e] = kept++;
    }
    dr->first = first;
    dr->count = kept - first;
  }
  t->ncontact = kept;
  return SKOG_OK;
}
