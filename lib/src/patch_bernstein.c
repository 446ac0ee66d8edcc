/* A grid cell's patch in Bernstein form: the control net from the Hermite
 * data (or the bilinear corners), its restriction to a segment, and de
 * Casteljau subdivision. See patch_bernstein.h. */
#include "patch_bernstein.h"

#include <math.h>

/* Cubic Hermite to Bezier on [0, 1]: with end values p0, p1 and end slopes
 * m0, m1 (per unit of the local coordinate), the control points are p0,
 * p0 + m0/3, p1 - m1/3, p1. So control index a takes its value from end
 * corner[a] and a slope share sign[a]/3. */
static const int corner[4] = {0, 0, 1, 1};
static const double sign[4] = {0, 1, -1, 0};

void sk_patch_control_net(const sk_grid *g, size_t i, size_t j, int interpolation,
                          double c[4][4]) {
  const size_t k00 = j * g->nx + i;
  const size_t k[2][2] = {{k00, k00 + g->nx}, {k00 + 1, k00 + g->nx + 1}}; /* [x end][y end] */
  if (interpolation == SKOG_INTERP_BILINEAR) {
    /* Degree elevation of a bilinear patch: the control points are its
     * values at the Greville points (a/3, b/3). */
    for (int a = 0; a < 4; a++)
      for (int b = 0; b < 4; b++) {
        double u = a / 3.0, v = b / 3.0;
        c[a][b] = (1 - u) * (1 - v) * g->z[k[0][0]] + u * (1 - v) * g->z[k[1][0]] +
                  (1 - u) * v * g->z[k[0][1]] + u * v * g->z[k[1][1]];
      }
    return;
  }
  /* Bicubic Hermite: the tensor product of the 1-D rule, with the slopes
   * scaled to local coordinates exactly as interp.c's patch() does. */
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++) {
      size_t n = k[corner[a]][corner[b]];
      double X = g->dx * g->dzdx[n], Y = g->dy * g->dzdy[n];
      double XY = g->dx * g->dy * g->d2zdxdy[n];
      c[a][b] = g->z[n] + sign[a] * X / 3.0 + sign[b] * Y / 3.0 + sign[a] * sign[b] * XY / 9.0;
    }
}

/* Restriction of a cubic Bezier curve p (on [0, 1]) to [a, b]: the control
 * points of the same curve reparametrised over [a, b] are its blossom
 * values P(a,a,a), P(a,a,b), P(a,b,b), P(b,b,b). a > b reverses it. */
static void restrict_cubic(const double p[4], double a, double b, double q[4]) {
  double la[3], lb[3], aa[2], ab[2], bb[2];
  for (int i = 0; i < 3; i++) {
    la[i] = p[i] + a * (p[i + 1] - p[i]);
    lb[i] = p[i] + b * (p[i + 1] - p[i]);
  }
  for (int i = 0; i < 2; i++) {
    aa[i] = la[i] + a * (la[i + 1] - la[i]);
    ab[i] = la[i] + b * (la[i + 1] - la[i]);
    bb[i] = lb[i] + b * (lb[i + 1] - lb[i]);
  }
  q[0] = aa[0] + a * (aa[1] - aa[0]);
  q[1] = aa[0] + b * (aa[1] - aa[0]);
  q[2] = ab[0] + b * (ab[1] - ab[0]);
  q[3] = bb[0] + b * (bb[1] - bb[0]);
}

void sk_patch_along_segment(const double c[4][4], double ua, double va, double ub, double vb,
                            double out[SK_SEG_DEGREE + 1]) {
  /* Restrict the net to the box spanned by the segment (u first, then v);
   * the segment is then the box's diagonal s -> (s, s). */
  double q[4][4], r[4][4];
  for (int b = 0; b < 4; b++) {
    double col[4] = {c[0][b], c[1][b], c[2][b], c[3][b]}, res[4];
    restrict_cubic(col, ua, ub, res);
    for (int a = 0; a < 4; a++) q[a][b] = res[a];
  }
  for (int a = 0; a < 4; a++) restrict_cubic(q[a], va, vb, r[a]);
  /* On the diagonal, B3_a(s) B3_b(s) = C(3,a) C(3,b) / C(6,a+b) B6_(a+b)(s). */
  static const double c3[4] = {1, 3, 3, 1};
  static const double c6[7] = {1, 6, 15, 20, 15, 6, 1};
  for (int k = 0; k <= SK_SEG_DEGREE; k++) out[k] = 0;
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 4; b++) out[a + b] += c3[a] * c3[b] * r[a][b];
  for (int k = 0; k <= SK_SEG_DEGREE; k++) out[k] /= c6[k];
}

void sk_bernstein_split(const double b[SK_SEG_DEGREE + 1], double left[SK_SEG_DEGREE + 1],
                        double right[SK_SEG_DEGREE + 1]) {
  double w[SK_SEG_DEGREE + 1];
  for (int k = 0; k <= SK_SEG_DEGREE; k++) w[k] = b[k];
  left[0] = w[0];
  right[SK_SEG_DEGREE] = w[SK_SEG_DEGREE];
  for (int level = 1; level <= SK_SEG_DEGREE; level++) {
    for (int k = 0; k <= SK_SEG_DEGREE - level; k++) w[k] = 0.5 * (w[k] + w[k + 1]);
    left[level] = w[0];
    right[SK_SEG_DEGREE - level] = w[SK_SEG_DEGREE - level];
  }
}

double sk_bernstein_eval(const double b[SK_SEG_DEGREE + 1], double s, double *deriv) {
  double w[SK_SEG_DEGREE + 1];
  for (int k = 0; k <= SK_SEG_DEGREE; k++) w[k] = b[k];
  for (int level = 1; level < SK_SEG_DEGREE; level++)
    for (int k = 0; k <= SK_SEG_DEGREE - level; k++) w[k] += s * (w[k + 1] - w[k]);
  /* The last level's two points span the tangent. */
  if (deriv) *deriv = SK_SEG_DEGREE * (w[1] - w[0]);
  return w[0] + s * (w[1] - w[0]);
}

double sk_patch_quick_top(const sk_grid *g, size_t i, size_t j, int interpolation) {
  const size_t k00 = j * g->nx + i;
  const size_t k[4] = {k00, k00 + 1, k00 + g->nx, k00 + g->nx + 1};
  double top = -INFINITY;
  for (int c = 0; c < 4; c++) {
    double z = g->z[k[c]];
    /* Each control point is a corner height plus at most these shares. */
    if (interpolation != SKOG_INTERP_BILINEAR)
      z += (fabs(g->dx * g->dzdx[k[c]]) + fabs(g->dy * g->dzdy[k[c]])) / 3.0 +
           fabs(g->dx * g->dy * g->d2zdxdy[k[c]]) / 9.0;
    if (z > top) top = z;
  }
  return top;
}
