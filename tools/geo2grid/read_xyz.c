/* Plain XYZ text and CSV: one point per line, x (easting) y (northing) z
 * and an optional friction mu, separated by blanks, commas or semicolons.
 * '#' starts a comment. The first data line may be a header naming the
 * columns (x/e/east/easting, y/n/north/northing, z/h/elevation/height,
 * mu/friction); then the columns may come in any order and others are
 * skipped.
 *
 * A large file is parsed on as many threads as there are processors (up
 * to 8), each a run of whole lines after the first data line (which
 * settles the columns), straight into the points' array; the points and
 * the first error, by line, are those of reading it line by line. */
#include <stdio.h>
#include <stdlib.h>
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

/* The columns, as the header or the first data line set them. */
typedef struct {
  int col[4]; /* column of x, y, z, mu; mu may be absent */
  int have_header, seen_data, ncols;
} xyz_layout;

/* One line (comment stripped): 1 if it holds no point (blank, or the
 * header, which sets the layout), 0 with the point in val, -1 on error. */
static int xyz_line(const char *name, size_t line, const char *s, size_t n, xyz_layout *lay,
                    double val[4], g2g_diag *d) {
  static const char *what[4] = {"x", "y", "z", "mu"};
  xyz_tok tok[XYZ_MAX_COLS];
  char q[64];
  int *col = lay->col;
  int nt = split(s, n, tok, XYZ_MAX_COLS);
  if (nt < 0) return g2g_fail(d, "%s:%zu: more than %d columns", name, line, XYZ_MAX_COLS);
  if (nt == 0) return 1;
  double v;
  if (!lay->seen_data && !lay->have_header && g2g_parse_number(tok[0].s, tok[0].n, &v) != 0 &&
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
    lay->have_header = 1;
    lay->ncols = nt;
    return 1;
  }
  lay->seen_data = 1;
  if (!lay->have_header && lay->ncols < 0) {
    if (nt != 3 && nt != 4)
      return g2g_fail(d, "%s:%zu: expected 3 or 4 columns (x y z [mu]), found %d", name, line, nt);
    lay->ncols = nt;
    if (nt == 3) col[3] = -1;
  }
  if (nt != lay->ncols)
    return g2g_fail(d, "%s:%zu: expected %d columns like the lines before, found %d", name, line,
                    lay->ncols, nt);
  val[0] = val[1] = val[2] = 0;
  val[3] = -1;
  for (int c = 0; c < 4; c++) {
    if (col[c] < 0) continue;
    const xyz_tok *t = &tok[col[c]];
    if (g2g_parse_number(t->s, t->n, &val[c]) != 0)
      return g2g_fail(d, "%s:%zu: column %d (%s): %s is not a number", name, line, col[c] + 1,
                      what[c], g2g_quote(q, sizeof q, t->s, t->n));
  }
  if (col[3] >= 0 && val[3] < 0)
    return g2g_fail(d, "%s:%zu: column %d (mu): friction %g is negative", name, line, col[3] + 1,
                    val[3]);
  return g2g_check_point(d, name, line, val[0], val[1], val[2], val[3]);
}

static const char *strip_comment(const char *s, size_t *n) {
  const char *hash = memchr(s, '#', *n);
  if (hash) *n = (size_t)(hash - s);
  return s;
}

/* --- in parallel ------------------------------------------------------------ */

#define XYZ_PARALLEL_FROM (4u << 20) /* bytes after the first data line */

/* A run of whole lines [s, e), its points written from pts on. */
typedef struct {
  const char *s, *e;
  const xyz_layout *lay;
  size_t lines;      /* counted, then parsed (up to the bad one) */
  g2g_point *pts;
  size_t npts;
  int bad;           /* line `lines` of the run is wrong */
} xyz_chunk;

static size_t count_lines(const char *s, const char *e) {
  size_t n = 0;
  for (const char *p = s; p < e; n++) {
    const char *nl = memchr(p, '\n', (size_t)(e - p));
    p = nl ? nl + 1 : e;
  }
  return n;
}

static void *chunk_count(void *arg) {
  xyz_chunk *c = arg;
  c->lines = count_lines(c->s, c->e);
  return NULL;
}

