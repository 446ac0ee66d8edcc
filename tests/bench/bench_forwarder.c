/* The forwarder's speed (issue 5): the Valmet 840 driving at 1 m/s over
 * track 5 (or, until geo2grid makes it, the stony demo track), dt = 1 ms,
 * one core:
 *   skog   the full Skog tyre (5 discs x 72 elements) through the plug-in;
 *   ode    ODE's own cylinder-heightfield contact on the same grid;
 *   none   no ground forces at all: ODE's bare cost for the machine;
 * each with the real-time factor and the microseconds per step spent in the
 * tyres and in ODE (collision + dWorldStep), and for the bare machine also
 * dWorldQuickStep. The goal: at least 20x real time with the full tyre,
 * i.e. the eight tyres at most half of ODE's own step. Best of a few runs;
 * asserts nothing about time. Built by tools/skog-sim/build.mk. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sim.h"
#include "soil_internal.h" /* the reference switch of the soil */

#ifndef FORWARDER_TOP
#define FORWARDER_TOP "."
#endif
#ifndef FORWARDER_PLUGIN
#define FORWARDER_PLUGIN "libskog_ode.so"
#endif
#ifndef FORWARDER_BENCH_TRACK
#define FORWARDER_BENCH_TRACK "track5.grid"
#endif
#ifndef FORWARDER_SKOG_TRACK
#define FORWARDER_SKOG_TRACK "skog-track"
#endif

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
  double rtf, us_tyre, us_ode, us_total;
  skog_soil_stats soil; /* with a soil: its state at the end */
} figures;

/* The laden runs of issue 12: hard ground and soft ground in one call. */
static double bench_payload = 0;
static const char *bench_soil = NULL;
/* 1: the soil's reference path (soil_internal.h), to measure the fast
 * one against it in the same call */
static int bench_soil_reference = 0;

static int run(const char *track, int contact, int solver, int threads, double seconds, int repeats,
               figures *best) {
  memset(best, 0, sizeof *best);
  for (int r = 0; r < repeats; r++) {
    sim_config c;
    sim_config_default(&c);
    c.machine_path = FORWARDER_TOP "/machines/valmet840.machine";
    c.track_path = track;
    c.plugin_path = FORWARDER_PLUGIN;
    c.contact = contact;
    c.solver = solver;
    c.threads = threads;
    c.speed = 1.0;
    c.settle = 0.5;
    c.payload = bench_payload;
    c.soil_path = bench_soil;
    sim *s;
    skog_error err;
    if (sim_create(&c, &s, &err)) {
      fprintf(stderr, "bench_forwarder: %s\n", err.message);
      return -1;
    }
    /* the soil is skog-sim's, stepped by the plug-in: the switch is a
     * field of it (the paths give bit-identical soils, test_soil_fast.c) */
    if (sim_soil(s)) ((skog_soil *)sim_soil(s))->reference = bench_soil_reference;
    long n = (long)(seconds / c.dt + 0.5);
    double t0 = now();
    for (long i = 0; i < n; i++)
      if (sim_step(s, &err)) {
        fprintf(stderr, "bench_forwarder: %s\n", err.message);
        sim_destroy(s);
        return -1;
      }
    double wall = now() - t0, ty, od;
    long steps;
    sim_timing(s, &ty, &od, &steps);
    figures f = {seconds / wall, 1e6 * ty / (double)steps, 1e6 * od / (double)steps,
                 1e6 * wall / (double)steps, SKOG_SOIL_STATS_INIT};
    if (sim_soil(s)) skog_soil_stats_get(sim_soil(s), &f.soil);

    if (f.rtf > best->rtf) *best = f;
    sim_destroy(s);
  }
  return 0;
}

static void show(const char *what, const figures *f) {
  printf("  %-34s %7.2fx real time  %8.1f us/step: tyres %8.1f, ODE %7.1f\n", what, f->rtf, f->us_total,
         f->us_tyre, f->us_ode);
}

