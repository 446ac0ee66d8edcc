/* The grounds of the tyre test rigs: flat, a step and a triangular cleat,
 * built as a plane with a convex box obstacle on it (docs/skog-rig.md). */
#ifndef RIG_GROUND_H
#define RIG_GROUND_H

#include "rig_table.h"
#include "skog/terrain.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  RIG_GROUND_FLAT = 0,
  RIG_GROUND_STEP = 1, /* ground at 0 for x < offset, at height beyond */
  RIG_GROUND_CLEAT = 2 /* a triangular cleat, 90 degree apex, apex at x = offset */
};

typedef struct {
  int kind;      /* RIG_GROUND_* */
  double height; /* m, of the step or cleat */
  double offset; /* m: x of the step's face or the cleat's apex */
  double mu;     /* friction value of the ground and obstacle */
} rig_ground;

#define RIG_GROUND_DEFAULT_HEIGHT 0.05

/* "flat", "step", "cleat" to RIG_GROUND_*: 0, or -1 when unknown. */
int rig_ground_kind(const char *name, int *kind);
const char *rig_ground_name(int kind);

/* The terrain for g; the caller frees it. SKOG_ERANGE for a height outside
 * (0, 1] m for a step or cleat. */
int rig_ground_build(const rig_ground *g, skog_terrain **out, skog_error *err);

/* The highest point of the ground (0 flat, height otherwise). */
double rig_ground_top(const rig_ground *g);

/* The ground a measured table describes: its `test` attribute (flat, step,
 * cleat; area tables are on flat ground), `height` and `offset`. */
int rig_ground_from_table(const rig_table *t, rig_ground *g, skog_error *err);

#ifdef __cplusplus
}
#endif
#endif
