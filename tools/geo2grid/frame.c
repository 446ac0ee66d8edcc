/* The grid's frame: the survey's own (x = easting, y = northing), or a
 * track frame turned and moved so that x runs along the track. */
#include <math.h>
#include <stdio.h>

#include "g2g_pipeline.h"

static const double FRAME_PI = 3.14159265358979323846;

void g2g_frame_apply(const g2g_frame *f, double e, double n, double *x, double *y) {
  if (!f->track) {
    *x = e;
    *y = n;
    return;
  }
  double c = cos(f->angle), s = sin(f->angle), de = e - f->oe, dn = n - f->on;
  *x = c * de + s * dn;
  *y = -s * de + c * dn;
}

void g2g_frame_describe(const g2g_frame *f, char *buf, size_t size) {
  int n;
  if (!f->track)
    n = snprintf(buf, size,
                 "survey: x = easting (Geodimeter 38), y = northing (37), z = elevation (39), metres");
  else
    n = snprintf(buf, size,
                 "track: origin at easting %.4f, northing %.4f; x axis %.6f deg counter-clockwise "
                 "from easting (bearing %.6f gon), y to its left, z = elevation (39), metres",
                 f->oe, f->on, f->angle * 180 / FRAME_PI,
                 fmod(fmod(100 - f->angle * 200 / FRAME_PI, 400) + 400, 400));
  if (f->crop && n >= 0 && (size_t)n < size)
    snprintf(buf + n, size - (size_t)n, "; cropped to x %.4f..%.4f, y %.4f..%.4f", f->cx0, f->cx1,
             f->cy0, f->cy1);
}
