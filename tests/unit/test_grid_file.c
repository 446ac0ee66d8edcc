/* The grid file (docs/formats/grid.md): CRC-32C against its published
 * check values, the byte layout against the document, save then load
 * bit-exact, a corpus of damaged files each refused with the right code and
 * a message naming the file and the fault, and a save that never leaves a
 * partial or temporary file behind.
 *
 *   test_grid_file --write-corpus DIR   writes the fuzz seeds instead
 *                                       (tests/fuzz/corpus/fuzz_grid_file/) */
#include <dirent.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "checksum.h"
#include "terrain_impl.h"
#include "test_util.h"

/* Offsets and sizes as grid.md documents them (not taken from the code, so
 * that the two are checked against each other). */
enum {
  HDR_VERSION = 8,
  HDR_FLAGS = 12,
  HDR_NX = 16,
  HDR_NY = 24,
  HDR_X0 = 32,
  HDR_Y0 = 40,
  HDR_DX = 48,
  HDR_DY = 56,
  HDR_MU_DEFAULT = 64,
  HDR_PROVENANCE_LENGTH = 72,
  HDR_LAYER_COUNT = 80,
  HDR_RESERVED = 84,
  HDR_SIZE = 88
};

/* --- helpers ----------------------------------------------------------------- */

static uint64_t rng_next(uint64_t *s) { /* xorshift64*: reproducible values */
  *s ^= *s >> 12;
  *s ^= *s << 25;
  *s ^= *s >> 27;
  return *s * 2685821657736338717ull;
}

/* Values that a careless encoder would spoil: -0, subnormals, full
 * mantissas; nonnegative ones for mu. */
static double tricky(uint64_t *s, size_t k, int nonnegative) {
  static const double specials[] = {-0.0, 4.9406564584124654e-324, DBL_MIN / 3, DBL_MIN, 0.1,
                                    -2.2250738585072009e-308};
  if (k % 5 == 0) {
    double v = specials[(k / 5) % 6];
    return nonnegative ? (signbit(v) && v != 0 ? -v : v) : v;
  }
  double u = (double)(rng_next(s) >> 11) / 9007199254740992.0; /* [0, 1), 53 bits */
  return nonnegative ? u : (u - 0.5) * 7.0;
}

typedef struct {
  int slopes, mu, cross; /* which layers to give explicitly */
  const char *provenance;
} grid_recipe;

static skog_terrain *make_grid(size_t nx, size_t ny, const grid_recipe *r) {
  size_t n = nx * ny;
  double *layer[5];
  uint64_t seed = 0x9E3779B97F4A7C15ull ^ (uint64_t)(nx * 31 + ny);
  for (int l = 0; l < 5; l++) {
    layer[l] = malloc(n * sizeof(double));
    for (size_t k = 0; k < n; k++) layer[l][k] = tricky(&seed, k + (size_t)l, l == 3);
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx;
  d.ny = ny;
  d.x0 = -1234.5678912345;
  d.y0 = -0.0;
  d.dx = 0.1;
  d.dy = 0.37;
  d.mu_default = 0.65;
  d.z = layer[0];
  if (r->slopes) d.dzdx = layer[1], d.dzdy = layer[2];
  if (r->mu) d.mu = layer[3];
  if (r->cross) d.d2zdxdy = layer[4];
  skog_terrain *t = NULL;
  skog_error err;
  assert_skog_ok(skog_terrain_create_grid(&d, &t, &err), &err);
  if (r->provenance) assert_skog_ok(skog_terrain_set_provenance(t, r->provenance, &err), &err);
  for (int l = 0; l < 5; l++) free(layer[l]);
  return t;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Every header field, every layer (given or derived), the height range, the
 * provenance and the interpolated surface, compared bit for bit. */
static void assert_identical(const skog_terrain *a, const skog_terrain *b) {
  skog_grid_desc da = SKOG_GRID_DESC_INIT, db = SKOG_GRID_DESC_INIT;
  assert_int_equal(skog_terrain_get_grid(a, &da), SKOG_OK);
  assert_int_equal(skog_terrain_get_grid(b, &db), SKOG_OK);
  assert_int_equal(da.nx, db.nx);
  assert_int_equal(da.ny, db.ny);
  assert_true(same_bits(da.x0, db.x0));
  assert_true(same_bits(da.y0, db.y0));
  assert_true(same_bits(da.dx, db.dx));
  assert_true(same_bits(da.dy, db.dy));
  assert_true(same_bits(da.mu_default, db.mu_default));
  size_t bytes = da.nx * da.ny * sizeof(double);
  assert_memory_equal(da.z, db.z, bytes);
  assert_memory_equal(da.dzdx, db.dzdx, bytes);
  assert_memory_equal(da.dzdy, db.dzdy, bytes);
  assert_memory_equal(da.mu, db.mu, bytes);
  assert_memory_equal(da.d2zdxdy, db.d2zdxdy, bytes);
  assert_int_equal(a->grid.cross_given, b->grid.cross_given);
  assert_true(same_bits(a->grid.zmin, b->grid.zmin));
  assert_true(same_bits(a->grid.zmax, b->grid.zmax));
  assert_string_equal(skog_terrain_provenance(a), skog_terrain_provenance(b));
  for (int s = 0; s < 50; s++) {
    double x = da.x0 + (double)(da.nx - 1) * da.dx * (s % 7) / 6.3;
    double y = da.y0 + (double)(da.ny - 1) * da.dy * (s % 5) / 4.1;
    skog_terrain_point pa, pb;
    assert_int_equal(skog_terrain_sample(a, x, y, &pa), skog_terrain_sample(b, x, y, &pb));
    assert_memory_equal(&pa, &pb, sizeof pa);
  }
}

static char *path_in(const char *dir, const char *name) {
  size_t len = strlen(dir) + strlen(name) + 2;
  char *p = malloc(len);
  snprintf(p, len, "%s/%s", dir, name);
  return p;
}

static unsigned char *read_all(const char *path, size_t *size) {
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *buf = malloc((size_t)n + 64); /* room for the trailing-bytes case */
  assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
  fclose(f);
  *size = (size_t)n;
  return buf;
}

static void write_all(const char *path, const void *data, size_t size) {
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(data, 1, size, f), size);
  assert_int_equal(fclose(f), 0);
}

/* Names in dir other than . and .., joined by spaces. */
static void list_dir(const char *dir, char *out, size_t n) {
  DIR *d = opendir(dir);
  assert_non_null(d);
  out[0] = '\0';
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    if (out[0]) strncat(out, " ", n - strlen(out) - 1);
    strncat(out, e->d_name, n - strlen(out) - 1);
  }
  closedir(d);
}

