/* The tyre parameter set: the key table, the tyre property file (TeimOrbit
 * layout of ADAMS .tir files), get, set and validation.
 *
 * One table row per key (sk_tyre_keys below) holds everything about it:
 * name, section, field, unit and dimension, range, whether a file must give
 * it, the documented default tyre's value, and what a file that omits it
 * gets. Parsing, get, set, validation and the docs table all read that row,
 * so a key is described in one place. docs/formats/tyre.md is the user's
 * side of this file. */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "text/tir_text.h"
#include "tyre_params.h"

/* --- sections ------------------------------------------------------------ */

enum {
  SEC_MDI_HEADER,
  SEC_UNITS,
  SEC_MODEL,
  SEC_DIMENSION,
  SEC_OPERATING_CONDITIONS,
  SEC_DISCRETISATION,
  SEC_VERTICAL,
  SEC_FRICTION,
  SEC_LONGITUDINAL,
  SEC_LATERAL,
  SEC_TRANSIENT,
  SEC_CONTACT_AREA,
  SEC_COUNT
};

static const char *const section_names[SEC_COUNT] = {
    "MDI_HEADER", "UNITS",    "MODEL",        "DIMENSION", "OPERATING_CONDITIONS", "DISCRETISATION",
    "VERTICAL",   "FRICTION", "LONGITUDINAL", "LATERAL",   "TRANSIENT",            "CONTACT_AREA"};

/* --- the key table --------------------------------------------------------- */

enum {
  K_INT = 1u << 0,      /* a whole number */
  K_ODD = 1u << 1,      /* an odd whole number */
  K_REQUIRED = 1u << 2, /* a file must give it */
  K_MIN_OPEN = 1u << 3, /* the minimum itself is not allowed (> min) */
  K_DERIVED = 1u << 4   /* omitted from a file: computed from other keys */
};

typedef struct {
  const char *name; /* upper case; matched case-insensitively */
  int section;
  size_t offset;     /* into struct skog_tyre_params */
  const char *unit;  /* SI unit as written in messages and docs ("" = none) */
  signed char dim[SK_U_COUNT]; /* exponents of the base units the file value is in */
  double min, max;
  unsigned flags;
  double def;    /* the documented default tyre (tyres/forestry_600_55_26.5_100kPa.tir) */
  double absent; /* what a file that omits an optional, not derived key gets */
  const char *meaning;
} sk_tyre_key;

#define F(field) offsetof(struct skog_tyre_params, field)
/* dimensions: {LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE} */
#define D_NONE {0, 0, 0, 0, 0, 0}
#define D_LENGTH {1, 0, 0, 0, 0, 0}
#define D_AREA {2, 0, 0, 0, 0, 0}
#define D_STIFF {-1, 1, 0, 0, 0, 0}
#define D_STIFF2 {-2, 1, 0, 0, 0, 0}
#define D_DAMP {-1, 1, 0, 0, 1, 0}
#define D_PER_ANGLE {0, 0, -1, 0, 0, 0}
#define D_SPEED {1, 0, 0, 0, -1, 0}
#define D_TIME_PER_LENGTH {-1, 0, 0, 0, 1, 0}
#define D_PRESSURE {0, 0, 0, 0, 0, 1}

/* The default tyre's values are those of tyres/forestry_600_55_26.5_100kPa.tir
 * (where each is sourced or reconstructed); test_tyre_params loads that file
 * and compares every key, so the two cannot drift apart. */
