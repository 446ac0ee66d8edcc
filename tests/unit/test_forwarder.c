/* skog-sim's core: the machine file parser (every error names
 * file:line: [section]: key), the merging of fixed parts into bodies
 * against closed forms, the Valmet 840 file's mechanism, the steering
 * profile, and the ODE model in free fall (no ground) against the
 * semi-implicit Euler closed form; with the plug-in built, a parked
 * machine's tyre loads add up to its weight. Built by
 * tools/skog-sim/build.mk (it needs ODE and libdl). */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

#include "machine.h"
#include "sim.h"
#include "steer.h"

#ifndef FORWARDER_TOP
#define FORWARDER_TOP "."
#endif
#ifndef FORWARDER_PLUGIN
#define FORWARDER_PLUGIN "libskog_ode.so"
#endif

static const char *machine_path(void) { return FORWARDER_TOP "/machines/valmet840.machine"; }

/* --- the parser ------------------------------------------------------------ */

/* A small valid machine: a body, an arm on a hinge, one wheel. */
static const char small[] =
    "skog-machine 1\n"
    "[part body]\nmass = 100\ncg = 0 0 1\ninertia = 10 10 10\n"
    "[part arm]\nmass = 10\ncg = 1 0 0.5\ninertia = 1 1 1\n"
    "[joint pivot]\ntype = hinge\nparts = body arm\nanchor = 1 0 0.5\naxis = 0 -2 0\nlimits = -30 30\n"
    "role = bogie_front\n"
    "[wheel w]\ncarrier = arm\ncentre = 1.5 0 0.5\naxis = 0 1 0\nmass = 5\ninertia = 1 0.6\n"
    "tyre = t.tir\n"
    "[driveline]\nmax_wheel_torque = 100\nrolling_radius = 0.5\nspeed_kp = 1\nspeed_ki = 0\n"
    "max_acceleration = 1\nbrake_torque = 100\n";

static void parses_small(void **state) {
  (void)state;
  mc_machine *m = malloc(sizeof *m);
  skog_error err;
  assert_skog_ok(mc_parse(small, strlen(small), "small.machine", m, &err), &err);
  assert_int_equal(m->nparts, 2);
  assert_int_equal(m->njoints, 1);
  assert_int_equal(m->nwheels, 1);
  assert_int_equal(m->joints[0].type, MC_JOINT_HINGE);
  assert_int_equal(m->joints[0].role, MC_ROLE_BOGIE_FRONT);
  /* the axis is normalised; limits in radians */
  assert_near(m->joints[0].axis1[1], -1.0, 1e-15);
  assert_near(m->joints[0].hi1, 30 * 3.14159265358979323846 / 180, 1e-15);
  assert_string_equal(m->wheels[0].tyre, "t.tir");
  assert_int_equal(m->wheels[0].carrier, 1);
  free(m);
}

/* Replaces the first occurrence of from by to in small, parses it, and
 * checks the code and that the message starts with want. */
static void expect_error(const char *from, const char *to, int code, const char *want) {
  char text[4096];
  const char *at = strstr(small, from);
  assert_non_null(at);
  size_t pre = (size_t)(at - small);
  snprintf(text, sizeof text, "%.*s%s%s", (int)pre, small, to, at + strlen(from));
  mc_machine *m = malloc(sizeof *m);
  skog_error err = {0, ""};
  int rc = mc_parse(text, strlen(text), "x.machine", m, &err);
  if (rc != code || strncmp(err.message, want, strlen(want)) != 0) {
    print_error("replacing '%s' by '%s': got %d '%s', expected %d '%s...'\n", from, to, rc, err.message,
                code, want);
    fail();
  }
  assert_int_equal(err.code, code);
  assert_null(strchr(err.message, '\n')); /* one line */
  /* nothing half-filled */
  assert_int_equal(m->nparts, 0);
  free(m);
}

