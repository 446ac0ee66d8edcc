/* Diagnostics, growing arrays, whole-file reading and strict number
 * parsing shared by geo2grid's readers. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "g2g.h"
#include "tool_number.h"

int g2g_fail(g2g_diag *d, const char *fmt, ...) {
  if (d && !d->error[0]) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(d->error, sizeof d->error, fmt, ap);
    va_end(ap);
  }
  return -1;
}

void g2g_warn(g2g_diag *d, const char *fmt, ...) {
  if (!d) return;
  size_t max = d->max_warnings ? d->max_warnings : 20;
  d->warnings++;
  if (d->quiet || d->warnings > max) return;
  va_list ap;
  va_start(ap, fmt);
  fputs("geo2grid: warning: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

void g2g_warn_summary(g2g_diag *d) {
  size_t max = d->max_warnings ? d->max_warnings : 20;
  if (!d->quiet && d->warnings > max)
    fprintf(stderr, "geo2grid: warning: %zu more warnings not shown\n", d->warnings - max);
}

void g2g_mesh_init(g2g_mesh *m) { memset(m, 0, sizeof *m); }

void g2g_mesh_free(g2g_mesh *m) {
  free(m->pts);
  free(m->tri);
  free(m->tri_mu);
  g2g_mesh_init(m);
}

/* Doubles the capacity of an array of elem-sized items (at least 64). */
static int grow(void **p, size_t *cap, size_t need, size_t elem) {
  if (need <= *cap) return 0;
  size_t n = *cap ? *cap : 64;
  while (n < need) {
    if (n > SIZE_MAX / 2 / elem) return -1;
    n *= 2;
  }
  void *q = realloc(*p, n * elem);
  if (!q) return -1;
  *p = q;
  *cap = n;
  return 0;
}

int g2g_mesh_add_point(g2g_mesh *m, double x, double y, double z, double mu) {
  if (m->npts >= UINT32_MAX) return -1; /* triangles index with 32 bits */
  if (grow((void **)&m->pts, &m->cap_pts, m->npts + 1, sizeof *m->pts)) return -1;
  g2g_point *p = &m->pts[m->npts++];
  p->x = x;
  p->y = y;
  p->z = z;
  p->mu = mu;
  return 0;
}

/* "name:line" or "name" */
static const char *where(char *buf, size_t cap, const char *name, size_t line) {
  if (line) snprintf(buf, cap, "%s:%zu", name, line);
  else snprintf(buf, cap, "%s", name);
  return buf;
}

/* Twelve digits, so that a value just outside a limit never prints as it. */
static int outside(g2g_diag *d, const char *name, size_t line, const char *field, double v, double lo, double hi,
                   const char *unit) {
  char w[512];
  return g2g_fail(d, "%s: %s %.12g is outside %g..%g%s (the grid's limit)", where(w, sizeof w, name, line), field, v,
                  lo, hi, unit);
}

int g2g_check_mu(g2g_diag *d, const char *name, size_t line, double mu) {
  if (!(mu >= 0 && mu <= G2G_MAX_MU)) return outside(d, name, line, "mu", mu, 0, G2G_MAX_MU, "");
  return 0;
}

int g2g_check_point(g2g_diag *d, const char *name, size_t line, double x, double y, double z, double mu) {
  if (!(fabs(x) <= G2G_MAX_COORD)) return outside(d, name, line, "x", x, -G2G_MAX_COORD, G2G_MAX_COORD, " m");
  if (!(fabs(y) <= G2G_MAX_COORD)) return outside(d, name, line, "y", y, -G2G_MAX_COORD, G2G_MAX_COORD, " m");
  if (!(fabs(z) <= G2G_MAX_HEIGHT)) return outside(d, name, line, "z", z, -G2G_MAX_HEIGHT, G2G_MAX_HEIGHT, " m");
  return mu < 0 ? 0 : g2g_check_mu(d, name, line, mu);
}

int g2g_thread_count(void) {
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  return cpus < 1 ? 1 : cpus > G2G_MAX_THREADS ? G2G_MAX_THREADS : (int)cpus;
}

void g2g_on_threads(void *(*fn)(void *), void *jobs, size_t size, int n) {
  pthread_t th[G2G_MAX_THREADS];
  int started[G2G_MAX_THREADS] = {0};
  for (int k = 1; k < n; k++) started[k] = pthread_create(&th[k], NULL, fn, (char *)jobs + (size_t)k * size) == 0;
  fn(jobs);
  for (int k = 1; k < n; k++) {
    if (started[k])
      pthread_join(th[k], NULL);
    else
      fn((char *)jobs + (size_t)k * size);
  }
}

