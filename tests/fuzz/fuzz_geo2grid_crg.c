/* libFuzzer target: geo2grid's crg reader on arbitrary bytes (the checks
 * are those of fuzz_geo2grid_mesh.h). The reader is plain C and included
 * whole, so the target needs nothing but itself. */
#include <stddef.h>

#include "../../tools/geo2grid/g2g_util.c"
#include "../../tools/geo2grid/read_crg.c"

static int read_input(const char *data, size_t len, g2g_mesh *m, g2g_diag *d) {
  return g2g_read_crg("fuzz.crg", data, len, m, d);
}

#include "fuzz_geo2grid_mesh.h"
