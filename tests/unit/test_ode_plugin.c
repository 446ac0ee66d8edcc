/* The ODE plug-in, loaded with dlopen as a host would: the entry serves
 * only known ABIs, arguments are checked before ODE sees them (its asserts
 * abort), the tyre's output is what lands in the body's accumulators, a
 * loaded wheel settles at the tyre's own static deflection, collide picks
 * out the wheels, and a NaN state gives an error instead of a NaN force.
 *
 * The plug-in's path is compiled in (SKOG_ODE_TEST_PLUGIN); the environment
 * variable SKOG_ODE_PLUGIN overrides it. */
#include <stddef.h>
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

#include "skog_ode.h"
#include "test_util.h"

#ifndef SKOG_ODE_TEST_PLUGIN
#define SKOG_ODE_TEST_PLUGIN "libskog_ode.so"
#endif

static const double g = 9.81;

typedef struct {
  void *so;
  skog_ode_plugin_entry_fn entry;
  const skog_ode_plugin *api;
} plugin;

static int load_plugin(void **state) {
  static plugin p; /* the group's fixture; cmocka hands it to each test */
  const char *path = getenv("SKOG_ODE_PLUGIN");
  if (!path) path = SKOG_ODE_TEST_PLUGIN;
  p.so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!p.so) {
    print_error("dlopen %s: %s\n", path, dlerror());
    return -1;
  }
  *(void **)&p.entry = dlsym(p.so, SKOG_ODE_ENTRY_SYMBOL);
  p.api = p.entry ? p.entry(SKOG_ODE_ABI_VERSION) : NULL;
  if (!p.api) return -1;
  dInitODE2(0);
  *state = &p;
  return 0;
}

static int unload_plugin(void **state) {
  plugin *p = *state;
  dCloseODE();
  dlclose(p->so);
  return 0;
}

/* A world, a flat skog ground at z = 0 and the default tyre. */
typedef struct {
  const skog_ode_plugin *api;
  dWorldID world;
  skog_terrain *ground;
  skog_tyre_params *params;
  double r0;
  skog_ode *ode;
} scene;

static scene make_scene(void **state) {
  plugin *p = *state;
  scene s = {p->api, dWorldCreate(), NULL, NULL, 0, NULL};
  skog_error err;
  dWorldSetGravity(s.world, 0, 0, -g);
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.8, &s.ground, &err), &err);
  assert_skog_ok(skog_tyre_params_default(&s.params, &err), &err);
  assert_int_equal(skog_tyre_params_get(s.params, "UNLOADED_RADIUS", &s.r0), SKOG_OK);
  assert_skog_ok(s.api->create(s.world, s.ground, &s.ode, &err), &err);
  return s;
}

static void free_scene(scene *s) {
  s->api->destroy(s->ode);
  skog_tyre_params_free(s->params);
  skog_terrain_free(s->ground);
  dWorldDestroy(s->world);
}

/* A wheel body of mass kg (a cylinder about its y axis) centred at (x, 0, z). */
static dBodyID make_wheel(dWorldID world, double kg, double r0, double x, double z) {
  dBodyID b = dBodyCreate(world);
  dMass m;
  dMassSetCylinderTotal(&m, kg, 2, r0, 0.6);
  dBodySetMass(b, &m);
  dBodySetPosition(b, x, 0, z);
  return b;
}

static const double axis_y[3] = {0, 1, 0};

static void entry_serves_only_known_abis(void **state) {
  plugin *p = *state;
  const skog_ode_plugin *api = p->api;
  assert_non_null(api);
  assert_true(api->struct_size >= sizeof(skog_ode_plugin));
  assert_int_equal(api->abi_version, SKOG_ODE_ABI_VERSION);
  assert_non_null(api->name);
  assert_non_null(strstr(api->name, "skog_ode"));
  assert_non_null(api->create);
  assert_non_null(api->attach);
  assert_non_null(api->step);
  assert_non_null(api->output);
  assert_non_null(api->collide);
  assert_non_null(api->destroy);
  assert_non_null(api->last_error);
  assert_non_null(api->wheel_count);
  assert_true(api->struct_size >= offsetof(skog_ode_plugin, set_threads) + sizeof api->set_threads);
  assert_non_null(api->set_threads);
  /* soft ground, appended for libskog 0.2 */
  assert_true(api->struct_size >= offsetof(skog_ode_plugin, soil_info) + sizeof api->soil_info);
  assert_non_null(api->set_soil);
  assert_non_null(api->soil_info);
  /* The same table every time: it is static and shared. */
  assert_ptr_equal(p->entry(SKOG_ODE_ABI_VERSION), api);
  assert_null(p->entry(0));
  assert_null(p->entry(SKOG_ODE_ABI_VERSION + 1));
  assert_null(p->entry(999));
  assert_null(p->entry(~0u));
}

