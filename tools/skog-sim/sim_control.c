/* The machine's controllers, applied before each step:
 *   speed     a ramped set point (max_acceleration) and a PI on the measured
 *             speed give one wheel speed for all eight; each wheel's hinge
 *             motor drives toward it with at most max_wheel_torque (the
 *             hydrostatic motors share one flow). Parked, or while the
 *             machine settles, the motors hold the wheels still with at
 *             most brake_torque.
 *   steering  the articulation set point follows the profile (or, with
 *             --follow-line, a driver who steers back to the start line)
 *             at no more than max_rate; the steering motor (on the
 *             articulation's first axis) drives toward it at gain x error,
 *             limited to max_rate and max_torque. The second axis (roll)
 *             is free.
 *   drawbar   an optional pull against the travel on the rear frame. */
#include <math.h>

#include "sim_internal.h"

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

static void speed_control(sim *s) {
  const mc_driveline *d = &s->machine.driveline;
  double dt = s->cfg.dt;
  int drive = !s->starting && s->cfg.speed != 0 && s->t >= s->cfg.settle;
  double omega = 0, fmax = d->brake_torque;
  if (drive) {
    double step = d->max_acceleration * dt;
    s->v_ref += clamp(s->cfg.speed - s->v_ref, -step, step);
    double e = s->v_ref - sim_speed(s);
    /* anti-windup: the integral alone may ask at most 0.5 m/s */
    double lim = d->speed_ki > 0 ? 0.5 / d->speed_ki : 0;
    s->v_int = clamp(s->v_int + e * dt, -lim, lim);
    double v_wheel = s->v_ref + d->speed_kp * e + d->speed_ki * s->v_int;
    omega = v_wheel / d->rolling_radius;
    fmax = d->max_wheel_torque;
  } else {
    s->v_ref = 0, s->v_int = 0;
  }
  for (int i = 0; i < s->machine.nwheels; i++) {
    dJointSetHingeParam(s->wheel_joint[i], dParamVel, omega);
    dJointSetHingeParam(s->wheel_joint[i], dParamFMax, fmax);
  }
}

/* The driver of --follow-line: an articulation angle from the front
 * frame's offset from the start line and its heading error. Gains: 0.3 rad
 * per metre of offset (full lock beyond 2.5 m) and 1 rad per rad of
 * heading, a calm driver at forwarder speeds. */
static double follow_line(const sim *s) {
  const dReal *p = dBodyGetPosition(s->body[0]);
  dVector3 x;
  dBodyVectorToWorld(s->body[0], 1, 0, 0, x);
  double hx = s->heading[0], hy = s->heading[1];
  double dx = p[0] - s->origin[0], dy = p[1] - s->origin[1];
  double offset = -hy * dx + hx * dy; /* to the left of the line: positive */
  double along = x[0] * hx + x[1] * hy, across = -x[0] * hy + x[1] * hx;
  double heading_error = atan2(across, along); /* turned left: positive */
  return -(0.3 * offset + 1.0 * heading_error);
}

static void steering_control(sim *s) {
  const mc_steering *st = &s->machine.steering;
  if (!st->present) return;
  double want = s->cfg.follow_line ? follow_line(s) : steer_at(&s->steer, s->distance);
  double target = clamp(want, -st->max_angle, st->max_angle);
  double step = st->max_rate * s->cfg.dt;
  s->steer_ref += clamp(target - s->steer_ref, -step, step);
  double angle = sim_joint_angle(s, st->joint, 0);
  double rate = clamp(st->gain * (s->steer_ref - angle), -st->max_rate, st->max_rate);
  /* the file's first axis is ODE's axis2 (sim_world.c) */
  dJointID u = s->joint[st->joint];
  dJointSetUniversalParam(u, dParamVel2, rate);
  dJointSetUniversalParam(u, dParamFMax2, st->max_torque);
}

static void drawbar(sim *s) {
  if (!(s->cfg.drawbar > 0)) return;
  dBodyID b = s->body[s->rear_body >= 0 ? s->rear_body : 0];
  dVector3 x;
  dBodyVectorToWorld(b, 1, 0, 0, x);
  double n = hypot(x[0], x[1]);
  if (n < 1e-9) return;
  double sgn = s->cfg.speed < 0 ? -1 : 1;
  dBodyAddForce(b, -sgn * s->cfg.drawbar * x[0] / n, -sgn * s->cfg.drawbar * x[1] / n, 0);
}

void sim_control_apply(sim *s) {
  speed_control(s);
  steering_control(s);
  drawbar(s);
}
