/* The FMU's variables, one table that fmi3Get/fmi3Set use and from which
 * fmu_describe writes modelDescription.xml, so the two cannot disagree.
 * Value references: 0 time, 1-15 parameters, 20-31 inputs, 40- outputs. */
#include <stdlib.h>
#include <string.h>

#include "fmu_instance.h"

#define F(m) offsetof(fmu, m)
#define PAR FMU_PARAMETER
#define IN FMU_INPUT
#define OUT FMU_OUTPUT

const fmu_variable fmu_variables[] = {
    {0, "time", FMU_FLOAT64, FMU_INDEPENDENT, F(time), NULL, "s", "simulation time"},
    {1, "tyreFile", FMU_STRING, PAR, F(tyre_file), "", NULL,
     "tyre property file (docs/formats/tyre.md); relative: first in the FMU's resources; "
     "empty: the library's default tyre"},
    {2, "terrainFile", FMU_STRING, PAR, F(terrain_file), "", NULL,
     "Skog grid file (docs/formats/grid.md), z up; relative: first in the FMU's resources; "
     "empty: the plane z = 0"},
    {3, "groundMu", FMU_FLOAT64, PAR, F(ground_mu), "0.8", NULL,
     "friction value of the plane when terrainFile is empty"},
    {4, "obstacleKind", FMU_INT32, PAR, F(obstacle_kind), "0", NULL,
     "one convex obstacle on the terrain: 0 none, 1 ellipsoid, 2 paraboloid stone, 3 cylinder "
     "stump, 4 capsule log, 5 box cleat (skog/terrain.h)"},
    {5, "obstacleCentre_x", FMU_FLOAT64, PAR, F(obstacle_centre[0]), "0", "m", NULL},
    {6, "obstacleCentre_y", FMU_FLOAT64, PAR, F(obstacle_centre[1]), "0", "m", NULL},
    {7, "obstacleCentre_z", FMU_FLOAT64, PAR, F(obstacle_centre[2]), "0", "m", NULL},
    {8, "obstacleRotation_w", FMU_FLOAT64, PAR, F(obstacle_rotation[0]), "1", NULL,
     "unit quaternion w, x, y, z"},
    {9, "obstacleRotation_x", FMU_FLOAT64, PAR, F(obstacle_rotation[1]), "0", NULL, NULL},
    {10, "obstacleRotation_y", FMU_FLOAT64, PAR, F(obstacle_rotation[2]), "0", NULL, NULL},
    {11, "obstacleRotation_z", FMU_FLOAT64, PAR, F(obstacle_rotation[3]), "0", NULL, NULL},
    {12, "obstacleSize_x", FMU_FLOAT64, PAR, F(obstacle_size[0]), "0", "m",
     "sizes in the obstacle's frame (skog/terrain.h)"},
    {13, "obstacleSize_y", FMU_FLOAT64, PAR, F(obstacle_size[1]), "0", "m", NULL},
    {14, "obstacleSize_z", FMU_FLOAT64, PAR, F(obstacle_size[2]), "0", "m", NULL},
    {15, "obstacleMu", FMU_FLOAT64, PAR, F(obstacle_mu), "0", NULL,
     "<= 0: the friction of the ground beneath"},
    {20, "centre_x", FMU_FLOAT64, IN, F(wheel.centre[0]), "0", "m", "wheel centre, world frame"},
    {21, "centre_y", FMU_FLOAT64, IN, F(wheel.centre[1]), "0", "m", NULL},
    {22, "centre_z", FMU_FLOAT64, IN, F(wheel.centre[2]), "1", "m", NULL},
    {23, "axis_x", FMU_FLOAT64, IN, F(wheel.axis[0]), "0", NULL,
     "unit spin axis to the wheel's left, world frame"},
    {24, "axis_y", FMU_FLOAT64, IN, F(wheel.axis[1]), "1", NULL, NULL},
    {25, "axis_z", FMU_FLOAT64, IN, F(wheel.axis[2]), "0", NULL, NULL},
    {26, "velocity_x", FMU_FLOAT64, IN, F(wheel.velocity[0]), "0", "m/s",
     "velocity of the wheel centre, world frame"},
    {27, "velocity_y", FMU_FLOAT64, IN, F(wheel.velocity[1]), "0", "m/s", NULL},
    {28, "velocity_z", FMU_FLOAT64, IN, F(wheel.velocity[2]), "0", "m/s", NULL},
    {29, "angularVelocity_x", FMU_FLOAT64, IN, F(wheel.angular_velocity[0]), "0", "rad/s",
     "angular velocity of the rim, world frame"},
    {30, "angularVelocity_y", FMU_FLOAT64, IN, F(wheel.angular_velocity[1]), "0", "rad/s", NULL},
    {31, "angularVelocity_z", FMU_FLOAT64, IN, F(wheel.angular_velocity[2]), "0", "rad/s", NULL},
    {40, "force_x", FMU_FLOAT64, OUT, F(out.force[0]), NULL, "N",
     "force on the wheel centre, world frame"},
    {41, "force_y", FMU_FLOAT64, OUT, F(out.force[1]), NULL, "N", NULL},
    {42, "force_z", FMU_FLOAT64, OUT, F(out.force[2]), NULL, "N", NULL},
    {43, "moment_x", FMU_FLOAT64, OUT, F(out.moment[0]), NULL, "N.m",
     "moment about the wheel centre, world frame"},
    {44, "moment_y", FMU_FLOAT64, OUT, F(out.moment[1]), NULL, "N.m", NULL},
    {45, "moment_z", FMU_FLOAT64, OUT, F(out.moment[2]), NULL, "N.m", NULL},
    {46, "Fx", FMU_FLOAT64, OUT, F(out.fx), NULL, "N", "longitudinal force, tyre frame (ISO 8855)"},
    {47, "Fy", FMU_FLOAT64, OUT, F(out.fy), NULL, "N", "lateral force, tyre frame"},
    {48, "Fz", FMU_FLOAT64, OUT, F(out.fz), NULL, "N", "vertical (normal) force, tyre frame"},
    {49, "Mx", FMU_FLOAT64, OUT, F(out.mx), NULL, "N.m", "overturning moment, tyre frame"},
    {50, "My", FMU_FLOAT64, OUT, F(out.my), NULL, "N.m", "rolling resistance moment, tyre frame"},
    {51, "Mz", FMU_FLOAT64, OUT, F(out.mz), NULL, "N.m", "aligning moment, tyre frame"},
    {52, "slipRatio", FMU_FLOAT64, OUT, F(out.slip_ratio), NULL, NULL, "longitudinal slip"},
    {53, "slipAngle", FMU_FLOAT64, OUT, F(out.slip_angle), NULL, "rad", "slip angle"},
    {54, "deflection", FMU_FLOAT64, OUT, F(out.deflection), NULL, "m", "tyre deflection"},
    {55, "contactArea", FMU_FLOAT64, OUT, F(out.area_elements), NULL, "m2",
     "contact area of the elements in contact"},
    {56, "contactAreaSuperellipse", FMU_FLOAT64, OUT, F(out.area_superellipse), NULL, "m2",
     "contact area by the super-ellipse (flat-ground formula)"},
    {57, "meanPressure", FMU_FLOAT64, OUT, F(out.mean_pressure), NULL, "Pa",
     "mean ground pressure"},
    {58, "elementsInContact", FMU_INT32, OUT, F(out.elements_in_contact), NULL, NULL,
     "number of elements touching the ground"},
    {59, "flags", FMU_INT32, OUT, F(out.flags), NULL, NULL,
     "1 contact, 2 outside the grid, 4 sliding (bits)"},
};
const size_t fmu_variable_count = sizeof fmu_variables / sizeof fmu_variables[0];

const fmu_variable *fmu_find_variable(unsigned vr) {
  for (size_t i = 0; i < fmu_variable_count; i++)
    if (fmu_variables[i].vr == vr) return &fmu_variables[i];
  return NULL;
}

int fmu_set_start_values(fmu *f) {
  for (size_t i = 0; i < fmu_variable_count; i++) {
    const fmu_variable *v = &fmu_variables[i];
    char *p = (char *)f + v->offset;
    if (!v->start) continue;
    if (v->type == FMU_FLOAT64) {
      *(double *)p = strtod(v->start, NULL);
    } else if (v->type == FMU_INT32) {
      *(int *)p = (int)strtol(v->start, NULL, 10);
    } else {
      char *s = strdup(v->start);
      if (!s) return -1;
      free(*(char **)p);
      *(char **)p = s;
    }
  }
  return 0;
}
