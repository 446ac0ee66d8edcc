/* skog-mjsim: a machine file's forwarder in MuJoCo with the Skog tyre on
 * every wheel (the skog.tyre plug-in), driven as skog-sim drives it in ODE:
 * braked while it settles, then a ramped speed set point and a PI on the
 * front frame's speed giving one wheel speed for the eight velocity
 * servos (at most max_wheel_torque; brake_torque when braked), the
 * articulation held straight by a velocity servo at gain x error within
 * max_rate and max_torque. The start pose is given (skog-sim's, from its
 * summary and CSV), so that both engines start alike.
 *
 *   skog-mjsim --machine FILE --track GRID --origin X,Y,Z --rpy R,P,Y (deg)
 *              [--start-from SKOG_SIM.csv] [--speed M/S] [--distance M | --time S]
 *              [--payload KG] [--settle S] --plugin-dir DIR --mjcf OUT.xml [--csv OUT.csv]
 *
 * --start-from (instead of --origin and --rpy): the state of the first row of a skog-sim CSV (its t = 0,
 * the static equilibrium skog-sim solves for): the front frame's cg and
 * roll, pitch, yaw, and the bogie and articulation angles; the root's
 * pose follows from them. Without it the machine starts at --origin and
 * --rpy with every joint at 0 (and settles).
 *
 * The CSV has skog-sim's first columns and its bogie and articulation
 * angle columns (same names), then sum_fz_N (the world-vertical tyre
 * forces). The last line printed: steps, wall time, real-time factor. */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <mujoco/mujoco.h>

#include "fw_model.h"
#include "skog_mujoco.h"

#define DEG (180.0 / 3.14159265358979323846)

typedef struct {
  const char *machine, *track, *plugin_dir, *mjcf, *csv, *start_csv;
  double origin[3], rpy[3], speed, distance, time, payload, settle;
} options;

static int usage(const char *why) {
  fprintf(stderr, "skog-mjsim: %s\nusage: skog-mjsim --machine FILE --track GRID {--origin X,Y,Z "
          "--rpy R,P,Y | --start-from SKOG_SIM.csv} --plugin-dir DIR --mjcf OUT.xml [--csv OUT.csv] [--speed M/S] "
          "[--distance M | --time S] [--payload KG] [--settle S]\n", why);
  return 2;
}

static int triple(const char *s, double v[3]) {
  char end;
  return sscanf(s, "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &end) == 3 ? 0 : -1;
}

static int parse(int argc, char **argv, options *o) {
  memset(o, 0, sizeof *o);
  o->speed = 1.0, o->settle = 1.0, o->time = 1e300, o->distance = 1e300;
  int has_origin = 0, has_rpy = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!v) return usage("an option without its value");
    i++;
    if (!strcmp(a, "--machine")) o->machine = v;
    else if (!strcmp(a, "--track")) o->track = v;
    else if (!strcmp(a, "--plugin-dir")) o->plugin_dir = v;
    else if (!strcmp(a, "--mjcf")) o->mjcf = v;
    else if (!strcmp(a, "--csv")) o->csv = v;
    else if (!strcmp(a, "--start-from")) o->start_csv = v;
    else if (!strcmp(a, "--origin")) { if (triple(v, o->origin)) return usage("--origin: X,Y,Z"); has_origin = 1; }
    else if (!strcmp(a, "--rpy")) { if (triple(v, o->rpy)) return usage("--rpy: R,P,Y in degrees"); has_rpy = 1; }
    else if (!strcmp(a, "--speed")) o->speed = atof(v);
    else if (!strcmp(a, "--distance")) o->distance = atof(v);
    else if (!strcmp(a, "--time")) o->time = atof(v);
    else if (!strcmp(a, "--payload")) o->payload = atof(v);
    else if (!strcmp(a, "--settle")) o->settle = atof(v);
    else return usage(a);
  }
  if (!o->machine || !o->track || !o->plugin_dir || !o->mjcf || (!(has_origin && has_rpy) && !o->start_csv))
    return usage("--machine, --track, --plugin-dir, --mjcf and --origin with --rpy or --start-from are required");
  for (int k = 0; k < 3; k++) o->rpy[k] /= DEG;
  return 0;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef struct {
  const mc_machine *mc;
  int front;      /* the body whose speed is measured (skog-sim's body 0) */
  int nangle, angle_qpos[8];
  char angle_name[8][40];
  int wheel_actuator[16], steer_actuator, steer_qpos, steer_dof, instance[16];
  double v_ref, v_int, distance;
} run;

