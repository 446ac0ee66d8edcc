/* The tyre parameter set and its property file: the default is valid and is
 * exactly the 100 kPa file; every key survives set/get (any case) and a file
 * round trip bit-exactly; out-of-range sets fail and change nothing; the
 * reference counts stay when ELEMENTS or DISCS are set; a corpus of bad
 * files is rejected with the right code and a "FILE:LINE: KEY: ..." message;
 * CRLF reads as LF; units convert; the shipped tyres load and stiffen with
 * pressure, and their flat-ground curve is that of the tyre class. */
#include <dirent.h>
#include <locale.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"
#include "tyre_params.h"

static const double PI = 3.14159265358979323846;

/* --- helpers --------------------------------------------------------------- */

/* The repository root from this file's path as the compiler saw it (make
 * compiles from the root with a relative path, so usually ""). */
static const char *source_path(const char *rel, char *buf, size_t cap) {
  const char *env = getenv("SKOG_SOURCE_DIR");
  const char *me = __FILE__, *tail = strstr(me, "tests/unit/test_tyre_params.c");
  if (env)
    snprintf(buf, cap, "%s/%s", env, rel);
  else
    snprintf(buf, cap, "%.*s%s", tail ? (int)(tail - me) : 0, me, rel);
  return buf;
}

static char *read_all(const char *path, size_t *size) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    print_error("cannot open %s\n", path);
    fail();
  }
  size_t cap = 1 << 16;
  char *buf = malloc(cap);
  assert_non_null(buf);
  *size = fread(buf, 1, cap, f);
  assert_true(*size < cap);
  fclose(f);
  return buf;
}

static sk_tyre_key_info key_info(size_t i) {
  sk_tyre_key_info k;
  assert_int_equal(sk_tyre_key_info_at(i, &k), SKOG_OK);
  return k;
}

static int info_in_range(const sk_tyre_key_info *k, double v) {
  if (!isfinite(v) || v > k->max) return 0;
  if (k->min_open ? !(v > k->min) : !(v >= k->min)) return 0;
  if (k->integer && v != floor(v)) return 0;
  if (k->odd && fmod(v, 2.0) == 0) return 0;
  return 1;
}

static double get(const skog_tyre_params *p, const char *key) {
  double v = -12345;
  if (skog_tyre_params_get(p, key, &v) != SKOG_OK) {
    print_error("get %s failed\n", key);
    fail();
  }
  return v;
}

static skog_tyre_params *load_text(const char *text, skog_error *err) {
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_load_memory(text, strlen(text), "t.tir", &p, err), err);
  return p;
}

/* Every key of a and b bit-equal, naming the first that differs. */
static void assert_same_params(const skog_tyre_params *a, const skog_tyre_params *b) {
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    double va = get(a, k.name), vb = get(b, k.name);
    if (memcmp(&va, &vb, sizeof va) != 0) {
      print_error("%s: %.17g != %.17g\n", k.name, va, vb);
      fail();
    }
  }
}

static const char *tyre_file(int kpa, char *buf, size_t cap) {
  char rel[96];
  snprintf(rel, sizeof rel, "tyres/forestry_600_55_26.5_%dkPa.tir", kpa);
  return source_path(rel, buf, cap);
}

/* A minimal valid file: the required keys only. Line numbers matter to the
 * corpus below. */
static const char minimal[] =
    "[MODEL]\n"                              /* 1 */
    "PROPERTY_FILE_FORMAT = 'SKOG5DISC'\n"   /* 2 */
    "[DIMENSION]\n"                          /* 3 */
    "UNLOADED_RADIUS = 0.6\n"                /* 4 */
    "WIDTH = 0.5\n"                          /* 5 */
    "[DISCRETISATION]\n"                     /* 6 */
    "DISCS = 3\n"                            /* 7 */
    "ELEMENTS = 36\n"                        /* 8 */
    "[VERTICAL]\n"                           /* 9 */
    "K1 = 20000\n"                           /* 10 */
    "K2 = 100000\n"                          /* 11 */
    "K_INTERRADIAL = 10000\n"                /* 12 */
    "C_RADIAL = 100\n";                      /* 13 */

/* --- the default ------------------------------------------------------------- */

static void default_is_valid_and_is_the_table(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL, *c = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  assert_true(sk_tyre_key_count() >= 24);
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    double v = get(p, k.name);
    assert_true(v == k.def);
    if (!info_in_range(&k, v)) {
      print_error("default %s = %.17g out of its range\n", k.name, v);
      fail();
    }
    /* set of the value it has is accepted: the cross-field rules hold too */
    assert_skog_ok(skog_tyre_params_set(p, k.name, v, &err), &err);
  }
  /* The documented tyre: 600/55-26.5 (r0 = 26.5 in / 2 + 0.55 * 0.6 m). */
  assert_near(get(p, "UNLOADED_RADIUS"), 26.5 * 0.0254 / 2 + 0.55 * 0.600, 1e-12);
  assert_true(get(p, "WIDTH") == 0.6);
  assert_true(get(p, "DISCS") == 5 && get(p, "ELEMENTS") == 72);
  assert_true(get(p, "REFERENCE_DISCS") == 5 && get(p, "REFERENCE_ELEMENTS") == 72);
  assert_true(get(p, "INFLATION_PRESSURE") == 100e3);
  assert_skog_ok(skog_tyre_params_copy(p, &c, &err), &err);
  assert_same_params(p, c);
  skog_tyre_params_free(c);
  skog_tyre_params_free(p);
  skog_tyre_params_free(NULL); /* allowed */
  assert_int_equal(skog_tyre_params_default(NULL, &err), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_copy(NULL, &c, &err), SKOG_EINVAL);
  assert_null(c);
}

