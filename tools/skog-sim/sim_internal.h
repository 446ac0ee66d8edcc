/* Private to skog-sim: the simulation's state, shared by sim.c (create,
 * step, state), sim_world.c (the ODE model), sim_contact.c (the ground)
 * and sim_control.c (speed and steering). */
#ifndef SKOG_SIM_SIM_INTERNAL_H
#define SKOG_SIM_SIM_INTERNAL_H

#include "sim.h"
#include "skog_ode_heightfield.h"
#include "tool_util.h"

#define SIM_MAX_CONTACTS 16 /* per wheel and step, --contact ode */

typedef struct {
  int body;         /* index into the assembly's bodies */
  double box[3];    /* outline, centred on the part's cg */
  double offset[3]; /* the part's cg from its body's cg, body frame */
} sim_outline;

typedef struct {
  void *handle;                /* dlopen */
  const skog_ode_plugin *api;
  skog_ode *inst;
  int index[MC_MAX_WHEELS];    /* the plug-in's wheel index of each wheel */
} sim_plugin;

struct sim {
  sim_config cfg;
  mc_machine machine;
  mc_assembly asm_;
  steer_profile steer;
  skog_terrain *terrain;
  skog_soil_params *soil_params; /* --soil */
  skog_soil *soil;
  skog_grid_desc grid;         /* of the terrain */
  skog_tyre_params *tyre[MC_MAX_WHEELS];
  double tyre_radius[MC_MAX_WHEELS], tyre_width[MC_MAX_WHEELS];
  double mu0;                  /* the grid's default friction */

  /* ODE */
  dWorldID world;
  dSpaceID space;
  dJointGroupID contacts;
  dBodyID body[MC_MAX_BODIES];
  dJointID joint[MC_MAX_JOINTS];  /* NULL for fixed (merged) joints */
  dJointID wheel_joint[MC_MAX_WHEELS];
  dGeomID wheel_geom[MC_MAX_WHEELS];
  skog_ode_heightfield hf;     /* the ground of --contact ode */
  int rear_body;               /* the body the drawbar pulls, -1 none */

  /* --contact ode: this step's contact joints and their feedback */
  int ncontact;
  dJointFeedback feedback[MC_MAX_WHEELS * SIM_MAX_CONTACTS];
  int contact_wheel[MC_MAX_WHEELS * SIM_MAX_CONTACTS];
  double contact_depth[MC_MAX_WHEELS];
  double contact_normal[MC_MAX_WHEELS * SIM_MAX_CONTACTS][3];

  sim_plugin plugin;
  sim_wheel_out wout[MC_MAX_WHEELS]; /* each wheel after the last step */

  /* outlines of parts, for the ground clearance */
  int noutline;
  sim_outline outline[MC_MAX_PARTS];

  /* controllers */
  double v_ref;                /* speed set point after the ramp, m/s */
  double v_int;                /* integral of the speed error, m */
  double steer_ref;            /* articulation set point after the rate limit, rad */

  /* state */
  double start_height[MC_MAX_BODIES]; /* each body's height above the ground at the start (sim_guard.c) */
  long steps;
  double t, distance;
  double tyre_seconds, ode_seconds;
  double heading[2];           /* unit: the initial heading in the ground plane */
  int starting;                /* 1 while sim_start_at_rest solves the start: brakes on */
  long start_steps;            /* steps that solve took (0: none, --drop) */
  double start_speed;          /* the fastest body when it stopped, m/s or rad/s */
  double origin[3];            /* the machine frame's origin at the start, world */
};

/* sim_world.c */
int sim_world_build(sim *s, skog_error *err);
void sim_world_free(sim *s);
int sim_body_of_joint_part(const sim *s, int joint, int k);
/* 1 if wheel i's ground footprint (+-radius along the travel, +-width/2
 * across), grown by margin, lies on the grid, for centre c and axis. */
int sim_footprint_inside(const sim *s, int i, const double c[3], const double axis[3], double margin);

/* sim_contact.c */
int sim_contact_setup(sim *s, skog_error *err);
void sim_contact_collide(sim *s);
void sim_contact_wheel(const sim *s, int i, sim_wheel_out *out);
void sim_contact_free(sim *s); /* the heightfield's data: after the space */

/* sim_start.c: the static equilibrium before t = 0 */
int sim_start_at_rest(sim *s, skog_error *err);

/* sim_control.c */
void sim_control_apply(sim *s);

/* plugin_load.c */
int sim_plugin_load(sim_plugin *p, const char *path, skog_error *err);
void sim_plugin_unload(sim_plugin *p);

/* small vector helpers */
static inline double sim_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* --- sim_guard.c: divergence ------------------------------------------------ */

/* Records where the bodies start. */
void sim_guard_start(sim *s);
/* SKOG_ERANGE, naming the time, the body and the bound, when a body moves,
 * turns or rises beyond anything a forwarder does. */
int sim_guard_check(sim *s, skog_error *err);

#endif
