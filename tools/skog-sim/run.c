/* The run loop: steps to the end, writes the CSV rows, and keeps the
 * statistics of the summary and the series of the plots. The CSV carries
 * nothing that depends on the clock, so the same input gives the same
 * bytes. */
#include "run.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "outset.h"
#include "publish.h"
#include "sim_internal.h"

#define DEG (180.0 / TOOL_PI)

static void angles_setup(const sim *s, run_angle_stats *a) {
  const mc_machine *m = sim_machine(s);
  a->njoint = 0;
  for (int j = 0; j < m->njoints && a->njoint < RUN_MAX_ANGLES - 2; j++) {
    if (m->joints[j].role == MC_ROLE_NONE) continue;
    int k = a->njoint++;
    a->joint[k] = j, a->axis[k] = 0, a->role[k] = m->joints[j].role;
    snprintf(a->name[k], sizeof a->name[k], "%s", m->joints[j].name);
  }
  if (m->steering.present) {
    for (int ax = 0; ax < 2; ax++) {
      int k = a->njoint++;
      a->joint[k] = m->steering.joint, a->axis[k] = ax, a->role[k] = MC_ROLE_NONE;
      snprintf(a->name[k], sizeof a->name[k], "%s%s", m->joints[m->steering.joint].name,
               ax ? "_roll" : "");
    }
  }
  for (int k = 0; k < a->njoint; k++) a->min[k] = 1e300, a->max[k] = -1e300;
}

static void csv_header(FILE *f, const sim *s, const run_angle_stats *a) {
  const mc_machine *m = sim_machine(s);
  fprintf(f, "time_s,distance_m,speed_mps,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg");
  for (int k = 0; k < a->njoint; k++) fprintf(f, ",%s_deg", a->name[k]);
  if (m->steering.present) fprintf(f, ",%s_setpoint_deg", m->joints[m->steering.joint].name);
  static const char *const cols[] = {"fz_N", "fx_N", "fy_N", "slip", "slip_angle_deg", "deflection_m",
                                     "area_superellipse_m2", "area_elements_m2", "pressure_Pa", "omega_radps"};
  for (int i = 0; i < m->nwheels; i++)
    for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++) fprintf(f, ",%s_%s", m->wheels[i].name, cols[c]);
  fprintf(f, ",sum_fz_N,sum_vertical_N,energy_J,clearance_m\n");
}

static void csv_row(FILE *f, const sim *s, const run_angle_stats *a, double clearance) {
  const mc_machine *m = sim_machine(s);
  double pos[3], rpy[3];
  sim_pose(s, pos, rpy);
  fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f", sim_time(s), sim_distance(s), sim_speed(s),
          pos[0], pos[1], pos[2], rpy[0] * DEG, rpy[1] * DEG, rpy[2] * DEG);
  for (int k = 0; k < a->njoint; k++) fprintf(f, ",%.5f", sim_joint_angle(s, a->joint[k], a->axis[k]) * DEG);
  if (m->steering.present) fprintf(f, ",%.5f", sim_steer_setpoint(s) * DEG);
  double sum = 0, vertical = 0;
  for (int i = 0; i < m->nwheels; i++) {
    sim_wheel_out w;
    sim_wheel(s, i, &w);
    sum += w.fz, vertical += w.fz_world;
    fprintf(f, ",%.3f,%.3f,%.3f,%.6f,%.5f,%.6f,%.6f,%.6f,%.1f,%.5f", w.fz, w.fx, w.fy, w.slip,
            w.slip_angle * DEG, w.deflection, w.area_superellipse, w.area_elements, w.pressure, w.omega);
  }
  fprintf(f, ",%.3f,%.3f,%.3f,%.5f\n", sum, vertical, sim_energy(s), clearance);
}

static int keep_row(run_result *r, const sim *s) {
  if (r->nrows == r->cap) {
    size_t cap = r->cap ? 2 * r->cap : 1024;
    double *d = realloc(r->row_distance, cap * sizeof *d);
    if (!d) return -1;
    r->row_distance = d;
    double *t = realloc(r->row_time, cap * sizeof *t);
    if (!t) return -1;
    r->row_time = t;
    for (int k = 0; k < r->angles.njoint; k++) {
      double *p = realloc(r->row_angle[k], cap * sizeof *p);
      if (!p) return -1;
      r->row_angle[k] = p;
    }
    r->cap = cap;
  }
  r->row_time[r->nrows] = sim_time(s);
  r->row_distance[r->nrows] = sim_distance(s);
  for (int k = 0; k < r->angles.njoint; k++)
    r->row_angle[k][r->nrows] = sim_joint_angle(s, r->angles.joint[k], r->angles.axis[k]) * DEG;
  r->nrows++;
  return 0;
}

