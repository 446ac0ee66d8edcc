/* Measured tables (docs/formats/tables.md): CSV with a header row of column
 * names, a units row, numeric data rows whose first column increases, and
 * `#: key = value` attribute lines that say what the test was. skog-rig
 * writes them, skog-fit reads them. Plain C and libc only, so that the
 * fuzz target and the unit test can include it whole. */
#ifndef RIG_TABLE_H
#define RIG_TABLE_H

#include <stddef.h>

#include "skog/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Physical dimensions a column or attribute can carry. */
enum {
  RIG_DIM_NONE = 0,     /* dimensionless: unit '-' */
  RIG_DIM_LENGTH,       /* m */
  RIG_DIM_FORCE,        /* N */
  RIG_DIM_AREA,         /* m2 */
  RIG_DIM_PRESSURE,     /* Pa */
  RIG_DIM_TIME,         /* s */
  RIG_DIM_SPEED,        /* m/s */
  RIG_DIM_ANGLE,        /* rad */
  RIG_DIM_ANGULAR_SPEED, /* rad/s */
  RIG_DIM_MOMENT         /* N*m */
};

#define RIG_TABLE_MAX_COLUMNS 32
#define RIG_TABLE_MAX_ATTRS 32
#define RIG_TABLE_NAME_MAX 32   /* column and attribute names, with the NUL */
#define RIG_TABLE_VALUE_MAX 128 /* attribute values, with the NUL */
#define RIG_TABLE_LINE_MAX 1024 /* bytes per line, without its line end */
#define RIG_TABLE_MAX_BYTES (16u << 20)

typedef struct {
  char name[RIG_TABLE_NAME_MAX]; /* lower case */
  char unit[16];                 /* as written */
  int dim;                       /* RIG_DIM_* */
  double scale;                  /* SI value = written value * scale */
} rig_column;

typedef struct {
  char key[RIG_TABLE_NAME_MAX]; /* lower case */
  char value[RIG_TABLE_VALUE_MAX];
  int line;
} rig_attr;

typedef struct {
  char name[256]; /* the file name used in messages */
  int ncol;
  rig_column col[RIG_TABLE_MAX_COLUMNS];
  int nattr;
  rig_attr attr[RIG_TABLE_MAX_ATTRS];
  int header_line, units_line;
  size_t nrow;
  double *v; /* nrow x ncol, row major, SI */
  int *line; /* the file line of each row */
} rig_table;

/* Parses text (size bytes, need not end in NUL); name is used in messages
 * ("<memory>" when NULL). SKOG_OK and *out, or a negative code with *out
 * NULL and err->message "NAME:LINE: what is wrong". */
int rig_table_parse(const char *text, size_t size, const char *name, rig_table **out,
                    skog_error *err);
/* Reads and parses a file; messages name the path. */
int rig_table_load(const char *path, rig_table **out, skog_error *err);
void rig_table_free(rig_table *t);

static inline double rig_table_at(const rig_table *t, size_t row, int col) {
  return t->v[row * (size_t)t->ncol + (size_t)col];
}

/* The column called name, which must have dimension dim: SKOG_OK with
 * *index (-1 when absent and not required), SKOG_EKEY when required and
 * absent, SKOG_EFORMAT when its unit is of another dimension. */
int rig_table_column(const rig_table *t, const char *name, int dim, int required, int *index,
                     skog_error *err);

/* A column a reader needs of a table. */
typedef struct {
  const char *name;
  int dim;      /* RIG_DIM_* */
  int required; /* rig_table_column's */
} rig_table_want;

/* rig_table_load, then rig_table_column of each of want[0..n) in turn:
 * SKOG_OK and *out, or the first error with *out NULL. */
int rig_table_load_with(const char *path, const rig_table_want *want, size_t n, rig_table **out,
                        skog_error *err);

/* The attribute key (lower case), or NULL. */
const rig_attr *rig_table_attr(const rig_table *t, const char *key);
/* An attribute that is a number with a unit of dimension dim ("50 mm",
 * "100 kPa"; a bare number is in SI): SKOG_OK with *si (def when absent),
 * SKOG_EFORMAT naming the line when malformed. */
int rig_table_attr_quantity(const rig_table *t, const char *key, int dim, double def, double *si,
                            skog_error *err);
/* SKOG_EKEY naming the first attribute whose key is not in known
 * (NULL-terminated). */
int rig_table_check_attrs(const rig_table *t, const char *const *known, skog_error *err);

/* Unit name (case-insensitive) to dimension and SI scale: 0, or -1 when
 * unknown. */
int rig_unit_lookup(const char *unit, int *dim, double *scale);
const char *rig_dim_name(int dim); /* "length", "force", ... */
const char *rig_dim_si_unit(int dim); /* "m", "N", ... ("-" for none) */
/* The tables' numbers are tool_parse_number's (tools/shared/tool_number.h):
 * the strict decimal grammar of .tir files, whatever the locale. */

#ifdef __cplusplus
}
#endif
#endif
