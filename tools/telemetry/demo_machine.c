/* The kinematic stand-in machine of demo_machine.h. */
#include "demo_machine.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tool_error.h"

#define DEMO_MAX_TYRES 64
#define DEMO_CELL 0.02         /* m: the grid's cell, as the report's tracks */
#define DEMO_SINK 0.04         /* m: wheel centre below the free radius */
#define DEMO_AXLE_PITCH 1.4    /* m: between the axles of a bogie and between bogies */
#define DEMO_TRACK 2.2         /* m: between left and right tyres */
#define DEMO_START_X 6.0       /* m: the first axle's x at t = 0 */
#define DEMO_DRIVE_SLIP 0.02   /* -: the wheels spin 2 % faster than they roll */

static const char *const names8[8] = {"front_left_1", "front_right_1", "front_left_2",
                                      "front_right_2", "rear_left_1",  "rear_right_1",
                                      "rear_left_2",  "rear_right_2"};

struct demo_machine {
  demo_config cfg;
  skog_terrain *terrain;
  skog_tyre_params *params;
  skog_tyre *tyre[DEMO_MAX_TYRES];
  double x_offset[DEMO_MAX_TYRES], y[DEMO_MAX_TYRES], z_prev[DEMO_MAX_TYRES];
  skog_tyre_output out[DEMO_MAX_TYRES];
  char name_buf[DEMO_MAX_TYRES][16];
  const char *names[DEMO_MAX_TYRES];
  skog_tyre_element *elements;
  size_t nelements;
  double radius;
  int64_t step, steps;
  double publish_s;
};

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int fail(skog_error *err, int code, const char *msg) {
  return tool_fail(err, code, "demo: %s", msg);
}

/* A deterministic generator, so that every run sees the same stones. */
static double uniform(unsigned long *state) {
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) / 9007199254740992.0;
}

/* length x 4 m at 2 cm: a flat base with paraboloid stones of radius
 * 5-15 cm and 2-8 cm high, about 6 per square metre (tests/bench/bench_tyre.c's). */