static const sk_tyre_key sk_tyre_keys[] = {
    {"UNLOADED_RADIUS", SEC_DIMENSION, F(unloaded_radius), "m", D_LENGTH, 0, 5,
     K_REQUIRED | K_MIN_OPEN, 0.66655, 0, "free radius r0 (§2)"},
    {"WIDTH", SEC_DIMENSION, F(width), "m", D_LENGTH, 0, 5, K_REQUIRED | K_MIN_OPEN, 0.600, 0,
     "section width W; disc j sits at y_j = (j - (n_d+1)/2) W/n_d (§2)"},
    {"SHOULDER_DROP", SEC_DIMENSION, F(shoulder_drop), "m", D_LENGTH, 0, 5, 0, 0.010, 0,
     "crown drop of the two outermost discs, quadratic across the width (§2)"},
    {"INFLATION_PRESSURE", SEC_OPERATING_CONDITIONS, F(inflation_pressure), "Pa", D_PRESSURE, 0,
     2e6, 0, 100e3, 0, "inflation pressure the set was made for; informative, 0 = not stated"},
    {"DISCS", SEC_DISCRETISATION, F(discs), "", D_NONE, 1, 15, K_REQUIRED | K_INT | K_ODD, 5, 0,
     "number of discs n_d (§2)"},
    {"ELEMENTS", SEC_DISCRETISATION, F(elements), "", D_NONE, 8, 1440, K_REQUIRED | K_INT, 72, 0,
     "radial elements per disc N, at 360/N degrees, element 0 straight down (§2)"},
    {"REFERENCE_DISCS", SEC_DISCRETISATION, F(reference_discs), "", D_NONE, 1, 15,
     K_INT | K_ODD | K_DERIVED, 5, 0, "the n_d that K1, K2, K_INTERRADIAL are for (§4); omitted: DISCS"},
    {"REFERENCE_ELEMENTS", SEC_DISCRETISATION, F(reference_elements), "", D_NONE, 8, 1440,
     K_INT | K_DERIVED, 72, 0, "the N that K1, K2, K_INTERRADIAL are for (§4); omitted: ELEMENTS"},
    {"K1", SEC_VERTICAL, F(k1), "N/m", D_STIFF, 0, 1e9, K_REQUIRED, 17600, 0,
     "linear radial stiffness per element, k1 of (2)-(4)"},
    {"K2", SEC_VERTICAL, F(k2), "N/m^2", D_STIFF2, 0, 1e12, K_REQUIRED, 131000, 0,
     "quadratic radial stiffness per element, k2 of (2)-(4)"},
    {"K_INTERRADIAL", SEC_VERTICAL, F(k_interradial), "N/m", D_STIFF, 0, 1e9, K_REQUIRED, 13200, 0,
     "interradial stiffness between neighbouring elements, k of (2)-(4)"},
    /* 5e5: what a forwarder's run stays stable with at dt = 1 ms, with a
     * margin (skog-sim on track 5: 9.4e5 ran, 1.03e6 diverged) */
    {"C_RADIAL", SEC_VERTICAL, F(c_radial), "N s/m", D_DAMP, 0, 5e5, K_REQUIRED, 136, 0,
     "radial damping per element, c_r of §4 (the project's addition)"},
    {"MU_SCALE", SEC_FRICTION, F(mu_scale), "", D_NONE, 0, 10, 0, 1.0, 1.0,
     "the tyre's scale on the ground's friction value: mu0 = MU_SCALE * mu(ground) (§6)"},
    {"SLIP_A", SEC_LONGITUDINAL, F(slip_a), "", D_NONE, 0, 10, 0, 0.25, 0.25,
     "a of (14): the slow fall of mu(s) beyond the peak"},
    {"SLIP_B", SEC_LONGITUDINAL, F(slip_b), "", D_NONE, 0, 1000, K_MIN_OPEN, 10, 10,
     "b of (14): how fast mu(s) rises with slip"},
    {"LATERAL_K", SEC_LATERAL, F(lateral_k), "1/rad", D_PER_ANGLE, 0, 1000, K_MIN_OPEN, 5, 5,
     "K of (29): F_y = -sign(a) mu0 N (1 - exp(-K |a|))"},
    {"RELAXATION_LENGTH_X", SEC_TRANSIENT, F(relaxation_length_x), "m", D_LENGTH, 0, 10,
     K_MIN_OPEN, 0.30, 0.30, "longitudinal relaxation length sigma_x of §9"},
    {"RELAXATION_LENGTH_Y", SEC_TRANSIENT, F(relaxation_length_y), "m", D_LENGTH, 0, 10,
     K_MIN_OPEN, 0.50, 0.50, "lateral relaxation length sigma_y of §9"},
    {"C_TANGENTIAL", SEC_TRANSIENT, F(c_tangential), "s/m", D_TIME_PER_LENGTH, 0, 100, 0, 0.2,
     0.2, "damping of the slip states at standstill (§9)"},
    {"V_MIN", SEC_TRANSIENT, F(v_min), "m/s", D_SPEED, 0, 10, K_MIN_OPEN, 0.05, 0.05,
     "v_min of the slip ratio and slip angle denominators (§6-7)"},
    {"SUPERELLIPSE_N", SEC_CONTACT_AREA, F(superellipse_n), "", D_NONE, 1, 100, 0, 3.0, 3.0,
     "super-ellipse exponent n of (37): 2 ellipse, large n rectangle (§11)"},
    {"CONTACT_HALF_WIDTH", SEC_CONTACT_AREA, F(contact_half_width), "m", D_LENGTH, 0, 5,
     K_MIN_OPEN | K_DERIVED, 0.30, 0, "footprint half-width b of (37) (§11); omitted: WIDTH/2"},
    {"ELEMENT_AREA", SEC_CONTACT_AREA, F(element_area), "m^2", D_AREA, 0, 25, 0, 0, 0,
     "area A_e of one element in contact (§11); 0 = arc length x disc width"},
    {"OUTSIDE_MODE", SEC_MODEL, F(outside_mode), "", D_NONE, 0, 1, K_INT, 0, 0,
     "off the grid: 0 edge height held, 1 no contact (§12)"},
    {"INTERRADIAL_MODEL", SEC_MODEL, F(interradial_model), "", D_NONE, 0, 1, K_INT, 1, 1,
     "0 the first build's literal (3)-(4), 1 the radial-interradial ring (§4)"},
};
#undef F

