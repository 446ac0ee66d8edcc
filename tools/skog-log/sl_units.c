/* Units of the skog types' fields, for plot axes: what the comments of
 * the .lcm files of lcmtypes/ say, in one table (those comments are not in lcm-gen's
 * type information). A field not listed has no unit to show. */
#include <string.h>

#include "sl_cmd.h"

typedef struct {
  const char *field, *unit;
} sl_unit;

static const sl_unit units[] = {
    {"utime", "us"}, {"wall_utime", "us"}, {"distance", "m"}, {"dt", "s"},
    {"tyre_rate", "Hz"}, {"state_rate", "Hz"}, {"element_rate", "Hz"},
    /* skog.tyre_forces_t */
    {"force_x", "N"}, {"force_y", "N"}, {"force_z", "N"}, {"moment_x", "N m"}, {"moment_y", "N m"},
    {"moment_z", "N m"}, {"fx", "N"}, {"fy", "N"}, {"fz", "N"}, {"mx", "N m"}, {"my", "N m"},
    {"mz", "N m"}, {"slip_ratio", "-"}, {"slip_angle", "rad"}, {"deflection", "m"},
    {"rolling_radius", "m"}, {"area_superellipse", "m^2"}, {"area_elements", "m^2"},
    {"mean_pressure", "Pa"}, {"contact_x", "m"}, {"contact_y", "m"}, {"contact_z", "m"},
    {"normal_x", "-"}, {"normal_y", "-"}, {"normal_z", "-"}, {"elements_in_contact", "-"},
    /* skog.machine_state_t */
    {"speed", "m/s"}, {"position", "m"}, {"velocity", "m/s"}, {"rpy", "rad"},
    {"angular_velocity", "rad/s"}, {"articulation_yaw", "rad"}, {"articulation_roll", "rad"},
    {"bogie_pitch", "rad"}, {"wheel_speed", "rad/s"},
    /* skog.tyre_elements_t */
    {"theta", "rad"}, {"force", "N"}, {"pressure", "Pa"}, {"tip_x", "m"}, {"tip_y", "m"},
    {"tip_z", "m"},
    /* skog.soil_state_t */
    {"sinkage", "m"}, {"compaction_resistance", "N"}, {"compaction_work", "J"}, {"rut_depth", "m"},
    {"elements_on_soil", "-"}, {"rut_depth_max", "m"}, {"work_total", "J"}, {"nodes_touched", "-"},
};

const char *sl_field_unit(const char *field) {
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    if (strcmp(units[i].field, field) == 0) return units[i].unit;
  return NULL;
}
