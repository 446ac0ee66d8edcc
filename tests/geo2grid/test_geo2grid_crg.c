/* geo2grid's OpenCRG reader and writer: the four data formats (text LDFI,
 * LRFI, binary big-endian KDBI, KRBI) of one road read to bit-identical
 * surveys; curved reference lines (a phi channel), slope and banking
 * against closed forms; NaN cells; damaged binary files refused with one
 * line; the tool's writer read back; a curved road rasterised with the
 * cells off the road outside the survey. The files are written here. */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#include "g2g.h"
#include "g2g_interp.h"
#include "g2g_pipeline.h"
#include "g2g_read.h"
#include "g2g_write.h"

/* A growing byte buffer. */
typedef struct {
  char *s;
  size_t n, cap;
} buf;

static void put(buf *b, const void *p, size_t n) {
  if (b->n + n + 1 > b->cap) {
    b->cap = 2 * (b->n + n + 1) + 1024;
    b->s = realloc(b->s, b->cap);
  }
  memcpy(b->s + b->n, p, n);
  b->n += n;
  b->s[b->n] = '\0';
}

static void putf(buf *b, const char *fmt, ...) G2G_PRINTF(2, 3);
static void putf(buf *b, const char *fmt, ...) {
  char line[512];
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  put(b, line, (size_t)n);
}

static void put_big_endian(buf *b, double v, int dbl) {
  unsigned char c[8];
  if (dbl) {
    uint64_t u;
    memcpy(&u, &v, 8);
    for (int k = 7; k >= 0; k--, u >>= 8) c[k] = (unsigned char)u;
    put(b, c, 8);
  } else {
    float f = (float)v;
    uint32_t u;
    memcpy(&u, &f, 4);
    for (int k = 3; k >= 0; k--, u >>= 8) c[k] = (unsigned char)u;
    put(b, c, 4);
  }
}

/* A road: rows x (extra + longs) values, the extra channels first (phi,
 * slope, banking as asked), long sections at v = -w/2 .. w/2. */
typedef struct {
  size_t rows, longs;
  int phi, slope, bank; /* channels present */
  double du, width, x0, y0, phi0, z0;
  double *value; /* rows x channels */
} road;

static int channels(const road *r) { return r->phi + r->slope + r->bank + (int)r->longs; }

/* The file in a format: "LDFI", "LRFI", "KDBI", "KRBI". */
static buf road_file(const road *r, const char *format) {
  buf b = {0};
  int text = format[2] == 'F', dbl = format[1] == 'D';
  putf(&b, "$CT\ntest road\n$ROAD_CRG\n");
  putf(&b, "REFERENCE_LINE_START_U   = 0\nREFERENCE_LINE_END_U     = %.17g\n",
       (double)(r->rows - 1) * r->du);
  putf(&b, "REFERENCE_LINE_START_X   = %.17g\nREFERENCE_LINE_START_Y   = %.17g\n", r->x0, r->y0);
  putf(&b, "REFERENCE_LINE_START_PHI = %.17g\nREFERENCE_LINE_START_Z   = %.17g\n", r->phi0, r->z0);
  putf(&b, "REFERENCE_LINE_INCREMENT = %.17g\n", r->du);
  putf(&b, "LONG_SECTION_V_RIGHT     = %.17g\nLONG_SECTION_V_LEFT      = %.17g\n",
       -r->width / 2, r->width / 2);
  putf(&b, "LONG_SECTION_V_INCREMENT = %.17g\n", r->width / (double)(r->longs - 1));
  putf(&b, "$!*****\n$ROAD_CRG_OPTS\nBORDER_MODE_U = 2\n* a comment\n$KD_Definition\n#:%s\n",
       format);
  if (r->phi) putf(&b, "D:reference line phi,rad\n");
  if (r->slope) putf(&b, "D:reference line slope,m/m\n");
  if (r->bank) putf(&b, "D:reference line banking,m/m   ! a comment\n");
  for (size_t j = 0; j < r->longs; j++) putf(&b, "D:long section %zu,m\n", j + 1);
  putf(&b, "$$$$$$$$$$$$$$$$$$20$$$$$$$$$$$$$$$$$$40$$$$$$$$$$$$$$$$$$60$$$$$$$$$$$$$$$$$$80\n");
  int nc = channels(r), per = dbl ? 4 : 8;
  for (size_t i = 0; i < r->rows; i++)
    for (int k = 0; k < nc; k++) {
      double v = r->value[i * (size_t)nc + (size_t)k];
      if (!text) {
        put_big_endian(&b, v, dbl);
        continue;
      }
      if (isnan(v)) putf(&b, dbl ? "%20s" : "%10s", "*missing*");
      else putf(&b, dbl ? "%20.13E" : "%10.3E", v);
      if (k % per == per - 1 || k + 1 == nc) putf(&b, "\n");
    }
  if (!text)
    for (size_t bytes = r->rows * (size_t)nc * (dbl ? 8u : 4u); bytes % 80; bytes += dbl ? 8u : 4u)
      put_big_endian(&b, NAN, dbl);
  return b;
}