static void errors_name_file_line_key(void **state) {
  (void)state;
  expect_error("skog-machine 1", "skog-machine 2", SKOG_EUNSUPPORTED, "x.machine:1: format version");
  expect_error("skog-machine 1", "machine 1", SKOG_EFORMAT, "x.machine:1: expected 'skog-machine 1'");
  expect_error("mass = 100", "mass = 0", SKOG_ERANGE, "x.machine:3: [part body]: mass: 0 is out of range");
  expect_error("mass = 100", "mass = 1e400", SKOG_ERANGE, "x.machine:3: [part body]: mass: ");
  expect_error("mass = 100", "mass = nan", SKOG_EFORMAT, "x.machine:3: [part body]: mass: 'nan' is not a number");
  expect_error("mass = 100", "mas = 100", SKOG_EKEY, "x.machine:3: [part body]: mas: unknown key");
  expect_error("mass = 100\n", "", SKOG_EKEY, "x.machine:2: [part body]: mass: missing");
  expect_error("cg = 0 0 1", "cg = 0 0", SKOG_EFORMAT, "x.machine:4: [part body]: cg: expected 3 numbers, got 2");
  expect_error("cg = 0 0 1", "cg = 0 0 1 4", SKOG_EFORMAT, "x.machine:4: [part body]: cg: expected 3 numbers, got more");
  expect_error("cg = 0 0 1", "cg = 0 0 1\ncg = 1 1 1", SKOG_EFORMAT, "x.machine:5: [part body]: cg: repeated (first on line 4)");
  expect_error("inertia = 10 10 10", "inertia = 1 1 10", SKOG_ERANGE,
               "x.machine:5: [part body]: inertia: not a real body's inertia");
  expect_error("[part arm]", "[part body]", SKOG_EFORMAT, "x.machine:6: [part body]: name already used on line 2");
  expect_error("[part arm]", "[bogie arm]", SKOG_EFORMAT, "x.machine:6: '[bogie': unknown section");
  expect_error("[part arm]", "[part]", SKOG_EFORMAT, "x.machine:6: [part NAME]: expected one name");
  expect_error("type = hinge", "type = slider", SKOG_EFORMAT, "x.machine:11: [joint pivot]: type: 'slider' is not a joint type");
  expect_error("axis = 0 -2 0", "axis = 0 0 0", SKOG_ERANGE, "x.machine:14: [joint pivot]: axis: the axis has no length");
  expect_error("limits = -30 30", "limits = 30 -30", SKOG_ERANGE, "x.machine:15: [joint pivot]: limits: the lower limit");
  expect_error("parts = body arm", "parts = body body", SKOG_EFORMAT, "x.machine:12: [joint pivot]: parts: a part joined to itself");
  expect_error("parts = body arm", "parts = body w", SKOG_EKEY, "x.machine:12: [joint pivot]: parts: no part named 'w' (a wheel");
  expect_error("type = hinge", "type = fixed", SKOG_EKEY, "x.machine:13: [joint pivot]: anchor: not a key of a fixed joint");
  expect_error("role = bogie_front", "role = steering", SKOG_EFORMAT, "x.machine:16: [joint pivot]: role: 'steering' is not a role");
  expect_error("carrier = arm", "carrier = frame", SKOG_EKEY, "x.machine:18: [wheel w]: carrier: no part named 'frame'");
  expect_error("inertia = 1 0.6", "inertia = 2 0.6", SKOG_ERANGE, "x.machine:22: [wheel w]: inertia: spin moment 2 exceeds");
  expect_error("tyre = t.tir", "tyre = \"t.tir", SKOG_EFORMAT, "x.machine:23: [wheel w]: tyre: unterminated quoted path");
  expect_error("brake_torque = 100\n", "brake_torque = 100\n[driveline]\n", SKOG_EFORMAT,
               "x.machine:31: [driveline]: section repeated (first on line 24)");
  expect_error("speed_ki = 0\n", "", SKOG_EKEY, "x.machine:24: [driveline]: speed_ki: missing");
  expect_error("[driveline]", "[driveline x]", SKOG_EFORMAT, "x.machine:24: [driveline] takes no name");
  expect_error("mass = 100", "mass 100", SKOG_EFORMAT, "x.machine:3: [part body]: 'mass 100': expected key = value");
  expect_error("[part body]\n", "", SKOG_EFORMAT, "x.machine:2: mass: key before the first [section]");
  /* the machine as a whole */
  expect_error("[joint pivot]\ntype = hinge\nparts = body arm\nanchor = 1 0 0.5\naxis = 0 -2 0\nlimits = -30 30\nrole = bogie_front\n",
               "", SKOG_EFORMAT, "x.machine:6: [part arm]: not joined to 'body' by any chain of joints");
  expect_error("[wheel w]", "[joint again]\ntype = universal\nparts = arm body\nanchor = 0 0 0\naxis1 = 0 0 1\naxis2 = 1 0 0\n[wheel w]",
               SKOG_EFORMAT, "x.machine:19: [joint again]: parts: 'arm' and 'body' are already joined: the joint would close a loop");
  expect_error("[wheel w]", "[joint u]\ntype = universal\nparts = arm body\nanchor = 0 0 0\naxis1 = 0 0 1\naxis2 = 1 0 0.1\n[wheel w]",
               SKOG_ERANGE, "x.machine:22: [joint u]: axis2: not at right angles to axis1");
  expect_error("[driveline]", "[steering]\njoint = pivot\nmax_angle = 40\nmax_rate = 10\nmax_torque = 1\ngain = 1\n[driveline]",
               SKOG_EFORMAT, "x.machine:25: [steering]: joint: 'pivot' is not a universal joint");
  expect_error("[driveline]\nmax_wheel_torque = 100\nrolling_radius = 0.5\nspeed_kp = 1\nspeed_ki = 0\nmax_acceleration = 1\nbrake_torque = 100\n",
               "", SKOG_EFORMAT, "x.machine: no [driveline] section");
}