static double front_speed(const mjModel *m, const mjData *d, const run *r) {
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, r->front, vel, 0); /* at its com, world frame */
  const mjtNum *R = d->xmat + 9 * r->front;
  double x0 = R[0], x1 = R[3], n = hypot(x0, x1);
  return n < 1e-9 ? 0 : (vel[3] * x0 + vel[4] * x1) / n;
}

/* skog-sim's sim_control.c, on MuJoCo's actuators. */
static void control(mjModel *m, mjData *d, run *r, const options *o) {
  const mc_driveline *dl = &r->mc->driveline;
  double dt = m->opt.timestep, omega = 0, fmax = dl->brake_torque;
  if (o->speed != 0 && d->time >= o->settle) {
    double step = dl->max_acceleration * dt;
    r->v_ref += clamp(o->speed - r->v_ref, -step, step);
    double e = r->v_ref - front_speed(m, d, r);
    double lim = dl->speed_ki > 0 ? 0.5 / dl->speed_ki : 0;
    r->v_int = clamp(r->v_int + e * dt, -lim, lim);
    omega = (r->v_ref + dl->speed_kp * e + dl->speed_ki * r->v_int) / dl->rolling_radius;
    fmax = dl->max_wheel_torque;
  } else {
    r->v_ref = r->v_int = 0;
  }
  for (int i = 0; i < r->mc->nwheels; i++) {
    int a = r->wheel_actuator[i];
    d->ctrl[a] = omega;
    m->actuator_forcerange[2 * a] = -fmax, m->actuator_forcerange[2 * a + 1] = fmax;
  }
  if (r->steer_actuator >= 0) {
    const mc_steering *st = &r->mc->steering;
    double angle = d->qpos[r->steer_qpos];
    d->ctrl[r->steer_actuator] = clamp(st->gain * (0 - angle), -st->max_rate, st->max_rate);
  }
}

static int setup(const mjModel *m, const mc_machine *mc, const mc_assembly *a, run *r) {
  memset(r, 0, sizeof *r);
  r->mc = mc;
  r->front = mj_name2id(m, mjOBJ_BODY, a->bodies[0].name);
  for (int j = 0; j < mc->njoints; j++) {
    const mc_joint *mj = &mc->joints[j];
    if (mj->type == MC_JOINT_FIXED) continue;
    for (int k = 0; k < (mj->type == MC_JOINT_UNIVERSAL ? 2 : 1) && r->nangle < 8; k++) {
      snprintf(r->angle_name[r->nangle], sizeof r->angle_name[0], "%s%s", mj->name, k ? "_roll" : "");
      int id = mj_name2id(m, mjOBJ_JOINT, r->angle_name[r->nangle]);
      if (id < 0) return -1;
      r->angle_qpos[r->nangle++] = m->jnt_qposadr[id];
    }
  }
  for (int i = 0; i < mc->nwheels; i++) {
    char name[64];
    snprintf(name, sizeof name, "drive_%s", mc->wheels[i].name);
    r->wheel_actuator[i] = mj_name2id(m, mjOBJ_ACTUATOR, name);
    int body = mj_name2id(m, mjOBJ_BODY, a->bodies[a->body_of_wheel[i]].name);
    if (r->wheel_actuator[i] < 0 || body < 0) return -1;
    r->instance[i] = m->body_plugin[body];
  }
  r->steer_actuator = mj_name2id(m, mjOBJ_ACTUATOR, "steer");
  if (r->steer_actuator >= 0) {
    int jid = mj_name2id(m, mjOBJ_JOINT, mc->joints[mc->steering.joint].name);
    r->steer_qpos = m->jnt_qposadr[jid];
  }
  return 0;
}

