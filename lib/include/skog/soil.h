/* Soft ground (model.md §16): a soil layer over a terrain, in series with
 * the tyre's elements (Baladi's two springs), with Bekker loading, elastic
 * unloading and reloading, sinkage memory per grid node over a firm base,
 * Mohr-Coulomb shear with Janosi-Hanamoto mobilisation and the compaction
 * resistance. Added in the 0.2 API.
 *
 * A soil parameter set comes from a soil file (docs/formats/soil.md, the
 * TeimOrbit layout of the tyre property file) and may be shared read-only.
 * A soil holds state (the sinkage of every grid node a tyre has touched,
 * stored sparsely): one thread at a time, and the tyres that share it are
 * stepped in a fixed order, so that a run is deterministic. */
#ifndef SKOG_SOIL_H
#define SKOG_SOIL_H

#include <stddef.h>

#include "error.h"
#include "terrain.h"
#include "tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct skog_soil_params skog_soil_params;

/* Keys, case-insensitive: N, KC, KPHI, K_UNLOAD, COHESION, FRICTION_ANGLE,
 * SHEAR_K, DEPTH (docs/formats/soil.md), SI: KC in N/m^(n+1), KPHI in
 * N/m^(n+2), K_UNLOAD in Pa/m, COHESION in Pa, FRICTION_ANGLE in rad,
 * SHEAR_K and DEPTH in m. */
SKOG_API int skog_soil_params_load(const char *path, skog_soil_params **out, skog_error *err);
/* The same format in memory; name is used in messages (used by the fuzz target). */
SKOG_API int skog_soil_params_load_memory(const char *text, size_t size, const char *name,
                                          skog_soil_params **out, skog_error *err);
/* The documented soil of soils/sandy_loam_lll_15.soil without a file. */
SKOG_API int skog_soil_params_default(skog_soil_params **out, skog_error *err);
SKOG_API int skog_soil_params_set(skog_soil_params *params, const char *key, double value,
                                  skog_error *err);
SKOG_API int skog_soil_params_get(const skog_soil_params *params, const char *key,
                                  double *value);
SKOG_API void skog_soil_params_free(skog_soil_params *params);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_SOIL_H */
