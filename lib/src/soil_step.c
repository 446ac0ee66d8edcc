/* The tyre stepped in series with a soil (model.md §16): the hook of
 * sk_tyre_step_hooked. Before the ring solve every candidate element on
 * soil gets the law of the grid node nearest its ground point (an
 * obstacle, or ground off the grid, stays rigid); after the forces, every
 * loaded element presses the nodes under its area to its sinkage, in the
 * order of the contact list, and the compaction work is counted.
 *
 * skog_tyre_step_soil does both at once. skog_tyre_step_soil_begin does
 * the step up to the press, and finds the nodes the press will load and
 * their sinkage (kept in the tyre), reading the soil only, so that several
 * tyres may begin on threads at once; skog_tyre_step_soil_commit presses
 * those nodes later, which is all that writes to the soil. */
#include <math.h>

#include "soil_internal.h"
#include "tyre_internal.h"

#define SK_PI 3.14159265358979323846
#define SK_SOIL_MAX_ELEMENTS 1440 /* ELEMENTS at most: one disc */

typedef struct {
  skog_soil *soil; /* only read, by laws(), when the step is only begun */
  double K;        /* k_c/b + k_phi of this step's contact */
} step_ctx;

/* Bekker's b: the contact's width (2 CONTACT_HALF_WIDTH) or its length
 * when that is smaller, the length being the candidates' extent along the
 * wheel's heading plus one element's arc. */
static double bekker_width(const skog_tyre *t, const sk_wheel_frame *f) {
  const double arc = 2.0 * SK_PI * t->p.unloaded_radius / t->ne;
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < t->ncontact; k++) {
    const sk_contact *c = &t->contact[k];
    double s = c->q[0] * f->x[0] + c->q[1] * f->x[1] + c->q[2] * f->x[2];
    lo = fmin(lo, s), hi = fmax(hi, s);
  }
  double length = t->ncontact > 0 ? hi - lo + arc : arc;
  double width = 2.0 * t->p.contact_half_width;
  return length < width ? length : width;
}

static int laws(void *user, skog_tyre *t, const sk_wheel_frame *f) {
  step_ctx *x = user;
  const skog_soil *s = x->soil;
  x->K = sk_soil_modulus(s, bekker_width(t, f));
  const double tan_phi = tan(s->p.friction_angle);
  sk_soil_cursor cursor = SK_SOIL_CURSOR_INIT, *cur = s->reference ? NULL : &cursor;
  for (int k = 0; k < t->ncontact; k++) {
    sk_contact *c = &t->contact[k];
    sk_soil_law *l = &c->law;
    c->soil = 0;
    if (c->obstacle ||
        !sk_soil_law_at_cursor(s, cur, c->q[0], c->q[1], x->K, &l->z_max, &l->p_max, &l->z_p, &l->k_u))
      continue;
    l->K = x->K;
    l->n = s->p.n;
    l->depth = s->p.depth;
    /* the soil sees each disc's strip of tread, W / n_d wide, shoulders
     * too (their half count of §11 is the contact area's statistic) */
    l->area = t->element_area;
    l->cohesion = s->p.cohesion;
    l->tan_phi = tan_phi;
    l->shear_k = s->p.shear_k;
    c->soil = 1;
  }
  return SKOG_OK;
}

/* The nodes the step presses, from its loaded elements, disc by disc,
 * into the tyre's pending list; only reads the soil. */
static int step_loads(const skog_soil *s, skog_tyre *t, const sk_wheel_frame *f, double K,
                      double dt) {
  double h[2] = {f->x[0], f->x[1]}, hn = hypot(h[0], h[1]);
  if (hn > 0)
    h[0] /= hn, h[1] /= hn;
  else
    h[0] = 1, h[1] = 0;
  double deepest = 0;
  int loaded = 0;
  t->soil_pending.nload = 0;
  sk_soil_point pts[SK_SOIL_MAX_ELEMENTS];
  for (int d = 0; d < t->nd; d++) {
    const sk_disc_result *dr = &t->dres[d];
    int m = 0;
    double area = 0;
    for (int k = dr->first; k < dr->first + dr->count; k++) {
      const sk_contact *c = &t->contact[k];
      if (!c->soil || !(c->p > 0)) continue;
      pts[m++] = (sk_soil_point){c->q[0], c->q[1], c->z, 0};
      area = c->law.area;
      deepest = fmax(deepest, c->z);
    }
    if (m == 0) continue;
    /* the element's area as a rectangle: its arc along the heading */
    const double hs = SK_PI * t->disc[d].r / t->ne, hl = area / (4.0 * hs);
    int rc = sk_soil_disc_loads(s, pts, m, h, hs, hl, &t->soil_pending.load,
                                &t->soil_pending.nload, &t->soil_pending.load_cap);
    if (rc != SKOG_OK) return rc;
    loaded += m;
  }
  t->soil_pending.soil = s;
  t->soil_pending.resets = s->resets;
  t->soil_pending.K = K;
  t->soil_pending.rolled = fabs(f->v[0] * h[0] + f->v[1] * h[1]) * dt;
  t->soil_pending.deepest = deepest;
  t->soil_pending.loaded = loaded;
  return SKOG_OK;
}

