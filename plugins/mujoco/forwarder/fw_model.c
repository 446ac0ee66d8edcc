/* MJCF from a machine (fw_model.h). Every body frame is parallel to the
 * machine frame at qpos0: a body's origin is its joint's anchor (a wheel's:
 * its centre, which the plug-in takes as the wheel centre), its inertial
 * sits at the merged cg with the full inertia tensor, so the mechanics are
 * those of skog-sim's ODE bodies. Parts with an outline get a box geom
 * that collides with the heightfield only; wheels' geoms collide with
 * nothing (the tyre is their contact). */
#define _DEFAULT_SOURCE /* realpath */
#include "fw_model.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(skog_error *err, int code, const char *what, const char *path) {
  if (err) {
    err->code = code;
    snprintf(err->message, sizeof err->message, "%s: %s%s%s", path, what, errno ? ": " : "",
             errno ? strerror(errno) : "");
  }
  return code;
}

typedef struct {
  int parent[MC_MAX_BODIES];
  int joint[MC_MAX_BODIES]; /* the joint to the parent; -1 for a wheel's or the root */
  double origin[MC_MAX_BODIES][3];
  int root;
} tree;

static int build_tree(const mc_machine *m, const mc_assembly *a, tree *t, skog_error *err) {
  for (int b = 0; b < a->nbodies; b++) t->parent[b] = -2, t->joint[b] = -1;
  int steer = m->steering.present ? m->steering.joint : -1;
  t->root = steer >= 0 ? mc_joint_body(m, a, steer, 0) : 0;
  t->parent[t->root] = -1;
  memset(t->origin[t->root], 0, sizeof t->origin[0]);
  for (int grown = 1; grown;) {
    grown = 0;
    for (int j = 0; j < m->njoints; j++) {
      const mc_joint *mj = &m->joints[j];
      if (mj->type == MC_JOINT_FIXED) continue;
      int b0 = mc_joint_body(m, a, j, 0), b1 = mc_joint_body(m, a, j, 1);
      if (t->parent[b0] != -2 && t->parent[b1] == -2) {
        t->parent[b1] = b0, t->joint[b1] = j, grown = 1;
        memcpy(t->origin[b1], mj->anchor, sizeof t->origin[0]);
      } else if (t->parent[b1] != -2 && t->parent[b0] == -2) {
        err->code = SKOG_EUNSUPPORTED;
        snprintf(err->message, sizeof err->message, "%.150s: joint %s: its first part must be the "
                 "one nearer the steering joint's first part (the MJCF tree's root)",
                 m->source, mj->name);
        return err->code;
      }
    }
  }
  for (int i = 0; i < m->nwheels; i++) {
    int b = a->body_of_wheel[i];
    t->parent[b] = a->body_of_part[m->wheels[i].carrier];
    memcpy(t->origin[b], m->wheels[i].centre, sizeof t->origin[0]);
  }
  for (int b = 0; b < a->nbodies; b++)
    if (t->parent[b] == -2) {
      err->code = SKOG_EUNSUPPORTED;
      snprintf(err->message, sizeof err->message, "%.150s: body %s is not joined to the others",
               m->source, a->bodies[b].name);
      return err->code;
    }
  return SKOG_OK;
}

static void vec(FILE *f, const char *name, const double v[3]) {
  fprintf(f, " %s=\"%.9g %.9g %.9g\"", name, v[0], v[1], v[2]);
}

/* The tyre file as an absolute path (the plug-in reads it relative to the
 * host's working directory; the machine file names it relative to itself). */
static void tyre_path(const mc_wheel *w, const char *machine_path, char *out, size_t size) {
  char joined[900], *real;
  if (w->tyre[0] == '/') {
    snprintf(joined, sizeof joined, "%s", w->tyre);
  } else {
    const char *slash = strrchr(machine_path, '/');
    int dir = slash ? (int)(slash - machine_path) : 1;
    snprintf(joined, sizeof joined, "%.*s/%s", dir, slash ? machine_path : ".", w->tyre);
  }
  real = realpath(joined, NULL);
  snprintf(out, size, "%.900s", real ? real : joined);
  free(real);
}

