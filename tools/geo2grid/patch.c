/* One triangle's interpolant: linear, or the Clough-Tocher split (three
 * cubic Bezier patches about the centroid; Farin, CAGD 3, 1986). Given the
 * height and gradient at the three vertices, the outer edges are cubic
 * Hermite curves, and the ordinate next to each outer edge is chosen so
 * that the derivative across it, along the edge normal, is linear. That
 * derivative then depends only on the edge's two vertices, so neighbouring
 * triangles agree on it and the surface is C1 everywhere; quadratics are
 * reproduced exactly. The gradient returned is the patch's own analytic
 * gradient.
 *
 * Ordinates c_ijkl: i, j, k the powers of the barycentric coordinates of
 * vertices 1, 2, 3 and l that of the centroid 4 (i + j + k + l = 3). */
#include <math.h>
#include <string.h>

#include "g2g_interp.h"

enum {
  C3000, C2100, C2010, C2001, C1200, C1101, C1020, C1011, C1002, C0300,
  C0210, C0201, C0120, C0111, C0102, C0030, C0021, C0012, C0003
};

/* Powers of (b1, b2, b3, b4), the multinomial weight and the ordinate of
 * every term (c1110 is missing: one of b1, b2, b3 is always zero). */
static const unsigned char terms[19][6] = {
    {3, 0, 0, 0, 1, C3000}, {2, 1, 0, 0, 3, C2100}, {2, 0, 1, 0, 3, C2010},
    {2, 0, 0, 1, 3, C2001}, {1, 2, 0, 0, 3, C1200}, {1, 1, 0, 1, 6, C1101},
    {1, 0, 2, 0, 3, C1020}, {1, 0, 1, 1, 6, C1011}, {1, 0, 0, 2, 3, C1002},
    {0, 3, 0, 0, 1, C0300}, {0, 2, 1, 0, 3, C0210}, {0, 2, 0, 1, 3, C0201},
    {0, 1, 2, 0, 3, C0120}, {0, 1, 1, 1, 6, C0111}, {0, 1, 0, 2, 3, C0102},
    {0, 0, 3, 0, 1, C0030}, {0, 0, 2, 1, 3, C0021}, {0, 0, 1, 2, 3, C0012},
    {0, 0, 0, 3, 1, C0003}};

static double cross2(const double a[2], const double b[2]) { return a[0] * b[1] - a[1] * b[0]; }

/* The ordinate in the middle of the sub-triangle (P, Q, centroid) that
 * makes the derivative across edge PQ along its normal linear. e300..e021
 * are the sub-triangle's ordinates in its own numbering (P, Q, centroid). */
static double cross_ordinate(const double P[2], const double Q[2], const double G[2], double e300,
                             double e210, double e120, double e030, double e201, double e021) {
  double e[2] = {Q[0] - P[0], Q[1] - P[1]}, g[2] = {G[0] - P[0], G[1] - P[1]};
  double n[2] = {-e[1], e[0]};
  /* n = a3 e + a4 g in barycentric increments (a2 = -a3 - a4). */
  double a4 = cross2(n, e) / cross2(g, e);
  double a3 = cross2(n, g) / cross2(e, g);
  double a2 = -a3 - a4;
  return 0.5 * (e201 + e021) +
         (a2 * (e300 + e120 - 2 * e210) + a3 * (e210 + e030 - 2 * e120)) / (2 * a4);
}

