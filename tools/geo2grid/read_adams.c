/* ADAMS 3D road files (.rdf): TeimOrbit blocks ([SECTION], KEY = value,
 * '$' comments, {header} lines). What is read:
 *   [MODEL]    METHOD = '3D' (required; 2D roads have no triangles)
 *   [UNITS]    LENGTH = 'meter' | 'mm' | 'cm' | 'km' | 'foot' | 'inch'
 *   [OFFSET]   X, Y, Z added to every node
 *   [NODES]    NUMBER_OF_NODES = n, then n lines "id x y z"
 *   [ELEMENTS] NUMBER_OF_ELEMENTS = m, then m lines "n1 n2 n3 [mu]", the
 *              fourth column the friction of the triangle (MSC, Ansys).
 * Node ids are whatever the file uses (from 0 or from 1, or any distinct
 * integers); elements refer to them by id. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_read.h"

enum { SEC_OTHER, SEC_MODEL, SEC_UNITS, SEC_OFFSET, SEC_NODES, SEC_ELEMENTS };

typedef struct {
  long id;
  uint32_t index;
  size_t line;
} adams_id;

typedef struct {
  uint32_t id[3];
  double mu;
  size_t line;
} adams_elem;

static int cmp_id(const void *a, const void *b) {
  long x = ((const adams_id *)a)->id, y = ((const adams_id *)b)->id;
  return (x > y) - (x < y);
}

static int is_blank(int c) { return c == ' ' || c == '\t'; }

/* Splits on blanks (and commas); returns the count, at most max. */
static int fields(const char *s, size_t n, const char **tok, size_t *tn, int max) {
  int c = 0;
  size_t k = 0;
  while (k < n) {
    while (k < n && (is_blank(s[k]) || s[k] == ',')) k++;
    if (k >= n) break;
    size_t a = k;
    while (k < n && !is_blank(s[k]) && s[k] != ',') k++;
    if (c == max) return max + 1;
    tok[c] = s + a;
    tn[c] = k - a;
    c++;
  }
  return c;
}

static int parse_count(const char *s, size_t n, long max, long *out) {
  double v;
  if (g2g_parse_number(s, n, &v) || v < 0 || v > (double)max || v != (double)(long)v) return -1;
  *out = (long)v;
  return 0;
}

typedef struct {
  const char *file;
  g2g_diag *d;
  long nodes_declared, elems_declared;
  size_t nodes_line, elems_line;
  adams_id *ids;
  size_t nids;
  adams_elem *elems;
  size_t nelems, cap_elems;
} adams_reader;

static int add_elem(adams_reader *r, const adams_elem *e) {
  if (r->nelems == r->cap_elems) {
    size_t cap = r->cap_elems ? 2 * r->cap_elems : 256;
    adams_elem *q = realloc(r->elems, cap * sizeof *q);
    if (!q) return -1;
    r->elems = q;
    r->cap_elems = cap;
  }
  r->elems[r->nelems++] = *e;
  return 0;
}

/* The value of KEY = value with quotes and a trailing '$' comment removed. */
static void key_value(const char *s, size_t n, const char **key, size_t *kn, const char **val,
                      size_t *vn) {
  const char *eq = memchr(s, '=', n);
  size_t a = (size_t)(eq - s);
  while (a && is_blank(s[a - 1])) a--;
  *key = s;
  *kn = a;
  const char *v = eq + 1, *e = s + n;
  while (v < e && is_blank(*v)) v++;
  if (v < e && *v == '\'') {
    v++;
    const char *close = memchr(v, '\'', (size_t)(e - v));
    e = close ? close : e;
  } else {
    const char *dollar = memchr(v, '$', (size_t)(e - v));
    if (dollar) e = dollar;
    while (e > v && is_blank(e[-1])) e--;
  }
  *val = v;
  *vn = (size_t)(e - v);
}