static void remove_tree(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    char *p = path_in(dir, e->d_name);
    struct stat st;
    if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode))
      remove_tree(p);
    else
      unlink(p);
    free(p);
  }
  closedir(d);
  rmdir(dir);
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
static uint32_t get_u32(const unsigned char *p) {
  return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static uint64_t get_u64(const unsigned char *p) {
  return (uint64_t)get_u32(p) | (uint64_t)get_u32(p + 4) << 32;
}

/* portable: the table path even where the processor has an instruction. */
static uint32_t crc_on(int portable, const void *data, size_t n) {
  sk_crc32c c;
  if (portable)
    sk_crc32c_begin_portable(&c);
  else
    sk_crc32c_begin(&c);
  sk_crc32c_add(&c, data, n);
  return sk_crc32c_value(&c);
}

static uint32_t crc_of(const void *data, size_t n) { return crc_on(0, data, n); }

/* Rewrites the last four bytes as the CRC-32C of the rest, so that a
 * mutation reaches the checks behind the checksum. */
static void fix_checksum(unsigned char *buf, size_t size) {
  put_u32(buf + size - 4, crc_of(buf, size - 4));
}

/* The test's scratch directory, removed afterwards. */
static int make_scratch(void **state) {
  char tmpl[] = "/tmp/skog-grid-file-XXXXXX";
  char *dir = mkdtemp(tmpl);
  if (!dir) return -1;
  *state = strdup(dir);
  return 0;
}

static int remove_scratch(void **state) {
  remove_tree(*state);
  free(*state);
  return 0;
}

/* --- CRC-32C ------------------------------------------------------------------ */

/* Zeros added in O(log n) are the zeros added byte by byte (the sparse
 * file's holes are checksummed that way), on both paths. */
static void crc32c_add_zeros_equals_adding_zeros(void **state) {
  (void)state;
  static unsigned char zeros[70000];
  const uint64_t counts[] = {0, 1, 3, 8, 1000, 4096, 65537, sizeof zeros};
  for (int portable = 0; portable < 2; portable++)
    for (size_t k = 0; k < sizeof counts / sizeof counts[0]; k++) {
      sk_crc32c a, b;
      if (portable) sk_crc32c_begin_portable(&a), sk_crc32c_begin_portable(&b);
      else sk_crc32c_begin(&a), sk_crc32c_begin(&b);
      sk_crc32c_add(&a, "123456789", 9), sk_crc32c_add(&b, "123456789", 9);
      sk_crc32c_add(&a, zeros, (size_t)counts[k]);
      sk_crc32c_add_zeros(&b, counts[k]);
      sk_crc32c_add(&a, "x", 1), sk_crc32c_add(&b, "x", 1);
      assert_int_equal(sk_crc32c_value(&a), sk_crc32c_value(&b));
    }
}

static uint32_t crc_bitwise(const unsigned char *p, size_t n) { /* the definition */
  uint32_t r = 0xFFFFFFFFu;
  for (size_t k = 0; k < n; k++) {
    r ^= p[k];
    for (int b = 0; b < 8; b++) r = (r >> 1) ^ (0x82F63B78u & (0u - (r & 1u)));
  }
  return r ^ 0xFFFFFFFFu;
}

static void crc32c_matches_published_check_values(void **state) {
  (void)state;
  /* The check value of the CRC catalogue and RFC 3720's iSCSI vectors, on
   * both paths (the instruction, where there is one, and the tables). */
  for (int portable = 0; portable < 2; portable++) {
    assert_int_equal(crc_on(portable, "123456789", 9), 0xE3069283u);
    assert_int_equal(crc_on(portable, "", 0), 0x00000000u);
    unsigned char v[32];
    memset(v, 0, sizeof v);
    assert_int_equal(crc_on(portable, v, 32), 0x8A9136AAu);
    memset(v, 0xFF, sizeof v);
    assert_int_equal(crc_on(portable, v, 32), 0x62A8AB43u);
    for (int k = 0; k < 32; k++) v[k] = (unsigned char)k;
    assert_int_equal(crc_on(portable, v, 32), 0x46DD794Eu);
  }
}

static void crc32c_slicing_equals_bitwise_in_any_pieces(void **state) {
  (void)state;
  unsigned char buf[300];
  uint64_t s = 42;
  for (size_t k = 0; k < sizeof buf; k++) buf[k] = (unsigned char)rng_next(&s);
  /* Every length and start (alignment), and the message fed in two pieces
   * split anywhere: slicing-by-8 must not depend on either. */
  for (size_t start = 0; start < 9; start++)
    for (size_t len = 0; start + len <= sizeof buf; len += 7) {
      uint32_t want = crc_bitwise(buf + start, len);
      for (int portable = 0; portable < 2; portable++) {
        assert_int_equal(crc_on(portable, buf + start, len), want);
        size_t cut = len / 3;
        sk_crc32c c;
        if (portable)
          sk_crc32c_begin_portable(&c);
        else
          sk_crc32c_begin(&c);
        sk_crc32c_add(&c, buf + start, cut);
        sk_crc32c_add(&c, buf + start + cut, len - cut);
        assert_int_equal(sk_crc32c_value(&c), want);
      }
    }
}

/* --- layout and round trips -------------------------------------------------- */

static void layout_is_as_documented(void **state) {
  skog_error err;
  grid_recipe r = {1, 1, 0, "abc"}; /* 3 bytes of provenance: 5 bytes of padding */
  skog_terrain *t = make_grid(3, 2, &r);
  char *path = path_in(*state, "layout.grid");
  assert_skog_ok(skog_terrain_save(t, path, &err), &err);
  size_t size;
  unsigned char *b = read_all(path, &size);
  /* header + provenance + padding to 8 + 4 layers of 6 doubles + CRC */
  assert_int_equal(size, 88 + 3 + 5 + 4 * 6 * 8 + 4);
  assert_memory_equal(b, "SKOGGRID", 8);
  assert_int_equal(get_u32(b + HDR_VERSION), 1);
  assert_int_equal(get_u32(b + HDR_FLAGS), 0);
  assert_int_equal(get_u64(b + HDR_NX), 3);
  assert_int_equal(get_u64(b + HDR_NY), 2);
  double dx;
  uint64_t u = get_u64(b + HDR_DX);
  memcpy(&dx, &u, sizeof dx);
  assert_true(same_bits(dx, 0.1));
  assert_int_equal(b[HDR_Y0 + 7], 0x80); /* y0 = -0: only the sign bit, in the last byte */
  assert_int_equal(get_u64(b + HDR_PROVENANCE_LENGTH), 3);
  assert_int_equal(get_u32(b + HDR_LAYER_COUNT), 4);
  assert_int_equal(get_u32(b + HDR_RESERVED), 0);
  assert_memory_equal(b + HDR_SIZE, "abc\0\0\0\0\0", 8);
  /* The first z value, node (0, 0), little-endian at the first layer byte. */
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  skog_terrain_get_grid(t, &d);
  u = get_u64(b + 96);
  double z0;
  memcpy(&z0, &u, sizeof z0);
  assert_true(same_bits(z0, d.z[0]));
  /* mu is the fourth layer: node 5 ends just before the checksum. */
  u = get_u64(b + size - 4 - 8);
  double mu5;
  memcpy(&mu5, &u, sizeof mu5);
  assert_true(same_bits(mu5, d.mu[5]));
  assert_int_equal(get_u32(b + size - 4), crc_bitwise(b, size - 4));
  free(b);
  free(path);
  skog_terrain_free(t);
}

static void round_trip(const char *dir, size_t nx, size_t ny, const grid_recipe *r,
                       uint32_t flags, uint32_t layers) {
  skog_error err;
  skog_terrain *t = make_grid(nx, ny, r);
  char *path = path_in(dir, "trip.grid");
  assert_skog_ok(skog_terrain_save(t, path, &err), &err);
  skog_terrain *back = NULL;
  assert_skog_ok(skog_terrain_load(path, &back, &err), &err);
  assert_identical(t, back);
  /* The memory parser gives the same terrain as the file loader. */
  size_t size;
  unsigned char *b = read_all(path, &size);
  assert_int_equal(get_u32(b + HDR_FLAGS), flags);
  assert_int_equal(get_u32(b + HDR_LAYER_COUNT), layers);
  skog_terrain *mem = NULL;
  assert_skog_ok(skog_terrain_load_memory(b, size, "trip", &mem, &err), &err);
  assert_identical(t, mem);
  /* And a second save of what was loaded is byte-identical to the first. */
  char *path2 = path_in(dir, "trip2.grid");
  assert_skog_ok(skog_terrain_save(back, path2, &err), &err);
  size_t size2;
  unsigned char *b2 = read_all(path2, &size2);
  assert_int_equal(size, size2);
  assert_memory_equal(b, b2, size);
  unlink(path);
  unlink(path2);
  free(b), free(b2), free(path), free(path2);
  skog_terrain_free(t), skog_terrain_free(back), skog_terrain_free(mem);
}

static void round_trip_is_bit_exact_with_derived_cross(void **state) {
  grid_recipe r = {1, 1, 0, "Plot 7, Skogforsk 1997; grid x = easting, y = northing"};
  round_trip(*state, 17, 9, &r, 0, 4);
}

static void round_trip_is_bit_exact_with_explicit_cross(void **state) {
  /* Non-ASCII provenance: UTF-8 of å, ø, the en dash and a 4-byte emoji. */
  grid_recipe r = {1, 1, 1, "M\xC3\xA5lilla \xC3\xB8 \xE2\x80\x93 \xF0\x9F\x8C\xB2"};
  round_trip(*state, 9, 17, &r, 1, 5);
}

static void round_trip_is_bit_exact_with_derived_slopes_and_no_provenance(void **state) {
  grid_recipe r = {0, 0, 0, NULL};
  round_trip(*state, 2, 2, &r, 0, 4);
}

/* --- damaged files -------------------------------------------------------------- */

/* The base of every mutation: 4 x 3 nodes, 12 bytes of provenance (4 of
 * padding), four layers, so the layers start at 104 and the file is 492
 * bytes long. */
#define BASE_NX 4
#define BASE_NY 3
#define BASE_PROV "survey: test"
#define BASE_LAYERS_AT 104
#define BASE_SIZE (BASE_LAYERS_AT + 4 * 12 * 8 + 4)
#define BASE_NODE(layer, k) (BASE_LAYERS_AT + ((layer) * 12 + (k)) * 8)

static unsigned char *base_file(const char *dir, size_t *size) {
  grid_recipe r = {1, 1, 0, BASE_PROV};
  skog_terrain *t = make_grid(BASE_NX, BASE_NY, &r);
  char *path = path_in(dir, "base.grid");
  skog_error err;
  assert_skog_ok(skog_terrain_save(t, path, &err), &err);
  unsigned char *b = read_all(path, size);
  assert_int_equal(*size, BASE_SIZE);
  unlink(path);
  free(path);
  skog_terrain_free(t);
  return b;
}

typedef struct {
  const char *name;
  size_t truncate_to; /* 0: keep the size; EMPTY_FILE: no bytes at all */
  size_t append;      /* bytes of garbage added at the end */
  size_t at;          /* where to write the patch */
  size_t patch_len;   /* 0: no patch */
  const char *patch;  /* bytes, or NULL with value/kind below */
  int kind;           /* 0 bytes, 1 u32, 2 u64, 3 f64 */
  uint64_t u;
  double f;
  int fix_crc;
  int code;
  const char *words[3]; /* each must appear in the message */
} bad_case;

enum { RAW = 0, U32 = 1, U64 = 2, F64 = 3 };
#define EMPTY_FILE SIZE_MAX

static const bad_case bad_cases[] = {
    {"empty", EMPTY_FILE, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT, {"truncated header", "0 bytes", "88"}},
    {"cut-in-magic", 5, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT, {"truncated header", "5 bytes"}},
    {"cut-after-version", 12, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT, {"truncated header"}},
    {"cut-in-header", 87, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT, {"truncated header", "87"}},
    {"cut-in-provenance", 93, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT,
     {"truncated", "provenance_length 12", "5 bytes"}},
    {"cut-at-layers", BASE_LAYERS_AT, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT,
     {"truncated", "expected 492", "4 layers"}},
    {"cut-in-layers", 300, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT, {"truncated", "300 bytes"}},
    {"cut-in-checksum", BASE_SIZE - 1, 0, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT,
     {"truncated", "491 bytes", "expected 492"}},
    {"wrong-magic", 0, 0, 0, 8, "SKOGGRIX", RAW, 0, 0, 0, SKOG_EFORMAT,
     {"not a Skog grid file", "magic", "SKOGGRIX"}},
    {"text-file", 0, 0, 0, 8, "x,y,z\n1,", RAW, 0, 0, 0, SKOG_EFORMAT, {"magic", "x,y,z\\x0A1,"}},
    {"version-99", 0, 0, HDR_VERSION, 4, NULL, U32, 99, 0, 1, SKOG_EUNSUPPORTED,
     {"version 99", "expected 1"}},
    {"version-0", 0, 0, HDR_VERSION, 4, NULL, U32, 0, 0, 1, SKOG_EUNSUPPORTED, {"version 0"}},
    {"bad-checksum-layer", 0, 0, BASE_NODE(2, 7) + 3, 1, "\x5A", RAW, 0, 0, 0, SKOG_EFORMAT,
     {"bad checksum", "CRC-32C"}},
    {"bad-checksum-field", 0, 0, BASE_SIZE - 2, 1, "\x01", RAW, 0, 0, 0, SKOG_EFORMAT,
     {"bad checksum", "stored"}},
    {"bad-checksum-provenance", 0, 0, HDR_SIZE, 1, "S", RAW, 0, 0, 0, SKOG_EFORMAT,
     {"bad checksum"}},
    {"nx-1", 0, 0, HDR_NX, 8, NULL, U64, 1, 0, 1, SKOG_EFORMAT, {"nx is 1", "at least 2"}},
    {"ny-0", 0, 0, HDR_NY, 8, NULL, U64, 0, 0, 1, SKOG_EFORMAT, {"ny is 0", "at least 2"}},
    {"nx-ny-overflow", 0, 0, HDR_NX, 8, NULL, U64, (uint64_t)1 << 63, 0, 1, SKOG_EFORMAT,
     {"nx 9223372036854775808", "ny 3", "overflow"}},
    {"nx-ny-above-limit", 0, 0, HDR_NX, 8, NULL, U64, (uint64_t)1 << 27, 0, 1, SKOG_ERANGE,
     {"134217728 x 3", "limit"}},
    {"nx-larger-than-file", 0, 0, HDR_NX, 8, NULL, U64, 1000, 0, 1, SKOG_EFORMAT,
     {"truncated", "1000 x 3"}},
    {"ny-smaller-than-file", 0, 0, HDR_NY, 8, NULL, U64, 2, 0, 1, SKOG_EFORMAT,
     {"trailing garbage", "128 bytes"}},
    {"flags-unknown", 0, 0, HDR_FLAGS, 4, NULL, U32, 4, 0, 1, SKOG_EFORMAT,
     {"flags", "unknown bits 0x4"}},
    {"layer-count-mismatch", 0, 0, HDR_LAYER_COUNT, 4, NULL, U32, 5, 0, 1, SKOG_EFORMAT,
     {"layer_count is 5", "expected 4"}},
    {"cross-flag-without-layer", 0, 0, HDR_FLAGS, 4, NULL, U32, 1, 0, 1, SKOG_EFORMAT,
     {"layer_count is 4", "expected 5"}},
    {"reserved-set", 0, 0, HDR_RESERVED, 4, NULL, U32, 7, 0, 1, SKOG_EFORMAT,
     {"reserved is 7", "expected 0"}},
    {"dx-zero", 0, 0, HDR_DX, 8, NULL, F64, 0, 0.0, 1, SKOG_EFORMAT, {"dx is 0", "> 0"}},
    {"dx-negative", 0, 0, HDR_DX, 8, NULL, F64, 0, -0.5, 1, SKOG_EFORMAT, {"dx is -0.5"}},
    {"dy-nan", 0, 0, HDR_DY, 8, NULL, F64, 0, NAN, 1, SKOG_EFORMAT, {"dy is", "nan"}},
    {"x0-infinite", 0, 0, HDR_X0, 8, NULL, F64, 0, INFINITY, 1, SKOG_EFORMAT,
     {"x0 is inf", "finite"}},
    {"far-edge-infinite", 0, 0, HDR_DX, 8, NULL, F64, 0, DBL_MAX, 1, SKOG_EFORMAT,
     {"far edge", "not finite"}},
    {"mu-default-negative", 0, 0, HDR_MU_DEFAULT, 8, NULL, F64, 0, -0.25, 1, SKOG_EFORMAT,
     {"mu_default is -0.25", ">= 0"}},
    {"nan-in-z", 0, 0, BASE_NODE(0, 5), 8, NULL, F64, 0, NAN, 1, SKOG_EFORMAT,
     {"layer z", "node 5 (i 1, j 1)", "nan"}},
    {"inf-in-dzdy", 0, 0, BASE_NODE(2, 11), 8, NULL, F64, 0, -INFINITY, 1, SKOG_EFORMAT,
     {"layer dzdy", "node 11 (i 3, j 2)", "-inf"}},
    {"negative-mu", 0, 0, BASE_NODE(3, 2), 8, NULL, F64, 0, -0.5, 1, SKOG_EFORMAT,
     {"layer mu", "node 2", "-0.5"}},
    /* Outside the library's grid limits (terrain_impl.h), within which
     * sampling stays finite: a spacing so fine that slopes difference to
     * infinity, and a height near DBL_MAX. */
    {"spacing-too-fine", 0, 0, HDR_DX, 8, NULL, F64, 0, 1e-310, 1, SKOG_EFORMAT,
     {"spacing", "1e-310"}},
    {"height-too-large", 0, 0, BASE_NODE(0, 1), 8, NULL, F64, 0, 1e300, 1, SKOG_EFORMAT,
     {"layer z", "node 1", "1e+300"}},
    {"provenance-length-huge", 0, 0, HDR_PROVENANCE_LENGTH, 8, NULL, U64, (uint64_t)1 << 40, 0, 1,
     SKOG_EFORMAT, {"provenance_length is 1099511627776", "limit"}},
    {"provenance-length-past-end", 0, 0, HDR_PROVENANCE_LENGTH, 8, NULL, U64, 1000, 0, 1,
     SKOG_EFORMAT, {"provenance_length 1000", "past the end", "404 bytes"}},
    /* 11 bytes: the 12th, 't', is now the first padding byte. */
    {"provenance-length-short", 0, 0, HDR_PROVENANCE_LENGTH, 8, NULL, U64, 11, 0, 1, SKOG_EFORMAT,
     {"padding byte at offset 99", "0x74", "expected 0"}},
    {"provenance-length-long", 0, 0, HDR_PROVENANCE_LENGTH, 8, NULL, U64, 17, 0, 1, SKOG_EFORMAT,
     {"truncated", "expected 500"}},
    {"provenance-not-utf8", 0, 0, HDR_SIZE + 3, 1, "\xFF", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"not valid UTF-8", "0xFF", "offset 3"}},
    {"provenance-overlong", 0, 0, HDR_SIZE + 2, 2, "\xC0\xAF", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"not valid UTF-8", "0xC0"}},
    {"provenance-surrogate", 0, 0, HDR_SIZE, 3, "\xED\xA0\x80", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"not valid UTF-8", "0xED", "offset 0"}},
    {"provenance-cut-sequence", 0, 0, HDR_SIZE + 11, 1, "\xE2", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"not valid UTF-8", "offset 11"}},
    {"provenance-nul", 0, 0, HDR_SIZE + 6, 1, "", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"NUL", "offset 6"}},
    {"padding-nonzero", 0, 0, HDR_SIZE + 14, 1, "\x01", RAW, 0, 0, 1, SKOG_EFORMAT,
     {"padding byte at offset 102", "0x01"}},
    {"trailing-bytes", 0, 3, 0, 0, NULL, RAW, 0, 0, 0, SKOG_EFORMAT,
     {"trailing garbage", "3 bytes", "found 495"}},
};

