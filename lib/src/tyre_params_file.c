/* The tyre property file read (TeimOrbit layout of ADAMS .tir files,
 * docs/formats/tyre.md): sections, units, keys and their lines, then the
 * ranges, derived keys and cross-field rules of the key table
 * (tyre_keys.h), each message "FILE:LINE: KEY: what". The text itself
 * (lexing, numbers, units, the file in memory) is text/tir_text.c's. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "tyre_keys.h"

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


static int find_meta(const char *s, size_t n) {
  for (int m = 0; m < NMETA; m++)
    if (sk_tir_name_equal(s, n, meta_name(m))) return m;
  return -1;
}

static int find_section(const char *s, size_t n) {
  for (int i = 0; i < SEC_COUNT; i++)
    if (sk_tir_name_equal(s, n, sk_tyre_section_names[i])) return i;
  return -1;
}

typedef struct {
  const char *name;
  skog_error *err;
  unsigned lines; /* lines read so far; at the end, the file's last line */
  unsigned key_line[SK_TYRE_NKEYS];
  double raw[SK_TYRE_NKEYS]; /* as written, in the file's units */
  unsigned meta_line[NMETA];
  double unit_si[SK_U_COUNT]; /* SI value of the file's unit of each quantity */
  unsigned section_first[SEC_COUNT], section_last[SEC_COUNT];
  int section; /* current, -1 before the first */
} tir_reader;

/* "FILE:LINE: KEY: what is wrong" (without "KEY: " when key is NULL). */
#define at(r, line, code, key, ...) \
  sk_tir_fail_at((r)->name, (r)->err, (line), (code), (key), __VA_ARGS__)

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
              sk_tyre_section_names[wanted]);
  return at(r, r->lines, SKOG_EFORMAT, key, "in section [%s], but it belongs in [%s]",
            sk_tyre_section_names[r->section], sk_tyre_section_names[wanted]);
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
      if (!sk_tir_name_equal(v->s, v->n, SK_TYRE_PROPERTY_FILE_FORMAT))
        return at(r, r->lines, SKOG_EUNSUPPORTED, key,
                  "'%s' is not a five-disc tyre ('" SK_TYRE_PROPERTY_FILE_FORMAT "')", shown);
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
  const sk_tyre_key *k = sk_tyre_key_find(name, name_n);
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
              sk_tyre_section_names[sec], r->section_first[sec]);
  r->section = sec;
  r->section_first[sec] = r->lines;
  return SKOG_OK;
}

static int section_line(void *r, const char *s, size_t n) { return read_section_line(r, s, n); }
static int key_line(void *r, const char *s, size_t n) { return read_key_line(r, s, n); }
static void end_line(void *ctx) {
  tir_reader *r = ctx;
  if (r->section >= 0) r->section_last[r->section] = r->lines;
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
              "missing required key (in [MODEL], = '" SK_TYRE_PROPERTY_FILE_FORMAT "')");
  for (size_t i = 0; i < SK_TYRE_NKEYS; i++) {
    const sk_tyre_key *k = &sk_tyre_keys[i];
    if ((k->flags & K_REQUIRED) && !r->key_line[i])
      return at(r, section_end(r, k->section), SKOG_EKEY, k->name,
                "missing required key (in [%s])", sk_tyre_section_names[k->section]);
  }
  if (!r->meta_line[M_UNIT0 + SK_U_PRESSURE])
    r->unit_si[SK_U_PRESSURE] = r->unit_si[SK_U_FORCE] / (r->unit_si[SK_U_LENGTH] * r->unit_si[SK_U_LENGTH]);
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
    return at(r, r->key_line[bad - sk_tyre_keys], SKOG_ERANGE, bad->name,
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
  skog_tyre_params *p = sk_tyre_params_new();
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

