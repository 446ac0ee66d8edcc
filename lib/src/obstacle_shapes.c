/* The five convex primitives in their body frame: where a line crosses
 * them (closed forms), the nearest boundary piece of an inside point, and
 * the support mapping that libccd needs.
 *
 * Each solid is an intersection of simple constraints (slabs, half-spaces,
 * quadric regions A t^2 + B t + C <= 0 along the line) or, for the capsule,
 * a union of three such solids; its span along a line is the intersection
 * (or union) of the constraints' intervals. Which constraint bounds the
 * span at each end names the face whose normal is reported. */
#include <math.h>

#include "obstacle_shapes.h"
#include "skog/terrain.h"

/* The faces a span end can lie on. */
enum {
  FACE_NONE = 0,
  FACE_XLO, FACE_XHI, FACE_YLO, FACE_YHI, FACE_ZLO, FACE_ZHI, /* planes, normal -+ axis */
  FACE_CURVED,       /* the shape's own quadric: ellipsoid, side, cap */
  FACE_SPHERE_HI,    /* capsule: the end sphere at z = +h */
  FACE_SPHERE_LO     /* capsule: the end sphere at z = -h */
};

typedef struct {
  double t0, t1;
  int face0, face1;
} span_faces;

static void span_all(span_faces *s) {
  s->t0 = -INFINITY;
  s->t1 = INFINITY;
  s->face0 = s->face1 = FACE_NONE;
}

/* Intersects the span with [te, tx]. Ties keep the earlier constraint, so
 * that on an edge the face named first in each shape's list wins. */
static void narrow(span_faces *s, double te, int face_e, double tx, int face_x) {
  if (te > s->t0) {
    s->t0 = te;
    s->face0 = face_e;
  }
  if (tx < s->t1) {
    s->t1 = tx;
    s->face1 = face_x;
  }
}

/* lo <= o + t d <= hi along one axis (hi may be +inf). Returns 0 when the
 * line runs parallel to the slab outside it. */
static int slab(span_faces *s, double o, double d, double lo, double hi, int face_lo, int face_hi) {
  if (d == 0) return o >= lo && o <= hi;
  double t_lo = (lo - o) / d, t_hi = (hi - o) / d;
  if (d > 0)
    narrow(s, t_lo, face_lo, t_hi, face_hi);
  else
    narrow(s, t_hi, face_hi, t_lo, face_lo);
  return 1;
}

/* A t^2 + B t + C <= 0 with A >= 0 (a convex region, so an interval). The
 * roots by the cancellation-free form q = -(B + sign(B) sqrt(disc)) / 2. */
static int quadric(span_faces *s, double A, double B, double C, int face) {
  if (A == 0) {
    if (B == 0) return C <= 0;
    double t = -C / B;
    if (B > 0)
      narrow(s, -INFINITY, FACE_NONE, t, face);
    else
      narrow(s, t, face, INFINITY, FACE_NONE);
    return 1;
  }
  double disc = B * B - 4.0 * A * C;
  if (!(disc >= 0)) return 0;
  double q = -0.5 * (B + copysign(sqrt(disc), B));
  double r1 = q / A, r2 = q != 0 ? C / q : r1;
  if (r1 > r2) {
    double tmp = r1;
    r1 = r2;
    r2 = tmp;
  }
  narrow(s, r1, face, r2, face);
  return 1;
}

static int nonempty(const span_faces *s) { return s->t0 <= s->t1; }

static int span_ellipsoid(const double a[3], const double o[3], const double d[3],
                          span_faces *s) {
  /* Scaled to the unit sphere: |o' + t d'|^2 <= 1. */
  double A = 0, B = 0, C = -1.0;
  for (int i = 0; i < 3; i++) {
    double oi = o[i] / a[i], di = d[i] / a[i];
    A += di * di;
    B += 2.0 * oi * di;
    C += oi * oi;
  }
  return quadric(s, A, B, C, FACE_CURVED) && nonempty(s);
}