static void hostile_input_is_refused(void **state) {
  (void)state;
  mc_machine *m = malloc(sizeof *m);
  skog_error err;
  char nul[] = "skog-machine 1\n[part a\0]\n";
  assert_int_equal(mc_parse(nul, sizeof nul - 1, "n", m, &err), SKOG_EFORMAT);
  assert_string_equal(err.message, "n:2: NUL byte: not a text file");
  char *big = malloc(2000);
  memset(big, 'a', 2000);
  memcpy(big, "skog-machine 1\n", 15);
  assert_int_equal(mc_parse(big, 2000, "b", m, &err), SKOG_EFORMAT);
  assert_string_equal(err.message, "b:2: line longer than 1024 bytes");
  free(big);
  assert_int_equal(mc_parse("", 0, "e", m, &err), SKOG_EFORMAT);
  assert_int_equal(mc_load("/nonexistent/x.machine", m, &err), SKOG_EIO);
  assert_string_equal(err.message, "/nonexistent/x.machine: cannot open: No such file or directory");
  free(m);
}

/* --- bodies ------------------------------------------------------------------ */

/* Two parts fixed together: the combined mass, cg and inertia are the
 * parallel axis theorem's; the wheel keeps its own body with its inertia
 * turned onto its axis. */
static void fixed_parts_merge_by_parallel_axes(void **state) {
  (void)state;
  const char text[] =
      "skog-machine 1\n"
      "[part a]\nmass = 2\ncg = 1 0 0\ninertia = 1 2 3\n"
      "[part b]\nmass = 6\ncg = -1 2 0\ninertia = 4 5 6\nproducts = 0.5 0 0\n"
      "[joint ab]\ntype = fixed\nparts = a b\n"
      "[wheel w]\ncarrier = b\ncentre = 0 0 0\naxis = 1 0 0\nmass = 1\ninertia = 0.5 0.3\ntyre = t\n"
      "[driveline]\nmax_wheel_torque = 1\nrolling_radius = 1\nspeed_kp = 0\nspeed_ki = 0\n"
      "max_acceleration = 1\nbrake_torque = 1\n";
  mc_machine *m = malloc(sizeof *m);
  mc_assembly *a = malloc(sizeof *a);
  skog_error err;
  assert_skog_ok(mc_parse(text, strlen(text), "t", m, &err), &err);
  assert_skog_ok(mc_assemble(m, 0, a, &err), &err);
  assert_int_equal(a->nbodies, 2);
  assert_int_equal(a->nfixed, 1);
  const mc_body *b = &a->bodies[0];
  assert_string_equal(b->name, "a");
  assert_int_equal(b->nparts, 2);
  assert_near(b->mass, 8, 0);
  /* cg = (2 (1,0,0) + 6 (-1,2,0)) / 8 = (-0.5, 1.5, 0) */
  assert_near(b->cg[0], -0.5, 1e-15);
  assert_near(b->cg[1], 1.5, 1e-15);
  /* offsets r_a = (1.5,-1.5,0), r_b = (-0.5,0.5,0):
   * Ixx = 1 + 4 + 2*1.5^2 + 6*0.5^2 = 11; Iyy = 2 + 5 + 2*1.5^2 + 6*0.5^2 = 13;
   * Izz = 3 + 6 + 2*4.5 + 6*0.5 = 21; Ixy = 0.5 - (2*1.5*-1.5 + 6*-0.5*0.5) = 6.5 */
  assert_near(b->inertia[0], 11, 1e-12);
  assert_near(b->inertia[1], 13, 1e-12);
  assert_near(b->inertia[2], 21, 1e-12);
  assert_near(b->inertia[3], 6.5, 1e-12);
  assert_near(b->inertia[4], 0, 1e-12);
  const mc_body *w = &a->bodies[1];
  assert_int_equal(w->wheel, 0);
  assert_near(w->inertia[0], 0.5, 1e-15); /* spin about x */
  assert_near(w->inertia[1], 0.3, 1e-15);
  assert_near(a->total_mass, 9, 0);
  free(m), free(a);
}

