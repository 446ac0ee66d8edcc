/* The dynamic rig: a wheel on a hub of mass m on a vertical suspension,
 * carried along x at constant speed over a ground, integrated by SUNDIALS
 * CVODE (BDF). docs/skog-rig.md, "dynamic", describes the coupling of the
 * stateful tyre step with the adaptive integrator and its error. */
#ifndef RIG_DYNAMIC_H
#define RIG_DYNAMIC_H

#include <stddef.h>

#include "skog/tyre.h"

typedef struct {
  double speed;     /* m/s, of the carriage along +x */
  double load;      /* N: the static vertical load on the tyre */
  double mass;      /* kg: hub and wheel, moving vertically */
  double inertia;   /* kg m^2: the wheel about its axis (free spin) */
  double k_susp;    /* N/m: suspension spring about z_ref */
  double c_susp;    /* N s/m: suspension damper */
  double gravity;   /* m/s^2 */
  double x_from, x_to; /* m: the hub's run */
  double sync_dt;   /* s: the interval at which the tyre's states advance */
  double out_dt;    /* s: the interval of the samples (a multiple of sync_dt) */
  double rtol;      /* CVODE's relative tolerance */
  int spin_free;    /* 1: free on its bearing (inertia); 0: held at omega_start */
  double z_start, vz_start, omega_start; /* the initial state */
  double z_ref;     /* m: hub height at which the spring holds the preload */
  int progress;     /* 1: a progress line on stderr */
} rig_dyn_config;

typedef struct {
  double t, x, z, vz, omega;
  double fz, fx, my;  /* the tyre's force and spin moment on the hub, world frame */
  double fz_radial;   /* fz without friction: what the integrator saw between syncs */
  double slip, deflection, area_elements;
  int elements;
} rig_dyn_sample;

typedef struct {
  long steps, rhs, jac_rhs, err_fails, conv_fails, syncs;
  double last_h;
} rig_dyn_stats;

/* Runs the rig; *samples (malloc'd, the caller frees) every out_dt from
 * t = 0 to the end of the run. */
int rig_dynamic_run(const skog_tyre_params *params, const skog_terrain *ground,
                    const rig_dyn_config *cfg, rig_dyn_sample **samples, size_t *count,
                    rig_dyn_stats *stats, skog_error *err);

#endif
