/* The tyre object: create (with the discretisation rescaling of model.md
 * §4), reset, free, the step that ties geometry, forces, slip and areas
 * together, and the per-element accessor. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "tyre_internal.h"
#include "vec3.h"

#define SK_PI 3.14159265358979323846

/* --- create, reset, free ------------------------------------------------- */

int skog_tyre_create(const skog_tyre_params *params, skog_tyre **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!params) return sk_fail(err, SKOG_EINVAL, "tyre parameter set is NULL");
  /* What the tyre relies on, checked again here because a parameter set can
   * reach create from code that filled the struct itself (tests do); the
   * limits are the key table's (tyre_params.c), as load and set see them. */
  int rc = sk_tyre_params_check(params, err);
  if (rc != SKOG_OK) return rc;

  skog_tyre *t = calloc(1, sizeof *t);
  if (!t) return sk_fail(err, SKOG_ENOMEM, "out of memory for a tyre");
  t->p = *params;
  const struct skog_tyre_params *p = &t->p;
  t->nd = (int)p->discs;
  t->ne = (int)p->elements;
  const double N = t->ne, nd = t->nd;
  const double N_ref = p->reference_elements > 0 ? p->reference_elements : N;
  const double nd_ref = p->reference_discs > 0 ? p->reference_discs : nd;

  /* §4: an element keeps its share of the load (k1, k2, and with them the
   * damper and the area it stands for); the interradial coupling takes the
   * membrane form, so that its effect on an obstacle stays the same. */
  const double share = (N_ref / N) * (nd_ref / nd);
  t->k1 = p->k1 * share;
  t->k2 = p->k2 * share;
  t->c_r = p->c_radial * share;
  t->k = p->k_interradial * (N / N_ref) * (nd_ref / nd);
  t->element_area = p->element_area > 0
                        ? p->element_area * share
                        : (2.0 * SK_PI * p->unloaded_radius / N) * (p->width / nd);

  double s_peak;
  sk_mu_longitudinal_peak(p->slip_a, p->slip_b, &s_peak);
  t->s_sat = s_peak;
  /* (29) has no peak: stop where it is within 5 % of its limit. */
  t->q_sat = tan(fmin(log(20.0) / p->lateral_k, 1.4));
  t->alpha_sat = atan(t->q_sat);

  size_t ne = (size_t)t->ne, ndz = (size_t)t->nd, all = ne * ndz;
  t->cphi = malloc(ne * sizeof *t->cphi);
  t->sphi = malloc(ne * sizeof *t->sphi);
  t->disc = calloc(ndz, sizeof *t->disc);
  t->state_s = calloc(ndz, sizeof *t->state_s);
  t->state_q = calloc(ndz, sizeof *t->state_q);
  t->state_lead = calloc(ndz, sizeof *t->state_lead);
  t->state_back = calloc(ndz, sizeof *t->state_back);
  t->defl = calloc(all, sizeof *t->defl);
  t->contact_of = malloc(all * sizeof *t->contact_of);
  t->contact = malloc(all * sizeof *t->contact);
  t->dres = calloc(ndz, sizeof *t->dres);
  t->gap = malloc(all * sizeof *t->gap);
  t->ring_d = calloc(all, sizeof *t->ring_d);
  t->ring_p = calloc(all, sizeof *t->ring_p);
  t->pinned = calloc(all, sizeof *t->pinned);
  t->ring_work = malloc(12 * ne * sizeof *t->ring_work);
  t->ring_window_pinned = malloc(ne * sizeof *t->ring_window_pinned);
  t->ring_soil = malloc(2 * ne * sizeof *t->ring_soil);
  if (!t->cphi || !t->sphi || !t->disc || !t->state_s || !t->state_q || !t->state_lead ||
      !t->state_back || !t->defl ||
      !t->contact_of || !t->contact || !t->dres || !t->gap || !t->ring_d || !t->ring_p ||
      !t->pinned || !t->ring_work || !t->ring_window_pinned || !t->ring_soil) {
    skog_tyre_free(t);
    return sk_fail(err, SKOG_ENOMEM, "out of memory for a tyre of %zu elements", all);
  }

  /* phi_i = i 2 pi / N from straight down, taken in (-pi, pi] so that
   * elements i and N - i are exact mirror images fore and aft, and exact
   * at the quarter turns. */
  for (int i = 0; i < t->ne; i++) {
    int m = i <= t->ne / 2 ? i : i - t->ne;
    double phi = 2.0 * SK_PI * m / N;
    double s = sin(phi), c = cos(phi);
    if ((4 * i) % t->ne == 0) {
      int quarter = (4 * i) / t->ne; /* 0..3 */
      static const double qs[4] = {0, 1, 0, -1}, qc[4] = {1, 0, -1, 0};
      s = qs[quarter], c = qc[quarter];
    }
    t->sphi[i] = s;
    t->cphi[i] = c;
  }
  /* §2: disc j (0 from the right) at y_j = (j - (n_d - 1)/2) W / n_d; the
   * crown drop is quadratic in y_j, full on the two outermost discs. */
  const double y_outer = 0.5 * (nd - 1) * p->width / nd;
  for (int j = 0; j < t->nd; j++) {
    sk_disc *d = &t->disc[j];
    d->y = (j - 0.5 * (nd - 1)) * p->width / nd;
    double rel = y_outer > 0 ? d->y / y_outer : 0;
    d->r = p->unloaded_radius - p->shoulder_drop * rel * rel;
    /* §11: the two outermost discs are the shoulders and count half. */
    int shoulder = t->nd > 1 && (j == 0 || j == t->nd - 1);
    d->area = shoulder ? 0.5 * t->element_area : t->element_area;
  }
  t->path = SK_TYRE_PATH_FAST;
  skog_tyre_reset(t);
  *out = t;
  return SKOG_OK;
}