static void create_checks_its_arguments(void **state) {
  plugin *p = *state;
  const skog_ode_plugin *api = p->api;
  /* The Debian ODE is double precision: create must accept it. */
  assert_int_equal(dCheckConfiguration("ODE_double_precision"), 1);
  dWorldID world = dWorldCreate();
  skog_terrain *ground = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_plane(0, 0, 0, 0.8, &ground, &err), &err);
  skog_ode *ode = (skog_ode *)&err; /* must be reset to NULL on failure */
  assert_int_equal(api->create(NULL, ground, &ode, &err), SKOG_EINVAL);
  assert_null(ode);
  assert_non_null(strstr(err.message, "world"));
  assert_int_equal(api->create(world, NULL, &ode, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "terrain"));
  assert_int_equal(api->create(world, ground, NULL, &err), SKOG_EINVAL);
  assert_int_equal(api->create(world, ground, NULL, NULL), SKOG_EINVAL);
  assert_skog_ok(api->create(world, ground, &ode, &err), &err);
  assert_int_equal(api->wheel_count(ode), 0);
  assert_int_equal(api->wheel_count(NULL), 0);
  assert_int_equal(api->last_error(ode, &err), SKOG_OK);
  assert_string_equal(err.message, "");
  assert_int_equal(api->last_error(NULL, &err), SKOG_EINVAL);
  assert_int_equal(api->last_error(ode, NULL), SKOG_EINVAL);
  /* Threads: 1 to 64, and back to one. */
  assert_int_equal(api->set_threads(ode, 0, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "threads"));
  assert_int_equal(api->set_threads(ode, 65, &err), SKOG_ERANGE);
  assert_int_equal(api->set_threads(NULL, 2, &err), SKOG_EINVAL);
  assert_skog_ok(api->set_threads(ode, 4, &err), &err);
  assert_skog_ok(api->set_threads(ode, 2, &err), &err);
  api->destroy(ode);
  api->destroy(NULL);
  skog_terrain_free(ground);
  dWorldDestroy(world);
}

static void attach_checks_body_and_axis(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index = 7;
  dBodyID a = make_wheel(s.world, 200, s.r0, 0, s.r0);
  const double zero[3] = {0, 0, 0}, nan_axis[3] = {0, NAN, 0}, inf_axis[3] = {INFINITY, 0, 0};
  assert_int_equal(s.api->attach(NULL, a, axis_y, s.params, &index, &err), SKOG_EINVAL);
  assert_int_equal(s.api->attach(s.ode, NULL, axis_y, s.params, &index, &err), SKOG_EINVAL);
  assert_int_equal(index, -1);
  assert_int_equal(s.api->attach(s.ode, a, NULL, s.params, &index, &err), SKOG_EINVAL);
  assert_int_equal(s.api->attach(s.ode, a, zero, s.params, &index, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "axis"));
  assert_int_equal(s.api->attach(s.ode, a, nan_axis, s.params, &index, &err), SKOG_EINVAL);
  assert_int_equal(s.api->attach(s.ode, a, inf_axis, s.params, &index, &err), SKOG_EINVAL);
  /* The instance remembers the failure for hosts that passed no err. */
  assert_int_equal(s.api->last_error(s.ode, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "axis"));
  /* A body of another world is refused before ODE could mix the two. */
  dWorldID other = dWorldCreate();
  dBodyID stranger = dBodyCreate(other);
  assert_int_equal(s.api->attach(s.ode, stranger, axis_y, s.params, &index, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "world"));
  assert_int_equal(s.api->wheel_count(s.ode), 0);

  assert_skog_ok(s.api->attach(s.ode, a, axis_y, s.params, &index, &err), &err);
  assert_int_equal(index, 0);
  assert_int_equal(s.api->attach(s.ode, a, axis_y, s.params, &index, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "already"));
  /* NULL params: the library's default tyre. */
  dBodyID b = make_wheel(s.world, 200, s.r0, 3, s.r0);
  assert_skog_ok(s.api->attach(s.ode, b, axis_y, NULL, &index, &err), &err);
  assert_int_equal(index, 1);
  assert_int_equal(s.api->wheel_count(s.ode), 2);
  assert_int_equal(s.api->last_error(s.ode, &err), SKOG_OK);
  dWorldDestroy(other);
  free_scene(&s);
}

