/* The Skog grid file (docs/formats/grid.md): a fixed little-endian header,
 * the provenance text, the layers as IEEE-754 float64 and a CRC-32C.
 *
 * Saving writes a temporary file beside the target and renames it into
 * place, so a reader sees the old file or the new one, never half of one.
 * Loading reads the whole file and hands it to the memory parser, which
 * trusts nothing: every size is checked against the bytes actually there
 * before anything is allocated, and everything the writer refuses to write
 * the reader refuses to read. */
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "checksum.h"
#include "error_report.h"
#include "file_replace.h"
#include "terrain_impl.h"

_Static_assert(sizeof(double) == 8 && DBL_MANT_DIG == 53 && FLT_RADIX == 2,
               "the grid file stores IEEE-754 binary64");

/* Layers are copied as whole blocks when the host stores doubles
 * little-endian; elsewhere each value is assembled byte by byte. Build with
 * -DSK_HOST_LITTLE_ENDIAN=0 to exercise the portable path on any host. */
#ifndef SK_HOST_LITTLE_ENDIAN
#if defined(__BYTE_ORDER__) && defined(__FLOAT_WORD_ORDER__) && \
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && __FLOAT_WORD_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define SK_HOST_LITTLE_ENDIAN 1
#else
#define SK_HOST_LITTLE_ENDIAN 0
#endif
#endif

#define GRID_MAGIC "SKOGGRID"
#define GRID_MAGIC_SIZE 8u
#define GRID_VERSION 1u
#define GRID_HEADER_SIZE 88u
#define GRID_CHECKSUM_SIZE 4u
#define GRID_FLAG_CROSS 1u  /* the d2zdxdy layer is stored */
#define GRID_BASE_LAYERS 4u /* z, dzdx, dzdy, mu */
#define GRID_MAX_PROVENANCE ((uint64_t)1 << 24)

/* Byte offsets of the header fields. */
enum {
  OFF_VERSION = 8,
  OFF_FLAGS = 12,
  OFF_NX = 16,
  OFF_NY = 24,
  OFF_X0 = 32,
  OFF_Y0 = 40,
  OFF_DX = 48,
  OFF_DY = 56,
  OFF_MU_DEFAULT = 64,
  OFF_PROVENANCE_LENGTH = 72,
  OFF_LAYER_COUNT = 80,
  OFF_RESERVED = 84
};

typedef struct {
  uint32_t version, flags, layer_count, reserved;
  uint64_t nx, ny, provenance_length;
  double x0, y0, dx, dy, mu_default;
} grid_header;

/* --- little-endian encoding ---------------------------------------------- */

static uint32_t get_u32(const unsigned char *p) {
  return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static uint64_t get_u64(const unsigned char *p) {
  return (uint64_t)get_u32(p) | (uint64_t)get_u32(p + 4) << 32;
}

static double get_f64(const unsigned char *p) {
  uint64_t u = get_u64(p);
  double v;
  memcpy(&v, &u, sizeof v);
  return v;
}

static void put_u32(unsigned char *p, uint32_t v) {
  for (int k = 0; k < 4; k++) p[k] = (unsigned char)(v >> (8 * k));
}

static void put_u64(unsigned char *p, uint64_t v) {
  for (int k = 0; k < 8; k++) p[k] = (unsigned char)(v >> (8 * k));
}

static void put_f64(unsigned char *p, double v) {
  uint64_t u;
  memcpy(&u, &v, sizeof u);
  put_u64(p, u);
}

static void decode_layer(double *dst, const unsigned char *src, size_t n) {
  if (SK_HOST_LITTLE_ENDIAN) {
    memcpy(dst, src, n * sizeof *dst);
  } else {
    for (size_t k = 0; k < n; k++) dst[k] = get_f64(src + 8 * k);
  }
}

/* --- the checks the writer and the reader share --------------------------- */

static uint64_t padding_after(uint64_t provenance_length) {
  return (8u - provenance_length % 8u) % 8u;
}

static int check_header_values(const grid_header *h, const char *name, skog_error *err) {
  if (!isfinite(h->x0) || !isfinite(h->y0))
    return sk_fail(err, SKOG_EFORMAT, "%s: header field %s is %g, expected a finite value", name,
                   isfinite(h->x0) ? "y0" : "x0", isfinite(h->x0) ? h->y0 : h->x0);
  if (!(isfinite(h->dx) && h->dx > 0))
    return sk_fail(err, SKOG_EFORMAT, "%s: header field dx is %g, expected a finite value > 0",
                   name, h->dx);
  if (!(isfinite(h->dy) && h->dy > 0))
    return sk_fail(err, SKOG_EFORMAT, "%s: header field dy is %g, expected a finite value > 0",
                   name, h->dy);
  if (!(isfinite(h->mu_default) && h->mu_default >= 0))
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: header field mu_default is %g, expected a finite value >= 0", name,
                   h->mu_default);
  /* The far edge must be representable too, or sampling clamps to infinity. */
  double x1 = h->x0 + (double)(h->nx - 1) * h->dx, y1 = h->y0 + (double)(h->ny - 1) * h->dy;
  if (!isfinite(x1) || !isfinite(y1))
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: the grid's far edge (x %g, y %g) is not finite; origin or spacing too large",
                   name, x1, y1);
  return SKOG_OK;
}

