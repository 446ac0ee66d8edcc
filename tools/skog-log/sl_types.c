/* The type registry and the bounded decoder of sl_types.h. */
#include "sl_types.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "skog_lcmtypes.h"
#include "sl_log.h"

static int prim_of(lcm_field_type_t t, sl_prim *p) {
  switch (t) {
  case LCM_FIELD_INT8_T: *p = SL_INT8; return 0;
  case LCM_FIELD_INT16_T: *p = SL_INT16; return 0;
  case LCM_FIELD_INT32_T: *p = SL_INT32; return 0;
  case LCM_FIELD_INT64_T: *p = SL_INT64; return 0;
  case LCM_FIELD_BYTE: *p = SL_BYTE; return 0;
  case LCM_FIELD_BOOLEAN: *p = SL_BOOL; return 0;
  case LCM_FIELD_FLOAT: *p = SL_FLOAT; return 0;
  case LCM_FIELD_DOUBLE: *p = SL_DOUBLE; return 0;
  case LCM_FIELD_STRING: *p = SL_STRING; return 0;
  default: return -1; /* LCM_FIELD_USER_TYPE: nested types are not walked */
  }
}

static int is_int(sl_prim p) { return p == SL_INT8 || p == SL_INT16 || p == SL_INT32 || p == SL_INT64; }

/* Bytes of one encoded value; a string is at least its length and a NUL. */
static size_t min_size(sl_prim p) {
  switch (p) {
  case SL_INT8: case SL_BYTE: case SL_BOOL: return 1;
  case SL_INT16: return 2;
  case SL_INT32: case SL_FLOAT: return 4;
  case SL_INT64: case SL_DOUBLE: return 8;
  case SL_STRING: return 5;
  }
  return 1;
}

/* Writes v into an integer scalar of the lcm-gen struct. */
static void poke_int(void *data, sl_prim p, int v) {
  switch (p) {
  case SL_INT8: { int8_t x = (int8_t)v; memcpy(data, &x, sizeof x); break; }
  case SL_INT16: { int16_t x = (int16_t)v; memcpy(data, &x, sizeof x); break; }
  case SL_INT32: { int32_t x = v; memcpy(data, &x, sizeof x); break; }
  case SL_INT64: { int64_t x = v; memcpy(data, &x, sizeof x); break; }
  default: break;
  }
}

/* One type's schema from lcm-gen's typeinfo. lcm-gen reports a variable
 * dimension by its current value, not by the field that holds it, so each
 * integer scalar of a scratch message is set to its own index + 1 first:
 * the value a dimension then reports names its field. */
static int load_type(const skog_lcmtype *e, sl_type *t) {
  memset(t, 0, sizeof *t);
  t->name = e->name;
  t->fingerprint = e->fingerprint();
  t->utime_field = t->distance_field = -1;
  int n = e->num_fields();
  if (n < 0 || n > SL_MAX_FIELDS) return 0; /* listed, not decodable */
  void *scratch = calloc(1, e->struct_size());
  t->fields = calloc((size_t)(n ? n : 1), sizeof *t->fields);
  if (!scratch || !t->fields) {
    free(scratch);
    return -1;
  }
  t->nfields = n;
  t->decodable = 1;
  for (int i = 0; i < n; i++) {
    lcm_field_t f;
    memset(&f, 0, sizeof f);
    sl_field *sf = &t->fields[i];
    if (e->get_field(scratch, i, &f) != 0 || prim_of(f.type, &sf->prim) != 0 || f.num_dim < 0 ||
        f.num_dim > SL_MAX_DIMS) {
      t->decodable = 0;
      continue;
    }
    sf->name = f.name;
    sf->ndim = f.num_dim;
    if (f.num_dim == 0 && is_int(sf->prim) && (sf->prim != SL_INT8 || i + 1 <= INT8_MAX))
      poke_int(f.data, sf->prim, i + 1);
  }
  for (int i = 0; i < n && t->decodable; i++) {
    lcm_field_t f;
    memset(&f, 0, sizeof f);
    sl_field *sf = &t->fields[i];
    e->get_field(scratch, i, &f);
    for (int d = 0; d < sf->ndim; d++) {
      sf->dim_field[d] = -1;
      sf->dim_size[d] = f.dim_size[d];
      if (f.dim_is_variable[d]) {
        int k = f.dim_size[d] - 1;
        if (k < 0 || k >= i || t->fields[k].ndim != 0 || !is_int(t->fields[k].prim))
          t->decodable = 0;
        sf->dim_field[d] = k;
        sf->dim_size[d] = 0;
      } else if (f.dim_size[d] < 0) {
        t->decodable = 0;
      }
    }
    if (sf->ndim == 0 && sf->prim == SL_INT64 && strcmp(sf->name, "utime") == 0) t->utime_field = i;
    if (sf->ndim == 0 && sf->prim == SL_DOUBLE && strcmp(sf->name, "distance") == 0)
      t->distance_field = i;
  }
  free(scratch);
  return 0;
}

