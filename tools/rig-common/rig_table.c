/* The measured-table parser (rig_table.h, docs/formats/tables.md). One
 * pass over the lines: comments and attributes, then the header row, the
 * units row and the data rows. The first error stops the reading and is
 * reported as "NAME:LINE: what". */
#include "rig_table.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tir_text.h"
#include "tool_error.h"
#include "tool_number.h"

/* --- units ------------------------------------------------------------------ */

typedef struct {
  const char *name;
  int dim;
  double scale;
} rig_unit;

static const rig_unit units[] = {
    {"-", RIG_DIM_NONE, 1},          {"m", RIG_DIM_LENGTH, 1},
    {"cm", RIG_DIM_LENGTH, 0.01},    {"mm", RIG_DIM_LENGTH, 0.001},
    {"N", RIG_DIM_FORCE, 1},         {"kN", RIG_DIM_FORCE, 1000},
    {"m2", RIG_DIM_AREA, 1},         {"cm2", RIG_DIM_AREA, 1e-4},
    {"mm2", RIG_DIM_AREA, 1e-6},     {"Pa", RIG_DIM_PRESSURE, 1},
    {"kPa", RIG_DIM_PRESSURE, 1000}, {"bar", RIG_DIM_PRESSURE, 1e5},
    {"s", RIG_DIM_TIME, 1},          {"ms", RIG_DIM_TIME, 0.001},
    {"m/s", RIG_DIM_SPEED, 1},       {"km/h", RIG_DIM_SPEED, 1.0 / 3.6},
    {"rad", RIG_DIM_ANGLE, 1},       {"deg", RIG_DIM_ANGLE, 3.14159265358979323846 / 180},
    {"rad/s", RIG_DIM_ANGULAR_SPEED, 1}, {"N*m", RIG_DIM_MOMENT, 1},
    {"kN*m", RIG_DIM_MOMENT, 1000},
};
#define UNIT_LIST "-, m, cm, mm, N, kN, m2, cm2, mm2, Pa, kPa, bar, s, ms, m/s, km/h, rad, deg, rad/s, N*m, kN*m"

static int ieq(const char *a, const char *b) {
  for (; *a && *b; a++, b++)
    if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
  return *a == *b;
}

int rig_unit_lookup(const char *unit, int *dim, double *scale) {
  for (size_t k = 0; k < sizeof units / sizeof units[0]; k++)
    if (ieq(unit, units[k].name)) {
      if (dim) *dim = units[k].dim;
      if (scale) *scale = units[k].scale;
      return 0;
    }
  return -1;
}

const char *rig_dim_name(int dim) {
  static const char *const names[] = {"dimensionless", "length", "force", "area", "pressure",
                                      "time", "speed", "angle", "angular speed", "moment"};
  return dim >= 0 && dim <= RIG_DIM_MOMENT ? names[dim] : "unknown";
}

const char *rig_dim_si_unit(int dim) {
  static const char *const names[] = {"-", "m", "N", "m2", "Pa", "s", "m/s", "rad", "rad/s", "N*m"};
  return dim >= 0 && dim <= RIG_DIM_MOMENT ? names[dim] : "?";
}

/* --- messages --------------------------------------------------------------- */

/* Text from the file, cut to 40 bytes, non-printable bytes as '?'. */
static void quote(char *dst, size_t cap, const char *s, size_t n) {
  size_t k = 0, lim = n < 40 ? n : 40;
  for (size_t i = 0; i < lim && k + 1 < cap; i++) {
    unsigned char c = (unsigned char)s[i];
    dst[k++] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
  }
  if (n > lim && k + 3 < cap) dst[k++] = '.', dst[k++] = '.', dst[k++] = '.';
  dst[k] = '\0';
}

/* --- the parser ------------------------------------------------------------- */

typedef struct {
  rig_table *t;
  skog_error *err;
  size_t cap; /* rows allocated */
} parser;

static int is_blank(char c) { return c == ' ' || c == '\t'; }

static void trim(const char **s, size_t *n) {
  while (*n > 0 && is_blank(**s)) (*s)++, (*n)--;
  while (*n > 0 && is_blank((*s)[*n - 1])) (*n)--;
}

