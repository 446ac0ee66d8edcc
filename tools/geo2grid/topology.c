/* Triangle connectivity: counter-clockwise triangles with plan area, the
 * triangles around each vertex (compressed rows), and each triangle's
 * neighbour across each edge (found among the triangles of the edge's
 * first vertex, so linear in the mesh size: beside each triangle of a
 * vertex's row is the vertex that follows it there, so that the search
 * reads one short array, not the triangles). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_interp.h"

void g2g_topology_free(g2g_topology *t) {
  free(t->tri);
  free(t->tri_mu);
  free(t->nbr);
  free(t->vt_start);
  free(t->vt_list);
  free(t->linear);
  memset(t, 0, sizeof *t);
}

int g2g_topology_build(const g2g_mesh *m, g2g_topology *t, g2g_diag *d) {
  memset(t, 0, sizeof *t);
  size_t nt = m->ntri, nv = m->npts;
  if (nt > INT32_MAX) return g2g_fail(d, "%zu triangles are too many", nt);
  t->nverts = nv;
  t->tri = malloc((nt ? nt : 1) * sizeof *t->tri);
  t->tri_mu = malloc((nt ? nt : 1) * sizeof *t->tri_mu);
  t->vt_start = calloc(nv + 1, sizeof *t->vt_start);
  if (!t->tri || !t->tri_mu || !t->vt_start) goto oom;
  size_t k = 0;
  for (size_t i = 0; i < nt; i++) {
    uint32_t a = m->tri[i][0], b = m->tri[i][1], c = m->tri[i][2];
    if (a >= nv || b >= nv || c >= nv || a == b || b == c || a == c) {
      t->dropped++;
      continue;
    }
    const g2g_point *pa = &m->pts[a], *pb = &m->pts[b], *pc = &m->pts[c];
    double ux = pb->x - pa->x, uy = pb->y - pa->y, vx = pc->x - pa->x, vy = pc->y - pa->y;
    double area2 = ux * vy - uy * vx;
    double scale = fabs(ux) + fabs(uy) + fabs(vx) + fabs(vy);
    if (!(fabs(area2) > 1e-12 * scale * scale)) { /* vertical or degenerate */
      t->dropped++;
      continue;
    }
    if (area2 < 0) {
      uint32_t s = b;
      b = c;
      c = s;
    }
    t->tri[k][0] = a;
    t->tri[k][1] = b;
    t->tri[k][2] = c;
    t->tri_mu[k] = m->tri_mu ? m->tri_mu[i] : -1;
    k++;
  }
  t->ntri = nt = k;
  t->nbr = malloc((nt ? nt : 1) * sizeof *t->nbr);
  t->vt_list = malloc((nt ? 3 * nt : 1) * sizeof *t->vt_list);
  if (!t->nbr || !t->vt_list) goto oom;
  for (size_t i = 0; i < nt; i++)
    for (int c = 0; c < 3; c++) t->vt_start[t->tri[i][c] + 1]++;
  for (size_t v = 0; v < nv; v++) t->vt_start[v + 1] += t->vt_start[v];
  /* after[s]: the vertex after v in triangle vt_list[s] (s in v's row). */
  uint32_t *after = malloc((nt ? 3 * nt : 1) * sizeof *after);
  size_t *fill = malloc((nv ? nv : 1) * sizeof *fill);
  if (!after || !fill) {
    free(after);
    free(fill);
    goto oom;
  }
  memcpy(fill, t->vt_start, nv * sizeof *fill);
  for (size_t i = 0; i < nt; i++)
    for (int c = 0; c < 3; c++) {
      size_t s = fill[t->tri[i][c]]++;
      t->vt_list[s] = (uint32_t)i;
      after[s] = t->tri[i][c == 2 ? 0 : c + 1];
    }
  free(fill);
  for (size_t i = 0; i < nt; i++) {
    for (int c = 0; c < 3; c++) {
      /* The edge opposite vertex c runs p -> q in this triangle; its
       * neighbour (counter-clockwise too) has it as q -> p: the first
       * other triangle of q's row where p follows q. */
      uint32_t p = t->tri[i][(c + 1) % 3], q = t->tri[i][(c + 2) % 3];
      int32_t found = -1;
      for (size_t s = t->vt_start[q]; s < t->vt_start[q + 1]; s++)
        if (after[s] == p && t->vt_list[s] != i) {
          found = (int32_t)t->vt_list[s];
          break;
        }
      t->nbr[i][c] = found;
    }
  }
  free(after);
  return 0;
oom:
  g2g_topology_free(t);
  return g2g_fail(d, "out of memory for the triangle connectivity");
}