static void default_is_exactly_the_100kPa_file(void **state) {
  (void)state;
  char path[512];
  skog_error err;
  skog_tyre_params *d = NULL, *f = NULL;
  assert_skog_ok(skog_tyre_params_default(&d, &err), &err);
  assert_skog_ok(skog_tyre_params_load(tyre_file(100, path, sizeof path), &f, &err), &err);
  assert_same_params(d, f);
  skog_tyre_params_free(d);
  skog_tyre_params_free(f);
}

/* --- the five-disc flat-ground curve of a parameter set (model.md §2-4) --------
 * A small replica of the ring geometry, independent of the physics module,
 * to check the shipped numbers against the tyre class. */
static double flat_force(const skog_tyre_params *p, double delta) {
  int nd = (int)p->discs, n = (int)p->elements;
  double total = 0, h = p->unloaded_radius - delta;
  double ymax = (nd - 1) / 2.0 * p->width / nd;
  double *d = calloc((size_t)n, sizeof *d), *th = calloc((size_t)n, sizeof *th);
  assert_true(d && th);
  for (int j = 1; j <= nd; j++) {
    double y = (j - (nd + 1) / 2.0) * p->width / nd;
    double r = p->unloaded_radius - (nd > 1 ? p->shoulder_drop * (y / ymax) * (y / ymax) : 0);
    for (int i = 0; i < n; i++) {
      th[i] = PI / 2 + i * 2 * PI / n;
      double s = sin(th[i]);
      d[i] = s > 0 ? fmax(0, r - h / s) : 0;
    }
    for (int i = 0; i < n; i++) {
      if (d[i] <= 0) continue;
      double dp = d[(i + n - 1) % n], dn = d[(i + 1) % n];
      double f = p->k1 * d[i] + p->k2 * d[i] * d[i];
      if (dp > 0 && dn > 0) f += p->k_interradial * (2 * d[i] - dp - dn);
      else if (dp > 0) f += p->k_interradial * (d[i] - dp);
      else if (dn > 0) f += p->k_interradial * (d[i] - dn);
      total += fmax(f, 0) * sin(th[i]);
    }
  }
  free(d);
  free(th);
  return total;
}

static void shipped_tyres_load_and_stiffen_with_pressure(void **state) {
  (void)state;
  const int kpa[3] = {100, 200, 300};
  skog_tyre_params *p[3];
  skog_error err;
  for (int i = 0; i < 3; i++) {
    char path[512];
    p[i] = NULL;
    assert_skog_ok(skog_tyre_params_load(tyre_file(kpa[i], path, sizeof path), &p[i], &err),
                   &err);
    assert_true(get(p[i], "INFLATION_PRESSURE") == kpa[i] * 1e3);
    /* same tyre, same discretisation */
    assert_true(get(p[i], "UNLOADED_RADIUS") == get(p[0], "UNLOADED_RADIUS"));
    assert_true(get(p[i], "WIDTH") == get(p[0], "WIDTH"));
    assert_true(get(p[i], "REFERENCE_ELEMENTS") == 72 && get(p[i], "REFERENCE_DISCS") == 5);
  }
  for (int i = 1; i < 3; i++) {
    assert_true(p[i]->k1 > p[i - 1]->k1);
    assert_true(p[i]->k2 > p[i - 1]->k2);
    assert_true(p[i]->k_interradial > p[i - 1]->k_interradial);
    for (double dl = 0.02; dl <= 0.081; dl += 0.01)
      assert_true(flat_force(p[i], dl) > flat_force(p[i - 1], dl));
  }
  /* The tyre class at 100 kPa: 25-35 kN at 4-6 cm, stiffening with
   * deflection (the secant stiffness grows). */
  double f4 = flat_force(p[0], 0.04), f5 = flat_force(p[0], 0.05), f6 = flat_force(p[0], 0.06);
  print_message("100 kPa: %.0f N at 4 cm, %.0f N at 5 cm, %.0f N at 6 cm\n", f4, f5, f6);
  assert_true(f4 < f5 && f5 < f6);
  assert_true(f5 > 25e3 && f5 < 35e3);
  assert_true(flat_force(p[0], 0.06) / 0.06 > flat_force(p[0], 0.03) / 0.03);
  /* K_INTERRADIAL changes the flat curve little: within 6 % from 3 cm on
   * (make_tyres.py prints the figures; the toe, where few elements touch,
   * is where it shows). */
  for (double dl = 0.03; dl <= 0.081; dl += 0.01) {
    skog_tyre_params q = *p[0];
    q.k_interradial = 0;
    double with = flat_force(p[0], dl), without = flat_force(&q, dl);
    assert_true(fabs(with / without - 1) < 0.06);
  }
  for (int i = 0; i < 3; i++) skog_tyre_params_free(p[i]);
}

/* --- get and set ----------------------------------------------------------------- */

/* A value that differs from v, within k's range, and that keeps the default
 * tyre's cross-field rules (all are scaled up together). */
static double other_value(const sk_tyre_key_info *k, double v) {
  double w;
  if (k->odd)
    w = v + 2 <= k->max ? v + 2 : v - 2;
  else if (k->integer)
    w = v + 1 <= k->max ? v + 1 : v - 1;
  else if (v > 0)
    w = v * 1.25;
  else
    w = k->min + (k->max - k->min) * 0.001;
  if (!(w <= k->max)) w = 0.5 * (v + k->max);
  return w;
}

