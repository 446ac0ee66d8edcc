/* Private: the plug-in instance that create makes and the table's
 * functions share. Internal names start with sk_ode_; only the entry
 * symbol leaves the shared object (skog_ode.map). */
#ifndef SK_ODE_INSTANCE_H
#define SK_ODE_INSTANCE_H

#include "skog_ode.h"

/* One attached wheel: its body, its axis and the tyre stepped for it. */
typedef struct {
  dBodyID body;
  double axis_body[3]; /* unit spin axis in body coordinates */
  skog_tyre *tyre;
  skog_tyre_output out; /* of the last step; zero before the first */
} sk_ode_wheel;

struct skog_ode {
  dWorldID world;
  const skog_terrain *terrain; /* the host's */
  sk_ode_wheel *wheels;
  int count, capacity;
  skog_error error; /* outcome of the last attach or step */
};

/* Stores code and a printf-formatted message in err (if not NULL) and
 * returns code. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int sk_ode_fail(skog_error *err, int code, const char *fmt, ...);
void sk_ode_clear_error(skog_error *err);

/* The table's functions. */
int sk_ode_create(dWorldID world, const skog_terrain *terrain, skog_ode **out, skog_error *err);
int sk_ode_attach(skog_ode *ode, dBodyID wheel, const double axis_body[3],
                  const skog_tyre_params *params, int *wheel_index, skog_error *err);
int sk_ode_step(skog_ode *ode, double dt);
int sk_ode_output(const skog_ode *ode, int wheel_index, skog_tyre_output *out);
int sk_ode_collide(skog_ode *ode, dGeomID a, dGeomID b);
void sk_ode_destroy(skog_ode *ode);
int sk_ode_last_error(const skog_ode *ode, skog_error *err);
int sk_ode_wheel_count(const skog_ode *ode);

#endif
