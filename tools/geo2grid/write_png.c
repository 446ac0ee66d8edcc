/* A hillshade preview as PNG, with no library: 8-bit grey, one IDAT
 * holding a zlib stream of stored (uncompressed) deflate blocks, CRC-32
 * per chunk and Adler-32 over the image data (RFC 1950, 1951, PNG 1.2).
 * Shade = the cosine between the surface normal and a light from the
 * north-west 45 degrees up, from the grid's own slopes. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_write.h"

static uint32_t crc_table(int n) {
  uint32_t c = (uint32_t)n;
  for (int k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  return c;
}

static uint32_t crc_update(const uint32_t *table, uint32_t crc, const unsigned char *p, size_t n) {
  for (size_t k = 0; k < n; k++) crc = table[(crc ^ p[k]) & 0xff] ^ (crc >> 8);
  return crc;
}

static void put32(unsigned char *p, uint32_t v) {
  p[0] = (unsigned char)(v >> 24);
  p[1] = (unsigned char)(v >> 16);
  p[2] = (unsigned char)(v >> 8);
  p[3] = (unsigned char)v;
}

static void chunk(FILE *f, const uint32_t *table, const char *type, const unsigned char *data,
                  size_t n) {
  unsigned char b[4];
  put32(b, (uint32_t)n);
  fwrite(b, 1, 4, f);
  fwrite(type, 1, 4, f);
  if (n) fwrite(data, 1, n, f);
  uint32_t crc = crc_update(table, 0xffffffffu, (const unsigned char *)type, 4);
  crc = crc_update(table, crc, data, n) ^ 0xffffffffu;
  put32(b, crc);
  fwrite(b, 1, 4, f);
}

int g2g_write_png(FILE *f, const g2g_result *r) {
  const g2g_grid *g = &r->grid;
  if (g->nx > 0x7fffffff || g->ny > 0x7fffffff) return -1;
  uint32_t table[256];
  for (int k = 0; k < 256; k++) table[k] = crc_table(k);
  size_t row = g->nx + 1, raw = row * g->ny; /* a filter byte (0: none) per row */
  size_t blocks = raw / 65535 + 1;
  size_t zlen = 2 + raw + 5 * blocks + 4;
  if (zlen > 0x7fffffff) return -1;
  unsigned char *z = malloc(zlen);
  if (!z) return -1;
  /* light direction: from the north-west (-x, +y), 45 degrees up */
  double lx = -0.5, ly = 0.5, lz = sqrt(0.5);
  size_t o = 0;
  z[o++] = 0x78; /* deflate, 32 KiB window */
  z[o++] = 0x01; /* no preset dictionary, fastest; 0x7801 % 31 == 0 */
  uint32_t a = 1, b = 0;
  size_t done = 0, j = 0, i = 0;
  while (done < raw || done == 0) {
    size_t n = raw - done < 65535 ? raw - done : 65535;
    z[o++] = done + n == raw ? 1 : 0; /* BFINAL, BTYPE 00 */
    z[o++] = (unsigned char)(n & 0xff);
    z[o++] = (unsigned char)(n >> 8);
    z[o++] = (unsigned char)(~n & 0xff);
    z[o++] = (unsigned char)((~n >> 8) & 0xff);
    for (size_t k = 0; k < n; k++) {
      unsigned char px;
      if (i == 0) {
        px = 0; /* the row's filter byte */
      } else {
        size_t node = (g->ny - 1 - j) * g->nx + (i - 1);
        double nx = -g->dzdx[node], ny = -g->dzdy[node], nz = 1;
        double s = (nx * lx + ny * ly + nz * lz) / sqrt(nx * nx + ny * ny + 1);
        px = (unsigned char)lround(255 * (s > 0 ? s : 0));
      }
      z[o++] = px;
      a = (a + px) % 65521;
      b = (b + a) % 65521;
      if (++i == row) i = 0, j++;
    }
    done += n;
    if (raw == 0) break;
  }
  put32(z + o, (b << 16) | a);
  o += 4;
  unsigned char ihdr[13];
  put32(ihdr, (uint32_t)g->nx);
  put32(ihdr + 4, (uint32_t)g->ny);
  ihdr[8] = 8;  /* bit depth */
  ihdr[9] = 0;  /* grey */
  ihdr[10] = 0; /* deflate */
  ihdr[11] = 0; /* adaptive filtering, all rows "none" */
  ihdr[12] = 0; /* no interlace */
  fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
  chunk(f, table, "IHDR", ihdr, sizeof ihdr);
  chunk(f, table, "IDAT", z, o);
  chunk(f, table, "IEND", NULL, 0);
  free(z);
  return 0;
}
