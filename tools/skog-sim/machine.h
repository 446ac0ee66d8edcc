/* A machine description (docs/formats/machine.md): rigid parts, the joints
 * between them, wheels with their tyre files, the driveline, the steering
 * and an optional payload, as read from a .machine file.
 *
 * Pure C, no ODE: the parser is what tests/fuzz/fuzz_machine.c drives, and
 * the merging of fixed parts into bodies (machine_bodies.c) is plain
 * mechanics. Fixed-size tables keep the parser free of allocation, so a
 * hostile file cannot make it allocate much. */
#ifndef SKOG_SIM_MACHINE_H
#define SKOG_SIM_MACHINE_H

#include <stddef.h>

#include "skog/error.h"

#define MC_NAME_MAX 32    /* bytes of a name, with its NUL */
#define MC_PATH_MAX 512   /* bytes of a tyre path, with its NUL */
#define MC_MAX_PARTS 64
#define MC_MAX_JOINTS 64
#define MC_MAX_WHEELS 16
#define MC_MAX_LINE 1024  /* bytes of one line, without its end */
#define MC_MAX_FILE (1u << 20)

enum { MC_JOINT_FIXED = 1, MC_JOINT_HINGE = 2, MC_JOINT_UNIVERSAL = 3 };
enum { MC_ROLE_NONE = 0, MC_ROLE_BOGIE_FRONT = 1, MC_ROLE_BOGIE_REAR = 2 };

typedef struct {
  char name[MC_NAME_MAX];
  unsigned line;          /* of its section header */
  double mass;            /* kg */
  double cg[3];           /* m, machine frame */
  double inertia[6];      /* kg m^2 about the cg, machine axes: xx yy zz xy xz yz */
  double box[3];          /* m: outline box centred on the cg; 0 0 0 = none */
} mc_part;

typedef struct {
  char name[MC_NAME_MAX];
  unsigned line;
  int type;               /* MC_JOINT_* */
  int part[2];            /* indices into parts */
  double anchor[3];       /* m, machine frame */
  double axis1[3];        /* unit: the hinge axis, or the universal's axis on part[0] */
  double axis2[3];        /* unit: the universal's axis on part[1] */
  double lo1, hi1, lo2, hi2; /* rad; lo > hi means no limit */
  int role;               /* MC_ROLE_* */
} mc_joint;

typedef struct {
  char name[MC_NAME_MAX];
  unsigned line;
  int carrier;            /* the part it turns on */
  double centre[3];       /* m, machine frame */
  double axis[3];         /* unit spin axis, to the wheel's left */
  double mass;            /* kg: everything that spins with the rim */
  double i_spin, i_other; /* kg m^2 about the spin axis and across it */
  char tyre[MC_PATH_MAX]; /* as written; relative paths are from the machine file's folder */
} mc_wheel;

typedef struct {
  double max_wheel_torque; /* N m per wheel: the hydrostatic motor's limit */
  double rolling_radius;   /* m: the speed controller's wheel radius */
  double speed_kp;         /* (m/s of wheel speed) per (m/s of speed error) */
  double speed_ki;         /* the same per (m of integrated error), 1/s */
  double max_acceleration; /* m/s^2: ramp of the speed set point */
  double brake_torque;     /* N m per wheel when parked */
} mc_driveline;

typedef struct {
  int present;
  int joint;               /* the universal joint whose first axis steers */
  double max_angle;        /* rad */
  double max_rate;         /* rad/s */
  double max_torque;       /* N m about the steering axis */
  double gain;             /* 1/s: demanded rate per rad of angle error */
} mc_steering;

typedef struct {
  int present;
  int part;                /* the part it rests on; merged into that part's body */
  double cg[3];            /* m, machine frame */
  double size[3];          /* m: the load's outline box, for its inertia */
  double max_mass;         /* kg: the rated payload of the machine */
} mc_payload;

typedef struct {
  char name[MC_NAME_MAX];
  char source[MC_PATH_MAX]; /* the file name used in messages */
  double gravity;           /* m/s^2 */
  int nparts, njoints, nwheels;
  mc_part parts[MC_MAX_PARTS];
  mc_joint joints[MC_MAX_JOINTS];
  mc_wheel wheels[MC_MAX_WHEELS];
  mc_driveline driveline;
  mc_steering steering;
  mc_payload payload;
} mc_machine;

/* Parses text[0..size) (need not be NUL-terminated); name appears in
 * messages as "name:line: section: key: what". On success the machine is
 * complete and validated (topology included). Returns SKOG_OK or a negative
 * SKOG_E* code with err filled. */
int mc_parse(const char *text, size_t size, const char *name, mc_machine *out, skog_error *err);

/* Reads and parses a file. */
int mc_load(const char *path, mc_machine *out, skog_error *err);

/* Index of a part, wheel or joint by name, or -1. */
int mc_find_part(const mc_machine *m, const char *name);
int mc_find_wheel(const mc_machine *m, const char *name);
int mc_find_joint(const mc_machine *m, const char *name);

/* --- bodies: parts tied by fixed joints merged (model.md §14) ------------- */

#define MC_MAX_BODIES (MC_MAX_PARTS + MC_MAX_WHEELS)

typedef struct {
  char name[MC_NAME_MAX];  /* the first part of the group (in file order), or the wheel */
  int nparts;              /* parts merged into it (1 for a wheel) */
  int wheel;               /* index of the wheel, or -1 */
  double mass;             /* kg */
  double cg[3];            /* m, machine frame */
  double inertia[6];       /* kg m^2 about cg, machine axes: xx yy zz xy xz yz */
} mc_body;

typedef struct {
  int nbodies;
  mc_body bodies[MC_MAX_BODIES];
  int body_of_part[MC_MAX_PARTS];
  int body_of_wheel[MC_MAX_WHEELS];
  int nfixed;              /* fixed joints merged away */
  double payload_mass;     /* kg, 0 = none */
  double total_mass;       /* kg */
  double cg[3];            /* m, of the whole machine */
} mc_assembly;

/* Merges the parts of m (with a payload of payload_kg on its payload part
 * when > 0) into bodies. Fails with SKOG_ERANGE when payload_kg is negative,
 * not finite, above the rated payload or the machine has no [payload]. */
int mc_assemble(const mc_machine *m, double payload_kg, mc_assembly *out, skog_error *err);

/* The body that joint j's part[k] belongs to. */
int mc_joint_body(const mc_machine *m, const mc_assembly *a, int joint, int k);

/* Eigenvalues of a symmetric 3x3 inertia (xx yy zz xy xz yz), ascending. */
void mc_inertia_eigen(const double inertia[6], double ev[3]);

/* 1 if the inertia is that of a real body: positive definite and each
 * principal moment at most the sum of the other two (with a relative
 * slack rel for rounding). */
int mc_inertia_physical(const double inertia[6], double rel);

#endif