#define NKEYS (sizeof sk_tyre_keys / sizeof sk_tyre_keys[0])

/* Keys of the file that are not parameters: the header, units and model
 * identification. Each takes a quoted string except FILE_VERSION. */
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

#define PROPERTY_FILE_FORMAT "SKOG5DISC"

/* --- small helpers ---------------------------------------------------------- */

static double *field(skog_tyre_params *p, const sk_tyre_key *k) {
  return (double *)(void *)((char *)p + k->offset);
}
static double field_get(const skog_tyre_params *p, const sk_tyre_key *k) {
  return *(const double *)(const void *)((const char *)p + k->offset);
}

static const sk_tyre_key *find_key(const char *s, size_t n) {
  for (size_t i = 0; i < NKEYS; i++)
    if (sk_tir_name_equal(s, n, sk_tyre_keys[i].name)) return &sk_tyre_keys[i];
  return NULL;
}

static int find_meta(const char *s, size_t n) {
  for (int m = 0; m < NMETA; m++)
    if (sk_tir_name_equal(s, n, meta_name(m))) return m;
  return -1;
}

static int find_section(const char *s, size_t n) {
  for (int i = 0; i < SEC_COUNT; i++)
    if (sk_tir_name_equal(s, n, section_names[i])) return i;
  return -1;
}

/* "[0, 5] m", "(0, 5] m", "an odd whole number in [1, 15]" */
static void describe_range(const sk_tyre_key *k, char *buf, size_t cap) {
  const char *what = (k->flags & K_ODD) ? "an odd whole number in " : (k->flags & K_INT) ? "a whole number in " : "";
  snprintf(buf, cap, "%s%c%.10g, %.10g]%s%s", what, (k->flags & K_MIN_OPEN) ? '(' : '[', k->min,
           k->max, k->unit[0] ? " " : "", k->unit);
}

