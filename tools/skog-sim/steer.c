/* The steering profile: parsing and lookup. */
#include "steer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tool_error.h"

#define DEG (3.14159265358979323846 / 180.0)
#define STEER_MAX_FILE (16u << 20)

static int fail(skog_error *err, int code, const char *name, unsigned line, const char *what) {
  return tool_fail(err, code, "%s:%u: %s", name, line, what);
}

/* One number of a line: SKOG_OK and *v, or SKOG_EFORMAT. */
static int number(const char **p, const char *end, double *v) {
  while (*p < end && (**p == ' ' || **p == '\t' || **p == '\r' || **p == ',')) (*p)++;
  char buf[64];
  size_t n = 0;
  while (*p + n < end && n < sizeof buf - 1 && (*p)[n] != ' ' && (*p)[n] != '\t' &&
         (*p)[n] != '\r' && (*p)[n] != ',')
    n++;
  if (n == 0 || n == sizeof buf - 1) return SKOG_EFORMAT;
  memcpy(buf, *p, n);
  buf[n] = '\0';
  char *e;
  *v = strtod(buf, &e);
  if (*e != '\0' || !isfinite(*v)) return SKOG_EFORMAT;
  *p += n;
  return SKOG_OK;
}

int steer_parse(const char *text, size_t size, const char *name, steer_profile *out,
                skog_error *err) {
  memset(out, 0, sizeof *out);
  if (size > STEER_MAX_FILE) return fail(err, SKOG_ERANGE, name, 0, "file too large for a steering profile");
  size_t cap = 0;
  unsigned line = 0;
  const char *p = text, *end = text + size;
  int rc = SKOG_OK;
  while (p < end) {
    const char *eol = memchr(p, '\n', (size_t)(end - p));
    const char *le = eol ? eol : end;
    line++;
    const char *hash = memchr(p, '#', (size_t)(le - p));
    const char *b = hash ? hash : le;
    const char *a = p;
    p = eol ? eol + 1 : end;
    while (a < b && (*a == ' ' || *a == '\t' || *a == '\r')) a++;
    if (a == b) continue;
    double s, deg;
    const char *q = a;
    if (number(&q, b, &s) || number(&q, b, &deg)) {
      rc = fail(err, SKOG_EFORMAT, name, line, "expected 'distance_m angle_deg'");
      break;
    }
    while (q < b && (*q == ' ' || *q == '\t' || *q == '\r')) q++;
    if (q != b) {
      rc = fail(err, SKOG_EFORMAT, name, line, "unexpected text after 'distance_m angle_deg'");
      break;
    }
    if (fabs(deg) > 90) {
      rc = fail(err, SKOG_ERANGE, name, line, "angle_deg: beyond +-90 deg");
      break;
    }
    if (out->n > 0 && !(s > out->s[out->n - 1])) {
      rc = fail(err, SKOG_EFORMAT, name, line, "distance_m: not greater than the line before");
      break;
    }
    if (out->n == STEER_MAX_POINTS) {
      rc = fail(err, SKOG_ERANGE, name, line, "more than 100000 points");
      break;
    }
    if (out->n == cap) {
      cap = cap ? 2 * cap : 64;
      double *ns = realloc(out->s, cap * sizeof *ns);
      if (ns) out->s = ns;
      double *na = ns ? realloc(out->angle, cap * sizeof *na) : NULL;
      if (na) out->angle = na;
      if (!ns || !na) {
        rc = fail(err, SKOG_ENOMEM, name, line, "out of memory");
        break;
      }
    }
    out->s[out->n] = s;
    out->angle[out->n] = deg * DEG;
    out->n++;
  }
  if (rc == SKOG_OK && out->n == 0) rc = fail(err, SKOG_EFORMAT, name, line, "no points");
  if (rc != SKOG_OK) steer_free(out);
  return rc;
}

int steer_load(const char *path, steer_profile *out, skog_error *err) {
  memset(out, 0, sizeof *out);
  FILE *f = fopen(path, "rb");
  if (!f) {
    if (err) err->code = SKOG_EIO, snprintf(err->message, sizeof err->message, "%s: cannot open", path);
    return SKOG_EIO;
  }
  char *buf = malloc(STEER_MAX_FILE + 1);
  size_t n = buf ? fread(buf, 1, STEER_MAX_FILE + 1, f) : 0;
  int bad = ferror(f);
  fclose(f);
  int rc;
  if (!buf)
    rc = fail(err, SKOG_ENOMEM, path, 0, "out of memory");
  else if (bad)
    rc = fail(err, SKOG_EIO, path, 0, "read error");
  else
    rc = steer_parse(buf, n, path, out, err);
  free(buf);
  return rc;
}

double steer_at(const steer_profile *p, double d) {
  if (!p || p->n == 0) return 0;
  if (d <= p->s[0]) return p->angle[0];
  if (d >= p->s[p->n - 1]) return p->angle[p->n - 1];
  size_t lo = 0, hi = p->n - 1; /* s[lo] <= d < s[hi] */
  while (hi - lo > 1) {
    size_t mid = lo + (hi - lo) / 2;
    if (p->s[mid] <= d)
      lo = mid;
    else
      hi = mid;
  }
  double t = (d - p->s[lo]) / (p->s[hi] - p->s[lo]);
  return p->angle[lo] + t * (p->angle[hi] - p->angle[lo]);
}

void steer_free(steer_profile *p) {
  if (!p) return;
  free(p->s);
  free(p->angle);
  memset(p, 0, sizeof *p);
}
