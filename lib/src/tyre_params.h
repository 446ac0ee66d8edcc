/* Private: the tyre parameter set, as tyre_params.c parses and validates it
 * and the tyre modules read it. Every key of the property file is one field
 * (docs/formats/tyre.md); all are doubles so that get and set are uniform;
 * integer keys (DISCS, ELEMENTS, ...) hold whole numbers. */
#ifndef SK_TYRE_PARAMS_H
#define SK_TYRE_PARAMS_H

#include "skog/tyre.h"

struct skog_tyre_params {
  /* geometry */
  double unloaded_radius;    /* UNLOADED_RADIUS, m: free radius r0 */
  double width;              /* WIDTH, m: section width W */
  double discs;              /* DISCS: odd, >= 1 */
  double elements;           /* ELEMENTS: per disc */
  double shoulder_drop;      /* SHOULDER_DROP, m: crown drop of the outer discs */
  /* radial and interradial springs, per element at the reference counts */
  double k1;                 /* K1, N/m */
  double k2;                 /* K2, N/m^2 */
  double k_interradial;      /* K_INTERRADIAL, N/m */
  double c_radial;           /* C_RADIAL, N s/m per element */
  double reference_elements; /* REFERENCE_ELEMENTS: the N that k1, k2, k are for */
  double reference_discs;    /* REFERENCE_DISCS: the n_d that k1, k2, k are for */
  /* friction and slip */
  double mu_scale;           /* MU_SCALE: the tyre's friction scale on the ground's mu */
  double slip_a;             /* SLIP_A: a of (14) */
  double slip_b;             /* SLIP_B: b of (14) */
  double lateral_k;          /* LATERAL_K: K of (29), 1/rad */
  double relaxation_length_x; /* RELAXATION_LENGTH_X, m */
  double relaxation_length_y; /* RELAXATION_LENGTH_Y, m */
  double c_tangential;       /* C_TANGENTIAL: damping of the slip states at standstill */
  double v_min;              /* V_MIN, m/s */
  /* contact area */
  double superellipse_n;     /* SUPERELLIPSE_N */
  double contact_half_width; /* CONTACT_HALF_WIDTH, m: b of (37) */
  double element_area;       /* ELEMENT_AREA, m^2: 0 = arc length x disc width */
  /* behaviour */
  double outside_mode;       /* OUTSIDE_MODE: 0 edge height held, 1 no contact off the grid */
  double inflation_pressure; /* INFLATION_PRESSURE, Pa: what the set was made for */
  double interradial_model;  /* INTERRADIAL_MODEL: 0 literal (3)-(4), 1 the ring (§4) */
};

/* Added by tyre_params.c (append-only below this line). */
#include <stdio.h>

/* The most discs a tyre may have: DISCS's maximum in the key table
 * (tyre_params.c), and the size of the step's per-disc states on its stack
 * (tyre.c). */
#define SK_DISCS_MAX 15

/* The set against the key table (every key in its range) and the
 * cross-field rules: what skog_tyre_create checks before it builds a tyre.
 * SKOG_OK, or SKOG_ERANGE/SKOG_EINVAL naming the key. */
int sk_tyre_params_check(const skog_tyre_params *params, skog_error *err);

/* The key table, read-only, for tests, tools and the docs: one row per key
 * of the property file, in the order of docs/formats/tyre.md. */
typedef struct {
  const char *name;    /* upper case, as in the file */
  const char *section; /* without brackets, e.g. "VERTICAL" */
  const char *unit;    /* SI, "" for none */
  double min, max;     /* allowed range, SI */
  int min_open;        /* 1: the minimum itself is not allowed */
  int integer, odd;    /* whole numbers only; odd ones only */
  int required;        /* a file must give it */
  int derived;         /* omitted from a file: computed from other keys */
  double def;          /* the value in skog_tyre_params_default */
  double absent;       /* omitted from a file, not required, not derived */
  const char *meaning; /* one line for the docs */
} sk_tyre_key_info;

size_t sk_tyre_key_count(void);
/* Row i (0 <= i < sk_tyre_key_count()); SKOG_EINVAL past the end. */
int sk_tyre_key_info_at(size_t i, sk_tyre_key_info *out);

/* Writes params as a complete property file that skog_tyre_params_load
 * reads back bit-exactly (every key, %.17g); title goes into the leading
 * comment (NULL: none). SKOG_EIO when the stream fails. */
int sk_tyre_params_write(const skog_tyre_params *params, FILE *f, const char *title);

#endif
