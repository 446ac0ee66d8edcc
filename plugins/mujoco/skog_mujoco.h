/* The Skog tyre as a MuJoCo passive-force plug-in, "skog.tyre".
 *
 * Load libskog_mujoco.so with mj_loadPluginLibrary(path), or every plug-in
 * of its folder with mj_loadAllPluginLibraries(dir, NULL), before the
 * model is compiled. Then, in MJCF, one instance per wheel body:
 *
 *   <extension><plugin plugin="skog.tyre"/></extension>
 *   ...
 *   <body name="wheel_fl" pos="...">
 *     <joint type="hinge" axis="0 1 0"/>
 *     <geom type="cylinder" ... contype="0" conaffinity="0"/>
 *     <plugin plugin="skog.tyre">
 *       <config key="tyre" value="tyres/forestry_600_55_26.5_100kPa.tir"/>
 *       <config key="terrain" value="track5.grid"/>
 *       <config key="axis" value="0 1 0"/>
 *     </plugin>
 *   </body>
 *
 * Config (all optional):
 *   tyre     tyre property file; empty or absent: the library's default tyre
 *   terrain  Skog grid file (z up, world frame); absent: the plane z = 0
 *   mu       friction of that plane (default 0.8)
 *   axis     the spin axis in the body frame, to the wheel's left (default
 *            "0 1 0"); normalised
 * Relative file names are relative to the host's working directory.
 *
 * Each step (in mj_passive, before the constraint solver) the instance
 * reads its body's frame origin (the wheel centre), orientation and
 * velocity, steps the tyre once per distinct d->time by m->opt.timestep,
 * and applies the tyre's force and moment at the wheel centre to
 * qfrc_passive. Keep MuJoCo's own contacts off the wheel geoms
 * (contype="0" conaffinity="0"): the tyre is their contact. Integrators:
 * Euler, implicit and implicitfast; RK4 is refused (it evaluates forces at
 * intermediate times, which would step the tyre's states four times).
 *
 * Outputs: the plug-in's state, SKOG_MJ_NSTATE numbers per instance at
 * d->plugin_state + m->plugin_stateadr[instance], laid out as below
 * (skog_mujoco_output). Instance of a body: m->body_plugin[body].
 *
 * Errors: a bad config makes mj_makeData fail; the plug-in first reports
 * the reason through mju_warning, one line naming the instance, its body
 * and the key ("skog.tyre: body 'wheel': tyre: x.tir: cannot open ...").
 * A tyre step that fails (a non-finite state) applies no force, zeroes the
 * outputs and warns once per instance. */
#ifndef SKOG_MUJOCO_H
#define SKOG_MUJOCO_H

#define SKOG_MJ_PLUGIN_NAME "skog.tyre"

enum {
  SKOG_MJ_FORCE = 0,      /* [3] force on the wheel centre, world frame, N */
  SKOG_MJ_MOMENT = 3,     /* [3] moment about it, world frame, N m */
  SKOG_MJ_FX = 6,         /* tyre frame (ISO 8855): longitudinal, N */
  SKOG_MJ_FY = 7,         /* lateral, N */
  SKOG_MJ_FZ = 8,         /* vertical, N */
  SKOG_MJ_SLIP_RATIO = 9,
  SKOG_MJ_SLIP_ANGLE = 10, /* rad */
  SKOG_MJ_DEFLECTION = 11, /* m */
  SKOG_MJ_AREA = 12,       /* contact area of the elements, m^2 */
  SKOG_MJ_PRESSURE = 13,   /* mean ground pressure, Pa */
  SKOG_MJ_ELEMENTS = 14,   /* elements in contact */
  SKOG_MJ_FLAGS = 15,      /* SKOG_TYRE_CONTACT | _OUTSIDE | _SLIDING */
  SKOG_MJ_NSTATE = 16
};

/* The outputs of a plug-in instance (a pointer into d->plugin_state). */
#define skog_mujoco_output(m, d, instance) ((d)->plugin_state + (m)->plugin_stateadr[instance])

#endif /* SKOG_MUJOCO_H */