static int in_range(const sk_tyre_key *k, double v) {
  if (!isfinite(v)) return 0;
  if ((k->flags & K_MIN_OPEN) ? !(v > k->min) : !(v >= k->min)) return 0;
  if (!(v <= k->max)) return 0;
  if ((k->flags & (K_INT | K_ODD)) && v != floor(v)) return 0;
  if ((k->flags & K_ODD) && fmod(v, 2.0) == 0.0) return 0;
  return 1;
}

/* The cross-field rules; on a breach fills *a and *b with the two keys and
 * why with the reason (the values are in it). */
typedef struct {
  const char *a, *b;
  char why[160];
} cross_breach;

static int check_cross(const skog_tyre_params *p, cross_breach *br) {
  if (p->contact_half_width > p->width) {
    br->a = "CONTACT_HALF_WIDTH", br->b = "WIDTH";
    snprintf(br->why, sizeof br->why, "%.10g m exceeds WIDTH %.10g m", p->contact_half_width,
             p->width);
    return 1;
  }
  if (p->shoulder_drop >= p->unloaded_radius) {
    br->a = "SHOULDER_DROP", br->b = "UNLOADED_RADIUS";
    snprintf(br->why, sizeof br->why, "%.10g m is not less than UNLOADED_RADIUS %.10g m",
             p->shoulder_drop, p->unloaded_radius);
    return 1;
  }
  if (p->k1 <= 0 && p->k2 <= 0) {
    br->a = "K2", br->b = "K1";
    snprintf(br->why, sizeof br->why, "0 with K1 0: the tyre would carry no load");
    return 1;
  }
  if (p->slip_b <= p->slip_a) {
    br->a = "SLIP_B", br->b = "SLIP_A";
    snprintf(br->why, sizeof br->why,
             "%.10g is not greater than SLIP_A %.10g: mu(s) of (14) would never rise above 0",
             p->slip_b, p->slip_a);
    return 1;
  }
  return 0;
}

/* --- public: default, copy, free, get, set ------------------------------------ */

static skog_tyre_params *params_new(void) {
  skog_tyre_params *p = calloc(1, sizeof *p);
  if (p)
    for (size_t i = 0; i < NKEYS; i++) *field(p, &sk_tyre_keys[i]) = sk_tyre_keys[i].def;
  return p;
}

int skog_tyre_params_default(skog_tyre_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = params_new();
  if (!*out) return sk_fail(err, SKOG_ENOMEM, "out of memory for a tyre parameter set");
  return SKOG_OK;
}

int skog_tyre_params_copy(const skog_tyre_params *params, skog_tyre_params **out,
                          skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!params) return sk_fail(err, SKOG_EINVAL, "params is NULL");
  skog_tyre_params *p = malloc(sizeof *p);
  if (!p) return sk_fail(err, SKOG_ENOMEM, "out of memory for a tyre parameter set");
  memcpy(p, params, sizeof *p);
  *out = p;
  return SKOG_OK;
}

void skog_tyre_params_free(skog_tyre_params *params) { free(params); }

int skog_tyre_params_get(const skog_tyre_params *params, const char *key, double *value) {
  if (!value) return SKOG_EINVAL;
  *value = 0;
  if (!params || !key) return SKOG_EINVAL;
  const sk_tyre_key *k = find_key(key, strlen(key));
  if (!k) return SKOG_EKEY;
  *value = field_get(params, k);
  return SKOG_OK;
}

