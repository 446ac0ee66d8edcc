/* OpenCRG files, text and binary, with one header reader and one road
 * builder for all four data formats ($KD_Definition #:):
 *   LRFI, LDFI  text: 10-character reals, 8 a record, or 20-character
 *               doubles, 4 a record; each row starts a new record;
 *               a value starting with '*' is NaN (no data)
 *   KRBI, KDBI  binary: IEEE 754 big-endian (as the format defines it)
 *               float32 or float64, rows one after another, the last
 *               80-byte record padded with NaNs
 * (no #: line means KRBI). The blocks read: $ROAD_CRG
 * (REFERENCE_LINE_*, LONG_SECTION_V_*), $KD_Definition (#:, U: and D:
 * channels); $CT, comments ('*' lines, '!' to the end of a line) and other
 * blocks ($ROAD_CRG_OPTS, _MODS, ...) are skipped. Data starts after the
 * line of the $$$$ block.
 *
 * Channels: "long section N" (v = V_RIGHT + (N - 1) V_INCREMENT) or
 * "long section at v = X"; "reference line phi" (heading, rad: a curved
 * road), "reference line slope" and "reference line banking" (m/m);
 * other channels (friction, ...) are skipped. The road:
 *   reference line  x0 = START_X, y0 = START_Y, and x_{i+1} = x_i +
 *                   du cos phi_{i+1}, y likewise with sin (OpenCRG's own
 *                   forward integration); phi = START_PHI without the
 *                   channel, which must then equal END_PHI
 *   its height      z0 = START_Z, z_{i+1} = z_i + du slope_{i+1} (slope
 *                   START_SLOPE without the channel, default 0)
 *   a node          x = x_i - v sin phi_i, y = y_i + v cos phi_i,
 *                   z = z_i + bank_i v + the long section's value
 * Every present node becomes a point and every cell two triangles, so
 * the cells beside a NaN, and everything off a curved road, are outside
 * the survey. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_read.h"

static int is_blank(int c) { return c == ' ' || c == '\t'; }

enum { CH_LONG, CH_PHI, CH_SLOPE, CH_BANK, CH_OTHER };
#define CRG_MAX_CHANNELS 100000

typedef struct {
  /* $ROAD_CRG */
  double start_u, end_u, inc_u, x0, y0, phi0, phi1, v_right, v_left, inc_v, z0, slope0, bank0;
  int has_start_u, has_end_u, has_inc_u, has_phi1, has_v_right, has_v_left, has_inc_v;
  /* $KD_Definition */
  int text, dbl;   /* the data format */
  int has_format;
  int *kind;       /* per channel: CH_* */
  double *v;       /* per channel: v of a long section given "at v = X" (else NAN) */
  int channels, longs, cap;
  double u_ch_start, u_ch_inc;
  int has_u_ch;
} crg_header;

static int road_key(const char *k, size_t kn, const char *v, size_t vn, crg_header *h) {
  static const char *names[] = {"REFERENCE_LINE_START_U", "REFERENCE_LINE_END_U",
                                "REFERENCE_LINE_INCREMENT", "REFERENCE_LINE_START_X",
                                "REFERENCE_LINE_START_Y", "REFERENCE_LINE_START_PHI",
                                "REFERENCE_LINE_END_PHI", "LONG_SECTION_V_RIGHT",
                                "LONG_SECTION_V_LEFT", "LONG_SECTION_V_INCREMENT",
                                "REFERENCE_LINE_START_Z", "REFERENCE_LINE_START_SLOPE",
                                "REFERENCE_LINE_START_BANK"};
  double *dst[] = {&h->start_u, &h->end_u, &h->inc_u, &h->x0, &h->y0, &h->phi0, &h->phi1,
                   &h->v_right, &h->v_left, &h->inc_v, &h->z0, &h->slope0, &h->bank0};
  int *flag[] = {&h->has_start_u, &h->has_end_u, &h->has_inc_u, NULL, NULL, NULL, &h->has_phi1,
                 &h->has_v_right, &h->has_v_left, &h->has_inc_v, NULL, NULL, NULL};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (g2g_token_is(k, kn, names[i])) {
      if (g2g_parse_number(v, vn, dst[i])) return -1;
      if (flag[i]) *flag[i] = 1;
      return 0;
    }
  return 0; /* other keys (END_X, _Y, _Z, offsets...) are not needed */
}

