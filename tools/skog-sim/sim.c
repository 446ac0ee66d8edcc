/* The simulation object: building it from a sim_config (machine, track,
 * tyres, ODE model, ground), one step, and reading its state. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sim_internal.h"
#include "tool_error.h"

void sim_config_default(sim_config *c) {
  memset(c, 0, sizeof *c);
  c->speed = 1.0;
  c->contact = SIM_CONTACT_SKOG;
  c->solver = SIM_SOLVER_STEP;
  c->threads = 1;
  c->dt = 0.001;
  c->settle = 0.0;
}

const char *sim_contact_name(int contact) {
  return contact == SIM_CONTACT_SKOG ? "skog" : contact == SIM_CONTACT_ODE ? "ode" : "none";
}

static int fail(skog_error *err, int code, const char *fmt, const char *a, const char *b) {
  return tool_fail(err, code, fmt, a, b);
}

/* A tyre path of the machine file, relative to the file's folder. */
static void resolve_path(const char *machine_path, const char *rel, char *out, size_t cap) {
  const char *slash = strrchr(machine_path, '/');
  if (rel[0] == '/' || !slash)
    snprintf(out, cap, "%s", rel);
  else
    snprintf(out, cap, "%.*s/%s", (int)(slash - machine_path), machine_path, rel);
}

static int load_tyres(sim *s, skog_error *err) {
  const mc_machine *m = &s->machine;
  for (int i = 0; i < m->nwheels; i++) {
    char path[2 * MC_PATH_MAX];
    resolve_path(s->cfg.machine_path, m->wheels[i].tyre, path, sizeof path);
    int rc = skog_tyre_params_load(path, &s->tyre[i], err);
    if (rc) return rc;
    for (int k = 0; k < s->cfg.ntyre_set; k++) {
      rc = skog_tyre_params_set(s->tyre[i], s->cfg.tyre_key[k], s->cfg.tyre_value[k], err);
      if (rc) {
        char msg[256];
        snprintf(msg, sizeof msg, "%s", err ? err->message : "");
        return fail(err, rc, "--tyre-set: %.200s%s", msg, "");
      }
    }
    skog_tyre_params_get(s->tyre[i], "UNLOADED_RADIUS", &s->tyre_radius[i]);
    skog_tyre_params_get(s->tyre[i], "WIDTH", &s->tyre_width[i]);
  }
  return SKOG_OK;
}

int sim_create(const sim_config *cfg, sim **out, skog_error *err) {
  *out = NULL;
  if (!(cfg->dt >= 1e-5 && cfg->dt <= 0.01)) {
    if (err) {
      err->code = SKOG_ERANGE;
      snprintf(err->message, sizeof err->message, "--dt: %g s: must be in [1e-5, 0.01]", cfg->dt);
    }
    return SKOG_ERANGE;
  }
  sim *s = calloc(1, sizeof *s);
  if (!s) return fail(err, SKOG_ENOMEM, "out of memory%s%s", "", "");
  s->cfg = *cfg;
  dInitODE2(0);
  dRandSetSeed(0); /* dWorldQuickStep's constraint order: the same every run */
  int rc = mc_load(cfg->machine_path, &s->machine, err);
  if (!rc) rc = mc_assemble(&s->machine, cfg->payload, &s->asm_, err);
  if (!rc && cfg->follow_line && !s->machine.steering.present)
    rc = fail(err, SKOG_EUNSUPPORTED, "--follow-line: %s has no [steering] section%s", cfg->machine_path, "");
  if (!rc && cfg->steer_path) {
    if (!s->machine.steering.present)
      rc = fail(err, SKOG_EUNSUPPORTED, "--steer: %s has no [steering] section%s", cfg->machine_path, "");
    else
      rc = steer_load(cfg->steer_path, &s->steer, err);
  }
  if (!rc) rc = load_tyres(s, err);
  if (!rc) rc = skog_terrain_load(cfg->track_path, &s->terrain, err);
  if (!rc) {
    s->grid.struct_size = sizeof s->grid;
    if (skog_terrain_get_grid(s->terrain, &s->grid) != SKOG_OK)
      rc = fail(err, SKOG_EUNSUPPORTED, "%s: not a grid terrain%s", cfg->track_path, "");
    s->mu0 = s->grid.mu ? s->grid.mu[0] : s->grid.mu_default;
  }
  if (!rc && cfg->soil_path) {
    if (cfg->contact != SIM_CONTACT_SKOG)
      rc = fail(err, SKOG_EUNSUPPORTED, "--soil: needs --contact skog (the Skog tyre)%s%s", "", "");
    if (!rc) rc = skog_soil_params_load(cfg->soil_path, &s->soil_params, err);
    if (!rc) rc = skog_soil_create(s->terrain, s->soil_params, &s->soil, err);
  }
  if (!rc) rc = sim_world_build(s, err);
  if (!rc) rc = sim_contact_setup(s, err);
  if (!rc && cfg->contact != SIM_CONTACT_NONE && cfg->drop == 0) rc = sim_start_at_rest(s, err);
  if (!rc) sim_guard_start(s);
  if (rc) {
    sim_destroy(s);
    return rc;
  }
  *out = s;
  return SKOG_OK;
}