static int read_road(const buf *b, g2g_mesh *m, g2g_diag *d) {
  g2g_mesh_init(m);
  memset(d, 0, sizeof *d);
  d->quiet = 1;
  return g2g_read_crg("road.crg", b->s, b->n, m, d);
}

/* A winding road (heading 0.3 sin(u / 7)), with slope and banking, and
 * some NaN cells; values that the format at hand holds exactly (k / 8:
 * four digits for LRFI; k / 1024 for LDFI and both binaries). */
static road winding(int exact_in_four_digits) {
  road r = {.rows = 61, .longs = 9, .phi = 1, .slope = 1, .bank = 1, .du = 0.5, .width = 4,
            .x0 = 1000, .y0 = 2000, .phi0 = 0, .z0 = 10};
  int nc = channels(&r);
  r.value = calloc(r.rows * (size_t)nc, sizeof *r.value);
  double q = exact_in_four_digits ? 8 : 1024;
  for (size_t i = 0; i < r.rows; i++) {
    double *row = r.value + i * (size_t)nc;
    row[0] = round(q * 0.3 * sin((double)i * r.du / 7)) / q;
    row[1] = round(q * 0.02 * cos((double)i / 9)) / q;
    row[2] = round(q * 0.05 * sin((double)i / 11)) / q;
    for (size_t j = 0; j < r.longs; j++)
      row[3 + j] = (i * 7 + j * 3) % 23 == 0 ? NAN : round(q * 0.1 * sin((double)(i + 2 * j))) / q;
  }
  return r;
}

/* Text and binary of the same road: bit-identical surveys, doubles and
 * reals alike. */
static void test_crg_encodings_bit_exact(void **state) {
  (void)state;
  const char *pairs[2][2] = {{"LDFI", "KDBI"}, {"LRFI", "KRBI"}};
  for (int p = 0; p < 2; p++) {
    road r = winding(p == 1);
    g2g_mesh a, b;
    g2g_diag d;
    buf ta = road_file(&r, pairs[p][0]), tb = road_file(&r, pairs[p][1]);
    int rc = read_road(&ta, &a, &d);
    if (rc) print_error("%s: %s\n", pairs[p][0], d.error);
    assert_int_equal(rc, 0);
    rc = read_road(&tb, &b, &d);
    if (rc) print_error("%s: %s\n", pairs[p][1], d.error);
    assert_int_equal(rc, 0);
    assert_int_equal(a.npts, b.npts);
    assert_int_equal(a.ntri, b.ntri);
    assert_true(a.npts < r.rows * r.longs); /* the NaN cells are holes */
    assert_memory_equal(a.pts, b.pts, a.npts * sizeof *a.pts);
    assert_memory_equal(a.tri, b.tri, a.ntri * sizeof *a.tri);
    print_message("%s and %s: %zu points, %zu triangles, bit-identical\n", pairs[p][0],
                  pairs[p][1], a.npts, a.ntri);
    g2g_mesh_free(&a);
    g2g_mesh_free(&b);
    free(ta.s);
    free(tb.s);
    free(r.value);
  }
}

/* Closed forms. A straight road at 30 degrees with constant slope and
 * banking channels: each node at the rotation of (u, v), at height
 * z0 + slope u + bank v + its value. An arc of radius 50 m (heading
 * u / 50): the reference line's nodes on the circle, within the forward
 * integration's error. */
