/* The tyre parameter set: the key table, default, copy, get and set, and
 * the check a tyre makes of the set it is built from. The property file's
 * reader is tyre_params_file.c, its writer tyre_params_save.c.
 *
 * One table row per key (sk_tyre_keys below) holds everything about it:
 * name, section, field, unit and dimension, range, whether a file must give
 * it, the documented default tyre's value, and what a file that omits it
 * gets. Parsing, get, set, validation and the docs table all read that row,
 * so a key is described in one place. docs/formats/tyre.md is the user's
 * side of these files. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "tyre_keys.h"

const char *const sk_tyre_section_names[SEC_COUNT] = {
    "MDI_HEADER", "UNITS",    "MODEL",        "DIMENSION", "OPERATING_CONDITIONS", "DISCRETISATION",
    "VERTICAL",   "FRICTION", "LONGITUDINAL", "LATERAL",   "TRANSIENT",            "CONTACT_AREA"};

/* --- the key table --------------------------------------------------------- */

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
const sk_tyre_key sk_tyre_keys[] = {
    {"UNLOADED_RADIUS", SEC_DIMENSION, F(unloaded_radius), "m", D_LENGTH, 0, 5,
     K_REQUIRED | K_MIN_OPEN, 0.66655, 0, "free radius r0 (§2)"},
    {"WIDTH", SEC_DIMENSION, F(width), "m", D_LENGTH, 0, 5, K_REQUIRED | K_MIN_OPEN, 0.600, 0,
     "section width W; disc j sits at y_j = (j - (n_d+1)/2) W/n_d (§2)"},
    {"SHOULDER_DROP", SEC_DIMENSION, F(shoulder_drop), "m", D_LENGTH, 0, 5, 0, 0.010, 0,
     "crown drop of the two outermost discs, quadratic across the width (§2)"},
    {"INFLATION_PRESSURE", SEC_OPERATING_CONDITIONS, F(inflation_pressure), "Pa", D_PRESSURE, 0,
     2e6, 0, 100e3, 0, "inflation pressure the set was made for; informative, 0 = not stated"},
    {"DISCS", SEC_DISCRETISATION, F(discs), "", D_NONE, 1, SK_DISCS_MAX, K_REQUIRED | K_INT | K_ODD, 5, 0,
     "number of discs n_d (§2)"},
    {"ELEMENTS", SEC_DISCRETISATION, F(elements), "", D_NONE, 8, 1440, K_REQUIRED | K_INT, 72, 0,
     "radial elements per disc N, at 360/N degrees, element 0 straight down (§2)"},
    {"REFERENCE_DISCS", SEC_DISCRETISATION, F(reference_discs), "", D_NONE, 1, SK_DISCS_MAX,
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

/* The definition's length is the header's SK_TYRE_NKEYS (one key a field),
 * or the two declarations conflict. */

/* --- the key helpers --------------------------------------------------------- */

double *sk_tyre_field(skog_tyre_params *p, const sk_tyre_key *k) {
  return (double *)(void *)((char *)p + k->offset);
}
double sk_tyre_field_get(const skog_tyre_params *p, const sk_tyre_key *k) {
  return *(const double *)(const void *)((const char *)p + k->offset);
}

const sk_tyre_key *sk_tyre_key_find(const char *s, size_t n) {
  for (size_t i = 0; i < SK_TYRE_NKEYS; i++)
    if (sk_tir_name_equal(s, n, sk_tyre_keys[i].name)) return &sk_tyre_keys[i];
  return NULL;
}

void sk_tyre_key_describe_range(const sk_tyre_key *k, char *buf, size_t cap) {
  const char *what = (k->flags & K_ODD) ? "an odd whole number in " : (k->flags & K_INT) ? "a whole number in " : "";
  snprintf(buf, cap, "%s%c%.10g, %.10g]%s%s", what, (k->flags & K_MIN_OPEN) ? '(' : '[', k->min,
           k->max, k->unit[0] ? " " : "", k->unit);
}

int sk_tyre_key_in_range(const sk_tyre_key *k, double v) {
  if (!isfinite(v)) return 0;
  if ((k->flags & K_MIN_OPEN) ? !(v > k->min) : !(v >= k->min)) return 0;
  if (!(v <= k->max)) return 0;
  if ((k->flags & (K_INT | K_ODD)) && v != floor(v)) return 0;
  if ((k->flags & K_ODD) && fmod(v, 2.0) == 0.0) return 0;
  return 1;
}

int sk_tyre_check_cross(const skog_tyre_params *p, sk_tyre_cross_breach *br) {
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

skog_tyre_params *sk_tyre_params_new(void) {
  skog_tyre_params *p = calloc(1, sizeof *p);
  if (p)
    for (size_t i = 0; i < SK_TYRE_NKEYS; i++) *sk_tyre_field(p, &sk_tyre_keys[i]) = sk_tyre_keys[i].def;
  return p;
}

int skog_tyre_params_default(skog_tyre_params **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = sk_tyre_params_new();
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
  const sk_tyre_key *k = sk_tyre_key_find(key, strlen(key));
  if (!k) return SKOG_EKEY;
  *value = sk_tyre_field_get(params, k);
  return SKOG_OK;
}

int skog_tyre_params_set(skog_tyre_params *params, const char *key, double value,
                         skog_error *err) {
  sk_clear_error(err);
  if (!params) return sk_fail(err, SKOG_EINVAL, "params is NULL");
  if (!key) return sk_fail(err, SKOG_EINVAL, "key is NULL");
  char shown[64];
  size_t n = strlen(key);
  const sk_tyre_key *k = sk_tyre_key_find(key, n);
  if (!k) {
    sk_tir_printable(shown, sizeof shown, key, n);
    return sk_fail(err, SKOG_EKEY, "%s: unknown tyre parameter key", shown);
  }
  if (!isfinite(value)) return sk_fail(err, SKOG_EINVAL, "%s: value is not finite", k->name);
  if (!sk_tyre_key_in_range(k, value)) {
    char range[96];
    sk_tyre_key_describe_range(k, range, sizeof range);
    return sk_fail(err, SKOG_ERANGE, "%s: %.10g is out of range: must be %s", k->name, value,
                   range);
  }
  /* Setting ELEMENTS or DISCS leaves the reference counts alone: that is
   * how a user re-discretises a tyre and the physics rescales k1, k2, k. */
  skog_tyre_params trial = *params;
  *sk_tyre_field(&trial, k) = value;
  sk_tyre_cross_breach br;
  if (sk_tyre_check_cross(&trial, &br))
    return sk_fail(err, SKOG_ERANGE, "%s: %s (set %s first)", br.a, br.why,
                   strcmp(k->name, br.a) == 0 ? br.b : br.a);
  *params = trial;
  return SKOG_OK;
}


/* --- the check a tyre makes ------------------------------------------------------ */

int sk_tyre_params_check(const skog_tyre_params *p, skog_error *err) {
  for (size_t i = 0; i < SK_TYRE_NKEYS; i++) {
    const sk_tyre_key *k = &sk_tyre_keys[i];
    double v = sk_tyre_field_get(p, k);
    if (!isfinite(v)) return sk_fail(err, SKOG_EINVAL, "tyre parameter set: %s is not finite", k->name);
    if (!sk_tyre_key_in_range(k, v)) {
      char range[96];
      sk_tyre_key_describe_range(k, range, sizeof range);
      return sk_fail(err, SKOG_ERANGE, "tyre parameter set: %s: %.10g is out of range: must be %s",
                     k->name, v, range);
    }
  }
  sk_tyre_cross_breach br;
  if (sk_tyre_check_cross(p, &br)) return sk_fail(err, SKOG_ERANGE, "tyre parameter set: %s: %s", br.a, br.why);
  return SKOG_OK;
}

/* --- the key table for tests, tools and docs; writing a file ------------------- */

size_t sk_tyre_key_count(void) { return SK_TYRE_NKEYS; }

int sk_tyre_key_info_at(size_t i, sk_tyre_key_info *out) {
  if (!out || i >= SK_TYRE_NKEYS) return SKOG_EINVAL;
  const sk_tyre_key *k = &sk_tyre_keys[i];
  out->name = k->name;
  out->section = sk_tyre_section_names[k->section];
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