static int span_box(const double a[3], const double o[3], const double d[3], span_faces *s) {
  return slab(s, o[0], d[0], -a[0], a[0], FACE_XLO, FACE_XHI) &&
         slab(s, o[1], d[1], -a[1], a[1], FACE_YLO, FACE_YHI) &&
         slab(s, o[2], d[2], -a[2], a[2], FACE_ZLO, FACE_ZHI) && nonempty(s);
}

/* Cylinder of radius r about z, |z| <= h. The caps come first, so that on
 * the rim the cap is the face (the top of a stump is flat to its edge). */
static int span_cylinder(double r, double h, const double o[3], const double d[3],
                         span_faces *s) {
  if (!slab(s, o[2], d[2], -h, h, FACE_ZLO, FACE_ZHI)) return 0;
  double A = d[0] * d[0] + d[1] * d[1];
  double B = 2.0 * (o[0] * d[0] + o[1] * d[1]);
  double C = o[0] * o[0] + o[1] * o[1] - r * r;
  return quadric(s, A, B, C, FACE_CURVED) && nonempty(s);
}

static int span_sphere(double r, double zc, const double o[3], const double d[3], int face,
                       span_faces *s) {
  double oz = o[2] - zc;
  double A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double B = 2.0 * (o[0] * d[0] + o[1] * d[1] + oz * d[2]);
  double C = o[0] * o[0] + o[1] * o[1] + oz * oz - r * r;
  return quadric(s, A, B, C, face) && nonempty(s);
}

/* The capsule is the union of its two end spheres and the cylinder between
 * them; the line meets a convex union in one interval, the union of the
 * pieces' intervals. A cylinder end on a cap is never kept: the cap disc
 * lies inside an end sphere, which the line crosses no later, and keeping
 * it would report the cap's axial normal where rounding favours it. */
static int span_capsule(double r, double h, const double o[3], const double d[3],
                        span_faces *s) {
  span_faces piece[3];
  int hit[3];
  span_all(&piece[0]);
  span_all(&piece[1]);
  span_all(&piece[2]);
  hit[0] = span_sphere(r, h, o, d, FACE_SPHERE_HI, &piece[0]);
  hit[1] = span_sphere(r, -h, o, d, FACE_SPHERE_LO, &piece[1]);
  hit[2] = span_cylinder(r, h, o, d, &piece[2]);
  s->t0 = INFINITY;
  s->t1 = -INFINITY;
  s->face0 = s->face1 = FACE_NONE;
  for (int k = 0; k < 3; k++) {
    if (!hit[k]) continue;
    if (piece[k].t0 < s->t0 && piece[k].face0 != FACE_ZLO && piece[k].face0 != FACE_ZHI) {
      s->t0 = piece[k].t0;
      s->face0 = piece[k].face0;
    }
    if (piece[k].t1 > s->t1 && piece[k].face1 != FACE_ZLO && piece[k].face1 != FACE_ZHI) {
      s->t1 = piece[k].t1;
      s->face1 = piece[k].face1;
    }
  }
  return nonempty(s);
}

/* The solid between the base disc z = 0 and the cap z = h (1 - r^2/R^2):
 * z >= 0 and k (x^2 + y^2) + z - h <= 0 with k = h / R^2. */
static int span_paraboloid(double R, double h, const double o[3], const double d[3],
                           span_faces *s) {
  if (!slab(s, o[2], d[2], 0.0, INFINITY, FACE_ZLO, FACE_NONE)) return 0;
  double k = h / (R * R);
  double A = k * (d[0] * d[0] + d[1] * d[1]);
  double B = 2.0 * k * (o[0] * d[0] + o[1] * d[1]) + d[2];
  double C = k * (o[0] * o[0] + o[1] * o[1]) + o[2] - h;
  return quadric(s, A, B, C, FACE_CURVED) && nonempty(s);
}