static size_t mutate(const unsigned char *base, size_t base_size, const bad_case *c,
                     unsigned char *buf) {
  size_t size = base_size;
  memcpy(buf, base, base_size);
  if (c->patch_len) {
    if (c->kind == RAW)
      memcpy(buf + c->at, c->patch, c->patch_len);
    else if (c->kind == U32)
      put_u32(buf + c->at, (uint32_t)c->u);
    else if (c->kind == U64)
      put_u64(buf + c->at, c->u);
    else
      put_f64(buf + c->at, c->f);
  }
  if (c->fix_crc) fix_checksum(buf, size);
  for (size_t k = 0; k < c->append; k++) buf[size++] = (unsigned char)(0xA0 + k);
  if (c->truncate_to) size = c->truncate_to == EMPTY_FILE ? 0 : c->truncate_to;
  return size;
}

static void check_rejection(const bad_case *c, int rc, const skog_terrain *t,
                            const skog_error *err, const char *name) {
  if (rc != c->code || t != NULL || err->code != c->code || !strstr(err->message, name)) {
    print_error("case %s: returned %d, expected %d; message \"%s\" should name %s\n", c->name, rc,
                c->code, err->message, name);
    fail();
  }
  if (strchr(err->message, '\n')) {
    print_error("case %s: message is not one line: %s\n", c->name, err->message);
    fail();
  }
  for (int w = 0; w < 3 && c->words[w]; w++)
    if (!strstr(err->message, c->words[w])) {
      print_error("case %s: message \"%s\" lacks \"%s\"\n", c->name, err->message, c->words[w]);
      fail();
    }
}