int sl_registry_init(sl_registry *reg) {
  reg->ntypes = 0;
  reg->types = calloc(skog_lcmtypes_count ? skog_lcmtypes_count : 1, sizeof *reg->types);
  if (!reg->types) return -1;
  for (size_t i = 0; i < skog_lcmtypes_count; i++) {
    if (load_type(&skog_lcmtypes[i], &reg->types[i]) != 0) {
      sl_registry_free(reg);
      return -1;
    }
    reg->ntypes = i + 1;
  }
  return 0;
}

void sl_registry_free(sl_registry *reg) {
  for (size_t i = 0; i < reg->ntypes; i++) free(reg->types[i].fields);
  free(reg->types);
  reg->types = NULL;
  reg->ntypes = 0;
}

const sl_type *sl_registry_find(const sl_registry *reg, int64_t fingerprint) {
  for (size_t i = 0; i < reg->ntypes; i++)
    if (reg->types[i].fingerprint == fingerprint) return &reg->types[i];
  return NULL;
}

const sl_type *sl_registry_find_name(const sl_registry *reg, const char *name) {
  for (size_t i = 0; i < reg->ntypes; i++)
    if (strcmp(reg->types[i].name, name) == 0) return &reg->types[i];
  return NULL;
}

/* Elements of field f in a message whose integer scalars are ival; -1
 * when a dimension is negative or the elements could not fit in left
 * bytes (each takes at least min_size). */
static int64_t field_count(const sl_field *f, const int64_t *ival, size_t left) {
  uint64_t count = 1, cap = left / min_size(f->prim);
  for (int d = 0; d < f->ndim; d++) {
    int64_t dim = f->dim_field[d] >= 0 ? ival[f->dim_field[d]] : f->dim_size[d];
    if (dim < 0) return -1;
    if (dim == 0) return 0;
    if ((uint64_t)dim > cap || count > cap / (uint64_t)dim) return -2;
    count *= (uint64_t)dim;
  }
  return (int64_t)count;
}

static void read_value(sl_prim p, const uint8_t *b, sl_value *v) {
  v->prim = p;
  v->i = 0;
  v->d = 0;
  v->s = NULL;
  v->len = 0;
  switch (p) {
  case SL_INT8: case SL_BOOL: v->i = (int8_t)b[0]; break;
  case SL_BYTE: v->i = b[0]; break;
  case SL_INT16: v->i = (int16_t)(uint16_t)((unsigned)b[0] << 8 | b[1]); break;
  case SL_INT32: v->i = (int32_t)sl_be32(b); break;
  case SL_INT64: v->i = (int64_t)sl_be64(b); break;
  case SL_FLOAT: {
    uint32_t u = sl_be32(b);
    float f;
    memcpy(&f, &u, sizeof f);
    v->d = f;
    break;
  }
  case SL_DOUBLE: {
    uint64_t u = sl_be64(b);
    memcpy(&v->d, &u, sizeof v->d);
    break;
  }
  case SL_STRING: break;
  }
}