int skog_tyre_params_set(skog_tyre_params *params, const char *key, double value,
                         skog_error *err) {
  sk_clear_error(err);
  if (!params) return sk_fail(err, SKOG_EINVAL, "params is NULL");
  if (!key) return sk_fail(err, SKOG_EINVAL, "key is NULL");
  char shown[64];
  size_t n = strlen(key);
  const sk_tyre_key *k = find_key(key, n);
  if (!k) {
    sk_tir_printable(shown, sizeof shown, key, n);
    return sk_fail(err, SKOG_EKEY, "%s: unknown tyre parameter key", shown);
  }
  if (!isfinite(value)) return sk_fail(err, SKOG_EINVAL, "%s: value is not finite", k->name);
  if (!in_range(k, value)) {
    char range[96];
    describe_range(k, range, sizeof range);
    return sk_fail(err, SKOG_ERANGE, "%s: %.10g is out of range: must be %s", k->name, value,
                   range);
  }
  /* Setting ELEMENTS or DISCS leaves the reference counts alone: that is
   * how a user re-discretises a tyre and the physics rescales k1, k2, k. */
  skog_tyre_params trial = *params;
  *field(&trial, k) = value;
  cross_breach br;
  if (check_cross(&trial, &br))
    return sk_fail(err, SKOG_ERANGE, "%s: %s (set %s first)", br.a, br.why,
                   strcmp(k->name, br.a) == 0 ? br.b : br.a);
  *params = trial;
  return SKOG_OK;
}

/* --- the property file ---------------------------------------------------------- */

typedef struct {
  const char *name;
  skog_error *err;
  unsigned lines; /* lines read so far; at the end, the file's last line */
  unsigned key_line[NKEYS];
  double raw[NKEYS]; /* as written, in the file's units */
  unsigned meta_line[NMETA];
  double unit_si[SK_U_COUNT]; /* SI value of the file's unit of each quantity */
  unsigned section_first[SEC_COUNT], section_last[SEC_COUNT];
  int section; /* current, -1 before the first */
} tir_reader;