static void damaged_files_are_refused_with_the_fault_named(void **state) {
  size_t base_size;
  unsigned char *base = base_file(*state, &base_size);
  skog_terrain *t = NULL;
  skog_error err;
  /* The unmutated base loads, so each case fails for its mutation alone. */
  assert_skog_ok(skog_terrain_load_memory(base, base_size, "base", &t, &err), &err);
  skog_terrain_free(t);
  unsigned char *buf = malloc(base_size + 64);
  for (size_t k = 0; k < sizeof bad_cases / sizeof bad_cases[0]; k++) {
    const bad_case *c = &bad_cases[k];
    size_t size = mutate(base, base_size, c, buf);
    /* Exactly the bytes of the case, so that ASan sees any over-read. */
    unsigned char *exact = malloc(size ? size : 1);
    memcpy(exact, buf, size);
    char name[64];
    snprintf(name, sizeof name, "%s.grid", c->name);
    t = (skog_terrain *)1;
    int rc = skog_terrain_load_memory(exact, size, name, &t, &err);
    check_rejection(c, rc, t, &err, name);
    /* The file loader names the path and gives the same verdict. */
    char *path = path_in(*state, name);
    write_all(path, exact, size);
    t = (skog_terrain *)1;
    rc = skog_terrain_load(path, &t, &err);
    check_rejection(c, rc, t, &err, path);
    unlink(path);
    free(path);
    free(exact);
  }
  free(buf);
  free(base);
}

