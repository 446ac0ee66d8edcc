/* Slip and friction (model.md §6-9): each disc's rolling radius (12), its
 * slip ratio and slip angle as relaxed states, the longitudinal curve (14),
 * the lateral curve (29), Weber's friction cake (30), and the friction force
 * of every element in contact.
 *
 * The states follow
 *   sigma_x ds/dt + V_ref s = V - v,  sigma_y dq/dt + V_ref q = v_y,
 *   V_ref = max(|V|, |v|),  alpha = atan(q),
 * integrated by backward Euler, which is stable for any dt V_ref / sigma.
 * At speed their steady state is the slip of §6 and the angle of §7; at
 * standstill they integrate the slip displacement (a tangential spring).
 * Relaxing q = tan(alpha) rather than alpha makes the steady state exactly
 * alpha = atan2(v_y, V_ref). No division by a speed appears anywhere. */
#include <math.h>
#include <string.h>

#include "tyre_internal.h"
#include "vec3.h"

#define SK_PI 3.14159265358979323846

double sk_mu_longitudinal(double a, double b, double s) {
  double m = fabs(s);
  double mu = 1.0 - a * m - exp(-b * m);
  if (!(mu > 0)) return 0;
  return s < 0 ? -mu : mu;
}

double sk_mu_lateral(double K, double alpha) { return 1.0 - exp(-K * fabs(alpha)); }

double sk_mu_longitudinal_peak(double a, double b, double *s_peak) {
  double s;
  if (a > 0 && b > a)
    s = log(b / a) / b; /* where -a + b exp(-b s) = 0 */
  else if (a > 0)
    s = 0; /* the curve never rises above zero */
  else
    s = log(100.0) / b; /* rising to 1 without a peak: 99 % of it */
  if (s_peak) *s_peak = s;
  return sk_mu_longitudinal(a, b, s);
}

double sk_friction_cake(double a, double b, double K, double s, double alpha, double *cx,
                        double *cy) {
  double kappa = hypot(s, alpha);
  if (!(kappa > 0)) {
    *cx = *cy = 0;
    return 0;
  }
  double cs = s / kappa, ca = alpha / kappa;
  /* R / (mu0 N): the two curves blended by the direction of slip. */
  double R = cs * cs * sk_mu_longitudinal(a, b, kappa) + ca * ca * sk_mu_lateral(K, kappa);
  *cx = R * cs;
  *cy = -R * ca;
  return R;
}

void sk_slip_advance(const skog_tyre *t, double *state_s, double *state_q, double V, double v,
                     double vy, double dt, double *s_out, double *alpha_out) {
  const double sx = t->p.relaxation_length_x, sy = t->p.relaxation_length_y;
  const double vref = fmax(fabs(V), fabs(v));
  double s_old = *state_s, q_old = *state_q;
  double s = (s_old + dt / sx * (V - v)) / (1.0 + dt * vref / sx);
  double q = (q_old + dt / sy * vy) / (1.0 + dt * vref / sy);

  /* No wind-up: beyond where the friction saturates a larger state only
   * stores slip that would have to be undone before the tyre grips again.
   * At speed the steady state (V - v)/V_ref may lie beyond (a locked
   * wheel), so the limit is the larger of the two. */
  const double floor_speed = fmax(vref, t->p.v_min);
  double lim_s = fmax(t->s_sat, fabs(V - v) / floor_speed);
  double lim_q = fmax(t->q_sat, fabs(vy) / floor_speed);
  if (s > lim_s) s = lim_s;
  if (s < -lim_s) s = -lim_s;
  if (q > lim_q) q = lim_q;
  if (q < -lim_q) q = -lim_q;
  *state_s = s;
  *state_q = q;

  /* The tangential damper of the spring the states make at standstill: a
   * Kelvin-Voigt term C_TANGENTIAL sigma ds/dt on each state. In a steady
   * state it is zero, so the curves of (14) and (29) are untouched. */
  const double ct = t->p.c_tangential;
  double s_eff = s + ct * sx * (s - s_old) / dt;
  double q_eff = q + ct * sy * (q - q_old) / dt;
  *s_out = s_eff;
  *alpha_out = atan(q_eff);
}