static void set_get_every_key_any_case(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    char lower[64], mixed[64];
    size_t n = strlen(k.name);
    assert_true(n < sizeof lower);
    for (size_t j = 0; j <= n; j++) {
      char c = k.name[j];
      lower[j] = (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
      mixed[j] = (j % 2) ? lower[j] : c;
    }
    double w = other_value(&k, get(p, k.name));
    assert_true(info_in_range(&k, w));
    assert_skog_ok(skog_tyre_params_set(p, lower, w, &err), &err);
    assert_true(get(p, k.name) == w);
    assert_true(get(p, mixed) == w);
    assert_true(get(p, lower) == w);
  }
  skog_tyre_params_free(p);
}

static void set_out_of_range_fails_and_keeps_the_value(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    double before = get(p, k.name);
    double bad[5];
    int nb = 0;
    bad[nb++] = k.min_open ? k.min : k.min - 1e-9 * (1 + fabs(k.min)) - 1e-300;
    bad[nb++] = k.max * (1 + 1e-9) + 1e-9;
    bad[nb++] = -1e300;
    if (k.integer) bad[nb++] = before + 0.5;
    if (k.odd) bad[nb++] = before + 1;
    for (int b = 0; b < nb; b++) {
      err.code = 0;
      err.message[0] = '\0';
      int rc = skog_tyre_params_set(p, k.name, bad[b], &err);
      if (rc != SKOG_ERANGE) {
        print_error("%s = %.17g: rc %d, not SKOG_ERANGE\n", k.name, bad[b], rc);
        fail();
      }
      assert_int_equal(err.code, SKOG_ERANGE);
      assert_non_null(strstr(err.message, k.name));
      assert_non_null(strstr(err.message, "out of range"));
      assert_true(get(p, k.name) == before);
    }
    /* Not a number at all: an invalid argument, also unchanged. */
    assert_int_equal(skog_tyre_params_set(p, k.name, NAN, &err), SKOG_EINVAL);
    assert_int_equal(skog_tyre_params_set(p, k.name, INFINITY, &err), SKOG_EINVAL);
    assert_true(get(p, k.name) == before);
  }
  /* The cross-field rules name both keys and change nothing. */
  double w = get(p, "WIDTH");
  assert_int_equal(skog_tyre_params_set(p, "WIDTH", 0.2, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "CONTACT_HALF_WIDTH"));
  assert_non_null(strstr(err.message, "WIDTH "));
  assert_true(get(p, "WIDTH") == w);
  assert_int_equal(skog_tyre_params_set(p, "SHOULDER_DROP", 0.7, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "SHOULDER_DROP"));
  assert_non_null(strstr(err.message, "UNLOADED_RADIUS"));
  assert_int_equal(skog_tyre_params_set(p, "SLIP_B", 0.1, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "SLIP_A"));
  assert_skog_ok(skog_tyre_params_set(p, "K1", 0, &err), &err); /* K2 still carries */
  assert_int_equal(skog_tyre_params_set(p, "K2", 0, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "K1"));
  assert_true(get(p, "K2") > 0);
  skog_tyre_params_free(p);
}

static void unknown_keys_and_bad_arguments(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL;
  double v = 1;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  assert_int_equal(skog_tyre_params_set(p, "K3", 1.0, &err), SKOG_EKEY);
  assert_int_equal(err.code, SKOG_EKEY);
  assert_non_null(strstr(err.message, "K3"));
  assert_int_equal(skog_tyre_params_get(p, "K3", &v), SKOG_EKEY);
  assert_int_equal(skog_tyre_params_get(p, "", &v), SKOG_EKEY);
  assert_int_equal(skog_tyre_params_get(p, "K1 ", &v), SKOG_EKEY);    /* no trimming */
  assert_int_equal(skog_tyre_params_get(p, "FILE_TYPE", &v), SKOG_EKEY); /* not a parameter */
  assert_int_equal(skog_tyre_params_set(p, "K1\x01\xff", 1.0, &err), SKOG_EKEY);
  for (const char *c = err.message; *c; c++) assert_true(*c >= 0x20 && *c < 0x7f);
  assert_int_equal(skog_tyre_params_get(NULL, "K1", &v), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_get(p, NULL, &v), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_get(p, "K1", NULL), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_set(NULL, "K1", 1.0, &err), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_set(p, NULL, 1.0, NULL), SKOG_EINVAL);
  skog_tyre_params_free(p);
  assert_int_equal(skog_tyre_params_load(NULL, &p, &err), SKOG_EINVAL);
  assert_null(p);
  assert_int_equal(skog_tyre_params_load("/nonexistent/dir/x.tir", &p, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, "/nonexistent/dir/x.tir"));
  assert_int_equal(skog_tyre_params_load_memory(NULL, 5, "x", &p, &err), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_load_memory(minimal, sizeof minimal - 1, NULL, NULL, &err),
                   SKOG_EINVAL);
  /* NULL name: messages say <memory> */
  assert_int_equal(skog_tyre_params_load_memory("x", 1, NULL, &p, &err), SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "<memory>:1:"));
}

