/* The soil parameter set: the key table, the soil file (the TeimOrbit
 * layout of the tyre property file, docs/formats/soil.md), get, set and
 * validation. One table row per key holds everything about it. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "soil_params.h"
#include "text/tir_text.h"

enum { SEC_MDI_HEADER, SEC_UNITS, SEC_MODEL, SEC_PRESSURE_SINKAGE, SEC_SHEAR, SEC_LAYER, SEC_COUNT };
static const char *const section_names[SEC_COUNT] = {"MDI_HEADER", "UNITS", "MODEL",
                                                     "PRESSURE_SINKAGE", "SHEAR", "LAYER"};

#define PROPERTY_FILE_FORMAT "SKOGSOIL"

/* A key's value in the file is in LENGTH^(length + length_n * N) FORCE^force
 * ANGLE^angle PRESSURE^pressure of the file's units: Bekker's moduli have
 * a length exponent that depends on the exponent N itself. */
typedef struct {
  signed char length, length_n, force, angle, pressure;
} soil_dim;

typedef struct {
  const char *name;
  int section;
  size_t offset;
  const char *unit;
  soil_dim dim;
  double min, max;
  int min_open;
  double def; /* soils/sandy_loam_lll_15.soil */
  const char *meaning;
} soil_key;

#define F(field) offsetof(struct skog_soil_params, field)
/* The default is Wong's sandy loam (LLL, 15 % moisture), Theory of Ground
 * Vehicles, Table 2.3; K_UNLOAD, SHEAR_K and DEPTH are assumed, as
 * soils/sandy_loam_lll_15.soil says (test_soil_params compares the two). */
static const soil_key soil_keys[] = {
    {"N", SEC_PRESSURE_SINKAGE, F(n), "", {0, 0, 0, 0, 0}, 0, 3, 1, 0.7,
     "Bekker's sinkage exponent n"},
    {"KC", SEC_PRESSURE_SINKAGE, F(k_c), "N/m^(n+1)", {-1, -1, 1, 0, 0}, 0, 1e9, 0, 5270,
     "Bekker's cohesive modulus k_c"},
    {"KPHI", SEC_PRESSURE_SINKAGE, F(k_phi), "N/m^(n+2)", {-2, -1, 1, 0, 0}, 0, 1e12, 0, 1515040,
     "Bekker's frictional modulus k_phi"},
    {"K_UNLOAD", SEC_PRESSURE_SINKAGE, F(k_unload), "Pa/m", {-1, 0, 0, 0, 1}, 0, 1e12, 1,
     2.5e7, "unloading and reloading stiffness k_u: rebound p_max/k_u"},
    {"COHESION", SEC_SHEAR, F(cohesion), "Pa", {0, 0, 0, 0, 1}, 0, 1e7, 0, 1720,
     "Mohr-Coulomb cohesion c"},
    {"FRICTION_ANGLE", SEC_SHEAR, F(friction_angle), "rad", {0, 0, 0, 1, 0}, 0, 1.4, 0,
     0.50614548307835561, "Mohr-Coulomb angle of internal friction phi"},
    {"SHEAR_K", SEC_SHEAR, F(shear_k), "m", {1, 0, 0, 0, 0}, 0, 10, 1, 0.025,
     "Janosi-Hanamoto shear deformation modulus K"},
    {"DEPTH", SEC_LAYER, F(depth), "m", {1, 0, 0, 0, 0}, 0, 100, 1, 0.5,
     "thickness D of the soil over the firm base: no sinkage beyond it"},
};
#undef F
#define NKEYS (sizeof soil_keys / sizeof soil_keys[0])

/* Keys that are not parameters: header, model identification, units. */
enum { M_FILE_TYPE, M_FILE_VERSION, M_FILE_FORMAT, M_PROPERTY_FILE_FORMAT, M_UNIT0 };
#define NMETA (M_UNIT0 + SK_U_COUNT)

static const char *meta_name(int m) {
  static const char *const names[M_UNIT0] = {"FILE_TYPE", "FILE_VERSION", "FILE_FORMAT",
                                             "PROPERTY_FILE_FORMAT"};
  return m < M_UNIT0 ? names[m] : sk_tir_unit_keys[m - M_UNIT0];
}
static int meta_section(int m) {
  if (m <= M_FILE_FORMAT) return SEC_MDI_HEADER;
  if (m == M_PROPERTY_FILE_FORMAT) return SEC_MODEL;
  return SEC_UNITS;
}

static double *field(skog_soil_params *p, const soil_key *k) {
  return (double *)(void *)((char *)p + k->offset);
}
static double field_get(const skog_soil_params *p, const soil_key *k) {
  return *(const double *)(const void *)((const char *)p + k->offset);
}

