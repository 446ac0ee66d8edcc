/* The static rig: a non-rolling tyre pressed straight down onto a ground
 * (docs/skog-rig.md). Deflection is the hub's travel from first contact,
 * as a rig measures it: on flat ground r0 minus the hub height. */
#ifndef RIG_PRESS_H
#define RIG_PRESS_H

#include "rig_ground.h"
#include "skog/tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  skog_tyre *tyre;
  const skog_terrain *ground;
  double x;           /* hub x, m */
  double r0;          /* UNLOADED_RADIUS */
  double z_touch;     /* hub height at first contact */
  double max_delta;   /* the deepest deflection the rig presses to */
  long evaluations;   /* tyre steps taken */
} rig_press;

/* A tyre made from params over ground (which must outlive the press), hub
 * at x; finds the height of first contact. */
int rig_press_init(rig_press *p, const skog_tyre_params *params, const skog_terrain *ground,
                   double ground_top, double x, skog_error *err);
/* The press over the ground g, hub at x = 0: g's terrain into *terrain
 * (the caller frees it after the press; NULL when it cannot be built), then
 * rig_press_init over it from g's top. */
int rig_press_on_ground(rig_press *p, const skog_tyre_params *params, const rig_ground *g,
                        skog_terrain **terrain, skog_error *err);
void rig_press_free(rig_press *p);
/* A new tyre from params that differ from the first ones in stiffness,
 * damping or contact-area keys only (not geometry): first contact stays. */
int rig_press_retyre(rig_press *p, const skog_tyre_params *params, skog_error *err);

/* The tyre at rest with the hub delta below first contact: the output of
 * one step from a fresh state (no slip, so no friction). */
int rig_press_at(rig_press *p, double delta, skog_tyre_output *out, skog_error *err);
/* Force on the wheel centre at delta, world frame: vertical fz, along the
 * rig (x) fx. */
int rig_press_force(rig_press *p, double delta, double *fz, double *fx, skog_error *err);

/* The equilibrium by bisection: the smallest deflection at which fz
 * reaches load, to tol (m). The curve is monotone but has steps where an
 * element enters contact; *gap is fz just above minus just below the
 * answer (0 on a smooth part, the step's height when the load falls in a
 * step). SKOG_ERANGE when load is beyond max_delta. */
int rig_press_bisect(rig_press *p, double load, double tol, double *delta, double *gap,
                     skog_error *err);
/* A bracket lo < hi with fz(lo) < load <= fz(hi), hi - lo <= step (m). */
int rig_press_bracket(rig_press *p, double load, double step, double *lo, double *hi,
                      skog_error *err);

#ifdef __cplusplus
}
#endif
#endif