static int at(tir_reader *r, unsigned line, int code, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* "FILE:LINE: KEY: what is wrong" (without "KEY: " when key is NULL). */
static int at(tir_reader *r, unsigned line, int code, const char *key, const char *fmt, ...) {
  char what[200];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (key) return sk_fail(r->err, code, "%s:%u: %s: %s", r->name, line, key, what);
  return sk_fail(r->err, code, "%s:%u: %s", r->name, line, what);
}

static int read_value(tir_reader *r, const char *key, const char *s, size_t n,
                      sk_tir_value *v) {
  char why[160];
  int rc = sk_tir_read_value(s, n, v, why, sizeof why);
  return rc ? at(r, r->lines, rc, key, "%s", why) : SKOG_OK;
}

/* The section a key belongs in, checked against where it stands. */
static int check_section(tir_reader *r, const char *key, int wanted) {
  if (r->section == wanted) return SKOG_OK;
  if (r->section < 0)
    return at(r, r->lines, SKOG_EFORMAT, key, "outside any section (it belongs in [%s])",
              section_names[wanted]);
  return at(r, r->lines, SKOG_EFORMAT, key, "in section [%s], but it belongs in [%s]",
            section_names[r->section], section_names[wanted]);
}

static int read_meta(tir_reader *r, int m, const sk_tir_value *v) {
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
  switch (m) {
    case M_FILE_TYPE:
      if (!sk_tir_name_equal(v->s, v->n, "tir"))
        return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not 'tir'", shown);
      return SKOG_OK;
    case M_FILE_FORMAT:
      if (!sk_tir_name_equal(v->s, v->n, "ASCII"))
        return at(r, r->lines, SKOG_EUNSUPPORTED, key, "'%s' is not supported (only 'ASCII')",
                  shown);
      return SKOG_OK;
    case M_PROPERTY_FILE_FORMAT:
      if (!sk_tir_name_equal(v->s, v->n, PROPERTY_FILE_FORMAT))
        return at(r, r->lines, SKOG_EUNSUPPORTED, key,
                  "'%s' is not a five-disc tyre ('" PROPERTY_FILE_FORMAT "')", shown);
      return SKOG_OK;
    default: {
      int q = m - M_UNIT0;
      double si = sk_tir_unit_value(q, v->s, v->n);
      if (si == 0) {
        char known[200];
        sk_tir_unit_list(q, known, sizeof known);
        return at(r, r->lines, SKOG_EUNSUPPORTED, key, "unknown unit '%s' (known: %s)", shown,
                  known);
      }
      r->unit_si[q] = si;
      return SKOG_OK;
    }
  }
}

static int read_key_line(tir_reader *r, const char *s, size_t n) {
  size_t i = 0;
  while (i < n && sk_tir_is_name_char(s[i])) i++;
  const char *name = s;
  size_t name_n = i;
  while (i < n && sk_tir_is_space(s[i])) i++;
  char shown[64];
  sk_tir_printable(shown, sizeof shown, name, name_n);
  if (i == n || s[i] != '=')
    return at(r, r->lines, SKOG_EFORMAT, NULL,
              "not a section, 'KEY = value', comment or blank line");
  i++;
  const sk_tyre_key *k = find_key(name, name_n);
  int m = k ? -1 : find_meta(name, name_n);
  if (!k && m < 0) return at(r, r->lines, SKOG_EKEY, shown, "unknown key");
  const char *key = k ? k->name : meta_name(m);
  int rc = check_section(r, key, k ? k->section : meta_section(m));
  if (rc) return rc;
  unsigned *seen = k ? &r->key_line[k - sk_tyre_keys] : &r->meta_line[m];
  if (*seen) return at(r, r->lines, SKOG_EFORMAT, key, "duplicate key (first at line %u)", *seen);
  sk_tir_value v = {0, NULL, 0};
  rc = read_value(r, key, s + i, n - i, &v);
  if (rc) return rc;
  *seen = r->lines;
  if (m >= 0) return read_meta(r, m, &v);
  sk_tir_printable(shown, sizeof shown, v.s, v.n);
  if (v.quoted || !sk_tir_number_syntax(v.s, v.n))
    return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not a number", shown);
  double x = sk_tir_parse_number(v.s, v.n);
  if (!isfinite(x)) return at(r, r->lines, SKOG_ERANGE, key, "'%s' is too large", shown);
  r->raw[k - sk_tyre_keys] = x;
  return SKOG_OK;
}

static int read_section_line(tir_reader *r, const char *s, size_t n) {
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
  int sec = find_section(s + start, name_n);
  if (sec < 0) return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: unknown section", shown);
  if (r->section_first[sec])
    return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: duplicate section (first at line %u)",
              section_names[sec], r->section_first[sec]);
  r->section = sec;
  r->section_first[sec] = r->lines;
  return SKOG_OK;
}

static int read_line(tir_reader *r, const char *s, size_t n) {
  char why[96];
  if (sk_tir_check_bytes(s, n, why, sizeof why)) return at(r, r->lines, SKOG_EFORMAT, NULL, "%s", why);
  size_t i = 0;
  while (i < n && sk_tir_is_space(s[i])) i++;
  if (i == n || s[i] == '$') return SKOG_OK;
  if (s[i] == '[') return read_section_line(r, s + i, n - i);
  if (sk_tir_is_name_start(s[i])) return read_key_line(r, s + i, n - i);
  return at(r, r->lines, SKOG_EFORMAT, NULL,
            "not a section, 'KEY = value', comment or blank line");
}

/* The line a missing key is reported at: the end of its section if the file
 * has that section, else the end of the file. */
static unsigned section_end(const tir_reader *r, int sec) {
  return r->section_first[sec] ? r->section_last[sec] : r->lines;
}

/* After the last line: required keys, units, ranges, derived keys, the
 * cross-field rules. */