/* Letters, digits and '_', a letter first; copied in lower case. */
static int identifier(const char *s, size_t n, char out[RIG_TABLE_NAME_MAX]) {
  if (n == 0 || n >= RIG_TABLE_NAME_MAX || !isalpha((unsigned char)s[0])) return 0;
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (!isalnum(c) && c != '_') return 0;
    out[i] = (char)tolower(c);
  }
  out[n] = '\0';
  return 1;
}

static int attribute(parser *p, int line, const char *s, size_t n) {
  rig_table *t = p->t;
  char q[48];
  const char *eq = memchr(s, '=', n);
  if (!eq) {
    quote(q, sizeof q, s, n);
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: attribute '%s' is not '#: key = value'",
                    t->name, line, q);
  }
  const char *k = s, *v = eq + 1;
  size_t kn = (size_t)(eq - s), vn = n - kn - 1;
  trim(&k, &kn);
  trim(&v, &vn);
  char key[RIG_TABLE_NAME_MAX];
  if (!identifier(k, kn, key)) {
    quote(q, sizeof q, k, kn);
    return tool_fail(p->err, SKOG_EFORMAT,
                    "%s:%d: attribute name '%s' is not letters, digits and '_' (a letter first)",
                    t->name, line, q);
  }
  if (vn == 0) return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: no value after '='", t->name, line, key);
  if (vn >= RIG_TABLE_VALUE_MAX)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: value longer than %d bytes", t->name, line,
                    key, RIG_TABLE_VALUE_MAX - 1);
  for (int a = 0; a < t->nattr; a++)
    if (strcmp(t->attr[a].key, key) == 0)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: duplicate attribute (first at line %d)",
                      t->name, line, key, t->attr[a].line);
  if (t->nattr == RIG_TABLE_MAX_ATTRS)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: more than %d attributes", t->name, line,
                    RIG_TABLE_MAX_ATTRS);
  rig_attr *a = &t->attr[t->nattr++];
  memcpy(a->key, key, sizeof key);
  memcpy(a->value, v, vn);
  a->value[vn] = '\0';
  a->line = line;
  return SKOG_OK;
}

/* Splits a row at commas; calls field(p, line, index, text, length). */
typedef int (*field_fn)(parser *p, int line, int index, const char *s, size_t n);

static int split(parser *p, int line, const char *s, size_t n, int *count, field_fn fn) {
  int k = 0;
  size_t start = 0;
  for (size_t i = 0; i <= n; i++) {
    if (i < n && s[i] != ',') continue;
    const char *f = s + start;
    size_t fn_len = i - start;
    trim(&f, &fn_len);
    if (k >= RIG_TABLE_MAX_COLUMNS)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: more than %d columns", p->t->name, line,
                      RIG_TABLE_MAX_COLUMNS);
    int rc = fn(p, line, k, f, fn_len);
    if (rc != SKOG_OK) return rc;
    k++;
    start = i + 1;
  }
  *count = k;
  return SKOG_OK;
}

static int header_field(parser *p, int line, int index, const char *s, size_t n) {
  rig_table *t = p->t;
  char q[48], name[RIG_TABLE_NAME_MAX];
  if (n == 0)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: column %d of the header has no name", t->name,
                    line, index + 1);
  if (!identifier(s, n, name)) {
    quote(q, sizeof q, s, n);
    double dummy;
    if (tool_parse_number(s, n, &dummy) == 0)
      return tool_fail(p->err, SKOG_EFORMAT,
                      "%s:%d: missing header row: found the number '%s' where a column name "
                      "belongs",
                      t->name, line, q);
    return tool_fail(p->err, SKOG_EFORMAT,
                    "%s:%d: column name '%s' is not letters, digits and '_' (a letter first)",
                    t->name, line, q);
  }
  for (int c = 0; c < index; c++)
    if (strcmp(t->col[c].name, name) == 0)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: duplicate column (columns %d and %d)",
                      t->name, line, name, c + 1, index + 1);
  memcpy(t->col[index].name, name, sizeof name);
  return SKOG_OK;
}

