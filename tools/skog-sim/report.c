/* The summary of a run: the machine, the ground and the run, then per
 * wheel the peak and mean tyre forces and the mean ground pressure, the
 * bogie and articulation angle ranges, and last the timing (the only part
 * that changes from run to run). One "key value" per line or a table with
 * a header line, so that scripts can read it with awk. */
#include <math.h>
#include <stdio.h>

#include "run.h"
#include "sim_internal.h"

void run_write_summary(FILE *f, const sim *s, const sim_config *cfg, const run_result *r) {
  const mc_machine *m = sim_machine(s);
  const mc_assembly *a = sim_assembly(s);
  double g = sim_gravity(s);
  fprintf(f, "skog-sim summary\n");
  fprintf(f, "machine             %s (%s)\n", m->name, cfg->machine_path);
  fprintf(f, "track               %s (%zu x %zu nodes, %.4g m x %.4g m cells)\n", cfg->track_path,
          s->grid.nx, s->grid.ny, s->grid.dx, s->grid.dy);
  fprintf(f, "contact             %s%s%s%s\n", sim_contact_name(cfg->contact),
          cfg->contact == SIM_CONTACT_SKOG ? " (" : "", sim_plugin_name(s),
          cfg->contact == SIM_CONTACT_SKOG ? ")" : "");
  fprintf(f, "bodies              %d (%d parts, %d fixed joints merged, %d wheels)\n", a->nbodies,
          m->nparts, a->nfixed, m->nwheels);
  fprintf(f, "payload_kg          %.1f\n", a->payload_mass);
  fprintf(f, "mass_kg             %.1f\n", a->total_mass);
  fprintf(f, "weight_N            %.1f\n", a->total_mass * g);
  fprintf(f, "start_m             %.3f %.3f %.3f (machine origin)\n", s->origin[0], s->origin[1], s->origin[2]);
  long start_steps;
  double start_speed;
  sim_start_info(s, &start_steps, &start_speed);
  if (start_steps)
    fprintf(f, "start               at rest: %ld steps of relaxation, then the fastest body at %.1e m/s\n",
            start_steps, start_speed);
  else
    fprintf(f, "start               %s %.3f m above the ground\n", cfg->contact == SIM_CONTACT_NONE ? "held" : "dropped",
            cfg->drop + 0.002);
  fprintf(f, "start_sum_fz_N      %.1f (tyre frames; world vertical %.1f)\n", r->start_sum_fz,
          r->start_sum_vertical);
  /* The vertical sum is the one that must equal the weight: each tyre's Fz
   * is normal to the ground under it, so on slopes it carries the weight
   * only with its cosine, and friction carries the rest. */
  fprintf(f, "start_vertical_N    %.1f = %.1f (each Fz times its slope's cosine) + %.1f (friction) "
             "%+.1f; steepest ground %.1f deg\n",
          r->start_sum_vertical, r->start_sum_vertical_normal, r->start_sum_vertical_friction,
          r->start_sum_vertical - r->start_sum_vertical_normal - r->start_sum_vertical_friction,
          r->start_max_slope * 180 / TOOL_PI);
  fprintf(f, "heading_deg         %.3f\n", s->cfg.heading * 180 / TOOL_PI);
  fprintf(f, "speed_mps           %.3f\n", cfg->speed);
  fprintf(f, "dt_s                %.6g\n", cfg->dt);
  fprintf(f, "time_s              %.3f\n", r->t_end);
  fprintf(f, "distance_m          %.3f\n", r->distance_end);
  fprintf(f, "stopped_by          %s\n", r->stop_reason);
  fprintf(f, "statistics_from_s   %.3f\n", r->stats_from);
  /* a run that ended braked measured the parked machine, not a drive */
  if (cfg->speed != 0 && r->t_end < cfg->settle)
    fprintf(f, "drive               none: the run ended at %.3f s, before --settle %.3f s; every figure below "
               "is of the machine braked at the start\n", r->t_end, cfg->settle);
  fprintf(f, "final_sum_fz_N      %.1f\n", r->final_sum_fz);
  fprintf(f, "min_clearance_m     %.3f\n", r->min_clearance);
  fprintf(f, "\n%-8s %10s %10s %10s %10s %10s %10s %10s %9s\n", "wheel", "peak_fz_N", "mean_fz_N",
          "peak_fx_N", "mean_fx_N", "peak_fy_N", "mean_kPa", "mean_m2", "mean_slip");
  double all_p = 0, all_fz = 0;
  long all_n = 0;
  for (int i = 0; i < m->nwheels; i++) {
    const run_wheel_stats *w = &r->wheel[i];
    double n = w->n ? (double)w->n : 1, nc = w->n_contact ? (double)w->n_contact : 1;
    fprintf(f, "%-8s %10.0f %10.0f %10.0f %10.0f %10.0f %10.1f %10.4f %9.4f\n", m->wheels[i].name,
            w->peak_fz, w->sum_fz / n, w->peak_fx, w->sum_fx / n, w->peak_fy,
            w->sum_pressure / nc / 1000, w->sum_area / nc, w->sum_slip / nc);
    all_p += w->sum_pressure, all_n += w->n_contact, all_fz += w->sum_fz / n;
  }
  fprintf(f, "sum_mean_fz_N       %.1f\n", all_fz);
  fprintf(f, "mean_pressure_kPa   %.2f\n", all_n ? all_p / (double)all_n / 1000 : 0);
  if (sim_soil(s)) {
    /* soft ground: the rut under each wheel's track, what each tyre sank,
     * and the work that sank the soil per metre rolled */
    skog_soil_stats st = SKOG_SOIL_STATS_INIT;
    skog_soil_stats_get(sim_soil(s), &st);
    fprintf(f, "\nsoil                %s\n", cfg->soil_path);
    fprintf(f, "%-8s %12s %11s %13s %12s %15s\n", "wheel", "rut_mean_m", "rut_max_m",
            "sinkage_max_m", "compaction_J", "compaction_R_N");
    double work = 0, dist = 0;
    for (int i = 0; i < m->nwheels; i++) {
      double mean, max;
      run_rut_under(s, r, i, &mean, &max);
      skog_soil_tyre_info in = SKOG_SOIL_TYRE_INFO_INIT;
      sim_soil_info(s, i, &in);
      fprintf(f, "%-8s %12.4f %11.4f %13.4f %12.1f %15.1f\n", m->wheels[i].name, mean, max,
              r->sinkage_max[i], in.compaction_work,
              in.distance > 0 ? in.compaction_work / in.distance : 0);
      work += in.compaction_work, dist += in.distance;
    }
    fprintf(f, "rut_depth_max_m     %.4f\n", st.rut_depth_max);
    fprintf(f, "compaction_work_J   %.1f\n", st.compaction_work);
    fprintf(f, "compaction_R_N      %.1f (all wheels, per metre each rolled)\n",
            dist > 0 ? work / dist * m->nwheels : 0);
    fprintf(f, "soil_nodes_touched  %zu (%zu bytes of state)\n", st.nodes_touched, st.state_bytes);
  }
  fprintf(f, "\n%-20s %9s %9s %9s\n", "angle", "min_deg", "max_deg", "range_deg");
  for (int k = 0; k < r->angles.njoint; k++) {
    double lo = r->angles.min[k], hi = r->angles.max[k];
    if (lo > hi) lo = hi = 0;
    fprintf(f, "%-20s %9.3f %9.3f %9.3f\n", r->angles.name[k], lo, hi, hi - lo);
  }
  double ty, od;
  long steps;
  sim_timing(s, &ty, &od, &steps);
  double ns = steps ? (double)steps : 1;
  fprintf(f, "\n# timing (differs from run to run)\n");
  fprintf(f, "steps               %ld\n", steps);
  fprintf(f, "wall_s              %.3f\n", r->wall_seconds);
  fprintf(f, "real_time_factor    %.2f\n", r->wall_seconds > 0 ? r->t_end / r->wall_seconds : 0);
  fprintf(f, "us_per_step_tyre    %.2f\n", 1e6 * ty / ns);
  fprintf(f, "us_per_step_ode     %.2f\n", 1e6 * od / ns);
  fprintf(f, "us_per_step_total   %.2f\n", 1e6 * r->wall_seconds / ns);
}