/* MuJoCo's heightfield against the Skog grid it was made from: at its
 * nodes (every hfield_cell) the two must agree to float rounding, which
 * also proves the rows are laid out the right way round. */
static double hfield_check(const mjModel *m, mjData *d, const char *track, double cell) {
  skog_terrain *t = NULL;
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  if (skog_terrain_load(track, &t, NULL) != SKOG_OK || skog_terrain_get_grid(t, &g) != SKOG_OK)
    return INFINITY;
  int ncol = (int)floor((double)(g.nx - 1) * g.dx / cell), nrow = (int)floor((double)(g.ny - 1) * g.dy / cell);
  double worst = 0;
  for (int k = 0; k < 400; k++) {
    int q = 1 + (int)((unsigned)(k * 7919) % (unsigned)(ncol - 1)), r = 1 + (int)((unsigned)(k * 104729) % (unsigned)(nrow - 1));
    skog_terrain_point p;
    skog_terrain_sample(t, g.x0 + q * cell, g.y0 + r * cell, &p);
    mjtNum from[3] = {g.x0 + q * cell, g.y0 + r * cell, p.z + 5}, down[3] = {0, 0, -1};
    int geom = -1;
    const mjtByte ground_only[mjNGROUP] = {1, 0, 0, 0, 0, 0}; /* the machine's geoms are group 1 */
    mjtNum dist = mj_ray(m, d, from, down, ground_only, 1, -1, &geom, NULL);
    if (dist < 0 || m->geom_type[geom] != mjGEOM_HFIELD) {
      worst = INFINITY;
      break;
    }
    worst = fmax(worst, fabs(from[2] - dist - p.z));
  }
  skog_terrain_free(t);
  return worst;
}

/* The first data row of a skog-sim CSV, by column name. */
static int csv_first_row(const char *path, char names[][48], double *values, int max) {
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  static char head[65536], row[65536];
  int n = 0;
  if (fgets(head, sizeof head, f) && fgets(row, sizeof row, f)) {
    char *hs = NULL, *rs = NULL;
    char *h = strtok_r(head, ",\n", &hs), *v = strtok_r(row, ",\n", &rs);
    for (; h && v && n < max; h = strtok_r(NULL, ",\n", &hs), v = strtok_r(NULL, ",\n", &rs), n++) {
      snprintf(names[n], 48, "%s", h);
      values[n] = atof(v);
    }
  }
  fclose(f);
  return n;
}

static double column(char names[][48], const double *values, int n, const char *name, int *found) {
  for (int k = 0; k < n; k++)
    if (!strcmp(names[k], name)) return *found += 1, values[k];
  return 0;
}

/* R = Rz(y) Ry(p) Rx(r), row-major. */
static void rpy_matrix(double r, double p, double y, double R[9]) {
  double cr = cos(r), sr = sin(r), cp = cos(p), sp = sin(p), cy = cos(y), sy = sin(y);
  double M[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                 sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                 -sp,     cp * sr,                cp * cr};
  memcpy(R, M, sizeof M);
}

static void axis_angle(const double a[3], double t, double R[9]) {
  double c = cos(t), s = sin(t), v = 1 - c;
  double M[9] = {c + a[0] * a[0] * v,        a[0] * a[1] * v - a[2] * s, a[0] * a[2] * v + a[1] * s,
                 a[1] * a[0] * v + a[2] * s, c + a[1] * a[1] * v,        a[1] * a[2] * v - a[0] * s,
                 a[2] * a[0] * v - a[1] * s, a[2] * a[1] * v + a[0] * s, c + a[2] * a[2] * v};
  memcpy(R, M, sizeof M);
}

