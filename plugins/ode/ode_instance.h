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
  /* Within a step: the body's state read on the host's thread, and the
   * tyre's answer from whichever thread stepped it. */
  skog_wheel_state ws;
  const char *bad_state; /* NULL: ws is finite */
  skog_tyre_output next;
  int rc;
} sk_ode_wheel;

/* Worker threads (ode_threads.c). */
typedef struct sk_ode_pool sk_ode_pool;
/* parts - 1 threads that, with the caller, run work(ctx, part, parts). */
int sk_ode_pool_start(sk_ode_pool **out, int parts, void (*work)(void *ctx, int part, int parts),
                      void *ctx);
/* Runs every part (part 0 on the caller) and returns when all are done. */
void sk_ode_pool_run(sk_ode_pool *pool);
/* Stops and joins the threads and frees the pool (NULL is allowed). */
void sk_ode_pool_stop(sk_ode_pool *pool);

struct skog_ode {
  dWorldID world;
  const skog_terrain *terrain; /* the host's */
  sk_ode_wheel *wheels;
  int count, capacity;
  skog_error error; /* outcome of the last attach or step */
  sk_ode_pool *pool; /* NULL: the tyres are stepped on the host's thread */
  double dt;         /* of the step in progress, for the pool's parts */
  skog_soil *soil;   /* the host's, or NULL: the tyres step on the terrain */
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
int sk_ode_set_threads(skog_ode *ode, int threads, skog_error *err);
int sk_ode_set_soil(skog_ode *ode, skog_soil *soil, skog_error *err);
int sk_ode_soil_info(const skog_ode *ode, int wheel_index, skog_soil_tyre_info *info);

#endif