/* Does [s, s+n) start with word (case-insensitive)? */
static int starts_with(const char *s, size_t n, const char *word) {
  size_t w = strlen(word);
  return n >= w && g2g_token_is(s, w, word);
}

/* One D: line (after "D:"): the channel's kind, and v for "at v = X". */
static int channel_line(const char *name, size_t line, const char *s, size_t n, crg_header *h,
                        g2g_diag *d) {
  char q[64];
  if (h->channels >= CRG_MAX_CHANNELS)
    return g2g_fail(d, "%s:%zu: $KD_Definition: too many channels", name, line);
  int kind = CH_OTHER;
  double v = NAN;
  const char *comma = memchr(s, ',', n);
  size_t label = comma ? (size_t)(comma - s) : n;
  while (label && is_blank(s[label - 1])) label--;
  if (starts_with(s, label, "reference line phi")) kind = CH_PHI;
  else if (starts_with(s, label, "reference line slope")) kind = CH_SLOPE;
  else if (starts_with(s, label, "reference line banking")) kind = CH_BANK;
  else if (starts_with(s, label, "long section")) {
    kind = CH_LONG;
    const char *r = s + 12;
    size_t rn = label - 12;
    while (rn && is_blank(*r)) r++, rn--;
    if (starts_with(r, rn, "at")) {
      const char *eq = memchr(r, '=', rn);
      const char *num = eq ? eq + 1 : r + rn;
      size_t nn = (size_t)(r + rn - num);
      while (nn && is_blank(*num)) num++, nn--;
      if (!eq || g2g_parse_number(num, nn, &v))
        return g2g_fail(d, "%s:%zu: $KD_Definition D: %s: no number after 'at v ='", name, line,
                        g2g_quote(q, sizeof q, s, n));
    }
    h->longs++;
  }
  for (int k = 0; k < h->channels; k++)
    if (kind != CH_LONG && kind != CH_OTHER && h->kind[k] == kind)
      return g2g_fail(d, "%s:%zu: $KD_Definition D: %s is given twice", name, line,
                      g2g_quote(q, sizeof q, s, label));
  if (h->channels == h->cap) {
    int cap = h->cap ? 2 * h->cap : 8;
    int *kk = realloc(h->kind, (size_t)cap * sizeof *kk);
    if (kk) h->kind = kk;
    double *vv = realloc(h->v, (size_t)cap * sizeof *vv);
    if (vv) h->v = vv;
    if (!kk || !vv) return g2g_fail(d, "%s:%zu: out of memory", name, line);
    h->cap = cap;
  }
  h->kind[h->channels] = kind;
  h->v[h->channels] = v;
  h->channels++;
  return 0;
}

static int kd_line(const char *name, size_t line, const char *s, size_t n, crg_header *h,
                   g2g_diag *d) {
  char q[64];
  if (n >= 2 && s[0] == '#' && s[1] == ':') {
    const char *f = s + 2;
    size_t fn = n - 2;
    while (fn && is_blank(*f)) f++, fn--;
    while (fn && is_blank(f[fn - 1])) fn--;
    if (g2g_token_is(f, fn, "LRFI")) h->text = 1, h->dbl = 0;
    else if (g2g_token_is(f, fn, "LDFI")) h->text = 1, h->dbl = 1;
    else if (g2g_token_is(f, fn, "KRBI")) h->text = 0, h->dbl = 0;
    else if (g2g_token_is(f, fn, "KDBI")) h->text = 0, h->dbl = 1;
    else
      return g2g_fail(d, "%s:%zu: $KD_Definition #: %s is not LRFI, LDFI, KRBI or KDBI", name,
                      line, g2g_quote(q, sizeof q, f, fn));
    h->has_format = 1;
  } else if (n >= 2 && (s[0] == 'U' || s[0] == 'u') && s[1] == ':') {
    /* U:reference line u,m,START,INCREMENT (a virtual channel) */
    const char *c1 = memchr(s, ',', n);
    const char *c2 = c1 ? memchr(c1 + 1, ',', n - (size_t)(c1 + 1 - s)) : NULL;
    const char *c3 = c2 ? memchr(c2 + 1, ',', n - (size_t)(c2 + 1 - s)) : NULL;
    if (c3) {
      if (g2g_parse_number(c2 + 1, (size_t)(c3 - c2 - 1), &h->u_ch_start) ||
          g2g_parse_number(c3 + 1, n - (size_t)(c3 + 1 - s), &h->u_ch_inc))
        return g2g_fail(d, "%s:%zu: $KD_Definition U: start and increment are not numbers", name,
                        line);
      h->has_u_ch = 1;
    }
  } else if (n >= 2 && (s[0] == 'D' || s[0] == 'd') && s[1] == ':') {
    return channel_line(name, line, s + 2, n - 2, h, d);
  }
  return 0;
}