/* The axis is normalised: a long axis gives the same forces as a unit one,
 * bit for bit, and huge finite components do not overflow. The parameters
 * are copied: freeing them after attach changes nothing. */
static void attach_normalises_the_axis_and_copies_params(void **state) {
  scene s = make_scene(state);
  skog_error err;
  const double z = s.r0 - 0.03; /* 3 cm into the ground */
  const double long_axis[3] = {0, 2.5, 0}, huge_axis[3] = {0, 1e300, 0};
  dBodyID w[3];
  int index;
  for (int i = 0; i < 3; i++) { /* in one place: no geoms, nothing collides */
    w[i] = make_wheel(s.world, 200, s.r0, 0, z);
    dBodySetLinearVel(w[i], 1.0, 0, 0);
  }
  skog_tyre_params *own = NULL;
  assert_skog_ok(skog_tyre_params_copy(s.params, &own, &err), &err);
  assert_skog_ok(s.api->attach(s.ode, w[0], axis_y, own, &index, &err), &err);
  skog_tyre_params_free(own);
  assert_skog_ok(s.api->attach(s.ode, w[1], long_axis, s.params, &index, &err), &err);
  assert_skog_ok(s.api->attach(s.ode, w[2], huge_axis, s.params, &index, &err), &err);
  assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
  skog_tyre_output o[3];
  for (int i = 0; i < 3; i++) {
    o[i] = (skog_tyre_output)SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(s.api->output(s.ode, i, &o[i]), SKOG_OK);
  }
  assert_true(o[0].fz > 0);
  for (int i = 1; i < 3; i++) {
    for (int k = 0; k < 3; k++) {
      assert_true(o[i].force[k] == o[0].force[k]);
      assert_true(o[i].moment[k] == o[0].moment[k]);
    }
    assert_true(o[i].deflection == o[0].deflection);
  }
  free_scene(&s);
}

/* What step adds to the body is exactly the tyre's output, and the ground
 * pushes the wheel up. A wheel in the air gets nothing. */
static void step_adds_the_output_to_the_body(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int i0, i1;
  dBodyID down = make_wheel(s.world, 200, s.r0, 0, s.r0 - 0.03);
  dBodyID up = make_wheel(s.world, 200, s.r0, 5, s.r0 + 0.10);
  dBodySetLinearVel(down, 1.0, 0, 0); /* skidding: a friction force too */
  assert_skog_ok(s.api->attach(s.ode, down, axis_y, s.params, &i0, &err), &err);
  assert_skog_ok(s.api->attach(s.ode, up, axis_y, s.params, &i1, &err), &err);
  assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
  assert_int_equal(s.api->last_error(s.ode, &err), SKOG_OK);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(s.api->output(s.ode, i0, &o), SKOG_OK);
  assert_true(o.force[2] > 0);
  assert_true(o.fz > 0);
  assert_true(o.flags & SKOG_TYRE_CONTACT);
  const dReal *f = dBodyGetForce(down), *t = dBodyGetTorque(down);
  for (int k = 0; k < 3; k++) {
    assert_true(f[k] == o.force[k]); /* one addition to a cleared accumulator */
    assert_true(t[k] == o.moment[k]);
  }
  assert_int_equal(s.api->output(s.ode, i1, &o), SKOG_OK);
  assert_false(o.flags & SKOG_TYRE_CONTACT);
  f = dBodyGetForce(up);
  t = dBodyGetTorque(up);
  for (int k = 0; k < 3; k++) {
    assert_true(f[k] == 0 && t[k] == 0);
  }
  free_scene(&s);
}

/* The moment's sign, end to end: a wheel that skids forward without spin
 * is slowed and spun up in the rolling direction (axis +y to the left, so
 * forward rolling is +omega_y). */
static void a_skidding_wheel_spins_up(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index;
  dBodyID w = make_wheel(s.world, 1700, s.r0, 0, s.r0 - 0.03);
  dBodySetLinearVel(w, 1.0, 0, 0);
  assert_skog_ok(s.api->attach(s.ode, w, axis_y, s.params, &index, &err), &err);
  for (int i = 0; i < 100; i++) {
    assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
    dWorldStep(s.world, 1e-3);
  }
  const dReal *v = dBodyGetLinearVel(w), *omega = dBodyGetAngularVel(w);
  assert_true(v[0] < 1.0);
  assert_true(omega[1] > 0);
  /* symmetric about the wheel plane: nothing sideways (ODE's rounding only) */
  assert_near(v[1], 0, 1e-9);
  free_scene(&s);
}

