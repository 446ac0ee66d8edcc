/* The MuJoCo plug-in skog.tyre, loaded as a host loads it: registration,
 * config refused with clear messages, a parked wheel carrying its weight,
 * the outputs equal to the library's own step, the force applied on the
 * body, and the spin axis's sense. */
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#include "skog_mujoco.h"
#include "test_util.h"

static char last_warning[1024];
static char last_error[1024];
static jmp_buf on_error;

static void capture_warning(const char *msg) { snprintf(last_warning, sizeof last_warning, "%s", msg); }
static void capture_error(const char *msg) {
  snprintf(last_error, sizeof last_error, "%s", msg);
  longjmp(on_error, 1);
}

static int setup(void **state) {
  (void)state;
  mju_user_warning = capture_warning;
  mju_user_error = capture_error;
  mj_loadPluginLibrary(SKOG_MJ_TEST_PLUGIN);
  return 0;
}

/* A wheel of `mass` on a vertical slide (damper `damping`) at height z0,
 * with the plug-in's config lines. */
static mjModel *wheel_model(const char *config, const char *option, double z0, char *error,
                            size_t error_size) {
  char xml[4096];
  snprintf(xml, sizeof xml,
           "<mujoco><extension><plugin plugin=\"skog.tyre\"/></extension>"
           "<option timestep=\"0.001\" %s/>"
           "<worldbody><body name=\"wheel\" pos=\"0 0 %.17g\">"
           "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
           "<joint name=\"z\" type=\"slide\" axis=\"0 0 1\" damping=\"15000\"/>"
           "<joint name=\"spin\" type=\"hinge\" axis=\"0 1 0\"/>"
           "<inertial pos=\"0 0 0\" mass=\"1500\" diaginertia=\"60 60 60\"/>"
           "<geom type=\"cylinder\" size=\"0.66 0.3\" euler=\"90 0 0\" contype=\"0\" "
           "conaffinity=\"0\"/>"
           "<plugin plugin=\"skog.tyre\">%s</plugin></body></worldbody></mujoco>",
           option, z0, config);
  mjSpec *spec = mj_parseXMLString(xml, NULL, error, (int)error_size);
  if (!spec) return NULL;
  mjModel *m = mj_compile(spec, NULL);
  if (!m) snprintf(error, error_size, "%s", mjs_getError(spec));
  mj_deleteSpec(spec);
  return m;
}

static void plugin_is_registered(void **state) {
  (void)state;
  int slot = -1;
  const mjpPlugin *p = mjp_getPlugin(SKOG_MJ_PLUGIN_NAME, &slot);
  assert_non_null(p);
  assert_true(slot >= 0);
  assert_int_equal(p->capabilityflags, mjPLUGIN_PASSIVE);
  assert_int_equal(p->nattribute, 4);
  /* loading it again (as mj_loadAllPluginLibraries would) is harmless */
  mj_loadPluginLibrary(SKOG_MJ_TEST_PLUGIN);
  assert_ptr_equal(mjp_getPlugin(SKOG_MJ_PLUGIN_NAME, NULL), p);
}

/* A model whose config is bad: MuJoCo's compiler (which makes an mjData
 * to finish the model) fails, and its error carries the plug-in's line;
 * were it to compile, mj_makeData would fail after the same warning. */
static void expect_refused(const char *config, const char *option, const char *expected) {
  char error[1000] = "";
  last_warning[0] = last_error[0] = 0;
  mjModel *m = wheel_model(config, option, 0.7, error, sizeof error);
  const char *said = error;
  if (m) {
    mjData *volatile d = NULL;
    if (setjmp(on_error) == 0) d = mj_makeData(m);
    if (d) mj_deleteData(d);
    mj_deleteModel(m);
    assert_null(d);
    said = last_warning;
  }
  if (!strstr(said, expected) || !strstr(said, "skog.tyre: body 'wheel': ")) {
    print_error("expected '%s' in the message, got '%s'\n", expected, said);
    fail();
  }
}

static void bad_config_is_refused_with_a_message(void **state) {
  (void)state;
  expect_refused("<config key=\"tyre\" value=\"/nonexistent/none.tir\"/>", "",
                 "tyre: /nonexistent/none.tir: cannot open");
  expect_refused("<config key=\"terrain\" value=\"/nonexistent/none.grid\"/>", "",
                 "terrain: /nonexistent/none.grid");
  expect_refused("<config key=\"axis\" value=\"0 0 0\"/>", "", "axis: '0 0 0' is not");
  expect_refused("<config key=\"axis\" value=\"0 1\"/>", "", "axis: '0 1' is not");
  expect_refused("<config key=\"mu\" value=\"lots\"/>", "", "mu: 'lots' is not a number");
  expect_refused("<config key=\"mu\" value=\"-1\"/>", "", "mu: ");
  expect_refused("", "integrator=\"RK4\"", "RK4 integrator is not supported");
  char tyre[512];
  snprintf(tyre, sizeof tyre, "<config key=\"tyre\" value=\"%s/tests/unit/test_mujoco_plugin.c\"/>",
           SKOG_MJ_TEST_TOP);
  expect_refused(tyre, "", "test_mujoco_plugin.c:"); /* not a tyre file: file and line */
  /* an unknown key is MuJoCo's compiler's to refuse */
  char error[1000] = "";
  mjModel *m = wheel_model("<config key=\"tyer\" value=\"x\"/>", "", 0.7, error, sizeof error);
  assert_null(m);
  assert_non_null(strstr(error, "tyer"));
}