static void every_truncation_is_refused(void **state) {
  size_t base_size;
  unsigned char *base = base_file(*state, &base_size);
  skog_error err;
  for (size_t size = 0; size < base_size; size++) {
    unsigned char *exact = malloc(size ? size : 1);
    memcpy(exact, base, size);
    skog_terrain *t = (skog_terrain *)1;
    assert_int_equal(skog_terrain_load_memory(exact, size, "cut.grid", &t, &err), SKOG_EFORMAT);
    assert_null(t);
    assert_non_null(strstr(err.message, "cut.grid: truncated"));
    free(exact);
  }
  free(base);
}

static void every_single_bit_flip_is_refused(void **state) {
  size_t base_size;
  unsigned char *base = base_file(*state, &base_size);
  skog_error err;
  /* CRC-32C detects every single-bit error; some flips are caught earlier
   * by a header check, but none may load. */
  for (size_t bit = 0; bit < 8 * base_size; bit++) {
    base[bit / 8] ^= (unsigned char)(1u << (bit % 8));
    skog_terrain *t = NULL;
    int rc = skog_terrain_load_memory(base, base_size, "flip.grid", &t, &err);
    if (rc == SKOG_OK || t) {
      print_error("flip of bit %zu loaded\n", bit);
      fail();
    }
    assert_non_null(strstr(err.message, "flip.grid: "));
    base[bit / 8] ^= (unsigned char)(1u << (bit % 8));
  }
  free(base);
}