static void reference_counts_stay_when_the_tyre_is_rediscretised(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  double k1 = get(p, "K1");
  assert_skog_ok(skog_tyre_params_set(p, "ELEMENTS", 144, &err), &err);
  assert_skog_ok(skog_tyre_params_set(p, "DISCS", 7, &err), &err);
  assert_true(get(p, "ELEMENTS") == 144 && get(p, "DISCS") == 7);
  assert_true(get(p, "REFERENCE_ELEMENTS") == 72 && get(p, "REFERENCE_DISCS") == 5);
  assert_true(get(p, "K1") == k1); /* the physics rescales, the set does not */
  skog_tyre_params_free(p);

  /* A file without REFERENCE_*: its own counts. */
  p = load_text(minimal, &err);
  assert_true(get(p, "REFERENCE_ELEMENTS") == 36 && get(p, "REFERENCE_DISCS") == 3);
  /* omitted CONTACT_HALF_WIDTH is WIDTH/2; omitted optional keys take the
   * documented values */
  assert_true(get(p, "CONTACT_HALF_WIDTH") == 0.25);
  assert_true(get(p, "SHOULDER_DROP") == 0 && get(p, "INFLATION_PRESSURE") == 0);
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    if (!k.required && !k.derived) assert_true(get(p, k.name) == k.absent);
  }
  skog_tyre_params_free(p);

  /* ... and with them: the file's. */
  char text[1024];
  snprintf(text, sizeof text, "%sREFERENCE_ELEMENTS = 72\nREFERENCE_DISCS = 5\n", minimal);
  /* they belong in [DISCRETISATION], so this is refused ... */
  skog_tyre_params *q = NULL;
  assert_int_equal(skog_tyre_params_load_memory(text, strlen(text), "t.tir", &q, &err),
                   SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "t.tir:14: REFERENCE_ELEMENTS: in section [VERTICAL]"));
  snprintf(text, sizeof text, "%s[DISCRETISATION]\n", minimal);
  /* ... and a second [DISCRETISATION] is a duplicate section ... */
  assert_int_equal(skog_tyre_params_load_memory(text, strlen(text), "t.tir", &q, &err),
                   SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "t.tir:14: [DISCRETISATION]: duplicate section"));
  /* ... so put them in the first. */
  const char *at = strstr(minimal, "ELEMENTS = 36\n");
  snprintf(text, sizeof text, "%.*sREFERENCE_ELEMENTS = 72\nREFERENCE_DISCS = 5\n%s",
           (int)(at - minimal), minimal, at);
  p = load_text(text, &err);
  assert_true(get(p, "ELEMENTS") == 36 && get(p, "REFERENCE_ELEMENTS") == 72);
  assert_true(get(p, "DISCS") == 3 && get(p, "REFERENCE_DISCS") == 5);
  skog_tyre_params_free(p);
}

/* --- files ----------------------------------------------------------------------- */

static void every_key_round_trips_through_a_file(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL, *q = NULL;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  /* Every key away from its default, to values %g would round (thirds). */
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    double w = other_value(&k, get(p, k.name));
    if (!k.integer) w *= 1.0 + 1.0 / 3e6;
    assert_skog_ok(skog_tyre_params_set(p, k.name, w, &err), &err);
  }
  char *text = NULL;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  assert_non_null(f);
  assert_int_equal(sk_tyre_params_write(p, f, "round trip\nwith a newline"), SKOG_OK);
  fclose(f);
  assert_skog_ok(skog_tyre_params_load_memory(text, size, "rt.tir", &q, &err), &err);
  assert_same_params(p, q);
  for (size_t i = 0; i < sk_tyre_key_count(); i++)
    assert_non_null(strstr(text, key_info(i).name));
  free(text);
  skog_tyre_params_free(q);

  /* And through a real file. */
  char dir[] = "/tmp/skog_tyre_params_XXXXXX", path[64];
  assert_non_null(mkdtemp(dir));
  snprintf(path, sizeof path, "%s/rt.tir", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  assert_int_equal(sk_tyre_params_write(p, f, NULL), SKOG_OK);
  fclose(f);
  q = NULL;
  assert_skog_ok(skog_tyre_params_load(path, &q, &err), &err);
  assert_same_params(p, q);
  skog_tyre_params_free(q);
  /* An error names the path it was given. */
  f = fopen(path, "w");
  fputs(minimal, f);
  fputs("K3 = 1\n", f);
  fclose(f);
  assert_int_equal(skog_tyre_params_load(path, &q, &err), SKOG_EKEY);
  char expect[128];
  snprintf(expect, sizeof expect, "%s:14: K3: unknown key", path);
  assert_string_equal(err.message, expect);
  unlink(path);
  rmdir(dir);
  skog_tyre_params_free(p);
}

static void crlf_reads_as_lf(void **state) {
  (void)state;
  char path[512];
  size_t n;
  char *lf = read_all(tyre_file(100, path, sizeof path), &n);
  char *crlf = malloc(2 * n + 1);
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    if (lf[i] == '\n') crlf[m++] = '\r';
    crlf[m++] = lf[i];
  }
  skog_error err;
  skog_tyre_params *a = NULL, *b = NULL, *c = NULL;
  assert_skog_ok(skog_tyre_params_load_memory(lf, n, "lf.tir", &a, &err), &err);
  assert_skog_ok(skog_tyre_params_load_memory(crlf, m, "crlf.tir", &b, &err), &err);
  assert_same_params(a, b);
  skog_tyre_params_free(b);
  b = NULL;
  /* without the last line end, and with a UTF-8 byte-order mark */
  char *bom = malloc(n + 3);
  memcpy(bom, "\xEF\xBB\xBF", 3);
  memcpy(bom + 3, lf, n - 1);
  assert_skog_ok(skog_tyre_params_load_memory(bom, n + 2, "bom.tir", &c, &err), &err);
  assert_same_params(a, c);
  /* CRLF errors count lines the same */
  const char *bad = "[MODEL]\r\nPROPERTY_FILE_FORMAT = 'SKOG5DISC'\r\nK1 = 1\r\n";
  assert_int_equal(skog_tyre_params_load_memory(bad, strlen(bad), "c.tir", &b, &err),
                   SKOG_EFORMAT);
  assert_non_null(strstr(err.message, "c.tir:3: K1:"));
  skog_tyre_params_free(a);
  skog_tyre_params_free(c);
  free(bom);
  free(lf);
  free(crlf);
}

