/* Parts tied by fixed joints merged into one rigid body (model.md §14):
 * the combined mass, centre of gravity and inertia (parallel axis theorem),
 * and the wheels as bodies of their own. ODE then sees only the mechanism:
 * a body per moving group, a joint per real degree of freedom. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "machine.h"
#include "tool_util.h"


void mc_inertia_eigen(const double I[6], double ev[3]) {
  /* Smith's closed form for a symmetric 3x3 matrix */
  double a = I[0], b = I[1], c = I[2], d = I[3], e = I[4], f = I[5];
  double p1 = d * d + e * e + f * f;
  if (p1 == 0) {
    ev[0] = a, ev[1] = b, ev[2] = c;
  } else {
    double q = (a + b + c) / 3;
    double p2 = (a - q) * (a - q) + (b - q) * (b - q) + (c - q) * (c - q) + 2 * p1;
    double p = sqrt(p2 / 6);
    /* B = (A - qI)/p; r = det(B)/2 */
    double ba = (a - q) / p, bb = (b - q) / p, bc = (c - q) / p, bd = d / p, be = e / p, bf = f / p;
    double det = ba * (bb * bc - bf * bf) - bd * (bd * bc - bf * be) + be * (bd * bf - bb * be);
    double r = det / 2;
    double phi = r <= -1 ? TOOL_PI / 3 : r >= 1 ? 0 : acos(r) / 3;
    double e1 = q + 2 * p * cos(phi);
    double e3 = q + 2 * p * cos(phi + 2 * TOOL_PI / 3);
    ev[0] = e1, ev[1] = 3 * q - e1 - e3, ev[2] = e3;
  }
  /* ascending */
  for (int i = 0; i < 2; i++)
    for (int k = 0; k < 2 - i; k++)
      if (ev[k] > ev[k + 1]) {
        double t = ev[k];
        ev[k] = ev[k + 1], ev[k + 1] = t;
      }
}

int mc_inertia_physical(const double I[6], double rel) {
  for (int i = 0; i < 6; i++)
    if (!isfinite(I[i])) return 0;
  double ev[3];
  mc_inertia_eigen(I, ev);
  double scale = ev[2] > 0 ? ev[2] : 1;
  if (!(ev[0] > rel * scale)) return 0;
  return ev[2] <= (ev[0] + ev[1]) * (1 + rel);
}

/* Adds mass m at cg c with inertia I (about c) into the accumulator
 * (sum m, sum m c, sum of inertias about the world origin). */
typedef struct {
  double m, mc[3], I0[6];
} mass_sum;

static void add_mass(mass_sum *s, double m, const double c[3], const double I[6]) {
  s->m += m;
  for (int k = 0; k < 3; k++) s->mc[k] += m * c[k];
  /* parallel axis to the origin: I + m (|c|^2 E - c c^T); products follow
   * the tensor sign (I_xy = -sum m x y) */
  double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  s->I0[0] += I[0] + m * (cc - c[0] * c[0]);
  s->I0[1] += I[1] + m * (cc - c[1] * c[1]);
  s->I0[2] += I[2] + m * (cc - c[2] * c[2]);
  s->I0[3] += I[3] - m * c[0] * c[1];
  s->I0[4] += I[4] - m * c[0] * c[2];
  s->I0[5] += I[5] - m * c[1] * c[2];
}

/* The body: mass, cg, and the inertia moved back from the origin to the cg. */
static void finish_mass(const mass_sum *s, mc_body *b) {
  b->mass = s->m;
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = s->mc[k] / s->m;
  memcpy(b->cg, c, sizeof c);
  double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2], m = s->m;
  b->inertia[0] = s->I0[0] - m * (cc - c[0] * c[0]);
  b->inertia[1] = s->I0[1] - m * (cc - c[1] * c[1]);
  b->inertia[2] = s->I0[2] - m * (cc - c[2] * c[2]);
  b->inertia[3] = s->I0[3] + m * c[0] * c[1];
  b->inertia[4] = s->I0[4] + m * c[0] * c[2];
  b->inertia[5] = s->I0[5] + m * c[1] * c[2];
}

static int root(int *parent, int i) {
  while (parent[i] != i) i = parent[i];
  return i;
}

