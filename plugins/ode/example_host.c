/* The smallest ODE program with a Skog tyre: a wheel carrying 1500 kg on a
 * vertical slider (a test rig with a damper) is dropped onto flat ground
 * and left to settle for 2 s.
 *   example_host PLUGIN.so [HOST_ABI]      (HOST_ABI: to try a wrong one) */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#include "skog_ode.h"

typedef struct { const skog_ode_plugin *api; skog_ode *ode; dWorldID world; dJointGroupID contacts; } host;

/* ODE's rigid contact for every pair but those with a tyre in them. */
static void near_callback(void *data, dGeomID a, dGeomID b) {
  host *h = data;
  if (h->api->collide(h->ode, a, b)) return; /* the tyre is this pair's contact */
  dContact c = {.surface = {.mode = 0, .mu = 0.8}};
  if (dCollide(a, b, 1, &c.geom, sizeof c) > 0)
    dJointAttach(dJointCreateContact(h->world, h->contacts, &c), dGeomGetBody(a), dGeomGetBody(b));
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "libskog_ode.so";
  unsigned abi = argc > 2 ? (unsigned)strtoul(argv[2], NULL, 10) : SKOG_ODE_ABI_VERSION;
  void *so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!so) return fprintf(stderr, "example_host: %s\n", dlerror()), 1;
  skog_ode_plugin_entry_fn entry;
  *(void **)&entry = dlsym(so, SKOG_ODE_ENTRY_SYMBOL); /* POSIX's way to a function pointer */
  host h = {entry ? entry(abi) : NULL, NULL, NULL, NULL};
  if (!h.api || h.api->struct_size < sizeof *h.api)
    return fprintf(stderr, "example_host: %s does not serve plug-in ABI %u (this host was built "
                   "for ABI %d)\n", path, abi, SKOG_ODE_ABI_VERSION), 1;

  dInitODE2(0);
  h.world = dWorldCreate();
  dWorldSetGravity(h.world, 0, 0, -9.81);
  dSpaceID space = dHashSpaceCreate(0);
  h.contacts = dJointGroupCreate(0);
  dCreatePlane(space, 0, 0, 1, 0); /* ODE's own ground, for everything but the tyre */

  skog_error err;
  skog_terrain *ground = NULL;
  skog_tyre_params *tyre = NULL;
  double r0 = 0, width = 0;
  if (skog_terrain_create_plane(0, 0, 0, 0.8, &ground, &err) || skog_tyre_params_default(&tyre, &err))
    return fprintf(stderr, "example_host: %s\n", err.message), 1;
  skog_tyre_params_get(tyre, "UNLOADED_RADIUS", &r0);
  skog_tyre_params_get(tyre, "WIDTH", &width);

  /* The wheel: 200 kg of cylinder about its y axis plus a 1500 kg load at
   * its centre, kept upright by a vertical slider as an axle would. */
  dBodyID wheel = dBodyCreate(h.world);
  dMass m, load;
  dMassSetCylinderTotal(&m, 200, 2, r0, width);
  dMassSetSphereTotal(&load, 1500, 0.2);
  dMassAdd(&m, &load);
  dBodySetMass(wheel, &m);
  dBodySetPosition(wheel, 0, 0, r0 + 0.01);
  dJointID slider = dJointCreateSlider(h.world, 0);
  dJointAttach(slider, wheel, 0);
  dJointSetSliderAxis(slider, 0, 0, 1);
  dGeomID rim = dCreateCylinder(space, r0, width); /* a geom for ODE's other pairs */
  dGeomSetBody(rim, wheel);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, M_PI / 2); /* ODE cylinders lie along z; ours along y */
  dGeomSetOffsetRotation(rim, R);

  const double axis[3] = {0, 1, 0}; /* spin axis, body frame, to the wheel's left */
  int index = -1;
  if (h.api->create(h.world, ground, &h.ode, &err) ||
      h.api->attach(h.ode, wheel, axis, tyre, &index, &err))
    return fprintf(stderr, "example_host: %s\n", err.message), 1;

  const double dt = 0.001, rig_damper = 15000; /* N s/m: with the tyre's own, the drop rings out */
  for (int i = 0; i < 2000; i++) {
    dSpaceCollide(space, &h, near_callback);
    if (h.api->step(h.ode, dt) != SKOG_OK) /* before every step: ODE clears forces in it */
      return h.api->last_error(h.ode, &err), fprintf(stderr, "example_host: %s\n", err.message), 1;
    dBodyAddForce(wheel, 0, 0, -rig_damper * dBodyGetLinearVel(wheel)[2]); /* 0 at rest */
    dWorldStep(h.world, dt);
    dJointGroupEmpty(h.contacts);
  }
  skog_tyre_output out = SKOG_TYRE_OUTPUT_INIT;
  h.api->output(h.ode, index, &out);
  printf("Fz %.2f N  weight %.2f N  deflection %.5f m  centre %.5f m\n", out.fz, m.mass * 9.81,
         out.deflection, dBodyGetPosition(wheel)[2]);

  h.api->destroy(h.ode);
  skog_tyre_params_free(tyre);
  skog_terrain_free(ground);
  dJointGroupDestroy(h.contacts);
  dSpaceDestroy(space);
  dWorldDestroy(h.world);
  dCloseODE();
  dlclose(so);
  return 0;
}
