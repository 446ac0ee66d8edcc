/* geo2grid's outputs. Every file is written under a temporary name in its
 * own directory and renamed into place only when all outputs of the run
 * are complete, so that a failed run leaves no half-written file (and no
 * new file at all). */
#ifndef G2G_WRITE_H
#define G2G_WRITE_H

#include <stdio.h>

#include "g2g.h"
#include "g2g_pipeline.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  char *tmp; /* reserved in the run's output set (tools/shared/outset.h) */
} g2g_pending_file;

typedef struct {
  g2g_pending_file *files;
  size_t n;
} g2g_outputs;

/* A new temporary file for path (created empty); its name, or NULL. */
const char *g2g_out_reserve(g2g_outputs *o, const char *path, g2g_diag *d);
/* The same, opened for writing. */
FILE *g2g_out_open(g2g_outputs *o, const char *path, g2g_diag *d);
/* Closes a file from g2g_out_open, checking that every byte got out. */
int g2g_out_close(FILE *f, const char *path, g2g_diag *d);
/* Puts every output in place (outset_publish: -1 if one fails); or
 * removes them all. Both free o's lists. */
int g2g_out_commit(g2g_outputs *o, g2g_diag *d);
void g2g_out_abort(g2g_outputs *o);

/* The Skog grid file through libskog (skog_terrain_save). */
int g2g_write_grid(const char *tmp, const g2g_result *r, double mu_default, const char *provenance,
                   g2g_diag *d);
/* The triangulated survey as an ADAMS 3D road (ids from 1, friction per
 * triangle: its own, else the mean of its vertices', else mu_default). */
int g2g_write_adams(FILE *f, const g2g_result *r, double mu_default, const char *title);
/* The grid as OpenCRG, reference line along x through a middle row of
 * nodes, in format G2G_CRG_* (text LDFI or LRFI, binary KDBI or KRBI). */
enum { G2G_CRG_LDFI = 0, G2G_CRG_LRFI = 1, G2G_CRG_KDBI = 2, G2G_CRG_KRBI = 3 };
int g2g_write_crg(FILE *f, const g2g_result *r, const char *title, int format);
/* G2G_CRG_* of a format's name ("KRBI"), or -1. */
int g2g_crg_format(const char *name);
/* One layer (0 z, 1 dzdx, 2 dzdy, 3 mu) as an ESRI ASCII grid, node-centred
 * (xllcenter, yllcenter), rows from north to south. */
int g2g_write_esri(FILE *f, const g2g_result *r, int layer);
/* The heights as a GeoTIFF (GDAL) at tmp (path names it in messages),
 * nodes outside the survey as nodata, crs (WKT, may be NULL) as its CRS. */
#define G2G_GEOTIFF_NODATA -9999.0
int g2g_write_geotiff(const char *tmp, const char *path, const g2g_result *r, const char *crs,
                      g2g_diag *d);
/* A hillshade of the heights (light from the north-west, 45 degrees up)
 * as an 8-bit grey PNG, north (largest y) up. */
int g2g_write_png(FILE *f, const g2g_result *r);

#ifdef __cplusplus
}
#endif
#endif
