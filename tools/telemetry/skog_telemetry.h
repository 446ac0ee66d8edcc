/* Skog telemetry: publishes a simulation's tyre outputs, tyre elements and
 * machine state as LCM messages (lcmtypes/, package skog), every step or at
 * chosen rates of simulated time. docs/telemetry.md has the channels, the
 * fields and their units.
 *
 * A simulator opens one telemetry object per run, then at every step
 *
 *     skog_telemetry_begin_step(tel, step, t, distance);
 *     skog_telemetry_tyres(tel, outputs, ntyres, &err);
 *     if (skog_telemetry_due(tel, SKOG_TELEMETRY_ELEMENTS))
 *       for each tyre i: skog_telemetry_elements(tel, i, elements, n, &err);
 *     skog_telemetry_state(tel, &machine, &err);
 *
 * and closes it at the end. A publish call that is not due at this step
 * returns 0 and costs nothing. The object is used by one thread at a time.
 *
 * The default destination is a log file (a plain path, or
 * file://PATH?mode=w): no network. It is written by a thread of the
 * module's own through LCM's eventlog API, so the simulator's thread only
 * encodes and copies; nothing is dropped (a full buffer makes the publisher
 * wait). Any other URL goes to lcm_create: udpm:// streams live to
 * lcm-logger, lcm-spy or any subscriber.
 *
 * On soft ground, skog_telemetry_soil(tel, &soil, &err) too.
 *
 * The module needs only the public Skog headers (it calls nothing in
 * libskog), the generated C types ($(LCMTYPES_A)) and liblcm. */
#ifndef SKOG_TELEMETRY_H
#define SKOG_TELEMETRY_H

#include <stddef.h>
#include <stdint.h>

#include "skog/skog.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Channel names (after the optional prefix). Elements go to one channel
 * per tyre: SKOG_ELEMENTS_0, SKOG_ELEMENTS_1, ... */
#define SKOG_TELEMETRY_CHANNEL_TYRES "SKOG_TYRES"
#define SKOG_TELEMETRY_CHANNEL_STATE "SKOG_STATE"
#define SKOG_TELEMETRY_CHANNEL_ELEMENTS "SKOG_ELEMENTS_"
#define SKOG_TELEMETRY_CHANNEL_RUN "SKOG_RUN"
#define SKOG_TELEMETRY_CHANNEL_SOIL "SKOG_SOIL"

/* The default rate of the element channels, Hz of simulated time: every
 * step at 1 kHz would be the largest part of the log for a picture that
 * changes little in a millisecond. */
#define SKOG_TELEMETRY_DEFAULT_ELEMENT_RATE 20.0

/* Channel classes, for skog_telemetry_due and skog_telemetry_count. */
enum { SKOG_TELEMETRY_TYRES = 0, SKOG_TELEMETRY_STATE = 1, SKOG_TELEMETRY_ELEMENTS = 2,
       SKOG_TELEMETRY_RUN = 3, SKOG_TELEMETRY_SOIL = 4 };

typedef struct {
  size_t struct_size;
  /* An LCM URL ("udpm://239.255.76.67:7667?ttl=0", "file:///tmp/run.lcm?mode=w"),
   * or a plain path: a log file written directly (file://PATH?mode=w). */
  const char *url;
  /* Put before every channel name (e.g. "M2_" for a second machine); NULL: none. */
  const char *prefix;
  /* Hz of simulated time; 0: every step; < 0: never. */
  double tyre_rate, state_rate, element_rate;
  /* Most tyres one message carries; 0: 64. */
  int max_tyres;
  /* 0: element messages carry the elements touching the ground (about 45
   * of the default tyre's 360, so an eighth of the bytes); 1: all. */
  int element_all;
  /* A log file's ring buffer between the simulator and the writer thread,
   * bytes; 0: 256 KiB (about 110 steps of a 1 kHz, 8-tyre run). Larger
   * rides out a slow disk longer, at the cost of cache misses. */
  size_t log_buffer;
} skog_telemetry_options;
#define SKOG_TELEMETRY_OPTIONS_INIT \
  {sizeof(skog_telemetry_options), NULL, NULL, 0.0, 0.0, SKOG_TELEMETRY_DEFAULT_ELEMENT_RATE, 0, 0, 0}