static int finish(tir_reader *r, skog_tyre_params *p) {
  if (!r->meta_line[M_PROPERTY_FILE_FORMAT])
    return at(r, section_end(r, SEC_MODEL), SKOG_EKEY, "PROPERTY_FILE_FORMAT",
              "missing required key (in [MODEL], = '" PROPERTY_FILE_FORMAT "')");
  for (size_t i = 0; i < NKEYS; i++) {
    const sk_tyre_key *k = &sk_tyre_keys[i];
    if ((k->flags & K_REQUIRED) && !r->key_line[i])
      return at(r, section_end(r, k->section), SKOG_EKEY, k->name,
                "missing required key (in [%s])", section_names[k->section]);
  }
  if (!r->meta_line[M_UNIT0 + SK_U_PRESSURE])
    r->unit_si[SK_U_PRESSURE] = r->unit_si[SK_U_FORCE] / (r->unit_si[SK_U_LENGTH] * r->unit_si[SK_U_LENGTH]);
  /* Convert to SI and check the ranges; of several bad values the one
   * nearest the top of the file is reported. */
  const sk_tyre_key *bad = NULL;
  for (size_t i = 0; i < NKEYS; i++) {
    const sk_tyre_key *k = &sk_tyre_keys[i];
    if (!r->key_line[i]) {
      *field(p, k) = k->absent;
      continue;
    }
    double scale = 1.0;
    for (int q = 0; q < SK_U_COUNT; q++)
      for (int e = 0; e < abs(k->dim[q]); e++)
        scale = k->dim[q] > 0 ? scale * r->unit_si[q] : scale / r->unit_si[q];
    double v = r->raw[i] * scale;
    *field(p, k) = v;
    if (!in_range(k, v) && (!bad || r->key_line[i] < r->key_line[bad - sk_tyre_keys])) bad = k;
  }
  if (bad) {
    char range[96];
    describe_range(bad, range, sizeof range);
    return at(r, r->key_line[bad - sk_tyre_keys], SKOG_ERANGE, bad->name,
              "%.10g%s%s is out of range: must be %s", field_get(p, bad),
              bad->unit[0] ? " " : "", bad->unit, range);
  }
  /* Derived when omitted: the reference counts are the file's own counts
   * (model.md §4); the footprint half-width is half the section width. */
  const sk_tyre_key *base = sk_tyre_keys;
  for (size_t i = 0; i < NKEYS; i++) {
    const sk_tyre_key *k = &base[i];
    if (!(k->flags & K_DERIVED) || r->key_line[i]) continue;
    if (k->offset == offsetof(struct skog_tyre_params, reference_discs))
      p->reference_discs = p->discs;
    else if (k->offset == offsetof(struct skog_tyre_params, reference_elements))
      p->reference_elements = p->elements;
    else if (k->offset == offsetof(struct skog_tyre_params, contact_half_width))
      p->contact_half_width = 0.5 * p->width;
  }
  cross_breach br;
  if (check_cross(p, &br)) {
    const sk_tyre_key *ka = find_key(br.a, strlen(br.a)), *kb = find_key(br.b, strlen(br.b));
    unsigned la = ka ? r->key_line[ka - base] : 0, lb = kb ? r->key_line[kb - base] : 0;
    unsigned line = la ? la : lb ? lb : r->lines;
    return at(r, line, SKOG_ERANGE, br.a, "%s", br.why);
  }
  return SKOG_OK;
}