int g2g_tile_layout_of(const g2g_mesh *m, size_t tile_points, g2g_tile_layout *out) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (size_t k = 0; k < m->npts; k++) {
    x0 = fmin(x0, m->pts[k].x);
    x1 = fmax(x1, m->pts[k].x);
    y0 = fmin(y0, m->pts[k].y);
    y1 = fmax(y1, m->pts[k].y);
  }
  const double W = x1 - x0, H = y1 - y0;
  if (!(W > 0 && H > 0)) return -1;
  const double tiles = ceil((double)m->npts / (double)tile_points);
  out->W = W, out->H = H;
  out->tx = (size_t)fmax(1, round(sqrt(tiles * W / H)));
  out->ty = (size_t)fmax(1, ceil(tiles / (double)out->tx));
  out->tw = W * 1.0000314159 / (double)out->tx;
  out->th = H * 1.0000314159 / (double)out->ty;
  out->x0 = x0 - W * 1.27e-5;
  out->y0 = y0 - H * 1.27e-5;
  out->x1 = x1 + W * 1.27e-5;
  out->y1 = y1 + H * 1.27e-5;
  return 0;
}

int g2g_mesh_add_tri(g2g_mesh *m, uint32_t a, uint32_t b, uint32_t c, double mu) {
  if (m->ntri + 1 > m->cap_tri) {
    size_t cap = m->cap_tri;
    if (grow((void **)&m->tri, &cap, m->ntri + 1, sizeof *m->tri)) return -1;
    double *q = realloc(m->tri_mu, cap * sizeof *q);
    if (!q) return -1;
    m->tri_mu = q;
    m->cap_tri = cap;
  }
  m->tri[m->ntri][0] = a;
  m->tri[m->ntri][1] = b;
  m->tri[m->ntri][2] = c;
  m->tri_mu[m->ntri] = mu;
  m->ntri++;
  return 0;
}

int g2g_read_file(const char *path, char **data, size_t *len, g2g_diag *d) {
  *data = NULL;
  *len = 0;
  FILE *f = fopen(path, "rb");
  if (!f) return g2g_fail(d, "%s: cannot open: %s", path, strerror(errno));
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap + 1);
  if (!buf) {
    fclose(f);
    return g2g_fail(d, "%s: out of memory", path);
  }
  for (;;) {
    if (n == cap) {
      char *q = cap < SIZE_MAX / 4 ? realloc(buf, 2 * cap + 1) : NULL;
      if (!q) {
        free(buf);
        fclose(f);
        return g2g_fail(d, "%s: out of memory", path);
      }
      buf = q;
      cap *= 2;
    }
    size_t got = fread(buf + n, 1, cap - n, f);
    n += got;
    if (got == 0) break;
  }
  int bad = ferror(f);
  fclose(f);
  if (bad) {
    free(buf);
    return g2g_fail(d, "%s: read error", path);
  }
  buf[n] = '\0';
  *data = buf;
  *len = n;
  return 0;
}

/* The powers of ten that a double holds exactly. */
static const double exact_pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

int g2g_parse_number(const char *s, size_t n, double *out) {
  /* The common case first, [+-]digits[.digits] with at most 15 digits:
   * they make an integer below 2^53 and the point a power of ten below
   * 1e16, both exact doubles, so one division rounds the quotient
   * correctly, as strtod does (Clinger's fast path): the same double, at
   * a fraction of the time (a survey of 10^7 points has 3 10^7 of them). */
  size_t i = 0;
  int neg = 0, digits = 0, frac = 0, point = 0;
  uint64_t m = 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
  for (; i < n; i++) {
    if (s[i] >= '0' && s[i] <= '9') {
      if (++digits > 15) break;
      m = 10 * m + (uint64_t)(s[i] - '0');
      frac += point;
    } else if (s[i] == '.' && !point) {
      point = 1;
    } else {
      break;
    }
  }
  if (i == n && digits > 0) {
    double v = (double)m / exact_pow10[frac];
    *out = neg ? -v : v;
    return 0;
  }
  /* strtod accepts "inf", "nan", hex and leading space; survey files have
   * none of these, so anything but [+-]digits[.digits][e[+-]digits] is
   * refused */
  return tool_parse_number(s, n, out) == 0 ? 0 : -1;
}

const char *g2g_next_line(const char **pos, const char *end, size_t *len) {
  const char *s = *pos;
  if (s >= end) return NULL;
  const char *nl = memchr(s, '\n', (size_t)(end - s));
  const char *e = nl ? nl : end;
  *pos = nl ? nl + 1 : end;
  if (e > s && e[-1] == '\r') e--;
  *len = (size_t)(e - s);
  return s;
}

int g2g_token_is(const char *s, size_t n, const char *word) {
  size_t w = strlen(word);
  if (n != w) return 0;
  for (size_t k = 0; k < n; k++)
    if (tolower((unsigned char)s[k]) != tolower((unsigned char)word[k])) return 0;
  return 1;
}

const char *g2g_quote(char *buf, size_t size, const char *s, size_t n) {
  size_t o = 0, limit = size > 48 ? 40 : size - 8;
  buf[o++] = '\'';
  for (size_t k = 0; k < n && o < limit; k++) {
    unsigned char c = (unsigned char)s[k];
    buf[o++] = (c >= 32 && c < 127) ? (char)c : '?';
  }
  if (n > 0 && o >= limit) {
    buf[o++] = '.';
    buf[o++] = '.';
    buf[o++] = '.';
  }
  buf[o++] = '\'';
  buf[o] = '\0';
  return buf;
}
