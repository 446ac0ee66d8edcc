/* What a soil shows: the sinkage at a point (bilinear between the nodes)
 * and the saved grids of the deformed surface and of the rut depth. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "soil_internal.h"

/* Node (i, j)'s plastic and total sinkage: total is the deepest of the
 * tyres' last steps over it, never less than plastic. The total scans
 * every tyre's loaded nodes: only when asked (want_total). */
static void node_sinkage(const skog_soil *s, size_t i, size_t j, int want_total, double *plastic,
                         double *total) {
  const sk_soil_node *nd = sk_soil_tiles_find(&s->tiles, i, j);
  double zp = nd ? nd->z_p : 0, zt = zp;
  if (want_total && nd && nd->z_max > zp)
    for (size_t r = 0; r < s->nrec; r++)
      for (size_t k = 0; k < s->rec[r].nload; k++) {
        const sk_soil_load *l = &s->rec[r].load[k];
        if (l->i == i && l->j == j && l->z > zt) zt = l->z;
      }
  *plastic = zp;
  *total = zt;
}

int skog_soil_sinkage(const skog_soil *s, double x, double y, double *plastic, double *total) {
  if (plastic) *plastic = 0;
  if (total) *total = 0;
  if (!s || !isfinite(x) || !isfinite(y)) return SKOG_EINVAL;
  double u = (x - s->x0) / s->dx, v = (y - s->y0) / s->dy;
  if (!(u >= 0 && v >= 0 && u <= (double)(s->nx - 1) && v <= (double)(s->ny - 1)))
    return SKOG_EOUTSIDE;
  size_t i = (size_t)u, j = (size_t)v;
  if (i >= s->nx - 1) i = s->nx > 1 ? s->nx - 2 : 0;
  if (j >= s->ny - 1) j = s->ny > 1 ? s->ny - 2 : 0;
  double fu = u - (double)i, fv = v - (double)j, p = 0, t = 0;
  for (int c = 0; c < 4; c++) {
    size_t ii = i + (c & 1), jj = j + (c >> 1);
    if (ii >= s->nx || jj >= s->ny) continue;
    double w = ((c & 1) ? fu : 1 - fu) * ((c >> 1) ? fv : 1 - fv), np, nt;
    if (w == 0) continue;
    node_sinkage(s, ii, jj, total != NULL, &np, &nt);
    p += w * np, t += w * nt;
  }
  if (plastic) *plastic = p;
  if (total) *total = t;
  return SKOG_OK;
}

typedef struct {
  const skog_soil *s;
  double *z;
  int surface; /* 1: base - z_p, 0: z_p */
} fill_ctx;

static void fill_tile(void *user, const sk_soil_tile *t) {
  fill_ctx *c = user;
  for (size_t b = 0; b < SK_SOIL_TILE; b++)
    for (size_t a = 0; a < SK_SOIL_TILE; a++) {
      size_t i = t->ti * SK_SOIL_TILE + a, j = t->tj * SK_SOIL_TILE + b;
      if (i >= c->s->nx || j >= c->s->ny) continue;
      double zp = t->node[b * SK_SOIL_TILE + a].z_p;
      c->z[j * c->s->nx + i] = c->surface ? c->z[j * c->s->nx + i] - zp : zp;
    }
}

static int save_grid(const skog_soil *s, const char *path, int surface, skog_error *err) {
  sk_clear_error(err);
  if (!s || !path) return sk_fail(err, SKOG_EINVAL, "soil or path is NULL");
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(s->base, &g) != SKOG_OK)
    return sk_fail(err, SKOG_EUNSUPPORTED, "soil: base is not a grid");
  size_t n = s->nx * s->ny;
  double *z = malloc(n * sizeof *z);
  if (!z) return sk_fail(err, SKOG_ENOMEM, "%s: out of memory for %zu nodes", path, n);
  if (surface)
    memcpy(z, g.z, n * sizeof *z);
  else
    memset(z, 0, n * sizeof *z);
  fill_ctx c = {s, z, surface};
  sk_soil_tiles_each(&s->tiles, fill_tile, &c);
  skog_grid_desc d = g;
  d.z = z;
  d.dzdx = d.dzdy = NULL; /* derived from the new heights */
  d.d2zdxdy = NULL;
  skog_terrain *t = NULL;
  int rc = skog_terrain_create_grid(&d, &t, err);
  if (rc == SKOG_OK) {
    char prov[512];
    snprintf(prov, sizeof prov,
             "%s of a Skog soil (n %.6g, KC %.6g, KPHI %.6g, K_UNLOAD %.6g, DEPTH %.6g); "
             "rut depth max %.6g m; nodes touched %zu\n%s",
             surface ? "deformed surface" : "rut depth (plastic sinkage, m)", s->p.n, s->p.k_c,
             s->p.k_phi, s->p.k_unload, s->p.depth, s->rut_max, s->tiles.touched,
             skog_terrain_provenance(s->base));
    rc = skog_terrain_set_provenance(t, prov, err);
  }
  if (rc == SKOG_OK) rc = skog_terrain_save(t, path, err);
  skog_terrain_free(t);
  free(z);
  return rc;
}

int skog_soil_save(const skog_soil *s, const char *path, skog_error *err) {
  return save_grid(s, path, 1, err);
}

int skog_soil_save_rut_depth(const skog_soil *s, const char *path, skog_error *err) {
  return save_grid(s, path, 0, err);
}
