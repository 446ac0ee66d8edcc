/* A stand-in machine for the telemetry demo, tests and bench: N default
 * tyres (8 by default, in four axle pairs like a forwarder's bogies) whose
 * centres are driven kinematically along +x over a plane or a stony grid,
 * each stepped by skog_tyre_step. No dynamics: the wheel centres follow
 * the ground 4 cm below the free radius, so the loads are real tyre forces
 * of a plausible size, and the stones make them vary. It exists so that the
 * telemetry can be exercised without skog-sim. */
#ifndef SKOG_TELEMETRY_DEMO_MACHINE_H
#define SKOG_TELEMETRY_DEMO_MACHINE_H

#include <stdint.h>

#include "skog/skog.h"
#include "skog_telemetry.h"

typedef struct {
  int ntyres;        /* 1..64 */
  int stones;        /* 0: a plane; 1: a stony 2 cm bicubic grid */
  double speed;      /* m/s */
  double dt;         /* s */
  double time;       /* s of simulated time */
} demo_config;
#define DEMO_CONFIG_INIT {8, 1, 1.0, 0.001, 1.0}

typedef struct demo_machine demo_machine;

int demo_create(const demo_config *cfg, demo_machine **out, skog_error *err);
void demo_free(demo_machine *d);
/* Steps every tyre once (dt); publishes through tel when it is not NULL. */
int demo_step(demo_machine *d, skog_telemetry *tel, skog_error *err);
/* Steps in the run (time / dt, rounded). */
int64_t demo_steps(const demo_machine *d);
int64_t demo_step_index(const demo_machine *d);
double demo_time(const demo_machine *d);
int demo_tyre_count(const demo_machine *d);
const char *const *demo_tyre_names(const demo_machine *d);
/* The last outputs of every tyre. */
const skog_tyre_output *demo_outputs(const demo_machine *d);
/* Wall seconds spent so far publishing (the telemetry calls, the element
 * copy and the machine state they need), for the bench. */
double demo_publish_seconds(const demo_machine *d);

#endif
