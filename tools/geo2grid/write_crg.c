/* The grid as OpenCRG, in any of its four data formats, with one header
 * for all: a straight reference line along the grid's x through a middle
 * row of nodes, u = x, v = y - y_ref (to the left), long sections from
 * right (smallest v) to left. Heights only: OpenCRG keeps friction apart.
 *   LDFI  20-character doubles (%20.13E), four to an 80-character record
 *   LRFI  10-character reals (%10.4E is 10 characters), eight a record
 *   KDBI  big-endian float64, KRBI big-endian float32, rows one after
 *         another, the last 80-byte record padded with NaN
 * each text row starting a new record. read_crg.c reads all four. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "g2g_write.h"

static const char *crg_format_names[] = {"LDFI", "LRFI", "KDBI", "KRBI"};

int g2g_crg_format(const char *name) {
  for (int k = 0; k < 4; k++)
    if (!strcmp(name, crg_format_names[k])) return k;
  return -1;
}

/* value as big-endian IEEE 754 of 8 or 4 bytes. */
static void put_big_endian(FILE *f, double value, int dbl) {
  unsigned char b[8];
  if (dbl) {
    uint64_t u;
    memcpy(&u, &value, sizeof u);
    for (int k = 7; k >= 0; k--, u >>= 8) b[k] = (unsigned char)(u & 0xff);
    fwrite(b, 1, 8, f);
  } else {
    float v = (float)value;
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    for (int k = 3; k >= 0; k--, u >>= 8) b[k] = (unsigned char)(u & 0xff);
    fwrite(b, 1, 4, f);
  }
}

int g2g_write_crg(FILE *f, const g2g_result *r, const char *title, int format) {
  const g2g_grid *g = &r->grid;
  size_t jref = (g->ny - 1) / 2;
  double yref = r->y0 + (double)jref * g->dy;
  double u0 = r->x0, u1 = r->x0 + (double)(g->nx - 1) * g->dx;
  double vr = -(double)jref * g->dy, vl = (double)(g->ny - 1 - jref) * g->dy;
  fprintf(f, "$CT\n%s\nwritten by geo2grid: %zu x %zu nodes at %g m\n", title, g->nx, g->ny,
          g->dx);
  fprintf(f,
          "$ROAD_CRG\n"
          "REFERENCE_LINE_START_U   = %.17g\nREFERENCE_LINE_END_U     = %.17g\n"
          "REFERENCE_LINE_START_X   = %.17g\nREFERENCE_LINE_START_Y   = %.17g\n"
          "REFERENCE_LINE_END_X     = %.17g\nREFERENCE_LINE_END_Y     = %.17g\n"
          "REFERENCE_LINE_START_PHI = 0\nREFERENCE_LINE_END_PHI   = 0\n"
          "REFERENCE_LINE_INCREMENT = %.17g\n"
          "LONG_SECTION_V_RIGHT     = %.17g\nLONG_SECTION_V_LEFT      = %.17g\n"
          "LONG_SECTION_V_INCREMENT = %.17g\n",
          u0, u1, u0, yref, u1, yref, g->dx, vr, vl, g->dy);
  fprintf(f, "$KD_Definition\n#:%s\nU:reference line u,m,%.17g,%.17g\n", crg_format_names[format],
          u0, g->dx);
  for (size_t j = 0; j < g->ny; j++) fprintf(f, "D:long section %zu,m\n", j + 1);
  fprintf(f, "$$$$$$$$$$$$$$$$$$20$$$$$$$$$$$$$$$$$$40$$$$$$$$$$$$$$$$$$60$$$$$$$$$$$$$$$$$$80\n");
  int text = format < 2, dbl = format == 0 || format == 2, per = dbl ? 4 : 8;
  for (size_t i = 0; i < g->nx; i++)
    for (size_t j = 0; j < g->ny; j++) {
      double z = g->z[j * g->nx + i];
      if (!text) {
        put_big_endian(f, z, dbl);
        continue;
      }
      /* Both are always their width: sign, digits, E+dd. */
      if (dbl) fprintf(f, "%20.13E", z);
      else fprintf(f, "%10.3E", z);
      if ((int)(j % (size_t)per) == per - 1 || j + 1 == g->ny) fputc('\n', f);
    }
  if (!text) { /* the last record padded with NaN */
    size_t bytes = g->nx * g->ny * (dbl ? 8u : 4u);
    for (; bytes % 80; bytes += dbl ? 8u : 4u) put_big_endian(f, NAN, dbl);
  }
  return 0;
}
