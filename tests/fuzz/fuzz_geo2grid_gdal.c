/* libFuzzer target: geo2grid's raster reader (GDAL through /vsimem/) on
 * arbitrary bytes, as a .tif (the checks are those of
 * fuzz_geo2grid_mesh.h). The reader is plain C and included whole; the
 * target links libgdal (tools/geo2grid/build.mk). */
#include <stddef.h>
#include <stdlib.h>

#include "../../tools/geo2grid/g2g_util.c"
#include "../../tools/geo2grid/read_gdal.c"

static int read_input(const char *data, size_t len, g2g_mesh *m, g2g_diag *d) {
  char *crs = NULL;
  int rc = g2g_read_gdal_memory("fuzz.tif", data, len, m, &crs, d);
  free(crs);
  return rc;
}

#include "fuzz_geo2grid_mesh.h"
