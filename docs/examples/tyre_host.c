/* A plain-C host for the Skog tyre, no physics engine: one free-rolling
 * wheel carrying a quarter of a 12 t machine is pushed along the middle of
 * a track at 1 m/s. The host integrates the wheel's height and spin; the
 * tyre gives the forces. docs/embedding.md walks through it.
 *
 *   tyre_host TYRE.tir TRACK.grid     e.g. share/skog/tyres/..., share/skog/tracks/track5.grid
 *   tyre_host                         the default tyre on flat ground
 *
 * Prints the mean tyre forces and slip of the run, and their means. */
#include <skog/skog.h>

#include <stdio.h>

int main(int argc, char **argv) {
  const double g = 9.81, mass = 3000.0, spin_inertia = 55.0; /* kg, kg m^2 */
  const double speed = 1.0, dt = 0.001;                         /* m/s, s */
  skog_error err;
  skog_tyre_params *params = NULL;
  skog_terrain *ground = NULL;
  skog_tyre *tyre = NULL;

  int rc = argc > 1 ? skog_tyre_params_load(argv[1], &params, &err)
                    : skog_tyre_params_default(&params, &err);
  if (rc == SKOG_OK)
    rc = argc > 2 ? skog_terrain_load(argv[2], &ground, &err)
                  : skog_terrain_create_plane(0, 0, 0, 0.8, &ground, &err);
  if (rc == SKOG_OK) rc = skog_tyre_create(params, &tyre, &err);
  if (rc != SKOG_OK) {
    fprintf(stderr, "tyre_host: %s\n", err.message);
    return 1;
  }

  /* Where to drive: along x through the middle of the grid, 1.5 m in from
   * each end (the footprint must stay on the grid: skog_tyre_step flags
   * SKOG_TYRE_OUTSIDE otherwise); a plane is unbounded. */
  double x = 0, x_end = 20, y = 0;
  skog_grid_desc grid = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(ground, &grid) == SKOG_OK) {
    x = grid.x0 + 1.5;
    x_end = grid.x0 + (double)(grid.nx - 1) * grid.dx - 1.5;
    y = grid.y0 + 0.5 * (double)(grid.ny - 1) * grid.dy;
  }
  skog_terrain_point below;
  if (skog_terrain_sample(ground, x, y, &below) != SKOG_OK) {
    fprintf(stderr, "tyre_host: (%g, %g) is outside the terrain\n", x, y);
    return 1;
  }
  double r0 = 0;
  skog_tyre_params_get(params, "UNLOADED_RADIUS", &r0);

  /* The wheel: centre, spin axis (unit, to the wheel's LEFT: +y for a
   * wheel driving along +x), centre velocity, rim angular velocity.
   *
   * THE SPIN SIGN: rolling forward, the rim turns POSITIVELY about the
   * axis, angular_velocity = +(speed / rolling radius) * axis. With the
   * axis to the left, that is the right-hand rule: the top of the wheel
   * moves forward. The opposite sign is a wheel spinning backwards under a
   * forward-moving hub: slip about -0.85 and the full braking force. */
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  w.centre[0] = x;
  w.centre[1] = y;
  w.centre[2] = below.z + r0 - 0.02; /* a little into the ground: it settles */
  w.axis[0] = 0, w.axis[1] = 1, w.axis[2] = 0;
  w.velocity[0] = speed;
  double spin = speed / r0; /* rad/s about the axis */

  skog_tyre_output out = SKOG_TYRE_OUTPUT_INIT;
  double sum_fz = 0, sum_fx = 0, sum_slip = 0;
  long steps = 0, outside = 0;
  for (double t = 0; w.centre[0] < x_end; t += dt) {
    w.angular_velocity[0] = spin * w.axis[0];
    w.angular_velocity[1] = spin * w.axis[1];
    w.angular_velocity[2] = spin * w.axis[2];
    if (skog_tyre_step(tyre, ground, &w, dt, &out) != SKOG_OK) {
      fprintf(stderr, "tyre_host: the tyre step failed at t = %.3f s\n", t);
      return 1;
    }
    if (out.flags & SKOG_TYRE_OUTSIDE) outside++;
    /* Semi-implicit Euler: the wheel's height under the tyre's vertical
     * force and gravity, its spin under the tyre's moment about the axis
     * (no drive torque: free rolling); the hub is pushed at a constant
     * speed, as a machine's frame would carry it. */
    w.velocity[2] += (out.force[2] / mass - g) * dt;
    w.centre[2] += w.velocity[2] * dt;
    spin += dt * (out.moment[0] * w.axis[0] + out.moment[1] * w.axis[1] +
                  out.moment[2] * w.axis[2]) / spin_inertia;
    w.centre[0] += speed * dt;
    if (t >= 1.0) { /* after the first second, when the drop has settled */
      sum_fz += out.fz, sum_fx += out.fx, sum_slip += out.slip_ratio;
      steps++;
    }
  }
  if (steps == 0) {
    fprintf(stderr, "tyre_host: the track is too short\n");
    return 1;
  }
  printf("steps %ld  mean Fz %.0f N  weight %.0f N  mean Fx %.1f N  mean slip %.4f  "
         "outside %ld\n", steps, sum_fz / (double)steps, mass * g, sum_fx / (double)steps,
         sum_slip / (double)steps, outside);

  skog_tyre_free(tyre);
  skog_terrain_free(ground);
  skog_tyre_params_free(params);
  return 0;
}