static void memory_arguments_are_checked(void **state) {
  (void)state;
  skog_terrain *t = NULL;
  skog_error err;
  assert_int_equal(skog_terrain_load_memory("SKOG", 4, "x", NULL, &err), SKOG_EINVAL);
  assert_int_equal(skog_terrain_load_memory(NULL, 4, "x", &t, &err), SKOG_EINVAL);
  assert_int_equal(skog_terrain_load_memory(NULL, 0, NULL, &t, &err), SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "(memory): truncated header"));
  assert_null(t);
  /* A NULL err is allowed everywhere. */
  assert_int_equal(skog_terrain_load_memory("nope", 4, NULL, &t, NULL), SKOG_EFORMAT);
}

/* --- files on disk ------------------------------------------------------------- */

static void missing_file_is_an_io_error_naming_the_path(void **state) {
  char *path = path_in(*state, "no-such-file.grid");
  skog_terrain *t = (skog_terrain *)1;
  skog_error err;
  assert_int_equal(skog_terrain_load(path, &t, &err), SKOG_EIO);
  assert_null(t);
  assert_non_null(strstr(err.message, path));
  assert_non_null(strstr(err.message, "cannot open"));
  /* A directory is not a grid file either. */
  assert_int_equal(skog_terrain_load(*state, &t, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, "not a regular file"));
  free(path);
}

