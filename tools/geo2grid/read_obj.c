/* Wavefront OBJ triangle meshes: "v x y z [w]" vertices and "f a b c ..."
 * faces (a, a/t, a/t/n or a//n; negative indices count back from the
 * last vertex). Faces of more than three vertices are fanned into
 * triangles. Normals, texture coordinates, groups and materials are
 * skipped. Up is +z unless the caller says +y (then x, -z, y become
 * easting, northing, elevation: the right-handed turn of y-up files). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "g2g_read.h"

#define OBJ_MAX_FACE 64

static int is_blank(int c) { return c == ' ' || c == '\t'; }

static const char *next_tok(const char **p, const char *e, size_t *n) {
  const char *s = *p;
  while (s < e && is_blank(*s)) s++;
  if (s >= e) return NULL;
  const char *a = s;
  while (s < e && !is_blank(*s)) s++;
  *p = s;
  *n = (size_t)(s - a);
  return a;
}

int g2g_read_obj(const char *name, const char *data, size_t len, int up_y, g2g_mesh *out,
                 g2g_diag *d) {
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0, base = out->npts, faces = 0;
  char q[64];
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    const char *hash = memchr(s, '#', n);
    if (hash) n = (size_t)(hash - s);
    const char *p = s, *e = s + n, *t;
    size_t tn;
    const char *kw = next_tok(&p, e, &tn);
    if (!kw) continue;
    if (tn == 1 && kw[0] == 'v') {
      double c[3];
      static const char *axis[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; k++) {
        t = next_tok(&p, e, &tn);
        if (!t) return g2g_fail(d, "%s:%zu: v: vertex has %d coordinates, needs 3", name, line, k);
        if (g2g_parse_number(t, tn, &c[k]))
          return g2g_fail(d, "%s:%zu: v %s: %s is not a number", name, line, axis[k],
                          g2g_quote(q, sizeof q, t, tn));
      }
      double w = 1;
      if ((t = next_tok(&p, e, &tn)) != NULL) {
        if (g2g_parse_number(t, tn, &w) || w == 0)
          return g2g_fail(d, "%s:%zu: v w: %s is not a nonzero weight", name, line,
                          g2g_quote(q, sizeof q, t, tn));
        if (next_tok(&p, e, &tn))
          return g2g_fail(d, "%s:%zu: v: more than 4 numbers", name, line);
      }
      double x = c[0] / w, y = c[1] / w, z = c[2] / w;
      if (g2g_check_point(d, name, line, x, up_y ? -z : y, up_y ? y : z, -1)) return -1;
      int rc = up_y ? g2g_mesh_add_point(out, x, -z, y, -1) : g2g_mesh_add_point(out, x, y, z, -1);
      if (rc) return g2g_fail(d, "%s:%zu: out of memory", name, line);
    } else if (tn == 1 && kw[0] == 'f') {
      uint32_t v[OBJ_MAX_FACE];
      int nv = 0;
      size_t count = out->npts - base;
      while ((t = next_tok(&p, e, &tn)) != NULL) {
        if (nv == OBJ_MAX_FACE)
          return g2g_fail(d, "%s:%zu: f: more than %d vertices in a face", name, line, OBJ_MAX_FACE);
        const char *slash = memchr(t, '/', tn);
        size_t vn = slash ? (size_t)(slash - t) : tn;
        double idx;
        if (g2g_parse_number(t, vn, &idx) || idx == 0 || fabs(idx) > 4294967295.0 || idx != floor(idx))
          return g2g_fail(d, "%s:%zu: f: %s is not a vertex index", name, line,
                          g2g_quote(q, sizeof q, t, tn));
        double k = idx > 0 ? idx - 1 : (double)count + idx;
        if (k < 0 || k >= (double)count)
          return g2g_fail(d, "%s:%zu: f: vertex %s does not exist (%zu vertices so far)", name, line,
                          g2g_quote(q, sizeof q, t, vn), count);
        v[nv++] = (uint32_t)(base + (size_t)k);
      }
      if (nv < 3)
        return g2g_fail(d, "%s:%zu: f: a face needs 3 vertices, has %d", name, line, nv);
      for (int k = 1; k + 1 < nv; k++) {
        if (v[0] == v[k] || v[k] == v[k + 1] || v[0] == v[k + 1])
          return g2g_fail(d, "%s:%zu: f: a face uses one vertex twice", name, line);
        if (g2g_mesh_add_tri(out, v[0], v[k], v[k + 1], -1))
          return g2g_fail(d, "%s:%zu: out of memory", name, line);
      }
      faces++;
    } else if ((tn == 2 && (kw[0] == 'v' && (kw[1] == 'n' || kw[1] == 't' || kw[1] == 'p'))) ||
               g2g_token_is(kw, tn, "o") || g2g_token_is(kw, tn, "g") ||
               g2g_token_is(kw, tn, "s") || g2g_token_is(kw, tn, "usemtl") ||
               g2g_token_is(kw, tn, "mtllib") || g2g_token_is(kw, tn, "l") ||
               g2g_token_is(kw, tn, "p")) {
      continue; /* not geometry of the surface */
    } else {
      return g2g_fail(d, "%s:%zu: %s is not an OBJ statement (v, f, vn, vt, o, g, s, usemtl, mtllib)",
                      name, line, g2g_quote(q, sizeof q, kw, tn));
    }
  }
  if (out->npts == base) return g2g_fail(d, "%s:%zu: no vertices (v)", name, line ? line : 1);
  if (!faces) return g2g_fail(d, "%s:%zu: no faces (f)", name, line ? line : 1);
  return 0;
}