void sim_destroy(sim *s) {
  if (!s) return;
  /* the plug-in's instance before the bodies it holds, the heightfield
   * (geom, then data) before the space it is in */
  if (s->plugin.handle) sim_plugin_unload(&s->plugin);
  skog_soil_free(s->soil);
  skog_soil_params_free(s->soil_params);
  sim_contact_free(s);
  sim_world_free(s);
  for (int i = 0; i < MC_MAX_WHEELS; i++) skog_tyre_params_free(s->tyre[i]);
  skog_terrain_free(s->terrain);
  steer_free(&s->steer);
  dCloseODE();
  free(s);
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int sim_step(sim *s, skog_error *err) {
  sim_control_apply(s);
  double t0 = now();
  if (s->plugin.inst && s->plugin.api->step(s->plugin.inst, s->cfg.dt) != SKOG_OK) {
    skog_error why = {SKOG_EINVAL, "the plug-in's step failed"};
    if (s->plugin.api->last_error && s->plugin.api->struct_size >= sizeof *s->plugin.api)
      s->plugin.api->last_error(s->plugin.inst, &why);
    char when[32];
    snprintf(when, sizeof when, "%.4f", s->t);
    fail(err, why.code, "at t = %s s: %.200s", when, why.message);
    return why.code;
  }
  double t1 = now();
  sim_contact_collide(s);
  if (s->cfg.solver == SIM_SOLVER_QUICK)
    dWorldQuickStep(s->world, s->cfg.dt);
  else
    dWorldStep(s->world, s->cfg.dt);
  double t2 = now();
  s->tyre_seconds += t1 - t0;
  s->ode_seconds += t2 - t1;
  /* read the contact feedback before the contact joints go */
  for (int i = 0; i < s->machine.nwheels; i++) sim_contact_wheel(s, i, &s->wout[i]);
  dJointGroupEmpty(s->contacts);
  s->steps++;
  s->t = (double)s->steps * s->cfg.dt;
  s->distance += sim_speed(s) * s->cfg.dt;
  const dReal *p = dBodyGetPosition(s->body[0]);
  if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2]) || fabs(p[2]) > 1e4) {
    char when[32];
    snprintf(when, sizeof when, "%.4f", s->t);
    return fail(err, SKOG_ERANGE, "the simulation diverged at t = %s s (try a smaller --dt)%s", when, "");
  }
  return sim_guard_check(s, err);
}

/* --- state ------------------------------------------------------------------ */

double sim_time(const sim *s) { return s->t; }
double sim_distance(const sim *s) { return s->distance; }
const mc_machine *sim_machine(const sim *s) { return &s->machine; }
const mc_assembly *sim_assembly(const sim *s) { return &s->asm_; }
double sim_total_mass(const sim *s) { return s->asm_.total_mass; }
double sim_gravity(const sim *s) { return s->machine.gravity; }
int sim_wheel_count(const sim *s) { return s->machine.nwheels; }
double sim_steer_setpoint(const sim *s) { return s->steer_ref; }
const char *sim_plugin_name(const sim *s) {
  return s->plugin.api && s->plugin.api->name ? s->plugin.api->name : "";
}

double sim_speed(const sim *s) {
  dBodyID b = s->body[0];
  dVector3 x;
  dBodyVectorToWorld(b, 1, 0, 0, x);
  double n = hypot(x[0], x[1]);
  if (n < 1e-9) return 0;
  const dReal *v = dBodyGetLinearVel(b);
  return (v[0] * x[0] + v[1] * x[1]) / n;
}

