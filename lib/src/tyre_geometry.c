/* The wheel's geometry (model.md §1-2): its frame from the wheel state,
 * the discs' centres and the elements' directions. */
#include <math.h>
#include <string.h>

#include "tyre_internal.h"
#include "vec3.h"

int sk_wheel_frame_init(sk_wheel_frame *f, const skog_wheel_state *w) {
  memset(f, 0, sizeof *f);
  for (int k = 0; k < 3; k++) {
    f->c[k] = w->centre[k];
    f->a[k] = w->axis[k];
    f->v[k] = w->velocity[k];
    f->w[k] = w->angular_velocity[k];
  }
  /* The axis is the caller's: scale by its largest component first, so
   * that any finite, non-zero vector has a direction. */
  double m = fmax(fabs(f->a[0]), fmax(fabs(f->a[1]), fabs(f->a[2])));
  if (!(m > 0)) return 0;
  for (int k = 0; k < 3; k++) f->a[k] /= m;
  if (!normalize3(f->a)) return 0;
  /* x_w = normalize(a x e_z) = (a_y, -a_x, 0). A vertical axis (a wheel
   * lying flat) has no forward direction; take a x e_x then, so that the
   * frame stays defined. */
  double hx = f->a[1], hy = -f->a[0];
  double hl = hypot(hx, hy);
  if (hl > 1e-12) {
    f->x[0] = hx / hl, f->x[1] = hy / hl, f->x[2] = 0;
  } else {
    f->x[0] = 0, f->x[1] = f->a[2], f->x[2] = -f->a[1];
    if (!normalize3(f->x)) return 0;
  }
  cross3(f->x, f->a, f->zp);
  normalize3(f->zp);
  f->spin = dot3(f->w, f->a);
  for (int k = 0; k < 3; k++) f->wc[k] = f->w[k] - f->spin * f->a[k];
  return 1;
}

void sk_element_dir(const skog_tyre *t, const sk_wheel_frame *f, int i, double u[3]) {
  /* theta = 90 deg + phi: cos(theta) = -sin(phi), sin(theta) = cos(phi). */
  double s = t->sphi[i], c = t->cphi[i];
  for (int k = 0; k < 3; k++) u[k] = -s * f->x[k] - c * f->zp[k];
}

void sk_disc_centre(const skog_tyre *t, const sk_wheel_frame *f, int j, double c[3]) {
  double y = t->disc[j].y;
  for (int k = 0; k < 3; k++) c[k] = f->c[k] + y * f->a[k];
}
