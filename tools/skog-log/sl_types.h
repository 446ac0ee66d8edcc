/* The LCM types skog-log can decode, and a bounded decoder for them.
 *
 * The schema of each type (field names, primitive types, array dimensions
 * and which integer field holds each variable dimension) comes from
 * lcm-gen's own --c-typeinfo functions through the registry of
 * lcmtypes/skog_lcmtypes.h, so it cannot disagree with the generated code;
 * the fingerprint is lcm-gen's too.
 *
 * The decoder does not use lcm-gen's decode, which allocates whatever array
 * length a message claims: sl_walk checks every length against the bytes
 * that are left before it reads, allocates nothing, and hands each value to
 * a visitor. A message is either wholly valid (every byte accounted for) or
 * rejected with a reason. */
#ifndef SKOG_LOG_SL_TYPES_H
#define SKOG_LOG_SL_TYPES_H

#include <stddef.h>
#include <stdint.h>

#define SL_MAX_FIELDS 256
#define SL_MAX_DIMS 8

typedef enum {
  SL_INT8, SL_INT16, SL_INT32, SL_INT64, SL_BYTE, SL_BOOL, SL_FLOAT, SL_DOUBLE, SL_STRING
} sl_prim;

typedef struct {
  const char *name;
  sl_prim prim;
  int ndim;
  int32_t dim_size[SL_MAX_DIMS]; /* constant dimensions */
  int dim_field[SL_MAX_DIMS];    /* the field holding a variable dimension, or -1 */
} sl_field;

typedef struct {
  const char *name;              /* "skog.tyre_forces_t" */
  int64_t fingerprint;
  int decodable;                 /* 0: a field the walker does not know (a nested type) */
  int nfields;
  sl_field *fields;
  int utime_field;               /* a scalar int64 "utime", or -1 */
  int distance_field;            /* a scalar double "distance", or -1 */
} sl_type;

typedef struct {
  sl_type *types;
  size_t ntypes;
} sl_registry;

/* Builds the registry from lcmtypes/ (skog_lcmtypes[]). 0, or -1 (out of memory). */
int sl_registry_init(sl_registry *reg);
void sl_registry_free(sl_registry *reg);
const sl_type *sl_registry_find(const sl_registry *reg, int64_t fingerprint);
const sl_type *sl_registry_find_name(const sl_registry *reg, const char *name);

/* One decoded value. Strings point into the message (len bytes, no NUL). */
typedef struct {
  sl_prim prim;
  int64_t i;      /* integer types and bool */
  double d;       /* float and double */
  const char *s;
  size_t len;
} sl_value;

/* A number's value as a double (integers and bools converted). */
static inline double sl_value_number(const sl_value *v) {
  return (v->prim == SL_FLOAT || v->prim == SL_DOUBLE) ? v->d : (double)v->i;
}

/* The shape of one message: how many values each field holds, the value
 * of each integer scalar (the dimensions, utime), and the column count. */
typedef struct {
  uint64_t count[SL_MAX_FIELDS];
  int64_t ival[SL_MAX_FIELDS];
  double dval[SL_MAX_FIELDS];    /* scalar doubles (distance) */
  uint64_t ncolumns;
} sl_shape;

/* Called for every value in order; column counts from 0 across the
 * message. Non-zero stops the walk and is returned. */
typedef int (*sl_visit_fn)(void *user, uint64_t column, const sl_field *field,
                           const sl_value *value);

/* Decodes data (the whole LCM message, fingerprint first) as type t,
 * calling visit (may be NULL) for each value, and fills shape (may be
 * NULL). 0 for a valid message; -1 with why filled for a bad one (a
 * visitor's non-zero is returned as it is). Never reads outside data. */
int sl_walk(const sl_type *t, const uint8_t *data, size_t len, sl_shape *shape,
            sl_visit_fn visit, void *user, char *why, size_t nwhy);

/* The name of a column of a message of this shape: "fz[3]", "position[0]",
 * "utime". 0, or -1 when column is out of range. */
int sl_column_name(const sl_type *t, const sl_shape *s, uint64_t column, char *buf, size_t n);
/* The field a column belongs to, or -1. */
int sl_column_field(const sl_type *t, const sl_shape *s, uint64_t column);

#endif