/* Wheel i's centre, when it has moved RUN_TRACK_STEP from the last point. */
static void keep_track(run_result *r, const sim *s, int i) {
  double c[3];
  sim_wheel_centre(s, i, c);
  size_t n = r->ntrack[i];
  if (n > 0 && hypot(c[0] - r->track[i][2 * n - 2], c[1] - r->track[i][2 * n - 1]) < RUN_TRACK_STEP)
    return;
  if (n == r->track_cap[i]) {
    size_t cap = n ? 2 * n : 256;
    double *t = realloc(r->track[i], 2 * cap * sizeof *t);
    if (!t) return; /* the rut statistics then stop short; never wrong */
    r->track[i] = t, r->track_cap[i] = cap;
  }
  r->track[i][2 * n] = c[0], r->track[i][2 * n + 1] = c[1];
  r->ntrack[i] = n + 1;
}

static void gather(run_result *r, const sim *s) {
  int n = sim_wheel_count(s);
  for (int i = 0; i < n; i++) {
    sim_wheel_out w;
    sim_wheel(s, i, &w);
    if (sim_soil(s)) {
      keep_track(r, s, i);
      skog_soil_tyre_info in = SKOG_SOIL_TYRE_INFO_INIT;
      if (sim_soil_info(s, i, &in) == SKOG_OK && in.sinkage > r->sinkage_max[i])
        r->sinkage_max[i] = in.sinkage;
    }
    run_wheel_stats *st = &r->wheel[i];
    if (w.fz > st->peak_fz) st->peak_fz = w.fz;
    if (fabs(w.fx) > st->peak_fx) st->peak_fx = fabs(w.fx);
    if (fabs(w.fy) > st->peak_fy) st->peak_fy = fabs(w.fy);
    st->sum_fz += w.fz, st->sum_fx += w.fx;
    st->n++;
    if (w.in_contact) {
      st->sum_pressure += w.pressure, st->sum_area += w.area_elements, st->sum_slip += w.slip;
      st->n_contact++;
    }
  }
  for (int k = 0; k < r->angles.njoint; k++) {
    double v = sim_joint_angle(s, r->angles.joint[k], r->angles.axis[k]) * DEG;
    if (v < r->angles.min[k]) r->angles.min[k] = v;
    if (v > r->angles.max[k]) r->angles.max[k] = v;
  }
}