static int units_field(parser *p, int line, int index, const char *s, size_t n) {
  rig_table *t = p->t;
  char q[48];
  quote(q, sizeof q, s, n);
  if (index >= t->ncol) return SKOG_OK; /* counted and reported by the caller */
  rig_column *c = &t->col[index];
  double dummy;
  if (n == 0)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: no unit (write '-' for none)", t->name,
                    line, c->name);
  if (tool_parse_number(s, n, &dummy) == 0)
    return tool_fail(p->err, SKOG_EFORMAT,
                    "%s:%d: missing units row: found the number '%s' where the unit of '%s' "
                    "belongs (the line after the header names a unit for each column)",
                    t->name, line, q, c->name);
  if (n >= sizeof c->unit)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: unknown unit '%s' (known: " UNIT_LIST ")",
                    t->name, line, c->name, q);
  memcpy(c->unit, s, n);
  c->unit[n] = '\0';
  if (rig_unit_lookup(c->unit, &c->dim, &c->scale) != 0)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: unknown unit '%s' (known: " UNIT_LIST ")",
                    t->name, line, c->name, q);
  return SKOG_OK;
}

static int data_field(parser *p, int line, int index, const char *s, size_t n) {
  rig_table *t = p->t;
  char q[48];
  if (index >= t->ncol) return SKOG_OK; /* counted and reported by the caller */
  double v;
  int rc = tool_parse_number(s, n, &v);
  if (rc != 0) {
    quote(q, sizeof q, s, n);
    if (n == 0)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %s: empty field", t->name, line,
                      t->col[index].name);
    return tool_fail(p->err, rc == -2 ? SKOG_ERANGE : SKOG_EFORMAT,
                    rc == -2 ? "%s:%d: %s: '%s' is too large" : "%s:%d: %s: '%s' is not a number",
                    t->name, line, t->col[index].name, q);
  }
  double si = v * t->col[index].scale;
  if (!isfinite(si))
    return tool_fail(p->err, SKOG_ERANGE, "%s:%d: %s: '%s' is too large", t->name, line,
                    t->col[index].name, (quote(q, sizeof q, s, n), q));
  t->v[t->nrow * (size_t)t->ncol + (size_t)index] = si;
  return SKOG_OK;
}

static int grow(parser *p) {
  rig_table *t = p->t;
  if (t->nrow < p->cap) return SKOG_OK;
  size_t cap = p->cap ? 2 * p->cap : 64;
  double *v = realloc(t->v, cap * (size_t)t->ncol * sizeof *v);
  if (!v) return tool_fail(p->err, SKOG_ENOMEM, "%s: out of memory", t->name);
  t->v = v;
  int *l = realloc(t->line, cap * sizeof *l);
  if (!l) return tool_fail(p->err, SKOG_ENOMEM, "%s: out of memory", t->name);
  t->line = l;
  p->cap = cap;
  return SKOG_OK;
}

static int row(parser *p, int line, const char *s, size_t n) {
  rig_table *t = p->t;
  int count = 0, rc;
  if (t->header_line == 0) {
    rc = split(p, line, s, n, &count, header_field);
    if (rc != SKOG_OK) return rc;
    t->ncol = count;
    t->header_line = line;
    return SKOG_OK;
  }
  if (t->units_line == 0) {
    rc = split(p, line, s, n, &count, units_field);
    if (rc != SKOG_OK) return rc;
    if (count != t->ncol)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: the units row has %d field%s, the header %d",
                      t->name, line, count, count == 1 ? "" : "s", t->ncol);
    t->units_line = line;
    return SKOG_OK;
  }
  if ((rc = grow(p)) != SKOG_OK) return rc;
  rc = split(p, line, s, n, &count, data_field);
  if (rc != SKOG_OK) return rc;
  if (count != t->ncol)
    return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: %d field%s, the header has %d", t->name, line,
                    count, count == 1 ? "" : "s", t->ncol);
  if (t->nrow > 0) {
    double prev = rig_table_at(t, t->nrow - 1, 0), cur = t->v[t->nrow * (size_t)t->ncol];
    if (!(cur > prev))
      return tool_fail(p->err, SKOG_EFORMAT,
                      "%s:%d: %s: %.10g %s is not greater than %.10g %s on line %d: the first "
                      "column must increase",
                      t->name, line, t->col[0].name, cur / t->col[0].scale, t->col[0].unit,
                      prev / t->col[0].scale, t->col[0].unit, t->line[t->nrow - 1]);
  }
  t->line[t->nrow++] = line;
  return SKOG_OK;
}

