/* geo2grid's readers. Each parses a whole file held in memory (so that a
 * fuzz target can call it), appends to a survey, and on failure returns -1
 * with one line in d->error: "NAME:LINE: label/field: what is wrong". */
#ifndef G2G_READ_H
#define G2G_READ_H

#include <stddef.h>

#include "g2g.h"
#include "g2g_names.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Angle and distance units of Geodimeter label 23 (digits 4 and 3). */
enum { G2G_ANGLE_GON = 1, G2G_ANGLE_DMS = 2, G2G_ANGLE_DEG = 3, G2G_ANGLE_MIL = 4 };
enum { G2G_DIST_M = 1, G2G_DIST_FT = 2 };

/* A point code (Geodimeter 4=) and the friction it stands for. */
typedef struct {
  char code[32];
  double mu;
} g2g_friction_code;

typedef struct {
  int angle_unit; /* G2G_ANGLE_*, overriding label 23; 0: label 23, else gon */
  int dist_unit;  /* G2G_DIST_*, overriding label 23; 0: label 23, else metres */
  const g2g_friction_code *codes;
  size_t ncodes;
  int with_stations; /* stations and reference objects with coordinates are terrain points too */
} g2g_geodimeter_opts;

/* Geodimeter job or area file. Points it defines are added to names (and
 * looked up there for stations and reference objects that a block does not
 * give coordinates for); a point already in the survey is warned about and
 * the first one kept. */
int g2g_read_geodimeter(const char *name, const char *data, size_t len,
                        const g2g_geodimeter_opts *opts, g2g_names *names, g2g_mesh *out,
                        g2g_diag *d);

/* Plain text: x y z [mu] per line, separated by blanks, commas or
 * semicolons; '#' starts a comment; an optional header names the columns. */
int g2g_read_xyz(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d);

/* ADAMS 3D road (TeimOrbit blocks: [MODEL] METHOD = '3D', [NODES],
 * [ELEMENTS] with friction in the fourth column). */
int g2g_read_adams(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d);

/* Wavefront OBJ: v and f lines (polygons are fanned into triangles).
 * up_y: the file's up axis is y (x, -z, y become easting, northing, up). */
int g2g_read_obj(const char *name, const char *data, size_t len, int up_y, g2g_mesh *out,
                 g2g_diag *d);

/* OpenCRG text (LRFI or LDFI) with a straight reference line: every node
 * becomes a point and every cell two triangles. */
int g2g_read_crg(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d);

/* A single-band raster through GDAL (GeoTIFF, ESRI ASCII, ...): pixel
 * centres as points, nodata and NaN as holes, two triangles a cell
 * between pixels with data. *crs: the raster's CRS as WKT (malloc'd), or
 * NULL when it has none. */
int g2g_read_gdal(const char *path, g2g_mesh *out, char **crs, g2g_diag *d);
/* The same from bytes in memory (through GDAL's /vsimem/; for the fuzz
 * target); name's extension is kept, for the drivers that look at it. */
int g2g_read_gdal_memory(const char *name, const void *data, size_t len, g2g_mesh *out,
                         char **crs, g2g_diag *d);

#ifdef __cplusplus
}
#endif
#endif
