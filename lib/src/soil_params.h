/* Private: the soil parameter set, as soil_params.c parses and validates
 * it (docs/formats/soil.md), all SI doubles. */
#ifndef SK_SOIL_PARAMS_H
#define SK_SOIL_PARAMS_H

#include <stddef.h>

#include "skog/soil.h"

struct skog_soil_params {
  double n;              /* N: Bekker exponent */
  double k_c;            /* KC, N/m^(n+1): cohesive modulus */
  double k_phi;          /* KPHI, N/m^(n+2): frictional modulus */
  double k_unload;       /* K_UNLOAD, Pa/m: unloading and reloading stiffness k_u */
  double cohesion;       /* COHESION, Pa: c of Mohr-Coulomb */
  double friction_angle; /* FRICTION_ANGLE, rad: phi of Mohr-Coulomb */
  double shear_k;        /* SHEAR_K, m: K of Janosi-Hanamoto */
  double depth;          /* DEPTH, m: D, the layer's thickness over the firm base */
};

/* The key table, read-only, for tests and the docs. */
typedef struct {
  const char *name, *section, *unit;
  double min, max;
  int min_open;
  double def; /* skog_soil_params_default's value */
  const char *meaning;
} sk_soil_key_info;

size_t sk_soil_key_count(void);
int sk_soil_key_info_at(size_t i, sk_soil_key_info *out);

#endif