/* The header's consistency once the data starts. */
static int header_check(const char *name, size_t line, crg_header *h, g2g_diag *d) {
  if (!h->has_format) h->text = 0, h->dbl = 0; /* the format's default: KRBI */
  if (!h->longs) return g2g_fail(d, "%s:%zu: $KD_Definition: no D:long section channels", name, line);
  if (!h->has_inc_u && h->has_u_ch) h->inc_u = h->u_ch_inc, h->has_inc_u = 1;
  if (!h->has_start_u && h->has_u_ch) h->start_u = h->u_ch_start, h->has_start_u = 1;
  if (!h->has_inc_u || !(h->inc_u > 0))
    return g2g_fail(d, "%s:%zu: $ROAD_CRG: REFERENCE_LINE_INCREMENT missing or not positive", name,
                    line);
  int explicit_v = 0;
  for (int k = 0; k < h->channels; k++) explicit_v += h->kind[k] == CH_LONG && !isnan(h->v[k]);
  if (explicit_v && explicit_v != h->longs)
    return g2g_fail(d, "%s:%zu: $KD_Definition: long sections 'at v =' and numbered mixed", name,
                    line);
  if (!explicit_v) {
    if (!h->has_v_right || !h->has_v_left || !h->has_inc_v || !(h->inc_v > 0))
      return g2g_fail(d, "%s:%zu: $ROAD_CRG: LONG_SECTION_V_RIGHT, _LEFT and _INCREMENT are needed",
                      name, line);
    double nv = (h->v_left - h->v_right) / h->inc_v + 1;
    if (fabs(nv - (double)h->longs) > 1e-6)
      return g2g_fail(d, "%s:%zu: $ROAD_CRG: LONG_SECTION_V_* give %.3g long sections, $KD_Definition %d",
                      name, line, nv, h->longs);
    for (int k = 0, j = 0; k < h->channels; k++)
      if (h->kind[k] == CH_LONG) h->v[k] = h->v_right + j++ * h->inc_v;
  }
  double last = -INFINITY;
  for (int k = 0; k < h->channels; k++)
    if (h->kind[k] == CH_LONG) {
      if (!(h->v[k] > last) || !isfinite(h->v[k]))
        return g2g_fail(d, "%s:%zu: $KD_Definition: long sections must run from right to left "
                           "(v increasing)", name, line);
      last = h->v[k];
    }
  int has_phi = 0;
  for (int k = 0; k < h->channels; k++) has_phi |= h->kind[k] == CH_PHI;
  if (!has_phi && h->has_phi1 && fabs(h->phi1 - h->phi0) > 1e-12)
    return g2g_fail(d, "%s:%zu: $ROAD_CRG: REFERENCE_LINE_END_PHI differs from _START_PHI without "
                       "a D:reference line phi channel", name, line);
  return 0;
}

/* A growing table of rows x channels values. */
typedef struct {
  double *v;
  size_t rows, cap;
  int channels;
} crg_table;