static double wall(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int run_simulation(sim *s, const run_options *o, run_result *r, skog_error *err) {
  memset(r, 0, sizeof *r);
  angles_setup(s, &r->angles);
  r->min_clearance = 1e300;
  const sim_config *cfg = &s->cfg;
  /* The machine starts at rest (sim_start.c): the statistics exclude
   * nothing, and agree with skog-log stats over the run's log. */
  r->stats_from = 0;
  double tmax = o->time_limit;
  if (tmax <= 0 && o->distance_limit <= 0) {
    if (cfg->speed == 0) {
      tmax = 10; /* parked with no limit: ten seconds */
    } else {
      const skog_grid_desc *g = &s->grid;
      double len = hypot((double)(g->nx - 1) * g->dx, (double)(g->ny - 1) * g->dy);
      tmax = cfg->settle + 2 * len / fabs(cfg->speed) + 10; /* the edge stops it first */
    }
  }
  long every = lround(o->csv_interval / cfg->dt);
  if (every < 1) every = 1;
  outfile csv = {0};
  if (o->csv_path) {
    if (outfile_open(&csv, o->csv_path)) {
      if (err) err->code = SKOG_EIO, snprintf(err->message, sizeof err->message, "%s", outset_error());
      return SKOG_EIO;
    }
    csv_header(csv.f, s, &r->angles);
  }
  sim_publish *pub = NULL;
  if (o->lcm_url && sim_publish_open(o->lcm_url, s, &pub, err)) {
    if (csv.f) outfile_abandon(&csv);
    return err ? err->code : SKOG_EIO;
  }
  for (int i = 0; i < sim_wheel_count(s); i++) {
    sim_wheel_out w;
    sim_wheel(s, i, &w); /* t = 0: what the start left (zero when dropped) */
    r->start_sum_fz += w.fz, r->start_sum_vertical += w.fz_world;
    r->start_sum_vertical_normal += w.fz_world_normal;
    r->start_sum_vertical_friction += w.fz_world_friction;
    if (w.slope > r->start_max_slope) r->start_max_slope = w.slope;
  }
  if (csv.f) csv_row(csv.f, s, &r->angles, sim_clearance(s));
  if (keep_row(r, s)) {
    if (csv.f) outfile_abandon(&csv);
    sim_publish_close(pub, 0, NULL);
    if (err) err->code = SKOG_ENOMEM, snprintf(err->message, sizeof err->message, "out of memory");
    return SKOG_ENOMEM;
  }
  double w0 = wall(), next_progress = 1;
  int rc = SKOG_OK;
  r->stop_reason = "time limit";
  for (;;) {
    rc = sim_step(s, err);
    if (!rc) rc = sim_publish_step(pub, s, err);
    if (rc) break;
    double t = sim_time(s);
    int row = s->steps % every == 0;
    if (t >= r->stats_from - 0.5 * cfg->dt) {
      gather(r, s);
      if (row || s->steps % 10 == 0) {
        double c = sim_clearance(s);
        if (c < r->min_clearance) r->min_clearance = c;
      }
    }
    if (row) {
      if (csv.f) csv_row(csv.f, s, &r->angles, sim_clearance(s));
      if (keep_row(r, s)) {
        rc = SKOG_ENOMEM;
        if (err) err->code = rc, snprintf(err->message, sizeof err->message, "out of memory");
        break;
      }
    }
    if (o->progress && t >= next_progress) {
      fprintf(stderr, "\rskog-sim: %.0f s, %.1f m ", t, sim_distance(s));
      next_progress += 1;
    }
    if (tmax > 0 && t >= tmax - 0.5 * cfg->dt) break;
    if (o->distance_limit > 0 && fabs(sim_distance(s)) >= o->distance_limit) {
      r->stop_reason = "distance reached";
      break;
    }
    if (sim_at_edge(s)) {
      r->stop_reason = "the track's edge";
      break;
    }
  }
  if (o->progress) fprintf(stderr, "\r%40s\r", "");
  int prc = sim_publish_close(pub, rc == SKOG_OK, err);
  if (!rc) rc = prc;
  r->wall_seconds = wall() - w0;
  r->t_end = sim_time(s);
  r->distance_end = sim_distance(s);
  for (int i = 0; i < sim_wheel_count(s); i++) {
    sim_wheel_out w;
    sim_wheel(s, i, &w);
    r->final_sum_fz += w.fz;
  }
  if (r->min_clearance == 1e300) r->min_clearance = sim_clearance(s);
  if (csv.f) {
    if (rc) {
      outfile_abandon(&csv);
    } else if (outfile_close(&csv)) {
      rc = SKOG_EIO;
      if (err) err->code = rc, snprintf(err->message, sizeof err->message, "%s: cannot write: %s",
                                        o->csv_path, strerror(errno));
    }
  }
  return rc;
}

void run_result_free(run_result *r) {
  for (int k = 0; k < MC_MAX_WHEELS; k++) free(r->track[k]), r->track[k] = NULL, r->ntrack[k] = 0;
  free(r->row_distance);
  free(r->row_time);
  for (int k = 0; k < RUN_MAX_ANGLES; k++) free(r->row_angle[k]);
  memset(r, 0, sizeof *r);
}

void run_rut_under(const sim *s, const run_result *r, int wheel, double *mean, double *max) {
  double sum = 0, top = 0;
  size_t n = 0;
  for (size_t k = 0; k < r->ntrack[wheel]; k++) {
    double p;
    if (skog_soil_sinkage(sim_soil(s), r->track[wheel][2 * k], r->track[wheel][2 * k + 1], &p,
                          NULL) != SKOG_OK)
      continue;
    sum += p, n++;
    if (p > top) top = p;
  }
  *mean = n ? sum / (double)n : 0;
  *max = top;
}

void run_rut_profile(FILE *f, const sim *s, const run_result *r) {
  const mc_machine *m = sim_machine(s);
  fprintf(f, "wheel,x_m,y_m,rut_m\n");
  for (int i = 0; i < m->nwheels; i++)
    for (size_t k = 0; k < r->ntrack[i]; k++) {
      double x = r->track[i][2 * k], y = r->track[i][2 * k + 1], p = 0;
      skog_soil_sinkage(sim_soil(s), x, y, &p, NULL);
      fprintf(f, "%s,%.4f,%.4f,%.6f\n", m->wheels[i].name, x, y, p);
    }
}