/* Outward normal (not unit) of a face at body point p. */
static void face_normal(int kind, const double size[3], int face, const double p[3],
                        double n[3]) {
  n[0] = n[1] = n[2] = 0;
  switch (face) {
    case FACE_XLO: n[0] = -1; return;
    case FACE_XHI: n[0] = 1; return;
    case FACE_YLO: n[1] = -1; return;
    case FACE_YHI: n[1] = 1; return;
    case FACE_ZLO: n[2] = -1; return;
    case FACE_ZHI: n[2] = 1; return;
    case FACE_SPHERE_HI:
    case FACE_SPHERE_LO: {
      double zc = face == FACE_SPHERE_HI ? size[2] : -size[2];
      n[0] = p[0];
      n[1] = p[1];
      n[2] = p[2] - zc;
      return;
    }
    case FACE_CURVED:
      switch (kind) {
        case SKOG_OBSTACLE_ELLIPSOID:
          for (int i = 0; i < 3; i++) n[i] = p[i] / (size[i] * size[i]);
          return;
        case SKOG_OBSTACLE_PARABOLOID: {
          double k = size[2] / (size[0] * size[0]);
          n[0] = 2.0 * k * p[0];
          n[1] = 2.0 * k * p[1];
          n[2] = 1.0;
          return;
        }
        default: /* the side of a cylinder or capsule */
          n[0] = p[0];
          n[1] = p[1];
          return;
      }
  }
}

/* The sizes a kind uses: the round kinds read size[0] for both radii. */
static void effective_size(int kind, const double size[3], double a[3]) {
  a[0] = size[0];
  a[1] = kind == SKOG_OBSTACLE_ELLIPSOID || kind == SKOG_OBSTACLE_BOX ? size[1] : size[0];
  a[2] = size[2];
}

int sk_shape_span(int kind, const double size[3], const double o[3], const double d[3],
                  sk_span *out) {
  double a[3];
  effective_size(kind, size, a);
  span_faces s;
  span_all(&s);
  int hit = 0;
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID: hit = span_ellipsoid(a, o, d, &s); break;
    case SKOG_OBSTACLE_PARABOLOID: hit = span_paraboloid(a[0], a[2], o, d, &s); break;
    case SKOG_OBSTACLE_CYLINDER: hit = span_cylinder(a[0], a[2], o, d, &s); break;
    case SKOG_OBSTACLE_CAPSULE: hit = span_capsule(a[0], a[2], o, d, &s); break;
    case SKOG_OBSTACLE_BOX: hit = span_box(a, o, d, &s); break;
    default: return 0;
  }
  if (!hit) return 0;
  out->t0 = s.t0;
  out->t1 = s.t1;
  double p0[3], p1[3];
  for (int i = 0; i < 3; i++) {
    p0[i] = o[i] + s.t0 * d[i];
    p1[i] = o[i] + s.t1 * d[i];
  }
  face_normal(kind, a, s.face0, p0, out->n0);
  face_normal(kind, a, s.face1, p1, out->n1);
  return 1;
}

int sk_shape_inside_normal(int kind, const double size[3], const double p[3], double n[3]) {
  double a[3];
  effective_size(kind, size, a);
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID: {
      /* The normal of the level surface through p (exact on the surface). */
      double g[3];
      for (int i = 0; i < 3; i++) g[i] = p[i] / (a[i] * a[i]);
      if (g[0] == 0 && g[1] == 0 && g[2] == 0) return 0;
      n[0] = g[0], n[1] = g[1], n[2] = g[2];
      return 1;
    }
    case SKOG_OBSTACLE_BOX: {
      int best = 0;
      for (int i = 1; i < 3; i++)
        if (a[i] - fabs(p[i]) < a[best] - fabs(p[best])) best = i;
      n[0] = n[1] = n[2] = 0;
      n[best] = p[best] < 0 ? -1.0 : 1.0;
      return 1;
    }
    case SKOG_OBSTACLE_CYLINDER: {
      double rho = hypot(p[0], p[1]);
      n[0] = n[1] = n[2] = 0;
      if (rho > 0 && a[0] - rho < a[2] - fabs(p[2])) {
        n[0] = p[0];
        n[1] = p[1];
      } else {
        n[2] = p[2] < 0 ? -1.0 : 1.0;
      }
      return 1;
    }
    case SKOG_OBSTACLE_CAPSULE: {
      /* Radial from the nearest point of the core segment. */
      double zc = fmax(-a[2], fmin(a[2], p[2]));
      double q[3] = {p[0], p[1], p[2] - zc};
      if (q[0] == 0 && q[1] == 0 && q[2] == 0) return 0;
      n[0] = q[0], n[1] = q[1], n[2] = q[2];
      return 1;
    }
    case SKOG_OBSTACLE_PARABOLOID: {
      /* Base at distance z; the cap at about its first-order distance
       * f / |grad f| (exact on the cap). */
      double k = a[2] / (a[0] * a[0]);
      double g[3] = {2.0 * k * p[0], 2.0 * k * p[1], 1.0};
      double f = a[2] - k * (p[0] * p[0] + p[1] * p[1]) - p[2];
      double cap_dist = f / sqrt(g[0] * g[0] + g[1] * g[1] + 1.0);
      if (p[2] < cap_dist) {
        n[0] = n[1] = 0;
        n[2] = -1.0;
      } else {
        n[0] = g[0], n[1] = g[1], n[2] = g[2];
      }
      return 1;
    }
  }
  return 0;
}