static double *table_row(crg_table *t) {
  if (t->rows == t->cap) {
    size_t cap = t->cap ? 2 * t->cap : 16;
    double *g = realloc(t->v, cap * (size_t)t->channels * sizeof *g);
    if (!g) return NULL;
    t->v = g;
    t->cap = cap;
  }
  return t->v + t->rows * (size_t)t->channels;
}

/* Text data: fixed-width fields (negative numbers may touch), each row
 * starting a new record. */
static int text_data(const char *name, size_t line, const char **pos, const char *end,
                     const crg_header *h, crg_table *t, g2g_diag *d) {
  size_t width = h->dbl ? 20 : 10, per = h->dbl ? 4 : 8, in_row = 0;
  double *row = NULL;
  const char *s;
  size_t n;
  char q[64];
  while ((s = g2g_next_line(pos, end, &n)) != NULL) {
    line++;
    while (n && is_blank(s[n - 1])) n--;
    if (!n) continue;
    if (!in_row && !(row = table_row(t))) return g2g_fail(d, "%s:%zu: out of memory", name, line);
    size_t want = (size_t)h->channels - in_row;
    if (want > per) want = per;
    size_t have = (n + width - 1) / width;
    if (have != want)
      return g2g_fail(d, "%s:%zu: data: record has %zu values of %zu characters, expected %zu",
                      name, line, have, width, want);
    for (size_t k = 0; k < want; k++) {
      const char *f = s + k * width;
      size_t fn = (k + 1) * width <= n ? width : n - k * width;
      while (fn && is_blank(*f)) f++, fn--;
      while (fn && is_blank(f[fn - 1])) fn--;
      double v = NAN;
      if (!fn || (*f != '*' && g2g_parse_number(f, fn, &v)))
        return g2g_fail(d, "%s:%zu: data: value %zu: %s is not a number or *missing*", name, line,
                        k + 1, g2g_quote(q, sizeof q, f, fn));
      row[in_row++] = v;
    }
    if (in_row == (size_t)h->channels) {
      t->rows++;
      in_row = 0;
    }
  }
  if (in_row)
    return g2g_fail(d, "%s:%zu: data: the last row has %zu of %d values", name, line, in_row,
                    h->channels);
  return 0;
}

/* A big-endian IEEE 754 value of 4 or 8 bytes. */
static double big_endian(const unsigned char *p, int dbl) {
  if (dbl) {
    uint64_t u = 0;
    for (int k = 0; k < 8; k++) u = u << 8 | p[k];
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
  }
  uint32_t u = 0;
  for (int k = 0; k < 4; k++) u = u << 8 | p[k];
  float f;
  memcpy(&f, &u, sizeof f);
  return (double)f;
}

/* Binary data: rows one after another; what is left after the last whole
 * row, and whole rows of NaN within the last 80-byte record, are its
 * padding (REFERENCE_LINE_END_U, when given, says how many rows). */
static int binary_data(const char *name, size_t line, const unsigned char *p, size_t len,
                       const crg_header *h, crg_table *t, g2g_diag *d) {
  size_t size = h->dbl ? 8 : 4, rowbytes = size * (size_t)h->channels;
  size_t rows = len / rowbytes, tail = len - rows * rowbytes;
  if (h->has_end_u) {
    double want = (h->end_u - h->start_u) / h->inc_u + 1;
    if (!(want >= 1 && want <= (double)rows + 0.5 && fabs(want - floor(want + 0.5)) < 1e-6))
      return g2g_fail(d, "%s:%zu: data: %zu bytes hold %zu rows of %d channels, "
                         "REFERENCE_LINE_END_U needs %.6g", name, line + 1, len, rows,
                      h->channels, want);
    tail += (rows - (size_t)floor(want + 0.5)) * rowbytes;
    rows = (size_t)floor(want + 0.5);
  } else {
    /* Trailing rows of NaN that fit in the last record are padding. */
    while (rows && tail + rowbytes < 80) {
      int all_nan = 1;
      for (int k = 0; k < h->channels && all_nan; k++)
        all_nan = isnan(big_endian(p + (rows - 1) * rowbytes + (size_t)k * size, h->dbl));
      if (!all_nan) break;
      rows--;
      tail += rowbytes;
    }
  }
  if (tail >= 80 && tail >= rowbytes)
    return g2g_fail(d, "%s:%zu: data: %zu bytes after the last row (%zu bytes a row)", name,
                    line + 1, tail, rowbytes);
  for (size_t i = 0; i < tail / size; i++)
    if (!isnan(big_endian(p + rows * rowbytes + i * size, h->dbl)))
      return g2g_fail(d, "%s:%zu: data: %zu bytes after the last row are not NaN padding", name,
                      line + 1, tail);
  for (size_t r = 0; r < rows; r++) {
    double *row = table_row(t);
    if (!row) return g2g_fail(d, "%s: out of memory", name);
    for (int k = 0; k < h->channels; k++)
      row[k] = big_endian(p + r * rowbytes + (size_t)k * size, h->dbl);
    t->rows++;
  }
  return 0;
}

