/* The grid's heights as a GeoTIFF through GDAL: one float64 band, a pixel
 * per node (pixel centres on the nodes, rows from north to south), the
 * nodes outside the survey as nodata (G2G_GEOTIFF_NODATA), and the CRS of
 * the input raster when the grid is in its frame. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <gdal.h>

#include "g2g_write.h"

static void CPL_STDCALL quiet_handler(CPLErr level, CPLErrorNum num, const char *msg) {
  (void)num;
  char *first = CPLGetErrorHandlerUserData();
  if (first && level >= CE_Failure && msg && !first[0]) snprintf(first, 200, "%.199s", msg);
}

int g2g_write_geotiff(const char *tmp, const char *path, const g2g_result *r, const char *crs,
                      g2g_diag *d) {
  GDALAllRegister();
  char msg[200] = "";
  CPLPushErrorHandlerEx(quiet_handler, msg);
  const g2g_grid *g = &r->grid;
  int rc = -1;
  double *row = malloc(g->nx * sizeof *row);
  GDALDriverH drv = GDALGetDriverByName("GTiff");
  GDALDatasetH ds = drv && row ? GDALCreate(drv, tmp, (int)g->nx, (int)g->ny, 1, GDT_Float64, NULL)
                               : NULL;
  if (!ds) {
    g2g_fail(d, "%s: GDAL cannot write it: %s", path, msg[0] ? msg : "no GTiff driver or memory");
    goto done;
  }
  double gt[6] = {r->x0 - 0.5 * g->dx, g->dx, 0, r->y0 + ((double)g->ny - 0.5) * g->dy, 0, -g->dy};
  GDALSetGeoTransform(ds, gt);
  if (crs && *crs) GDALSetProjection(ds, crs);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(band, G2G_GEOTIFF_NODATA);
  for (size_t j = 0; j < g->ny; j++) {
    size_t src = g->ny - 1 - j; /* north (largest y) first */
    for (size_t i = 0; i < g->nx; i++) {
      size_t k = src * g->nx + i;
      row[i] = g->owner[k] >= 0 ? g->z[k] : G2G_GEOTIFF_NODATA;
    }
    if (GDALRasterIO(band, GF_Write, 0, (int)j, (int)g->nx, 1, row, (int)g->nx, 1, GDT_Float64, 0,
                     0) != CE_None) {
      g2g_fail(d, "%s: GDAL could not write row %zu: %s", path, j, msg[0] ? msg : "error");
      goto done;
    }
  }
  rc = 0;
done:
  if (ds) {
    GDALClose(ds); /* flushes: a failure there is a failed write */
    if (!rc && msg[0]) rc = g2g_fail(d, "%s: GDAL: %s", path, msg);
  }
  CPLPopErrorHandler();
  free(row);
  return rc;
}
