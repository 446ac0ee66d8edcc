/* The ground under the wheels, three ways:
 *   skog  the Skog tyre through the ODE plug-in (the plug-in adds the tyre
 *         forces; the near callback asks it to keep ODE's contact away);
 *   ode   ODE's own contact: the grid as a dHeightfield, the wheels as
 *         cylinders, what an ODE user does today (the baseline);
 *   none  no ground at all: ODE's bare cost.
 * Parts other than wheels have no ground contact in any mode (their ground
 * clearance is reported instead). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim_internal.h"

/* --contact ode: one wheel's vertical stiffness and damping, shared by its
 * contact points; the Skog tyre's flat-ground stiffness near its static
 * load (about 0.4 MN/m at 4-8 cm) and a damping ratio near 0.2 for a
 * quarter of the machine. */
#define ODE_WHEEL_K 4.0e5
#define ODE_WHEEL_C 1.0e4

int sim_contact_setup(sim *s, skog_error *err) {
  /* ODE's heightfield of the grid, as any ODE host would make it */
  if (s->cfg.contact == SIM_CONTACT_ODE)
    return skog_ode_heightfield_create(s->space, s->terrain, &s->hf, err);
  if (s->cfg.contact != SIM_CONTACT_SKOG) return SKOG_OK;
  int rc = sim_plugin_load(&s->plugin, s->cfg.plugin_path, err);
  if (rc) return rc;
  rc = s->plugin.api->create(s->world, s->terrain, &s->plugin.inst, err);
  if (rc) return rc;
  for (int i = 0; i < s->machine.nwheels; i++) {
    const mc_wheel *w = &s->machine.wheels[i];
    /* the body frame is the machine frame: the file's axis is the body axis */
    rc = s->plugin.api->attach(s->plugin.inst, s->body[s->asm_.body_of_wheel[i]], w->axis,
                               s->tyre[i], &s->plugin.index[i], err);
    if (rc) return rc;
  }
  if (s->soil) {
    const skog_ode_plugin *api = s->plugin.api;
    if (api->struct_size < offsetof(skog_ode_plugin, soil_info) + sizeof api->soil_info ||
        !api->set_soil || !api->soil_info) {
      if (err) {
        err->code = SKOG_EUNSUPPORTED;
        snprintf(err->message, sizeof err->message, "--soil: the plug-in has no set_soil");
      }
      return SKOG_EUNSUPPORTED;
    }
    rc = api->set_soil(s->plugin.inst, s->soil, err);
    if (rc) return rc;
  }
  if (s->cfg.threads > 1) {
    /* an entry appended to the plug-in's table: an older plug-in lacks it */
    const skog_ode_plugin *api = s->plugin.api;
    if (api->struct_size < offsetof(skog_ode_plugin, set_threads) + sizeof api->set_threads ||
        !api->set_threads) {
      if (err) {
        err->code = SKOG_EUNSUPPORTED;
        snprintf(err->message, sizeof err->message, "--threads: the plug-in has no set_threads");
      }
      return SKOG_EUNSUPPORTED;
    }
    rc = api->set_threads(s->plugin.inst, s->cfg.threads, err);
    if (rc) return rc;
  }
  return SKOG_OK;
}

static int wheel_of_geom(const sim *s, dGeomID g) {
  for (int i = 0; i < s->machine.nwheels; i++)
    if (s->wheel_geom[i] == g) return i;
  return -1;
}

static void ode_contact(sim *s, dGeomID wheel_geom, int i) {
  dContact c[SIM_MAX_CONTACTS];
  int n = dCollide(wheel_geom, s->hf.geom, SIM_MAX_CONTACTS, &c[0].geom, sizeof c[0]);
  if (n <= 0) return;
  double h = s->cfg.dt, k = ODE_WHEEL_K / n, d = ODE_WHEEL_C / n;
  double mu = s->cfg.ode_mu > 0 ? s->cfg.ode_mu : s->mu0;
  dBodyID wb = dGeomGetBody(wheel_geom);
  for (int q = 0; q < n; q++) {
    if (s->ncontact >= MC_MAX_WHEELS * SIM_MAX_CONTACTS) break;
    c[q].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c[q].surface.mu = mu;
    c[q].surface.soft_erp = h * k / (h * k + d);
    c[q].surface.soft_cfm = 1.0 / (h * k + d);
    dJointID j = dJointCreateContact(s->world, s->contacts, &c[q]);
    /* the ground is geom 2: the normal points into the wheel as given */
    dJointAttach(j, wb, 0);
    int slot = s->ncontact++;
    dJointSetFeedback(j, &s->feedback[slot]);
    s->contact_wheel[slot] = i;
    memcpy(s->contact_normal[slot], c[q].geom.normal, 3 * sizeof(double));
    if (c[q].geom.depth > s->contact_depth[i]) s->contact_depth[i] = c[q].geom.depth;
  }
}

static void near_callback(void *data, dGeomID a, dGeomID b) {
  sim *s = data;
  if (s->plugin.inst && s->plugin.api->collide(s->plugin.inst, a, b)) return; /* the tyre's pair */
  if (s->cfg.contact != SIM_CONTACT_ODE) return;
  /* the machine does not collide with itself; only wheels touch the ground */
  int ia = wheel_of_geom(s, a), ib = wheel_of_geom(s, b);
  if (a == s->hf.geom && ib >= 0) ode_contact(s, b, ib);
  if (b == s->hf.geom && ia >= 0) ode_contact(s, a, ia);
}

