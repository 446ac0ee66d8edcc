/* The tyre stepped in series with a soil (model.md §16): the hook of
 * sk_tyre_step_hooked. Before the ring solve every candidate element on
 * soil gets the law of the grid node nearest its ground point (an
 * obstacle, or ground off the grid, stays rigid); after the forces, every
 * loaded element presses the nodes under its area to its sinkage, in the
 * order of the contact list, and the compaction work is counted. */
#include <math.h>

#include "soil_internal.h"
#include "tyre_internal.h"

#define SK_PI 3.14159265358979323846
#define SK_SOIL_MAX_ELEMENTS 1440 /* ELEMENTS at most: one disc */

typedef struct {
  skog_soil *soil;
  double K;           /* k_c/b + k_phi of this step's contact */
  sk_soil_point *pts; /* scratch: one disc's loaded elements */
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

static int commit(void *user, const skog_tyre *t, const sk_wheel_frame *f, double dt) {
  step_ctx *x = user;
  skog_soil *s = x->soil;
  sk_soil_record *rec = sk_soil_record_of(s, t);
  if (!rec) return SKOG_ENOMEM;
  rec->nload = 0;
  double h[2] = {f->x[0], f->x[1]}, hn = hypot(h[0], h[1]);
  if (hn > 0)
    h[0] /= hn, h[1] /= hn;
  else
    h[0] = 1, h[1] = 0;
  double work = 0, deepest = 0;
  int loaded = 0;
  sk_soil_point *pts = x->pts;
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
    int rc = sk_soil_press_disc(s, rec, x->K, pts, m, h, hs, hl, &work);
    if (rc != SKOG_OK) return rc;
    loaded += m;
  }
  const double rolled = fabs(f->v[0] * h[0] + f->v[1] * h[1]) * dt;
  skog_soil_tyre_info *info = &rec->info;
  info->sinkage = deepest;
  info->elements_on_soil = loaded;
  info->compaction_resistance = rolled > 0 ? work / rolled : 0;
  info->compaction_work += work;
  if (loaded > 0) info->distance += rolled;
  s->work += work;
  return SKOG_OK;
}

int skog_tyre_step_soil(skog_tyre *tyre, skog_soil *soil, const skog_wheel_state *wheel,
                        double dt, skog_tyre_output *out) {
  if (!soil) return skog_tyre_step(tyre, NULL, wheel, dt, out); /* EINVAL, output zeroed */
  /* the soil needs the ring's constrained minimum (INTERRADIAL_MODEL = 1) */
  if (tyre && tyre->p.interradial_model < 0.5) return SKOG_EUNSUPPORTED;
  if (!tyre) return skog_tyre_step(NULL, soil->base, wheel, dt, out);
  sk_soil_point pts[SK_SOIL_MAX_ELEMENTS];
  step_ctx x = {soil, 0, pts};
  const sk_tyre_hook hook = {&x, laws, commit};
  return sk_tyre_step_hooked(tyre, soil->base, &hook, wheel, dt, out);
}
