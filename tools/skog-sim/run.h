/* A run of skog-sim: steps the simulation to its end (time, distance or the
 * track's edge), writes the CSV as it goes, and gathers what the summary
 * and the plots show. */
#ifndef SKOG_SIM_RUN_H
#define SKOG_SIM_RUN_H

#include <stdio.h>

#include "sim.h"

typedef struct {
  double time_limit;      /* s; 0 = none */
  double distance_limit;  /* m; 0 = none */
  double csv_interval;    /* s between CSV rows */
  const char *csv_path;   /* NULL: none */
  const char *summary_path;
  const char *plot_prefix;
  const char *lcm_url;    /* NULL: no telemetry */
  int progress;           /* 1: a progress line on stderr */
} run_options;

/* Per wheel, over every step of the run. */
typedef struct {
  double peak_fz, sum_fz, peak_fx, sum_fx, peak_fy, sum_pressure, sum_area, sum_slip;
  long n, n_contact;
} run_wheel_stats;

#define RUN_MAX_ANGLES 8

typedef struct {
  int njoint;                       /* bogie joints, then the articulation's two axes */
  int joint[RUN_MAX_ANGLES], axis[RUN_MAX_ANGLES];
  char name[RUN_MAX_ANGLES][48];
  int role[RUN_MAX_ANGLES];
  double min[RUN_MAX_ANGLES], max[RUN_MAX_ANGLES];
} run_angle_stats;

typedef struct {
  const char *stop_reason;
  double t_end, distance_end, stats_from;
  run_wheel_stats wheel[MC_MAX_WHEELS];
  run_angle_stats angles;
  double min_clearance;
  double final_sum_fz;
  double start_sum_fz, start_sum_vertical; /* at t = 0: tyre frames, world vertical */
  /* start_sum_vertical's parts: the Fz's (each times its slope's cosine),
   * friction's; and the steepest ground under a wheel */
  double start_sum_vertical_normal, start_sum_vertical_friction, start_max_slope;
  double wall_seconds;
  /* for the plots: distance and each angle at every CSV row */
  size_t nrows, cap;
  double *row_time;
  double *row_distance;
  double *row_angle[RUN_MAX_ANGLES];
  /* --soil: each wheel's track, a point every RUN_TRACK_STEP of its travel */
  size_t ntrack[MC_MAX_WHEELS], track_cap[MC_MAX_WHEELS];
  double *track[MC_MAX_WHEELS]; /* x, y pairs */
  double sinkage_max[MC_MAX_WHEELS]; /* m: the deepest sinkage under each tyre */
} run_result;

#define RUN_TRACK_STEP 0.05 /* m */

int run_simulation(sim *s, const run_options *o, run_result *r, skog_error *err);
void run_result_free(run_result *r);

/* The summary as text (the deterministic part first, then the timing). */
void run_write_summary(FILE *f, const sim *s, const sim_config *cfg, const run_result *r);

/* Two PNGs by gnuplot: PREFIX-front-bogies.png and PREFIX-rear-bogies.png,
 * the bogie angles against distance (the report's Fig. 52-55). */
/* --soil: the rut depth under each wheel's track (mean, max, m). */
void run_rut_under(const sim *s, const run_result *r, int wheel, double *mean, double *max);
/* --rut: the rut depth under every wheel's track point, CSV
 * "wheel,x_m,y_m,rut_m". */
void run_rut_profile(FILE *f, const sim *s, const run_result *r);
/* --rut: PNG of the rut depth over the tracks' area (gnuplot). */
int run_rut_png(const sim *s, const run_result *r, const char *png, skog_error *err);

int run_plot(const sim *s, const sim_config *cfg, const run_result *r, const char *prefix,
             skog_error *err);
/* SKOG_OK when gnuplot can be run: checked before a run, not after it. */
int run_plot_check(skog_error *err);

#endif