void sim_contact_collide(sim *s) {
  s->ncontact = 0;
  memset(s->contact_depth, 0, sizeof s->contact_depth);
  dSpaceCollide(s->space, s, near_callback);
}

/* ISO 8855 tyre frame of a wheel: x forward (a x z), y the axis on the
 * ground plane, z up. */
static void tyre_frame(const double a[3], double x[3], double y[3]) {
  x[0] = a[1], x[1] = -a[0], x[2] = 0;
  double n = hypot(x[0], x[1]);
  if (n < 1e-9) x[0] = 1, x[1] = 0, n = 1;
  x[0] /= n, x[1] /= n;
  y[0] = -x[1], y[1] = x[0], y[2] = 0; /* z x x */
}

void sim_contact_wheel(const sim *s, int i, sim_wheel_out *out) {
  memset(out, 0, sizeof *out);
  dBodyID wb = s->body[s->asm_.body_of_wheel[i]];
  out->omega = dJointGetHingeAngleRate(s->wheel_joint[i]);
  if (s->cfg.contact == SIM_CONTACT_SKOG) {
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    if (s->plugin.api->output(s->plugin.inst, s->plugin.index[i], &o) != SKOG_OK) return;
    out->fx = o.fx, out->fy = o.fy, out->fz = o.fz, out->fz_world = o.force[2];
    /* the tyre frame of the output (model.md §1): z_t the contact normal,
     * x_t = normalize(a x z_t), y_t = z_t x x_t */
    const double *n = o.contact_normal;
    dVector3 a;
    dBodyVectorToWorld(wb, s->machine.wheels[i].axis[0], s->machine.wheels[i].axis[1],
                       s->machine.wheels[i].axis[2], a);
    double xt[3] = {a[1] * n[2] - a[2] * n[1], a[2] * n[0] - a[0] * n[2], a[0] * n[1] - a[1] * n[0]};
    double len = sqrt(sim_dot(xt, xt));
    if (o.elements_in_contact > 0 && len > 1e-9) {
      for (int k = 0; k < 3; k++) xt[k] /= len;
      double yt_z = n[0] * xt[1] - n[1] * xt[0];
      double nz = n[2] < -1 ? -1 : n[2] > 1 ? 1 : n[2];
      out->fz_world_normal = o.fz * nz, out->slope = acos(nz);
      out->fz_world_friction = o.fx * xt[2] + o.fy * yt_z;
    }
    out->slip = o.slip_ratio, out->slip_angle = o.slip_angle;
    out->deflection = o.deflection;
    out->area_superellipse = o.area_superellipse, out->area_elements = o.area_elements;
    out->pressure = o.mean_pressure;
    out->in_contact = o.elements_in_contact;
    return;
  }
  if (s->cfg.contact != SIM_CONTACT_ODE) return;
  double F[3] = {0, 0, 0};
  int n = 0;
  for (int q = 0; q < s->ncontact; q++) {
    if (s->contact_wheel[q] != i) continue;
    for (int k = 0; k < 3; k++) F[k] += s->feedback[q].f1[k];
    n++;
  }
  dVector3 a;
  double x[3], y[3];
  dBodyVectorToWorld(wb, s->machine.wheels[i].axis[0], s->machine.wheels[i].axis[1],
                     s->machine.wheels[i].axis[2], a);
  tyre_frame(a, x, y);
  out->fx = sim_dot(F, x), out->fy = sim_dot(F, y), out->fz = F[2], out->fz_world = F[2];
  out->fz_world_normal = F[2]; /* ODE's contact: fz is the vertical itself */
  out->deflection = s->contact_depth[i];
  out->in_contact = n;
  /* slip as the Skog tyre defines it, from the rolling radius r0 - depth */
  const dReal *v = dBodyGetLinearVel(wb);
  double vx = v[0] * x[0] + v[1] * x[1];
  double V = out->omega * (s->tyre_radius[i] - out->deflection);
  double den = fmax(fmax(fabs(V), fabs(vx)), 0.05);
  out->slip = n ? (V - vx) / den : 0;
  double vy = v[0] * y[0] + v[1] * y[1];
  out->slip_angle = n ? atan2(vy, fmax(fabs(vx), 0.05)) : 0;
}

void sim_tyre_output(const sim *s, int i, skog_tyre_output *o) {
  skog_tyre_output zero = SKOG_TYRE_OUTPUT_INIT;
  *o = zero;
  if (s->cfg.contact == SIM_CONTACT_SKOG && s->plugin.inst) {
    s->plugin.api->output(s->plugin.inst, s->plugin.index[i], o);
    return;
  }
  /* ODE's contact: what its feedback gives, in the tyre frame */
  const sim_wheel_out *w = &s->wout[i];
  o->fx = w->fx, o->fy = w->fy, o->fz = w->fz;
  o->slip_ratio = w->slip, o->slip_angle = w->slip_angle, o->deflection = w->deflection;
  o->rolling_radius = s->tyre_radius[i] - w->deflection;
  o->elements_in_contact = w->in_contact;
  if (w->in_contact) o->flags |= SKOG_TYRE_CONTACT;
}

void sim_contact_free(sim *s) { skog_ode_heightfield_destroy(&s->hf); }