static int stony_grid(double length, skog_terrain **out, skog_error *err) {
  const size_t nx = (size_t)(length / DEMO_CELL) + 1, ny = 201;
  double *z = calloc(nx * ny, sizeof *z);
  if (!z) return fail(err, SKOG_ENOMEM, "out of memory");
  unsigned long seed = 12345;
  int stones = (int)(6 * length * 4);
  for (int k = 0; k < stones; k++) {
    double cx = length * uniform(&seed), cy = 4 * uniform(&seed);
    double R = 0.05 + 0.10 * uniform(&seed), H = 0.02 + 0.06 * uniform(&seed);
    long i0 = (long)((cx - R) / DEMO_CELL), i1 = (long)((cx + R) / DEMO_CELL) + 1;
    long j0 = (long)((cy - R) / DEMO_CELL), j1 = (long)((cy + R) / DEMO_CELL) + 1;
    for (long j = j0 < 0 ? 0 : j0; j <= j1 && j < (long)ny; j++)
      for (long i = i0 < 0 ? 0 : i0; i <= i1 && i < (long)nx; i++) {
        double x = (double)i * DEMO_CELL - cx, y = (double)j * DEMO_CELL - cy;
        double rr = (x * x + y * y) / (R * R);
        if (rr < 1) {
          double h = H * (1 - rr);
          if (h > z[(size_t)j * nx + (size_t)i]) z[(size_t)j * nx + (size_t)i] = h;
        }
      }
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = DEMO_CELL, d.dy = DEMO_CELL, d.y0 = -2.0, d.z = z;
  int rc = skog_terrain_create_grid(&d, out, err);
  free(z);
  return rc;
}

int demo_create(const demo_config *cfg, demo_machine **out, skog_error *err) {
  *out = NULL;
  if (cfg->ntyres < 1 || cfg->ntyres > DEMO_MAX_TYRES)
    return fail(err, SKOG_EINVAL, "tyres: not 1 to 64");
  if (!(cfg->dt > 0 && cfg->dt <= 0.1) || !(cfg->time >= 0 && cfg->time <= 3600) ||
      !(cfg->speed >= 0 && cfg->speed <= 10))
    return fail(err, SKOG_EINVAL, "dt (0 to 0.1 s), time (0 to 3600 s) or speed (0 to 10 m/s)");
  demo_machine *d = calloc(1, sizeof *d);
  if (!d) return fail(err, SKOG_ENOMEM, "out of memory");
  d->cfg = *cfg;
  d->steps = (int64_t)llround(cfg->time / cfg->dt);
  int rc = skog_tyre_params_default(&d->params, err);
  if (rc == SKOG_OK) rc = skog_tyre_params_get(d->params, "UNLOADED_RADIUS", &d->radius);
  if (rc == SKOG_OK) {
    int npairs = (cfg->ntyres + 1) / 2;
    double length = DEMO_START_X + cfg->speed * cfg->time + 2.0;
    if (DEMO_START_X - DEMO_AXLE_PITCH * (npairs - 1) < 1.0)
      length += DEMO_AXLE_PITCH * npairs; /* long trains start further in */
    rc = cfg->stones ? stony_grid(length, &d->terrain, err)
                     : skog_terrain_create_plane(0, 0, 0, 0.8, &d->terrain, err);
  }
  for (int i = 0; rc == SKOG_OK && i < cfg->ntyres; i++) {
    rc = skog_tyre_create(d->params, &d->tyre[i], err);
    d->x_offset[i] = -DEMO_AXLE_PITCH * (i / 2);
    d->y[i] = (i % 2 == 0 ? 0.5 : -0.5) * DEMO_TRACK;
    d->out[i] = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
    snprintf(d->name_buf[i], sizeof d->name_buf[i], "tyre_%d", i);
    d->names[i] = cfg->ntyres == 8 ? names8[i] : d->name_buf[i];
  }
  if (rc == SKOG_OK) {
    d->nelements = skog_tyre_element_count(d->tyre[0]);
    d->elements = calloc(d->nelements ? d->nelements : 1, sizeof *d->elements);
    if (!d->elements) rc = fail(err, SKOG_ENOMEM, "out of memory");
    for (size_t k = 0; k < d->nelements; k++) d->elements[k] = (skog_tyre_element)SKOG_TYRE_ELEMENT_INIT;
  }
  if (rc != SKOG_OK) {
    demo_free(d);
    return rc;
  }
  *out = d;
  return SKOG_OK;
}

void demo_free(demo_machine *d) {
  if (!d) return;
  for (int i = 0; i < d->cfg.ntyres; i++) skog_tyre_free(d->tyre[i]);
  skog_tyre_params_free(d->params);
  skog_terrain_free(d->terrain);
  free(d->elements);
  free(d);
}

static double ground(const demo_machine *d, double x, double y) {
  skog_terrain_point p;
  skog_terrain_sample(d->terrain, x, y, &p); /* edge-held outside: fine here */
  return p.z;
}

int demo_step(demo_machine *d, skog_telemetry *tel, skog_error *err) {
  const demo_config *c = &d->cfg;
  double t = (double)(d->step + 1) * c->dt; /* time at the end of this step */
  double x0 = DEMO_START_X + c->speed * t;
  double omega = c->speed / (d->radius - DEMO_SINK) * (1 + DEMO_DRIVE_SLIP);
  double zc[DEMO_MAX_TYRES];
  for (int i = 0; i < c->ntyres; i++) {
    double x = x0 + d->x_offset[i];
    zc[i] = ground(d, x, d->y[i]) + d->radius - DEMO_SINK;
    double vz = d->step == 0 ? 0 : (zc[i] - d->z_prev[i]) / c->dt;
    d->z_prev[i] = zc[i];
    skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
    w.centre[0] = x, w.centre[1] = d->y[i], w.centre[2] = zc[i];
    w.velocity[0] = c->speed, w.velocity[2] = vz;
    w.angular_velocity[1] = omega;
    int rc = skog_tyre_step(d->tyre[i], d->terrain, &w, c->dt, &d->out[i]);
    if (rc != SKOG_OK) return fail(err, rc, "skog_tyre_step failed");
  }
  if (tel) {
    double t0 = now();
    int rc = skog_telemetry_begin_step(tel, d->step, t, c->speed * t);
    if (rc != SKOG_OK) return fail(err, rc, "skog_telemetry_begin_step failed");
    if ((rc = skog_telemetry_tyres(tel, d->out, (size_t)c->ntyres, err)) < 0) return rc;
    if (skog_telemetry_due(tel, SKOG_TELEMETRY_ELEMENTS)) {
      for (int i = 0; i < c->ntyres; i++) {
        int n = skog_tyre_elements(d->tyre[i], d->elements, d->nelements);
        if (n < 0) return fail(err, n, "skog_tyre_elements failed");
        if ((rc = skog_telemetry_elements(tel, i, d->elements, (size_t)n, err)) < 0) return rc;
      }
    }
    if (skog_telemetry_due(tel, SKOG_TELEMETRY_STATE)) {
      /* Bogies: one per side and end, their beam at the line through
       * their two wheel centres; the body at the mean of the centres. */
      int nbogies = c->ntyres / 4 * 2;
      double bogie[DEMO_MAX_TYRES / 2], spin[DEMO_MAX_TYRES];
      for (int b = 0; b < nbogies; b++) {
        int front = (b / 2) * 4 + b % 2, rear = front + 2;
        bogie[b] = atan2(zc[front] - zc[rear], DEMO_AXLE_PITCH);
      }
      double zsum = 0, xsum = 0, left = 0, right = 0;
      for (int i = 0; i < c->ntyres; i++) {
        spin[i] = omega;
        zsum += zc[i];
        xsum += x0 + d->x_offset[i];
        if (i % 2 == 0) left += zc[i];
        else right += zc[i];
      }
      skog_telemetry_machine m = SKOG_TELEMETRY_MACHINE_INIT;
      m.speed = c->speed;
      m.position[0] = xsum / c->ntyres;
      m.position[2] = zsum / c->ntyres + 0.5;
      m.velocity[0] = c->speed;
      int pairs = c->ntyres / 2;
      if (pairs > 0) m.rpy[0] = atan2((left - right) / pairs, DEMO_TRACK);
      if (c->ntyres >= 4)
        m.rpy[1] = -atan2((zc[0] + zc[1]) / 2 - (zc[c->ntyres - 2] + zc[c->ntyres - 1]) / 2,
                          -d->x_offset[c->ntyres - 2]);
      m.nbogies = nbogies;
      m.bogie_pitch = bogie;
      m.nwheels = c->ntyres;
      m.wheel_speed = spin;
      if ((rc = skog_telemetry_state(tel, &m, err)) < 0) return rc;
    }
    d->publish_s += now() - t0;
  }
  d->step++;
  return SKOG_OK;
}

int64_t demo_steps(const demo_machine *d) { return d->steps; }
int64_t demo_step_index(const demo_machine *d) { return d->step; }
double demo_time(const demo_machine *d) { return (double)d->step * d->cfg.dt; }
int demo_tyre_count(const demo_machine *d) { return d->cfg.ntyres; }
const char *const *demo_tyre_names(const demo_machine *d) { return d->names; }
const skog_tyre_output *demo_outputs(const demo_machine *d) { return d->out; }
double demo_publish_seconds(const demo_machine *d) { return d->publish_s; }