static void write_body(FILE *f, const mc_machine *m, const mc_assembly *a, const tree *t,
                       const fw_model_config *c, int b, int depth) {
  const mc_body *mb = &a->bodies[b];
  const double *o = t->origin[b];
  double rel[3] = {o[0], o[1], o[2]};
  if (t->parent[b] >= 0)
    for (int k = 0; k < 3; k++) rel[k] -= t->origin[t->parent[b]][k];
  fprintf(f, "%*s<body name=\"%s\"", 2 * depth, "", mb->name);
  if (t->parent[b] < 0) {
    /* the root at the start pose: q = qz(yaw) qy(pitch) qx(roll) */
    double cr = cos(c->rpy[0] / 2), sr = sin(c->rpy[0] / 2), cp = cos(c->rpy[1] / 2),
           sp = sin(c->rpy[1] / 2), cy = cos(c->rpy[2] / 2), sy = sin(c->rpy[2] / 2);
    vec(f, "pos", c->origin);
    fprintf(f, " quat=\"%.12g %.12g %.12g %.12g\">\n", cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy);
    fprintf(f, "%*s<freejoint name=\"root\"/>\n", 2 * depth + 2, "");
  } else {
    vec(f, "pos", rel);
    fputs(">\n", f);
  }
  int j = t->joint[b];
  if (j >= 0) {
    const mc_joint *mj = &m->joints[j];
    fprintf(f, "%*s<joint name=\"%s\" type=\"hinge\"", 2 * depth + 2, "", mj->name);
    vec(f, "axis", mj->axis1);
    if (mj->lo1 <= mj->hi1) fprintf(f, " limited=\"true\" range=\"%.9g %.9g\"", mj->lo1, mj->hi1);
    fputs("/>\n", f);
    if (mj->type == MC_JOINT_UNIVERSAL) {
      fprintf(f, "%*s<joint name=\"%s_roll\" type=\"hinge\"", 2 * depth + 2, "", mj->name);
      vec(f, "axis", mj->axis2);
      if (mj->lo2 <= mj->hi2) fprintf(f, " limited=\"true\" range=\"%.9g %.9g\"", mj->lo2, mj->hi2);
      fputs("/>\n", f);
    }
  }
  double cg[3] = {mb->cg[0] - o[0], mb->cg[1] - o[1], mb->cg[2] - o[2]};
  fprintf(f, "%*s<inertial", 2 * depth + 2, "");
  vec(f, "pos", cg);
  fprintf(f, " mass=\"%.9g\" fullinertia=\"%.9g %.9g %.9g %.9g %.9g %.9g\"/>\n", mb->mass,
          mb->inertia[0], mb->inertia[1], mb->inertia[2], mb->inertia[3], mb->inertia[4],
          mb->inertia[5]);
  if (mb->wheel >= 0) {
    const mc_wheel *w = &m->wheels[mb->wheel];
    char tyre[1024]; /* 900 bytes of path at most */
    tyre_path(w, c->machine_path, tyre, sizeof tyre);
    fprintf(f, "%*s<joint name=\"%s\" type=\"hinge\"", 2 * depth + 2, "", w->name);
    vec(f, "axis", w->axis);
    fputs("/>\n", f);
    /* a cylinder's axis is its z: zaxis turns it onto the spin axis */
    fprintf(f, "%*s<geom type=\"cylinder\" size=\"0.667 0.3\"", 2 * depth + 2, "");
    vec(f, "zaxis", w->axis);
    fputs(" contype=\"0\" conaffinity=\"0\" group=\"1\" mass=\"0\"/>\n", f);
    fprintf(f, "%*s<plugin plugin=\"skog.tyre\">\n", 2 * depth + 2, "");
    fprintf(f, "%*s<config key=\"tyre\" value=\"%s\"/>\n", 2 * depth + 4, "", tyre);
    fprintf(f, "%*s<config key=\"terrain\" value=\"%s\"/>\n", 2 * depth + 4, "", c->track_path);
    fprintf(f, "%*s<config key=\"axis\" value=\"%.9g %.9g %.9g\"/>\n", 2 * depth + 4, "",
            w->axis[0], w->axis[1], w->axis[2]);
    fprintf(f, "%*s</plugin>\n", 2 * depth + 2, "");
  }
  for (int p = 0; p < m->nparts; p++) {
    const mc_part *mp = &m->parts[p];
    if (a->body_of_part[p] != b || !(mp->box[0] > 0)) continue;
    double gp[3] = {mp->cg[0] - o[0], mp->cg[1] - o[1], mp->cg[2] - o[2]};
    double half[3] = {mp->box[0] / 2, mp->box[1] / 2, mp->box[2] / 2};
    fprintf(f, "%*s<geom name=\"%s\" type=\"box\"", 2 * depth + 2, "", mp->name);
    vec(f, "pos", gp);
    vec(f, "size", half);
    fputs(" contype=\"2\" conaffinity=\"0\" group=\"1\" mass=\"0\"/>\n", f);
  }
  for (int ch = 0; ch < a->nbodies; ch++)
    if (t->parent[ch] == b) write_body(f, m, a, t, c, ch, depth + 1);
  fprintf(f, "%*s</body>\n", 2 * depth, "");
}

/* MuJoCo's binary heightfield: int32 nrow, int32 ncol, float32 data,
 * row-major, the first row at -y. Data are normalised by MuJoCo to [0, 1]
 * and scaled by the elevation size, so the geom sits at the lowest point. */