static int length_unit(const char *v, size_t n, double *scale) {
  static const struct {
    const char *name;
    double scale;
  } units[] = {{"meter", 1},    {"metre", 1},      {"m", 1},         {"mm", 1e-3},
               {"millimeter", 1e-3}, {"cm", 1e-2}, {"centimeter", 1e-2}, {"km", 1e3},
               {"kilometer", 1e3}, {"foot", 0.3048}, {"feet", 0.3048}, {"ft", 0.3048},
               {"inch", 0.0254}, {"in", 0.0254}};
  for (size_t k = 0; k < sizeof units / sizeof units[0]; k++)
    if (g2g_token_is(v, n, units[k].name)) {
      *scale = units[k].scale;
      return 0;
    }
  return -1;
}

static int finish(adams_reader *r, g2g_mesh *out, size_t base, double scale, const double off[3],
                  size_t last_line) {
  g2g_diag *d = r->d;
  if (r->nodes_declared < 0)
    return g2g_fail(d, "%s:%zu: [NODES]: no NUMBER_OF_NODES (is this a 3D road?)", r->file,
                    last_line);
  if (r->elems_declared < 0)
    return g2g_fail(d, "%s:%zu: [ELEMENTS]: no NUMBER_OF_ELEMENTS", r->file, last_line);
  if ((long)r->nids != r->nodes_declared)
    return g2g_fail(d, "%s:%zu: [NODES]: NUMBER_OF_NODES = %ld but %zu node lines follow", r->file,
                    r->nodes_line, r->nodes_declared, r->nids);
  if ((long)r->nelems != r->elems_declared)
    return g2g_fail(d, "%s:%zu: [ELEMENTS]: NUMBER_OF_ELEMENTS = %ld but %zu element lines follow",
                    r->file, r->elems_line, r->elems_declared, r->nelems);
  if (r->nelems == 0) return g2g_fail(d, "%s:%zu: [ELEMENTS]: no triangles", r->file, r->elems_line);
  if (r->nids == 0) return g2g_fail(d, "%s:%zu: [NODES]: no nodes", r->file, r->nodes_line);
  /* Points were appended from base on; scale and offset them now that
   * [UNITS] and [OFFSET] (which may come anywhere) are known. */
  for (size_t k = base; k < out->npts; k++) {
    g2g_point *p = &out->pts[k];
    p->x = (p->x + off[0]) * scale;
    p->y = (p->y + off[1]) * scale;
    p->z = (p->z + off[2]) * scale;
  }
  qsort(r->ids, r->nids, sizeof *r->ids, cmp_id);
  for (size_t k = 1; k < r->nids; k++)
    if (r->ids[k].id == r->ids[k - 1].id) {
      size_t a = r->ids[k - 1].line, b = r->ids[k].line;
      return g2g_fail(d, "%s:%zu: [NODES]: node id %ld given twice (first at line %zu)", r->file,
                      a > b ? a : b, r->ids[k].id, a < b ? a : b);
    }
  for (size_t k = 0; k < r->nelems; k++) {
    const adams_elem *e = &r->elems[k];
    uint32_t v[3];
    for (int c = 0; c < 3; c++) {
      adams_id key = {(long)e->id[c], 0, 0};
      const adams_id *hit = bsearch(&key, r->ids, r->nids, sizeof *r->ids, cmp_id);
      if (!hit)
        return g2g_fail(d, "%s:%zu: [ELEMENTS]: node_%d: node %ld is not among the [NODES]",
                        r->file, e->line, c + 1, (long)e->id[c]);
      v[c] = hit->index;
    }
    if (g2g_mesh_add_tri(out, v[0], v[1], v[2], e->mu))
      return g2g_fail(d, "%s:%zu: out of memory", r->file, e->line);
  }
  return 0;
}