static void test_crg_geometry(void **state) {
  (void)state;
  road r = {.rows = 21, .longs = 3, .phi = 1, .slope = 1, .bank = 1, .du = 1, .width = 2,
            .x0 = 5, .y0 = -3, .phi0 = 0.5235987755982988, .z0 = 1};
  int nc = channels(&r);
  r.value = calloc(r.rows * (size_t)nc, sizeof *r.value);
  for (size_t i = 0; i < r.rows; i++) {
    double *row = r.value + i * (size_t)nc;
    row[0] = r.phi0;
    row[1] = 0.03;
    row[2] = -0.1;
    for (size_t j = 0; j < r.longs; j++) row[3 + j] = 0.01 * (double)j;
  }
  buf t = road_file(&r, "KDBI");
  g2g_mesh m;
  g2g_diag d;
  assert_int_equal(read_road(&t, &m, &d), 0);
  assert_int_equal(m.npts, r.rows * r.longs);
  double c = cos(r.phi0), s = sin(r.phi0), worst = 0;
  for (size_t i = 0; i < r.rows; i++)
    for (size_t j = 0; j < r.longs; j++) {
      const g2g_point *p = &m.pts[i * r.longs + j];
      double u = (double)i * r.du, v = -1 + (double)j;
      worst = fmax(worst, fabs(p->x - (r.x0 + u * c - v * s)));
      worst = fmax(worst, fabs(p->y - (r.y0 + u * s + v * c)));
      worst = fmax(worst, fabs(p->z - (r.z0 + 0.03 * u - 0.1 * v + 0.01 * (double)j)));
    }
  assert_true(worst < 1e-12);
  g2g_mesh_free(&m);
  free(t.s);
  /* The arc: 100 steps of 0.1 m, heading u / R. */
  const double R = 50;
  road a = {.rows = 101, .longs = 3, .phi = 1, .du = 0.1, .width = 2, .x0 = 0, .y0 = 0};
  nc = channels(&a);
  a.value = calloc(a.rows * (size_t)nc, sizeof *a.value);
  for (size_t i = 0; i < a.rows; i++) a.value[i * (size_t)nc] = (double)i * a.du / R;
  t = road_file(&a, "LDFI");
  assert_int_equal(read_road(&t, &m, &d), 0);
  double dev = 0;
  for (size_t i = 0; i < a.rows; i++)
    for (size_t j = 0; j < a.longs; j++) {
      const g2g_point *p = &m.pts[i * a.longs + j];
      double v = -1 + (double)j; /* left is towards the centre (0, R) */
      dev = fmax(dev, fabs(hypot(p->x, p->y - R) - (R - v)));
    }
  print_message("arc of radius 50 m, 10 m long: nodes within %.2g m of their circles\n", dev);
  assert_true(dev < a.du * a.du * (double)a.rows / R + 1e-9); /* Euler: du^2 / R a step */
  g2g_mesh_free(&m);
  free(t.s);
  free(a.value);
  free(r.value);
}

/* Damaged binary files: one line each, naming the file and the fault. */
static void test_crg_damaged_binary(void **state) {
  (void)state;
  road r = winding(0);
  buf good = road_file(&r, "KRBI");
  g2g_mesh m;
  g2g_diag d;
  assert_int_equal(read_road(&good, &m, &d), 0);
  g2g_mesh_free(&m);
  struct {
    size_t cut;      /* bytes cut off the end */
    long poke;       /* a padding byte set to 0 (offset from the end), or -1 */
    const char *says;
  } cases[] = {{40, -1, "REFERENCE_LINE_END_U needs"},
               {good.n / 2, -1, "REFERENCE_LINE_END_U needs"},
               {0, 1, "are not NaN padding"}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    buf bad = {0};
    put(&bad, good.s, good.n - cases[k].cut);
    if (cases[k].poke >= 0) {
      /* the last value (padding, since 61 x 12 x 4 is not a multiple of 80) */
      memset(bad.s + bad.n - 4, 0, 4);
    }
    assert_int_not_equal(read_road(&bad, &m, &d), 0);
    print_message("damaged KRBI %zu: %s\n", k, d.error);
    assert_non_null(strstr(d.error, "road.crg:"));
    assert_non_null(strstr(d.error, cases[k].says));
    assert_null(strchr(d.error, '\n'));
    g2g_mesh_free(&m);
    free(bad.s);
  }
  free(good.s);
  free(r.value);
}

/* The tool's writer in each format, read back: the same heights at the
 * same nodes (to the format's precision). */