static void *chunk_parse(void *arg) {
  xyz_chunk *c = arg;
  xyz_layout lay = *c->lay; /* settled: nothing below changes it */
  g2g_diag local = {.quiet = 1};
  const char *pos = c->s, *s;
  size_t n;
  c->lines = 0;
  while ((s = g2g_next_line(&pos, c->e, &n)) != NULL) {
    c->lines++;
    double val[4];
    strip_comment(s, &n);
    int rc = xyz_line("", c->lines, s, n, &lay, val, &local);
    if (rc < 0) {
      c->bad = 1;
      return NULL;
    }
    if (rc == 0) c->pts[c->npts++] = (g2g_point){val[0], val[1], val[2], val[3]};
  }
  return NULL;
}

/* The lines [pos, end) after line `line`, in parallel. 0 done, 1 not
 * taken (do them line by line), -1 on error (d). */
static int read_parallel(const char *name, const char *pos, const char *end, size_t line,
                         const xyz_layout *lay, g2g_mesh *out, g2g_diag *d) {
  const int nthreads = g2g_thread_count();
  if (nthreads < 2 || (size_t)(end - pos) < XYZ_PARALLEL_FROM) return 1;
  xyz_chunk c[G2G_MAX_THREADS];
  memset(c, 0, sizeof c);
  const char *a = pos;
  for (int k = 0; k < nthreads; k++) {
    const char *b = k + 1 == nthreads ? end : pos + (size_t)(end - pos) * (size_t)(k + 1) / (size_t)nthreads;
    if (b < a) b = a;
    const char *nl = b < end ? memchr(b, '\n', (size_t)(end - b)) : NULL;
    b = k + 1 == nthreads || !nl ? end : nl + 1;
    c[k].s = a;
    c[k].e = b;
    c[k].lay = lay;
    a = b;
  }
  g2g_on_threads(chunk_count, c, sizeof *c, nthreads);
  size_t total = 0;
  for (int k = 0; k < nthreads; k++) total += c[k].lines;
  if (total > UINT32_MAX - out->npts) return 1; /* let the line by line path say where */
  size_t need = out->npts + total;
  if (need > out->cap_pts) {
    void *q = realloc(out->pts, (need ? need : 1) * sizeof *out->pts);
    if (!q) return g2g_fail(d, "%s:%zu: out of memory", name, line + 1);
    out->pts = q;
    out->cap_pts = need;
  }
  size_t at = out->npts;
  for (int k = 0; k < nthreads; k++) {
    c[k].pts = out->pts + at;
    at += c[k].lines;
  }
  g2g_on_threads(chunk_parse, c, sizeof *c, nthreads);
  /* The runs' points one after another, up to the first bad line. */
  for (int k = 0; k < nthreads; k++) {
    if (c[k].pts != out->pts + out->npts)
      memmove(out->pts + out->npts, c[k].pts, c[k].npts * sizeof *out->pts);
    out->npts += c[k].npts;
    if (c[k].bad) {
      /* Once more, to word the error with its line in the file. */
      const char *p = c[k].s, *s = NULL;
      size_t n = 0;
      for (size_t l = 0; l < c[k].lines; l++) s = g2g_next_line(&p, c[k].e, &n);
      xyz_layout again = *lay;
      double val[4];
      strip_comment(s, &n);
      xyz_line(name, line + c[k].lines, s, n, &again, val, d);
      return -1;
    }
    line += c[k].lines;
  }
  return 0;
}

/* --- line by line ----------------------------------------------------------- */

int g2g_read_xyz(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d) {
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0, points = 0;
  xyz_layout lay = {{0, 1, 2, 3}, 0, 0, -1};
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    double val[4];
    strip_comment(s, &n);
    int rc = xyz_line(name, line, s, n, &lay, val, d);
    if (rc < 0) return -1;
    if (rc > 0) continue;
    if (g2g_mesh_add_point(out, val[0], val[1], val[2], val[3]))
      return g2g_fail(d, "%s:%zu: out of memory", name, line);
    points++;
    if (points == 1) { /* the layout is settled: the rest may go in parallel */
      rc = read_parallel(name, pos, end, line, &lay, out, d);
      if (rc <= 0) return rc;
    }
  }
  if (!points) return g2g_fail(d, "%s:%zu: no points", name, line ? line : 1);
  return 0;
}
