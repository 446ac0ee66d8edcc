/* One skog.tyre instance: its wheel body, tyre and (shared) terrain, and
 * the parse of its MJCF config. Internal to plugins/mujoco. */
#ifndef MJ_WHEEL_H
#define MJ_WHEEL_H

#include <mujoco/mujoco.h>

#include "skog/skog.h"

/* A terrain shared by the instances of one mjData that name the same file,
 * freed with the last of them. */
typedef struct {
  skog_terrain *terrain;
  int refs;
  char key[512]; /* file name, or "plane mu=..." */
} mj_terrain_ref;

typedef struct {
  int body;
  double axis_body[3]; /* unit */
  skog_tyre *tyre;
  mj_terrain_ref *ground;
  double last_time; /* d->time of the last tyre step; NaN: none yet */
  int warned;
} mj_wheel;

/* Builds the instance's wheel from its config; on failure writes a
 * one-line message (naming the body and key) into msg and returns -1. */
int mj_wheel_create(const mjModel *m, mjData *d, int instance, mj_wheel **out, char *msg,
                    size_t msg_size);
void mj_wheel_free(mj_wheel *w);

/* Steps the tyre (once per distinct d->time), writes the outputs into
 * state (SKOG_MJ_NSTATE numbers) and applies the force and moment to the
 * body. */
void mj_wheel_compute(const mjModel *m, mjData *d, int instance, mj_wheel *w, mjtNum *state);

#endif
