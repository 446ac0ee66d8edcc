/* The soil parameter set and the soil file: the default is exactly
 * soils/sandy_loam_lll_15.soil; Wong's tabulated values convert from kN and
 * degrees to SI with the moduli's N-dependent units; every shipped soil
 * loads; set and get check ranges; bad files give "FILE:LINE: KEY: ..."
 * with the right code. */
#include <stdlib.h>
#include <string.h>

#include "soil_params.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

static const char *source_path(const char *rel, char *buf, size_t cap) {
  const char *env = getenv("SKOG_SOURCE_DIR");
  const char *me = __FILE__, *tail = strstr(me, "tests/unit/test_soil_params.c");
  if (env)
    snprintf(buf, cap, "%s/%s", env, rel);
  else
    snprintf(buf, cap, "%.*s%s", tail ? (int)(tail - me) : 0, me, rel);
  return buf;
}

static skog_soil_params *load(const char *rel) {
  char path[512];
  skog_error err;
  skog_soil_params *p = NULL;
  assert_skog_ok(skog_soil_params_load(source_path(rel, path, sizeof path), &p, &err), &err);
  return p;
}

static double get(const skog_soil_params *p, const char *key) {
  double v = -1;
  assert_int_equal(skog_soil_params_get(p, key, &v), SKOG_OK);
  return v;
}

static void default_is_the_sandy_loam_file(void **state) {
  (void)state;
  skog_soil_params *f = load("soils/sandy_loam_lll_15.soil"), *d = NULL;
  skog_error err;
  assert_skog_ok(skog_soil_params_default(&d, &err), &err);
  for (size_t i = 0; i < sk_soil_key_count(); i++) {
    sk_soil_key_info k;
    assert_int_equal(sk_soil_key_info_at(i, &k), SKOG_OK);
    /* kN -> N and m^(n+1) exponents: the file and the table agree to 1 ulp-ish */
    assert_near(get(f, k.name), get(d, k.name), 1e-12 * fabs(get(d, k.name)));
  }
  skog_soil_params_free(f);
  skog_soil_params_free(d);
}

/* Wong's dry sand: k_c = 0.99 kN/m^2.1 is 990 N/m^2.1 in SI whatever n, phi
 * 28 degrees in radians. With LENGTH in cm the moduli's exponent shows. */
static void units_convert_with_the_exponent(void **state) {
  (void)state;
  skog_soil_params *p = load("soils/dry_sand_lll.soil");
  assert_near(get(p, "N"), 1.1, 0);
  assert_near(get(p, "KC"), 990, 1e-9);
  assert_near(get(p, "kphi"), 1528430, 1e-6);
  assert_near(get(p, "COHESION"), 1040, 1e-9);
  assert_near(get(p, "FRICTION_ANGLE"), 28 * PI / 180, 1e-15);
  skog_soil_params_free(p);

  const char *cm = "[MDI_HEADER]\nFILE_TYPE='soil'\n[UNITS]\nLENGTH='cm'\nFORCE='newton'\n"
                   "[MODEL]\nPROPERTY_FILE_FORMAT='SKOGSOIL'\n[PRESSURE_SINKAGE]\nN=0.5\n"
                   "KC=1\nKPHI=1\nK_UNLOAD=1\n[SHEAR]\nCOHESION=1\nFRICTION_ANGLE=0.3\n"
                   "SHEAR_K=2.5\n[LAYER]\nDEPTH=50\n";
  skog_error err;
  assert_skog_ok(skog_soil_params_load_memory(cm, strlen(cm), "cm.soil", &p, &err), &err);
  /* 1 N/cm^1.5 = 1e3 N/m^1.5; 1 N/cm^2.5 = 1e5 N/m^2.5; 1 N/cm^3 = 1e6 Pa/m */
  assert_near(get(p, "KC"), 1e3, 1e-9);
  assert_near(get(p, "KPHI"), 1e5, 1e-7);
  assert_near(get(p, "K_UNLOAD"), 1e6, 1e-6);
  assert_near(get(p, "COHESION"), 1e4, 1e-9); /* N/cm^2 */
  assert_near(get(p, "SHEAR_K"), 0.025, 1e-15);
  assert_near(get(p, "DEPTH"), 0.5, 1e-15);
  skog_soil_params_free(p);
}

static void every_shipped_soil_loads(void **state) {
  (void)state;
  const char *files[] = {"soils/dry_sand_lll.soil", "soils/sandy_loam_lll_15.soil",
                         "soils/clayey_soil_thailand_38.soil", "soils/snow_us.soil",
                         "soils/forest_till_assumed.soil"};
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    skog_soil_params *p = load(files[i]);
    assert_true(get(p, "KPHI") > 0 && get(p, "K_UNLOAD") > 0 && get(p, "DEPTH") > 0);
    skog_soil_params_free(p);
  }
}

