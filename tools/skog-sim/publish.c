/* The LCM telemetry of a run (publish.h). */
#include "publish.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "outset.h"
#include "sim_internal.h"
#include "tool_error.h"

static int fail(skog_error *err, int code, const char *what, const char *detail) {
  return tool_fail(err, code, "--lcm: %.60s%s%.180s", what, detail ? ": " : "", detail ? detail : "");
}

#ifndef SKOG_SIM_TELEMETRY

int sim_publish_open(const char *url, const sim *s, sim_publish **out, skog_error *err) {
  (void)s;
  *out = NULL;
  return fail(err, SKOG_EUNSUPPORTED, "not supported: skog-sim was built without tools/telemetry", url);
}
int sim_publish_step(sim_publish *p, const sim *s, skog_error *err) {
  (void)p, (void)s, (void)err;
  return SKOG_OK;
}
int sim_publish_close(sim_publish *p, int ok, skog_error *err) {
  (void)p, (void)ok, (void)err;
  return SKOG_OK;
}

#else

#include "skog_telemetry.h"

struct sim_publish {
  skog_telemetry *tel;
  char path[4096], tmp[4096 + 32]; /* a log file: its name and the temporary */
  int nbogies;
  int bogie_joint[MC_MAX_JOINTS];
  double bogie[MC_MAX_JOINTS], wheel_speed[MC_MAX_WHEELS];
  const char *names[MC_MAX_WHEELS];
  skog_tyre_output out[MC_MAX_WHEELS];
  skog_soil_tyre_info soil[MC_MAX_WHEELS];
  double rut[MC_MAX_WHEELS];
};

/* The URL the module gets: a log file's temporary in place of its path. */
static int log_url(sim_publish *p, const char *url, char *buf, size_t n, skog_error *err) {
  const char *path = url, *query = "?mode=w";
  size_t len = strlen(url);
  if (strstr(url, "://")) {
    if (strncmp(url, "file://", 7) != 0) return snprintf(buf, n, "%s", url) < (int)n ? SKOG_OK : fail(err, SKOG_EINVAL, "URL too long", NULL);
    path = url + 7;
    const char *q = strchr(path, '?');
    len = q ? (size_t)(q - path) : strlen(path);
    query = q ? q : "";
    /* the log is written whole, to a temporary: appending to one that is
     * there would silently replace it instead */
    if (q && strcmp(q, "?mode=w") != 0)
      return fail(err, SKOG_EINVAL, "appending or other modes are not supported (only ?mode=w)", q);
  }
  if (len == 0 || len >= sizeof p->path) return fail(err, SKOG_EINVAL, "no log path in", url);
  memcpy(p->path, path, len);
  p->path[len] = '\0';
  if (outset_reserve(p->path, p->tmp, sizeof p->tmp)) return fail(err, SKOG_EIO, "cannot write the log", outset_error());
  if (snprintf(buf, n, "file://%s%s", p->tmp, query) >= (int)n) return fail(err, SKOG_EINVAL, "URL too long", NULL);
  return SKOG_OK;
}

int sim_publish_open(const char *url, const sim *s, sim_publish **out, skog_error *err) {
  *out = NULL;
  sim_publish *p = calloc(1, sizeof *p);
  if (!p) return fail(err, SKOG_ENOMEM, "out of memory", NULL);
  char u[8192];
  int rc = log_url(p, url, u, sizeof u, err);
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = u;
  if (!rc) {
    /* liblcm prints its own complaint on stderr; ours is the one line */
    fflush(stderr);
    int saved = dup(2), null = open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0) dup2(null, 2);
    rc = skog_telemetry_open(&opt, &p->tel, err);
    if (saved >= 0 && null >= 0) dup2(saved, 2);
    if (saved >= 0) close(saved);
    if (null >= 0) close(null);
    if (rc && err) {
      char msg[sizeof err->message];
      memcpy(msg, err->message, sizeof msg);
      snprintf(err->message, sizeof err->message, "--lcm: %.230s", msg);
    }
  }
  const mc_machine *m = sim_machine(s);
  for (int j = 0; j < m->njoints; j++)
    if (m->joints[j].role != MC_ROLE_NONE) p->bogie_joint[p->nbogies++] = j;
  for (int i = 0; i < m->nwheels; i++) p->names[i] = m->wheels[i].name;
  if (!rc) {
    skog_telemetry_run run = SKOG_TELEMETRY_RUN_INIT;
    run.machine = m->name;
    run.contact = sim_contact_name(s->cfg.contact);
    run.dt = s->cfg.dt;
    run.ntyres = m->nwheels;
    run.tyre_names = p->names;
    rc = skog_telemetry_run_info(p->tel, &run, err);
  }
  if (rc) {
    sim_publish_close(p, 0, NULL);
    return rc;
  }
  *out = p;
  return SKOG_OK;
}

