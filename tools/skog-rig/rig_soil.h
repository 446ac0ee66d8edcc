/* The soil bin of skog-rig's --soil tests (docs/skog-rig.md, "Soft
 * ground"): a flat grid at 1 cm carrying a soil layer (model.md §16), a
 * tyre pressed into it at rest, or rolled along it carrying a load at a
 * prescribed slip; and the rigid wheel's closed forms beside them. */
#ifndef RIG_SOIL_H
#define RIG_SOIL_H

#include "skog/soil.h"

/* The bin: x from -1 m to length + 1 m, y within 1 m of the wheel's plane
 * (which lies between two node rows, as in tests/unit/test_soil_tyre.h). */
typedef struct {
  skog_terrain *bed;
  skog_soil_params *params;
  skog_soil *soil;
  double k_c, k_phi, n, tan_phi, cohesion; /* SI, from the soil file */
} rig_soil;

#define RIG_SOIL_WHEEL_Y 0.005 /* m: the wheel's plane */

/* Loads the soil file (its own one-line errors name file, line and key)
 * and lays it over the bed. */
int rig_soil_open(rig_soil *b, const char *path, double length, skog_error *err);
void rig_soil_close(rig_soil *b);

/* One step of a fresh tyre at rest with its hub at height z above the
 * undisturbed surface, on fresh soil: the tyre's output and what the soil
 * knows of it (the soil is left as that step pressed it). */
int rig_soil_press_at(rig_soil *b, skog_tyre *t, double z, skog_tyre_output *o,
                      skog_soil_tyre_info *info, skog_error *err);
/* The hub height at which the tyre at rest carries load on fresh soil, by
 * bisection to 1e-8 m; the soil left pressed there, *o and *info of that
 * step. SKOG_ERANGE when the load is more than the tyre carries with its
 * hub at 0.4 of its radius r0. */
int rig_soil_press_to(rig_soil *b, skog_tyre *t, double r0, double load, double *z,
                      skog_tyre_output *o, skog_soil_tyre_info *info, skog_error *err);

/* A rigid wheel of radius r and width w at rest carrying load: the
 * sinkage z at which the quadrature of Bekker's sigma over its arc
 * (sinkage r - h / cos(theta) along each ray, as the model's elements
 * take it; modulus k_c/b + k_phi with b the smaller of w and the chord)
 * equals the load. The depth D is not applied. */
double rig_soil_rigid_sinkage(const rig_soil *b, double r, double w, double load);
/* Bekker's closed form for a towed rigid wheel (model.md §16):
 * z0 = [3W / ((3 - n)(k_c + w k_phi) sqrt(2r))]^(2/(2n+1)). */
double rig_soil_bekker_z0(const rig_soil *b, double r, double w, double load);

/* A run of the bin: the wheel carries load on a hub free to move
 * vertically (mass load/g and a damper to the carriage, critical for a
 * 1e6 N/m spring), carried along x at speed from 0 to length, its spin
 * held at speed / (r_roll (1 - slip)), r_roll the tyre's rolling radius of
 * the step before. Fixed steps of dt: the soil is stateful (each step
 * presses it), so no step may be tried and rejected. The means are over
 * the second half of the run, the rut over the part of the track the
 * wheel has left behind in that half. */
typedef struct {
  double slip;      /* asked */
  double slip_tyre; /* the tyre's own slip ratio, mean */
  double fx, fz;    /* N, world frame: fx the drawbar pull (forward > 0) */
  double my;        /* N m: the tyre's moment on the hub about the axle (the drive holds its opposite) */
  double sinkage;   /* m: largest total sinkage under the tyre, mean */
  double rut;       /* m: plastic sinkage along the wheel's centreline, mean */
  double compaction_resistance; /* N: the soil's work per metre rolled */
  double hub_z;     /* m: hub height above the undisturbed surface, mean */
  double deflection; /* m: tyre deflection, mean */
  long steps;
} rig_soil_roll;

int rig_soil_roll_run(rig_soil *b, skog_tyre *t, double r0, double load, double speed, double slip,
                      double length, double dt, rig_soil_roll *out, skog_error *err);

#endif
