/* The analytic stone field of stone_field.h. */
#include "stone_field.h"

#include <math.h>

static const double SF_PI = 3.14159265358979323846;

double sf_rand(unsigned long long *s) {
  *s ^= *s >> 12;
  *s ^= *s << 25;
  *s ^= *s >> 27;
  return (double)((*s * 2685821657736338717ull) >> 11) / 9007199254740992.0;
}

void sf_make(sf_field *f, unsigned seed, double len, double width, size_t nstones) {
  unsigned long long s = 0x9E3779B97F4A7C15ull ^ seed;
  f->len = len;
  f->width = width;
  f->nstones = 0;
  if (nstones > 64) nstones = 64;
  for (int tries = 0; tries < 10000 && f->nstones < nstones; tries++) {
    sf_stone st;
    st.R = 0.25 + 0.25 * sf_rand(&s);
    st.h = 0.1 + 0.3 * sf_rand(&s);
    st.cx = st.R + 0.3 + (len - 2 * st.R - 0.6) * sf_rand(&s);
    st.cy = st.R + 0.3 + (width - 2 * st.R - 0.6) * sf_rand(&s);
    int ok = 1;
    for (size_t k = 0; k < f->nstones && ok; k++) {
      const sf_stone *o = &f->stones[k];
      ok = hypot(st.cx - o->cx, st.cy - o->cy) > st.R + o->R + 0.15;
    }
    if (ok) f->stones[f->nstones++] = st;
  }
}

/* The ground: long, low waves (amplitude 5 cm over 8 m, 2 cm over 3 m). */
static double ground(double x, double y, double *zx, double *zy, double *curv) {
  double kx = 2 * SF_PI / 8, ky = 2 * SF_PI / 3;
  *zx = 0.05 * kx * cos(kx * x);
  *zy = -0.02 * ky * sin(ky * y);
  if (curv) *curv = 0.05 * kx * kx + 0.02 * ky * ky;
  return 0.05 * sin(kx * x) + 0.02 * cos(ky * y);
}

double sf_eval(const sf_field *f, double x, double y, double *zx, double *zy, double *curv) {
  double z = ground(x, y, zx, zy, curv);
  for (size_t k = 0; k < f->nstones; k++) {
    const sf_stone *st = &f->stones[k];
    double dx = x - st->cx, dy = y - st->cy, r = hypot(dx, dy), rho = r / st->R;
    if (rho >= 1) continue;
    double dzdr, d2;
    if (rho <= 0.5) {
      z += st->h * (1 - 2 * rho * rho);
      dzdr = -4 * st->h * rho / st->R;
      d2 = 4 * st->h / (st->R * st->R);
    } else {
      z += 2 * st->h * (1 - rho) * (1 - rho);
      dzdr = -4 * st->h * (1 - rho) / st->R;
      /* radial 4h/R^2, tangential |dz/dr| / r: the larger */
      d2 = fmax(4 * st->h / (st->R * st->R), fabs(dzdr) / r);
    }
    if (r > 0) {
      *zx += dzdr * dx / r;
      *zy += dzdr * dy / r;
    }
    if (curv) *curv += d2;
    break; /* stones do not overlap */
  }
  return z;
}

double sf_max_curvature(const sf_field *f) {
  double c = 0;
  for (size_t k = 0; k < f->nstones; k++) {
    double v = 4 * f->stones[k].h / (f->stones[k].R * f->stones[k].R);
    if (v > c) c = v;
  }
  double zx, zy, cg;
  ground(0, 0, &zx, &zy, &cg);
  return c + cg;
}

static int add(const sf_field *f, double x, double y, g2g_mesh *out) {
  double zx, zy;
  return g2g_mesh_add_point(out, x, y, sf_eval(f, x, y, &zx, &zy, NULL), -1);
}

int sf_survey(const sf_field *f, unsigned seed, double step, int ring_points, g2g_mesh *out) {
  unsigned long long s = 0xD1B54A32D192ED03ull ^ seed;
  /* Ground: the lattice covers the field and its edges exactly, so that
   * the hull is the field's rectangle. */
  size_t nx = (size_t)ceil(f->len / step), ny = (size_t)ceil(f->width / step);
  for (size_t j = 0; j <= ny; j++)
    for (size_t i = 0; i <= nx; i++) {
      double x = f->len * (double)i / (double)nx, y = f->width * (double)j / (double)ny;
      if (i > 0 && i < nx) x += 0.35 * step * (sf_rand(&s) - 0.5);
      if (j > 0 && j < ny) y += 0.35 * step * (sf_rand(&s) - 0.5);
      int on_stone = 0;
      for (size_t k = 0; k < f->nstones; k++)
        on_stone |= hypot(x - f->stones[k].cx, y - f->stones[k].cy) < 1.2 * f->stones[k].R;
      if (!on_stone && add(f, x, y, out)) return -1;
    }
  static const double rings[4] = {0.3, 0.6, 0.85, 1.1};
  for (size_t k = 0; k < f->nstones; k++) {
    const sf_stone *st = &f->stones[k];
    if (add(f, st->cx, st->cy, out)) return -1;
    for (int r = 0; r < 4; r++) {
      int n = r == 0 ? ring_points / 2 : ring_points;
      double phase = 2 * SF_PI * sf_rand(&s);
      for (int q = 0; q < n; q++) {
        double a = phase + 2 * SF_PI * q / n, rr = rings[r] * st->R;
        if (add(f, st->cx + rr * cos(a), st->cy + rr * sin(a), out)) return -1;
      }
    }
  }
  return 0;
}

int sf_random(const sf_field *f, unsigned seed, size_t n, g2g_mesh *out) {
  unsigned long long s = 0xA0761D6478BD642Full ^ seed;
  /* The boundary at the mean spacing of the points, so that the hull is
   * the field's rectangle without 25 m long slivers along its edges. */
  double h = sqrt(f->len * f->width / (double)n);
  size_t ex = (size_t)ceil(f->len / h), ey = (size_t)ceil(f->width / h), k = 0;
  for (size_t i = 0; i < ex && k < n; i++, k += 2)
    if (add(f, f->len * (double)i / (double)ex, 0, out) ||
        add(f, f->len * (double)(i + 1) / (double)ex, f->width, out))
      return -1;
  for (size_t j = 0; j < ey && k < n; j++, k += 2)
    if (add(f, f->len, f->width * (double)j / (double)ey, out) ||
        add(f, 0, f->width * (double)(j + 1) / (double)ey, out))
      return -1;
  for (; k < n; k++)
    if (add(f, f->len * sf_rand(&s), f->width * sf_rand(&s), out)) return -1;
  return 0;
}
