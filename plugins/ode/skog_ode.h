/* The Skog force plug-in for ODE (Open Dynamics Engine, double precision).
 *
 * ODE has no plug-in mechanism, so this one brings its own: the shared
 * object libskog_ode.so exports one symbol, skog_ode_plugin_entry, which
 * returns a versioned, append-only table of functions. A host dlopens the
 * plug-in, asks for the table with the ABI version it was compiled for, and
 * then, per ODE world:
 *
 *   create  an instance for the world and a skog terrain (z up);
 *   attach  a tyre to each wheel body (spin axis in body coordinates);
 *   step    before every dWorldStep / dWorldQuickStep: adds each tyre's
 *           force and moment to its wheel body (ODE clears the force
 *           accumulators at every step, so this is called every step);
 *   output  reads a wheel's last skog_tyre_output;
 *   collide in the near callback: 1 when a wheel is in the pair, so that
 *           the host adds no ODE contact for it (the tyre is the contact);
 *   destroy frees the instance (never the world, bodies or terrain).
 *
 * The terrain and the parameters stay the host's: the plug-in keeps a
 * pointer to the terrain (which must outlive the instance and not change)
 * and copies the tyre parameters. The host keeps ownership of the bodies
 * and must destroy the instance before it destroys an attached body.
 * An instance is used by one thread at a time; instances share nothing.
 * See plugins/ode/README.md and plugins/ode/example_host.c. */
#ifndef SKOG_ODE_H
#define SKOG_ODE_H

#include <stddef.h>

#include <ode/ode.h>
#include <skog/skog.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The table layout this header describes. A host passes it to the entry;
 * a plug-in serves every version from 1 up to its own, because the table
 * only grows at the end. */
#define SKOG_ODE_ABI_VERSION 1

/* The name a host looks up with dlsym. */
#define SKOG_ODE_ENTRY_SYMBOL "skog_ode_plugin_entry"

#if defined(__GNUC__) && __GNUC__ >= 4
#define SKOG_ODE_API __attribute__((visibility("default")))
#else
#define SKOG_ODE_API
#endif

typedef struct skog_ode skog_ode; /* one instance per ODE world */

typedef struct {
  size_t struct_size;   /* grows only at the end: check it covers what you call */
  unsigned abi_version; /* SKOG_ODE_ABI_VERSION of the plug-in */
  const char *name;     /* "skog_ode <skog version>" */

  /* A new instance for world and terrain (neither may be NULL). Refuses an
   * ODE that is not double precision (SKOG_EUNSUPPORTED). The host has
   * called dInitODE2 before. */
  int (*create)(dWorldID world, const skog_terrain *terrain, skog_ode **out, skog_error *err);

  /* Attaches a tyre to wheel, a body of the instance's world not attached
   * yet. axis_body: the spin axis in body coordinates, pointing to the
   * wheel's left (finite, non-zero; normalised here). params: the tyre
   * (copied; NULL: the library's default tyre). The wheel's centre is the
   * body's position (its centre of mass). *wheel_index: 0, 1, 2, ... in
   * the order of attachment. */
  int (*attach)(skog_ode *ode, dBodyID wheel, const double axis_body[3],
                const skog_tyre_params *params, int *wheel_index, skog_error *err);

  /* Steps every tyre by dt (> 0) from its body's state and adds the force
   * and moment on the wheel centre (world frame) to the body. A wheel
   * whose state or tyre step is invalid gets nothing added (never NaN);
   * the other wheels still get theirs. Returns SKOG_OK, or the code of the
   * first wheel that failed, with last_error naming its index. A disabled
   * body's tyre is stepped (its output stays current) but no force is
   * added to it. */
  int (*step)(skog_ode *ode, double dt);

  /* Copies the last output of a wheel into out, no more than
   * out->struct_size bytes (which must cover struct_size itself). Before the
   * first step, and after a failed step of that wheel, the output is zero. */
  int (*output)(const skog_ode *ode, int wheel_index, skog_tyre_output *out);

  /* 1 if either geom belongs to (dGeomGetBody) an attached wheel body, so
   * the near callback adds no contact for the pair; 0 otherwise (also for
   * NULL geoms, spaces and static geoms). */
  int (*collide)(skog_ode *ode, dGeomID a, dGeomID b);

  /* Frees the instance; NULL is allowed. */
  void (*destroy)(skog_ode *ode);

  /* --- added after the architecture's table (still ABI version 1) --- */

  /* Copies the outcome of this instance's last attach or step into err:
   * code SKOG_OK and an empty message if it succeeded, else the code and a
   * message naming the wheel index. Returns err->code (SKOG_EINVAL for
   * NULL arguments). */
  int (*last_error)(const skog_ode *ode, skog_error *err);

  /* Number of attached wheels (0 for NULL). */
  int (*wheel_count)(const skog_ode *ode);

  /* Steps the tyres on `threads` threads (1 to 64, the host's own one of
   * them; 1, the default, steps them on the host's thread). ODE is only
   * ever called from the host's thread, inside step, and the results are
   * bit-identical to one thread. SKOG_ERANGE, or SKOG_ENOMEM if the threads
   * cannot be started (the instance then steps on one). */
  int (*set_threads)(skog_ode *ode, int threads, skog_error *err);

  /* --- added for soft ground (libskog 0.2, still ABI version 1) --- */

  /* The tyres step on soil (skog_tyre_step_soil) instead of the
   * instance's terrain; NULL: back to the terrain. The soil stays the
   * host's and must outlive its use here. A soil has state: each step
   * its tyres begin on the soil as the step found it (on set_threads'
   * threads), then their steps are taken into it one after another in
   * the order of attachment (skog_tyre_step_soil_begin and _commit), so
   * the run is the same on any number of threads. */
  int (*set_soil)(skog_ode *ode, skog_soil *soil, skog_error *err);

  /* What the soil knows of a wheel's tyre (sinkage, compaction
   * resistance): SKOG_EKEY when it has not stepped on the soil. */
  int (*soil_info)(const skog_ode *ode, int wheel_index, skog_soil_tyre_info *info);
} skog_ode_plugin;

/* The table for a host compiled against host_abi_version, or NULL when the
 * plug-in does not serve that version (0, or newer than the plug-in's). */
SKOG_ODE_API const skog_ode_plugin *skog_ode_plugin_entry(unsigned host_abi_version);

/* The entry's type, for dlsym. */
typedef const skog_ode_plugin *(*skog_ode_plugin_entry_fn)(unsigned host_abi_version);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_ODE_H */
