/* The soil parameter set: the key table, the soil file (the TeimOrbit
 * layout of the tyre property file, docs/formats/soil.md, whose lines the
 * keyed file reader keyed_file.c reads, as it does the tyre's), get, set
 * and validation. One table row per key holds everything about it. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "keyed_file.h"
#include "soil_params.h"

/* The first three are every keyed file's (keyed_file.h). */
enum { SEC_MDI_HEADER, SEC_UNITS, SEC_MODEL, SEC_PRESSURE_SINKAGE, SEC_SHEAR, SEC_LAYER, SEC_COUNT };
_Static_assert((int)SEC_MDI_HEADER == SK_KF_SEC_MDI_HEADER && (int)SEC_UNITS == SK_KF_SEC_UNITS &&
                   (int)SEC_MODEL == SK_KF_SEC_MODEL,
               "a keyed file's sections come first");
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

/* --- the soil file (keyed_file.c reads its lines) --------------------------------- */

/* The file's value of key k in SI, N (already SI) giving the moduli's units. */
static double to_si(const sk_kf_reader *r, const soil_key *k, double raw, double n) {
  const soil_dim *d = &k->dim;
  double v = raw;
  if (d->length || d->length_n) v *= pow(r->unit_si[SK_U_LENGTH], d->length + d->length_n * n);
  if (d->force) v *= pow(r->unit_si[SK_U_FORCE], d->force);
  if (d->angle) v *= pow(r->unit_si[SK_U_ANGLE], d->angle);
  if (d->pressure) v *= pow(r->unit_si[SK_U_PRESSURE], d->pressure);
  return v;
}

static int finish(const sk_kf_reader *r, void *set) {
  skog_soil_params *p = set;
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
    return sk_kf_fail_at(r, r->key_line[bad - soil_keys], SKOG_ERANGE, bad->name,
                         "%.10g%s%s is out of range: must be %s", field_get(p, bad),
                         bad->unit[0] ? " " : "", bad->unit, range);
  }
  if (!carries_load(p))
    return sk_kf_fail_at(r, r->key_line[1] > r->key_line[2] ? r->key_line[1] : r->key_line[2],
                         SKOG_ERANGE, "KPHI", "0 with KC 0: the soil would carry no load");
  return SKOG_OK;
}

/* Every soil key is required. */
static void key_at(size_t i, sk_kf_key *out) {
  out->name = soil_keys[i].name;
  out->section = soil_keys[i].section;
  out->required = 1;
}
static void *set_new(void) { return params_new(); }
static void set_free(void *p) { free(p); }

static const sk_kf_format soil_file = {
    .what = "soil file", .file_type = "soil",
    .property_format = PROPERTY_FILE_FORMAT, .property_what = "a soil file",
    .section_names = section_names, .sections = SEC_COUNT, .keys = NKEYS, .key_at = key_at,
    .params_new = set_new, .params_free = set_free, .finish = finish};

int skog_soil_params_load_memory(const char *text, size_t size, const char *name,
                                 skog_soil_params **out, skog_error *err) {
  void *p = NULL;
  int rc = sk_kf_load_memory(&soil_file, text, size, name, out ? &p : NULL, err);
  if (out) *out = p;
  return rc;
}

int skog_soil_params_load(const char *path, skog_soil_params **out, skog_error *err) {
  void *p = NULL;
  int rc = sk_kf_load(&soil_file, path, out ? &p : NULL, err);
  if (out) *out = p;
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