void skog_tyre_reset(skog_tyre *t) {
  if (!t) return;
  size_t nd = (size_t)t->nd, all = nd * (size_t)t->ne;
  memset(t->state_s, 0, nd * sizeof *t->state_s);
  memset(t->state_q, 0, nd * sizeof *t->state_q);
  memset(t->state_lead, 0, nd * sizeof *t->state_lead);
  memset(t->state_back, 0, nd * sizeof *t->state_back);
  memset(t->defl, 0, all * sizeof *t->defl);
  for (size_t k = 0; k < all; k++) t->contact_of[k] = -1;
  memset(t->dres, 0, nd * sizeof *t->dres);
  memset(t->ring_d, 0, all * sizeof *t->ring_d);
  memset(t->ring_p, 0, all * sizeof *t->ring_p);
  memset(t->pinned, 0, all * sizeof *t->pinned);
  /* the ring's inputs between steps (tyre_ring.c sets and clears them) */
  for (size_t k = 0; k < all; k++) t->gap[k] = -INFINITY;
  for (int k = 0; k < 2 * t->ne; k++) t->ring_soil[k] = NULL;
  memset(&t->frame, 0, sizeof t->frame);
  t->ncontact = 0;
  t->stepped = 0;
  t->soil_pending.soil = NULL;
}

void skog_tyre_free(skog_tyre *t) {
  if (!t) return;
  free(t->cphi);
  free(t->sphi);
  free(t->disc);
  free(t->state_s);
  free(t->state_q);
  free(t->state_lead);
  free(t->state_back);
  free(t->defl);
  free(t->contact_of);
  free(t->contact);
  free(t->soil_pending.load);
  free(t->dres);
  free(t->gap);
  free(t->ring_d);
  free(t->ring_p);
  free(t->pinned);
  free(t->ring_work);
  free(t->ring_window_pinned);
  free(t->ring_soil);
  free(t);
}

void sk_tyre_set_path(skog_tyre *t, int path) {
  if (t) t->path = path == SK_TYRE_PATH_REFERENCE ? SK_TYRE_PATH_REFERENCE : SK_TYRE_PATH_FAST;
}

/* --- step ------------------------------------------------------------------ */

static int wheel_finite(const skog_wheel_state *w) {
  for (int k = 0; k < 3; k++)
    if (!isfinite(w->centre[k]) || !isfinite(w->axis[k]) || !isfinite(w->velocity[k]) ||
        !isfinite(w->angular_velocity[k]))
      return 0;
  return 1;
}

