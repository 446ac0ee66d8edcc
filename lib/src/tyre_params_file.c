/* The tyre property file read (TeimOrbit layout of ADAMS .tir files,
 * docs/formats/tyre.md): the ranges, derived keys and cross-field rules of
 * the key table (tyre_keys.h), each message "FILE:LINE: KEY: what". The
 * sections, the header, unit and model keys, the keys' lines and the
 * required keys are the keyed file reader's (keyed_file.c), shared with
 * the soil file; the text itself (lexing, numbers, units, the file in
 * memory) is text/tir_text.c's. */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "keyed_file.h"
#include "tyre_keys.h"

_Static_assert((int)SEC_MDI_HEADER == SK_KF_SEC_MDI_HEADER && (int)SEC_UNITS == SK_KF_SEC_UNITS &&
                   (int)SEC_MODEL == SK_KF_SEC_MODEL,
               "a keyed file's sections come first");

/* After the lines, the required keys and the units (keyed_file.c): ranges,
 * derived keys, the cross-field rules. */
static int finish(const sk_kf_reader *r, void *set) {
  skog_tyre_params *p = set;
  /* Convert to SI and check the ranges; of several bad values the one
   * nearest the top of the file is reported. */
  const sk_tyre_key *bad = NULL;
  for (size_t i = 0; i < SK_TYRE_NKEYS; i++) {
    const sk_tyre_key *k = &sk_tyre_keys[i];
    if (!r->key_line[i]) {
      *sk_tyre_field(p, k) = k->absent;
      continue;
    }
    double scale = 1.0;
    for (int q = 0; q < SK_U_COUNT; q++)
      for (int e = 0; e < abs(k->dim[q]); e++)
        scale = k->dim[q] > 0 ? scale * r->unit_si[q] : scale / r->unit_si[q];
    double v = r->raw[i] * scale;
    *sk_tyre_field(p, k) = v;
    if (!sk_tyre_key_in_range(k, v) && (!bad || r->key_line[i] < r->key_line[bad - sk_tyre_keys])) bad = k;
  }
  if (bad) {
    char range[96];
    sk_tyre_key_describe_range(bad, range, sizeof range);
    return sk_kf_fail_at(r, r->key_line[bad - sk_tyre_keys], SKOG_ERANGE, bad->name,
                         "%.10g%s%s is out of range: must be %s", sk_tyre_field_get(p, bad),
                         bad->unit[0] ? " " : "", bad->unit, range);
  }
  /* Derived when omitted: the reference counts are the file's own counts
   * (model.md §4); the footprint half-width is half the section width. */
  const sk_tyre_key *base = sk_tyre_keys;
  for (size_t i = 0; i < SK_TYRE_NKEYS; i++) {
    const sk_tyre_key *k = &base[i];
    if (!(k->flags & K_DERIVED) || r->key_line[i]) continue;
    if (k->offset == offsetof(struct skog_tyre_params, reference_discs))
      p->reference_discs = p->discs;
    else if (k->offset == offsetof(struct skog_tyre_params, reference_elements))
      p->reference_elements = p->elements;
    else if (k->offset == offsetof(struct skog_tyre_params, contact_half_width))
      p->contact_half_width = 0.5 * p->width;
  }
  sk_tyre_cross_breach br;
  if (sk_tyre_check_cross(p, &br)) {
    const sk_tyre_key *ka = sk_tyre_key_find(br.a, strlen(br.a)), *kb = sk_tyre_key_find(br.b, strlen(br.b));
    unsigned la = ka ? r->key_line[ka - base] : 0, lb = kb ? r->key_line[kb - base] : 0;
    unsigned line = la ? la : lb ? lb : r->lines;
    return sk_kf_fail_at(r, line, SKOG_ERANGE, br.a, "%s", br.why);
  }
  return SKOG_OK;
}

static void key_at(size_t i, sk_kf_key *out) {
  out->name = sk_tyre_keys[i].name;
  out->section = sk_tyre_keys[i].section;
  out->required = (sk_tyre_keys[i].flags & K_REQUIRED) != 0;
}
static void *set_new(void) { return sk_tyre_params_new(); }
static void set_free(void *p) { skog_tyre_params_free(p); }

static const sk_kf_format tyre_file = {
    .what = "tyre property file", .file_type = "tir",
    .property_format = SK_TYRE_PROPERTY_FILE_FORMAT, .property_what = "a five-disc tyre",
    .section_names = sk_tyre_section_names, .sections = SEC_COUNT, .keys = SK_TYRE_NKEYS,
    .key_at = key_at, .params_new = set_new, .params_free = set_free, .finish = finish};

int skog_tyre_params_load_memory(const char *text, size_t size, const char *name,
                                 skog_tyre_params **out, skog_error *err) {
  void *p = NULL;
  int rc = sk_kf_load_memory(&tyre_file, text, size, name, out ? &p : NULL, err);
  if (out) *out = p;
  return rc;
}

int skog_tyre_params_load(const char *path, skog_tyre_params **out, skog_error *err) {
  void *p = NULL;
  int rc = sk_kf_load(&tyre_file, path, out ? &p : NULL, err);
  if (out) *out = p;
  return rc;
}