int g2g_read_adams(const char *name, const char *data, size_t len, g2g_mesh *out, g2g_diag *d) {
  adams_reader r;
  memset(&r, 0, sizeof r);
  r.file = name;
  r.d = d;
  r.nodes_declared = r.elems_declared = -1;
  size_t base = out->npts, cap_ids = 0;
  double scale = 1, off[3] = {0, 0, 0};
  int sec = SEC_OTHER, method_3d = 0, method_seen = 0;
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0;
  char q[64];
  int rc = -1;
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    while (n && is_blank(*s)) s++, n--;
    while (n && is_blank(s[n - 1])) n--;
    if (!n || *s == '$' || *s == '{' || *s == '\'' || *s == '(') continue;
    if (*s == '[') {
      const char *close = memchr(s, ']', n);
      if (!close) {
        g2g_fail(d, "%s:%zu: section header %s has no ']'", name, line, g2g_quote(q, sizeof q, s, n));
        goto done;
      }
      const char *sn = s + 1;
      size_t sl = (size_t)(close - sn);
      sec = g2g_token_is(sn, sl, "MODEL")      ? SEC_MODEL
            : g2g_token_is(sn, sl, "UNITS")    ? SEC_UNITS
            : g2g_token_is(sn, sl, "OFFSET")   ? SEC_OFFSET
            : g2g_token_is(sn, sl, "NODES")    ? SEC_NODES
            : g2g_token_is(sn, sl, "ELEMENTS") ? SEC_ELEMENTS
                                               : SEC_OTHER;
      continue;
    }
    if (memchr(s, '=', n)) {
      const char *k, *v;
      size_t kn, vn;
      key_value(s, n, &k, &kn, &v, &vn);
      if (sec == SEC_MODEL && g2g_token_is(k, kn, "METHOD")) {
        method_seen = 1;
        method_3d = g2g_token_is(v, vn, "3D");
        if (!method_3d) {
          g2g_fail(d, "%s:%zu: [MODEL] METHOD: %s is not '3D' (only 3D roads have triangles)", name,
                   line, g2g_quote(q, sizeof q, v, vn));
          goto done;
        }
      } else if (sec == SEC_UNITS && g2g_token_is(k, kn, "LENGTH")) {
        if (length_unit(v, vn, &scale)) {
          g2g_fail(d, "%s:%zu: [UNITS] LENGTH: %s is not a length unit (meter, mm, cm, km, foot, inch)",
                   name, line, g2g_quote(q, sizeof q, v, vn));
          goto done;
        }
      } else if (sec == SEC_OFFSET && kn == 1 && strchr("XYZxyz", *k)) {
        int axis = (*k | 0x20) - 'x';
        if (g2g_parse_number(v, vn, &off[axis])) {
          g2g_fail(d, "%s:%zu: [OFFSET] %c: %s is not a number", name, line, *k,
                   g2g_quote(q, sizeof q, v, vn));
          goto done;
        }
      } else if (sec == SEC_NODES && g2g_token_is(k, kn, "NUMBER_OF_NODES")) {
        if (r.nodes_declared >= 0 || parse_count(v, vn, (long)UINT32_MAX - 1, &r.nodes_declared)) {
          g2g_fail(d, "%s:%zu: [NODES] NUMBER_OF_NODES: %s", name, line,
                   r.nodes_declared >= 0 ? "given twice" : "not a count of nodes");
          goto done;
        }
        r.nodes_line = line;
      } else if (sec == SEC_ELEMENTS && g2g_token_is(k, kn, "NUMBER_OF_ELEMENTS")) {
        if (r.elems_declared >= 0 || parse_count(v, vn, (long)UINT32_MAX - 1, &r.elems_declared)) {
          g2g_fail(d, "%s:%zu: [ELEMENTS] NUMBER_OF_ELEMENTS: %s", name, line,
                   r.elems_declared >= 0 ? "given twice" : "not a count of elements");
          goto done;
        }
        r.elems_line = line;
      }
      continue;
    }
    if (sec != SEC_NODES && sec != SEC_ELEMENTS) continue; /* other vendors' tables */
    const char *tok[6];
    size_t tn[6];
    int nt = fields(s, n, tok, tn, 5);
    if (sec == SEC_NODES) {
      if (r.nodes_declared < 0) {
        g2g_fail(d, "%s:%zu: [NODES]: node line before NUMBER_OF_NODES", name, line);
        goto done;
      }
      if (nt != 4) {
        g2g_fail(d, "%s:%zu: [NODES]: expected 4 columns (id x y z), found %d", name, line, nt);
        goto done;
      }
      if ((long)r.nids >= r.nodes_declared) {
        g2g_fail(d, "%s:%zu: [NODES]: more node lines than NUMBER_OF_NODES = %ld", name, line,
                 r.nodes_declared);
        goto done;
      }
      long id;
      if (parse_count(tok[0], tn[0], 0x7fffffffL, &id)) {
        g2g_fail(d, "%s:%zu: [NODES] node: %s is not a node id (an integer >= 0)", name, line,
                 g2g_quote(q, sizeof q, tok[0], tn[0]));
        goto done;
      }
      double xyz[3];
      static const char *axis[3] = {"x_value", "y_value", "z_value"};
      for (int c = 0; c < 3; c++)
        if (g2g_parse_number(tok[c + 1], tn[c + 1], &xyz[c])) {
          g2g_fail(d, "%s:%zu: [NODES] %s: %s is not a number", name, line, axis[c],
                   g2g_quote(q, sizeof q, tok[c + 1], tn[c + 1]));
          goto done;
        }
      if (r.nids == cap_ids) {
        size_t cap = cap_ids ? 2 * cap_ids : 256;
        adams_id *qi = realloc(r.ids, cap * sizeof *qi);
        if (!qi) {
          g2g_fail(d, "%s:%zu: out of memory", name, line);
          goto done;
        }
        r.ids = qi;
        cap_ids = cap;
      }
      r.ids[r.nids].id = id;
      r.ids[r.nids].index = (uint32_t)out->npts;
      r.ids[r.nids].line = line;
      r.nids++;
      if (g2g_check_point(d, name, line, xyz[0], xyz[1], xyz[2], -1)) goto done;
      if (g2g_mesh_add_point(out, xyz[0], xyz[1], xyz[2], -1)) {
        g2g_fail(d, "%s:%zu: out of memory", name, line);
        goto done;
      }
    } else {
      if (r.elems_declared < 0) {
        g2g_fail(d, "%s:%zu: [ELEMENTS]: element line before NUMBER_OF_ELEMENTS", name, line);
        goto done;
      }
      if (nt != 3 && nt != 4) {
        g2g_fail(d, "%s:%zu: [ELEMENTS]: expected 3 or 4 columns (node_1 node_2 node_3 [mu]), found %d",
                 name, line, nt);
        goto done;
      }
      if ((long)r.nelems >= r.elems_declared) {
        g2g_fail(d, "%s:%zu: [ELEMENTS]: more element lines than NUMBER_OF_ELEMENTS = %ld", name,
                 line, r.elems_declared);
        goto done;
      }
      adams_elem e;
      e.line = line;
      e.mu = -1;
      for (int c = 0; c < 3; c++) {
        long id;
        if (parse_count(tok[c], tn[c], 0x7fffffffL, &id)) {
          g2g_fail(d, "%s:%zu: [ELEMENTS] node_%d: %s is not a node id", name, line, c + 1,
                   g2g_quote(q, sizeof q, tok[c], tn[c]));
          goto done;
        }
        e.id[c] = (uint32_t)id;
      }
      if (e.id[0] == e.id[1] || e.id[1] == e.id[2] || e.id[0] == e.id[2]) {
        g2g_fail(d, "%s:%zu: [ELEMENTS]: a triangle uses one node twice", name, line);
        goto done;
      }
      if (nt == 4 && (g2g_parse_number(tok[3], tn[3], &e.mu) || e.mu < 0)) {
        g2g_fail(d, "%s:%zu: [ELEMENTS] mu: %s is not a friction value (a number >= 0)", name, line,
                 g2g_quote(q, sizeof q, tok[3], tn[3]));
        goto done;
      }
      if (nt == 4 && g2g_check_mu(d, name, line, e.mu)) goto done;
      if (add_elem(&r, &e)) {
        g2g_fail(d, "%s:%zu: out of memory", name, line);
        goto done;
      }
    }
  }
  if (!method_seen) {
    g2g_fail(d, "%s:%zu: [MODEL]: no METHOD = '3D' (is this an ADAMS road file?)", name,
             line ? line : 1);
    goto done;
  }
  rc = finish(&r, out, base, scale, off, line ? line : 1);
done:
  free(r.ids);
  free(r.elems);
  return rc;
}