int g2g_patch_init(g2g_patch *p, const double v[3][2], const double f[3], const double g[3][2],
                   int cubic) {
  memset(p, 0, sizeof *p);
  double e0[2] = {v[0][0] - v[2][0], v[0][1] - v[2][1]};
  double e1[2] = {v[1][0] - v[2][0], v[1][1] - v[2][1]};
  double det = cross2(e0, e1);
  double scale = fabs(e0[0]) + fabs(e0[1]) + fabs(e1[0]) + fabs(e1[1]);
  if (!(fabs(det) > 1e-12 * scale * scale)) return -1;
  p->p2[0] = v[2][0];
  p->p2[1] = v[2][1];
  /* Inverse of [e0 e1]: b0 e0 + b1 e1 = x - p2. */
  p->a[0][0] = e1[1] / det;
  p->a[0][1] = -e1[0] / det;
  p->a[1][0] = -e0[1] / det;
  p->a[1][1] = e0[0] / det;
  p->f[0] = f[0];
  p->f[1] = f[1];
  p->f[2] = f[2];
  p->cubic = cubic;
  if (!cubic) return 0;

  double *c = p->c;
  /* Derivative at vertex a along the edge to vertex b. */
#define DF(a, b) (g[a][0] * (v[b][0] - v[a][0]) + g[a][1] * (v[b][1] - v[a][1]))
  c[C3000] = f[0];
  c[C0300] = f[1];
  c[C0030] = f[2];
  c[C2100] = f[0] + DF(0, 1) / 3;
  c[C2010] = f[0] + DF(0, 2) / 3;
  c[C1200] = f[1] + DF(1, 0) / 3;
  c[C0210] = f[1] + DF(1, 2) / 3;
  c[C1020] = f[2] + DF(2, 0) / 3;
  c[C0120] = f[2] + DF(2, 1) / 3;
#undef DF
  /* Next to each vertex, towards the centroid: in its tangent plane. */
  c[C2001] = (c[C2100] + c[C2010] + c[C3000]) / 3;
  c[C0201] = (c[C1200] + c[C0300] + c[C0210]) / 3;
  c[C0021] = (c[C1020] + c[C0120] + c[C0030]) / 3;
  double G[2] = {(v[0][0] + v[1][0] + v[2][0]) / 3, (v[0][1] + v[1][1] + v[2][1]) / 3};
  /* Across each outer edge: sub-triangles (2,3,G), (3,1,G), (1,2,G). */
  c[C0111] = cross_ordinate(v[1], v[2], G, c[C0300], c[C0210], c[C0120], c[C0030], c[C0201],
                            c[C0021]);
  c[C1011] = cross_ordinate(v[2], v[0], G, c[C0030], c[C1020], c[C2010], c[C3000], c[C0021],
                            c[C2001]);
  c[C1101] = cross_ordinate(v[0], v[1], G, c[C3000], c[C2100], c[C1200], c[C0300], c[C2001],
                            c[C0201]);
  /* C1 across the inner edges (the split point is the centroid). */
  c[C1002] = (c[C1101] + c[C1011] + c[C2001]) / 3;
  c[C0102] = (c[C1101] + c[C0111] + c[C0201]) / 3;
  c[C0012] = (c[C1011] + c[C0111] + c[C0021]) / 3;
  c[C0003] = (c[C1002] + c[C0102] + c[C0012]) / 3;
  return 0;
}

void g2g_patch_bary(const g2g_patch *p, double x, double y, double b[3]) {
  double dx = x - p->p2[0], dy = y - p->p2[1];
  b[0] = p->a[0][0] * dx + p->a[0][1] * dy;
  b[1] = p->a[1][0] * dx + p->a[1][1] * dy;
  b[2] = 1 - b[0] - b[1];
}

void g2g_patch_eval(const g2g_patch *p, const double b[3], double *z, double *zx, double *zy) {
  /* d b_k / d(x, y) */
  double db[3][2] = {{p->a[0][0], p->a[0][1]},
                     {p->a[1][0], p->a[1][1]},
                     {-p->a[0][0] - p->a[1][0], -p->a[0][1] - p->a[1][1]}};
  if (!p->cubic) {
    *z = b[0] * p->f[0] + b[1] * p->f[1] + b[2] * p->f[2];
    *zx = db[0][0] * p->f[0] + db[1][0] * p->f[1] + db[2][0] * p->f[2];
    *zy = db[0][1] * p->f[0] + db[1][1] * p->f[1] + db[2][1] * p->f[2];
    return;
  }
  /* The sub-triangle is the one opposite the vertex of smallest b. */
  int km = 0;
  if (b[1] < b[km]) km = 1;
  if (b[2] < b[km]) km = 2;
  double m = b[km];
  double bb[4] = {b[0] - m, b[1] - m, b[2] - m, 3 * m};
  double dbb[4][2];
  for (int k = 0; k < 3; k++) {
    dbb[k][0] = db[k][0] - db[km][0];
    dbb[k][1] = db[k][1] - db[km][1];
  }
  dbb[3][0] = 3 * db[km][0];
  dbb[3][1] = 3 * db[km][1];
  double pw[4][4];
  for (int k = 0; k < 4; k++) {
    pw[k][0] = 1;
    pw[k][1] = bb[k];
    pw[k][2] = bb[k] * bb[k];
    pw[k][3] = pw[k][2] * bb[k];
  }
  double w = 0, dw[4] = {0, 0, 0, 0};
  for (int t = 0; t < 19; t++) {
    const unsigned char *e = terms[t];
    double coef = e[4] * p->c[e[5]];
    w += coef * pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]] * pw[3][e[3]];
    for (int q = 0; q < 4; q++) {
      if (!e[q]) continue;
      double prod = coef * e[q];
      for (int r = 0; r < 4; r++) prod *= r == q ? pw[r][e[r] - 1] : pw[r][e[r]];
      dw[q] += prod;
    }
  }
  *z = w;
  *zx = dw[0] * dbb[0][0] + dw[1] * dbb[1][0] + dw[2] * dbb[2][0] + dw[3] * dbb[3][0];
  *zy = dw[0] * dbb[0][1] + dw[1] * dbb[1][1] + dw[2] * dbb[2][1] + dw[3] * dbb[3][1];
}