/* The Valmet 840 file: the report's mechanism (model.md §14) after merging. */
static void valmet840_mechanism(void **state) {
  (void)state;
  mc_machine *m = malloc(sizeof *m);
  mc_assembly *a = malloc(sizeof *a);
  skog_error err;
  assert_skog_ok(mc_load(machine_path(), m, &err), &err);
  int fixed = 0, hinge = 0, universal = 0, front = 0, rear = 0;
  for (int j = 0; j < m->njoints; j++) {
    fixed += m->joints[j].type == MC_JOINT_FIXED;
    hinge += m->joints[j].type == MC_JOINT_HINGE;
    universal += m->joints[j].type == MC_JOINT_UNIVERSAL;
    front += m->joints[j].role == MC_ROLE_BOGIE_FRONT;
    rear += m->joints[j].role == MC_ROLE_BOGIE_REAR;
  }
  assert_int_equal(m->nwheels, 8);       /* eight-wheel drive */
  assert_int_equal(hinge, 4);            /* four bogie arms; + 8 wheel revolutes = the report's 12 */
  assert_int_equal(universal, 1);        /* the articulation: steering yaw + free roll */
  assert_int_equal(front, 2);
  assert_int_equal(rear, 2);
  assert_true(m->steering.present);
  assert_int_equal(m->joints[m->steering.joint].type, MC_JOINT_UNIVERSAL);
  assert_skog_ok(mc_assemble(m, 0, a, &err), &err);
  assert_int_equal(a->nfixed, fixed);
  /* two frames and four arms, and the eight wheels */
  assert_int_equal(a->nbodies, 14);
  assert_near(a->total_mass, 12800, 1e-9); /* the service weight of the file */
  /* every body physical (ODE asserts on one that is not) */
  for (int b = 0; b < a->nbodies; b++) assert_true(mc_inertia_physical(a->bodies[b].inertia, 1e-9));
  /* the payload moves the cg toward its own (closed form) */
  mc_assembly *p = malloc(sizeof *p);
  assert_skog_ok(mc_assemble(m, 12000, p, &err), &err);
  assert_near(p->total_mass, 24800, 1e-9);
  assert_near(p->cg[0], (12800 * a->cg[0] + 12000 * m->payload.cg[0]) / 24800, 1e-12);
  assert_near(p->cg[2], (12800 * a->cg[2] + 12000 * m->payload.cg[2]) / 24800, 1e-12);
  assert_int_equal(mc_assemble(m, m->payload.max_mass + 1, p, &err), SKOG_ERANGE);
  assert_int_equal(mc_assemble(m, -1, p, &err), SKOG_ERANGE);
  free(m), free(a), free(p);
}

