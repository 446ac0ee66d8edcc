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
 * previous step's set is the warm start. */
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

/* A * integral of sigma from 0 to Z: the soil's share of the energy. */
static double soil_energy(const sk_soil_law *s, double Z) {
  if (!(Z > s->z_p)) return 0;
  const double np1 = s->n + 1;
  if (Z < s->z_max) return s->area * 0.5 * s->k_u * (Z - s->z_p) * (Z - s->z_p);
  double reload = 0.5 * s->k_u * (s->z_max - s->z_p) * (s->z_max - s->z_p);
  return s->area * (reload + s->K * (pow(Z, np1) - pow(s->z_max, np1)) / np1);
}

static inline double spring(double k1, double k2, double d) { return k1 * d + k2 * d * fabs(d); }

/* The element's residual: the ring's force on its tip less the ground's
 * (soil) push; zero at equilibrium for a free element. */
static inline double residual(const sk_ring_problem *pb, const double *d, int i) {
  const int n = pb->n;
  const int im = i == 0 ? n - 1 : i - 1, ip = i == n - 1 ? 0 : i + 1;
  double r = spring(pb->k1, pb->k2, d[i]) + pb->k * (2 * d[i] - d[im] - d[ip]);
  if (pb->soil && pb->soil[i]) {
    double ds;
    r -= pb->soil[i]->area * sk_soil_pressure(pb->soil[i], pb->g[i] - d[i], &ds);
  }
  return r;
}

static double energy(const sk_ring_problem *pb, const double *d) {
  const int n = pb->n;
  double e = 0;
  for (int i = 0; i < n; i++) {
    const int ip = i == n - 1 ? 0 : i + 1;
    double a = fabs(d[i]), diff = d[ip] - d[i];
    e += 0.5 * pb->k1 * a * a + pb->k2 * a * a * a / 3.0 + 0.5 * pb->k * diff * diff;
    if (pb->soil && pb->soil[i]) e += soil_energy(pb->soil[i], pb->g[i] - d[i]);
  }
  return e;
}

/* Solves the tridiagonal system with diagonal b, off-diagonals -k between
 * ring neighbours, right side r, in place into r; rows with pinned[i] are
 * the identity with zero right side. w is scratch of 3n. */
