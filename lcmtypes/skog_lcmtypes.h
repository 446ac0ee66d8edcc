/* The table of every LCM type in lcmtypes/, generated at build time
 * ($(BUILD)/lcmtypes/c/skog_lcmtypes_registry.c) from the .lcm file names,
 * so that a new type is known to skog-log without an edit here.
 *
 * Each entry reaches lcm-gen's own functions for the type (fingerprint,
 * size and --c-typeinfo field introspection) through wrappers of one
 * signature, so that nothing calls a function through a cast pointer. */
#ifndef SKOG_LCMTYPES_H
#define SKOG_LCMTYPES_H

#include <stddef.h>
#include <stdint.h>

#include <lcm/lcm_coretypes.h>

typedef struct {
  const char *name;                 /* "skog.tyre_forces_t" */
  int64_t (*fingerprint)(void);     /* the 8 bytes every encoded message starts with */
  size_t (*struct_size)(void);      /* sizeof the lcm-gen C struct */
  int (*num_fields)(void);
  int (*get_field)(const void *msg, int i, lcm_field_t *f); /* 0 ok, 1 no such field */
} skog_lcmtype;

extern const skog_lcmtype skog_lcmtypes[];
extern const size_t skog_lcmtypes_count;

#endif