static const soil_key *find_key(const char *s, size_t n) {
  for (size_t i = 0; i < NKEYS; i++)
    if (sk_tir_name_equal(s, n, soil_keys[i].name)) return &soil_keys[i];
  return NULL;
}

static int in_range(const soil_key *k, double v) {
  if (!isfinite(v)) return 0;
  if (k->min_open ? !(v > k->min) : !(v >= k->min)) return 0;
  return v <= k->max;
}

static void describe_range(const soil_key *k, char *buf, size_t cap) {
  snprintf(buf, cap, "%c%.10g, %.10g]%s%s", k->min_open ? '(' : '[', k->min, k->max,
           k->unit[0] ? " " : "", k->unit);
}

/* The one rule across keys: the soil must carry a load. */
static int carries_load(const skog_soil_params *p) { return p->k_c > 0 || p->k_phi > 0; }

/* --- public: default, free, get, set ------------------------------------------ */

static skog_soil_params *params_new(void) {
  skog_soil_params *p = calloc(1, sizeof *p);
  if (p)
    for (size_t i = 0; i < NKEYS; i++) *field(p, &soil_keys[i]) = soil_keys[i].def;
  return p;
}

int skog_soil_params_default(skog_soil_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = params_new();
  return *out ? SKOG_OK : sk_fail(err, SKOG_ENOMEM, "out of memory for a soil parameter set");
}

void skog_soil_params_free(skog_soil_params *params) { free(params); }

int skog_soil_params_get(const skog_soil_params *params, const char *key, double *value) {
  if (!value) return SKOG_EINVAL;
  *value = 0;
  if (!params || !key) return SKOG_EINVAL;
  const soil_key *k = find_key(key, strlen(key));
  if (!k) return SKOG_EKEY;
  *value = field_get(params, k);
  return SKOG_OK;
}

int skog_soil_params_set(skog_soil_params *params, const char *key, double value,
                         skog_error *err) {
  sk_clear_error(err);
  if (!params) return sk_fail(err, SKOG_EINVAL, "params is NULL");
  if (!key) return sk_fail(err, SKOG_EINVAL, "key is NULL");
  size_t n = strlen(key);
  const soil_key *k = find_key(key, n);
  if (!k) {
    char shown[64];
    sk_tir_printable(shown, sizeof shown, key, n);
    return sk_fail(err, SKOG_EKEY, "%s: unknown soil parameter key", shown);
  }
  if (!isfinite(value)) return sk_fail(err, SKOG_EINVAL, "%s: value is not finite", k->name);
  if (!in_range(k, value)) {
    char range[96];
    describe_range(k, range, sizeof range);
    return sk_fail(err, SKOG_ERANGE, "%s: %.10g is out of range: must be %s", k->name, value,
                   range);
  }
  skog_soil_params trial = *params;
  *field(&trial, k) = value;
  if (!carries_load(&trial))
    return sk_fail(err, SKOG_ERANGE, "%s: KC and KPHI both 0: the soil would carry no load",
                   k->name);
  *params = trial;
  return SKOG_OK;
}

/* --- the soil file --------------------------------------------------------------- */

typedef struct {
  const char *name;
  skog_error *err;
  unsigned lines;
  unsigned key_line[NKEYS];
  double raw[NKEYS];
  unsigned meta_line[NMETA];
  double unit_si[SK_U_COUNT];
  unsigned section_first[SEC_COUNT], section_last[SEC_COUNT];
  int section;
} soil_reader;

/* "FILE:LINE: KEY: what is wrong" (without "KEY: " when key is NULL). */
#define at(r, line, code, key, ...) \
  sk_tir_fail_at((r)->name, (r)->err, (line), (code), (key), __VA_ARGS__)

static int read_meta(soil_reader *r, int m, const sk_tir_value *v) {
  const char *key = meta_name(m);
  char shown[64];
  sk_tir_printable(shown, sizeof shown, v->s, v->n);
  if (m == M_FILE_VERSION) {
    if (v->quoted || !sk_tir_number_syntax(v->s, v->n) || !isfinite(sk_tir_parse_number(v->s, v->n)))
      return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not a number", shown);
    return SKOG_OK;
  }
  if (!v->quoted)
    return at(r, r->lines, SKOG_EFORMAT, key, "expected a quoted string, found '%s'", shown);
  if (m == M_FILE_TYPE)
    return sk_tir_name_equal(v->s, v->n, "soil")
               ? SKOG_OK
               : at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not 'soil'", shown);
  if (m == M_FILE_FORMAT)
    return sk_tir_name_equal(v->s, v->n, "ASCII")
               ? SKOG_OK
               : at(r, r->lines, SKOG_EUNSUPPORTED, key, "'%s' is not supported (only 'ASCII')",
                    shown);
  if (m == M_PROPERTY_FILE_FORMAT)
    return sk_tir_name_equal(v->s, v->n, PROPERTY_FILE_FORMAT)
               ? SKOG_OK
               : at(r, r->lines, SKOG_EUNSUPPORTED, key,
                    "'%s' is not a soil file ('" PROPERTY_FILE_FORMAT "')", shown);
  int q = m - M_UNIT0;
  double si = sk_tir_unit_value(q, v->s, v->n);
  if (si == 0) {
    char known[200];
    sk_tir_unit_list(q, known, sizeof known);
    return at(r, r->lines, SKOG_EUNSUPPORTED, key, "unknown unit '%s' (known: %s)", shown, known);
  }
  r->unit_si[q] = si;
  return SKOG_OK;
}