int mc_assemble(const mc_machine *m, double payload_kg, mc_assembly *out, skog_error *err) {
  memset(out, 0, sizeof *out);
  if (!isfinite(payload_kg) || payload_kg < 0) {
    if (err) {
      err->code = SKOG_ERANGE;
      snprintf(err->message, sizeof err->message, "payload %g kg: must be 0 or more", payload_kg);
    }
    return SKOG_ERANGE;
  }
  if (payload_kg > 0 && !m->payload.present) {
    if (err) {
      err->code = SKOG_ERANGE;
      snprintf(err->message, sizeof err->message, "%.200s: no [payload] section: the machine takes no payload",
               m->source);
    }
    return SKOG_ERANGE;
  }
  if (payload_kg > m->payload.max_mass && m->payload.present) {
    if (err) {
      err->code = SKOG_ERANGE;
      snprintf(err->message, sizeof err->message,
               "payload %g kg exceeds the machine's rated payload of %g kg (%.150s: [payload] max_mass)",
               payload_kg, m->payload.max_mass, m->source);
    }
    return SKOG_ERANGE;
  }
  int parent[MC_MAX_PARTS];
  for (int i = 0; i < m->nparts; i++) parent[i] = i;
  for (int i = 0; i < m->njoints; i++) {
    const mc_joint *j = &m->joints[i];
    if (j->type != MC_JOINT_FIXED) continue;
    int a = root(parent, j->part[0]), b = root(parent, j->part[1]);
    if (a != b) parent[a < b ? b : a] = a < b ? a : b; /* the earlier part names the body */
    out->nfixed++;
  }
  /* one body per group, in the order of the groups' first parts */
  mass_sum sums[MC_MAX_BODIES];
  memset(sums, 0, sizeof sums);
  for (int i = 0; i < m->nparts; i++) {
    int g = root(parent, i);
    if (g == i) { /* the group's root is its first part */
      int b = out->nbodies++;
      memcpy(out->bodies[b].name, m->parts[i].name, MC_NAME_MAX);
      out->bodies[b].wheel = -1;
      out->body_of_part[i] = b;
    } else {
      out->body_of_part[i] = out->body_of_part[g];
    }
    const mc_part *p = &m->parts[i];
    int b = out->body_of_part[i];
    add_mass(&sums[b], p->mass, p->cg, p->inertia);
    out->bodies[b].nparts++;
  }
  if (payload_kg > 0) {
    const mc_payload *pl = &m->payload;
    double lx = pl->size[0], ly = pl->size[1], lz = pl->size[2];
    /* a uniform box of logs */
    double I[6] = {payload_kg * (ly * ly + lz * lz) / 12, payload_kg * (lx * lx + lz * lz) / 12,
                   payload_kg * (lx * lx + ly * ly) / 12, 0, 0, 0};
    int b = out->body_of_part[pl->part];
    add_mass(&sums[b], payload_kg, pl->cg, I);
    out->payload_mass = payload_kg;
  }
  for (int i = 0; i < m->nwheels; i++) {
    const mc_wheel *w = &m->wheels[i];
    int b = out->nbodies++;
    mc_body *body = &out->bodies[b];
    memcpy(body->name, w->name, MC_NAME_MAX);
    body->wheel = i;
    body->nparts = 1;
    const double *a = w->axis;
    /* I = I_other E + (I_spin - I_other) a a^T */
    double d = w->i_spin - w->i_other;
    double I[6] = {w->i_other + d * a[0] * a[0], w->i_other + d * a[1] * a[1],
                   w->i_other + d * a[2] * a[2], d * a[0] * a[1],
                   d * a[0] * a[2],              d * a[1] * a[2]};
    add_mass(&sums[b], w->mass, w->centre, I);
    out->body_of_wheel[i] = b;
  }
  mass_sum all;
  memset(&all, 0, sizeof all);
  for (int b = 0; b < out->nbodies; b++) {
    finish_mass(&sums[b], &out->bodies[b]);
    add_mass(&all, out->bodies[b].mass, out->bodies[b].cg, out->bodies[b].inertia);
  }
  out->total_mass = all.m;
  for (int k = 0; k < 3; k++) out->cg[k] = all.mc[k] / all.m;
  return SKOG_OK;
}

int mc_joint_body(const mc_machine *m, const mc_assembly *a, int joint, int k) {
  return a->body_of_part[m->joints[joint].part[k]];
}
