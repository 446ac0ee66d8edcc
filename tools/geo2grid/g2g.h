/* geo2grid: the types its parts share (a survey as points and, when the
 * input is a mesh, triangles), the diagnostics that the readers fill, and
 * small helpers for growing arrays and parsing numbers.
 *
 * Coordinates are kept as the survey gave them until the frame is chosen:
 * x = easting, y = northing, z = elevation (Geodimeter labels 38, 37, 39),
 * metres. Everything here is plain C so that the fuzz targets can include
 * the readers directly. */
#ifndef G2G_H
#define G2G_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One surveyed point. mu < 0: no friction given for it. */
typedef struct {
  double x, y, z, mu;
} g2g_point;

/* A survey: points and, for mesh inputs (ADAMS, OBJ, grids), triangles
 * that index them with a friction per triangle (< 0: none given). */
typedef struct {
  g2g_point *pts;
  size_t npts, cap_pts;
  uint32_t (*tri)[3];
  double *tri_mu;
  size_t ntri, cap_tri;
} g2g_mesh;

/* Where messages go. The first error is kept in error[] as one line,
 * "FILE:LINE: label/field: what is wrong"; warnings are printed to stderr
 * (the first max_warnings of them, then a count) unless quiet. */
typedef struct {
  char error[512];
  int quiet;
  size_t warnings;
  size_t max_warnings; /* 0: the default, 20 */
} g2g_diag;

#if defined(__GNUC__)
#define G2G_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define G2G_PRINTF(a, b)
#endif

/* Stores the error (the first one only) and returns -1. */
int g2g_fail(g2g_diag *d, const char *fmt, ...) G2G_PRINTF(2, 3);
void g2g_warn(g2g_diag *d, const char *fmt, ...) G2G_PRINTF(2, 3);
/* Prints "N more warnings" when some were not shown. */
void g2g_warn_summary(g2g_diag *d);

void g2g_mesh_init(g2g_mesh *m);
void g2g_mesh_free(g2g_mesh *m);
int g2g_mesh_add_point(g2g_mesh *m, double x, double y, double z, double mu);
int g2g_mesh_add_tri(g2g_mesh *m, uint32_t a, uint32_t b, uint32_t c, double mu);

/* geo2grid's parallel passes: on as many threads as there are
 * processors, up to G2G_MAX_THREADS. g2g_on_threads runs fn(jobs + k size)
 * for k < n (n <= G2G_MAX_THREADS), k > 0 on threads of their own and 0
 * on this one, and returns when all are done; a job whose thread cannot be
 * started runs here. size 0: every thread the same job (a shared queue). */
#define G2G_MAX_THREADS 8
int g2g_thread_count(void);
void g2g_on_threads(void *(*fn)(void *), void *jobs, size_t size, int n);

/* How a large survey is cut into tiles of about tile_points points (the
 * whole survey's Delaunay in delaunay.c, the tiled pipeline in tiled.c):
 * the points' box, W x H, widened by a hair each side; tx x ty tiles of
 * tw x th, a little larger than the box and off its round numbers, so
 * that a regular survey's circumcentres do not fall on tile edges. */
typedef struct {
  double x0, y0, x1, y1; /* the widened box */
  double W, H;           /* the points' own extent */
  double tw, th;
  size_t tx, ty;
} g2g_tile_layout;
/* 0, or -1 when the points lie on a line (W or H not > 0). */
int g2g_tile_layout_of(const g2g_mesh *m, size_t tile_points, g2g_tile_layout *out);

/* The library's limits of a grid (a grid beyond them is refused when it
 * is built, too late to say where the value came from): metres from the
 * origin of x and y, height, friction. */
#define G2G_MAX_COORD 1e9
#define G2G_MAX_HEIGHT 1e6
#define G2G_MAX_MU 100.0
/* A point against those limits, at reading: 0, or -1 and d's error
 * "WHERE: x 1000000004 is outside -1e+09..1e+09 m (the grid's limit)",
 * WHERE being name:line, or name alone when line is 0. mu < 0: none. */
int g2g_check_point(g2g_diag *d, const char *name, size_t line, double x, double y, double z, double mu);
/* A friction value: 0, or -1 and "WHERE: mu: ..." as above. */
int g2g_check_mu(g2g_diag *d, const char *name, size_t line, double mu);

/* The whole file in memory, NUL-terminated (len excludes the NUL). */
int g2g_read_file(const char *path, char **data, size_t *len, g2g_diag *d);

/* A strict number: the whole token [s, s+n) is one finite decimal number.
 * Returns 0 on success, -1 otherwise. */
int g2g_parse_number(const char *s, size_t n, double *out);

/* Cuts the next line out of [*pos, end): returns its start and length
 * (LF or CRLF stripped), advances *pos; returns NULL at the end. */
const char *g2g_next_line(const char **pos, const char *end, size_t *len);

/* Case-insensitive comparison of a token with a NUL-terminated word. */
int g2g_token_is(const char *s, size_t n, const char *word);

/* Writes a printable, quoted, shortened copy of a token into buf (for
 * messages about bad input: never more than about 40 characters). */
const char *g2g_quote(char *buf, size_t size, const char *s, size_t n);

#ifdef __cplusplus
}
#endif
#endif