static int output_finite(const skog_tyre_output *o) {
  const double *v[] = {o->force, o->moment, o->contact_point, o->contact_normal};
  for (int a = 0; a < 4; a++)
    for (int k = 0; k < 3; k++)
      if (!isfinite(v[a][k])) return 0;
  const double s[] = {o->fx, o->fy, o->fz, o->mx, o->my, o->mz, o->slip_ratio, o->slip_angle,
                      o->deflection, o->rolling_radius, o->area_superellipse, o->area_elements,
                      o->mean_pressure};
  for (size_t k = 0; k < sizeof s / sizeof s[0]; k++)
    if (!isfinite(s[k])) return 0;
  return 1;
}

/* Sums the element forces and fills everything the output reports. */
static void fill_output(skog_tyre *t, const sk_wheel_frame *f, skog_tyre_output *o) {
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, nsum[3] = {0, 0, 0}, qsum[3] = {0, 0, 0};
  double wsum = 0;
  for (int k = 0; k < t->ncontact; k++) {
    const sk_contact *c = &t->contact[k];
    double rel[3] = {c->q[0] - f->c[0], c->q[1] - f->c[1], c->q[2] - f->c[2]}, m[3];
    cross3(rel, c->f, m);
    for (int a = 0; a < 3; a++) {
      F[a] += c->f[a];
      M[a] += m[a];
      nsum[a] += c->F * c->n[a];
      qsum[a] += c->F * c->q[a];
    }
    wsum += c->F;
  }
  double normal[3] = {0, 0, 1}, point[3];
  for (int a = 0; a < 3; a++) point[a] = f->c[a] - t->p.unloaded_radius * f->zp[a];
  if (t->ncontact > 0) {
    if (wsum > 0) {
      for (int a = 0; a < 3; a++) point[a] = qsum[a] / wsum;
    } else {
      for (int a = 0; a < 3; a++) point[a] = 0;
      for (int k = 0; k < t->ncontact; k++)
        for (int a = 0; a < 3; a++) point[a] += t->contact[k].q[a] / t->ncontact;
    }
    for (int a = 0; a < 3; a++) normal[a] = nsum[a];
    if (!normalize3(normal)) {
      for (int a = 0; a < 3; a++) normal[a] = 0;
      for (int k = 0; k < t->ncontact; k++)
        for (int a = 0; a < 3; a++) normal[a] += t->contact[k].n[a];
      if (!normalize3(normal)) normal[0] = normal[1] = 0, normal[2] = 1;
    }
  }
  /* The tyre frame of ISO 8855, aligned with the ground at the contact:
   * z along the contact normal, x = normalize(a x z), y = z x x. Without
   * contact (or on level ground) it is the frame of §1. */
  double xt[3], yt[3];
  cross3(f->a, normal, xt);
  if (!normalize3(xt))
    for (int a = 0; a < 3; a++) xt[a] = f->x[a];
  cross3(normal, xt, yt);
  for (int a = 0; a < 3; a++) {
    o->force[a] = F[a];
    o->moment[a] = M[a];
    o->contact_point[a] = point[a];
    o->contact_normal[a] = normal[a];
  }
  o->fx = dot3(F, xt), o->fy = dot3(F, yt), o->fz = dot3(F, normal);
  o->mx = dot3(M, xt), o->my = dot3(M, yt), o->mz = dot3(M, normal);

  /* Slip, slip angle and rolling radius: the means over the discs in
   * contact, weighted by their normal loads. */
  double load = 0, s = 0, alpha = 0, rr = 0;
  int discs_in_contact = 0, sliding = 0;
  for (int j = 0; j < t->nd; j++) {
    const sk_disc_result *dr = &t->dres[j];
    if (dr->count == 0) continue;
    discs_in_contact++;
    load += dr->load;
    s += dr->load * dr->s;
    alpha += dr->load * dr->alpha;
    rr += dr->load * dr->rolling_radius;
    sliding |= dr->sliding;
  }
  if (load > 0) {
    o->slip_ratio = s / load, o->slip_angle = alpha / load, o->rolling_radius = rr / load;
  } else if (discs_in_contact > 0) {
    for (int j = 0; j < t->nd; j++) {
      const sk_disc_result *dr = &t->dres[j];
      if (dr->count == 0) continue;
      o->slip_ratio += dr->s / discs_in_contact;
      o->slip_angle += dr->alpha / discs_in_contact;
      o->rolling_radius += dr->rolling_radius / discs_in_contact;
    }
  } else {
    o->rolling_radius = t->p.unloaded_radius;
  }

  /* The deflection at the centre: the deepest element of the centre disc. */
  const int centre = t->nd / 2;
  double delta = 0;
  for (int i = 0; i < t->ne; i++) {
    const double d = t->defl[centre * t->ne + i]; /* finite: fmax's answer, without the call */
    delta = delta > d ? delta : d;
  }
  o->deflection = delta;
  o->area_superellipse = sk_tyre_area_superellipse(t, delta);
  o->area_elements = sk_tyre_area_elements(t);
  o->mean_pressure = o->area_elements > 0 && o->fz > 0 ? o->fz / o->area_elements : 0;
  o->elements_in_contact = t->ncontact;
  if (t->ncontact > 0) o->flags |= SKOG_TYRE_CONTACT;
  if (sliding) o->flags |= SKOG_TYRE_SLIDING;
}

