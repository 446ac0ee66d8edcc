/* skog-sim's simulation: a machine description built in ODE over a track,
 * with the Skog tyre (through the ODE plug-in), ODE's own cylinder contact,
 * or no ground at all, driven by a speed and a steering controller.
 *
 * sim_create builds everything from a sim_config; sim_step advances one
 * step; sim_wheel / sim_joint_angle / sim_energy read the state. The run
 * loop, the CSV and the summary are in sim_run.c and sim_report.c; tests
 * (tests/unit/test_forwarder.c) drive the same functions directly. */
#ifndef SKOG_SIM_SIM_H
#define SKOG_SIM_SIM_H

#include <ode/ode.h>

#include "machine.h"
#include "skog/skog.h"
#include "skog_ode.h"
#include "steer.h"

enum { SIM_CONTACT_SKOG = 0, SIM_CONTACT_ODE = 1, SIM_CONTACT_NONE = 2 };
enum { SIM_SOLVER_STEP = 0, SIM_SOLVER_QUICK = 1 };

#define SIM_MAX_TYRE_SET 16

typedef struct {
  const char *machine_path;
  const char *track_path;
  const char *plugin_path; /* NULL: beside the binary, then the loader's path */
  const char *steer_path;  /* NULL: articulation held straight (or the line followed) */
  int follow_line;         /* 1: steer to keep on the start line (a driver) */
  double speed;            /* m/s; 0 = parked, brakes on */
  double payload;          /* kg, 0 = none */
  int contact;             /* SIM_CONTACT_* */
  int solver;              /* SIM_SOLVER_* */
  int threads;             /* threads the plug-in steps the tyres on (1: the caller's) */
  double dt;               /* s */
  double settle;           /* s: braked at the start before the drive ramps up */
  double drop;             /* m: extra height above the ground at the start */
  int has_heading;         /* 0: along the track's longer side, +x or +y */
  double heading;          /* rad: the machine's x axis from the track's x axis */
  int has_start;
  double start[2];         /* m: the machine origin's x, y on the track */
  double drawbar;          /* N: a pull against the travel on the rear frame */
  int ntyre_set;
  char tyre_key[SIM_MAX_TYRE_SET][32];
  double tyre_value[SIM_MAX_TYRE_SET];
  double ode_mu;           /* friction of --contact ode; <= 0: the grid's */
  const char *soil_path;   /* NULL: hard ground; else a soil file over the track (§16) */
} sim_config;

void sim_config_default(sim_config *c);

/* What one wheel reports after a step, whatever the contact. */
typedef struct {
  double fx, fy, fz;       /* N, tyre frame (ISO 8855) */
  double fz_world;         /* N, the ground's force on the wheel, world z (vertical) */
  /* fz_world in its parts: fz's own (fz times the cosine of the ground's
   * slope under the wheel, the tyre frame's z being the ground's normal)
   * and friction's (fx's and fy's vertical parts, each along its axis of
   * the tyre frame of docs/model.md §1) */
  double fz_world_normal, fz_world_friction; /* N */
  double slope;            /* rad: the ground normal's tilt from the vertical */
  double slip, slip_angle; /* -, rad */
  double deflection;       /* m */
  double area_superellipse, area_elements; /* m^2 */
  double pressure;         /* Pa: Fz over the element area */
  double omega;            /* rad/s, spin relative to its carrier */
  int in_contact;
} sim_wheel_out;

typedef struct sim sim;

int sim_create(const sim_config *cfg, sim **out, skog_error *err);
void sim_destroy(sim *s);

/* One step of cfg->dt: controllers, ground forces, dWorldStep. */
int sim_step(sim *s, skog_error *err);

/* --- state --------------------------------------------------------------- */
double sim_time(const sim *s);
double sim_distance(const sim *s);   /* m travelled along the machine's heading */
double sim_speed(const sim *s);      /* m/s of the front frame along its heading */
const mc_machine *sim_machine(const sim *s);
const mc_assembly *sim_assembly(const sim *s);
double sim_total_mass(const sim *s);
double sim_gravity(const sim *s);
int sim_wheel_count(const sim *s);
void sim_wheel(const sim *s, int i, sim_wheel_out *out);
/* Wheel i's full tyre output (--contact ode: the tyre-frame forces, slip
 * and depth only; none: zero). */
void sim_tyre_output(const sim *s, int i, skog_tyre_output *out);
/* Centre of wheel i, world frame. */
void sim_wheel_centre(const sim *s, int i, double c[3]);
/* Angle (rad) of machine joint j about its first (k = 0) or second axis. */
double sim_joint_angle(const sim *s, int j, int k);
/* Pose of the first body (the front frame): position of its cg, and roll,
 * pitch, yaw (rad, z-y-x Euler angles: yaw about z, then pitch about the
 * new y, then roll about the new x). */
void sim_pose(const sim *s, double pos[3], double rpy[3]);
/* Position of body b's cg, world frame. */
void sim_body_position(const sim *s, int b, double p[3]);
/* Kinetic + potential energy of all bodies, J (potential from z = 0). */
double sim_energy(const sim *s);
/* Smallest distance from any outlined part's box bottom corner to the
 * ground below it, m (what would scrape first). */
double sim_clearance(const sim *s);
/* 1 when a wheel is within reach of the track's edge. */
int sim_at_edge(const sim *s);
/* The articulation set point, rad (after the rate limit). */
double sim_steer_setpoint(const sim *s);
/* Seconds spent so far in the tyre forces and in ODE (collision + step). */
void sim_timing(const sim *s, double *tyre_s, double *ode_s, long *steps);
/* How the run started (sim_start.c): the steps of the solve for the rest
 * pose and the fastest body then (0, 0: not solved, --drop or no ground). */
void sim_start_info(const sim *s, long *steps, double *fastest);
/* The soil over the track (--soil), or NULL; and what it knows of wheel i's
 * tyre (SKOG_EKEY before it touched the soil). */
const skog_soil *sim_soil(const sim *s);
int sim_soil_info(const sim *s, int i, skog_soil_tyre_info *info);
const char *sim_contact_name(int contact);
const char *sim_plugin_name(const sim *s); /* "" without the plug-in */

#endif
