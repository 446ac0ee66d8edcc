/* Bottoming: a disc whose centre is at or below the ground. The elements'
 * rays then start inside the ground, where the search finds no crossing,
 * so the force of the model would collapse from meganewtons to nothing as
 * the hub reaches the surface (6.3 MN at 2 cm above, 0 N at 0 m on the
 * default tyre). No force the model gives there is a tyre's: the step
 * refuses it (SKOG_ERANGE) rather than return one. */
#include <math.h>

#include "tyre_internal.h"

int sk_tyre_bottomed(const skog_tyre *t, const skog_terrain *terrain,
                     const sk_disc_footprint fp[]) {
  for (int j = 0; j < t->nd; j++) {
    const double *c = fp[j].c;
    /* above the bound of the ground under the disc: above the ground */
    if (c[2] > fp[j].zb) continue;
    skog_terrain_point p;
    int rc = skog_terrain_sample(terrain, c[0], c[1], &p);
    /* a failed sample (a callback's error) is the search's to report */
    if ((rc == SKOG_OK || rc == SKOG_EOUTSIDE) && isfinite(p.z) && c[2] <= p.z) return 1;
  }
  return 0;
}