static int one_line(parser *p, int line, const char *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c == 0)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: NUL byte at column %zu", p->t->name, line,
                      i + 1);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      return tool_fail(p->err, SKOG_EFORMAT, "%s:%d: control character 0x%02x at column %zu",
                      p->t->name, line, c, i + 1);
  }
  const char *b = s;
  size_t bn = n;
  trim(&b, &bn);
  if (bn == 0) return SKOG_OK;
  if (b[0] == '#') return bn >= 2 && b[1] == ':' ? attribute(p, line, b + 2, bn - 2) : SKOG_OK;
  return row(p, line, b, bn);
}

int rig_table_parse(const char *text, size_t size, const char *name, rig_table **out,
                    skog_error *err) {
  tool_clear_error(err);
  if (!out) return tool_fail(err, SKOG_EINVAL, "rig_table_parse: out is NULL");
  *out = NULL;
  if (!name) name = "<memory>";
  if (!text && size > 0) return tool_fail(err, SKOG_EINVAL, "%s: no text", name);
  rig_table *t = calloc(1, sizeof *t);
  if (!t) return tool_fail(err, SKOG_ENOMEM, "%s: out of memory", name);
  snprintf(t->name, sizeof t->name, "%s", name);
  if (size > RIG_TABLE_MAX_BYTES) {
    rig_table_free(t);
    return tool_fail(err, SKOG_EFORMAT, "%s: larger than %u MiB: not a measured table", name,
                    RIG_TABLE_MAX_BYTES >> 20);
  }
  parser p = {t, err, 0};
  size_t pos = 0;
  int line = 0, rc = SKOG_OK;
  if (size >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) pos = 3; /* a UTF-8 byte-order mark */
  while (pos < size && rc == SKOG_OK) {
    line++;
    const char *nl = memchr(text + pos, '\n', size - pos);
    size_t end = nl ? (size_t)(nl - text) : size, n = end - pos;
    if (n > 0 && text[pos + n - 1] == '\r') n--; /* CRLF */
    if (n > RIG_TABLE_LINE_MAX)
      rc = tool_fail(err, SKOG_EFORMAT, "%s:%d: line longer than %d bytes", name, line,
                    RIG_TABLE_LINE_MAX);
    else
      rc = one_line(&p, line, text + pos, n);
    pos = nl ? end + 1 : size;
  }
  if (rc == SKOG_OK) {
    int last = line > 0 ? line : 1;
    if (t->header_line == 0)
      rc = tool_fail(err, SKOG_EFORMAT, "%s:%d: empty table: no header row", name, last);
    else if (t->units_line == 0)
      rc = tool_fail(err, SKOG_EFORMAT, "%s:%d: no units row after the header", name, last);
    else if (t->nrow == 0)
      rc = tool_fail(err, SKOG_EFORMAT, "%s:%d: no data rows after the units row (line %d)", name,
                    last, t->units_line);
  }
  if (rc != SKOG_OK) {
    rig_table_free(t);
    return rc;
  }
  *out = t;
  return SKOG_OK;
}

int rig_table_load(const char *path, rig_table **out, skog_error *err) {
  tool_clear_error(err);
  if (!out || !path) return tool_fail(err, SKOG_EINVAL, "rig_table_load: NULL argument");
  *out = NULL;
  /* Read up to twice the table's limit, so that a file just over it gets
   * the parser's message, which says the limit. */
  char *text = NULL;
  size_t n = 0;
  int rc = sk_tir_read_file(path, 2 * (size_t)RIG_TABLE_MAX_BYTES, "measured table", &text, &n, err);
  if (rc == SKOG_OK) rc = rig_table_parse(text, n, path, out, err);
  free(text);
  return rc;
}

