/* The text of TeimOrbit property files (tir_text.h): lexing, numbers,
 * units and reading a file into memory, for the tyre and soil readers. */
#include "tir_text.h"

#include <errno.h>
#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../error_report.h"

int sk_tir_upper(int c) { return (c >= 'a' && c <= 'z') ? c - 'a' + 'A' : c; }

int sk_tir_name_equal(const char *a, size_t n, const char *b) {
  size_t i = 0;
  for (; i < n && b[i]; i++)
    if (sk_tir_upper((unsigned char)a[i]) != sk_tir_upper((unsigned char)b[i])) return 0;
  return i == n && b[i] == '\0';
}

void sk_tir_printable(char *dst, size_t cap, const char *s, size_t n) {
  size_t j = 0;
  const size_t limit = 40;
  for (size_t i = 0; i < n && j + 4 < cap; i++) {
    if (i == limit) {
      memcpy(dst + j, "...", 3);
      j += 3;
      break;
    }
    unsigned char c = (unsigned char)s[i];
    dst[j++] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
  }
  dst[j] = '\0';
}

int sk_tir_is_space(char c) { return c == ' ' || c == '\t'; }
int sk_tir_is_name_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
int sk_tir_is_name_char(char c) { return sk_tir_is_name_start(c) || (c >= '0' && c <= '9'); }
static int is_digit(char c) { return c >= '0' && c <= '9'; }

int sk_tir_number_syntax(const char *s, size_t n) {
  size_t i = 0, digits = 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) i++;
  while (i < n && is_digit(s[i])) i++, digits++;
  if (i < n && s[i] == '.') {
    i++;
    while (i < n && is_digit(s[i])) i++, digits++;
  }
  if (digits == 0) return 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    size_t ed = 0;
    while (i < n && is_digit(s[i])) i++, ed++;
    if (ed == 0) return 0;
  }
  return i == n;
}

/* The library must read "0.67" the same in a program that set LC_NUMERIC. */
static char locale_point(void) {
  const struct lconv *lc = localeconv();
  return (lc && lc->decimal_point && lc->decimal_point[0]) ? lc->decimal_point[0] : '.';
}

double sk_tir_parse_number(const char *s, size_t n) {
  char buf[SK_TIR_MAX_LINE + 1];
  if (n > SK_TIR_MAX_LINE) n = SK_TIR_MAX_LINE;
  memcpy(buf, s, n);
  buf[n] = '\0';
  char point = locale_point();
  if (point != '.') {
    char *dot = strchr(buf, '.');
    if (dot) *dot = point;
  }
  return strtod(buf, NULL);
}

void sk_tir_format_number(char *buf, size_t cap, double v) {
  snprintf(buf, cap, "%.17g", v);
  char point = locale_point();
  if (point != '.')
    for (char *c = buf; *c; c++)
      if (*c == point) *c = '.';
}

int sk_tir_rest_is_blank(const char *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    if (s[i] == '$') return 1;
    if (!sk_tir_is_space(s[i])) return 0;
  }
  return 1;
}

int sk_tir_read_value(const char *s, size_t n, sk_tir_value *v, char *why, size_t cap) {
  size_t i = 0;
  while (i < n && sk_tir_is_space(s[i])) i++;
  if (i == n || s[i] == '$') {
    snprintf(why, cap, "no value after '='");
    return SKOG_EFORMAT;
  }
  if (s[i] == '\'') {
    size_t start = ++i;
    while (i < n && s[i] != '\'') i++;
    if (i == n) {
      snprintf(why, cap, "unterminated quote");
      return SKOG_EFORMAT;
    }
    v->quoted = 1, v->s = s + start, v->n = i - start;
    i++;
  } else {
    size_t start = i;
    while (i < n && !sk_tir_is_space(s[i]) && s[i] != '$') i++;
    v->quoted = 0, v->s = s + start, v->n = i - start;
  }
  if (!sk_tir_rest_is_blank(s + i, n - i)) {
    char shown[64];
    while (i < n && sk_tir_is_space(s[i])) i++;
    sk_tir_printable(shown, sizeof shown, s + i, n - i);
    snprintf(why, cap, "unexpected text after the value: '%s'", shown);
    return SKOG_EFORMAT;
  }
  return SKOG_OK;
}

