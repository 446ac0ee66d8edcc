/* Private: the tyre property keys, one table row each (tyre_params.c),
 * shared by the parameter set (tyre_params.c: default, get, set, the
 * check a tyre makes), the file's reader (tyre_params_file.c) and its
 * writer (tyre_params_save.c). A key's range, unit, section and defaults
 * live in its row alone. */
#ifndef SK_TYRE_KEYS_H
#define SK_TYRE_KEYS_H

#include <stddef.h>

#include "skog/error.h"
#include "text/tir_text.h"
#include "tyre_params.h"

/* The file's sections, in the order a written file has them. */
enum {
  SEC_MDI_HEADER,
  SEC_UNITS,
  SEC_MODEL,
  SEC_DIMENSION,
  SEC_OPERATING_CONDITIONS,
  SEC_DISCRETISATION,
  SEC_VERTICAL,
  SEC_FRICTION,
  SEC_LONGITUDINAL,
  SEC_LATERAL,
  SEC_TRANSIENT,
  SEC_CONTACT_AREA,
  SEC_COUNT
};
extern const char *const sk_tyre_section_names[SEC_COUNT];

#define SK_TYRE_PROPERTY_FILE_FORMAT "SKOG5DISC"

enum {
  K_INT = 1u << 0,      /* a whole number */
  K_ODD = 1u << 1,      /* an odd whole number */
  K_REQUIRED = 1u << 2, /* a file must give it */
  K_MIN_OPEN = 1u << 3, /* the minimum itself is not allowed (> min) */
  K_DERIVED = 1u << 4   /* omitted from a file: computed from other keys */
};

typedef struct {
  const char *name; /* upper case; matched case-insensitively */
  int section;
  size_t offset;     /* into struct skog_tyre_params */
  const char *unit;  /* SI unit as written in messages and docs ("" = none) */
  signed char dim[SK_U_COUNT]; /* exponents of the base units the file value is in */
  double min, max;
  unsigned flags;
  double def;    /* the documented default tyre (tyres/forestry_600_55_26.5_100kPa.tir) */
  double absent; /* what a file that omits an optional, not derived key gets */
  const char *meaning;
} sk_tyre_key;

/* Every field of struct skog_tyre_params is one key (tyre_params.c
 * asserts it). */
#define SK_TYRE_NKEYS (sizeof(struct skog_tyre_params) / sizeof(double))
extern const sk_tyre_key sk_tyre_keys[SK_TYRE_NKEYS];

double *sk_tyre_field(skog_tyre_params *p, const sk_tyre_key *k);
double sk_tyre_field_get(const skog_tyre_params *p, const sk_tyre_key *k);
/* The key named s[0..n) (case-insensitive), NULL if none. */
const sk_tyre_key *sk_tyre_key_find(const char *s, size_t n);
/* v is finite, in the key's range, whole or odd where the key says. */
int sk_tyre_key_in_range(const sk_tyre_key *k, double v);
/* "[0, 5] m", "(0, 5] m", "an odd whole number in [1, 15]" */
void sk_tyre_key_describe_range(const sk_tyre_key *k, char *buf, size_t cap);

/* The cross-field rules; on a breach fills a and b with the two keys and
 * why with the reason (the values are in it). */
typedef struct {
  const char *a, *b;
  char why[160];
} sk_tyre_cross_breach;
int sk_tyre_check_cross(const skog_tyre_params *p, sk_tyre_cross_breach *br);

/* A set holding every key's default (NULL: out of memory). */
skog_tyre_params *sk_tyre_params_new(void);

#endif