static int read_key_line(soil_reader *r, const char *s, size_t n) {
  size_t i = 0;
  while (i < n && sk_tir_is_name_char(s[i])) i++;
  size_t name_n = i;
  while (i < n && sk_tir_is_space(s[i])) i++;
  if (i == n || s[i] != '=')
    return at(r, r->lines, SKOG_EFORMAT, NULL, "not a section, 'KEY = value', comment or blank line");
  i++;
  char shown[64];
  sk_tir_printable(shown, sizeof shown, s, name_n);
  const soil_key *k = find_key(s, name_n);
  int m = -1;
  for (int j = 0; !k && j < NMETA; j++)
    if (sk_tir_name_equal(s, name_n, meta_name(j))) m = j;
  if (!k && m < 0) return at(r, r->lines, SKOG_EKEY, shown, "unknown key");
  const char *key = k ? k->name : meta_name(m);
  int wanted = k ? k->section : meta_section(m);
  if (r->section != wanted) {
    if (r->section < 0)
      return at(r, r->lines, SKOG_EFORMAT, key, "outside any section (it belongs in [%s])",
                section_names[wanted]);
    return at(r, r->lines, SKOG_EFORMAT, key, "in section [%s], but it belongs in [%s]",
              section_names[r->section], section_names[wanted]);
  }
  unsigned *seen = k ? &r->key_line[k - soil_keys] : &r->meta_line[m];
  if (*seen) return at(r, r->lines, SKOG_EFORMAT, key, "duplicate key (first at line %u)", *seen);
  sk_tir_value v = {0, NULL, 0};
  char why[160];
  int rc = sk_tir_read_value(s + i, n - i, &v, why, sizeof why);
  if (rc) return at(r, r->lines, rc, key, "%s", why);
  *seen = r->lines;
  if (m >= 0) return read_meta(r, m, &v);
  sk_tir_printable(shown, sizeof shown, v.s, v.n);
  if (v.quoted || !sk_tir_number_syntax(v.s, v.n))
    return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not a number", shown);
  double x = sk_tir_parse_number(v.s, v.n);
  if (!isfinite(x)) return at(r, r->lines, SKOG_ERANGE, key, "'%s' is too large", shown);
  r->raw[k - soil_keys] = x;
  return SKOG_OK;
}

static int read_section_line(soil_reader *r, const char *s, size_t n) {
  size_t i = 1;
  while (i < n && sk_tir_is_space(s[i])) i++;
  size_t start = i;
  while (i < n && sk_tir_is_name_char(s[i])) i++;
  size_t name_n = i - start;
  while (i < n && sk_tir_is_space(s[i])) i++;
  if (i == n || s[i] != ']' || name_n == 0)
    return at(r, r->lines, SKOG_EFORMAT, NULL, "malformed section header (expected '[NAME]')");
  char shown[64];
  sk_tir_printable(shown, sizeof shown, s + start, name_n);
  if (!sk_tir_rest_is_blank(s + i + 1, n - i - 1))
    return at(r, r->lines, SKOG_EFORMAT, NULL, "unexpected text after [%s]", shown);
  int sec = -1;
  for (int j = 0; j < SEC_COUNT; j++)
    if (sk_tir_name_equal(s + start, name_n, section_names[j])) sec = j;
  if (sec < 0) return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: unknown section", shown);
  if (r->section_first[sec])
    return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: duplicate section (first at line %u)",
              section_names[sec], r->section_first[sec]);
  r->section = sec;
  r->section_first[sec] = r->lines;
  return SKOG_OK;
}

static int section_line(void *r, const char *s, size_t n) { return read_section_line(r, s, n); }
static int key_line(void *r, const char *s, size_t n) { return read_key_line(r, s, n); }
static void end_line(void *ctx) {
  soil_reader *r = ctx;
  if (r->section >= 0) r->section_last[r->section] = r->lines;
}

static unsigned section_end(const soil_reader *r, int sec) {
  return r->section_first[sec] ? r->section_last[sec] : r->lines;
}