int sk_tir_check_bytes(const char *s, size_t n, char *why, size_t cap) {
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c == 0) {
      snprintf(why, cap, "NUL byte at column %zu", i + 1);
      return SKOG_EFORMAT;
    }
    if (c < 0x20 && c != '\t') {
      snprintf(why, cap, "control character 0x%02x at column %zu", c, i + 1);
      return SKOG_EFORMAT;
    }
  }
  return SKOG_OK;
}

int sk_tir_next_line(const char *text, size_t size, size_t *pos, const char **line, size_t *n) {
  if (*pos == 0 && size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) *pos = 3;
  if (*pos >= size) return 0;
  const char *s = text + *pos;
  const char *nl = memchr(s, '\n', size - *pos);
  size_t len = nl ? (size_t)(nl - s) : size - *pos;
  *pos += len + (nl ? 1 : 0);
  if (len > 0 && s[len - 1] == '\r') len--; /* CRLF */
  *line = s;
  *n = len;
  return 1;
}

int sk_tir_fail_at(const char *name, skog_error *err, unsigned line, int code, const char *key,
                   const char *fmt, ...) {
  char what[200];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (key) return sk_fail(err, code, "%s:%u: %s: %s", name, line, key, what);
  return sk_fail(err, code, "%s:%u: %s", name, line, what);
}

static int read_one_line(const char *s, size_t n, const char *name, skog_error *err,
                         unsigned line, const sk_tir_lines *h, void *ctx) {
  char why[96];
  if (sk_tir_check_bytes(s, n, why, sizeof why))
    return sk_tir_fail_at(name, err, line, SKOG_EFORMAT, NULL, "%s", why);
  size_t i = 0;
  while (i < n && sk_tir_is_space(s[i])) i++;
  if (i == n || s[i] == '$') return SKOG_OK;
  if (s[i] == '[') return h->section(ctx, s + i, n - i);
  if (sk_tir_is_name_start(s[i])) return h->key(ctx, s + i, n - i);
  return sk_tir_fail_at(name, err, line, SKOG_EFORMAT, NULL,
                        "not a section, 'KEY = value', comment or blank line");
}

int sk_tir_read_lines(const char *text, size_t size, const char *name, skog_error *err,
                      unsigned *line, const sk_tir_lines *h, void *ctx) {
  int rc = SKOG_OK;
  size_t pos = 0, n;
  const char *s;
  while (rc == SKOG_OK && sk_tir_next_line(text, size, &pos, &s, &n)) {
    ++*line;
    if (n > SK_TIR_MAX_LINE)
      return sk_tir_fail_at(name, err, *line, SKOG_EFORMAT, NULL, "line longer than %d bytes",
                            SK_TIR_MAX_LINE);
    rc = read_one_line(s, n, name, err, *line, h, ctx);
    if (rc == SKOG_OK && h->end_line) h->end_line(ctx);
  }
  if (rc == SKOG_OK && *line == 0) *line = 1; /* an empty file's errors are at line 1 */
  return rc;
}

/* --- units ---------------------------------------------------------------- */

/* PRESSURE is the project's addition; without it a pressure is
 * FORCE/LENGTH^2, as ADAMS reads INFLATION_PRESSURE. MASS is accepted and
 * checked but no key uses it. */
const char *const sk_tir_unit_keys[SK_U_COUNT] = {"LENGTH", "FORCE", "ANGLE",
                                                  "MASS",   "TIME",  "PRESSURE"};

typedef struct {
  int quantity;
  const char *name; /* case-insensitive */
  double si;        /* one of these in SI */
} unit_name;