/* t_x = normalize(x_w - (x_w.n) n), t_y = n x t_x (§6). Against a wall
 * facing straight along x_w the projection vanishes; z_p's takes over. */
static void ground_tangents(const sk_wheel_frame *f, const double n[3], double tx[3],
                            double ty[3]) {
  double xn = dot3(f->x, n);
  for (int k = 0; k < 3; k++) tx[k] = f->x[k] - xn * n[k];
  if (!normalize3(tx)) {
    double zn = dot3(f->zp, n);
    for (int k = 0; k < 3; k++) tx[k] = f->zp[k] - zn * n[k];
    if (!normalize3(tx)) tx[0] = 1, tx[1] = tx[2] = 0;
  }
  cross3(n, tx, ty);
}

/* The shear of an element on soil (§16): Mohr-Coulomb's limit A_e c +
 * N tan(phi), mobilised by the shear displacement j = x |(s, tan alpha)|
 * as 1 - exp(-j/K) (Janosi-Hanamoto), x the element's distance behind the
 * leading edge, along the slip's direction as the friction cake's. The
 * disc's ta = tan(alpha) and slip = |(s, ta)| are the caller's, once a
 * disc. */
static void soil_shear(const sk_contact *c, double x, double s, double ta, double slip,
                       double *gx, double *gy) {
  const sk_soil_law *l = &c->law;
  *gx = *gy = 0;
  if (!(slip > 0)) return;
  double limit = l->area * l->cohesion + c->N * l->tan_phi;
  double tau = limit * -expm1(-x * slip / l->shear_k);
  *gx = tau * s / slip;
  *gy = -tau * ta / slip;
}

/* The side of disc j's contact where the tread last came in: it turns only
 * once the tread has rolled one element's arc the other way, for only then
 * has a fresh element met the ground there. Taken from the sign of the
 * speed alone, a braked wheel at rest whose tread rocks by micrometres
 * (its bogie pitching) moved its leading edge from end to end of the
 * contact each half cycle, and with it the soil's shear: a force switching
 * with the direction of motion, which kept the machine rocking. */
static double leading_side(skog_tyre *t, int j, double speed, double dt) {
  const double arc = 2.0 * SK_PI * t->disc[j].r / t->ne;
  double *lead = &t->state_lead[j], *back = &t->state_back[j];
  if (*lead == 0) *lead = speed >= 0 ? 1 : -1; /* first contact */
  *back += -*lead * speed * dt;
  if (*back < 0) *back = 0;
  if (*back >= arc) *lead = -*lead, *back = 0;
  return *lead;
}

