/* A keyed text file read against a format's key table (keyed_file.h):
 * sections, the header, model and unit keys, the format's keys and their
 * lines, the required keys and the units; the numbers are the format's. */
#include "keyed_file.h"

#include <math.h>
#include <stdlib.h>

#include "error_report.h"

#define at sk_kf_fail_at

static const char *meta_name(int m) {
  static const char *const names[SK_KF_UNIT0] = {"FILE_TYPE", "FILE_VERSION", "FILE_FORMAT",
                                                 "PROPERTY_FILE_FORMAT"};
  return m < SK_KF_UNIT0 ? names[m] : sk_tir_unit_keys[m - SK_KF_UNIT0];
}

static int meta_section(int m) {
  if (m <= SK_KF_FILE_FORMAT) return SK_KF_SEC_MDI_HEADER;
  if (m == SK_KF_PROPERTY_FILE_FORMAT) return SK_KF_SEC_MODEL;
  return SK_KF_SEC_UNITS;
}

static int find_meta(const char *s, size_t n) {
  for (int m = 0; m < SK_KF_NMETA; m++)
    if (sk_tir_name_equal(s, n, meta_name(m))) return m;
  return -1;
}

/* The format's key named s[0..n) (its row in *k), -1 if none. */
static long find_key(const sk_kf_format *f, const char *s, size_t n, sk_kf_key *k) {
  for (size_t i = 0; i < f->keys; i++) {
    f->key_at(i, k);
    if (sk_tir_name_equal(s, n, k->name)) return (long)i;
  }
  return -1;
}

static int find_section(const sk_kf_format *f, const char *s, size_t n) {
  for (int i = 0; i < f->sections; i++)
    if (sk_tir_name_equal(s, n, f->section_names[i])) return i;
  return -1;
}

/* --- the lines ----------------------------------------------------------------- */

/* The section a key belongs in, checked against where it stands. */
static int check_section(sk_kf_reader *r, const char *key, int wanted) {
  const char *const *names = r->format->section_names;
  if (r->section == wanted) return SKOG_OK;
  if (r->section < 0)
    return at(r, r->lines, SKOG_EFORMAT, key, "outside any section (it belongs in [%s])",
              names[wanted]);
  return at(r, r->lines, SKOG_EFORMAT, key, "in section [%s], but it belongs in [%s]",
            names[r->section], names[wanted]);
}