static const unit_name unit_names[] = {
    {SK_U_LENGTH, "meter", 1.0},       {SK_U_LENGTH, "metre", 1.0},
    {SK_U_LENGTH, "m", 1.0},           {SK_U_LENGTH, "millimeter", 1e-3},
    {SK_U_LENGTH, "millimetre", 1e-3}, {SK_U_LENGTH, "mm", 1e-3},
    {SK_U_LENGTH, "centimeter", 1e-2}, {SK_U_LENGTH, "centimetre", 1e-2},
    {SK_U_LENGTH, "cm", 1e-2},         {SK_U_LENGTH, "inch", 0.0254},
    {SK_U_LENGTH, "in", 0.0254},       {SK_U_FORCE, "newton", 1.0},
    {SK_U_FORCE, "n", 1.0},            {SK_U_FORCE, "kilonewton", 1e3},
    {SK_U_FORCE, "kn", 1e3},           {SK_U_FORCE, "pound_force", 4.4482216152605},
    {SK_U_FORCE, "lbf", 4.4482216152605},
    {SK_U_ANGLE, "radians", 1.0},      {SK_U_ANGLE, "radian", 1.0},
    {SK_U_ANGLE, "rad", 1.0},          {SK_U_ANGLE, "degrees", 0.017453292519943295},
    {SK_U_ANGLE, "degree", 0.017453292519943295},
    {SK_U_ANGLE, "deg", 0.017453292519943295},
    {SK_U_MASS, "kg", 1.0},            {SK_U_MASS, "kilogram", 1.0},
    {SK_U_MASS, "gram", 1e-3},         {SK_U_MASS, "g", 1e-3},
    {SK_U_MASS, "tonne", 1e3},         {SK_U_TIME, "second", 1.0},
    {SK_U_TIME, "seconds", 1.0},       {SK_U_TIME, "sec", 1.0},
    {SK_U_TIME, "s", 1.0},             {SK_U_TIME, "millisecond", 1e-3},
    {SK_U_TIME, "ms", 1e-3},           {SK_U_PRESSURE, "pascal", 1.0},
    {SK_U_PRESSURE, "pa", 1.0},        {SK_U_PRESSURE, "kilopascal", 1e3},
    {SK_U_PRESSURE, "kpa", 1e3},       {SK_U_PRESSURE, "bar", 1e5},
    {SK_U_PRESSURE, "psi", 6894.757293168361},
};

double sk_tir_unit_value(int q, const char *s, size_t n) {
  for (size_t i = 0; i < sizeof unit_names / sizeof unit_names[0]; i++)
    if (unit_names[i].quantity == q && sk_tir_name_equal(s, n, unit_names[i].name))
      return unit_names[i].si;
  return 0;
}

void sk_tir_unit_list(int q, char *buf, size_t cap) {
  size_t j = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < sizeof unit_names / sizeof unit_names[0]; i++) {
    if (unit_names[i].quantity != q) continue;
    int w = snprintf(buf + j, cap - j, "%s%s", j ? ", " : "", unit_names[i].name);
    if (w < 0 || (size_t)w >= cap - j) break;
    j += (size_t)w;
  }
}

/* --- the file ------------------------------------------------------------------ */

static void describe_errno(int e, char *buf, size_t n) {
  if (strerror_r(e, buf, n) != 0) snprintf(buf, n, "error %d", e);
}

int sk_tir_read_file(const char *path, size_t max, const char *what, char **text, size_t *size_out,
                     skog_error *err) {
  *text = NULL;
  *size_out = 0;
  char why[128];
  FILE *f = fopen(path, "rb");
  if (!f) {
    describe_errno(errno, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: cannot open: %s", path, why);
  }
  size_t cap = 8192, size = 0;
  char *buf = malloc(cap);
  int rc = buf ? SKOG_OK : sk_fail(err, SKOG_ENOMEM, "%s: out of memory", path);
  while (rc == SKOG_OK) {
    if (size == cap) {
      if (cap >= max) {
        rc = sk_fail(err, SKOG_EFORMAT, "%s: too large for a %s", path, what);
        break;
      }
      char *bigger = realloc(buf, cap * 2);
      if (!bigger) {
        rc = sk_fail(err, SKOG_ENOMEM, "%s: out of memory", path);
        break;
      }
      buf = bigger, cap *= 2;
    }
    size_t got = fread(buf + size, 1, cap - size, f);
    size += got;
    if (got == 0) {
      if (ferror(f)) {
        describe_errno(errno, why, sizeof why);
        rc = sk_fail(err, SKOG_EIO, "%s: cannot read: %s", path, why);
      }
      break;
    }
  }
  fclose(f);
  if (rc != SKOG_OK) {
    free(buf);
    return rc;
  }
  *text = buf;
  *size_out = size;
  return SKOG_OK;
}
