/* libFuzzer target: the machine file parser of skog-sim
 * (tools/skog-sim/machine.c, docs/formats/machine.md), and the merging of
 * what it accepts into bodies.
 *
 * Any bytes: never a crash, a leak or undefined behaviour. A failure
 * returns a negative code equal to the error's, a one-line message that
 * names the file, and a zeroed machine. A success is a machine whose every
 * body (fixed parts merged, wheels, and a payload when it takes one) has a
 * positive mass and a physical inertia, since ODE would assert on any
 * other. The parser is plain C without ODE, so it is included here. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/skog-sim/machine.c"
#include "../../tools/skog-sim/machine_bodies.c"

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "fuzz_machine: %s\n", what);
    abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static mc_machine m;
  static mc_assembly a;
  skog_error err = {0, ""};
  int rc = mc_parse((const char *)data, size, "fuzz.machine", &m, &err);
  if (rc != SKOG_OK) {
    check(rc < 0 && err.code == rc, "error code differs from the return value");
    check(strncmp(err.message, "fuzz.machine", 12) == 0, "message does not name the file");
    check(strchr(err.message, '\n') == NULL, "message is not one line");
    check(m.nparts == 0 && m.nwheels == 0 && m.njoints == 0, "a failure left a machine");
    return 0;
  }
  check(m.nparts > 0 && m.nwheels > 0, "success without parts or wheels");
  double payload = m.payload.present ? m.payload.max_mass * 0.5 : 0;
  check(mc_assemble(&m, payload, &a, &err) == SKOG_OK, "a parsed machine does not assemble");
  check(a.nbodies >= 1 + m.nwheels && a.nbodies <= m.nparts + m.nwheels, "bodies: at least one group and the wheels");
  for (int b = 0; b < a.nbodies; b++) {
    check(a.bodies[b].mass > 0 && isfinite(a.bodies[b].mass), "a body without mass");
    check(mc_inertia_physical(a.bodies[b].inertia, 1e-6), "a body with an unphysical inertia");
  }
  for (int j = 0; j < m.njoints; j++)
    if (m.joints[j].type != MC_JOINT_FIXED)
      check(mc_joint_body(&m, &a, j, 0) != mc_joint_body(&m, &a, j, 1), "a joint within one body");
  return 0;
}
