/* The MJCF config of an instance: its body, tyre, terrain and axis, each
 * value checked, with a message naming the body and key on failure. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mj_wheel.h"
#include "skog_mujoco.h"

static int fail(char *msg, size_t size, const char *body, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int fail(char *msg, size_t size, const char *body, const char *fmt, ...) {
  int n = snprintf(msg, size, SKOG_MJ_PLUGIN_NAME ": body '%s': ", body);
  va_list ap;
  va_start(ap, fmt);
  if (n >= 0 && (size_t)n < size) vsnprintf(msg + n, size - (size_t)n, fmt, ap);
  va_end(ap);
  return -1;
}

static const char *config(const mjModel *m, int instance, const char *key) {
  const char *v = mj_getPluginConfig(m, instance, key);
  return v && *v ? v : NULL;
}

/* "x y z", three finite numbers, not all zero. */
static int parse_axis(const char *text, double axis[3]) {
  char *end = NULL;
  const char *p = text;
  for (int k = 0; k < 3; k++) {
    errno = 0;
    axis[k] = strtod(p, &end);
    if (end == p || errno || !isfinite(axis[k])) return -1;
    p = end;
  }
  while (*p == ' ' || *p == '\t') p++;
  if (*p) return -1;
  double n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(n > 1e-9)) return -1;
  for (int k = 0; k < 3; k++) axis[k] /= n;
  return 0;
}

static int parse_number(const char *text, double *value) {
  char *end = NULL;
  errno = 0;
  *value = strtod(text, &end);
  return end == text || *end || errno || !isfinite(*value) ? -1 : 0;
}

static mj_terrain_ref *find_shared(const mjModel *m, const mjData *d, int instance,
                                   const char *key) {
  for (int j = 0; j < instance; j++) {
    const mjpPlugin *p = mjp_getPluginAtSlot(m->plugin[j]);
    if (!p || strcmp(p->name, SKOG_MJ_PLUGIN_NAME) != 0 || !d->plugin_data[j]) continue;
    mj_wheel *other = (mj_wheel *)d->plugin_data[j];
    if (strcmp(other->ground->key, key) == 0) return other->ground;
  }
  return NULL;
}

static int make_ground(const mjModel *m, const mjData *d, int instance, mj_wheel *w,
                       const char *body, char *msg, size_t size) {
  const char *file = config(m, instance, "terrain");
  const char *mu_text = config(m, instance, "mu");
  double mu = 0.8;
  if (mu_text && parse_number(mu_text, &mu) != 0)
    return fail(msg, size, body, "mu: '%.40s' is not a number", mu_text);
  if (file && mu_text)
    return fail(msg, size, body, "mu: give the friction in the terrain file, not both");
  char key[512];
  if (file)
    snprintf(key, sizeof key, "file %s", file);
  else
    snprintf(key, sizeof key, "plane mu=%.17g", mu);
  mj_terrain_ref *shared = find_shared(m, d, instance, key);
  if (shared) {
    shared->refs++;
    w->ground = shared;
    return 0;
  }
  mj_terrain_ref *ref = calloc(1, sizeof *ref);
  if (!ref) return fail(msg, size, body, "out of memory");
  skog_error err = {0, ""};
  int rc = file ? skog_terrain_load(file, &ref->terrain, &err)
                : skog_terrain_create_plane(0, 0, 0, mu, &ref->terrain, &err);
  if (rc != SKOG_OK) {
    free(ref);
    return fail(msg, size, body, "%s: %s", file ? "terrain" : "mu", err.message);
  }
  ref->refs = 1;
  snprintf(ref->key, sizeof ref->key, "%s", key);
  w->ground = ref;
  return 0;
}

int mj_wheel_create(const mjModel *m, mjData *d, int instance, mj_wheel **out, char *msg,
                    size_t size) {
  *out = NULL;
  int body = -1;
  for (int b = 0; b < m->nbody; b++)
    if (m->body_plugin[b] == instance) body = b;
  const char *body_name = body >= 0 ? mj_id2name(m, mjOBJ_BODY, body) : NULL;
  char unnamed[32];
  if (!body_name) snprintf(unnamed, sizeof unnamed, "#%d", body), body_name = unnamed;
  if (body <= 0)
    return fail(msg, size, body_name, "the instance must be a <plugin> of a wheel body "
                "(one per wheel), not of the world");
  if (m->opt.integrator == mjINT_RK4)
    return fail(msg, size, body_name, "the RK4 integrator is not supported (it would step the "
                "tyre's states at its intermediate times); use Euler, implicit or implicitfast");

  mj_wheel *w = calloc(1, sizeof *w);
  if (!w) return fail(msg, size, body_name, "out of memory");
  w->body = body;
  w->last_time = NAN;
  const char *axis = config(m, instance, "axis");
  w->axis_body[0] = 0, w->axis_body[1] = 1, w->axis_body[2] = 0;
  if (axis && parse_axis(axis, w->axis_body) != 0) {
    free(w);
    return fail(msg, size, body_name, "axis: '%.60s' is not three finite numbers, not all zero",
                axis);
  }
  const char *tyre_file = config(m, instance, "tyre");
  skog_error err = {0, ""};
  skog_tyre_params *params = NULL;
  int rc = tyre_file ? skog_tyre_params_load(tyre_file, &params, &err)
                     : skog_tyre_params_default(&params, &err);
  if (rc == SKOG_OK) rc = skog_tyre_create(params, &w->tyre, &err);
  skog_tyre_params_free(params);
  if (rc != SKOG_OK) {
    free(w);
    return fail(msg, size, body_name, "tyre: %s", err.message);
  }
  if (make_ground(m, d, instance, w, body_name, msg, size) != 0) {
    skog_tyre_free(w->tyre);
    free(w);
    return -1;
  }
  *out = w;
  return 0;
}

void mj_wheel_free(mj_wheel *w) {
  if (!w) return;
  if (w->ground && --w->ground->refs == 0) {
    skog_terrain_free(w->ground->terrain);
    free(w->ground);
  }
  skog_tyre_free(w->tyre);
  free(w);
}
