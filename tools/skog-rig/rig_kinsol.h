/* The static equilibrium by SUNDIALS KINSOL: the deflection at which the
 * pressed tyre carries a load (docs/skog-rig.md, "static"). */
#ifndef RIG_KINSOL_H
#define RIG_KINSOL_H

#include "rig_press.h"

typedef struct {
  int kinsol;       /* 1: KINSOL's Newton converged; 0: the load is in a step of the
                       curve and the answer is the bisection's */
  int flag;         /* KINSOL's return flag */
  long iterations;  /* Newton iterations */
  long evaluations; /* force evaluations by KINSOL */
  double residual;  /* |fz - load| / load at the answer (KINSOL's) */
  double gap;       /* N: the step of the curve the load falls in (0 on a smooth part) */
} rig_equilibrium_info;

/* Relative force tolerance of KINSOL's Newton (fnormtol). */
#define RIG_KINSOL_FTOL 1e-11

/* *delta with fz(delta) = load. Starts KINSOL from the linear interpolation
 * of a 5 mm bracket; if Newton does not converge (the load falls in a step
 * of the curve, where there is no root), the answer is the bisection's
 * (rig_press_bisect) and info->kinsol is 0. */
int rig_equilibrium(rig_press *p, double load, double *delta, rig_equilibrium_info *info,
                    skog_error *err);

#endif