/* The step: geometry, the deflection search, the ring (or the literal
 * rule), the element forces, slip and friction, the output. */
static int step(skog_tyre *t, const skog_terrain *terrain, const sk_tyre_hook *hook,
                const skog_wheel_state *wheel_in, double dt, skog_tyre_output *o) {
  if (t) t->soil_pending.soil = NULL; /* a step begun on a soil and not taken in is gone */
  if (!t || !terrain || !wheel_in) return SKOG_EINVAL;
  if (wheel_in->struct_size < sizeof(size_t)) return SKOG_EINVAL;
  /* Read no more than the caller's struct holds. */
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  memcpy(&w, wheel_in, wheel_in->struct_size < sizeof w ? wheel_in->struct_size : sizeof w);
  if (!wheel_finite(&w) || !(isfinite(dt) && dt > 0)) return SKOG_EINVAL;
  sk_wheel_frame f;
  if (!sk_wheel_frame_init(&f, &w)) return SKOG_EINVAL;

  /* The states change only if the whole step succeeds. */
  double saved_s[SK_DISCS_MAX], saved_q[SK_DISCS_MAX];
  double saved_lead[SK_DISCS_MAX], saved_back[SK_DISCS_MAX];
  memcpy(saved_s, t->state_s, (size_t)t->nd * sizeof *saved_s);
  memcpy(saved_q, t->state_q, (size_t)t->nd * sizeof *saved_q);
  memcpy(saved_lead, t->state_lead, (size_t)t->nd * sizeof *saved_lead);
  memcpy(saved_back, t->state_back, (size_t)t->nd * sizeof *saved_back);

  int flags = 0;
  /* Bottomed: a failed step like any other, so that nothing of the last
   * step's contact is reported after it. */
  sk_disc_footprint fp[SK_DISCS_MAX];
  sk_tyre_footprints(t, terrain, &f, fp);
  int rc = sk_tyre_bottomed(t, terrain, fp) ? SKOG_ERANGE : sk_tyre_search(t, terrain, &f, fp, &flags);
  if (rc == SKOG_OK && hook && hook->laws) rc = hook->laws(hook->user, t, &f);
  if (rc == SKOG_OK) {
    if (t->p.interradial_model >= 0.5)
      rc = sk_ring_contacts(t);
    else
      sk_literal_forces(t);
  }
  if (rc == SKOG_OK) {
    sk_contact_forces(t, &f);
    sk_ring_friction(t, &f, dt);
    o->flags = flags;
    fill_output(t, &f, o);
    if (!output_finite(o)) rc = SKOG_ERANGE;
  }
  if (rc == SKOG_OK && hook && hook->commit) rc = hook->commit(hook->user, t, &f, dt);
  if (rc != SKOG_OK) {
    const size_t all = (size_t)t->nd * (size_t)t->ne;
    memcpy(t->state_s, saved_s, (size_t)t->nd * sizeof *saved_s);
    memcpy(t->state_q, saved_q, (size_t)t->nd * sizeof *saved_q);
    memcpy(t->state_lead, saved_lead, (size_t)t->nd * sizeof *saved_lead);
    memcpy(t->state_back, saved_back, (size_t)t->nd * sizeof *saved_back);
    memset(t->defl, 0, all * sizeof *t->defl);
    for (size_t k = 0; k < all; k++) t->contact_of[k] = -1;
    memset(t->dres, 0, (size_t)t->nd * sizeof *t->dres);
    /* The ring's warm start may be half-updated: start it cold. */
    memset(t->ring_d, 0, all * sizeof *t->ring_d);
    memset(t->ring_p, 0, all * sizeof *t->ring_p);
    memset(t->pinned, 0, all * sizeof *t->pinned);
    t->ncontact = 0;
    t->stepped = 0;
    return rc;
  }
  t->frame = f;
  t->stepped = 1;
  return SKOG_OK;
}