/* Height of a motionless wheel centre at which the tyre alone carries
 * load: bisection, the tyre stepped to rest at every trial height. */
static double static_height(const skog_tyre_params *params, const skog_terrain *ground, double r0,
                            double load, skog_tyre_output *at) {
  skog_error err;
  skog_tyre *tyre = NULL;
  assert_skog_ok(skog_tyre_create(params, &tyre, &err), &err);
  double lo = 0.5 * r0, hi = r0; /* Fz(lo) > load > Fz(hi) = 0 */
  for (int it = 0; it < 60; it++) {
    double h = 0.5 * (lo + hi);
    skog_wheel_state ws = SKOG_WHEEL_STATE_INIT;
    ws.centre[2] = h;
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    skog_tyre_reset(tyre);
    for (int k = 0; k < 10; k++) /* past any start-up of the damping */
      assert_skog_ok(skog_tyre_step(tyre, ground, &ws, 1e-3, &o), &err);
    if (o.fz > load)
      lo = h;
    else
      hi = h;
    *at = o;
  }
  skog_tyre_free(tyre);
  return 0.5 * (lo + hi);
}

/* A 1700 kg wheel on a vertical slider, dropped 2 cm onto flat ground.
 * With the tyre's damping alone (a damping ratio of about 0.05) the drop
 * rings down and never up; with a rig damper on the slider it settles
 * where the tyre alone carries the weight. */
static void a_dropped_wheel_settles_at_the_static_deflection(void **state) {
  const double mass = 1700, weight = mass * g;
  double settled_z = 0;
  skog_tyre_output settled = SKOG_TYRE_OUTPUT_INIT;
  for (int rig = 0; rig < 2; rig++) {
    scene s = make_scene(state);
    skog_error err;
    int index;
    dBodyID w = make_wheel(s.world, mass, s.r0, 0, s.r0 + 0.02);
    dJointID slider = dJointCreateSlider(s.world, 0);
    dJointAttach(slider, w, 0);
    dJointSetSliderAxis(slider, 0, 0, 1);
    assert_skog_ok(s.api->attach(s.ode, w, axis_y, s.params, &index, &err), &err);
    /* 15 kN s/m: a damping ratio of about 0.2 with the tyre's stiffness
     * at this load; it carries nothing at rest */
    const double c = rig ? 15000 : 0;
    double swing[4] = {0, 0, 0, 0}; /* the largest |Fz - weight| in each second */
    for (int i = 0; i < 4000; i++) { /* 4 s at 1 ms */
      assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
      dBodyAddForce(w, 0, 0, -c * dBodyGetLinearVel(w)[2]);
      dWorldStep(s.world, 1e-3);
      skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
      assert_int_equal(s.api->output(s.ode, index, &o), SKOG_OK);
      swing[i / 1000] = fmax(swing[i / 1000], fabs(o.fz - weight));
    }
    print_message("%s: largest |Fz - weight| in seconds 1-4: %.1f %.1f %.1f %.1f N\n",
                  rig ? "with the rig damper" : "tyre damping alone", swing[0], swing[1],
                  swing[2], swing[3]);
    /* every second rings less than the one before: the loop loses energy */
    for (int k = 1; k < 4; k++) assert_true(swing[k] < swing[k - 1]);
    if (rig) {
      assert_near(dBodyGetLinearVel(w)[2], 0, 1e-5); /* at rest: the damper carries nothing */
      assert_int_equal(s.api->output(s.ode, index, &settled), SKOG_OK);
      settled_z = dBodyGetPosition(w)[2];
    }
    free_scene(&s);
  }

  scene s = make_scene(state);
  skog_tyre_output alone = SKOG_TYRE_OUTPUT_INIT;
  const double h = static_height(s.params, s.ground, s.r0, weight, &alone);
  print_message("settled: z %.6f m, Fz %.2f N (weight %.2f N), deflection %.6f m; "
                "tyre alone at that load: z %.6f m, deflection %.6f m\n",
                settled_z, settled.fz, weight, settled.deflection, h, alone.deflection);
  assert_near(settled.fz, weight, 1e-3 * weight);          /* within 0.1 % of the weight */
  assert_near(settled.force[2], settled.fz, 1e-6 * weight); /* flat, upright: world z is tyre z */
  /* the tyre alone's deflection at that load, within 1 % of it */
  assert_near(s.r0 - settled_z, s.r0 - h, 0.01 * (s.r0 - h));
  assert_near(settled.deflection, alone.deflection, 0.01 * alone.deflection);
  free_scene(&s);
}