/* Index of the first byte that breaks strict UTF-8 (RFC 3629: no overlong
 * forms, no surrogates, nothing above U+10FFFF) or is NUL; n if none. */
static size_t provenance_fault(const unsigned char *s, size_t n) {
  size_t k = 0;
  while (k < n) {
    unsigned char c = s[k];
    size_t len;
    unsigned char lo = 0x80, hi = 0xBF; /* allowed range of the second byte */
    if (c == 0) return k;
    if (c < 0x80) {
      k++;
      continue;
    }
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return k;
    }
    if (n - k < len) return k;
    if (s[k + 1] < lo || s[k + 1] > hi) return k;
    for (size_t m = 2; m < len; m++)
      if ((s[k + m] & 0xC0) != 0x80) return k;
    k += len;
  }
  return n;
}

static int check_provenance(const unsigned char *s, size_t n, const char *name,
                            skog_error *err) {
  size_t at = provenance_fault(s, n);
  if (at == n) return SKOG_OK;
  if (s[at] == 0)
    return sk_fail(err, SKOG_EFORMAT, "%s: provenance contains a NUL byte at offset %zu", name, at);
  return sk_fail(err, SKOG_EFORMAT,
                 "%s: provenance is not valid UTF-8: byte 0x%02X at offset %zu", name, s[at], at);
}

/* Every value finite, and >= 0 when nonnegative (so -0 passes, as in
 * skog_terrain_create_grid). */
static int check_layer(const double *v, size_t nx, size_t n, const char *layer, int nonnegative,
                       const char *name, skog_error *err) {
  for (size_t k = 0; k < n; k++) {
    if (isfinite(v[k]) && !(nonnegative && v[k] < 0)) continue;
    return sk_fail(err, SKOG_EFORMAT, "%s: layer %s, node %zu (i %zu, j %zu) is %g, expected %s",
                   name, layer, k, k % nx, k / nx, v[k],
                   nonnegative ? "a finite value >= 0" : "a finite value");
  }
  return SKOG_OK;
}

/* --- reading ---------------------------------------------------------------- */

static void describe_magic(const unsigned char *p, size_t n, char out[40]) {
  size_t w = 0;
  for (size_t k = 0; k < n && k < GRID_MAGIC_SIZE; k++) {
    unsigned char c = p[k];
    if (c >= 0x20 && c < 0x7F && c != '"' && c != '\\')
      out[w++] = (char)c;
    else
      w += (size_t)snprintf(out + w, 5, "\\x%02X", c);
  }
  out[w] = '\0';
}

static void decode_header(const unsigned char *p, grid_header *h) {
  h->version = get_u32(p + OFF_VERSION);
  h->flags = get_u32(p + OFF_FLAGS);
  h->nx = get_u64(p + OFF_NX);
  h->ny = get_u64(p + OFF_NY);
  h->x0 = get_f64(p + OFF_X0);
  h->y0 = get_f64(p + OFF_Y0);
  h->dx = get_f64(p + OFF_DX);
  h->dy = get_f64(p + OFF_DY);
  h->mu_default = get_f64(p + OFF_MU_DEFAULT);
  h->provenance_length = get_u64(p + OFF_PROVENANCE_LENGTH);
  h->layer_count = get_u32(p + OFF_LAYER_COUNT);
  h->reserved = get_u32(p + OFF_RESERVED);
}