static double sign_or_plus(double v) { return v < 0 ? -1.0 : 1.0; }

void sk_shape_support(int kind, const double size[3], const double d[3], double p[3]) {
  double a[3];
  effective_size(kind, size, a);
  double rho = hypot(d[0], d[1]);
  switch (kind) {
    case SKOG_OBSTACLE_ELLIPSOID: {
      /* Maximises d.p over (p/a)^2 <= 1: p_i = a_i^2 d_i / |a d|. */
      double s[3] = {a[0] * d[0], a[1] * d[1], a[2] * d[2]};
      double len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      if (!(len > 0)) {
        p[0] = a[0], p[1] = 0, p[2] = 0;
        return;
      }
      for (int i = 0; i < 3; i++) p[i] = a[i] * s[i] / len;
      return;
    }
    case SKOG_OBSTACLE_BOX:
      for (int i = 0; i < 3; i++) p[i] = sign_or_plus(d[i]) * a[i];
      return;
    case SKOG_OBSTACLE_CYLINDER:
    case SKOG_OBSTACLE_CAPSULE: {
      double r = a[0], h = a[2];
      if (kind == SKOG_OBSTACLE_CAPSULE) {
        double len = sqrt(rho * rho + d[2] * d[2]);
        double u = len > 0 ? r / len : 0;
        p[0] = u * d[0];
        p[1] = u * d[1];
        p[2] = u * d[2] + sign_or_plus(d[2]) * h;
        return;
      }
      /* A cylinder: the rim point towards d, on the cap d faces (the cap
       * centre when d is axial: any point of the cap supports). */
      double u = rho > 0 ? r / rho : 0;
      p[0] = u * d[0];
      p[1] = u * d[1];
      p[2] = sign_or_plus(d[2]) * h;
      return;
    }
    case SKOG_OBSTACLE_PARABOLOID: {
      /* On the cap, d.p = rho r + dz h (1 - r^2/R^2) is greatest at
       * r* = rho R^2 / (2 dz h); beyond the rim (or for dz <= 0) the rim. */
      double R = a[0], h = a[2];
      double r = R;
      if (d[2] > 0) {
        double rs = rho * R * R / (2.0 * d[2] * h);
        if (rs < R) r = rs;
      }
      double u = rho > 0 ? r / rho : 0;
      p[0] = u * d[0];
      p[1] = u * d[1];
      p[2] = d[2] > 0 ? h * (1.0 - (r / R) * (r / R)) : 0.0;
      return;
    }
  }
  p[0] = p[1] = p[2] = 0;
}

void sk_shape_interior(int kind, const double size[3], double p[3]) {
  p[0] = p[1] = 0;
  /* The centroid of a paraboloid of revolution lies h/3 above its base. */
  p[2] = kind == SKOG_OBSTACLE_PARABOLOID ? size[2] / 3.0 : 0.0;
}