/* The file's value of key k in SI, N (already SI) giving the moduli's units. */
static double to_si(const soil_reader *r, const soil_key *k, double raw, double n) {
  const soil_dim *d = &k->dim;
  double v = raw;
  if (d->length || d->length_n) v *= pow(r->unit_si[SK_U_LENGTH], d->length + d->length_n * n);
  if (d->force) v *= pow(r->unit_si[SK_U_FORCE], d->force);
  if (d->angle) v *= pow(r->unit_si[SK_U_ANGLE], d->angle);
  if (d->pressure) v *= pow(r->unit_si[SK_U_PRESSURE], d->pressure);
  return v;
}

static int finish(soil_reader *r, skog_soil_params *p) {
  if (!r->meta_line[M_PROPERTY_FILE_FORMAT])
    return at(r, section_end(r, SEC_MODEL), SKOG_EKEY, "PROPERTY_FILE_FORMAT",
              "missing required key (in [MODEL], = '" PROPERTY_FILE_FORMAT "')");
  for (size_t i = 0; i < NKEYS; i++)
    if (!r->key_line[i])
      return at(r, section_end(r, soil_keys[i].section), SKOG_EKEY, soil_keys[i].name,
                "missing required key (in [%s])", section_names[soil_keys[i].section]);
  if (!r->meta_line[M_UNIT0 + SK_U_PRESSURE])
    r->unit_si[SK_U_PRESSURE] =
        r->unit_si[SK_U_FORCE] / (r->unit_si[SK_U_LENGTH] * r->unit_si[SK_U_LENGTH]);
  /* N first: the moduli's units depend on it. */
  const soil_key *kn = &soil_keys[0];
  p->n = r->raw[0];
  const soil_key *bad = in_range(kn, p->n) ? NULL : kn;
  for (size_t i = 1; i < NKEYS && !bad; i++) {
    const soil_key *k = &soil_keys[i];
    double v = to_si(r, k, r->raw[i], p->n);
    *field(p, k) = v;
  }
  for (size_t i = 1; i < NKEYS && !bad; i++) {
    const soil_key *k = &soil_keys[i];
    if (!in_range(k, field_get(p, k)) && (!bad || r->key_line[i] < r->key_line[bad - soil_keys]))
      bad = k;
  }
  if (bad) {
    char range[96];
    describe_range(bad, range, sizeof range);
    return at(r, r->key_line[bad - soil_keys], SKOG_ERANGE, bad->name,
              "%.10g%s%s is out of range: must be %s", field_get(p, bad), bad->unit[0] ? " " : "",
              bad->unit, range);
  }
  if (!carries_load(p))
    return at(r, r->key_line[1] > r->key_line[2] ? r->key_line[1] : r->key_line[2], SKOG_ERANGE,
              "KPHI", "0 with KC 0: the soil would carry no load");
  return SKOG_OK;
}

int skog_soil_params_load_memory(const char *text, size_t size, const char *name,
                                 skog_soil_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!name) name = "<memory>";
  if (!text && size) return sk_fail(err, SKOG_EINVAL, "%s: text is NULL", name);
  if (size > SK_TIR_MAX_FILE)
    return sk_fail(err, SKOG_EFORMAT, "%s: %zu bytes is too large for a soil file", name, size);
  soil_reader *r = calloc(1, sizeof *r);
  skog_soil_params *p = params_new();
  if (!r || !p) {
    free(r);
    free(p);
    return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", name);
  }
  r->name = name;
  r->err = err;
  r->section = -1;
  for (int q = 0; q < SK_U_COUNT; q++) r->unit_si[q] = 1.0;
  const sk_tir_lines lines = {section_line, key_line, end_line};
  int rc = sk_tir_read_lines(text, size, name, err, &r->lines, &lines, r);
  if (rc == SKOG_OK) rc = finish(r, p);
  free(r);
  if (rc != SKOG_OK) {
    free(p);
    return rc;
  }
  *out = p;
  return SKOG_OK;
}

int skog_soil_params_load(const char *path, skog_soil_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!path) return sk_fail(err, SKOG_EINVAL, "path is NULL");
  char *buf;
  size_t size;
  int rc = sk_tir_read_file(path, SK_TIR_MAX_FILE, "soil file", &buf, &size, err);
  if (rc == SKOG_OK) rc = skog_soil_params_load_memory(buf, size, path, out, err);
  free(buf);
  return rc;
}

/* --- the key table for tests and docs ------------------------------------------ */

size_t sk_soil_key_count(void) { return NKEYS; }

int sk_soil_key_info_at(size_t i, sk_soil_key_info *out) {
  if (!out || i >= NKEYS) return SKOG_EINVAL;
  const soil_key *k = &soil_keys[i];
  out->name = k->name;
  out->section = section_names[k->section];
  out->unit = k->unit;
  out->min = k->min;
  out->max = k->max;
  out->min_open = k->min_open;
  out->def = k->def;
  out->meaning = k->meaning;
  return SKOG_OK;
}