/* Everything about the header that decides the file's size, then the size
 * itself, then the checksum: nothing is allocated before all three pass. */
/* The header against the file's length: p holds the first min(size,
 * GRID_HEADER_SIZE) bytes of a file of size bytes. *expected is the length
 * the header implies. */
static int check_sizes(const unsigned char *p, size_t size, const char *name, grid_header *h,
                       uint64_t *expected_out, skog_error *err) {
  size_t have = size < GRID_MAGIC_SIZE ? size : GRID_MAGIC_SIZE;
  if (memcmp(p, GRID_MAGIC, have) != 0) {
    char seen[40];
    describe_magic(p, have, seen);
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: not a Skog grid file: magic is \"%s\", expected \"" GRID_MAGIC "\"", name,
                   seen);
  }
  if (size >= OFF_VERSION + 4 && get_u32(p + OFF_VERSION) != GRID_VERSION)
    return sk_fail(err, SKOG_EUNSUPPORTED,
                   "%s: unknown format version %" PRIu32 ", expected %u", name,
                   get_u32(p + OFF_VERSION), GRID_VERSION);
  if (size < GRID_HEADER_SIZE)
    return sk_fail(err, SKOG_EFORMAT, "%s: truncated header: %zu bytes, expected %u", name, size,
                   GRID_HEADER_SIZE);
  decode_header(p, h);

  if (h->flags & ~GRID_FLAG_CROSS)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: header field flags is 0x%" PRIX32 ", unknown bits 0x%" PRIX32
                   " (expected only 0x%X)",
                   name, h->flags, h->flags & ~GRID_FLAG_CROSS, GRID_FLAG_CROSS);
  uint32_t layers = GRID_BASE_LAYERS + (h->flags & GRID_FLAG_CROSS ? 1u : 0u);
  if (h->layer_count != layers)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: header field layer_count is %" PRIu32 ", expected %" PRIu32
                   " for flags 0x%" PRIX32,
                   name, h->layer_count, layers, h->flags);
  if (h->reserved != 0)
    return sk_fail(err, SKOG_EFORMAT, "%s: header field reserved is %" PRIu32 ", expected 0",
                   name, h->reserved);
  if (h->nx < 2 || h->ny < 2)
    return sk_fail(err, SKOG_EFORMAT, "%s: header field %s is %" PRIu64 ", expected at least 2",
                   name, h->nx < 2 ? "nx" : "ny", h->nx < 2 ? h->nx : h->ny);
  if (h->nx > UINT64_MAX / h->ny)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: header fields nx %" PRIu64 " times ny %" PRIu64 " overflow 64 bits", name,
                   h->nx, h->ny);
  uint64_t nodes = h->nx * h->ny;
  if (nodes > (uint64_t)SK_GRID_MAX_NODES)
    return sk_fail(err, SKOG_ERANGE,
                   "%s: grid of %" PRIu64 " x %" PRIu64 " nodes is above the limit of %zu nodes",
                   name, h->nx, h->ny, (size_t)SK_GRID_MAX_NODES);
  if (h->provenance_length > GRID_MAX_PROVENANCE)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: header field provenance_length is %" PRIu64 ", above the limit of %" PRIu64,
                   name, h->provenance_length, GRID_MAX_PROVENANCE);
  if (h->provenance_length > size - GRID_HEADER_SIZE)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: truncated: provenance_length %" PRIu64
                   " runs past the end of the file (%zu bytes after the header)",
                   name, h->provenance_length, size - GRID_HEADER_SIZE);

  /* No overflow: every term is bounded by the limits checked above. */
  uint64_t expected = GRID_HEADER_SIZE + h->provenance_length +
                      padding_after(h->provenance_length) + (uint64_t)layers * nodes * 8u +
                      GRID_CHECKSUM_SIZE;
  if ((uint64_t)size < expected)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: truncated: %zu bytes, expected %" PRIu64 " for %" PRIu64 " x %" PRIu64
                   " nodes and %" PRIu32 " layers",
                   name, size, expected, h->nx, h->ny, layers);
  if ((uint64_t)size > expected)
    return sk_fail(err, SKOG_EFORMAT,
                   "%s: trailing garbage: %" PRIu64 " bytes after the checksum (expected %" PRIu64
                   " bytes, found %zu)",
                   name, (uint64_t)size - expected, expected, size);
  *expected_out = expected;
  return SKOG_OK;
}