static void collide_picks_out_the_wheels(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index;
  dSpaceID space = dSimpleSpaceCreate(0);
  dGeomID plane = dCreatePlane(space, 0, 0, 1, 0);
  dBodyID wheel = make_wheel(s.world, 200, s.r0, 0, s.r0);
  dBodyID chassis = make_wheel(s.world, 500, s.r0, 0, 2);
  dGeomID rim = dCreateSphere(space, s.r0), hull = dCreateBox(space, 1, 1, 1);
  dGeomSetBody(rim, wheel);
  dGeomSetBody(hull, chassis);
  assert_skog_ok(s.api->attach(s.ode, wheel, axis_y, s.params, &index, &err), &err);
  assert_int_equal(s.api->collide(s.ode, rim, plane), 1);
  assert_int_equal(s.api->collide(s.ode, plane, rim), 1);
  assert_int_equal(s.api->collide(s.ode, rim, hull), 1);
  assert_int_equal(s.api->collide(s.ode, hull, plane), 0);
  assert_int_equal(s.api->collide(s.ode, plane, plane), 0);
  assert_int_equal(s.api->collide(s.ode, (dGeomID)space, plane), 0);
  assert_int_equal(s.api->collide(s.ode, NULL, NULL), 0);
  assert_int_equal(s.api->collide(s.ode, NULL, rim), 1);
  assert_int_equal(s.api->collide(NULL, rim, plane), 0);
  dSpaceDestroy(space);
  free_scene(&s);
}

/* A body whose state is not finite: step reports it with the wheel index,
 * adds nothing to that body, zeroes its output, and still serves the
 * healthy wheel. */
static void a_nan_state_gives_an_error_not_a_nan_force(void **state) {
  const char *what[] = {"position", "linear velocity", "angular velocity"};
  for (int c = 0; c < 3; c++) {
    scene s = make_scene(state);
    skog_error err;
    int i0, i1;
    dBodyID good = make_wheel(s.world, 200, s.r0, 0, s.r0 - 0.03);
    dBodyID bad = make_wheel(s.world, 200, s.r0, 5, s.r0 - 0.03);
    assert_skog_ok(s.api->attach(s.ode, good, axis_y, s.params, &i0, &err), &err);
    assert_skog_ok(s.api->attach(s.ode, bad, axis_y, s.params, &i1, &err), &err);
    assert_skog_ok(s.api->step(s.ode, 1e-3), &err); /* a valid output first */
    dWorldStep(s.world, 1e-3);
    if (c == 0) dBodySetPosition(bad, 5, NAN, s.r0);
    if (c == 1) dBodySetLinearVel(bad, NAN, 0, 0);
    if (c == 2) dBodySetAngularVel(bad, 0, INFINITY, 0);
    assert_int_equal(s.api->step(s.ode, 1e-3), SKOG_EINVAL);
    assert_int_equal(s.api->last_error(s.ode, &err), SKOG_EINVAL);
    assert_non_null(strstr(err.message, "wheel 1"));
    assert_non_null(strstr(err.message, what[c]));
    const dReal *f = dBodyGetForce(bad), *t = dBodyGetTorque(bad);
    for (int k = 0; k < 3; k++) assert_true(f[k] == 0 && t[k] == 0);
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    assert_int_equal(s.api->output(s.ode, i1, &o), SKOG_OK);
    for (int k = 0; k < 3; k++) assert_true(o.force[k] == 0 && o.moment[k] == 0);
    assert_true(o.fz == 0 && isfinite(o.deflection));
    assert_true(dBodyGetForce(good)[2] > 0);
    /* the next good step clears the report */
    dBodySetPosition(bad, 5, 0, s.r0 + 0.1);
    dBodySetLinearVel(bad, 0, 0, 0);
    dBodySetAngularVel(bad, 0, 0, 0);
    assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
    assert_int_equal(s.api->last_error(s.ode, &err), SKOG_OK);
    free_scene(&s);
  }
}