static void set_checks_ranges(void **state) {
  (void)state;
  skog_soil_params *p = NULL;
  skog_error err;
  assert_skog_ok(skog_soil_params_default(&p, &err), &err);
  assert_int_equal(skog_soil_params_set(p, "depth", 0.3, &err), SKOG_OK);
  assert_near(get(p, "DEPTH"), 0.3, 0);
  assert_int_equal(skog_soil_params_set(p, "DEPTH", 0, &err), SKOG_ERANGE);
  assert_non_null(strstr(err.message, "DEPTH"));
  assert_int_equal(skog_soil_params_set(p, "N", NAN, &err), SKOG_EINVAL);
  assert_int_equal(skog_soil_params_set(p, "NOPE", 1, &err), SKOG_EKEY);
  assert_int_equal(skog_soil_params_set(p, "KC", 0, &err), SKOG_OK);
  assert_int_equal(skog_soil_params_set(p, "KPHI", 0, &err), SKOG_ERANGE);
  assert_near(get(p, "KPHI"), 1515040, 1e-6); /* unchanged */
  double v;
  assert_int_equal(skog_soil_params_get(p, "NOPE", &v), SKOG_EKEY);
  skog_soil_params_free(p);
}

/* A good file with one line replaced: the expected code and message start. */
typedef struct {
  const char *from, *to;
  int code;
  const char *message;
} bad_case;

static void bad_files_name_file_line_and_key(void **state) {
  (void)state;
  char path[512];
  FILE *f = fopen(source_path("soils/sandy_loam_lll_15.soil", path, sizeof path), "rb");
  assert_non_null(f);
  static char good[8192];
  size_t n = fread(good, 1, sizeof good - 1, f);
  fclose(f);
  good[n] = '\0';
  const bad_case cases[] = {
      {"N        = 0.7", "N        = 0", SKOG_ERANGE, "bad.soil:18: N: 0 is out of range"},
      {"N        = 0.7", "N        = x", SKOG_EFORMAT, "bad.soil:18: N: 'x' is not a number"},
      {"N        = 0.7", "M        = 0.7", SKOG_EKEY, "bad.soil:18: M: unknown key"},
      {"N        = 0.7", "$", SKOG_EKEY, "bad.soil:21: N: missing required key"},
      {"DEPTH = 0.5", "DEPTH = -1", SKOG_ERANGE, "bad.soil:27: DEPTH: -1 m is out of range"},
      {"FORCE  = 'kilonewton'", "FORCE  = 'ton'", SKOG_EUNSUPPORTED, "bad.soil:12: FORCE: unknown unit"},
      {"FILE_TYPE    = 'soil'", "FILE_TYPE    = 'tir'", SKOG_EFORMAT, "bad.soil:7: FILE_TYPE:"},
      {"[SHEAR]", "[SHEER]", SKOG_EFORMAT, "bad.soil:22: [SHEER]: unknown section"},
      {"[LAYER]", "", SKOG_EFORMAT, "bad.soil:27: DEPTH: in section [SHEAR]"},
      {"KPHI     = 1515.04", "KPHI     = 1515.04 x", SKOG_EFORMAT,
       "bad.soil:20: KPHI: unexpected text"},
      {"KC       = 5.27", "KC       = 0", SKOG_OK, NULL},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const bad_case *c = &cases[i];
    char text[8192];
    const char *at = strstr(good, c->from);
    assert_non_null(at);
    snprintf(text, sizeof text, "%.*s%s%s", (int)(at - good), good, c->to, at + strlen(c->from));
    skog_soil_params *p = NULL;
    skog_error err = {0, ""};
    int rc = skog_soil_params_load_memory(text, strlen(text), "bad.soil", &p, &err);
    if (rc != c->code || (c->message && strncmp(err.message, c->message, strlen(c->message)))) {
      print_error("case %zu: rc %d, message '%s', expected %d '%s'\n", i, rc, err.message,
                  c->code, c->message ? c->message : "");
      fail();
    }
    assert_true(rc == SKOG_OK ? p != NULL : p == NULL);
    assert_null(strchr(err.message, '\n'));
    skog_soil_params_free(p);
  }
  /* both moduli zero */
  char text[8192];
  snprintf(text, sizeof text, "%s", good);
  char *kc = strstr(text, "KC       = 5.27"), *kp = strstr(text, "KPHI     = 1515.04");
  memcpy(kc, "KC       = 0   ", 15);
  memcpy(kp, "KPHI     = 0      ", 18);
  skog_soil_params *p = NULL;
  skog_error err;
  assert_int_equal(skog_soil_params_load_memory(text, strlen(text), "bad.soil", &p, &err),
                   SKOG_ERANGE);
  assert_non_null(strstr(err.message, "bad.soil:20: KPHI:"));
  /* a file that cannot be opened */
  assert_int_equal(skog_soil_params_load("/nonexistent/x.soil", &p, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, "/nonexistent/x.soil"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(default_is_the_sandy_loam_file),
      cmocka_unit_test(units_convert_with_the_exponent),
      cmocka_unit_test(every_shipped_soil_loads),
      cmocka_unit_test(set_checks_ranges),
      cmocka_unit_test(bad_files_name_file_line_and_key),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
