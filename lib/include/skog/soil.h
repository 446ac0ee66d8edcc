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

typedef struct skog_soil skog_soil;

/* A soil over base (a grid terrain: the soil's surface is the grid's
 * height, its nodes carry the state; base must outlive the soil and is not
 * changed). The soil copies params. */
SKOG_API int skog_soil_create(const skog_terrain *base, const skog_soil_params *params,
                              skog_soil **out, skog_error *err);
SKOG_API void skog_soil_free(skog_soil *soil);
/* Undisturbed again: every node's sinkage and every tyre's record gone. */
SKOG_API void skog_soil_reset(skog_soil *soil);

/* skog_tyre_step over the soil's base, in series with the soil (§16), then
 * the soil's state updated under the contact. Elements whose ground is an
 * obstacle, or that lie off the grid, meet rigid ground. The tyre must use
 * the ring (INTERRADIAL_MODEL = 1): SKOG_EUNSUPPORTED otherwise. */
SKOG_API int skog_tyre_step_soil(skog_tyre *tyre, skog_soil *soil, const skog_wheel_state *wheel,
                                 double dt, skog_tyre_output *out);

/* skog_tyre_step_soil in two halves, for a host that steps several tyres
 * on one soil on threads of its own. skog_tyre_step_soil_begin is the step
 * over the soil as it stands, with the same output; it only reads the
 * soil, so any number of tyres may begin at once, on different threads,
 * while nothing changes the soil. skog_tyre_step_soil_commit then takes
 * the begun step into the soil's state, one tyre after another (the soil's
 * one thread at a time). A begin and its commit give what
 * skog_tyre_step_soil gives, to the bit. Tyres that all begin before any
 * of them commits see the soil as the round found it: where no two of
 * them load the same nodes (the wheels of one machine), the same as
 * skog_tyre_step_soil one tyre after another in the commits' order.
 * Commit: SKOG_EINVAL unless the tyre's last step was a begin on this
 * soil that succeeded and has not been committed, with no reset of the
 * soil since (the soil must not be freed between the two). */
SKOG_API int skog_tyre_step_soil_begin(skog_tyre *tyre, const skog_soil *soil,
                                       const skog_wheel_state *wheel, double dt,
                                       skog_tyre_output *out);
SKOG_API int skog_tyre_step_soil_commit(skog_tyre *tyre, skog_soil *soil);

/* The sinkage at (x, y) below the undisturbed surface, bilinear between
 * the nodes: plastic (the rut that stays) and total (plastic plus the
 * elastic part under the tyres' last steps). Either may be NULL.
 * SKOG_EOUTSIDE off the grid (both 0). */
SKOG_API int skog_soil_sinkage(const skog_soil *soil, double x, double y, double *plastic,
                               double *total);

/* Writes the deformed surface (the base's height less the plastic sinkage,
 * friction layer kept) as a Skog grid file, atomically; its provenance text
 * holds the rut depth's largest value and the nodes touched. */
SKOG_API int skog_soil_save(const skog_soil *soil, const char *path, skog_error *err);
/* The same grid with the rut depth (plastic sinkage, m, >= 0) as its
 * height layer: for pictures and for geo2grid's exports. */
SKOG_API int skog_soil_save_rut_depth(const skog_soil *soil, const char *path, skog_error *err);

/* What the soil knows of one tyre that stepped on it. */
typedef struct {
  size_t struct_size;
  double sinkage;               /* m: largest total sinkage under the tyre in its last step */
  double compaction_resistance; /* N: work that sank the soil in the last step per metre rolled */
  double compaction_work;       /* J: summed over the tyre's steps since create or reset */
  double distance;              /* m: rolled on the soil since create or reset */
  int elements_on_soil;         /* elements loading the soil in the last step */
} skog_soil_tyre_info;
#define SKOG_SOIL_TYRE_INFO_INIT {sizeof(skog_soil_tyre_info), 0, 0, 0, 0, 0}
/* SKOG_EKEY if the tyre never stepped on this soil (info zeroed). */
SKOG_API int skog_soil_tyre_info_get(const skog_soil *soil, const skog_tyre *tyre,
                                     skog_soil_tyre_info *info);

/* The soil's state as a whole. */
typedef struct {
  size_t struct_size;
  size_t nodes_touched;   /* grid nodes with state */
  size_t state_bytes;     /* bytes the node state occupies (tiles and their index) */
  double rut_depth_max;   /* m: largest plastic sinkage */
  double compaction_work; /* J: all tyres */
} skog_soil_stats;
#define SKOG_SOIL_STATS_INIT {sizeof(skog_soil_stats), 0, 0, 0, 0}
SKOG_API int skog_soil_stats_get(const skog_soil *soil, skog_soil_stats *stats);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_SOIL_H */