static int bad_checksum(const char *name, uint32_t stored, uint32_t computed, skog_error *err) {
  return sk_fail(err, SKOG_EFORMAT,
                 "%s: bad checksum: stored CRC-32C 0x%08" PRIX32 ", computed 0x%08" PRIX32
                 " (the file is corrupt)",
                 name, stored, computed);
}

static int check_layout(const unsigned char *p, size_t size, const char *name, grid_header *h,
                        uint64_t *file_size, skog_error *err) {
  uint64_t expected;
  int rc = check_sizes(p, size, name, h, &expected, err);
  if (rc != SKOG_OK) return rc;
  sk_crc32c crc;
  sk_crc32c_begin(&crc);
  sk_crc32c_add(&crc, p, (size_t)expected - GRID_CHECKSUM_SIZE);
  uint32_t stored = get_u32(p + expected - GRID_CHECKSUM_SIZE);
  if (sk_crc32c_value(&crc) != stored) return bad_checksum(name, stored, sk_crc32c_value(&crc), err);
  *file_size = expected;
  return SKOG_OK;
}

int skog_terrain_load_memory(const void *data, size_t size, const char *name, skog_terrain **out,
                             skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!name) name = "(memory)";
  if (!data && size) return sk_fail(err, SKOG_EINVAL, "%s: data is NULL", name);
  static const unsigned char empty[1] = {0};
  const unsigned char *p = data ? data : empty;

  grid_header h;
  uint64_t file_size;
  int rc = check_layout(p, size, name, &h, &file_size, err);
  if (rc != SKOG_OK) return rc;
  rc = check_header_values(&h, name, err);
  if (rc != SKOG_OK) return rc;
  size_t plen = (size_t)h.provenance_length;
  const unsigned char *prov = p + GRID_HEADER_SIZE;
  rc = check_provenance(prov, plen, name, err);
  if (rc != SKOG_OK) return rc;
  for (size_t k = 0; k < padding_after(plen); k++)
    if (prov[plen + k] != 0)
      return sk_fail(err, SKOG_EFORMAT, "%s: padding byte at offset %zu is 0x%02X, expected 0",
                     name, GRID_HEADER_SIZE + plen + k, prov[plen + k]);

  skog_terrain *t = sk_terrain_alloc(SK_TERRAIN_GRID);
  if (!t) return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", name);
  sk_grid *g = &t->grid;
  rc = sk_grid_alloc_layers(g, (size_t)h.nx, (size_t)h.ny, err);
  if (rc != SKOG_OK) {
    free(t);
    return sk_fail(err, rc, "%s: cannot hold %" PRIu64 " x %" PRIu64 " nodes: %s", name, h.nx,
                   h.ny, skog_strerror(rc));
  }
  g->x0 = h.x0;
  g->y0 = h.y0;
  g->dx = h.dx;
  g->dy = h.dy;
  g->mu_default = h.mu_default;
  g->cross_given = (h.flags & GRID_FLAG_CROSS) != 0;

  size_t nx = g->nx, n = g->nx * g->ny;
  const unsigned char *src = prov + plen + padding_after(plen);
  struct {
    double *dst;
    const char *name;
    int nonnegative;
  } layers[5] = {{g->z, "z", 0}, {g->dzdx, "dzdx", 0}, {g->dzdy, "dzdy", 0}, {g->mu, "mu", 1},
                 {g->d2zdxdy, "d2zdxdy", 0}};
  size_t count = g->cross_given ? 5 : 4;
  for (size_t l = 0; l < count && rc == SKOG_OK; l++) {
    decode_layer(layers[l].dst, src + l * n * 8, n);
    rc = check_layer(layers[l].dst, nx, n, layers[l].name, layers[l].nonnegative, name, err);
  }
  if (rc == SKOG_OK) {
    sk_grid_derive(g, 0);
    /* The library's limits on a grid (terrain_impl.h), derived layers
     * included: what create_grid accepts, and nothing else. */
    char prefix[300];
    snprintf(prefix, sizeof prefix, "%s: ", name);
    /* Out of range in a file is a malformed file. */
    if (sk_grid_check(g, prefix, err) != SKOG_OK) {
      rc = SKOG_EFORMAT;
      if (err) err->code = rc;
    }
  }
  if (rc == SKOG_OK && plen > 0) {
    t->provenance = malloc(plen + 1); /* the terrain owns it; skog_terrain_free frees it */
    if (!t->provenance) {
      rc = sk_fail(err, SKOG_ENOMEM, "%s: out of memory for the provenance", name);
    } else {
      memcpy(t->provenance, prov, plen);
      t->provenance[plen] = '\0';
    }
  }
  if (rc != SKOG_OK) {
    skog_terrain_free(t);
    return rc;
  }
  *out = t;
  return SKOG_OK;
}

