/* A Skog track as ODE ground for a chassis: skog_ode_heightfield.h turns the
 * grid into a dHeightfield in the z-up world, and this program checks that
 * it lies where the Skog terrain is. It casts ODE rays straight down at
 * points across the grid and compares each hit with skog_terrain_sample at
 * the same (x, y); then it drops a box (a skid of a chassis) onto the
 * heightfield and reports where it comes to rest.
 *
 *   ode_heightfield TRACK.grid        e.g. share/skog/tracks/track5.grid
 *
 * Prints the largest and the mean height difference of the rays (ODE's
 * surface is linear between nodes, Skog's bicubic) and the box's resting
 * height above the Skog ground under its centre. docs/embedding.md. */
#include <math.h>
#include <stdio.h>

#include "skog_ode_heightfield.h"

/* The first hit of a vertical ray from 1 m above the highest point. */
static int ode_height(dGeomID ground, dGeomID ray, double x, double y, double top, double *z) {
  dGeomRaySet(ray, x, y, top, 0, 0, -1);
  dContactGeom c;
  if (dCollide(ray, ground, 1, &c, sizeof c) < 1) return 0;
  *z = top - c.depth;
  return 1;
}

static void keep_contact(void *data, dGeomID a, dGeomID b) {
  void **ctx = data; /* world, contact group */
  dContact c[4];
  int n = dCollide(a, b, 4, &c[0].geom, sizeof c[0]);
  for (int i = 0; i < n; i++) {
    c[i].surface.mode = dContactSoftERP | dContactSoftCFM;
    c[i].surface.mu = 0.8;
    c[i].surface.soft_erp = 0.2, c[i].surface.soft_cfm = 1e-6;
    dJointAttach(dJointCreateContact(ctx[0], ctx[1], &c[i]), dGeomGetBody(a), dGeomGetBody(b));
  }
}

int main(int argc, char **argv) {
  if (argc != 2) return fprintf(stderr, "usage: ode_heightfield TRACK.grid\n"), 2;
  skog_error err;
  skog_terrain *terrain = NULL;
  if (skog_terrain_load(argv[1], &terrain, &err) != SKOG_OK)
    return fprintf(stderr, "ode_heightfield: %s\n", err.message), 1;
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  skog_terrain_get_grid(terrain, &g);
  double x1 = g.x0 + (double)(g.nx - 1) * g.dx, y1 = g.y0 + (double)(g.ny - 1) * g.dy;

  dInitODE2(0);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -9.81);
  dSpaceID space = dHashSpaceCreate(0);
  skog_ode_heightfield hf;
  if (skog_ode_heightfield_create(space, terrain, &hf, &err) != SKOG_OK)
    return fprintf(stderr, "ode_heightfield: %s\n", err.message), 1;

  /* Rays on a 97 x 23 lattice, off the nodes and 0.1 m inside the edges. */
  double zmax = g.z[0];
  for (size_t k = 0; k < g.nx * g.ny; k++) zmax = g.z[k] > zmax ? g.z[k] : zmax;
  dGeomID ray = dCreateRay(0, zmax - g.z[0] + 100);
  double worst = 0, sum = 0;
  int hits = 0, misses = 0;
  for (int i = 0; i < 97; i++)
    for (int j = 0; j < 23; j++) {
      double x = g.x0 + 0.1 + (x1 - g.x0 - 0.2) * (i + 0.37) / 97;
      double y = g.y0 + 0.1 + (y1 - g.y0 - 0.2) * (j + 0.61) / 23;
      skog_terrain_point p;
      double z;
      if (skog_terrain_sample(terrain, x, y, &p) != SKOG_OK || !ode_height(hf.geom, ray, x, y, zmax + 1, &z)) {
        misses++;
        continue;
      }
      worst = fmax(worst, fabs(z - p.z));
      sum += fabs(z - p.z);
      hits++;
    }
  dGeomDestroy(ray);

  /* A skid of 300 kg, 0.6 x 0.4 x 0.2 m, dropped from 0.1 m above the
   * ground under its centre; 1 s to come to rest. (ODE's box-heightfield
   * test costs about the number of cells under the box: a whole chassis
   * over 2 cm cells is slow; hosts give ODE a coarser copy for it.) */
  double cx = 0.5 * (g.x0 + x1), cy = 0.5 * (g.y0 + y1);
  skog_terrain_point under;
  skog_terrain_sample(terrain, cx, cy, &under);
  dBodyID box = dBodyCreate(world);
  dMass m;
  dMassSetBoxTotal(&m, 300, 0.6, 0.4, 0.2);
  dBodySetMass(box, &m);
  dBodySetPosition(box, cx, cy, under.z + 0.1 + 0.1);
  dGeomSetBody(dCreateBox(space, 0.6, 0.4, 0.2), box);
  dJointGroupID contacts = dJointGroupCreate(0);
  void *ctx[2] = {world, contacts};
  for (int step = 0; step < 1000; step++) {
    dSpaceCollide(space, ctx, keep_contact);
    dWorldStep(world, 0.001);
    dJointGroupEmpty(contacts);
  }
  const dReal *pos = dBodyGetPosition(box), *vel = dBodyGetLinearVel(box);
  printf("rays %d  missed %d  height difference ODE - Skog: largest %.4f m, mean %.5f m\n", hits, misses, worst,
         sum / (hits ? hits : 1));
  printf("chassis bottom %.4f m above the Skog ground under its centre, speed %.4f m/s\n",
         pos[2] - 0.1 - under.z, sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]));

  dJointGroupDestroy(contacts);
  skog_ode_heightfield_destroy(&hf);
  dSpaceDestroy(space);
  dWorldDestroy(world);
  dCloseODE();
  skog_terrain_free(terrain);
  return misses == 0 ? 0 : 1;
}