static void ring_linear_solve(int n, double k, const double *b, const unsigned char *pinned,
                              double *r, double *w) {
  int cut = -1;
  for (int i = 0; i < n && cut < 0; i++)
    if (pinned[i]) cut = i;
  double *cp = w, *dp = w + n;
  if (cut >= 0) {
    /* A chain starting after the pinned element `cut`: the Thomas
     * algorithm; a pinned row inside the chain cuts it again. The index
     * walks the ring from cut + 1 round to cut - 1 (no division). */
    r[cut] = 0;
    double prev_c = 0, prev_d = 0;
    int prev_pinned = 1;
    int i = cut;
    for (int m = 1; m < n; m++) {
      i = i == n - 1 ? 0 : i + 1;
      if (pinned[i]) {
        r[i] = 0;
        prev_c = 0, prev_d = 0, prev_pinned = 1;
        continue;
      }
      /* row: -k x_{i-1} + b_i x_i - k x_{i+1} = r_i, x_{i-1} = prev_d - prev_c x_i */
      const int ip = i == n - 1 ? 0 : i + 1;
      const double inv = 1.0 / (prev_pinned ? b[i] : b[i] + k * prev_c); /* one division */
      const double c = pinned[ip] ? 0 : -k * inv;
      const double dd = (prev_pinned ? r[i] : r[i] + k * prev_d) * inv;
      cp[i] = c, dp[i] = dd;
      prev_c = c, prev_d = dd, prev_pinned = 0;
    }
    /* Back substitution towards the cut (i is now cut - 1). */
    double next = 0;
    for (int m = n - 1; m >= 1; m--) {
      if (pinned[i]) {
        next = 0;
      } else {
        r[i] = dp[i] - cp[i] * next;
        next = r[i];
      }
      i = i == 0 ? n - 1 : i - 1;
    }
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

/* The free elements' residuals into rhs (negated, the Newton right side)
 * and the Jacobian's diagonal into diag; pinned rows are zero. Returns the
 * largest |residual|. */
static double residuals(const sk_ring_problem *pb, const double *d, const unsigned char *pinned,
                        double *rhs, double *diag) {
  const int n = pb->n;
  const double k1 = pb->k1, k2 = pb->k2, k = pb->k;
  double worst = 0;
  for (int i = 0; i < n; i++) {
    const double di = d[i], dm = d[i == 0 ? n - 1 : i - 1], dp = d[i == n - 1 ? 0 : i + 1];
    const double a = fabs(di);
    const double r = k1 * di + k2 * di * a + k * (2 * di - dm - dp);
    const double free_row = pinned[i] ? 0.0 : 1.0;
    rhs[i] = -r * free_row;
    diag[i] = pinned[i] ? 1.0 : k1 + 2 * k2 * a + 2 * k;
    const double ar = fabs(r) * free_row;
    worst = ar > worst ? ar : worst;
  }
  if (pb->soil) {
    /* The soil's push on its free elements (§16), and its slope. */
    worst = 0;
    for (int i = 0; i < n; i++) {
      if (pinned[i]) continue;
      if (pb->soil[i]) {
        double ds;
        rhs[i] += pb->soil[i]->area * sk_soil_pressure(pb->soil[i], pb->g[i] - d[i], &ds);
        diag[i] += pb->soil[i]->area * ds;
      }
      worst = fabs(rhs[i]) > worst ? fabs(rhs[i]) : worst;
    }
  }
  return worst;
}

/* Newton's method on the free elements with the pinned ones held, until
 * every residual is within tol. A full step is taken when it lowers the
 * largest residual; otherwise the step is halved until the energy falls.
 * Returns the steps taken, or -1 if the budget ran out; work then holds
 * the residuals' Newton right side (n) and the Jacobian's diagonal (n) at
 * the final d, for the polishing step. */
static int newton(const sk_ring_problem *pb, double *d, const unsigned char *pinned,
                  double *work, int budget, double tol, double *worst_out) {
  const int n = pb->n;
  double *rhs = work, *diag = work + n, *trial = work + 2 * n, *scratch = work + 3 * n;
  double *rhs_t = work + 6 * n, *diag_t = work + 7 * n;
  double worst = residuals(pb, d, pinned, rhs, diag);
  int steps = 0;
  while (worst > tol) {
    if (steps == budget) return -1;
    steps++;
    ring_linear_solve(n, pb->k, diag, pinned, rhs, scratch);
    for (int i = 0; i < n; i++) trial[i] = d[i] + rhs[i];
    double worst_t = residuals(pb, trial, pinned, rhs_t, diag_t);
    if (!(worst_t < worst) && !(worst_t <= tol)) {
      /* Backtrack on the energy, which a Newton step of a convex problem
       * lowers when short enough; near the answer its fall is below its
       * rounding, which is allowed. */
      double e0 = energy(pb, d), t = 1;
      double slack = 64 * DBL_EPSILON * (fabs(e0) + 1e-300) * n;
      for (int ls = 0; ls < 40; ls++) {
        t *= 0.5;
        for (int i = 0; i < n; i++) trial[i] = d[i] + t * rhs[i];
        if (energy(pb, trial) <= e0 + slack) break;
      }
      worst_t = residuals(pb, trial, pinned, rhs_t, diag_t);
    }
    memcpy(d, trial, (size_t)n * sizeof *d);
    memcpy(rhs, rhs_t, (size_t)n * sizeof *rhs);
    memcpy(diag, diag_t, (size_t)n * sizeof *diag);
    worst = worst_t;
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
    for (int i = 0; i < n; i++) {
      if (pinned[i]) {
        /* The ground force must push: release a pull. */
        if (residual(pb, d, i) < -tol) pinned[i] = 0, changed = 1;
      } else if (d[i] < lb[i]) {
        pinned[i] = 1, d[i] = lb[i], changed = 1;
      }
    }
    if (!changed) break;
  }
  if (st) st->active_set_passes += passes + 1, st->solves++;
  if (passes == pb->max_passes) return SKOG_ENOCONV;
  /* The set has settled and Newton's last residuals are those of d: one
   * step more, which quadratic convergence takes to rounding, so that the
   * answer does not depend on the warm start (a host's integrator
   * differentiates the force by the hub's state). Not needed when the
   * residual is already a millionth of the tolerance (a warm start
   * polished the step before, on ground that has not changed). */
  if (worst > 1e-6 * tol) {
    double *rhs = nwork, *diag = nwork + n;
    ring_linear_solve(n, pb->k, diag, pinned, rhs, nwork + 3 * n);
    for (int i = 0; i < n; i++) d[i] += rhs[i];
  }
  for (int i = 0; i < n; i++) {
    double total = 0;
    if (pinned[i]) {
      total = residual(pb, d, i); /* the ring's push less the soil's */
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
    if (!isfinite(d[i]) || !isfinite(p[i])) return SKOG_ENOCONV;
  }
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
    int any_soil = 0;
    for (int i = 0; i < ne; i++) gap[i] = -INFINITY;
    for (int m = 0; m < dr->count; m++) {
      gap[cs[m].index] = cs[m].g;
      any_soil |= cs[m].soil;
    }
    if (any_soil) {
      for (int i = 0; i < ne; i++) t->ring_soil[i] = NULL;
      for (int m = 0; m < dr->count; m++)
        if (cs[m].soil) t->ring_soil[cs[m].index] = &cs[m].law;
    }
    pb.g = gap;
    pb.soil = any_soil ? t->ring_soil : NULL;
    int rc = sk_ring_solve(&pb, d, p, pinned, t->ring_work, &t->ring_stats);
    if (rc != SKOG_OK) return rc;
    for (int i = 0; i < ne; i++) defl[i] = d[i];
    /* In contact: the ground pushes (§4); the others are free, deflected
     * or not, and leave the list. The order stays that of the search. */
    for (int m = 0; m < dr->count; m++) {
      sk_contact c = cs[m];
      const int e = j * ne + c.index;
      t->contact_of[e] = -1;
      if (!(p[c.index] > 0)) continue;
      c.d = d[c.index];
      c.p = p[c.index];
      c.z = c.soil ? c.g - c.d : 0;
      t->contact[kept] = c;
      t->contact_of[e] = kept++;
    }
    dr->first = first;
    dr->count = kept - first;
  }
  t->ncontact = kept;
  return SKOG_OK;
}