/* --- the steering profile ---------------------------------------------------- */

static void steering_profile(void **state) {
  (void)state;
  steer_profile p;
  skog_error err;
  const char text[] = "# s angle\n0 0\n10 20 # deg\n\n20, -10\n";
  assert_skog_ok(steer_parse(text, strlen(text), "s", &p, &err), &err);
  assert_int_equal(p.n, 3);
  const double d = 3.14159265358979323846 / 180;
  assert_near(steer_at(&p, -5), 0, 0);
  assert_near(steer_at(&p, 5), 10 * d, 1e-15);
  assert_near(steer_at(&p, 15), 5 * d, 1e-15);
  assert_near(steer_at(&p, 99), -10 * d, 1e-15);
  steer_free(&p);
  assert_int_equal(steer_parse("0 0\n0 1\n", 8, "s", &p, &err), SKOG_EFORMAT);
  assert_string_equal(err.message, "s:2: distance_m: not greater than the line before");
  assert_int_equal(steer_parse("0 95\n", 5, "s", &p, &err), SKOG_ERANGE);
  assert_int_equal(steer_parse("0 x\n", 4, "s", &p, &err), SKOG_EFORMAT);
  assert_int_equal(steer_parse("# none\n", 7, "s", &p, &err), SKOG_EFORMAT);
}

/* --- the ODE model ------------------------------------------------------------ */

static char track[64];

static int make_track(void **state) {
  (void)state;
  snprintf(track, sizeof track, "/tmp/test_forwarder_%ld.grid", (long)getpid());
  enum { NX = 141, NY = 51 };
  static double z[NX * NY];
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = NX, d.ny = NY, d.dx = d.dy = 0.1, d.z = z, d.mu_default = 0.8;
  skog_terrain *t;
  skog_error err;
  if (skog_terrain_create_grid(&d, &t, &err) || skog_terrain_save(t, track, &err)) return -1;
  skog_terrain_free(t);
  return 0;
}

static int remove_track(void **state) {
  (void)state;
  unlink(track);
  return 0;
}

/* With no ground the machine falls as one: ODE's semi-implicit Euler gives
 * v_n = -g n dt exactly, and the energy loses m g^2 dt^2 / 2 per step; the
 * joints carry nothing, so their angles stay 0. */
static void free_fall_without_ground(void **state) {
  (void)state;
  sim_config c;
  sim_config_default(&c);
  c.machine_path = machine_path();
  c.track_path = track;
  c.contact = SIM_CONTACT_NONE;
  c.speed = 0;
  c.drop = 5;
  sim *s;
  skog_error err;
  assert_skog_ok(sim_create(&c, &s, &err), &err);
  double e0 = sim_energy(s), m = sim_total_mass(s), g = sim_gravity(s);
  const int n = 200;
  for (int i = 0; i < n; i++) assert_skog_ok(sim_step(s, &err), &err);
  double p0[3], p1[3];
  sim_body_position(s, 0, p0);
  sim_step(s, &err);
  sim_body_position(s, 0, p1);
  /* x_{n+1} - x_n = dt v_{n+1} = -g (n+1) dt^2 */
  assert_near(p1[2] - p0[2], -g * (n + 1) * c.dt * c.dt, 1e-12);
  assert_near(sim_energy(s) - e0, -0.5 * m * g * g * c.dt * c.dt * (n + 1), 1e-6 * m * g);
  for (int j = 0; j < sim_machine(s)->njoints; j++) assert_near(sim_joint_angle(s, j, 0), 0, 1e-9);
  sim_destroy(s);
}