static int read_meta(sk_kf_reader *r, int m, const sk_tir_value *v) {
  const sk_kf_format *f = r->format;
  const char *key = meta_name(m);
  char shown[64];
  sk_tir_printable(shown, sizeof shown, v->s, v->n);
  if (m == SK_KF_FILE_VERSION) {
    if (v->quoted || !sk_tir_number_syntax(v->s, v->n) || !isfinite(sk_tir_parse_number(v->s, v->n)))
      return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not a number", shown);
    return SKOG_OK;
  }
  if (!v->quoted)
    return at(r, r->lines, SKOG_EFORMAT, key, "expected a quoted string, found '%s'", shown);
  switch (m) {
    case SK_KF_FILE_TYPE:
      if (!sk_tir_name_equal(v->s, v->n, f->file_type))
        return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not '%s'", shown, f->file_type);
      return SKOG_OK;
    case SK_KF_FILE_FORMAT:
      if (!sk_tir_name_equal(v->s, v->n, "ASCII"))
        return at(r, r->lines, SKOG_EUNSUPPORTED, key, "'%s' is not supported (only 'ASCII')",
                  shown);
      return SKOG_OK;
    case SK_KF_PROPERTY_FILE_FORMAT:
      if (!sk_tir_name_equal(v->s, v->n, f->property_format))
        return at(r, r->lines, SKOG_EUNSUPPORTED, key, "'%s' is not %s ('%s')", shown,
                  f->property_what, f->property_format);
      return SKOG_OK;
    default: {
      int q = m - SK_KF_UNIT0;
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

static int read_key_line(sk_kf_reader *r, const char *s, size_t n) {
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
  sk_kf_key k;
  long ki = find_key(r->format, name, name_n, &k);
  int m = ki >= 0 ? -1 : find_meta(name, name_n);
  if (ki < 0 && m < 0) return at(r, r->lines, SKOG_EKEY, shown, "unknown key");
  const char *key = ki >= 0 ? k.name : meta_name(m);
  int rc = check_section(r, key, ki >= 0 ? k.section : meta_section(m));
  if (rc) return rc;
  unsigned *seen = ki >= 0 ? &r->key_line[ki] : &r->meta_line[m];
  if (*seen) return at(r, r->lines, SKOG_EFORMAT, key, "duplicate key (first at line %u)", *seen);
  sk_tir_value v = {0, NULL, 0};
  char why[160];
  rc = sk_tir_read_value(s + i, n - i, &v, why, sizeof why);
  if (rc) return at(r, r->lines, rc, key, "%s", why);
  *seen = r->lines;
  if (m >= 0) return read_meta(r, m, &v);
  sk_tir_printable(shown, sizeof shown, v.s, v.n);
  if (v.quoted || !sk_tir_number_syntax(v.s, v.n))
    return at(r, r->lines, SKOG_EFORMAT, key, "'%s' is not a number", shown);
  double x = sk_tir_parse_number(v.s, v.n);
  if (!isfinite(x)) return at(r, r->lines, SKOG_ERANGE, key, "'%s' is too large", shown);
  r->raw[ki] = x;
  return SKOG_OK;
}

static int read_section_line(sk_kf_reader *r, const char *s, size_t n) {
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
  int sec = find_section(r->format, s + start, name_n);
  if (sec < 0) return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: unknown section", shown);
  if (r->section_first[sec])
    return at(r, r->lines, SKOG_EFORMAT, NULL, "[%s]: duplicate section (first at line %u)",
              r->format->section_names[sec], r->section_first[sec]);
  r->section = sec;
  r->section_first[sec] = r->lines;
  return SKOG_OK;
}

static int section_line(void *r, const char *s, size_t n) { return read_section_line(r, s, n); }
static int key_line(void *r, const char *s, size_t n) { return read_key_line(r, s, n); }
static void end_line(void *ctx) {
  sk_kf_reader *r = ctx;
  if (r->section >= 0) r->section_last[r->section] = r->lines;
}

/* --- after the last line ---------------------------------------------------------- */

/* The line a missing key is reported at: the end of its section if the file
 * has that section, else the end of the file. */
static unsigned section_end(const sk_kf_reader *r, int sec) {
  return r->section_first[sec] ? r->section_last[sec] : r->lines;
}

/* The required keys, then the units every format reads the same way. */
static int settle(sk_kf_reader *r) {
  const sk_kf_format *f = r->format;
  if (!r->meta_line[SK_KF_PROPERTY_FILE_FORMAT])
    return at(r, section_end(r, SK_KF_SEC_MODEL), SKOG_EKEY, "PROPERTY_FILE_FORMAT",
              "missing required key (in [%s], = '%s')", f->section_names[SK_KF_SEC_MODEL],
              f->property_format);
  for (size_t i = 0; i < f->keys; i++) {
    sk_kf_key k;
    f->key_at(i, &k);
    if (k.required && !r->key_line[i])
      return at(r, section_end(r, k.section), SKOG_EKEY, k.name, "missing required key (in [%s])",
                f->section_names[k.section]);
  }
  if (!r->meta_line[SK_KF_UNIT0 + SK_U_PRESSURE])
    r->unit_si[SK_U_PRESSURE] =
        r->unit_si[SK_U_FORCE] / (r->unit_si[SK_U_LENGTH] * r->unit_si[SK_U_LENGTH]);
  return SKOG_OK;
}

static void reader_free(sk_kf_reader *r) {
  if (!r) return;
  free(r->key_line);
  free(r->raw);
  free(r->section_first);
  free(r->section_last);
  free(r);
}

static sk_kf_reader *reader_new(const sk_kf_format *f, const char *name, skog_error *err) {
  sk_kf_reader *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->key_line = calloc(f->keys, sizeof *r->key_line);
  r->raw = calloc(f->keys, sizeof *r->raw);
  r->section_first = calloc((size_t)f->sections, sizeof *r->section_first);
  r->section_last = calloc((size_t)f->sections, sizeof *r->section_last);
  if (!r->key_line || !r->raw || !r->section_first || !r->section_last) {
    reader_free(r);
    return NULL;
  }
  r->format = f;
  r->name = name;
  r->err = err;
  r->section = -1;
  for (int q = 0; q < SK_U_COUNT; q++) r->unit_si[q] = 1.0;
  return r;
}

/* --- loads ------------------------------------------------------------------------ */

int sk_kf_load_memory(const sk_kf_format *f, const char *text, size_t size, const char *name,
                      void **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!name) name = "<memory>";
  if (!text && size) return sk_fail(err, SKOG_EINVAL, "%s: text is NULL", name);
  if (size > SK_TIR_MAX_FILE)
    return sk_fail(err, SKOG_EFORMAT, "%s: %zu bytes is too large for a %s", name, size, f->what);
  sk_kf_reader *r = reader_new(f, name, err);
  void *p = f->params_new();
  if (!r || !p) {
    reader_free(r);
    f->params_free(p);
    return sk_fail(err, SKOG_ENOMEM, "%s: out of memory", name);
  }
  const sk_tir_lines lines = {section_line, key_line, end_line};
  int rc = sk_tir_read_lines(text, size, name, err, &r->lines, &lines, r);
  if (rc == SKOG_OK) rc = settle(r);
  if (rc == SKOG_OK) rc = f->finish(r, p);
  reader_free(r);
  if (rc != SKOG_OK) {
    f->params_free(p);
    return rc;
  }
  *out = p;
  return SKOG_OK;
}

int sk_kf_load(const sk_kf_format *f, const char *path, void **out, skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!path) return sk_fail(err, SKOG_EINVAL, "path is NULL");
  char *buf;
  size_t size;
  int rc = sk_tir_read_file(path, SK_TIR_MAX_FILE, f->what, &buf, &size, err);
  if (rc == SKOG_OK) rc = sk_kf_load_memory(f, buf, size, path, out, err);
  free(buf);
  return rc;
}