void sim_wheel(const sim *s, int i, sim_wheel_out *out) { *out = s->wout[i]; }

void sim_wheel_centre(const sim *s, int i, double c[3]) {
  const dReal *p = dBodyGetPosition(s->body[s->asm_.body_of_wheel[i]]);
  c[0] = p[0], c[1] = p[1], c[2] = p[2];
}

void sim_body_position(const sim *s, int b, double p[3]) {
  const dReal *q = dBodyGetPosition(s->body[b]);
  p[0] = q[0], p[1] = q[1], p[2] = q[2];
}

double sim_joint_angle(const sim *s, int j, int k) {
  const mc_joint *mj = &s->machine.joints[j];
  if (!s->joint[j]) return 0;
  if (mj->type == MC_JOINT_HINGE) return k == 0 ? dJointGetHingeAngle(s->joint[j]) : 0;
  /* the file's first axis is ODE's axis2 (sim_world.c) */
  return k == 0 ? dJointGetUniversalAngle2(s->joint[j]) : dJointGetUniversalAngle1(s->joint[j]);
}

void sim_pose(const sim *s, double pos[3], double rpy[3]) {
  dBodyID b = s->body[0];
  const dReal *p = dBodyGetPosition(b), *R = dBodyGetRotation(b);
  pos[0] = p[0], pos[1] = p[1], pos[2] = p[2];
  /* R = Rz(yaw) Ry(pitch) Rx(roll); ODE's rows are 4 wide */
  rpy[0] = atan2(R[9], R[10]);
  rpy[1] = asin(fmax(-1.0, fmin(1.0, -R[8])));
  rpy[2] = atan2(R[4], R[0]);
}

double sim_energy(const sim *s) {
  double e = 0, g = s->machine.gravity;
  for (int b = 0; b < s->asm_.nbodies; b++) {
    dBodyID id = s->body[b];
    dMass m;
    dBodyGetMass(id, &m);
    const dReal *v = dBodyGetLinearVel(id), *w = dBodyGetAngularVel(id), *p = dBodyGetPosition(id);
    dVector3 wb; /* angular velocity in the body frame, where the inertia is */
    dBodyVectorFromWorld(id, w[0], w[1], w[2], wb);
    double Iw[3];
    for (int i = 0; i < 3; i++) Iw[i] = m.I[4 * i] * wb[0] + m.I[4 * i + 1] * wb[1] + m.I[4 * i + 2] * wb[2];
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
         0.5 * (wb[0] * Iw[0] + wb[1] * Iw[1] + wb[2] * Iw[2]) + m.mass * g * p[2];
  }
  return e;
}

double sim_clearance(const sim *s) {
  double best = 1e300;
  for (int o = 0; o < s->noutline; o++) {
    const sim_outline *ol = &s->outline[o];
    dBodyID b = s->body[ol->body];
    for (int c = 0; c < 8; c++) {
      double q[3];
      for (int k = 0; k < 3; k++) q[k] = ol->offset[k] + ((c >> k) & 1 ? 0.5 : -0.5) * ol->box[k];
      dVector3 w;
      dBodyGetRelPointPos(b, q[0], q[1], q[2], w);
      skog_terrain_point pt;
      skog_terrain_sample(s->terrain, w[0], w[1], &pt);
      if (w[2] - pt.z < best) best = w[2] - pt.z;
    }
  }
  return s->noutline ? best : 0;
}

int sim_at_edge(const sim *s) {
  for (int i = 0; i < s->machine.nwheels; i++) {
    double c[3];
    dVector3 a;
    const double *ab = s->machine.wheels[i].axis;
    sim_wheel_centre(s, i, c);
    dBodyVectorToWorld(s->body[s->asm_.body_of_wheel[i]], ab[0], ab[1], ab[2], a);
    if (!sim_footprint_inside(s, i, c, a, 0.05)) return 1;
  }
  return 0;
}

void sim_timing(const sim *s, double *tyre_s, double *ode_s, long *steps) {
  *tyre_s = s->tyre_seconds, *ode_s = s->ode_seconds, *steps = s->steps;
}

const skog_soil *sim_soil(const sim *s) { return s->soil; }

int sim_soil_info(const sim *s, int i, skog_soil_tyre_info *info) {
  if (!s->soil || !s->plugin.inst) return SKOG_EKEY;
  return s->plugin.api->soil_info(s->plugin.inst, s->plugin.index[i], info);
}
