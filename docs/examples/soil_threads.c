/* Two tyres on one soil, stepped on two threads (docs/soil.md): each step
 * both tyres begin on the soil as the step found it, one on a thread of
 * its own (skog_tyre_step_soil_begin only reads the soil), then their
 * steps are taken into the soil one after the other
 * (skog_tyre_step_soil_commit). The same two tyres stepped one after the
 * other with skog_tyre_step_soil, on a soil of their own, give the same
 * forces and the same rut to the bit: the wheels are apart, so neither
 * presses what the other reads in a step.
 *
 *   soil_threads TYRE.tir SOIL.soil TRACK.grid
 *     e.g. share/skog/tyres/..._100kPa.tir share/skog/soils/forest_till_assumed.soil
 *          share/skog/tracks/track5.grid
 *
 * Each wheel carries 30 kN at 1 m/s for 5 m, 1.1 m either side of the
 * track's middle. Prints their mean loads over the last 4 m, the rut and
 * whether the two ways agree. */
#include <skog/skog.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define LOAD 30e3 /* N a wheel */
#define DT 1e-3   /* s */

typedef struct {
  skog_tyre *tyre;
  const skog_soil *soil;
  skog_wheel_state wheel;
  skog_tyre_output out;
  int rc;
} begin_job;

static void *begin_step(void *arg) {
  begin_job *j = arg;
  j->out = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
  j->rc = skog_tyre_step_soil_begin(j->tyre, j->soil, &j->wheel, DT, &j->out);
  return NULL;
}

/* A wheel carrying LOAD: its height and vertical speed, moved on by the
 * tyre's force (a damper to the ground keeps it from bouncing). */
typedef struct {
  double y, z, vz;
} wheel;

static skog_wheel_state wheel_state(const wheel *w, double x, double r0) {
  skog_wheel_state s = SKOG_WHEEL_STATE_INIT;
  s.centre[0] = x, s.centre[1] = w->y, s.centre[2] = w->z;
  s.velocity[0] = 1.0, s.velocity[2] = w->vz;
  s.angular_velocity[1] = 1.0 / r0; /* free-rolling, near enough */
  return s;
}

static void wheel_move(wheel *w, const skog_tyre_output *o) {
  const double m = LOAD / 9.81, damping = 2 * sqrt(1e6 * m);
  w->vz += DT * (o->force[2] - LOAD - damping * w->vz) / m;
  w->z += DT * w->vz;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: soil_threads TYRE.tir SOIL.soil TRACK.grid\n");
    return 2;
  }
  skog_error err;
  skog_tyre_params *tp = NULL;
  skog_soil_params *sp = NULL;
  skog_terrain *ground = NULL;
  skog_soil *soil[2] = {NULL, NULL};          /* [0] threads, [1] one after the other */
  skog_tyre *tyre[2][2] = {{NULL, NULL}, {NULL, NULL}}; /* [way][wheel] */
  int rc = skog_tyre_params_load(argv[1], &tp, &err);
  if (rc == SKOG_OK) rc = skog_soil_params_load(argv[2], &sp, &err);
  if (rc == SKOG_OK) rc = skog_terrain_load(argv[3], &ground, &err);
  for (int way = 0; way < 2 && rc == SKOG_OK; way++) {
    rc = skog_soil_create(ground, sp, &soil[way], &err);
    for (int k = 0; k < 2 && rc == SKOG_OK; k++) rc = skog_tyre_create(tp, &tyre[way][k], &err);
  }
  if (rc != SKOG_OK) {
    fprintf(stderr, "soil_threads: %s\n", err.message);
    return 1;
  }
  double r0 = 0;
  skog_tyre_params_get(tp, "UNLOADED_RADIUS", &r0);
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(ground, &g) != SKOG_OK) {
    fprintf(stderr, "soil_threads: %s is not a grid\n", argv[3]);
    return 1;
  }
  const double y_mid = g.y0 + 0.5 * (double)(g.ny - 1) * g.dy, x0 = g.x0 + 1.5;
  wheel w[2][2];
  for (int way = 0; way < 2; way++)
    for (int k = 0; k < 2; k++) {
      /* set down touching the ground under the wheel */
      skog_terrain_point under;
      w[way][k].y = y_mid + (k ? 1.1 : -1.1);
      skog_terrain_sample(ground, x0, w[way][k].y, &under);
      w[way][k].z = under.z + r0, w[way][k].vz = 0;
    }
  const int steps = 5000, settle = 1000;
  double fz[2] = {0, 0};
  int same = 1;
  for (int n = 0; n < steps && rc == SKOG_OK; n++) {
    const double x = x0 + n * DT * 1.0;
    /* On threads: both begin, then both commit, in order. */
    begin_job job[2];
    for (int k = 0; k < 2; k++)
      job[k] = (begin_job){tyre[0][k], soil[0], wheel_state(&w[0][k], x, r0),
                           SKOG_TYRE_OUTPUT_INIT, SKOG_OK};
    pthread_t other;
    int threaded = pthread_create(&other, NULL, begin_step, &job[1]) == 0;
    begin_step(&job[0]);
    if (threaded)
      pthread_join(other, NULL);
    else
      begin_step(&job[1]);
    for (int k = 0; k < 2 && rc == SKOG_OK; k++) {
      rc = job[k].rc;
      if (rc == SKOG_OK) rc = skog_tyre_step_soil_commit(tyre[0][k], soil[0]);
    }
    /* One after the other. */
    for (int k = 0; k < 2 && rc == SKOG_OK; k++) {
      skog_wheel_state s = wheel_state(&w[1][k], x, r0);
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      rc = skog_tyre_step_soil(tyre[1][k], soil[1], &s, DT, &o);
      if (rc != SKOG_OK) break;
      if (memcmp(&o, &job[k].out, sizeof o) != 0) same = 0;
      wheel_move(&w[0][k], &job[k].out);
      wheel_move(&w[1][k], &o);
      if (n >= settle) fz[k] += o.fz;
    }
  }
  if (rc != SKOG_OK) {
    fprintf(stderr, "soil_threads: a step failed: %s\n", skog_strerror(rc));
    return 1;
  }
  skog_soil_stats st[2] = {SKOG_SOIL_STATS_INIT, SKOG_SOIL_STATS_INIT};
  for (int way = 0; way < 2; way++) skog_soil_stats_get(soil[way], &st[way]);
  if (st[0].nodes_touched != st[1].nodes_touched || st[0].rut_depth_max != st[1].rut_depth_max ||
      st[0].compaction_work != st[1].compaction_work)
    same = 0;
  printf("%d steps: mean fz %.0f N and %.0f N (load %.0f N), rut depth max %.4f m, %zu nodes; "
         "on two threads and one after the other: %s\n",
         steps, fz[0] / (steps - settle), fz[1] / (steps - settle), LOAD, st[0].rut_depth_max,
         st[0].nodes_touched, same ? "the same" : "DIFFERENT");
  for (int way = 0; way < 2; way++) {
    for (int k = 0; k < 2; k++) skog_tyre_free(tyre[way][k]);
    skog_soil_free(soil[way]);
  }
  skog_terrain_free(ground);
  skog_soil_params_free(sp);
  skog_tyre_params_free(tp);
  return same ? 0 : 1;
}
