/* The soil object (soil.h): create over a grid terrain, free, reset, the
 * per-tyre records and the statistics. The state itself is in
 * soil_tiles.c, the law of a node in soil_node.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "soil_internal.h"

int skog_soil_create(const skog_terrain *base, const skog_soil_params *params, skog_soil **out,
                     skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!base || !params) return sk_fail(err, SKOG_EINVAL, "soil: base terrain or parameters NULL");
  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(base, &g) != SKOG_OK)
    return sk_fail(err, SKOG_EUNSUPPORTED,
                   "soil: the base terrain must be a grid (its nodes carry the soil's state)");
  /* every parameter again, for sets filled by code rather than by a file */
  const double *v = (const double *)(const void *)params;
  for (size_t k = 0; k < sizeof *params / sizeof(double); k++)
    if (!isfinite(v[k])) return sk_fail(err, SKOG_EINVAL, "soil parameter %zu is not finite", k);
  if (!(params->n > 0 && params->k_unload > 0 && params->depth > 0 && params->shear_k > 0 &&
        params->k_c >= 0 && params->k_phi >= 0 && params->k_c + params->k_phi > 0))
    return sk_fail(err, SKOG_ERANGE, "soil: N, K_UNLOAD, DEPTH, SHEAR_K must be > 0, KC + KPHI > 0");
  skog_soil *s = calloc(1, sizeof *s);
  if (!s) return sk_fail(err, SKOG_ENOMEM, "out of memory for a soil");
  s->p = *params;
  s->base = base;
  s->nx = g.nx, s->ny = g.ny;
  s->x0 = g.x0, s->y0 = g.y0, s->dx = g.dx, s->dy = g.dy;
  *out = s;
  return SKOG_OK;
}

void skog_soil_reset(skog_soil *s) {
  if (!s) return;
  sk_soil_tiles_clear(&s->tiles);
  for (size_t k = 0; k < s->nrec; k++) free(s->rec[k].load);
  free(s->rec);
  s->rec = NULL;
  s->nrec = s->rec_cap = 0;
  s->work = 0;
  s->rut_max = 0;
  s->resets++;
}

void sk_soil_set_reference(skog_soil *s, int on) {
  if (s) s->reference = on != 0;
}

void skog_soil_free(skog_soil *s) {
  if (!s) return;
  skog_soil_reset(s);
  free(s);
}

const sk_soil_record *sk_soil_record_find(const skog_soil *s, const void *tyre) {
  for (size_t k = 0; k < s->nrec; k++)
    if (s->rec[k].tyre == tyre) return &s->rec[k];
  return NULL;
}

sk_soil_record *sk_soil_record_of(skog_soil *s, const void *tyre) {
  sk_soil_record *r = (sk_soil_record *)sk_soil_record_find(s, tyre);
  if (r) return r;
  if (s->nrec == s->rec_cap) {
    size_t cap = s->rec_cap ? 2 * s->rec_cap : 8;
    sk_soil_record *bigger = realloc(s->rec, cap * sizeof *bigger);
    if (!bigger) return NULL;
    s->rec = bigger, s->rec_cap = cap;
  }
  r = &s->rec[s->nrec++];
  memset(r, 0, sizeof *r);
  r->tyre = tyre;
  r->info.struct_size = sizeof r->info;
  return r;
}

int skog_soil_tyre_info_get(const skog_soil *s, const skog_tyre *tyre, skog_soil_tyre_info *info) {
  if (!s || !info || info->struct_size < sizeof(size_t)) return SKOG_EINVAL;
  size_t size = info->struct_size;
  skog_soil_tyre_info i = SKOG_SOIL_TYRE_INFO_INIT;
  const sk_soil_record *r = sk_soil_record_find(s, tyre);
  if (r) i = r->info;
  memcpy(info, &i, size < sizeof i ? size : sizeof i);
  info->struct_size = size;
  return r ? SKOG_OK : SKOG_EKEY;
}

int skog_soil_stats_get(const skog_soil *s, skog_soil_stats *stats) {
  if (!s || !stats || stats->struct_size < sizeof(size_t)) return SKOG_EINVAL;
  size_t size = stats->struct_size;
  skog_soil_stats st = SKOG_SOIL_STATS_INIT;
  st.nodes_touched = s->tiles.touched;
  st.state_bytes = sk_soil_tiles_bytes(&s->tiles);
  st.rut_depth_max = s->rut_max;
  st.compaction_work = s->work;
  memcpy(stats, &st, size < sizeof st ? size : sizeof st);
  stats->struct_size = size;
  return SKOG_OK;
}

int sk_soil_record_loads(sk_soil_record *rec, const sk_soil_press *load, size_t n, int append) {
  if (!append) rec->nload = 0;
  if (rec->nload + n > rec->load_cap) {
    size_t cap = rec->load_cap ? 2 * rec->load_cap : 256;
    while (cap < rec->nload + n) cap *= 2;
    sk_soil_load *l = realloc(rec->load, cap * sizeof *l);
    if (!l) return SKOG_ENOMEM;
    rec->load = l, rec->load_cap = cap;
  }
  for (size_t k = 0; k < n; k++) rec->load[rec->nload++] = (sk_soil_load){load[k].i, load[k].j, load[k].z};
  return SKOG_OK;
}