/* What the run is; published once on SKOG_RUN (skog.run_info_t). */
typedef struct {
  size_t struct_size;
  const char *machine;  /* NULL: "" */
  const char *contact;  /* contact model, NULL: "" */
  double dt;            /* s */
  int ntyres;
  const char *const *tyre_names; /* ntyres names, or NULL: "tyre_0", "tyre_1", ... */
} skog_telemetry_run;
#define SKOG_TELEMETRY_RUN_INIT {sizeof(skog_telemetry_run), NULL, NULL, 0.0, 0, NULL}

/* The machine at this step (skog.machine_state_t). */
typedef struct {
  size_t struct_size;
  double speed;                 /* m/s along the heading */
  double position[3];           /* m, front frame's cg, world frame */
  double velocity[3];           /* m/s */
  double rpy[3];                /* rad: roll, pitch, yaw (z-y-x) */
  double angular_velocity[3];   /* rad/s, world frame */
  double articulation_yaw;      /* rad, + left */
  double articulation_roll;     /* rad */
  int nbogies;
  const double *bogie_pitch;    /* nbogies angles, rad */
  int nwheels;
  const double *wheel_speed;    /* nwheels spins, rad/s */
} skog_telemetry_machine;
#define SKOG_TELEMETRY_MACHINE_INIT \
  {sizeof(skog_telemetry_machine), 0, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0, 0, 0, NULL, 0, NULL}

/* Soft ground at this step (skog.soil_state_t): what the soil knows of
 * each tyre (skog_soil_tyre_info, read with the first one's struct_size as
 * the stride), the rut depth at each tyre's contact point, and the soil as
 * a whole (skog_soil_stats). */
typedef struct {
  size_t struct_size;
  int ntyres;
  const skog_soil_tyre_info *tyres; /* ntyres of them */
  const double *rut_depth;          /* ntyres depths, m */
  skog_soil_stats stats;
} skog_telemetry_soil_state;
#define SKOG_TELEMETRY_SOIL_STATE_INIT {sizeof(skog_telemetry_soil_state), 0, NULL, NULL, SKOG_SOIL_STATS_INIT}

typedef struct skog_telemetry skog_telemetry;

/* Opens the destination. SKOG_EINVAL for bad options (with the field
 * named), SKOG_EIO when LCM cannot open the URL, SKOG_ENOMEM. */
int skog_telemetry_open(const skog_telemetry_options *opt, skog_telemetry **out,
                        skog_error *err);
/* Publishes skog.run_info_t on SKOG_RUN (call once, before the first step). */
int skog_telemetry_run_info(skog_telemetry *tel, const skog_telemetry_run *run, skog_error *err);

/* Starts a step: the step number, the simulated time t (s, finite, not
 * decreasing) and the distance travelled (m, 0 when not known). Decides
 * which channels are due. SKOG_OK or SKOG_EINVAL. */
int skog_telemetry_begin_step(skog_telemetry *tel, int64_t step, double t, double distance);
/* 1 when the channel class is due at this step, else 0. */
int skog_telemetry_due(const skog_telemetry *tel, int channel_class);

/* Each returns 1 published, 0 not due at this step, or a negative code.
 * Arrays are read with their first element's struct_size as the stride
 * (as skog_tyre_elements writes them), and no field past it is read. */
int skog_telemetry_tyres(skog_telemetry *tel, const skog_tyre_output *out, size_t ntyres,
                         skog_error *err);
int skog_telemetry_elements(skog_telemetry *tel, int tyre, const skog_tyre_element *el,
                            size_t n, skog_error *err);
int skog_telemetry_state(skog_telemetry *tel, const skog_telemetry_machine *m, skog_error *err);
/* On SKOG_SOIL, due whenever SKOG_TYRES is (tyre_rate), whether or not
 * skog_telemetry_tyres was called first. */
int skog_telemetry_soil(skog_telemetry *tel, const skog_telemetry_soil_state *soil, skog_error *err);

/* Messages published so far on a channel class (elements: all tyres). */
int64_t skog_telemetry_count(const skog_telemetry *tel, int channel_class);

/* Closes the destination (a log file is written out and closed) and frees.
 * SKOG_OK, or SKOG_EIO when writing the log failed somewhere (then the
 * publishing calls after the failure returned SKOG_EIO too). NULL: SKOG_OK. */
int skog_telemetry_close(skog_telemetry *tel);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_TELEMETRY_H */