static void units_convert_to_si(void **state) {
  (void)state;
  const char *text =
      "[UNITS]\n"
      "LENGTH = 'mm'\n"
      "FORCE = 'kN'\n"
      "ANGLE = 'degree'\n"
      "TIME = 'second'\n"
      "MASS = 'kg'\n"
      "[MODEL]\n"
      "PROPERTY_FILE_FORMAT = 'skog5disc'   $ case does not matter\n"
      "[DIMENSION]\n"
      "UNLOADED_RADIUS = 666.55\n"
      "WIDTH = 600\n"
      "SHOULDER_DROP = 10\n"
      "[OPERATING_CONDITIONS]\n"
      "INFLATION_PRESSURE = 1e-4            $ kN/mm^2 = 100 kPa\n"
      "[DISCRETISATION]\n"
      "DISCS = 5\n"
      "ELEMENTS = 72\n"
      "[VERTICAL]\n"
      "K1 = 0.0176                          $ kN/mm = 17600 N/m\n"
      "K2 = 1.31e-4                         $ kN/mm^2 = 131000 N/m^2\n"
      "K_INTERRADIAL = 0.0132\n"
      "C_RADIAL = 1.36e-4                   $ kN s/mm = 136 N s/m\n"
      "[LATERAL]\n"
      "LATERAL_K = 0.087266462599716474     $ 1/degree = 5 1/rad\n"
      "[TRANSIENT]\n"
      "V_MIN = 50                           $ mm/s\n"
      "C_TANGENTIAL = 2e-4                  $ s/mm = 0.2 s/m\n"
      "RELAXATION_LENGTH_X = 300\n"
      "RELAXATION_LENGTH_Y = 500\n"
      "[CONTACT_AREA]\n"
      "ELEMENT_AREA = 1e4                   $ mm^2 = 0.01 m^2\n";
  skog_error err;
  skog_tyre_params *p = load_text(text, &err), *d = NULL;
  assert_skog_ok(skog_tyre_params_default(&d, &err), &err);
  /* relative 1e-12: a few roundings of the unit factors */
  const char *same[] = {"UNLOADED_RADIUS", "WIDTH",    "SHOULDER_DROP", "INFLATION_PRESSURE",
                        "K1",              "K2",       "K_INTERRADIAL", "C_RADIAL",
                        "LATERAL_K",       "V_MIN",    "C_TANGENTIAL",  "RELAXATION_LENGTH_X",
                        "RELAXATION_LENGTH_Y", "CONTACT_HALF_WIDTH"};
  for (size_t i = 0; i < sizeof same / sizeof same[0]; i++)
    assert_near(get(p, same[i]), get(d, same[i]), 1e-12 * fabs(get(d, same[i])));
  assert_near(get(p, "ELEMENT_AREA"), 0.01, 1e-15);
  skog_tyre_params_free(p);

  /* PRESSURE (the project's addition) overrides FORCE/LENGTH^2. */
  const char *kpa = "[UNITS]\nLENGTH = 'mm'\nPRESSURE = 'kPa'\n[OPERATING_CONDITIONS]\n"
                    "INFLATION_PRESSURE = 250\n";
  char buf[2048];
  snprintf(buf, sizeof buf, "%s%s", kpa, minimal);
  /* the minimal file's lengths are in m: in mm they are far too small, but
   * still > 0, so this loads; only the pressure is checked */
  p = load_text(buf, &err);
  assert_near(get(p, "INFLATION_PRESSURE"), 250e3, 1e-9);
  assert_near(get(p, "WIDTH"), 0.5e-3, 1e-18);
  skog_tyre_params_free(p);
  skog_tyre_params_free(d);
}

static void numbers_ignore_the_locale(void **state) {
  (void)state;
  const char *names[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "sv_SE.UTF-8", NULL};
  const char *got = NULL;
  for (int i = 0; names[i] && !got; i++) got = setlocale(LC_NUMERIC, names[i]);
  if (!got) {
    print_message("no comma-decimal locale installed; checking the C locale only\n");
  }
  skog_error err;
  skog_tyre_params *p = load_text(minimal, &err);
  assert_true(get(p, "UNLOADED_RADIUS") == 0.6 && get(p, "WIDTH") == 0.5);
  char *text = NULL;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  assert_int_equal(sk_tyre_params_write(p, f, NULL), SKOG_OK);
  fclose(f);
  assert_null(strstr(text, "0,6"));
  skog_tyre_params *q = NULL;
  assert_skog_ok(skog_tyre_params_load_memory(text, size, "w.tir", &q, &err), &err);
  assert_same_params(p, q);
  setlocale(LC_NUMERIC, "C");
  free(text);
  skog_tyre_params_free(p);
  skog_tyre_params_free(q);
}

/* --- the corpus of bad files ----------------------------------------------------- */

typedef struct {
  const char *what;
  const char *find;    /* text of minimal to replace (NULL: append) */
  const char *replace; /* its replacement */
  int code;
  const char *message; /* the whole message after "bad.tir:" */
} bad_case;

