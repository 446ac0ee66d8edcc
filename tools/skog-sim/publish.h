/* LCM telemetry of a run (docs/telemetry.md) through the project's
 * telemetry module (tools/telemetry): every step, the eight tyres' outputs
 * (SKOG_TYRES) and the machine's state (SKOG_STATE), once the run's
 * description (SKOG_RUN). Built without the module, opening fails with
 * "not supported". A log file appears whole or not at all (written to a
 * temporary, renamed when the run ends well). */
#ifndef SKOG_SIM_PUBLISH_H
#define SKOG_SIM_PUBLISH_H

#include "sim.h"

typedef struct sim_publish sim_publish;

int sim_publish_open(const char *url, const sim *s, sim_publish **out, skog_error *err);
/* After each sim_step. */
int sim_publish_step(sim_publish *p, const sim *s, skog_error *err);
/* ok: the run succeeded (the log is renamed into place), else it is removed. */
int sim_publish_close(sim_publish *p, int ok, skog_error *err);

#endif