static int write_hfield(const skog_terrain *t, double cell, const char *path, double *zmin,
                        double *zmax, double extent[4], skog_error *err) {
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(t, &g) != SKOG_OK) return fail(err, SKOG_EUNSUPPORTED, "not a grid", path);
  double lx = (double)(g.nx - 1) * g.dx, ly = (double)(g.ny - 1) * g.dy;
  int ncol = (int)floor(lx / cell) + 1, nrow = (int)floor(ly / cell) + 1;
  float *data = malloc((size_t)ncol * (size_t)nrow * sizeof *data);
  if (!data) return fail(err, SKOG_ENOMEM, "out of memory", path);
  *zmin = 1e300, *zmax = -1e300;
  for (int r = 0; r < nrow; r++)
    for (int q = 0; q < ncol; q++) {
      skog_terrain_point p;
      skog_terrain_sample(t, g.x0 + q * cell, g.y0 + r * cell, &p);
      data[(size_t)r * (size_t)ncol + (size_t)q] = (float)p.z;
      if (p.z < *zmin) *zmin = p.z;
      if (p.z > *zmax) *zmax = p.z;
    }
  extent[0] = g.x0, extent[1] = g.y0, extent[2] = (ncol - 1) * cell, extent[3] = (nrow - 1) * cell;
  errno = 0;
  FILE *f = fopen(path, "wb");
  int32_t dims[2] = {nrow, ncol};
  int ok = f && fwrite(dims, sizeof dims, 1, f) == 1 &&
           fwrite(data, sizeof *data, (size_t)ncol * (size_t)nrow, f) == (size_t)ncol * (size_t)nrow;
  if (f && fclose(f) != 0) ok = 0;
  free(data);
  return ok ? SKOG_OK : fail(err, SKOG_EIO, "cannot write", path);
}

int fw_model_write(const mc_machine *m, const mc_assembly *a, const fw_model_config *c,
                   const char *xml_path, skog_error *err) {
  tree t;
  int rc = build_tree(m, a, &t, err);
  if (rc != SKOG_OK) return rc;
  skog_terrain *track = NULL;
  if ((rc = skog_terrain_load(c->track_path, &track, err)) != SKOG_OK) return rc;
  char hpath[1100];
  snprintf(hpath, sizeof hpath, "%s.hfield", xml_path);
  double zmin = 0, zmax = 0, ext[4] = {0, 0, 0, 0};
  rc = write_hfield(track, c->hfield_cell, hpath, &zmin, &zmax, ext, err);
  skog_terrain_free(track);
  if (rc != SKOG_OK) return rc;
  errno = 0;
  FILE *f = fopen(xml_path, "w");
  if (!f) return fail(err, SKOG_EIO, "cannot write", xml_path);
  const char *hname = strrchr(hpath, '/') ? strrchr(hpath, '/') + 1 : hpath;
  fprintf(f, "<!-- %s as MJCF, by skog-mjsim: skog.tyre on every wheel -->\n", m->source);
  fprintf(f, "<mujoco model=\"%s\">\n", m->name);
  fputs("  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n", f);
  fputs("  <extension><plugin plugin=\"skog.tyre\"/></extension>\n", f);
  fprintf(f, "  <option timestep=\"0.001\" integrator=\"implicitfast\" gravity=\"0 0 %.9g\"/>\n",
          -m->gravity);
  fprintf(f, "  <asset><hfield name=\"track\" file=\"%s\" size=\"%.9g %.9g %.9g 0.5\"/></asset>\n",
          hname, ext[2] / 2, ext[3] / 2, fmax(zmax - zmin, 1e-6));
  fputs("  <worldbody>\n", f);
  fprintf(f, "    <geom name=\"track\" type=\"hfield\" hfield=\"track\" pos=\"%.9g %.9g %.9g\" "
          "contype=\"0\" conaffinity=\"2\"/>\n", ext[0] + ext[2] / 2, ext[1] + ext[3] / 2, zmin);
  write_body(f, m, a, &t, c, t.root, 2);
  fputs("  </worldbody>\n", f);
  /* the drive: a velocity servo per wheel, its torque limit set each step
   * by the controller (brake or drive); the steering: one on the
   * articulation's first axis */
  fputs("  <actuator>\n", f);
  for (int i = 0; i < m->nwheels; i++)
    fprintf(f, "    <velocity name=\"drive_%s\" joint=\"%s\" kv=\"200000\" forcelimited=\"true\" "
            "forcerange=\"%.9g %.9g\"/>\n", m->wheels[i].name, m->wheels[i].name,
            -m->driveline.brake_torque, m->driveline.brake_torque);
  if (m->steering.present)
    fprintf(f, "    <velocity name=\"steer\" joint=\"%s\" kv=\"2000000\" forcelimited=\"true\" "
            "forcerange=\"%.9g %.9g\"/>\n", m->joints[m->steering.joint].name,
            -m->steering.max_torque, m->steering.max_torque);
  fputs("  </actuator>\n</mujoco>\n", f);
  if (fclose(f) != 0) return fail(err, SKOG_EIO, "cannot write", xml_path);
  return SKOG_OK;
}