int sl_walk(const sl_type *t, const uint8_t *data, size_t len, sl_shape *shape,
            sl_visit_fn visit, void *user, char *why, size_t nwhy) {
  sl_shape local;
  if (!shape) shape = &local;
  shape->ncolumns = 0;
  if (!t->decodable) {
    snprintf(why, nwhy, "type %s has fields skog-log cannot decode", t->name);
    return -1;
  }
  if (len < 8 || (int64_t)sl_be64(data) != t->fingerprint) {
    snprintf(why, nwhy, "not a %s (fingerprint)", t->name);
    return -1;
  }
  size_t pos = 8;
  uint64_t column = 0;
  for (int i = 0; i < t->nfields; i++) {
    const sl_field *f = &t->fields[i];
    size_t left = len - pos, esize = min_size(f->prim);
    int64_t count = field_count(f, shape->ival, left);
    if (count < 0) {
      if (count == -1)
        snprintf(why, nwhy, "%s: negative array length", f->name);
      else
        snprintf(why, nwhy, "%s: array longer than the %zu bytes left", f->name, left);
      return -1;
    }
    shape->count[i] = (uint64_t)count;
    shape->ival[i] = 0;
    shape->dval[i] = 0;
    if (f->prim != SL_STRING && (uint64_t)count * esize > left) {
      snprintf(why, nwhy, "%s: %lld values need %llu bytes, %zu left", f->name, (long long)count,
               (unsigned long long)count * esize, left);
      return -1;
    }
    for (int64_t k = 0; k < count; k++) {
      sl_value v;
      if (f->prim == SL_STRING) {
        if (len - pos < 4) {
          snprintf(why, nwhy, "%s: string length cut", f->name);
          return -1;
        }
        uint32_t sl = sl_be32(data + pos);
        /* LCM writes strlen + 1 and the NUL: at least 1, and a NUL last. */
        if (sl < 1 || sl > len - pos - 4 || data[pos + 4 + sl - 1] != 0) {
          snprintf(why, nwhy, "%s: bad string length %u", f->name, (unsigned)sl);
          return -1;
        }
        read_value(SL_STRING, data + pos, &v);
        v.s = (const char *)data + pos + 4;
        v.len = sl - 1;
        pos += 4 + (size_t)sl;
      } else {
        read_value(f->prim, data + pos, &v);
        pos += esize;
      }
      if (f->ndim == 0) {
        shape->ival[i] = v.i;
        shape->dval[i] = v.d;
      }
      if (visit) {
        int rc = visit(user, column, f, &v);
        if (rc) return rc;
      }
      column++;
    }
  }
  if (pos != len) {
    snprintf(why, nwhy, "%zu bytes after the last field", len - pos);
    return -1;
  }
  shape->ncolumns = column;
  return 0;
}

static int locate(const sl_type *t, const sl_shape *s, uint64_t column, uint64_t *within) {
  for (int i = 0; i < t->nfields; i++) {
    if (column < s->count[i]) {
      *within = column;
      return i;
    }
    column -= s->count[i];
  }
  return -1;
}

int sl_column_field(const sl_type *t, const sl_shape *s, uint64_t column) {
  uint64_t w;
  return locate(t, s, column, &w);
}

int sl_column_name(const sl_type *t, const sl_shape *s, uint64_t column, char *buf, size_t n) {
  uint64_t k;
  int i = locate(t, s, column, &k);
  if (i < 0) return -1;
  const sl_field *f = &t->fields[i];
  int64_t dims[SL_MAX_DIMS];
  for (int d = 0; d < f->ndim; d++)
    dims[d] = f->dim_field[d] >= 0 ? s->ival[f->dim_field[d]] : f->dim_size[d];
  uint64_t idx[SL_MAX_DIMS];
  for (int d = f->ndim - 1; d >= 0; d--) { /* row-major: the last index runs fastest */
    idx[d] = dims[d] > 0 ? k % (uint64_t)dims[d] : 0;
    k = dims[d] > 0 ? k / (uint64_t)dims[d] : 0;
  }
  size_t used = (size_t)snprintf(buf, n, "%s", f->name);
  for (int d = 0; d < f->ndim && used < n; d++)
    used += (size_t)snprintf(buf + used, n - used, "[%llu]", (unsigned long long)idx[d]);
  return 0;
}
