/* Plain XYZ text and CSV: one point per line, x (easting) y (northing) z
 * and an optional friction mu, separated by blanks, commas or semicolons.
 * '#' starts a comment. The first data line may be a header naming the
 * columns (x/e/east/easting, y/n/north/northing, z/h/elevation/height,
 * mu/friction); then the columns may come in any order and others are
 * skipped. */
#include <stdio.h>
#include <string.h>

#include "g2g_read.h"

#define XYZ_MAX_COLS 32

typedef struct {
  const char *s;
  size_t n;
} xyz_tok;

static int is_sep(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';'; }

/* Splits a line into tokens; a comma or semicolon between two others makes
 * an empty field, which is an error later. Returns the count or -1 if more
 * than max. */
static int split(const char *s, size_t n, xyz_tok *tok, int max) {
  int count = 0;
  size_t k = 0;
  while (k < n) {
    while (k < n && (s[k] == ' ' || s[k] == '\t')) k++;
    if (k >= n) break;
    size_t a = k;
    while (k < n && !is_sep(s[k])) k++;
    if (count == max) return -1;
    tok[count].s = s + a;
    tok[count].n = k - a;
    count++;
    while (k < n && (s[k] == ' ' || s[k] == '\t')) k++;
    if (k < n && (s[k] == ',' || s[k] == ';')) {
      k++;
      while (k < n && (s[k] == ' ' || s[k] == '\t')) k++;
      if (k >= n || s[k] == ',' || s[k] == ';') { /* an empty field */
        if (count == max) return -1;
        tok[count].s = s + k;
        tok[count].n = 0;
        count++;
      }
    }
  }
  return count;
}

static int header_column(const xyz_tok *t) {
  static const char *names[4][5] = {{"x", "e", "east", "easting", NULL},
                                    {"y", "n", "north", "northing", NULL},
                                    {"z", "h", "elevation", "height", "elev"},
                                    {"mu", "friction", NULL, NULL, NULL}};
  for (int c = 0; c < 4; c++)
    for (int k = 0; k < 5 && names[c][k]; k++)
      if (g2g_token_is(t->s, t->n, names[c][k])) return c;
  return -1;
}

int g2g_read_xyz(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d) {
  static const char *what[4] = {"x", "y", "z", "mu"};
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0, points = 0;
  int col[4] = {0, 1, 2, 3}; /* column of x, y, z, mu; mu may be absent */
  int have_header = 0, seen_data = 0, ncols = -1;
  xyz_tok tok[XYZ_MAX_COLS];
  char q[64];
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    const char *hash = memchr(s, '#', n);
    if (hash) n = (size_t)(hash - s);
    int nt = split(s, n, tok, XYZ_MAX_COLS);
    if (nt < 0)
      return g2g_fail(d, "%s:%zu: more than %d columns", name, line, XYZ_MAX_COLS);
    if (nt == 0) continue;
    double v;
    if (!seen_data && !have_header && g2g_parse_number(tok[0].s, tok[0].n, &v) != 0 &&
        tok[0].n > 0) {
      /* A header: every column is a name, and x, y, z must be among them. */
      col[0] = col[1] = col[2] = col[3] = -1;
      for (int k = 0; k < nt; k++) {
        int c = header_column(&tok[k]);
        if (c >= 0) {
          if (col[c] >= 0)
            return g2g_fail(d, "%s:%zu: header: column %s named twice", name, line, what[c]);
          col[c] = k;
        }
      }
      for (int c = 0; c < 3; c++)
        if (col[c] < 0)
          return g2g_fail(d, "%s:%zu: header: no %s column (a header names x, y, z and maybe mu)",
                          name, line, what[c]);
      have_header = 1;
      ncols = nt;
      continue;
    }
    seen_data = 1;
    if (!have_header) {
      if (ncols < 0) {
        if (nt != 3 && nt != 4)
          return g2g_fail(d, "%s:%zu: expected 3 or 4 columns (x y z [mu]), found %d", name, line,
                          nt);
        ncols = nt;
        if (nt == 3) col[3] = -1;
      }
    }
    if (nt != ncols)
      return g2g_fail(d, "%s:%zu: expected %d columns like the lines before, found %d", name, line,
                      ncols, nt);
    double val[4] = {0, 0, 0, -1};
    for (int c = 0; c < 4; c++) {
      if (col[c] < 0) continue;
      const xyz_tok *t = &tok[col[c]];
      if (g2g_parse_number(t->s, t->n, &val[c]) != 0)
        return g2g_fail(d, "%s:%zu: column %d (%s): %s is not a number", name, line, col[c] + 1,
                        what[c], g2g_quote(q, sizeof q, t->s, t->n));
    }
    if (col[3] >= 0 && val[3] < 0)
      return g2g_fail(d, "%s:%zu: column %d (mu): friction %g is negative", name, line,
                      col[3] + 1, val[3]);
    if (g2g_check_point(d, name, line, val[0], val[1], val[2], val[3])) return -1;
    if (g2g_mesh_add_point(out, val[0], val[1], val[2], val[3]))
      return g2g_fail(d, "%s:%zu: out of memory", name, line);
    points++;
  }
  if (!points) return g2g_fail(d, "%s:%zu: no points", name, line ? line : 1);
  return 0;
}