int main(void) {
  const char *track = FORWARDER_BENCH_TRACK;
  char made[64] = "";
  if (access(track, R_OK) != 0) {
    /* the stony demo track, made here when the build has not made it */
    snprintf(made, sizeof made, "/tmp/bench_forwarder_%ld.grid", (long)getpid());
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s stones --length 25 --width 5 --cell 0.02 --count 40 --seed 5 -o %s",
             FORWARDER_SKOG_TRACK, made);
    if (system(cmd) != 0) {
      fprintf(stderr, "bench_forwarder: cannot make a track: %s\n", cmd);
      return 1;
    }
    track = made;
  }
  printf("Valmet 840 at 1 m/s on %s, dt 1 ms, best of runs:\n", track);
  figures f;
  int rc = 0;
  if (access(FORWARDER_PLUGIN, R_OK) == 0) {
    if (!(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 1, 3.0, 2, &f)))
      show("skog tyre (5 x 72), dWorldStep", &f);
    /* The same run with the tyres on two threads (this machine's cores):
     * bit-identical results (test_skog_sim_determinism.sh), the wall time
     * that changes. */
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 2, 3.0, 2, &f)))
      show("skog tyre, 2 threads, dWorldStep", &f);
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_QUICK, 2, 3.0, 2, &f)))
      show("skog tyre, 2 threads, QuickStep", &f);
  } else {
    printf("  skog tyre: the plug-in %s is not built\n", FORWARDER_PLUGIN);
  }
  if (!rc && !(rc = run(track, SIM_CONTACT_ODE, SIM_SOLVER_STEP, 1, 0.3, 1, &f)))
    show("ODE cylinder-heightfield contact", &f);
  if (!rc && !(rc = run(track, SIM_CONTACT_NONE, SIM_SOLVER_STEP, 1, 3.0, 3, &f)))
    show("no ground (ODE bare), dWorldStep", &f);
  if (!rc && !(rc = run(track, SIM_CONTACT_NONE, SIM_SOLVER_QUICK, 1, 3.0, 3, &f)))
    show("no ground (ODE bare), dWorldQuickStep", &f);
  if (!rc && access(FORWARDER_PLUGIN, R_OK) == 0) {
    /* Soft ground (issue 12): the laden machine on the assumed forest soil
     * beside the same laden run on hard ground, in this call. */
    figures hard, soft;
    bench_payload = 12000;
    if (!(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 1, 3.0, 2, &hard)))
      show("laden (12 t), hard ground", &hard);
    bench_soil = FORWARDER_TOP "/soils/forest_till_assumed.soil";
    figures ref;
    bench_soil_reference = 1;
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 1, 3.0, 2, &ref)))
      show("laden, forest soil, reference path", &ref);
    bench_soil_reference = 0;
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 1, 3.0, 2, &soft))) {
      show("laden (12 t), forest soil", &soft);
      printf("  soft ground / hard ground: %.2fx the wall time per step (tyres %.2fx); the soil's "
             "reference path %.2fx (tyres %.2fx)\n",
             soft.us_total / hard.us_total, soft.us_tyre / hard.us_tyre, ref.us_total / hard.us_total,
             ref.us_tyre / hard.us_tyre);
      /* the soil's state against what one record per grid node would take */
      skog_terrain *t = NULL;
      skog_grid_desc g = SKOG_GRID_DESC_INIT;
      size_t nodes = 0;
      if (skog_terrain_load(track, &t, NULL) == SKOG_OK && skog_terrain_get_grid(t, &g) == SKOG_OK)
        nodes = g.nx * g.ny;
      skog_terrain_free(t);
      printf("  soil state after 3 s: %zu nodes touched, %zu bytes (%.1f per node touched); one "
             "%zu-byte record per grid node up front: %zu bytes (%.1fx the state)\n",
             soft.soil.nodes_touched, soft.soil.state_bytes,
             soft.soil.nodes_touched ? (double)soft.soil.state_bytes / (double)soft.soil.nodes_touched : 0,
             sizeof(sk_soil_node), sizeof(sk_soil_node) * nodes,
             soft.soil.state_bytes ? (double)(sizeof(sk_soil_node) * nodes) / (double)soft.soil.state_bytes : 0);
    }
    /* The same two on two threads: on soil each wheel's step begins on
     * the pool's threads and only the presses go one after another
     * (skog_tyre_step_soil_begin / _commit); the results are the same. */
    figures hard2, soft2;
    bench_soil = NULL;
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 2, 3.0, 2, &hard2)))
      show("laden (12 t), hard ground, 2 threads", &hard2);
    bench_soil = FORWARDER_TOP "/soils/forest_till_assumed.soil";
    if (!rc && !(rc = run(track, SIM_CONTACT_SKOG, SIM_SOLVER_STEP, 2, 3.0, 2, &soft2))) {
      show("laden (12 t), forest soil, 2 threads", &soft2);
      printf("  2 threads against 1: soft ground %.2fx the speed (tyres %.2fx), hard ground %.2fx; "
             "soft / hard on 2 threads %.2fx the wall time per step\n",
             soft.us_total / soft2.us_total, soft.us_tyre / soft2.us_tyre,
             hard.us_total / hard2.us_total, soft2.us_total / hard2.us_total);
    }
    bench_payload = 0, bench_soil = NULL;
  }
  if (made[0]) unlink(made);
  return rc ? 1 : 0;
}