/* The articulation follows its set point at the rate limit (machine
 * lifted off the ground: nothing but inertia resists the steering). */
static void steering_rate_limit(void **state) {
  (void)state;
  char prof[64];
  snprintf(prof, sizeof prof, "/tmp/test_forwarder_%ld.steer", (long)getpid());
  FILE *f = fopen(prof, "w");
  assert_non_null(f);
  fputs("0 30\n", f);
  fclose(f);
  sim_config c;
  sim_config_default(&c);
  c.machine_path = machine_path();
  c.track_path = track;
  c.contact = SIM_CONTACT_NONE;
  c.steer_path = prof;
  c.speed = 0;
  sim *s;
  skog_error err;
  assert_skog_ok(sim_create(&c, &s, &err), &err);
  const mc_steering *st = &sim_machine(s)->steering;
  /* after 1 s: the set point has moved max_rate x 1 s */
  for (int i = 0; i < 1000; i++) assert_skog_ok(sim_step(s, &err), &err);
  assert_near(sim_steer_setpoint(s), st->max_rate * 1.0, 1e-9);
  double a1 = sim_joint_angle(s, st->joint, 0);
  assert_true(a1 > 0 && a1 <= st->max_rate * 1.0 + 1e-3);
  /* and reaches 30 deg: rate-limited to 18 deg/s, in about 1.7 s */
  for (int i = 0; i < 2000; i++) assert_skog_ok(sim_step(s, &err), &err);
  assert_near(sim_joint_angle(s, st->joint, 0), 30 * 3.14159265358979323846 / 180, 0.5 * 3.14159265358979323846 / 180);
  sim_destroy(s);
  unlink(prof);
}

/* With the plug-in: parked on flat ground, the tyre loads add up to the
 * weight within 1 %, as a mean over 2-4 s: the dropped machine still
 * swings then with a period near 2 s (test_skog_sim_equilibrium.sh holds
 * 0.5 % over 7-8 s). */
static void parked_loads_carry_the_weight(void **state) {
  (void)state;
  if (access(FORWARDER_PLUGIN, R_OK) != 0) {
    print_message("the plug-in %s is not built: skipped\n", FORWARDER_PLUGIN);
    skip();
  }
  sim_config c;
  sim_config_default(&c);
  c.machine_path = machine_path();
  c.track_path = track;
  c.plugin_path = FORWARDER_PLUGIN;
  c.speed = 0;
  sim *s;
  skog_error err;
  assert_skog_ok(sim_create(&c, &s, &err), &err);
  double sum = 0;
  for (int i = 0; i < 4000; i++) {
    assert_skog_ok(sim_step(s, &err), &err);
    if (i < 2000) continue;
    for (int k = 0; k < sim_wheel_count(s); k++) {
      sim_wheel_out w;
      sim_wheel(s, k, &w);
      assert_true(w.in_contact > 0);
      sum += w.fz / 2000;
    }
  }
  double weight = sim_total_mass(s) * sim_gravity(s);
  assert_near(sum, weight, 0.01 * weight);
  sim_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(parses_small),
      cmocka_unit_test(errors_name_file_line_key),
      cmocka_unit_test(hostile_input_is_refused),
      cmocka_unit_test(fixed_parts_merge_by_parallel_axes),
      cmocka_unit_test(valmet840_mechanism),
      cmocka_unit_test(steering_profile),
      cmocka_unit_test(free_fall_without_ground),
      cmocka_unit_test(steering_rate_limit),
      cmocka_unit_test(parked_loads_carry_the_weight),
  };
  return cmocka_run_group_tests(tests, make_track, remove_track);
}