static mjData *make_data(const mjModel *m) {
  last_error[0] = 0;
  mjData *volatile d = NULL;
  if (setjmp(on_error) == 0) d = mj_makeData(m);
  if (!d) print_error("mj_makeData: %s / %s\n", last_warning, last_error);
  return d;
}

static void parked_wheel_carries_its_weight(void **state) {
  (void)state;
  char error[1000] = "";
  char config[512];
  snprintf(config, sizeof config, "<config key=\"tyre\" value=\"%s/tyres/"
           "forestry_600_55_26.5_100kPa.tir\"/>", SKOG_MJ_TEST_TOP);
  mjModel *m = wheel_model(config, "integrator=\"implicitfast\"", 0.68, error, sizeof error);
  assert_non_null(m);
  mjData *d = make_data(m);
  assert_non_null(d);
  int wheel = mj_name2id(m, mjOBJ_BODY, "wheel");
  while (d->time < 2.0) mj_step(m, d);
  const mjtNum *out = skog_mujoco_output(m, d, m->body_plugin[wheel]);
  double weight = 1500 * -m->opt.gravity[2];
  print_message("parked: Fz %.3f N, weight %.3f N (%.4f %%), %g elements in contact\n",
                out[SKOG_MJ_FORCE + 2], weight, 100 * (out[SKOG_MJ_FORCE + 2] / weight - 1),
                out[SKOG_MJ_ELEMENTS]);
  assert_near(out[SKOG_MJ_FORCE + 2], weight, 0.01 * weight);
  assert_near(out[SKOG_MJ_FZ], weight, 0.01 * weight);
  assert_true(out[SKOG_MJ_ELEMENTS] > 10 && out[SKOG_MJ_AREA] > 0);
  assert_true((int)out[SKOG_MJ_FLAGS] & SKOG_TYRE_CONTACT);
  /* a reset zeroes the outputs and the wheel starts afresh */
  mj_resetData(m, d);
  assert_true(out[SKOG_MJ_FORCE + 2] == 0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

static void outputs_are_the_library_step_and_the_force_is_applied(void **state) {
  (void)state;
  char error[1000] = "";
  mjModel *m = wheel_model("", "", 0.63, error, sizeof error);
  assert_non_null(m);
  mjData *d = make_data(m);
  assert_non_null(d);
  int wheel = mj_name2id(m, mjOBJ_BODY, "wheel");
  int vz = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "z")];
  d->qvel[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "x")]] = 1.0;
  d->qvel[vz] = -0.05;
  d->qvel[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "spin")]] = 1.8;
  mj_forward(m, d);
  const mjtNum *out = skog_mujoco_output(m, d, m->body_plugin[wheel]);

  skog_tyre_params *params = NULL;
  skog_tyre *tyre = NULL;
  skog_terrain *ground = NULL;
  skog_error err = {0, ""};
  assert_skog_ok(skog_tyre_params_default(&params, &err), &err);
  assert_skog_ok(skog_tyre_create(params, &tyre, &err), &err);
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.8, &ground, &err), &err);
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[2] = 0.63;
  w.velocity[0] = 1.0, w.velocity[2] = -0.05;
  w.angular_velocity[1] = 1.8;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_skog_ok(skog_tyre_step(tyre, ground, &w, 0.001, &o), &err);
  for (int k = 0; k < 3; k++) {
    assert_true(out[SKOG_MJ_FORCE + k] == o.force[k]); /* the same call, the same bits */
    assert_true(out[SKOG_MJ_MOMENT + k] == o.moment[k]);
  }
  assert_true(out[SKOG_MJ_SLIP_RATIO] == o.slip_ratio && out[SKOG_MJ_FZ] == o.fz);
  assert_true(o.fz > 10000 && o.slip_ratio != 0);
  /* on the slide's dof: the tyre's vertical force and the rig damper */
  assert_near(d->qfrc_passive[vz], o.force[2] - 15000 * -0.05, 1e-9 * o.fz);
  /* a second mj_forward at the same time does not step the tyre again */
  mjtNum before = out[SKOG_MJ_FX];
  mj_forward(m, d);
  assert_true(out[SKOG_MJ_FX] == before);
  assert_near(d->qfrc_passive[vz], o.force[2] - 15000 * -0.05, 1e-9 * o.fz);
  skog_tyre_free(tyre);
  skog_tyre_params_free(params);
  skog_terrain_free(ground);
  mj_deleteData(d);
  mj_deleteModel(m);
}

/* A wheel spun about +y (its left) at standstill drives itself along +x:
 * the axis and the body's angular velocity reach the tyre the right way. */
static void a_spinning_wheel_drives_forward(void **state) {
  (void)state;
  char error[1000] = "";
  mjModel *m = wheel_model("", "integrator=\"implicitfast\"", 0.63, error, sizeof error);
  assert_non_null(m);
  mjData *d = make_data(m);
  assert_non_null(d);
  int vx = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "x")];
  int spin = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "spin")];
  d->qvel[spin] = 3.0;
  while (d->time < 0.3) mj_step(m, d);
  print_message("after 0.3 s: vx %.3f m/s, spin %.3f rad/s\n", d->qvel[vx], d->qvel[spin]);
  assert_true(d->qvel[vx] > 0.1);
  assert_true(d->qvel[spin] < 3.0); /* friction slows the spin */
  mj_deleteData(d);
  mj_deleteModel(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(plugin_is_registered),
      cmocka_unit_test(bad_config_is_refused_with_a_message),
      cmocka_unit_test(parked_wheel_carries_its_weight),
      cmocka_unit_test(outputs_are_the_library_step_and_the_force_is_applied),
      cmocka_unit_test(a_spinning_wheel_drives_forward),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