static void step_checks_dt(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index;
  dBodyID w = make_wheel(s.world, 200, s.r0, 0, s.r0 - 0.03);
  assert_skog_ok(s.api->attach(s.ode, w, axis_y, s.params, &index, &err), &err);
  const double bad[] = {0, -1e-3, NAN, INFINITY};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    assert_int_equal(s.api->step(s.ode, bad[i]), SKOG_EINVAL);
    assert_int_equal(s.api->last_error(s.ode, &err), SKOG_EINVAL);
    assert_non_null(strstr(err.message, "dt"));
    assert_true(dBodyGetForce(w)[2] == 0);
  }
  assert_int_equal(s.api->step(NULL, 1e-3), SKOG_EINVAL);
  free_scene(&s);
}

/* output writes no more than the caller's struct_size, and keeps it. */
static void output_respects_the_callers_size(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index;
  dBodyID w = make_wheel(s.world, 200, s.r0, 0, s.r0 - 0.03);
  assert_skog_ok(s.api->attach(s.ode, w, axis_y, s.params, &index, &err), &err);
  assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
  skog_tyre_output full = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(s.api->output(s.ode, index, &full), SKOG_OK);

  /* an old caller whose struct ended after force[3] */
  union {
    skog_tyre_output o;
    unsigned char bytes[sizeof(skog_tyre_output) + 64];
  } buf;
  const size_t small = offsetof(skog_tyre_output, moment);
  memset(&buf, 0xAB, sizeof buf);
  buf.o.struct_size = small;
  assert_int_equal(s.api->output(s.ode, index, &buf.o), SKOG_OK);
  assert_int_equal(buf.o.struct_size, small);
  for (int k = 0; k < 3; k++) assert_true(buf.o.force[k] == full.force[k]);
  for (size_t b = small; b < sizeof buf; b++) assert_int_equal(buf.bytes[b], 0xAB);

  /* a newer caller with a longer struct: ours is copied, the rest untouched */
  memset(&buf, 0xAB, sizeof buf);
  buf.o.struct_size = sizeof buf;
  assert_int_equal(s.api->output(s.ode, index, &buf.o), SKOG_OK);
  assert_int_equal(buf.o.struct_size, sizeof buf);
  assert_true(buf.o.fz == full.fz && buf.o.elements_in_contact == full.elements_in_contact);
  for (size_t b = sizeof(skog_tyre_output); b < sizeof buf; b++) assert_int_equal(buf.bytes[b], 0xAB);

  buf.o.struct_size = 0;
  assert_int_equal(s.api->output(s.ode, index, &buf.o), SKOG_EINVAL);
  assert_int_equal(s.api->output(s.ode, -1, &full), SKOG_EINVAL);
  assert_int_equal(s.api->output(s.ode, 1, &full), SKOG_EINVAL);
  assert_int_equal(s.api->output(s.ode, index, NULL), SKOG_EINVAL);
  assert_int_equal(s.api->output(NULL, index, &full), SKOG_EINVAL);
  free_scene(&s);
}

/* ODE keeps a disabled body's accumulators to the step it wakes in, so
 * the plug-in adds nothing to it (the output stays current). */
static void a_disabled_body_gets_no_force(void **state) {
  scene s = make_scene(state);
  skog_error err;
  int index;
  dBodyID w = make_wheel(s.world, 200, s.r0, 0, s.r0 - 0.03);
  assert_skog_ok(s.api->attach(s.ode, w, axis_y, s.params, &index, &err), &err);
  dBodyDisable(w);
  for (int i = 0; i < 5; i++) {
    assert_skog_ok(s.api->step(s.ode, 1e-3), &err);
    dWorldStep(s.world, 1e-3);
  }
  assert_true(dBodyGetForce(w)[2] == 0);
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  assert_int_equal(s.api->output(s.ode, index, &o), SKOG_OK);
  assert_true(o.fz > 0);
  free_scene(&s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(entry_serves_only_known_abis),
      cmocka_unit_test(create_checks_its_arguments),
      cmocka_unit_test(attach_checks_body_and_axis),
      cmocka_unit_test(attach_normalises_the_axis_and_copies_params),
      cmocka_unit_test(step_adds_the_output_to_the_body),
      cmocka_unit_test(a_skidding_wheel_spins_up),
      cmocka_unit_test(a_dropped_wheel_settles_at_the_static_deflection),
      cmocka_unit_test(collide_picks_out_the_wheels),
      cmocka_unit_test(a_nan_state_gives_an_error_not_a_nan_force),
      cmocka_unit_test(step_checks_dt),
      cmocka_unit_test(output_respects_the_callers_size),
      cmocka_unit_test(a_disabled_body_gets_no_force),
  };
  return cmocka_run_group_tests(tests, load_plugin, unload_plugin);
}