void rig_table_free(rig_table *t) {
  if (!t) return;
  free(t->v);
  free(t->line);
  free(t);
}

/* --- lookups ---------------------------------------------------------------- */

int rig_table_column(const rig_table *t, const char *name, int dim, int required, int *index,
                     skog_error *err) {
  *index = -1;
  for (int c = 0; c < t->ncol; c++) {
    if (!ieq(t->col[c].name, name)) continue;
    if (t->col[c].dim != dim)
      return tool_fail(err, SKOG_EFORMAT, "%s:%d: %s: unit '%s' is not a %s (for example '%s')",
                      t->name, t->units_line, t->col[c].name, t->col[c].unit, rig_dim_name(dim),
                      rig_dim_si_unit(dim));
    *index = c;
    return SKOG_OK;
  }
  if (!required) return SKOG_OK;
  char have[160] = "";
  size_t k = 0;
  for (int c = 0; c < t->ncol && k + 1 < sizeof have; c++)
    k += (size_t)snprintf(have + k, sizeof have - k, "%s%s", c ? ", " : "", t->col[c].name);
  return tool_fail(err, SKOG_EKEY, "%s:%d: no column '%s' (the header has: %s)", t->name,
                  t->header_line, name, have);
}

int rig_table_load_with(const char *path, const rig_table_want *want, size_t n, rig_table **out,
                        skog_error *err) {
  int rc = rig_table_load(path, out, err);
  for (size_t k = 0; rc == SKOG_OK && k < n; k++) {
    int index;
    rc = rig_table_column(*out, want[k].name, want[k].dim, want[k].required, &index, err);
  }
  if (rc != SKOG_OK && out) {
    rig_table_free(*out);
    *out = NULL;
  }
  return rc;
}

const rig_attr *rig_table_attr(const rig_table *t, const char *key) {
  for (int a = 0; a < t->nattr; a++)
    if (ieq(t->attr[a].key, key)) return &t->attr[a];
  return NULL;
}

int rig_table_attr_quantity(const rig_table *t, const char *key, int dim, double def, double *si,
                            skog_error *err) {
  const rig_attr *a = rig_table_attr(t, key);
  *si = def;
  if (!a) return SKOG_OK;
  const char *s = a->value, *sp = s;
  while (*sp && !is_blank(*sp)) sp++;
  double v;
  if (tool_parse_number(s, (size_t)(sp - s), &v) != 0)
    return tool_fail(err, SKOG_EFORMAT, "%s:%d: %s: '%s' is not a number with a unit (e.g. '50 %s')",
                    t->name, a->line, a->key, a->value, rig_dim_si_unit(dim));
  while (is_blank(*sp)) sp++;
  double scale = 1;
  int d = dim;
  if (*sp && rig_unit_lookup(sp, &d, &scale) != 0)
    return tool_fail(err, SKOG_EFORMAT, "%s:%d: %s: unknown unit '%s' (known: " UNIT_LIST ")",
                    t->name, a->line, a->key, sp);
  if (d != dim)
    return tool_fail(err, SKOG_EFORMAT, "%s:%d: %s: unit '%s' is not a %s", t->name, a->line,
                    a->key, sp, rig_dim_name(dim));
  *si = v * scale;
  return SKOG_OK;
}

int rig_table_check_attrs(const rig_table *t, const char *const *known, skog_error *err) {
  for (int a = 0; a < t->nattr; a++) {
    int ok = 0;
    for (const char *const *k = known; *k && !ok; k++) ok = ieq(t->attr[a].key, *k);
    if (!ok) {
      char list[160] = "";
      size_t n = 0;
      for (const char *const *k = known; *k && n + 1 < sizeof list; k++)
        n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", k == known ? "" : ", ", *k);
      return tool_fail(err, SKOG_EKEY, "%s:%d: %s: unknown attribute (known: %s)", t->name,
                      t->attr[a].line, t->attr[a].key, list);
    }
  }
  return SKOG_OK;
}