void sk_ring_friction(skog_tyre *t, const sk_wheel_frame *f, double dt) {
  const double a = t->p.slip_a, b = t->p.slip_b, K = t->p.lateral_k;
  for (int j = 0; j < t->nd; j++) {
    sk_disc_result *dr = &t->dres[j];
    dr->load = 0;
    dr->rolling_radius = t->disc[j].r;
    dr->s = dr->alpha = 0;
    dr->sliding = 0;
    dr->n[0] = dr->n[1] = 0, dr->n[2] = 1;
    if (dr->count == 0) {
      /* Lifted off: the tread's deformation is gone. */
      t->state_s[j] = t->state_q[j] = 0;
      t->state_lead[j] = t->state_back[j] = 0;
      continue;
    }
    sk_contact *cs = t->contact + dr->first;
    double nsum[3] = {0, 0, 0}, load = 0;
    for (int k = 0; k < dr->count; k++) {
      load += cs[k].N;
      for (int m = 0; m < 3; m++) nsum[m] += cs[k].F * cs[k].n[m];
    }
    if (!normalize3(nsum)) {
      for (int m = 0; m < 3; m++) nsum[m] = 0;
      for (int k = 0; k < dr->count; k++)
        for (int m = 0; m < 3; m++) nsum[m] += cs[k].n[m];
      if (!normalize3(nsum)) nsum[0] = nsum[1] = 0, nsum[2] = 1;
    }
    for (int m = 0; m < 3; m++) dr->n[m] = nsum[m];
    dr->load = load;

    /* (12): the mean loaded length of the contact elements, projected on
     * the contact normal within the wheel plane. On level ground that
     * projection is sin(theta_i) as in (12); on a slope or a stone flank it
     * is still the distance from the disc centre towards the ground. */
    double np[3], na = dot3(nsum, f->a);
    for (int m = 0; m < 3; m++) np[m] = nsum[m] - na * f->a[m];
    if (!normalize3(np))
      for (int m = 0; m < 3; m++) np[m] = f->zp[m];
    const double r = t->disc[j].r;
    double rr = 0;
    for (int k = 0; k < dr->count; k++) rr += (r - cs[k].d) * -dot3(cs[k].u, np);
    rr /= dr->count;
    if (rr < 0) rr = 0;
    dr->rolling_radius = rr;

    /* The disc centre's velocity along the disc's ground tangents. */
    double tx[3], ty[3], cvel[3], off[3];
    for (int m = 0; m < 3; m++) off[m] = t->disc[j].y * f->a[m];
    cross3(f->w, off, cvel);
    for (int m = 0; m < 3; m++) cvel[m] += f->v[m];
    ground_tangents(f, nsum, tx, ty);
    double v = dot3(cvel, tx), vy = dot3(cvel, ty), V = f->spin * rr;

    double s, alpha;
    sk_slip_advance(t, &t->state_s[j], &t->state_q[j], V, v, vy, dt, &s, &alpha);
    dr->s = s;
    dr->alpha = alpha;
    double cx, cy;
    sk_friction_cake(a, b, K, s, alpha, &cx, &cy);
    /* Sliding: the slip lies beyond where the curves saturate (the peak of
     * (14), 95 % of the limit of (29)), blended by the slip's direction as
     * an ellipse; the same points bound the states' wind-up. */
    double es = s / t->s_sat, ea = alpha / t->alpha_sat;
    dr->sliding = es * es + ea * ea >= 1;

    /* On soil (§16) the shear displacement grows from the contact's
     * leading edge, where the tread first meets the ground. */
    const int forward = leading_side(t, j, V != 0 ? V : v, dt) > 0; /* kept on any ground */
    int on_soil = 0;
    for (int k = 0; k < dr->count && !on_soil; k++) on_soil = cs[k].soil;
    double lead = 0, soil_ta = 0, soil_slip = 0; /* only a soil's shear reads them */
    if (on_soil) {
      for (int k = 0; k < dr->count; k++) {
        double x = dot3(cs[k].q, tx);
        if (k == 0 || (forward ? x > lead : x < lead)) lead = x;
      }
      soil_ta = tan(alpha), soil_slip = hypot(s, soil_ta);
    }
    /* Each element's friction lies in its own tangent plane (§6). */
    const double mu_scale = t->p.mu_scale;
    double etx[3], ety[3];
    for (int k = 0; k < dr->count; k++) {
      sk_contact *c = &cs[k];
      /* Neighbours on the same face share their normal to the bit, and
       * so their tangents. */
      if (k == 0 || memcmp(c->n, cs[k - 1].n, sizeof c->n) != 0) ground_tangents(f, c->n, etx, ety);
      if (c->soil) {
        double gx, gy;
        soil_shear(c, fabs(lead - dot3(c->q, tx)), s, soil_ta, soil_slip, &gx, &gy);
        for (int m = 0; m < 3; m++) c->f[m] += gx * etx[m] + gy * ety[m];
        continue;
      }
      double g = mu_scale * c->mu * c->N;
      for (int m = 0; m < 3; m++) c->f[m] += g * (cx * etx[m] + cy * ety[m]);
    }
  }
}