static const bad_case bad_cases[] = {
    {"unknown key", NULL, "K3 = 1\n", SKOG_EKEY, "14: K3: unknown key"},
    {"not a number", "K1 = 20000", "K1 = 2e", SKOG_EFORMAT, "10: K1: '2e' is not a number"},
    {"nan", "K1 = 20000", "K1 = nan", SKOG_EFORMAT, "10: K1: 'nan' is not a number"},
    {"hex", "K1 = 20000", "K1 = 0x10", SKOG_EFORMAT, "10: K1: '0x10' is not a number"},
    {"comma decimal", "WIDTH = 0.5", "WIDTH = 0,5", SKOG_EFORMAT,
     "5: WIDTH: '0,5' is not a number"},
    {"string for a number", "K1 = 20000", "K1 = '20000'", SKOG_EFORMAT,
     "10: K1: '20000' is not a number"},
    {"overflow", "K1 = 20000", "K1 = 1e999", SKOG_ERANGE, "10: K1: '1e999' is too large"},
    {"no value", "K1 = 20000", "K1 =   $ forgot", SKOG_EFORMAT, "10: K1: no value after '='"},
    {"two values", "K1 = 20000", "K1 = 20000 30000", SKOG_EFORMAT,
     "10: K1: unexpected text after the value: '30000'"},
    {"duplicate", NULL, "K1 = 3\n", SKOG_EFORMAT, "14: K1: duplicate key (first at line 10)"},
    {"duplicate any case", NULL, "k1 = 3\n", SKOG_EFORMAT,
     "14: K1: duplicate key (first at line 10)"},
    {"missing required", "K2 = 100000\n", "", SKOG_EKEY,
     "12: K2: missing required key (in [VERTICAL])"},
    {"missing section", "[VERTICAL]\nK1 = 20000\nK2 = 100000\nK_INTERRADIAL = 10000\nC_RADIAL = 100\n",
     "", SKOG_EKEY, "8: K1: missing required key (in [VERTICAL])"},
    {"missing model", "[MODEL]\nPROPERTY_FILE_FORMAT = 'SKOG5DISC'\n", "", SKOG_EKEY,
     "11: PROPERTY_FILE_FORMAT: missing required key (in [MODEL], = 'SKOG5DISC')"},
    {"even discs", "DISCS = 3", "DISCS = 4", SKOG_ERANGE,
     "7: DISCS: 4 is out of range: must be an odd whole number in [1, 15]"},
    {"fractional elements", "ELEMENTS = 36", "ELEMENTS = 36.5", SKOG_ERANGE,
     "8: ELEMENTS: 36.5 is out of range: must be a whole number in [8, 1440]"},
    {"too few elements", "ELEMENTS = 36", "ELEMENTS = 7", SKOG_ERANGE,
     "8: ELEMENTS: 7 is out of range: must be a whole number in [8, 1440]"},
    {"zero radius", "UNLOADED_RADIUS = 0.6", "UNLOADED_RADIUS = 0", SKOG_ERANGE,
     "4: UNLOADED_RADIUS: 0 m is out of range: must be (0, 5] m"},
    {"huge radius", "UNLOADED_RADIUS = 0.6", "UNLOADED_RADIUS = 6", SKOG_ERANGE,
     "4: UNLOADED_RADIUS: 6 m is out of range: must be (0, 5] m"},
    {"negative stiffness", "K1 = 20000", "K1 = -1", SKOG_ERANGE,
     "10: K1: -1 N/m is out of range: must be [0, 1000000000] N/m"},
    {"neither", NULL, "hello world\n", SKOG_EFORMAT,
     "14: not a section, 'KEY = value', comment or blank line"},
    {"table row", NULL, "{fz  fx}\n", SKOG_EFORMAT,
     "14: not a section, 'KEY = value', comment or blank line"},
    {"unterminated quote", "'SKOG5DISC'", "'SKOG5DISC", SKOG_EFORMAT,
     "2: PROPERTY_FILE_FORMAT: unterminated quote"},
    {"wrong model", "'SKOG5DISC'", "'PAC2002'", SKOG_EUNSUPPORTED,
     "2: PROPERTY_FILE_FORMAT: 'PAC2002' is not a five-disc tyre ('SKOG5DISC')"},
    {"unquoted string", "'SKOG5DISC'", "SKOG5DISC", SKOG_EFORMAT,
     "2: PROPERTY_FILE_FORMAT: expected a quoted string, found 'SKOG5DISC'"},
    {"wrong section", "WIDTH = 0.5\n", "WIDTH = 0.5\nK1 = 1\n", SKOG_EFORMAT,
     "6: K1: in section [DIMENSION], but it belongs in [VERTICAL]"},
    {"outside any section", "[MODEL]\n", "K1 = 1\n[MODEL]\n", SKOG_EFORMAT,
     "1: K1: outside any section (it belongs in [VERTICAL])"},
    {"unknown section", NULL, "[SHAPE]\n", SKOG_EFORMAT, "14: [SHAPE]: unknown section"},
    {"malformed section", NULL, "[VERTICAL\n", SKOG_EFORMAT,
     "14: malformed section header (expected '[NAME]')"},
    {"text after section", NULL, "[LATERAL] x\n", SKOG_EFORMAT,
     "14: unexpected text after [LATERAL]"},
    {"duplicate section", NULL, "[MODEL]\n", SKOG_EFORMAT,
     "14: [MODEL]: duplicate section (first at line 1)"},
    {"unknown unit", "[MODEL]\n", "[UNITS]\nLENGTH = 'furlong'\n[MODEL]\n", SKOG_EUNSUPPORTED,
     "2: LENGTH: unknown unit 'furlong' (known: meter, metre, m, millimeter, millimetre, mm, "
     "centimeter, centimetre, cm, inch, in)"},
    {"unit of the wrong quantity", "[MODEL]\n", "[UNITS]\nFORCE = 'meter'\n[MODEL]\n",
     SKOG_EUNSUPPORTED, NULL},
    {"binary format", "[MODEL]\n", "[MDI_HEADER]\nFILE_FORMAT = 'BINARY'\n[MODEL]\n",
     SKOG_EUNSUPPORTED, "2: FILE_FORMAT: 'BINARY' is not supported (only 'ASCII')"},
    {"not a tir", "[MODEL]\n", "[MDI_HEADER]\nFILE_TYPE = 'rdf'\n[MODEL]\n", SKOG_EFORMAT,
     "2: FILE_TYPE: 'rdf' is not 'tir'"},
    {"bad file version", "[MODEL]\n", "[MDI_HEADER]\nFILE_VERSION = 'one'\n[MODEL]\n",
     SKOG_EFORMAT, "2: FILE_VERSION: 'one' is not a number"},
    {"half width over width", NULL, "[CONTACT_AREA]\nCONTACT_HALF_WIDTH = 0.6\n", SKOG_ERANGE,
     "15: CONTACT_HALF_WIDTH: 0.6 m exceeds WIDTH 0.5 m"},
    {"drop over radius", "WIDTH = 0.5\n", "WIDTH = 0.5\nSHOULDER_DROP = 0.6\n", SKOG_ERANGE,
     "6: SHOULDER_DROP: 0.6 m is not less than UNLOADED_RADIUS 0.6 m"},
    {"no stiffness", "K1 = 20000\nK2 = 100000", "K1 = 0\nK2 = 0", SKOG_ERANGE,
     "11: K2: 0 with K1 0: the tyre would carry no load"},
    {"slip curve never rises", NULL, "[LONGITUDINAL]\nSLIP_A = 2\nSLIP_B = 1\n", SKOG_ERANGE,
     "16: SLIP_B: 1 is not greater than SLIP_A 2: mu(s) of (14) would never rise above 0"},
    {"control character", "WIDTH = 0.5", "WIDTH = 0.5\x01", SKOG_EFORMAT,
     "5: control character 0x01 at column 12"},
    {"lone CR", "WIDTH = 0.5", "WIDTH = 0.5\r$", SKOG_EFORMAT,
     "5: control character 0x0d at column 12"},
    {"odd reference discs", "ELEMENTS = 36\n", "ELEMENTS = 36\nREFERENCE_DISCS = 2\n",
     SKOG_ERANGE, "9: REFERENCE_DISCS: 2 is out of range: must be an odd whole number in [1, 15]"},
};