static void mul(const double A[9], const double B[9], double C[9], int transpose_b) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++) s += A[3 * i + k] * (transpose_b ? B[3 * j + k] : B[3 * k + j]);
      C[3 * i + j] = s;
    }
}

/* skog-sim's t = 0 state onto the MuJoCo model: the joint angles by name,
 * then the root (the steering joint's first part) so that the front frame
 * (the assembly's body 0, whose cg and orientation the CSV gives) sits
 * where skog-sim has it: R_front = R_root Rz(steer) Rx(roll), the
 * universal's two hinges in MuJoCo's order. */
static int start_from(const mjModel *m, mjData *d, const mc_machine *mc, const mc_assembly *a,
                      const char *path) {
  static char names[512][48];
  static double values[512];
  int n = csv_first_row(path, names, values, 512), found = 0;
  if (n <= 0) return -1;
  double cgw[3] = {column(names, values, n, "x_m", &found), column(names, values, n, "y_m", &found),
                   column(names, values, n, "z_m", &found)};
  double Rf[9];
  rpy_matrix(column(names, values, n, "roll_deg", &found) / DEG,
             column(names, values, n, "pitch_deg", &found) / DEG,
             column(names, values, n, "yaw_deg", &found) / DEG, Rf);
  if (found != 6) return -1;
  for (int j = 0; j < m->njnt; j++) {
    if (m->jnt_type[j] != mjJNT_HINGE) continue;
    char col[64];
    snprintf(col, sizeof col, "%s_deg", mj_id2name(m, mjOBJ_JOINT, j));
    int f = 0;
    double deg = column(names, values, n, col, &f);
    if (f) d->qpos[m->jnt_qposadr[j]] = deg / DEG;
  }
  if (!mc->steering.present) return -1;
  const mc_joint *u = &mc->joints[mc->steering.joint];
  int yaw = mj_name2id(m, mjOBJ_JOINT, u->name);
  char roll_name[48];
  snprintf(roll_name, sizeof roll_name, "%s_roll", u->name);
  int roll = mj_name2id(m, mjOBJ_JOINT, roll_name);
  if (yaw < 0 || roll < 0) return -1;
  double Ry[9], Rx[9], Rj[9], Rr[9];
  axis_angle(u->axis1, d->qpos[m->jnt_qposadr[yaw]], Ry);
  axis_angle(u->axis2, d->qpos[m->jnt_qposadr[roll]], Rx);
  mul(Ry, Rx, Rj, 0);
  mul(Rf, Rj, Rr, 1); /* R_root = R_front (Rz Rx)^T */
  /* front cg = p_root + R_root anchor + R_front (cg - anchor) */
  const double *cg = a->bodies[0].cg, *an = u->anchor;
  double rel[3] = {cg[0] - an[0], cg[1] - an[1], cg[2] - an[2]}, p[3];
  for (int i = 0; i < 3; i++)
    p[i] = cgw[i] - (Rr[3 * i] * an[0] + Rr[3 * i + 1] * an[1] + Rr[3 * i + 2] * an[2]) -
           (Rf[3 * i] * rel[0] + Rf[3 * i + 1] * rel[1] + Rf[3 * i + 2] * rel[2]);
  int root = 0; /* the free joint is the first */
  mjtNum q[4];
  mju_mat2Quat(q, Rr);
  for (int i = 0; i < 3; i++) d->qpos[m->jnt_qposadr[root] + i] = p[i];
  for (int i = 0; i < 4; i++) d->qpos[m->jnt_qposadr[root] + 3 + i] = q[i];
  return 0;
}

static double sum_fz(const mjModel *m, const mjData *d, const run *r) {
  double s = 0;
  for (int i = 0; i < r->mc->nwheels; i++) s += skog_mujoco_output(m, d, r->instance[i])[SKOG_MJ_FORCE + 2];
  return s;
}

