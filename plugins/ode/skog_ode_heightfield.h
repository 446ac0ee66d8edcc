/* A Skog grid as an ODE heightfield, for the host's bodies that are not
 * wheels (chassis, load, crane): they then meet the same ground the tyres
 * do, through ODE's own contact. Header-only, so that it needs nothing of
 * the plug-in but this file: include it in one source file of the host.
 *
 *     skog_ode_heightfield hf;
 *     if (skog_ode_heightfield_create(space, terrain, &hf, &err) != SKOG_OK) ...
 *     ... hf.geom collides like any ODE geom; skog_ode_plugin's collide()
 *     ... still keeps it away from the wheels ...
 *     skog_ode_heightfield_destroy(&hf);   (after the space's last collide)
 *
 * ODE's heightfield is Y-up: heights along its local y, its samples on the
 * local x-z plane, centred on the geom. Skog's world is z up. The helper
 * rotates the geom +90 deg about x, so that local y is world z and local z
 * is world -y, and so lays out ODE's row j as the grid's row ny-1-j; the
 * geom's centre is the grid's. Heights are copied (doubles: Debian's ODE
 * is double precision); ODE interpolates them linearly between nodes,
 * where Skog's default is bicubic, so the two surfaces differ by the
 * curvature within a cell (docs/examples/ode_heightfield.c measures it).
 * Obstacles added to the terrain and callback terrains are not in it. */
#ifndef SKOG_ODE_HEIGHTFIELD_H
#define SKOG_ODE_HEIGHTFIELD_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <ode/ode.h>
#include <skog/skog.h>

typedef struct {
  dGeomID geom;            /* the heightfield, in the space given */
  dHeightfieldDataID data; /* ODE's description of it */
  double *heights;         /* ODE's rows, which it reads, not copies */
} skog_ode_heightfield;

static inline int skog_ode_heightfield_fail_(skog_error *err, int code, const char *why) {
  if (err) {
    err->code = code;
    snprintf(err->message, sizeof err->message, "skog_ode_heightfield: %s", why);
  }
  return code;
}

static inline int skog_ode_heightfield_create(dSpaceID space, const skog_terrain *terrain,
                                              skog_ode_heightfield *hf, skog_error *err) {
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  hf->geom = NULL, hf->data = NULL, hf->heights = NULL;
  if (!terrain || skog_terrain_get_grid(terrain, &g) != SKOG_OK)
    return skog_ode_heightfield_fail_(err, SKOG_EINVAL, "the terrain is not a grid");
  if (g.nx > (size_t)INT32_MAX / g.ny)
    return skog_ode_heightfield_fail_(err, SKOG_ERANGE, "the grid has too many nodes for ODE");
  hf->heights = (double *)malloc(g.nx * g.ny * sizeof *hf->heights);
  if (!hf->heights) return skog_ode_heightfield_fail_(err, SKOG_ENOMEM, "out of memory");
  double zmin = g.z[0], zmax = g.z[0];
  for (size_t j = 0; j < g.ny; j++)
    for (size_t i = 0; i < g.nx; i++) {
      double z = g.z[(g.ny - 1 - j) * g.nx + i]; /* ODE's row j is the grid's row ny-1-j */
      hf->heights[j * g.nx + i] = z;
      zmin = z < zmin ? z : zmin;
      zmax = z > zmax ? z : zmax;
    }
  double width = (double)(g.nx - 1) * g.dx, depth = (double)(g.ny - 1) * g.dy;
  hf->data = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(hf->data, hf->heights, 0, width, depth, (int)g.nx, (int)g.ny,
                                  1.0, 0.0, 1.0, 0);
  dGeomHeightfieldDataSetBounds(hf->data, zmin, zmax);
  hf->geom = dCreateHeightfield(space, hf->data, 1);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, 0.5 * 3.14159265358979323846); /* local y up -> world z up */
  dGeomSetRotation(hf->geom, R);
  dGeomSetPosition(hf->geom, g.x0 + width / 2, g.y0 + depth / 2, 0);
  return SKOG_OK;
}

static inline void skog_ode_heightfield_destroy(skog_ode_heightfield *hf) {
  if (hf->geom) dGeomDestroy(hf->geom);
  if (hf->data) dGeomHeightfieldDataDestroy(hf->data);
  free(hf->heights);
  hf->geom = NULL, hf->data = NULL, hf->heights = NULL;
}

#endif /* SKOG_ODE_HEIGHTFIELD_H */