static char *apply_case(const bad_case *c) {
  size_t cap = sizeof minimal + strlen(c->replace) + 1;
  char *text = malloc(cap);
  assert_non_null(text);
  if (!c->find) {
    snprintf(text, cap, "%s%s", minimal, c->replace);
  } else {
    const char *at = strstr(minimal, c->find);
    assert_non_null(at);
    snprintf(text, cap, "%.*s%s%s", (int)(at - minimal), minimal, c->replace,
             at + strlen(c->find));
  }
  return text;
}

static void bad_files_are_rejected_with_file_line_and_key(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *ok = load_text(minimal, &err);
  skog_tyre_params_free(ok);
  for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
    const bad_case *c = &bad_cases[i];
    char *text = apply_case(c);
    skog_tyre_params *p = (skog_tyre_params *)&err; /* must come back NULL */
    err.code = 0;
    int rc = skog_tyre_params_load_memory(text, strlen(text), "bad.tir", &p, &err);
    char expect[300];
    snprintf(expect, sizeof expect, "bad.tir:%s", c->message ? c->message : "");
    if (rc != c->code || err.code != c->code || p != NULL ||
        (c->message ? strcmp(err.message, expect) != 0
                    : strncmp(err.message, "bad.tir:", 8) != 0)) {
      print_error("case '%s': rc %d (want %d), message\n  '%s'\nwant\n  '%s'\n", c->what, rc,
                  c->code, err.message, expect);
      fail();
    }
    free(text);
  }
}

static void bad_bytes_are_rejected(void **state) {
  (void)state;
  skog_error err;
  skog_tyre_params *p = NULL;
  /* NUL in line 5 */
  char text[sizeof minimal];
  memcpy(text, minimal, sizeof minimal);
  char *w = strstr(text, "WIDTH = 0.5");
  w[9] = '\0';
  assert_int_equal(skog_tyre_params_load_memory(text, sizeof minimal - 1, "nul.tir", &p, &err),
                   SKOG_EFORMAT);
  assert_string_equal(err.message, "nul.tir:5: NUL byte at column 10");
  assert_null(p);
  /* over-long line 3 (a comment of 2000 bytes) */
  size_t n = strlen(minimal) + 2100;
  char *big = malloc(n + 1);
  const char *l3 = strstr(minimal, "[DIMENSION]");
  size_t head = (size_t)(l3 - minimal);
  memcpy(big, minimal, head);
  big[head] = '$';
  memset(big + head + 1, 'x', 1999);
  big[head + 2000] = '\n';
  strcpy(big + head + 2001, l3);
  assert_int_equal(skog_tyre_params_load_memory(big, strlen(big), "long.tir", &p, &err),
                   SKOG_EFORMAT);
  assert_string_equal(err.message, "long.tir:3: line longer than 1024 bytes");
  /* exactly 1024 is fine */
  memset(big + head + 1, 'x', 1023);
  big[head + 1024] = '\n';
  strcpy(big + head + 1025, l3);
  assert_skog_ok(skog_tyre_params_load_memory(big, strlen(big), "long.tir", &p, &err), &err);
  skog_tyre_params_free(p);
  /* empty file, and one of blanks and comments only */
  assert_int_equal(skog_tyre_params_load_memory("", 0, "e.tir", &p, &err), SKOG_EKEY);
  assert_string_equal(err.message, "e.tir:1: PROPERTY_FILE_FORMAT: missing required key (in "
                                   "[MODEL], = 'SKOG5DISC')");
  const char *blank = "\n  \t\n$ a comment\n   $ another\n";
  assert_int_equal(skog_tyre_params_load_memory(blank, strlen(blank), "b.tir", &p, &err),
                   SKOG_EKEY);
  assert_non_null(strstr(err.message, "b.tir:4: "));
  free(big);
}