/* The road from the table: reference line, its height, the points and
 * the triangles between present nodes. */
static int build_road(const char *name, size_t line, const crg_header *h, const crg_table *t,
                      g2g_mesh *out, g2g_diag *d) {
  size_t rows = t->rows, nc = (size_t)h->channels, base = out->npts, tri_base = out->ntri;
  if (rows < 2 || h->longs < 2)
    return g2g_fail(d, "%s:%zu: data: %zu rows of %d long sections: a surface needs at least 2 x 2",
                    name, line, rows, h->longs);
  if (rows > UINT32_MAX / (size_t)h->longs)
    return g2g_fail(d, "%s:%zu: data: too many nodes", name, line);
  if (h->text && h->has_end_u &&
      fabs(h->start_u + (double)(rows - 1) * h->inc_u - h->end_u) > 1e-6 * h->inc_u)
    return g2g_fail(d, "%s:%zu: data: %zu rows do not reach REFERENCE_LINE_END_U = %g", name, line,
                    rows, h->end_u);
  int cphi = -1, cslope = -1, cbank = -1;
  for (int k = 0; k < h->channels; k++) {
    if (h->kind[k] == CH_PHI) cphi = k;
    if (h->kind[k] == CH_SLOPE) cslope = k;
    if (h->kind[k] == CH_BANK) cbank = k;
  }
  uint32_t *idx = malloc(rows * (size_t)h->longs * sizeof *idx);
  if (!idx) return g2g_fail(d, "%s: out of memory", name);
  double x = h->x0, y = h->y0, z = h->z0;
  int rc = -1;
  for (size_t i = 0; i < rows; i++) {
    const double *row = t->v + i * nc;
    double phi = cphi >= 0 ? row[cphi] : h->phi0;
    double slope = cslope >= 0 ? row[cslope] : h->slope0;
    double bank = cbank >= 0 ? row[cbank] : h->bank0;
    if (!isfinite(phi) || !isfinite(slope) || !isfinite(bank)) {
      g2g_fail(d, "%s:%zu: data: row %zu: the reference line's %s is not a number", name, line,
               i + 1, !isfinite(phi) ? "phi" : !isfinite(slope) ? "slope" : "banking");
      goto done;
    }
    if (i > 0) {
      x += h->inc_u * cos(phi);
      y += h->inc_u * sin(phi);
      z += h->inc_u * slope;
    }
    for (size_t k = 0, j = 0; k < nc; k++) {
      if (h->kind[k] != CH_LONG) continue;
      double v = h->v[k], zz = row[k];
      uint32_t id = UINT32_MAX;
      if (!isnan(zz)) {
        if (!isfinite(zz)) {
          g2g_fail(d, "%s:%zu: data: row %zu, long section %zu: %g is not a height", name, line,
                   i + 1, j + 1, zz);
          goto done;
        }
        id = (uint32_t)out->npts;
        double px = x - v * sin(phi), py = y + v * cos(phi), pz = z + bank * v + zz;
        if (g2g_check_point(d, name, line, px, py, pz, -1)) goto done;
        if (g2g_mesh_add_point(out, px, py, pz, -1)) {
          g2g_fail(d, "%s: out of memory", name);
          goto done;
        }
      }
      idx[i * (size_t)h->longs + j++] = id;
    }
  }
  (void)base;
  size_t nl = (size_t)h->longs;
  for (size_t i = 0; i + 1 < rows; i++)
    for (size_t j = 0; j + 1 < nl; j++) {
      uint32_t a = idx[i * nl + j], b = idx[(i + 1) * nl + j];
      uint32_t c = idx[(i + 1) * nl + j + 1], e = idx[i * nl + j + 1];
      int bad = 0;
      if (a != UINT32_MAX && b != UINT32_MAX && c != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, c, -1);
      else if (b != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, b, c, e, -1);
      if (a != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, c, e, -1);
      else if (a != UINT32_MAX && b != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, e, -1);
      if (bad) {
        g2g_fail(d, "%s: out of memory", name);
        goto done;
      }
    }
  if (out->ntri == tri_base) {
    g2g_fail(d, "%s:%zu: data: too many NaN values for a single triangle", name, line);
    goto done;
  }
  rc = 0;
done:
  free(idx);
  return rc;
}