int sim_publish_step(sim_publish *p, const sim *s, skog_error *err) {
  if (!p) return SKOG_OK;
  const mc_machine *m = sim_machine(s);
  int rc = skog_telemetry_begin_step(p->tel, s->steps, sim_time(s), sim_distance(s));
  if (rc) return fail(err, rc, "telemetry step refused", NULL);
  if (skog_telemetry_due(p->tel, SKOG_TELEMETRY_TYRES)) {
    for (int i = 0; i < m->nwheels; i++) sim_tyre_output(s, i, &p->out[i]);
    if ((rc = skog_telemetry_tyres(p->tel, p->out, (size_t)m->nwheels, err)) < 0) return rc;
  }
  if (sim_soil(s) && skog_telemetry_due(p->tel, SKOG_TELEMETRY_SOIL)) {
    /* soft ground: each tyre's sinkage and compaction resistance, and the
     * rut at its contact point */
    skog_telemetry_soil_state so = SKOG_TELEMETRY_SOIL_STATE_INIT;
    for (int i = 0; i < m->nwheels; i++) {
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      p->soil[i] = (skog_soil_tyre_info)SKOG_SOIL_TYRE_INFO_INIT;
      sim_soil_info(s, i, &p->soil[i]); /* zeroed until the tyre has stepped on it */
      sim_tyre_output(s, i, &o);
      p->rut[i] = 0;
      skog_soil_sinkage(sim_soil(s), o.contact_point[0], o.contact_point[1], &p->rut[i], NULL);
    }
    skog_soil_stats_get(sim_soil(s), &so.stats);
    so.ntyres = m->nwheels, so.tyres = p->soil, so.rut_depth = p->rut;
    if ((rc = skog_telemetry_soil(p->tel, &so, err)) < 0) return rc;
  }
  if (skog_telemetry_due(p->tel, SKOG_TELEMETRY_STATE)) {
    skog_telemetry_machine st = SKOG_TELEMETRY_MACHINE_INIT;
    double rpy[3], pos[3];
    sim_pose(s, pos, rpy);
    const dReal *v = dBodyGetLinearVel(s->body[0]), *w = dBodyGetAngularVel(s->body[0]);
    st.speed = sim_speed(s);
    for (int k = 0; k < 3; k++)
      st.position[k] = pos[k], st.velocity[k] = v[k], st.rpy[k] = rpy[k], st.angular_velocity[k] = w[k];
    if (m->steering.present) {
      st.articulation_yaw = sim_joint_angle(s, m->steering.joint, 0);
      st.articulation_roll = sim_joint_angle(s, m->steering.joint, 1);
    }
    for (int k = 0; k < p->nbogies; k++) p->bogie[k] = sim_joint_angle(s, p->bogie_joint[k], 0);
    for (int i = 0; i < m->nwheels; i++) p->wheel_speed[i] = s->wout[i].omega;
    st.nbogies = p->nbogies, st.bogie_pitch = p->bogie;
    st.nwheels = m->nwheels, st.wheel_speed = p->wheel_speed;
    if ((rc = skog_telemetry_state(p->tel, &st, err)) < 0) return rc;
  }
  return SKOG_OK;
}

int sim_publish_close(sim_publish *p, int ok, skog_error *err) {
  (void)err;
  if (!p) return SKOG_OK;
  skog_telemetry_close(p->tel); /* flushes the log */
  /* the log waits for outset_publish with the run's other outputs */
  if (p->tmp[0] && !ok) outset_drop(p->tmp);
  free(p);
  return SKOG_OK;
}

#endif