int skog_tyre_params_load_memory(const char *text, size_t size, const char *name,
                                 skog_tyre_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!name) name = "<memory>";
  if (!text && size) return sk_fail(err, SKOG_EINVAL, "%s: text is NULL", name);
  if (size > SK_TIR_MAX_FILE)
    return sk_fail(err, SKOG_EFORMAT, "%s: %zu bytes is too large for a tyre property file",
                   name, size);
  tir_reader *r = calloc(1, sizeof *r);
  skog_tyre_params *p = params_new();
  if (!r || !p) {
    free(r);
    free(p);
    return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", name);
  }
  r->name = name;
  r->err = err;
  r->section = -1;
  for (int q = 0; q < SK_U_COUNT; q++) r->unit_si[q] = 1.0;

  int rc = SKOG_OK;
  size_t pos = 0, n;
  const char *line;
  while (rc == SKOG_OK && sk_tir_next_line(text, size, &pos, &line, &n)) {
    r->lines++;
    if (n > SK_TIR_MAX_LINE) {
      rc = at(r, r->lines, SKOG_EFORMAT, NULL, "line longer than %d bytes", SK_TIR_MAX_LINE);
      break;
    }
    rc = read_line(r, line, n);
    if (rc == SKOG_OK && r->section >= 0) r->section_last[r->section] = r->lines;
  }
  if (rc == SKOG_OK) {
    if (r->lines == 0) r->lines = 1; /* an empty file's errors are at line 1 */
    rc = finish(r, p);
  }
  free(r);
  if (rc != SKOG_OK) {
    free(p);
    return rc;
  }
  *out = p;
  return SKOG_OK;
}

int skog_tyre_params_load(const char *path, skog_tyre_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!path) return sk_fail(err, SKOG_EINVAL, "path is NULL");
  char *buf;
  size_t size;
  int rc = sk_tir_read_file(path, SK_TIR_MAX_FILE, "tyre property file", &buf, &size, err);
  if (rc == SKOG_OK) rc = skog_tyre_params_load_memory(buf, size, path, out, err);
  free(buf);
  return rc;
}

/* --- the key table for tests, tools and docs; writing a file ------------------- */

size_t sk_tyre_key_count(void) { return NKEYS; }

int sk_tyre_key_info_at(size_t i, sk_tyre_key_info *out) {
  if (!out || i >= NKEYS) return SKOG_EINVAL;
  const sk_tyre_key *k = &sk_tyre_keys[i];
  out->name = k->name;
  out->section = section_names[k->section];
  out->unit = k->unit;
  out->min = k->min;
  out->max = k->max;
  out->min_open = (k->flags & K_MIN_OPEN) != 0;
  out->integer = (k->flags & (K_INT | K_ODD)) != 0;
  out->odd = (k->flags & K_ODD) != 0;
  out->required = (k->flags & K_REQUIRED) != 0;
  out->derived = (k->flags & K_DERIVED) != 0;
  out->def = k->def;
  out->absent = k->absent;
  out->meaning = k->meaning;
  return SKOG_OK;
}

int sk_tyre_params_write(const skog_tyre_params *params, FILE *f, const char *title) {
  if (!params || !f) return SKOG_EINVAL;
  char clean[SK_TIR_MAX_LINE / 2];
  if (title) sk_tir_printable(clean, sizeof clean, title, strlen(title));
  fprintf(f, "$ Skog five-disc tyre property file (docs/formats/tyre.md)%s%s\n",
          title ? ": " : "", title ? clean : "");
  fprintf(f, "[MDI_HEADER]\nFILE_TYPE = 'tir'\nFILE_VERSION = 1.0\nFILE_FORMAT = 'ASCII'\n");
  fprintf(f, "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radians'\nMASS = 'kg'\n"
             "TIME = 'second'\n");
  for (int sec = SEC_MODEL; sec < SEC_COUNT; sec++) {
    fprintf(f, "[%s]\n", section_names[sec]);
    if (sec == SEC_MODEL) fprintf(f, "PROPERTY_FILE_FORMAT = '" PROPERTY_FILE_FORMAT "'\n");
    for (size_t i = 0; i < NKEYS; i++) {
      const sk_tyre_key *k = &sk_tyre_keys[i];
      if (k->section != sec) continue;
      char num[40];
      sk_tir_format_number(num, sizeof num, field_get(params, k));
      fprintf(f, "%-20s = %-24s $ %s%s%s\n", k->name, num, k->unit, k->unit[0] ? ", " : "",
              k->meaning);
    }
  }
  return (fflush(f) == 0 && !ferror(f)) ? SKOG_OK : SKOG_EIO;
}