int sk_tyre_step_hooked(skog_tyre *tyre, const skog_terrain *terrain, const sk_tyre_hook *hook,
                        const skog_wheel_state *wheel, double dt, skog_tyre_output *out) {
  if (!out) return SKOG_EINVAL;
  size_t size = out->struct_size;
  if (size < sizeof(size_t)) return SKOG_EINVAL;
  skog_tyre_output o;
  memset(&o, 0, sizeof o);
  int rc = step(tyre, terrain, hook, wheel, dt, &o);
  if (rc != SKOG_OK) memset(&o, 0, sizeof o);
  /* Write no more than the caller's struct holds; it keeps its size. */
  memcpy(out, &o, size < sizeof o ? size : sizeof o);
  out->struct_size = size;
  return rc;
}

int skog_tyre_step(skog_tyre *tyre, const skog_terrain *terrain, const skog_wheel_state *wheel,
                   double dt, skog_tyre_output *out) {
  return sk_tyre_step_hooked(tyre, terrain, NULL, wheel, dt, out);
}

/* --- elements -------------------------------------------------------------- */

size_t skog_tyre_element_count(const skog_tyre *t) {
  return t ? (size_t)t->nd * (size_t)t->ne : 0;
}

int skog_tyre_elements(const skog_tyre *t, skog_tyre_element *buf, size_t n) {
  if (!t || (!buf && n > 0)) return SKOG_EINVAL;
  if (n == 0) return 0;
  size_t stride = buf[0].struct_size;
  if (stride < sizeof(size_t)) return SKOG_EINVAL;
  size_t total = skog_tyre_element_count(t), count = n < total ? n : total;
  if (count > INT32_MAX) count = INT32_MAX;
  for (size_t k = 0; k < count; k++) {
    int j = (int)(k / (size_t)t->ne), i = (int)(k % (size_t)t->ne);
    skog_tyre_element e;
    memset(&e, 0, sizeof e);
    e.struct_size = stride;
    e.disc = j;
    e.index = i;
    double phi = 2.0 * SK_PI * (i <= t->ne / 2 ? i : i - t->ne) / t->ne;
    e.theta = 0.5 * SK_PI + phi;
    int c = t->stepped ? t->contact_of[k] : -1;
    if (c >= 0) {
      const sk_contact *ct = &t->contact[c];
      e.deflection = ct->d;
      e.force = ct->F;
      e.pressure = t->disc[j].area > 0 ? ct->F / t->disc[j].area : 0;
      for (int a = 0; a < 3; a++) e.tip[a] = ct->q[a];
      e.in_contact = 1;
    } else if (t->stepped) {
      /* A free element: the ring may deflect it (§4); its tip is where
       * that puts it. */
      double u[3], cj[3];
      e.deflection = t->defl[k];
      sk_element_dir(t, &t->frame, i, u);
      sk_disc_centre(t, &t->frame, j, cj);
      for (int a = 0; a < 3; a++) e.tip[a] = cj[a] + (t->disc[j].r - e.deflection) * u[a];
    }
    memcpy((char *)buf + k * stride, &e, stride < sizeof e ? stride : sizeof e);
  }
  return (int)count;
}