int g2g_read_crg(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d) {
  enum { SEC_NONE, SEC_CT, SEC_ROAD, SEC_KD, SEC_OTHER } sec = SEC_NONE;
  crg_header h;
  memset(&h, 0, sizeof h);
  crg_table t = {0};
  size_t line = 0;
  const char *pos = data, *end = data + len, *s;
  size_t n;
  char q[64];
  int rc = -1, in_data = 0;
  while (!in_data && (s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    while (n && is_blank(*s)) s++, n--;
    if (!n) continue;
    if (*s == '$') {
      if (n >= 4 && memcmp(s, "$$$$", 4) == 0) {
        in_data = 1;
        break;
      }
      if (n >= 2 && s[1] == '!') continue; /* a comment line */
      const char *nm = s + 1;
      size_t nn = 0;
      while (nn < n - 1 && !is_blank(nm[nn]) && nm[nn] != '!') nn++;
      sec = g2g_token_is(nm, nn, "CT")              ? SEC_CT
            : g2g_token_is(nm, nn, "ROAD_CRG")      ? SEC_ROAD
            : g2g_token_is(nm, nn, "KD_Definition") ? SEC_KD
                                                    : SEC_OTHER;
      continue;
    }
    if (sec == SEC_CT || sec == SEC_OTHER || *s == '*' || *s == '%' || *s == '!') continue;
    const char *bang = memchr(s, '!', n);
    if (bang) n = (size_t)(bang - s);
    while (n && is_blank(s[n - 1])) n--;
    if (!n) continue;
    if (sec == SEC_ROAD) {
      const char *eq = memchr(s, '=', n);
      if (!eq) {
        g2g_fail(d, "%s:%zu: $ROAD_CRG: expected KEY = value, found %s", name, line,
                 g2g_quote(q, sizeof q, s, n));
        goto done;
      }
      size_t kn = (size_t)(eq - s);
      while (kn && is_blank(s[kn - 1])) kn--;
      const char *v = eq + 1;
      size_t vn = n - (size_t)(v - s);
      while (vn && is_blank(*v)) v++, vn--;
      if (road_key(s, kn, v, vn, &h)) {
        g2g_fail(d, "%s:%zu: $ROAD_CRG %.*s: %s is not a number", name, line,
                 (int)(kn < 40 ? kn : 40), s, g2g_quote(q, sizeof q, v, vn));
        goto done;
      }
    } else if (sec == SEC_KD && kd_line(name, line, s, n, &h, d)) {
      goto done;
    }
  }
  if (!in_data) {
    g2g_fail(d, "%s:%zu: no data: the $$$$ separator line is missing", name, line ? line : 1);
    goto done;
  }
  if (header_check(name, line, &h, d)) goto done;
  t.channels = h.channels;
  if (h.text ? text_data(name, line, &pos, end, &h, &t, d)
             : binary_data(name, line, (const unsigned char *)pos, (size_t)(end - pos), &h, &t, d))
    goto done;
  rc = build_road(name, line, &h, &t, out, d);
done:
  free(t.v);
  free(h.kind);
  free(h.v);
  return rc;
}
