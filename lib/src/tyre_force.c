/* Radial forces (model.md §4-5): the first build's literal (3)-(4) for
 * INTERRADIAL_MODEL = 0, and for either model the radial damper, the
 * normal load of (16) and each contact's force on the wheel. */
#include <math.h>

#include "tyre_internal.h"
#include "vec3.h"

/* The first build's rule: each element in contact looks at its two ring
 * neighbours (index i-1 and i+1, the ring closing over i = 0): a neighbour
 * in contact adds k (d_i - d_nb), one not in contact adds nothing. That is
 * (2) inside a run, (3)-(4) at its ends and no term for a run of one, in a
 * single rule; free elements are not deflected. */
void sk_literal_forces(skog_tyre *t) {
  const int ne = t->ne;
  for (int k = 0; k < t->ncontact; k++) {
    sk_contact *c = &t->contact[k];
    const double *ring = t->defl + (size_t)c->disc * (size_t)ne;
    const double d = c->g;
    const int prev = c->index == 0 ? ne - 1 : c->index - 1;
    const int next = c->index == ne - 1 ? 0 : c->index + 1;
    double coupling = 0;
    if (ring[prev] > 0) coupling += d - ring[prev];
    if (ring[next] > 0) coupling += d - ring[next];
    double p = t->k1 * d + t->k2 * d * d + t->k * coupling;
    c->d = d;
    c->z = 0;
    c->p = p > 0 ? p : 0; /* the ground pushes, never pulls */
  }
}

void sk_contact_forces(skog_tyre *t, const sk_wheel_frame *f) {
  for (int k = 0; k < t->ncontact; k++) {
    sk_contact *c = &t->contact[k];
    /* The damper: the rate at which the element's tip, carried by the
     * wheel carrier (which does not spin), moves into the ground along its
     * normal. Rolling at constant height over flat ground it is zero. */
    double rel[3] = {c->q[0] - f->c[0], c->q[1] - f->c[1], c->q[2] - f->c[2]};
    double vtip[3] = {f->v[0] + f->wc[1] * rel[2] - f->wc[2] * rel[1],
                      f->v[1] + f->wc[2] * rel[0] - f->wc[0] * rel[2],
                      f->v[2] + f->wc[0] * rel[1] - f->wc[1] * rel[0]};
    double rate = -dot3(vtip, c->n);
    double F = c->p + t->c_r * rate;
    if (!(F > 0)) F = 0;

    /* (16): the part of the radial force normal to the ground. */
    double cos_gamma = -dot3(c->u, c->n);
    if (cos_gamma < 0) cos_gamma = 0;
    c->F = F;
    c->N = F * cos_gamma;
    for (int m = 0; m < 3; m++) c->f[m] = -F * c->u[m]; /* §5: along -u_i */
  }
}
