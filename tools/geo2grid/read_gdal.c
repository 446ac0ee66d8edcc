/* Rasters through GDAL (libgdal): any single-band elevation model GDAL
 * reads (GeoTIFF, ESRI ASCII, ERDAS, SRTM .hgt, VRT...). The pixels are
 * the nodes, at their centres, x = gt0 + (i + 1/2) gt1, y = gt3 + (j + 1/2)
 * gt5, north-up rasters only (no rotation terms); the band's nodata value
 * (and NaN) leaves a hole, and every cell between four present pixels two
 * triangles, so nodata is outside the survey. The CRS, as WKT, is handed
 * back for the provenance and for --geotiff. GDAL's own messages are
 * caught so that a failure is one line. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "g2g_read.h"

/* GDAL's last error message, first line, for the one-line report. */
typedef struct {
  char text[256];
} gdal_msg;

static void CPL_STDCALL catch_message(CPLErr level, CPLErrorNum num, const char *msg) {
  (void)num;
  gdal_msg *m = CPLGetErrorHandlerUserData();
  if (m && level >= CE_Failure && msg && !m->text[0]) {
    size_t n = strcspn(msg, "\r\n");
    snprintf(m->text, sizeof m->text, "%.*s", (int)(n > 200 ? 200 : n), msg);
  }
}

static int once;

int g2g_read_gdal(const char *path, g2g_mesh *out, char **crs, g2g_diag *d) {
  if (!once) {
    GDALAllRegister();
    once = 1;
  }
  *crs = NULL;
  gdal_msg msg = {{0}};
  CPLPushErrorHandlerEx(catch_message, &msg);
  int rc = -1;
  double *z = NULL;
  uint32_t *idx = NULL;
  GDALDatasetH ds = GDALOpen(path, GA_ReadOnly);
  if (!ds) {
    g2g_fail(d, "%s: GDAL cannot read it: %s", path, msg.text[0] ? msg.text : "unknown format");
    goto done;
  }
  int bands = GDALGetRasterCount(ds);
  if (bands != 1) {
    g2g_fail(d, "%s: %d bands: an elevation model has one", path, bands);
    goto done;
  }
  size_t nx = (size_t)GDALGetRasterXSize(ds), ny = (size_t)GDALGetRasterYSize(ds);
  if (nx < 2 || ny < 2 || nx > (1u << 28) / ny) {
    g2g_fail(d, "%s: a raster of %zu x %zu pixels (2 x 2 up to 2^28)", path, nx, ny);
    goto done;
  }
  double gt[6];
  if (GDALGetGeoTransform(ds, gt) != CE_None) {
    g2g_fail(d, "%s: no georeferencing (geotransform)", path);
    goto done;
  }
  if (gt[2] != 0 || gt[4] != 0 || !(gt[1] > 0) || !(gt[5] != 0) || !isfinite(gt[0]) ||
      !isfinite(gt[3])) {
    g2g_fail(d, "%s: geotransform %g %g %g %g %g %g: only north-up rasters are read", path, gt[0],
             gt[1], gt[2], gt[3], gt[4], gt[5]);
    goto done;
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  int has_nodata = 0;
  double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  z = malloc(nx * ny * sizeof *z);
  idx = malloc(nx * ny * sizeof *idx);
  if (!z || !idx) {
    g2g_fail(d, "%s: out of memory for %zu x %zu pixels", path, nx, ny);
    goto done;
  }
  if (GDALRasterIO(band, GF_Read, 0, 0, (int)nx, (int)ny, z, (int)nx, (int)ny, GDT_Float64, 0, 0) !=
      CE_None) {
    g2g_fail(d, "%s: GDAL could not read the band: %s", path, msg.text[0] ? msg.text : "error");
    goto done;
  }
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      size_t k = j * nx + i;
      double v = z[k];
      idx[k] = UINT32_MAX;
      if (!isfinite(v) || (has_nodata && v == nodata)) continue;
      idx[k] = (uint32_t)out->npts;
      double x = gt[0] + ((double)i + 0.5) * gt[1], y = gt[3] + ((double)j + 0.5) * gt[5];
      char pixel[4200];
      snprintf(pixel, sizeof pixel, "%s: pixel (%zu, %zu)", path, i, j);
      if (g2g_check_point(d, pixel, 0, x, y, v, -1)) goto done;
      if (g2g_mesh_add_point(out, x, y, v, -1)) {
        g2g_fail(d, "%s: out of memory", path);
        goto done;
      }
    }
  for (size_t j = 0; j + 1 < ny; j++)
    for (size_t i = 0; i + 1 < nx; i++) {
      uint32_t a = idx[j * nx + i], b = idx[j * nx + i + 1], c = idx[(j + 1) * nx + i + 1],
               e = idx[(j + 1) * nx + i];
      int bad = 0;
      if (a != UINT32_MAX && b != UINT32_MAX && c != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, c, -1);
      else if (b != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, b, c, e, -1);
      if (a != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, c, e, -1);
      else if (a != UINT32_MAX && b != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, e, -1);
      if (bad) {
        g2g_fail(d, "%s: out of memory", path);
        goto done;
      }
    }
  if (!out->ntri) {
    g2g_fail(d, "%s: no cell has four pixels with data", path);
    goto done;
  }
  const char *wkt = GDALGetProjectionRef(ds);
  if (wkt && *wkt) *crs = strdup(wkt);
  rc = 0;
done:
  if (ds) GDALClose(ds);
  CPLPopErrorHandler();
  free(z);
  free(idx);
  return rc;
}

int g2g_read_gdal_memory(const char *name, const void *data, size_t len, g2g_mesh *out,
                         char **crs, g2g_diag *d) {
  char path[64];
  static unsigned serial;
  snprintf(path, sizeof path, "/vsimem/g2g_%u_%s", serial++, strrchr(name, '.') ? strrchr(name, '.') : "");
  VSILFILE *f = VSIFileFromMemBuffer(path, (GByte *)data, (vsi_l_offset)len, FALSE);
  if (!f) return g2g_fail(d, "%s: out of memory", name);
  VSIFCloseL(f);
  int rc = g2g_read_gdal(path, out, crs, d);
  VSIUnlink(path);
  return rc;
}
