/* The machine in ODE: one body per group of fixed parts and per wheel, the
 * moving joints (hinges, the universal articulation), the wheels' hinges,
 * and the starting pose on the track: the machine levelled to the plane
 * through the ground under its wheels and lowered until its lowest tyre
 * touches.
 *
 * Joint angles follow docs/formats/machine.md: the rotation of the joint's
 * second part relative to its first, right-hand about the axis. ODE
 * measures body1 relative to body2, so each joint is attached as
 * (second part, first part); a universal joint's axis2 (on the second part)
 * is then ODE's axis1. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim_internal.h"

static void mat_vec(const double R[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

static void mat_mul(const double A[9], const double B[9], double C[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/* Rotation about unit axis u by angle a (Rodrigues). */
static void mat_axis_angle(const double u[3], double a, double R[9]) {
  double c = cos(a), s = sin(a), t = 1 - c;
  R[0] = c + u[0] * u[0] * t, R[1] = u[0] * u[1] * t - u[2] * s, R[2] = u[0] * u[2] * t + u[1] * s;
  R[3] = u[1] * u[0] * t + u[2] * s, R[4] = c + u[1] * u[1] * t, R[5] = u[1] * u[2] * t - u[0] * s;
  R[6] = u[2] * u[0] * t - u[1] * s, R[7] = u[2] * u[1] * t + u[0] * s, R[8] = c + u[2] * u[2] * t;
}

/* The rotation that takes unit a onto unit b by the shortest way. */
static void mat_align(const double a[3], const double b[3], double R[9]) {
  double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  double sn = sqrt(sim_dot(c, c)), cs = sim_dot(a, b);
  if (sn < 1e-12) {
    if (cs > 0) {
      double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      memcpy(R, I, sizeof I);
    } else { /* opposite: half a turn about any axis normal to a */
      double u[3] = {fabs(a[0]) < 0.9 ? 1 : 0, fabs(a[0]) < 0.9 ? 0 : 1, 0};
      double w[3] = {a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2], a[0] * u[1] - a[1] * u[0]};
      double n = sqrt(sim_dot(w, w));
      for (int k = 0; k < 3; k++) w[k] /= n;
      mat_axis_angle(w, TOOL_PI, R);
    }
    return;
  }
  for (int k = 0; k < 3; k++) c[k] /= sn;
  mat_axis_angle(c, atan2(sn, cs), R);
}

static void to_ode(const double R[9], dMatrix3 out) {
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) out[4 * i + j] = R[3 * i + j];
    out[4 * i + 3] = 0;
  }
}

static double ground_z(const sim *s, double x, double y) {
  skog_terrain_point pt;
  skog_terrain_sample(s->terrain, x, y, &pt); /* edge-held outside: good enough for a start */
  return pt.z;
}

int sim_footprint_inside(const sim *s, int i, const double c[3], const double axis[3], double margin) {
  const skog_grid_desc *g = &s->grid;
  double xmax = g->x0 + (double)(g->nx - 1) * g->dx, ymax = g->y0 + (double)(g->ny - 1) * g->dy;
  double ax = axis[0], ay = axis[1], n = hypot(ax, ay);
  if (n < 1e-9) ax = 0, ay = 1, n = 1;
  ax /= n, ay /= n;
  /* forward = axis x z in the ground plane; the footprint's corners */
  double fx = ay, fy = -ax, r = s->tyre_radius[i] + margin, w = 0.5 * s->tyre_width[i] + margin;
  for (int k = 0; k < 4; k++) {
    double u = (k & 1) ? r : -r, v = (k & 2) ? w : -w;
    double x = c[0] + u * fx + v * ax, y = c[1] + u * fy + v * ay;
    if (x < g->x0 || x > xmax || y < g->y0 || y > ymax) return 0;
  }
  return 1;
}

/* Lowest height of wheel i's centre at which no point of its tyre is below
 * the ground, for the wheel centre's x, y and the rotation R. */
