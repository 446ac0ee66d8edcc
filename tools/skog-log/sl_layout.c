/* A channel's columns over all its messages (sl_layout in sl_cmd.h). */
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

sl_layout *sl_layout_new(const sl_type *t) {
  sl_layout *l = calloc(1, sizeof *l);
  size_t n = t->nfields ? (size_t)t->nfields : 1;
  if (!l) return NULL;
  l->type = t;
  l->count = calloc(n, sizeof *l->count);
  l->offset = calloc(n, sizeof *l->offset);
  l->inner = malloc(n * SL_MAX_DIMS * sizeof *l->inner);
  if (!l->count || !l->offset || !l->inner) {
    sl_layout_free(l);
    return NULL;
  }
  for (size_t i = 0; i < n * SL_MAX_DIMS; i++) l->inner[i] = -1;
  return l;
}

void sl_layout_free(sl_layout *l) {
  if (!l) return;
  free(l->count);
  free(l->offset);
  free(l->inner);
  free(l);
}

static int64_t dim(const sl_field *f, int d, const sl_shape *s) {
  return f->dim_field[d] >= 0 ? s->ival[f->dim_field[d]] : f->dim_size[d];
}

int sl_layout_fits(const sl_layout *l, const sl_shape *s) {
  const sl_type *t = l->type;
  for (int i = 0; i < t->nfields; i++) {
    const sl_field *f = &t->fields[i];
    if (f->ndim < 2 || s->count[i] == 0) continue;
    for (int d = 1; d < f->ndim; d++) {
      int64_t have = l->inner[i * SL_MAX_DIMS + d];
      if (have >= 0 && have != dim(f, d, s)) return 0;
    }
  }
  return 1;
}

int sl_layout_takes(const sl_layout *l, const uint8_t *data, size_t len, sl_shape *shape) {
  char why[128];
  return sl_walk(l->type, data, len, shape, NULL, NULL, why, sizeof why) == 0 && sl_layout_fits(l, shape);
}

void sl_layout_add(sl_layout *l, const sl_shape *s) {
  if (!sl_layout_fits(l, s)) {
    l->misfit++;
    return;
  }
  const sl_type *t = l->type;
  for (int i = 0; i < t->nfields; i++) {
    const sl_field *f = &t->fields[i];
    if (s->count[i] > l->count[i]) l->count[i] = s->count[i];
    if (s->count[i] > 0)
      for (int d = 1; d < f->ndim; d++) l->inner[i * SL_MAX_DIMS + d] = dim(f, d, s);
  }
  l->fit++;
}

void sl_layout_finish(sl_layout *l) {
  uint64_t at = 0;
  for (int i = 0; i < l->type->nfields; i++) {
    l->offset[i] = at;
    at += l->count[i];
  }
  l->ncolumns = at;
}

int sl_layout_field(const sl_layout *l, uint64_t column) {
  if (column >= l->ncolumns) return -1;
  /* Offsets grow with the field index: the last field starting at or
   * before the column holds it (an empty field shares the next one's offset). */
  int lo = 0, hi = l->type->nfields - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (l->offset[mid] <= column) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

int sl_layout_name(const sl_layout *l, uint64_t column, char *buf, size_t n) {
  int i = sl_layout_field(l, column);
  if (i < 0) return -1;
  const sl_field *f = &l->type->fields[i];
  uint64_t k = column - l->offset[i];
  /* Dimensions: the inner ones as seen, the first whatever makes up the count. */
  uint64_t dims[SL_MAX_DIMS], inner = 1;
  for (int d = 1; d < f->ndim; d++) {
    int64_t v = l->inner[i * SL_MAX_DIMS + d];
    dims[d] = v > 0 ? (uint64_t)v : 1;
    inner *= dims[d];
  }
  if (f->ndim > 0) dims[0] = l->count[i] / inner;
  uint64_t idx[SL_MAX_DIMS];
  for (int d = f->ndim - 1; d >= 0; d--) { /* row-major: the last index runs fastest */
    idx[d] = dims[d] ? k % dims[d] : 0;
    k = dims[d] ? k / dims[d] : 0;
  }
  /* By hand, not snprintf: a name per column is most of csv's header and
   * of stats' table. */
  if (n == 0) return 0;
  size_t used = 0;
  for (const char *c = f->name; *c && used + 1 < n; c++) buf[used++] = *c;
  for (int d = 0; d < f->ndim; d++) {
    char digits[24];
    int nd = 0;
    uint64_t v = idx[d];
    do digits[nd++] = (char)('0' + v % 10), v /= 10;
    while (v);
    if (used + 1 < n) buf[used++] = '[';
    while (nd > 0 && used + 1 < n) buf[used++] = digits[--nd];
    if (used + 1 < n) buf[used++] = ']';
  }
  buf[used] = '\0';
  return 0;
}