static void test_crg_writer_formats(void **state) {
  (void)state;
  g2g_mesh m;
  g2g_mesh_init(&m);
  for (int j = 0; j <= 10; j++)
    for (int i = 0; i <= 20; i++)
      g2g_mesh_add_point(&m, 0.1 * i, 0.1 * j, 0.05 * sin(i * 0.7) * cos(j * 0.3), -1);
  g2g_options o;
  memset(&o, 0, sizeof o);
  o.cell = 0.05;
  o.method = G2G_CLOUGH_TOCHER;
  g2g_result r;
  g2g_diag d = {.quiet = 1};
  assert_int_equal(g2g_run(&m, &o, &r, &d), 0);
  const char *names[4] = {"LDFI", "LRFI", "KDBI", "KRBI"};
  double tol[4] = {1e-14, 1e-4, 1e-15, 1e-7}; /* x to 1e-12 m (the sum of increments) */
  for (int f = 0; f < 4; f++) {
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    assert_non_null(out);
    assert_int_equal(g2g_crg_format(names[f]), f);
    g2g_write_crg(out, &r, "test", f);
    fclose(out);
    g2g_mesh back;
    g2g_mesh_init(&back);
    g2g_diag db = {.quiet = 1};
    int rc = g2g_read_crg("out.crg", text, len, &back, &db);
    if (rc) print_error("%s: %s\n", names[f], db.error);
    assert_int_equal(rc, 0);
    assert_int_equal(back.npts, r.grid.nx * r.grid.ny);
    double worst = 0;
    for (size_t i = 0; i < r.grid.nx; i++)
      for (size_t j = 0; j < r.grid.ny; j++) {
        const g2g_point *p = &back.pts[i * r.grid.ny + j];
        worst = fmax(worst, fabs(p->z - r.grid.z[j * r.grid.nx + i]));
        worst = fmax(worst, fabs(p->x - (r.x0 + (double)i * r.grid.dx)) * 1e-3);
      }
    print_message("--crg-format %s: read back within %.3g m\n", names[f], worst);
    assert_true(worst <= tol[f]);
    g2g_mesh_free(&back);
    free(text);
  }
  g2g_result_free(&r);
}

/* A curved road on the grid: nodes on the road take its surface, nodes
 * off it (the inside of the bend) are outside the survey. */
static void test_crg_curved_road_rasterised(void **state) {
  (void)state;
  road a = {.rows = 158, .longs = 5, .phi = 1, .du = 0.1, .width = 3, .x0 = 0, .y0 = 0};
  int nc = channels(&a);
  a.value = calloc(a.rows * (size_t)nc, sizeof *a.value);
  for (size_t i = 0; i < a.rows; i++) a.value[i * (size_t)nc] = (double)i * a.du / 10; /* R 10 m, 90 deg */
  buf t = road_file(&a, "KRBI");
  g2g_mesh m;
  g2g_diag d;
  assert_int_equal(read_road(&t, &m, &d), 0);
  g2g_options o;
  memset(&o, 0, sizeof o);
  o.cell = 0.1;
  o.method = G2G_AUTO;
  g2g_result r;
  assert_int_equal(g2g_run(&m, &o, &r, &d), 0);
  assert_int_equal(r.method, G2G_LINEAR);
  size_t inside = 0;
  for (size_t k = 0; k < r.grid.nx * r.grid.ny; k++) inside += r.grid.owner[k] >= 0;
  /* The quarter annulus 8.5 m to 11.5 m about (0, 10): 3 m x 15.7 m. */
  double area = inside * o.cell * o.cell;
  print_message("curved road: %zu of %zu nodes on the road (%.1f m^2 of 47.1)\n", inside,
                r.grid.nx * r.grid.ny, area);
  assert_true(fabs(area - 3 * 0.5 * 3.14159265 * 10) < 3);
  /* (3, 7): inside the bend, off the road */
  size_t i = (size_t)lround((3 - r.x0) / o.cell), j = (size_t)lround((7 - r.y0) / o.cell);
  assert_true(r.grid.owner[j * r.grid.nx + i] < 0);
  g2g_result_free(&r);
  free(t.s);
  free(a.value);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_crg_encodings_bit_exact),
      cmocka_unit_test(test_crg_geometry),
      cmocka_unit_test(test_crg_damaged_binary),
      cmocka_unit_test(test_crg_writer_formats),
      cmocka_unit_test(test_crg_curved_road_rasterised),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