static void describe_errno(int e, char *buf, size_t n) { sk_file_describe_errno(e, buf, n); }

/* The largest file any valid grid can take; bigger ones are refused
 * before a byte is read. */
static uint64_t max_file_size(void) {
  return GRID_HEADER_SIZE + GRID_MAX_PROVENANCE + 7u +
         (uint64_t)(GRID_BASE_LAYERS + 1u) * SK_GRID_MAX_NODES * 8u + GRID_CHECKSUM_SIZE;
}

/* Reads n bytes at off; 0, or an errno (EIO: the file ended first). */
static int read_at(int fd, void *buf, size_t n, uint64_t off) {
  size_t got = 0;
  while (got < n) {
    ssize_t r = pread(fd, (unsigned char *)buf + got, n - got, (off_t)(off + got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return r < 0 ? errno : EIO;
    got += (size_t)r;
  }
  return 0;
}

/* Files from this size on have their header and checksum checked through
 * a small buffer before the memory for the whole is taken: a 4 KB sparse
 * file whose header claims 2^28 nodes took 10.5 GB and 18-45 s before its
 * checksum failed. */
#define GRID_PRECHECK_FROM ((size_t)64 << 20)
#define GRID_PRECHECK_CHUNK ((size_t)1 << 20)
#if !defined(SEEK_DATA) && defined(__linux__)
#define SEEK_DATA 3 /* Linux's values; glibc shows them only with _GNU_SOURCE */
#define SEEK_HOLE 4
#endif

/* Where the next data after off starts and ends, below end: a sparse
 * file's holes read as zeros, which the checksum takes without reading. */
static void next_data(int fd, uint64_t off, uint64_t end, uint64_t *data, uint64_t *hole) {
  *data = off, *hole = end;
#if defined(SEEK_DATA) && defined(SEEK_HOLE)
  off_t d = lseek(fd, (off_t)off, SEEK_DATA);
  if (d < 0) {
    if (errno == ENXIO) *data = end; /* only a hole up to the end */
    return;                          /* else: no such seek here; all data */
  }
  *data = (uint64_t)d < end ? (uint64_t)d : end;
  off_t h = lseek(fd, (off_t)*data, SEEK_HOLE);
  if (h >= 0 && (uint64_t)h < end) *hole = (uint64_t)h;
#else
  (void)fd;
#endif
}

static int precheck(int fd, const char *path, size_t size, skog_error *err) {
  unsigned char head[GRID_HEADER_SIZE];
  int e = read_at(fd, head, sizeof head, 0);
  char why[128];
  if (e) {
    describe_errno(e, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: cannot read the header: %s", path, why);
  }
  grid_header h;
  uint64_t expected;
  int rc = check_sizes(head, size, path, &h, &expected, err);
  if (rc != SKOG_OK) return rc;
  unsigned char *chunk = malloc(GRID_PRECHECK_CHUNK);
  if (!chunk) return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", path);
  sk_crc32c crc;
  sk_crc32c_begin(&crc);
  const uint64_t body = expected - GRID_CHECKSUM_SIZE;
  for (uint64_t off = 0; off < body && !e;) {
    uint64_t data, hole;
    next_data(fd, off, body, &data, &hole);
    sk_crc32c_add_zeros(&crc, data - off);
    for (off = data; off < hole && !e;) {
      size_t n = hole - off < GRID_PRECHECK_CHUNK ? (size_t)(hole - off) : GRID_PRECHECK_CHUNK;
      if (!(e = read_at(fd, chunk, n, off))) sk_crc32c_add(&crc, chunk, n), off += n;
    }
  }
  unsigned char tail[GRID_CHECKSUM_SIZE];
  if (!e) e = read_at(fd, tail, sizeof tail, body);
  free(chunk);
  /* the seeks for data moved the offset that the whole read starts from */
  if (!e && lseek(fd, 0, SEEK_SET) != 0) e = errno;
  if (e) {
    describe_errno(e, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: read failed: %s", path, why);
  }
  if (sk_crc32c_value(&crc) != get_u32(tail)) return bad_checksum(path, get_u32(tail), sk_crc32c_value(&crc), err);
  return SKOG_OK;
}

int skog_terrain_load(const char *path, skog_terrain **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!path) return sk_fail(err, SKOG_EINVAL, "path is NULL");
  char why[128];
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    describe_errno(errno, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: cannot open: %s", path, why);
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    describe_errno(errno, why, sizeof why);
    close(fd);
    return sk_fail(err, SKOG_EIO, "%s: cannot stat: %s", path, why);
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    return sk_fail(err, SKOG_EIO, "%s: not a regular file", path);
  }
  if (st.st_size < 0 || (uint64_t)st.st_size > max_file_size() ||
      (uint64_t)st.st_size > SIZE_MAX) {
    close(fd);
    return sk_fail(err, SKOG_ERANGE,
                   "%s: file of %jd bytes is larger than the largest grid file (%" PRIu64 " bytes)",
                   path, (intmax_t)st.st_size, max_file_size());
  }
  size_t size = (size_t)st.st_size;
  int checked = size >= GRID_PRECHECK_FROM ? precheck(fd, path, size, err) : SKOG_OK;
  if (checked != SKOG_OK) {
    close(fd);
    return checked;
  }
  unsigned char *buf = malloc(size ? size : 1);
  if (!buf) {
    close(fd);
    return sk_fail(err, SKOG_ENOMEM, "%s: out of memory for %zu bytes", path, size);
  }
  size_t got = 0;
  while (got < size) {
    ssize_t r = read(fd, buf + got, size - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      if (r < 0)
        describe_errno(errno, why, sizeof why);
      else
        snprintf(why, sizeof why, "the file shrank while being read");
      free(buf);
      close(fd);
      return sk_fail(err, SKOG_EIO, "%s: read failed after %zu of %zu bytes: %s", path, got, size,
                     why);
    }
    got += (size_t)r;
  }
  close(fd);
  int rc = skog_terrain_load_memory(buf, size, path, out, err);
  free(buf);
  return rc;
}

/* --- writing ---------------------------------------------------------------- */

typedef struct {
  int fd;
  sk_crc32c crc;
  int error; /* errno of the first failed write, 0 if none */
} grid_writer;

static void write_bytes(grid_writer *w, const void *data, size_t n) {
  const unsigned char *p = data;
  if (w->error) return;
  sk_crc32c_add(&w->crc, p, n);
  while (n > 0) {
    ssize_t r = write(w->fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      w->error = r < 0 ? errno : EIO;
      return;
    }
    p += r;
    n -= (size_t)r;
  }
}

static void write_layer(grid_writer *w, const double *v, size_t n) {
  if (SK_HOST_LITTLE_ENDIAN) {
    write_bytes(w, v, n * sizeof *v);
    return;
  }
  unsigned char chunk[4096];
  for (size_t k = 0; k < n;) {
    size_t m = 0;
    for (; m < sizeof chunk / 8 && k < n; m++, k++) put_f64(chunk + 8 * m, v[k]);
    write_bytes(w, chunk, 8 * m);
  }
}

int skog_terrain_save(const skog_terrain *t, const char *path, skog_error *err) {
  sk_clear_error(err);
  if (!t || !path) return sk_fail(err, SKOG_EINVAL, "terrain or path is NULL");
  if (t->kind != SK_TERRAIN_GRID)
    return sk_fail(err, SKOG_EUNSUPPORTED,
                   "%s: only grid terrains can be saved, this one is a %s terrain", path,
                   t->kind == SK_TERRAIN_PLANE ? "plane" : "callback");
  const sk_grid *g = &t->grid;
  const char *prov = skog_terrain_provenance(t);
  size_t plen = strlen(prov);
  grid_header h = {GRID_VERSION, g->cross_given ? GRID_FLAG_CROSS : 0u,
                   GRID_BASE_LAYERS + (g->cross_given ? 1u : 0u), 0,
                   g->nx, g->ny, plen, g->x0, g->y0, g->dx, g->dy, g->mu_default};

  /* Refuse what the reader would refuse, before touching the disk. */
  int rc = check_header_values(&h, path, err);
  if (rc != SKOG_OK) return rc;
  if (plen > GRID_MAX_PROVENANCE)
    return sk_fail(err, SKOG_EFORMAT, "%s: provenance of %zu bytes is above the limit of %" PRIu64,
                   path, plen, GRID_MAX_PROVENANCE);
  rc = check_provenance((const unsigned char *)prov, plen, path, err);
  size_t n = g->nx * g->ny;
  if (rc == SKOG_OK) rc = check_layer(g->z, g->nx, n, "z", 0, path, err);
  if (rc == SKOG_OK) rc = check_layer(g->dzdx, g->nx, n, "dzdx", 0, path, err);
  if (rc == SKOG_OK) rc = check_layer(g->dzdy, g->nx, n, "dzdy", 0, path, err);
  if (rc == SKOG_OK) rc = check_layer(g->mu, g->nx, n, "mu", 1, path, err);
  /* Stored or re-derived on load, it must be finite either way. */
  if (rc == SKOG_OK) rc = check_layer(g->d2zdxdy, g->nx, n, "d2zdxdy", 0, path, err);
  if (rc == SKOG_OK) {
    char prefix[300];
    snprintf(prefix, sizeof prefix, "%s: ", path);
    rc = sk_grid_check(g, prefix, err);
  }
  if (rc != SKOG_OK) return rc;

  size_t head_len = GRID_HEADER_SIZE + plen + (size_t)padding_after(plen);
  unsigned char *head = calloc(1, head_len);
  if (!head) return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", path);
  memcpy(head, GRID_MAGIC, GRID_MAGIC_SIZE);
  put_u32(head + OFF_VERSION, h.version);
  put_u32(head + OFF_FLAGS, h.flags);
  put_u64(head + OFF_NX, h.nx);
  put_u64(head + OFF_NY, h.ny);
  put_f64(head + OFF_X0, h.x0);
  put_f64(head + OFF_Y0, h.y0);
  put_f64(head + OFF_DX, h.dx);
  put_f64(head + OFF_DY, h.dy);
  put_f64(head + OFF_MU_DEFAULT, h.mu_default);
  put_u64(head + OFF_PROVENANCE_LENGTH, h.provenance_length);
  put_u32(head + OFF_LAYER_COUNT, h.layer_count);
  put_u32(head + OFF_RESERVED, h.reserved);
  memcpy(head + GRID_HEADER_SIZE, prov, plen);

  char why[128];
  char *tmp = NULL;
  int fd = sk_file_create_temp(path, &tmp);
  if (fd < 0) {
    free(head);
    describe_errno(-fd, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: cannot create a temporary file beside it: %s", path, why);
  }
  grid_writer w;
  w.fd = fd;
  w.error = 0;
  sk_crc32c_begin(&w.crc);
  write_bytes(&w, head, head_len);
  free(head);
  write_layer(&w, g->z, n);
  write_layer(&w, g->dzdx, n);
  write_layer(&w, g->dzdy, n);
  write_layer(&w, g->mu, n);
  if (g->cross_given) write_layer(&w, g->d2zdxdy, n);
  unsigned char tail[GRID_CHECKSUM_SIZE];
  put_u32(tail, sk_crc32c_value(&w.crc));
  write_bytes(&w, tail, sizeof tail);

  const char *step;
  int e = sk_file_commit(fd, tmp, path, w.error, &step);
  free(tmp);
  if (e) {
    describe_errno(e, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: %s failed: %s", path, step, why);
  }
  return SKOG_OK;
}
