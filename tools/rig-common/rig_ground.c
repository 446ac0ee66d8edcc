/* The test grounds (rig_ground.h). A cleat is a box of side h*sqrt(2)
 * turned 45 degrees about the y axis with its centre on the ground plane:
 * the half above ground is a triangle of height h and base 2h, the usual
 * triangular cleat of quasi-static envelopment tests. A step is a long box
 * whose top is at height h. Both are far wider than any tyre, so that the
 * test is the same for every disc. */
#include "rig_ground.h"

#include <math.h>
#include <string.h>

#include "tool_error.h"
#include "tool_util.h"

#define HALF_WIDTH 5.0   /* m, across the rig: wider than any tyre */
#define STEP_LENGTH 100.0 /* m, how far the step's top runs on */

int rig_ground_kind(const char *name, int *kind) {
  static const char *const names[] = {"flat", "step", "cleat"};
  for (int k = 0; k < 3; k++)
    if (strcmp(name, names[k]) == 0) return *kind = k, 0;
  return -1;
}

const char *rig_ground_name(int kind) {
  return kind == RIG_GROUND_STEP ? "step" : kind == RIG_GROUND_CLEAT ? "cleat" : "flat";
}

double rig_ground_top(const rig_ground *g) { return g->kind == RIG_GROUND_FLAT ? 0 : g->height; }

int rig_ground_build(const rig_ground *g, skog_terrain **out, skog_error *err) {
  *out = NULL;
  if (g->kind != RIG_GROUND_FLAT && !(g->height > 0 && g->height <= 1))
    return tool_fail(err, SKOG_ERANGE, "%s height %g m is out of range: must be in (0, 1] m",
                    rig_ground_name(g->kind), g->height);
  if (!isfinite(g->offset) || fabs(g->offset) > 1000)
    return tool_fail(err, SKOG_ERANGE, "offset %g m is out of range: must be within 1000 m",
                    g->offset);
  skog_terrain *t = NULL;
  int rc = skog_terrain_create_plane(0, 0, 0, g->mu, &t, err);
  if (rc != SKOG_OK) return rc;
  if (g->kind != RIG_GROUND_FLAT) {
    skog_obstacle ob = SKOG_OBSTACLE_INIT;
    ob.kind = SKOG_OBSTACLE_BOX;
    ob.mu = g->mu;
    if (g->kind == RIG_GROUND_CLEAT) {
      double half = 0.5 * g->height * sqrt(2.0);
      ob.centre[0] = g->offset;
      ob.rotation[0] = cos(TOOL_PI / 8), ob.rotation[2] = sin(TOOL_PI / 8); /* 45 deg about y */
      ob.rotation[1] = ob.rotation[3] = 0;
      ob.size[0] = half, ob.size[1] = HALF_WIDTH, ob.size[2] = half;
    } else {
      /* from 1 m below the ground up to h, so that no ray sees its bottom */
      ob.centre[0] = g->offset + 0.5 * STEP_LENGTH;
      ob.centre[2] = 0.5 * (g->height - 1.0);
      ob.size[0] = 0.5 * STEP_LENGTH, ob.size[1] = HALF_WIDTH, ob.size[2] = 0.5 * (g->height + 1.0);
    }
    rc = skog_terrain_add_obstacle(t, &ob, err);
    if (rc != SKOG_OK) {
      skog_terrain_free(t);
      return rc;
    }
  }
  *out = t;
  return SKOG_OK;
}

int rig_ground_from_table(const rig_table *t, rig_ground *g, skog_error *err) {
  const rig_attr *test = rig_table_attr(t, "test");
  g->kind = RIG_GROUND_FLAT;
  g->height = RIG_GROUND_DEFAULT_HEIGHT;
  g->offset = 0;
  g->mu = 0.8;
  if (!test)
    return tool_fail(err, SKOG_EKEY,
                    "%s:%d: no '#: test = ...' attribute (flat, step, cleat or area)", t->name,
                    t->header_line);
  if (strcmp(test->value, "area") != 0 && rig_ground_kind(test->value, &g->kind) != 0)
    return tool_fail(err, SKOG_EFORMAT, "%s:%d: test: '%.40s' is not flat, step, cleat or area",
                    t->name, test->line, test->value);
  int rc = rig_table_attr_quantity(t, "height", RIG_DIM_LENGTH, g->height, &g->height, err);
  if (rc == SKOG_OK) rc = rig_table_attr_quantity(t, "offset", RIG_DIM_LENGTH, 0, &g->offset, err);
  if (rc != SKOG_OK) return rc;
  if (g->kind != RIG_GROUND_FLAT && !(g->height > 0 && g->height <= 1)) {
    const rig_attr *h = rig_table_attr(t, "height");
    return tool_fail(err, SKOG_ERANGE, "%s:%d: height: %g m is out of range: must be in (0, 1] m",
                    t->name, h ? h->line : t->header_line, g->height);
  }
  return SKOG_OK;
}
