/* An instance of the plug-in: creating it for a world and a terrain,
 * attaching tyres to wheel bodies, reading outputs, the near-callback
 * filter, freeing it. The per-step work is in ode_step.c. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ode_instance.h"

static const skog_tyre_output sk_ode_zero_output = SKOG_TYRE_OUTPUT_INIT;

int sk_ode_create(dWorldID world, const skog_terrain *terrain, skog_ode **out, skog_error *err) {
  sk_ode_clear_error(err);
  if (!out) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode create: out is NULL");
  *out = NULL;
  if (!world) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode create: world is NULL");
  if (!terrain) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode create: terrain is NULL");
  /* The libode loaded at run time may not be the one compiled against. */
  if (!dCheckConfiguration("ODE_double_precision"))
    return sk_ode_fail(err, SKOG_EUNSUPPORTED,
                       "skog_ode create: the loaded ODE is not double precision "
                       "(configuration \"%s\"); the plug-in needs dDOUBLE",
                       dGetConfiguration());
  skog_ode *ode = calloc(1, sizeof *ode);
  if (!ode) return sk_ode_fail(err, SKOG_ENOMEM, "skog_ode create: out of memory");
  ode->world = world;
  ode->terrain = terrain;
  *out = ode;
  return SKOG_OK;
}

/* The index of body's wheel, or -1. */
static int find_wheel(const skog_ode *ode, dBodyID body) {
  for (int i = 0; i < ode->count; i++)
    if (ode->wheels[i].body == body) return i;
  return -1;
}

/* Unit axis from a finite, non-zero vector; 0 if there is none. */
static int normalise_axis(const double in[3], double out[3]) {
  if (!isfinite(in[0]) || !isfinite(in[1]) || !isfinite(in[2])) return 0;
  /* hypot-style scaling: no overflow for huge, finite components */
  double m = fmax(fabs(in[0]), fmax(fabs(in[1]), fabs(in[2])));
  if (!(m > 0)) return 0;
  double x = in[0] / m, y = in[1] / m, z = in[2] / m;
  double n = sqrt(x * x + y * y + z * z);
  out[0] = x / n;
  out[1] = y / n;
  out[2] = z / n;
  return 1;
}

static int attach_fail(skog_ode *ode, skog_error *err, int code, const char *what) {
  sk_ode_fail(&ode->error, code, "skog_ode attach: %s", what);
  if (err) *err = ode->error;
  return code;
}

int sk_ode_attach(skog_ode *ode, dBodyID wheel, const double axis_body[3],
                  const skog_tyre_params *params, int *wheel_index, skog_error *err) {
  sk_ode_clear_error(err);
  if (!ode) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode attach: instance is NULL");
  sk_ode_clear_error(&ode->error);
  if (wheel_index) *wheel_index = -1;
  if (!wheel) return attach_fail(ode, err, SKOG_EINVAL, "wheel body is NULL");
  if (!axis_body) return attach_fail(ode, err, SKOG_EINVAL, "axis_body is NULL");
  double axis[3];
  if (!normalise_axis(axis_body, axis))
    return attach_fail(ode, err, SKOG_EINVAL, "axis_body is not a finite, non-zero vector");
  if (dBodyGetWorld(wheel) != ode->world)
    return attach_fail(ode, err, SKOG_EINVAL, "the wheel body belongs to another world");
  if (find_wheel(ode, wheel) >= 0)
    return attach_fail(ode, err, SKOG_EINVAL, "the wheel body has a tyre attached already");
  if (ode->count == INT_MAX) return attach_fail(ode, err, SKOG_ERANGE, "too many wheels");

  if (ode->count == ode->capacity) {
    int cap = ode->capacity ? (ode->capacity > INT_MAX / 2 ? INT_MAX : 2 * ode->capacity) : 8;
    sk_ode_wheel *grown = realloc(ode->wheels, (size_t)cap * sizeof *grown);
    if (!grown) return attach_fail(ode, err, SKOG_ENOMEM, "out of memory for wheels");
    ode->wheels = grown;
    ode->capacity = cap;
  }

  /* The tyre copies what it needs of the parameters, so the host's set may
   * go away after this call. */
  skog_tyre_params *own_default = NULL;
  skog_error tyre_err;
  sk_ode_clear_error(&tyre_err);
  int rc = SKOG_OK;
  if (!params) {
    rc = skog_tyre_params_default(&own_default, &tyre_err);
    params = own_default;
  }
  skog_tyre *tyre = NULL;
  if (rc == SKOG_OK) rc = skog_tyre_create(params, &tyre, &tyre_err);
  skog_tyre_params_free(own_default);
  if (rc != SKOG_OK) {
    sk_ode_fail(&ode->error, rc, "skog_ode attach: wheel %d: tyre: %s", ode->count,
                tyre_err.message[0] ? tyre_err.message : skog_strerror(rc));
    if (err) *err = ode->error;
    return rc;
  }

  sk_ode_wheel *w = &ode->wheels[ode->count];
  w->body = wheel;
  memcpy(w->axis_body, axis, sizeof axis);
  w->tyre = tyre;
  w->out = sk_ode_zero_output;
  if (wheel_index) *wheel_index = ode->count;
  ode->count++;
  return SKOG_OK;
}

int sk_ode_output(const skog_ode *ode, int wheel_index, skog_tyre_output *out) {
  if (!ode || !out || out->struct_size < sizeof out->struct_size) return SKOG_EINVAL;
  if (wheel_index < 0 || wheel_index >= ode->count) return SKOG_EINVAL;
  /* No more than the caller's size, which stays the caller's. */
  size_t caller = out->struct_size;
  size_t n = caller < sizeof *out ? caller : sizeof *out;
  memcpy(out, &ode->wheels[wheel_index].out, n);
  out->struct_size = caller;
  return SKOG_OK;
}

/* A geom's body, without handing ODE a NULL (its asserts abort). */
static dBodyID geom_body(dGeomID g) { return g ? dGeomGetBody(g) : NULL; }

int sk_ode_collide(skog_ode *ode, dGeomID a, dGeomID b) {
  if (!ode) return 0;
  dBodyID ba = geom_body(a), bb = geom_body(b);
  return (ba && find_wheel(ode, ba) >= 0) || (bb && find_wheel(ode, bb) >= 0);
}

void sk_ode_destroy(skog_ode *ode) {
  if (!ode) return;
  sk_ode_pool_stop(ode->pool);
  for (int i = 0; i < ode->count; i++) skog_tyre_free(ode->wheels[i].tyre);
  free(ode->wheels);
  free(ode);
}

int sk_ode_last_error(const skog_ode *ode, skog_error *err) {
  if (!err) return SKOG_EINVAL;
  if (!ode) return sk_ode_fail(err, SKOG_EINVAL, "skog_ode last_error: instance is NULL");
  *err = ode->error;
  return err->code;
}

int sk_ode_wheel_count(const skog_ode *ode) { return ode ? ode->count : 0; }