static void save_into_a_missing_directory_leaves_nothing(void **state) {
  skog_error err;
  grid_recipe r = {0, 0, 0, NULL};
  skog_terrain *t = make_grid(3, 3, &r);
  char *path = path_in(*state, "missing-dir/out.grid");
  assert_int_equal(skog_terrain_save(t, path, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, path));
  struct stat st;
  assert_int_not_equal(stat(path, &st), 0);
  char names[512];
  list_dir(*state, names, sizeof names);
  assert_string_equal(names, "");
  free(path);
  skog_terrain_free(t);
}

static void save_replaces_atomically_and_leaves_no_temp_file(void **state) {
  skog_error err;
  grid_recipe r1 = {0, 0, 0, "first"}, r2 = {1, 1, 1, "second"};
  skog_terrain *a = make_grid(5, 4, &r1), *b = make_grid(6, 3, &r2), *back = NULL;
  char *path = path_in(*state, "out.grid");
  char names[512];
  assert_skog_ok(skog_terrain_save(a, path, &err), &err);
  list_dir(*state, names, sizeof names);
  assert_string_equal(names, "out.grid");
  /* Overwriting an existing file: the new content, still one entry. */
  assert_skog_ok(skog_terrain_save(b, path, &err), &err);
  list_dir(*state, names, sizeof names);
  assert_string_equal(names, "out.grid");
  assert_skog_ok(skog_terrain_load(path, &back, &err), &err);
  assert_identical(b, back);
  skog_terrain_free(back);
  unlink(path);
  /* A failed rename (the target is a directory) removes the temp file. */
  assert_int_equal(mkdir(path, 0700), 0);
  assert_int_equal(skog_terrain_save(a, path, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, "rename failed"));
  list_dir(*state, names, sizeof names);
  assert_string_equal(names, "out.grid");
  rmdir(path);
  free(path);
  skog_terrain_free(a), skog_terrain_free(b);
}

static void only_valid_grids_are_saved(void **state) {
  skog_error err;
  skog_terrain *plane = NULL;
  char *path = path_in(*state, "plane.grid");
  assert_skog_ok(skog_terrain_create_plane(0, 0.1, 0, 0.7, &plane, &err), &err);
  assert_int_equal(skog_terrain_save(plane, path, &err), SKOG_EUNSUPPORTED);
  assert_non_null(strstr(err.message, "only grid terrains"));
  assert_non_null(strstr(err.message, "plane"));
  skog_terrain_free(plane);
  /* Provenance that is not UTF-8 (Latin-1 "å") would not load back. */
  grid_recipe r = {0, 0, 0, "M\xE5lilla"};
  skog_terrain *t = make_grid(3, 3, &r);
  assert_int_equal(skog_terrain_save(t, path, &err), SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "UTF-8"));
  char names[512];
  list_dir(*state, names, sizeof names);
  assert_string_equal(names, "");
  assert_int_equal(skog_terrain_save(NULL, path, &err), SKOG_EINVAL);
  assert_int_equal(skog_terrain_save(t, NULL, &err), SKOG_EINVAL);
  skog_terrain_free(t);
  free(path);
}

