/* The forwarder of a machine file as MJCF for MuJoCo with the skog.tyre
 * plug-in on every wheel, and MuJoCo's heightfield of the track under the
 * rest of the machine. Internal to plugins/mujoco/forwarder. */
#ifndef FW_MODEL_H
#define FW_MODEL_H

#include "machine.h"
#include "skog/skog.h"

typedef struct {
  const char *machine_path; /* for the tyre files' folder */
  const char *track_path;   /* Skog grid: the tyres' terrain and the heightfield's source */
  double origin[3];         /* world position of the machine frame's origin */
  double rpy[3];            /* rad: machine to world, R = Rz(yaw) Ry(pitch) Rx(roll) */
  double hfield_cell;       /* m: the heightfield's spacing (a coarser copy of the grid) */
} fw_model_config;

/* Writes xml_path (MJCF) and, beside it, xml_path's heightfield
 * (".hfield" appended: MuJoCo's binary format). Bodies: the machine's
 * assembly (fixed parts merged, payload included), rooted at the steering
 * joint's first part with a free joint; joints named as in the machine
 * file (the universal as NAME and NAME_roll), wheels' hinges named after
 * the wheels. */
int fw_model_write(const mc_machine *m, const mc_assembly *a, const fw_model_config *c,
                   const char *xml_path, skog_error *err);

#endif