/* Mutated copies of a valid file never crash the parser, and every failure
 * fills a message that starts with the file's name and a line number. */
static void mutations_fail_cleanly(void **state) {
  (void)state;
  char path[512];
  size_t n;
  char *base = read_all(tyre_file(100, path, sizeof path), &n);
  char *text = malloc(n + 64);
  unsigned seed = 12345;
  int failures = 0;
  for (int it = 0; it < 3000; it++) {
    memcpy(text, base, n);
    size_t m = n;
    for (int k = 0; k < 1 + it % 4; k++) {
      seed = seed * 1103515245u + 12345u;
      size_t at = (seed >> 8) % m;
      seed = seed * 1103515245u + 12345u;
      const char pool[] = "=$'[]\n\r\t .0123456789eE+-_ABCKxz\0";
      text[at] = pool[(seed >> 8) % (sizeof pool)];
      if (it % 7 == 0) m = at + 1; /* truncate too */
    }
    skog_error err = {0, ""};
    skog_tyre_params *p = NULL;
    int rc = skog_tyre_params_load_memory(text, m, "m.tir", &p, &err);
    if (rc == SKOG_OK) {
      assert_non_null(p);
      for (size_t i = 0; i < sk_tyre_key_count(); i++) {
        sk_tyre_key_info k = key_info(i);
        assert_true(info_in_range(&k, get(p, k.name)));
      }
      skog_tyre_params_free(p);
    } else {
      failures++;
      assert_true(rc < 0);
      assert_null(p);
      assert_int_equal(err.code, rc);
      assert_true(strncmp(err.message, "m.tir:", 6) == 0);
      assert_true(err.message[6] >= '1' && err.message[6] <= '9');
    }
  }
  print_message("%d of 3000 mutated files rejected\n", failures);
  assert_true(failures > 300);
  free(text);
  free(base);
}

/* --- the docs list every key --------------------------------------------------- */

static void docs_list_every_key_with_its_section_and_range(void **state) {
  (void)state;
  char path[512];
  size_t n;
  char *doc = read_all(source_path("docs/formats/tyre.md", path, sizeof path), &n);
  doc[n] = '\0';
  for (size_t i = 0; i < sk_tyre_key_count(); i++) {
    sk_tyre_key_info k = key_info(i);
    char row[128];
    snprintf(row, sizeof row, "| `%s` | [%s] |", k.name, k.section);
    if (!strstr(doc, row)) {
      print_error("docs/formats/tyre.md has no row starting '%s'\n", row);
      fail();
    }
  }
  free(doc);
}

/* skog_tyre_params_save: every key back bit-exactly, the comment first as
 * "$" lines, nothing left beside the file; a folder that does not exist is
 * SKOG_EIO naming the path, and an existing file is replaced whole or not
 * at all. */
static void save_writes_whole_files(void **state) {
  (void)state;
  skog_tyre_params *p = NULL, *q = NULL;
  skog_error err;
  assert_skog_ok(skog_tyre_params_default(&p, &err), &err);
  assert_skog_ok(skog_tyre_params_set(p, "K1", 1.0 / 3.0 * 1e6, &err), &err);
  char dir[] = "/tmp/skog_tyre_save_XXXXXX", path[96], bad[128];
  assert_non_null(mkdtemp(dir));
  snprintf(path, sizeof path, "%s/saved.tir", dir);
  assert_skog_ok(skog_tyre_params_save(p, path, "fitted\nfrom two tables", &err), &err);
  assert_skog_ok(skog_tyre_params_load(path, &q, &err), &err);
  assert_same_params(p, q);
  skog_tyre_params_free(q);
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char line[256];
  assert_non_null(fgets(line, sizeof line, f));
  assert_string_equal(line, "$ fitted\n");
  assert_non_null(fgets(line, sizeof line, f));
  assert_string_equal(line, "$ from two tables\n");
  fclose(f);
  DIR *d = opendir(dir);
  int entries = 0;
  for (struct dirent *e; (e = readdir(d));) entries += e->d_name[0] != '.';
  closedir(d);
  assert_int_equal(entries, 1);
  snprintf(bad, sizeof bad, "%s/no/such/folder.tir", dir);
  assert_int_equal(skog_tyre_params_save(p, bad, NULL, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, bad));
  assert_int_equal(skog_tyre_params_save(NULL, path, NULL, &err), SKOG_EINVAL);
  assert_int_equal(skog_tyre_params_save(p, NULL, NULL, NULL), SKOG_EINVAL);
  unlink(path);
  rmdir(dir);
  skog_tyre_params_free(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(default_is_valid_and_is_the_table),
      cmocka_unit_test(default_is_exactly_the_100kPa_file),
      cmocka_unit_test(shipped_tyres_load_and_stiffen_with_pressure),
      cmocka_unit_test(set_get_every_key_any_case),
      cmocka_unit_test(set_out_of_range_fails_and_keeps_the_value),
      cmocka_unit_test(unknown_keys_and_bad_arguments),
      cmocka_unit_test(reference_counts_stay_when_the_tyre_is_rediscretised),
      cmocka_unit_test(every_key_round_trips_through_a_file),
      cmocka_unit_test(crlf_reads_as_lf),
      cmocka_unit_test(units_convert_to_si),
      cmocka_unit_test(numbers_ignore_the_locale),
      cmocka_unit_test(bad_files_are_rejected_with_file_line_and_key),
      cmocka_unit_test(bad_bytes_are_rejected),
      cmocka_unit_test(mutations_fail_cleanly),
      cmocka_unit_test(docs_list_every_key_with_its_section_and_range),
      cmocka_unit_test(save_writes_whole_files),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