static double wheel_clear_height(const sim *s, int i, const double R[9], const double c[3]) {
  const mc_wheel *w = &s->machine.wheels[i];
  double r0 = s->tyre_radius[i], W = s->tyre_width[i];
  double a[3], fwd[3];
  mat_vec(R, w->axis, a);
  /* forward in the wheel plane: a x z, normalised */
  fwd[0] = a[1], fwd[1] = -a[0], fwd[2] = 0;
  double n = hypot(fwd[0], fwd[1]);
  if (n < 1e-9) fwd[0] = 1, fwd[1] = 0, n = 1;
  fwd[0] /= n, fwd[1] /= n;
  double need = -1e300;
  for (int j = -2; j <= 2; j++) {     /* across the width, as the five discs */
    double off = j * W / 5;
    for (int k = -12; k <= 12; k++) { /* along the footprint */
      double u = r0 * k / 12.0;
      double x = c[0] + off * a[0] + u * fwd[0], y = c[1] + off * a[1] + u * fwd[1];
      double h = ground_z(s, x, y) + sqrt(r0 * r0 - u * u);
      if (h > need) need = h;
    }
  }
  return need;
}

/* The starting pose: rotation R (machine to world) and translation t. */
static int start_pose(sim *s, double R[9], double t[3], skog_error *err) {
  const mc_machine *m = &s->machine;
  const skog_grid_desc *g = &s->grid;
  if (!s->cfg.has_heading)
    s->cfg.heading = (double)(g->ny - 1) * g->dy > (double)(g->nx - 1) * g->dx ? TOOL_PI / 2 : 0;
  double ch = cos(s->cfg.heading), sh = sin(s->cfg.heading);
  double Rz[9] = {ch, -sh, 0, sh, ch, 0, 0, 0, 1};
  double xmax = g->x0 + (double)(g->nx - 1) * g->dx, ymax = g->y0 + (double)(g->ny - 1) * g->dy;
  double ox, oy;
  if (s->cfg.has_start) {
    ox = s->cfg.start[0], oy = s->cfg.start[1];
  } else {
    /* from the track's centre, back along the heading as far as the
     * wheels' footprints stay 0.25 m inside the grid: the run gets the
     * most track */
    double cx = 0.5 * (g->x0 + xmax), cy = 0.5 * (g->y0 + ymax), lo = 0, hi = hypot(xmax - g->x0, ymax - g->y0);
    for (int it = 0; it < 60; it++) {
      double lam = 0.5 * (lo + hi);
      int inside = 1;
      for (int i = 0; i < m->nwheels && inside; i++) {
        double c[3];
        mat_vec(Rz, m->wheels[i].centre, c);
        double a[3], p[3] = {c[0] + cx - lam * ch, c[1] + cy - lam * sh, 0};
        mat_vec(Rz, m->wheels[i].axis, a);
        inside = sim_footprint_inside(s, i, p, a, 0.25);
      }
      if (inside)
        lo = lam;
      else
        hi = lam;
    }
    ox = cx - lo * ch, oy = cy - lo * sh;
  }
  /* every wheel on the grid */
  for (int i = 0; i < m->nwheels; i++) {
    double c[3];
    mat_vec(Rz, m->wheels[i].centre, c);
    double x = c[0] + ox, y = c[1] + oy, a[3], p[3] = {x, y, 0};
    mat_vec(Rz, m->wheels[i].axis, a);
    if (!sim_footprint_inside(s, i, p, a, 0)) {
      if (err) {
        err->code = SKOG_ERANGE;
        snprintf(err->message, sizeof err->message,
                 "%s: wheel %s at x %.6g y %.6g is off the track (x %.6g..%.6g, y %.6g..%.6g): "
                 "the machine does not fit there (--start, --heading)",
                 s->cfg.track_path, m->wheels[i].name, x, y, g->x0, xmax, g->y0, ymax);
      }
      return SKOG_ERANGE;
    }
  }
  /* level: the plane z = p0 + p1 x + p2 y through the ground under the
   * wheels, least squares; a single row of wheels leaves it flat */
  double A[3][3] = {{0}}, bv[3] = {0};
  for (int i = 0; i < m->nwheels; i++) {
    double c[3];
    mat_vec(Rz, m->wheels[i].centre, c);
    double x = c[0] + ox, y = c[1] + oy;
    double z = wheel_clear_height(s, i, Rz, (double[3]){x, y, 0}) - s->tyre_radius[i];
    double row[3] = {1, x - ox, y - oy};
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < 3; b++) A[a][b] += row[a] * row[b];
      bv[a] += row[a] * z;
    }
  }
  double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
               A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
               A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  double slope_x = 0, slope_y = 0;
  if (fabs(det) > 1e-9) {
    /* Cramer's rule for p1, p2 */
    double d1 = A[0][0] * (bv[1] * A[2][2] - A[1][2] * bv[2]) - bv[0] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                A[0][2] * (A[1][0] * bv[2] - bv[1] * A[2][0]);
    double d2 = A[0][0] * (A[1][1] * bv[2] - bv[1] * A[2][1]) - A[0][1] * (A[1][0] * bv[2] - bv[1] * A[2][0]) +
                bv[0] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    slope_x = d1 / det, slope_y = d2 / det;
  }
  double nrm[3] = {-slope_x, -slope_y, 1}, ez[3] = {0, 0, 1};
  double nn = sqrt(sim_dot(nrm, nrm));
  for (int k = 0; k < 3; k++) nrm[k] /= nn;
  double Ra[9];
  mat_align(ez, nrm, Ra);
  mat_mul(Ra, Rz, R);
  /* lower it until the first tyre touches */
  double tz = -1e300;
  for (int i = 0; i < m->nwheels; i++) {
    double c[3];
    mat_vec(R, m->wheels[i].centre, c);
    double need = wheel_clear_height(s, i, R, (double[3]){c[0] + ox, c[1] + oy, 0}) - c[2];
    if (need > tz) tz = need;
  }
  t[0] = ox, t[1] = oy, t[2] = tz + 0.002 + s->cfg.drop; /* 2 mm: no tyre starts in the ground */
  memcpy(s->origin, t, sizeof s->origin);
  s->heading[0] = ch, s->heading[1] = sh;
  return SKOG_OK;
}