int main(int argc, char **argv) {
  options o;
  int rc = parse(argc, argv, &o);
  if (rc) return rc;
  static mc_machine mc;
  static mc_assembly a;
  skog_error err = {0, ""};
  if (mc_load(o.machine, &mc, &err) != SKOG_OK || mc_assemble(&mc, o.payload, &a, &err) != SKOG_OK)
    return fprintf(stderr, "skog-mjsim: %s\n", err.message), 1;
  fw_model_config cfg = {o.machine, o.track, {o.origin[0], o.origin[1], o.origin[2]},
                         {o.rpy[0], o.rpy[1], o.rpy[2]}, 0.1};
  if (fw_model_write(&mc, &a, &cfg, o.mjcf, &err) != SKOG_OK)
    return fprintf(stderr, "skog-mjsim: %s\n", err.message), 1;

  mj_loadAllPluginLibraries(o.plugin_dir, NULL);
  char error[1000] = "";
  mjModel *m = mj_loadXML(o.mjcf, NULL, error, sizeof error);
  if (!m) return fprintf(stderr, "skog-mjsim: %s: %s\n", o.mjcf, error), 1;
  mjData *d = mj_makeData(m);
  run r;
  if (!d || setup(m, &mc, &a, &r) != 0)
    return fprintf(stderr, "skog-mjsim: %s: the model lacks a joint, body or actuator\n", o.mjcf), 1;

  if (o.start_csv && start_from(m, d, &mc, &a, o.start_csv) != 0)
    return fprintf(stderr, "skog-mjsim: %s: not a skog-sim CSV of this machine\n", o.start_csv), 1;
  mj_forward(m, d);
  printf("hfield_vs_grid_max_m %.3g (at %s nodes)\n", hfield_check(m, d, o.track, cfg.hfield_cell), "400");
  FILE *csv = o.csv ? fopen(o.csv, "w") : NULL;
  if (o.csv && !csv) return fprintf(stderr, "skog-mjsim: %s: cannot write\n", o.csv), 1;
  if (csv) {
    fprintf(csv, "time_s,distance_m,speed_mps,x_m,y_m,z_m");
    for (int k = 0; k < r.nangle; k++) fprintf(csv, ",%s_deg", r.angle_name[k]);
    fprintf(csv, ",sum_fz_N\n");
  }
  double weight = a.total_mass * mc.gravity, fz_acc = 0;
  long steps = 0, fz_n = 0;
  double wall0 = now();
  while (d->time < o.time - 1e-9 && r.distance < o.distance) {
    control(m, d, &r, &o);
    mj_step(m, d);
    steps++;
    r.distance += front_speed(m, d, &r) * m->opt.timestep;
    if (!isfinite(d->qpos[2]) || fabs(d->qpos[2]) > 1e4)
      return fprintf(stderr, "skog-mjsim: the simulation diverged at t = %.4f s\n", d->time), 1;
    if (d->time > o.settle - 1.0 && d->time <= o.settle) fz_acc += sum_fz(m, d, &r), fz_n++;
    if (csv && steps % 10 == 0) {
      const mjtNum *p = d->xipos + 3 * r.front;
      fprintf(csv, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", d->time, r.distance, front_speed(m, d, &r),
              p[0], p[1], p[2]);
      for (int k = 0; k < r.nangle; k++) fprintf(csv, ",%.5f", d->qpos[r.angle_qpos[k]] * DEG);
      fprintf(csv, ",%.3f\n", sum_fz(m, d, &r));
    }
  }
  double wall = now() - wall0;
  if (csv && fclose(csv) != 0) return fprintf(stderr, "skog-mjsim: %s: cannot write\n", o.csv), 1;
  double parked = fz_n ? fz_acc / fz_n : 0;
  printf("weight_N %.1f\nparked_sum_fz_N %.1f (the last second of settling, %+.3f %%)\n", weight,
         parked, 100 * (parked / weight - 1));
  printf("time_s %.3f\ndistance_m %.3f\nsteps %ld\nwall_s %.3f\nreal_time_factor %.2f\n", d->time,
         r.distance, steps, wall, d->time / wall);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
