/* OpenCRG text files (LRFI: 10-character reals, 8 a record; LDFI:
 * 20-character doubles, 4 a record) with a straight reference line: the
 * blocks $ROAD_CRG (REFERENCE_LINE_*, LONG_SECTION_V_*) and $KD_Definition
 * (#:LRFI or #:LDFI, U: and D:long section channels), then after the $$$$
 * line one row of long-section heights per u, each row starting a new
 * record, right (v smallest) to left. *missing* values leave a hole.
 * Every node becomes a point and every cell two triangles, at
 *   x = X0 + (u - u0) cos phi - v sin phi,  y = Y0 + (u - u0) sin phi + v cos phi. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_read.h"

static int is_blank(int c) { return c == ' ' || c == '\t'; }

typedef struct {
  double start_u, end_u, inc_u, x0, y0, phi0, phi1, v_right, v_left, inc_v;
  int has_start_u, has_end_u, has_inc_u, has_phi1, has_v_right, has_v_left, has_inc_v;
} crg_header;

static int road_key(const char *k, size_t kn, const char *v, size_t vn, crg_header *h, int *known) {
  static const char *names[] = {"REFERENCE_LINE_START_U", "REFERENCE_LINE_END_U",
                                "REFERENCE_LINE_INCREMENT", "REFERENCE_LINE_START_X",
                                "REFERENCE_LINE_START_Y", "REFERENCE_LINE_START_PHI",
                                "REFERENCE_LINE_END_PHI", "LONG_SECTION_V_RIGHT",
                                "LONG_SECTION_V_LEFT", "LONG_SECTION_V_INCREMENT"};
  double *dst[] = {&h->start_u, &h->end_u, &h->inc_u, &h->x0, &h->y0,
                   &h->phi0, &h->phi1, &h->v_right, &h->v_left, &h->inc_v};
  int *flag[] = {&h->has_start_u, &h->has_end_u, &h->has_inc_u, NULL, NULL,
                 NULL, &h->has_phi1, &h->has_v_right, &h->has_v_left, &h->has_inc_v};
  *known = 0;
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (g2g_token_is(k, kn, names[i])) {
      *known = 1;
      if (g2g_parse_number(v, vn, dst[i])) return -1;
      if (flag[i]) *flag[i] = 1;
      return 0;
    }
  return 0;
}

int g2g_read_crg(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d) {
  enum { SEC_NONE, SEC_CT, SEC_ROAD, SEC_KD, SEC_OTHER } sec = SEC_NONE;
  crg_header h;
  memset(&h, 0, sizeof h);
  int width = 0, per = 0, channels = 0, in_data = 0;
  size_t line = 0, base = out->npts, rows = 0, in_row = 0, data_line = 0;
  double u_ch_start = 0, u_ch_inc = 0;
  int has_u_ch = 0;
  const char *pos = data, *end = data + len, *s;
  size_t n;
  char q[64];
  double *table = NULL, *row = NULL;
  size_t table_rows = 0, tri_base = out->ntri;
  int rc = -1;
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    if (in_data) {
      while (n && is_blank(s[n - 1])) n--;
      if (!n) continue;
      /* One record: fixed-width fields (negative numbers may touch). */
      size_t want = (size_t)channels - in_row;
      if (want > (size_t)per) want = (size_t)per;
      size_t have = (n + (size_t)width - 1) / (size_t)width;
      if (have != want) {
        g2g_fail(d, "%s:%zu: data: record has %zu values of %d characters, expected %zu", name,
                 line, have, width, want);
        goto done;
      }
      for (size_t k = 0; k < want; k++) {
        const char *f = s + k * (size_t)width;
        size_t fn = (k + 1) * (size_t)width <= n ? (size_t)width : n - k * (size_t)width;
        while (fn && is_blank(*f)) f++, fn--;
        while (fn && is_blank(f[fn - 1])) fn--;
        double v = NAN;
        if (!fn || (*f != '*' && g2g_parse_number(f, fn, &v))) {
          g2g_fail(d, "%s:%zu: data: value %zu: %s is not a number or *missing*", name, line, k + 1,
                   g2g_quote(q, sizeof q, f, fn));
          goto done;
        }
        row[in_row++] = v;
      }
      if (in_row == (size_t)channels) {
        double u = h.start_u + (double)rows * h.inc_u;
        for (int j = 0; j < channels; j++) {
          if (isnan(row[j])) continue;
          double vv = h.v_right + j * h.inc_v, du = u - h.start_u;
          double x = h.x0 + du * cos(h.phi0) - vv * sin(h.phi0);
          double y = h.y0 + du * sin(h.phi0) + vv * cos(h.phi0);
          if (g2g_mesh_add_point(out, x, y, row[j], -1)) {
            g2g_fail(d, "%s:%zu: out of memory", name, line);
            goto done;
          }
        }
        rows++;
        in_row = 0;
        /* The whole table is kept for the triangles, holes included. */
        if (rows == table_rows) {
          double *grow = realloc(table, (size_t)channels * 2 * table_rows * sizeof *table);
          if (!grow) {
            g2g_fail(d, "%s:%zu: out of memory", name, line);
            goto done;
          }
          table = grow;
          table_rows *= 2;
        }
        row = table + (size_t)channels * rows;
      }
      continue;
    }
    while (n && is_blank(*s)) s++, n--;
    if (!n) continue;
    if (*s == '$') {
      if (n >= 4 && memcmp(s, "$$$$", 4) == 0) {
        if (!width) {
          g2g_fail(d, "%s:%zu: $KD_Definition: no #:LRFI or #:LDFI before the data", name, line);
          goto done;
        }
        if (!channels) {
          g2g_fail(d, "%s:%zu: $KD_Definition: no D:long section channels", name, line);
          goto done;
        }
        if (!h.has_inc_u && has_u_ch) h.inc_u = u_ch_inc, h.has_inc_u = 1;
        if (!h.has_start_u && has_u_ch) h.start_u = u_ch_start, h.has_start_u = 1;
        if (!h.has_inc_u || !(h.inc_u > 0)) {
          g2g_fail(d, "%s:%zu: $ROAD_CRG: REFERENCE_LINE_INCREMENT missing or not positive", name,
                   line);
          goto done;
        }
        if (!h.has_v_right || !h.has_v_left || !h.has_inc_v || !(h.inc_v > 0)) {
          g2g_fail(d, "%s:%zu: $ROAD_CRG: LONG_SECTION_V_RIGHT, _LEFT and _INCREMENT are needed", name,
                   line);
          goto done;
        }
        double nv = (h.v_left - h.v_right) / h.inc_v + 1;
        if (fabs(nv - (double)channels) > 1e-6) {
          g2g_fail(d, "%s:%zu: $ROAD_CRG: LONG_SECTION_V_* give %.3g long sections, $KD_Definition %d",
                   name, line, nv, channels);
          goto done;
        }
        if (h.has_phi1 && fabs(h.phi1 - h.phi0) > 1e-12) {
          g2g_fail(d, "%s:%zu: $ROAD_CRG: REFERENCE_LINE_END_PHI differs from _START_PHI: only "
                      "straight reference lines are read", name, line);
          goto done;
        }
        table_rows = 16;
        table = malloc((size_t)channels * table_rows * sizeof *table);
        row = table;
        if (!table) {
          g2g_fail(d, "%s:%zu: out of memory", name, line);
          goto done;
        }
        in_data = 1;
        data_line = line;
        continue;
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
    if (sec == SEC_CT || *s == '*' || *s == '%' || *s == '!') continue;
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
      int known;
      if (road_key(s, kn, v, vn, &h, &known)) {
        g2g_fail(d, "%s:%zu: $ROAD_CRG %.*s: %s is not a number", name, line, (int)(kn < 40 ? kn : 40),
                 s, g2g_quote(q, sizeof q, v, vn));
        goto done;
      }
    } else if (sec == SEC_KD) {
      if (n >= 2 && s[0] == '#' && s[1] == ':') {
        const char *f = s + 2;
        size_t fn = n - 2;
        while (fn && is_blank(*f)) f++, fn--;
        if (g2g_token_is(f, fn, "LRFI")) width = 10, per = 8;
        else if (g2g_token_is(f, fn, "LDFI")) width = 20, per = 4;
        else {
          g2g_fail(d, "%s:%zu: $KD_Definition #: %s is not LRFI or LDFI (binary CRG is not read)",
                   name, line, g2g_quote(q, sizeof q, f, fn));
          goto done;
        }
      } else if (n >= 2 && (s[0] == 'U' || s[0] == 'u') && s[1] == ':') {
        /* U:reference line u,m,START,INCREMENT */
        const char *c1 = memchr(s, ',', n);
        const char *c2 = c1 ? memchr(c1 + 1, ',', n - (size_t)(c1 + 1 - s)) : NULL;
        const char *c3 = c2 ? memchr(c2 + 1, ',', n - (size_t)(c2 + 1 - s)) : NULL;
        if (c3) {
          if (g2g_parse_number(c2 + 1, (size_t)(c3 - c2 - 1), &u_ch_start) ||
              g2g_parse_number(c3 + 1, n - (size_t)(c3 + 1 - s), &u_ch_inc)) {
            g2g_fail(d, "%s:%zu: $KD_Definition U: start and increment are not numbers", name, line);
            goto done;
          }
          has_u_ch = 1;
        }
      } else if (n >= 2 && (s[0] == 'D' || s[0] == 'd') && s[1] == ':') {
        if (n < 14 || !g2g_token_is(s + 2, 12, "long section")) {
          g2g_fail(d, "%s:%zu: $KD_Definition D: %s is not a long section (only heights are read)",
                   name, line, g2g_quote(q, sizeof q, s + 2, n - 2));
          goto done;
        }
        if (channels >= 100000) {
          g2g_fail(d, "%s:%zu: $KD_Definition: too many channels", name, line);
          goto done;
        }
        channels++;
      }
    }
  }
  if (!in_data) {
    g2g_fail(d, "%s:%zu: no data: the $$$$ separator line is missing", name, line ? line : 1);
    goto done;
  }
  if (in_row) {
    g2g_fail(d, "%s:%zu: data: the last row has %zu of %d values", name, line, in_row, channels);
    goto done;
  }
  if (rows < 2 || channels < 2) {
    g2g_fail(d, "%s:%zu: data: %zu rows of %d long sections: a surface needs at least 2 x 2", name,
             data_line, rows, channels);
    goto done;
  }
  if (h.has_end_u && fabs(h.start_u + (double)(rows - 1) * h.inc_u - h.end_u) > 1e-6 * h.inc_u) {
    g2g_fail(d, "%s:%zu: data: %zu rows do not reach REFERENCE_LINE_END_U = %g", name, data_line,
             rows, h.end_u);
    goto done;
  }
  {
    /* Triangles between present nodes: index each node of the table. */
    size_t nn = rows * (size_t)channels, k = base;
    uint32_t *idx = malloc(nn * sizeof *idx);
    if (!idx) {
      g2g_fail(d, "%s: out of memory", name);
      goto done;
    }
    for (size_t i = 0; i < nn; i++) idx[i] = isnan(table[i]) ? UINT32_MAX : (uint32_t)k++;
    for (size_t i = 0; i + 1 < rows; i++)
      for (size_t j = 0; j + 1 < (size_t)channels; j++) {
        uint32_t a = idx[i * channels + j], b = idx[(i + 1) * channels + j];
        uint32_t c = idx[(i + 1) * channels + j + 1], e = idx[i * channels + j + 1];
        int bad = 0;
        if (a != UINT32_MAX && b != UINT32_MAX && c != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, c, -1);
        else if (b != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, b, c, e, -1);
        if (a != UINT32_MAX && c != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, c, e, -1);
        else if (a != UINT32_MAX && b != UINT32_MAX && e != UINT32_MAX) bad |= g2g_mesh_add_tri(out, a, b, e, -1);
        if (bad) {
          free(idx);
          g2g_fail(d, "%s: out of memory", name);
          goto done;
        }
      }
    free(idx);
    if (out->ntri == tri_base) {
      g2g_fail(d, "%s:%zu: data: too many *missing* values for a single triangle", name, data_line);
      goto done;
    }
  }
  rc = 0;
done:
  free(table);
  return rc;
}