static void set_mass(dBodyID b, const mc_body *mb) {
  dMass mass;
  dMassSetZero(&mass);
  /* the body frame is the machine frame, so the inertia is the file's */
  dMassSetParameters(&mass, mb->mass, 0, 0, 0, mb->inertia[0], mb->inertia[1], mb->inertia[2],
                     mb->inertia[3], mb->inertia[4], mb->inertia[5]);
  dBodySetMass(b, &mass);
}

int sim_body_of_joint_part(const sim *s, int joint, int k) {
  return mc_joint_body(&s->machine, &s->asm_, joint, k);
}

int sim_world_build(sim *s, skog_error *err) {
  const mc_machine *m = &s->machine;
  const mc_assembly *a = &s->asm_;
  double R[9], t[3];
  int rc = start_pose(s, R, t, err);
  if (rc) return rc;
  dMatrix3 Rode;
  to_ode(R, Rode);

  s->world = dWorldCreate();
  dWorldSetGravity(s->world, 0, 0, -m->gravity);
  dWorldSetERP(s->world, 0.2);
  dWorldSetCFM(s->world, 1e-10);
  dWorldSetAutoDisableFlag(s->world, 0);
  dWorldSetContactSurfaceLayer(s->world, 0.001);
  /* no cap on the contacts' correcting velocity: with soft contacts (ERP,
   * CFM as a spring and damper) a cap would turn the spring into a damper */
  dWorldSetContactMaxCorrectingVel(s->world, dInfinity);
  dWorldSetQuickStepNumIterations(s->world, 20); /* ODE's default */
  s->space = dSimpleSpaceCreate(0); /* a handful of geoms; its order is fixed */
  s->contacts = dJointGroupCreate(0);

  for (int b = 0; b < a->nbodies; b++) {
    const mc_body *mb = &a->bodies[b];
    s->body[b] = dBodyCreate(s->world);
    set_mass(s->body[b], mb);
    double p[3];
    mat_vec(R, mb->cg, p);
    dBodySetPosition(s->body[b], p[0] + t[0], p[1] + t[1], p[2] + t[2]);
    dBodySetRotation(s->body[b], Rode);
  }
  s->rear_body = -1;
  if (m->steering.present) s->rear_body = sim_body_of_joint_part(s, m->steering.joint, 0);

  for (int j = 0; j < m->njoints; j++) {
    const mc_joint *mj = &m->joints[j];
    s->joint[j] = NULL;
    if (mj->type == MC_JOINT_FIXED) continue;
    dBodyID b0 = s->body[sim_body_of_joint_part(s, j, 0)], b1 = s->body[sim_body_of_joint_part(s, j, 1)];
    double an[3], ax1[3], ax2[3];
    mat_vec(R, mj->anchor, an);
    mat_vec(R, mj->axis1, ax1);
    for (int k = 0; k < 3; k++) an[k] += t[k];
    if (mj->type == MC_JOINT_HINGE) {
      dJointID h = dJointCreateHinge(s->world, 0);
      dJointAttach(h, b1, b0);
      dJointSetHingeAnchor(h, an[0], an[1], an[2]);
      dJointSetHingeAxis(h, ax1[0], ax1[1], ax1[2]);
      if (mj->lo1 <= mj->hi1) {
        dJointSetHingeParam(h, dParamLoStop, mj->lo1);
        dJointSetHingeParam(h, dParamHiStop, mj->hi1);
      }
      s->joint[j] = h;
    } else {
      mat_vec(R, mj->axis2, ax2);
      dJointID u = dJointCreateUniversal(s->world, 0);
      dJointAttach(u, b1, b0);
      dJointSetUniversalAnchor(u, an[0], an[1], an[2]);
      dJointSetUniversalAxis1(u, ax2[0], ax2[1], ax2[2]); /* on body1, the second part */
      dJointSetUniversalAxis2(u, ax1[0], ax1[1], ax1[2]); /* on body2, the first part */
      if (mj->lo2 <= mj->hi2) {
        dJointSetUniversalParam(u, dParamLoStop, mj->lo2);
        dJointSetUniversalParam(u, dParamHiStop, mj->hi2);
      }
      if (mj->lo1 <= mj->hi1) {
        dJointSetUniversalParam(u, dParamLoStop2, mj->lo1);
        dJointSetUniversalParam(u, dParamHiStop2, mj->hi1);
      }
      s->joint[j] = u;
    }
  }

  for (int i = 0; i < m->nwheels; i++) {
    const mc_wheel *w = &m->wheels[i];
    dBodyID wb = s->body[a->body_of_wheel[i]], cb = s->body[a->body_of_part[w->carrier]];
    double c[3], ax[3];
    mat_vec(R, w->centre, c);
    mat_vec(R, w->axis, ax);
    dJointID h = dJointCreateHinge(s->world, 0);
    dJointAttach(h, wb, cb); /* angle and rate: the wheel's spin relative to its carrier */
    dJointSetHingeAnchor(h, c[0] + t[0], c[1] + t[1], c[2] + t[2]);
    dJointSetHingeAxis(h, ax[0], ax[1], ax[2]);
    s->wheel_joint[i] = h;
    /* a cylinder geom, for ODE's contact and for the plug-in's collide */
    dGeomID g = dCreateCylinder(s->space, s->tyre_radius[i], s->tyre_width[i]);
    dGeomSetBody(g, wb);
    double ez[3] = {0, 0, 1}, Rg[9];
    mat_align(ez, w->axis, Rg); /* ODE's cylinders lie along their z; the wheel along its axis */
    dMatrix3 Rgo;
    to_ode(Rg, Rgo);
    dGeomSetOffsetRotation(g, Rgo);
    s->wheel_geom[i] = g;
  }

  s->noutline = 0;
  for (int p = 0; p < m->nparts; p++) {
    const mc_part *mp = &m->parts[p];
    if (!(mp->box[0] > 0 && mp->box[1] > 0 && mp->box[2] > 0)) continue;
    sim_outline *o = &s->outline[s->noutline++];
    o->body = a->body_of_part[p];
    memcpy(o->box, mp->box, sizeof o->box);
    for (int k = 0; k < 3; k++) o->offset[k] = mp->cg[k] - a->bodies[o->body].cg[k];
  }
  return SKOG_OK;
}

void sim_world_free(sim *s) {
  if (s->contacts) dJointGroupDestroy(s->contacts);
  if (s->space) dSpaceDestroy(s->space); /* destroys the geoms in it */
  if (s->world) dWorldDestroy(s->world); /* and its bodies and joints */
  s->contacts = NULL, s->space = NULL, s->world = NULL;
}