/* Messages a user can read: an extent beyond the limit in full digits (at
 * %g both ends and the limit printed as 1e+09), a bad node with its column
 * and row. */
static void limits_are_named_readably(void **state) {
  (void)state;
  double z[6] = {0, 0, 0, 0, 0, 0};
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = 3, d.ny = 2, d.dx = d.dy = 1, d.z = z;
  d.x0 = 999999999, d.y0 = 0;
  skog_terrain *t = NULL;
  skog_error err;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "x 999999999..1000000001"));
  assert_non_null(strstr(err.message, "within -1e+09..1e+09 m"));
  d.x0 = 0;
  z[4] = 1e308;
  assert_int_equal(skog_terrain_create_grid(&d, &t, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "layer z: node 4 (i 1, j 1) is 1e+308"));
  assert_null(t);
}

/* --- the fuzz seeds ----------------------------------------------------------- */

static int write_corpus(const char *dir) {
  struct {
    const char *name;
    size_t nx, ny;
    grid_recipe r;
  } valid[] = {
      {"valid-3x2", 3, 2, {1, 1, 0, "seed"}},
      {"valid-2x2-cross", 2, 2, {1, 1, 1, NULL}},
      {"valid-4x3-utf8", 4, 3, {0, 0, 0, "M\xC3\xA5lilla \xE2\x80\x93 1997"}},
  };
  skog_error err;
  for (size_t k = 0; k < sizeof valid / sizeof valid[0]; k++) {
    skog_terrain *t = make_grid(valid[k].nx, valid[k].ny, &valid[k].r);
    char *path = path_in(dir, valid[k].name);
    int rc = skog_terrain_save(t, path, &err);
    skog_terrain_free(t);
    if (rc != SKOG_OK) {
      fprintf(stderr, "%s\n", err.message);
      return 1;
    }
    free(path);
  }
  /* A few damaged ones, from the base file. */
  grid_recipe r = {1, 1, 0, BASE_PROV};
  skog_terrain *t = make_grid(BASE_NX, BASE_NY, &r);
  char *base_path = path_in(dir, "invalid-base");
  if (skog_terrain_save(t, base_path, &err) != SKOG_OK) return 1;
  skog_terrain_free(t);
  size_t base_size;
  FILE *f = fopen(base_path, "rb");
  unsigned char base[BASE_SIZE], buf[BASE_SIZE + 64];
  base_size = fread(base, 1, sizeof base, f);
  fclose(f);
  unlink(base_path);
  free(base_path);
  static const char *const pick[] = {"cut-in-layers", "version-99", "bad-checksum-layer",
                                     "nx-1", "nan-in-z", "provenance-not-utf8",
                                     "trailing-bytes"};
  for (size_t p = 0; p < sizeof pick / sizeof pick[0]; p++)
    for (size_t k = 0; k < sizeof bad_cases / sizeof bad_cases[0]; k++) {
      if (strcmp(bad_cases[k].name, pick[p]) != 0) continue;
      size_t size = mutate(base, base_size, &bad_cases[k], buf);
      char name[64];
      snprintf(name, sizeof name, "invalid-%s", pick[p]);
      char *path = path_in(dir, name);
      f = fopen(path, "wb");
      fwrite(buf, 1, size, f);
      fclose(f);
      free(path);
    }
  return 0;
}

int main(int argc, char **argv) {
  if (argc == 3 && !strcmp(argv[1], "--write-corpus")) return write_corpus(argv[2]);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(crc32c_matches_published_check_values),
      cmocka_unit_test(crc32c_slicing_equals_bitwise_in_any_pieces),
      cmocka_unit_test(crc32c_add_zeros_equals_adding_zeros),
      cmocka_unit_test_setup_teardown(layout_is_as_documented, make_scratch, remove_scratch),
      cmocka_unit_test_setup_teardown(round_trip_is_bit_exact_with_derived_cross, make_scratch,
                                      remove_scratch),
      cmocka_unit_test_setup_teardown(round_trip_is_bit_exact_with_explicit_cross, make_scratch,
                                      remove_scratch),
      cmocka_unit_test_setup_teardown(round_trip_is_bit_exact_with_derived_slopes_and_no_provenance,
                                      make_scratch, remove_scratch),
      cmocka_unit_test_setup_teardown(damaged_files_are_refused_with_the_fault_named, make_scratch,
                                      remove_scratch),
      cmocka_unit_test_setup_teardown(every_truncation_is_refused, make_scratch, remove_scratch),
      cmocka_unit_test_setup_teardown(every_single_bit_flip_is_refused, make_scratch,
                                      remove_scratch),
      cmocka_unit_test(memory_arguments_are_checked),
      cmocka_unit_test_setup_teardown(missing_file_is_an_io_error_naming_the_path, make_scratch,
                                      remove_scratch),
      cmocka_unit_test_setup_teardown(save_into_a_missing_directory_leaves_nothing, make_scratch,
                                      remove_scratch),
      cmocka_unit_test_setup_teardown(save_replaces_atomically_and_leaves_no_temp_file,
                                      make_scratch, remove_scratch),
      cmocka_unit_test_setup_teardown(only_valid_grids_are_saved, make_scratch, remove_scratch),
      cmocka_unit_test(limits_are_named_readably),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