/* The pending step's loads pressed into the soil, the compaction work
 * counted, the tyre's record kept. */
static int press_pending(skog_soil *s, skog_tyre *t) {
  const size_t n = t->soil_pending.nload;
  const sk_soil_press *load = t->soil_pending.load;
  t->soil_pending.soil = NULL; /* taken once, even if it fails below */
  sk_soil_record *rec = sk_soil_record_of(s, t);
  if (!rec) return SKOG_ENOMEM;
  int rc = sk_soil_record_loads(rec, load, n, 0);
  double work = 0;
  if (rc == SKOG_OK) rc = sk_soil_press_loads(s, t->soil_pending.K, load, n, &work);
  if (rc != SKOG_OK) return rc;
  const double rolled = t->soil_pending.rolled;
  const int loaded = t->soil_pending.loaded;
  skog_soil_tyre_info *info = &rec->info;
  info->sinkage = t->soil_pending.deepest;
  info->elements_on_soil = loaded;
  info->compaction_resistance = rolled > 0 ? work / rolled : 0;
  info->compaction_work += work;
  if (loaded > 0) info->distance += rolled;
  s->work += work;
  return SKOG_OK;
}

/* The hook's commit: the loads only (a begun step), or pressed too. */
static int loads_only(void *user, skog_tyre *t, const sk_wheel_frame *f, double dt) {
  step_ctx *x = user;
  return step_loads(x->soil, t, f, x->K, dt);
}

static int commit(void *user, skog_tyre *t, const sk_wheel_frame *f, double dt) {
  step_ctx *x = user;
  int rc = step_loads(x->soil, t, f, x->K, dt);
  return rc == SKOG_OK ? press_pending(x->soil, t) : rc;
}

/* The checks both kinds of step make first: 1 to go on, else *rc. */
static int soil_step_ok(skog_tyre *tyre, const skog_soil *soil, const skog_wheel_state *wheel,
                        double dt, skog_tyre_output *out, int *rc) {
  if (!soil) {
    *rc = skog_tyre_step(tyre, NULL, wheel, dt, out); /* EINVAL, output zeroed */
    return 0;
  }
  /* the soil needs the ring's constrained minimum (INTERRADIAL_MODEL = 1) */
  if (tyre && tyre->p.interradial_model < 0.5) {
    *rc = SKOG_EUNSUPPORTED;
    return 0;
  }
  if (!tyre) {
    *rc = skog_tyre_step(NULL, soil->base, wheel, dt, out);
    return 0;
  }
  return 1;
}

int skog_tyre_step_soil(skog_tyre *tyre, skog_soil *soil, const skog_wheel_state *wheel,
                        double dt, skog_tyre_output *out) {
  int rc;
  if (!soil_step_ok(tyre, soil, wheel, dt, out, &rc)) return rc;
  step_ctx x = {soil, 0};
  const sk_tyre_hook hook = {&x, laws, commit};
  return sk_tyre_step_hooked(tyre, soil->base, &hook, wheel, dt, out);
}

int skog_tyre_step_soil_begin(skog_tyre *tyre, const skog_soil *soil,
                              const skog_wheel_state *wheel, double dt, skog_tyre_output *out) {
  if (tyre) tyre->soil_pending.soil = NULL;
  int rc;
  if (!soil_step_ok(tyre, soil, wheel, dt, out, &rc)) return rc;
  /* laws() and loads_only() only read the soil */
  step_ctx x = {(skog_soil *)soil, 0};
  const sk_tyre_hook hook = {&x, laws, loads_only};
  return sk_tyre_step_hooked(tyre, soil->base, &hook, wheel, dt, out);
}

int skog_tyre_step_soil_commit(skog_tyre *tyre, skog_soil *soil) {
  if (!tyre || !soil || tyre->soil_pending.soil != soil) return SKOG_EINVAL;
  /* a reset since the begin freed the nodes it found */
  if (tyre->soil_pending.resets != soil->resets) {
    tyre->soil_pending.soil = NULL;
    return SKOG_EINVAL;
  }
  return press_pending(soil, tyre);
}
