/* The tyre: five (any odd number of) 2D discs, each a ring of quadratic
 * radial and linear interradial spring elements (model.md §1-11).
 *
 * A parameter set is built from a tyre property file (TeimOrbit layout,
 * docs/formats/tyre.md) or from the documented default, and may be shared
 * read-only. A tyre object holds the per-wheel state (relaxation states,
 * previous deflections for damping) and is used by one thread at a time. */
#ifndef SKOG_TYRE_H
#define SKOG_TYRE_H

#include <stddef.h>

#include "error.h"
#include "terrain.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct skog_tyre_params skog_tyre_params;

SKOG_API int skog_tyre_params_default(skog_tyre_params **out, skog_error *err);
SKOG_API int skog_tyre_params_load(const char *path, skog_tyre_params **out, skog_error *err);
/* The same format in memory; name is used in messages (used by the fuzz target). */
SKOG_API int skog_tyre_params_load_memory(const char *text, size_t size, const char *name,
                                          skog_tyre_params **out, skog_error *err);
SKOG_API int skog_tyre_params_copy(const skog_tyre_params *params, skog_tyre_params **out,
                                   skog_error *err);
/* Keys are those of the property file, case-insensitive. set validates the
 * range and returns SKOG_EKEY for an unknown key, SKOG_ERANGE out of range. */
SKOG_API int skog_tyre_params_set(skog_tyre_params *params, const char *key, double value,
                                  skog_error *err);
SKOG_API int skog_tyre_params_get(const skog_tyre_params *params, const char *key,
                                  double *value);
SKOG_API void skog_tyre_params_free(skog_tyre_params *params);
/* Writes params as a tyre property file with every key, which
 * skog_tyre_params_load reads back as the same set, bit-exactly. comment
 * (may be NULL) leads the file as "$" comment lines. Written to a
 * temporary beside path and renamed over it when complete: path is never
 * half-written, and a failure (SKOG_EIO, with the step and reason) leaves
 * an existing file as it was. */
SKOG_API int skog_tyre_params_save(const skog_tyre_params *params, const char *path,
                                   const char *comment, skog_error *err);

typedef struct skog_tyre skog_tyre;

/* The tyre copies what it needs of params. */
SKOG_API int skog_tyre_create(const skog_tyre_params *params, skog_tyre **out, skog_error *err);
/* Back to the state of a new tyre (relaxation states zero). */
SKOG_API void skog_tyre_reset(skog_tyre *tyre);
SKOG_API void skog_tyre_free(skog_tyre *tyre);

/* The wheel as the simulator knows it, world frame.
 *
 * Spin sign: the axis points to the wheel's LEFT, and a wheel rolling
 * forward turns POSITIVELY about it (right-hand rule: the top of the tyre
 * moves forward), angular_velocity = +(speed / rolling radius) * axis.
 * A wheel driving along +x has axis (0, 1, 0) and angular_velocity
 * (0, +V/R, 0). The opposite sign is a wheel spinning backwards: a host
 * that holds it there gets slip below -1 and the full braking force
 * (docs/embedding.md; docs/examples/tyre_host.c is a complete host). */
typedef struct {
  size_t struct_size;
  double centre[3], axis[3];                /* axis: unit spin axis, to the wheel's left */
  double velocity[3], angular_velocity[3]; /* of the rim */
} skog_wheel_state;
#define SKOG_WHEEL_STATE_INIT {sizeof(skog_wheel_state), {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}}

/* Output flags. */
enum {
  SKOG_TYRE_CONTACT = 1 << 0, /* at least one element touches the ground */
  SKOG_TYRE_OUTSIDE = 1 << 1, /* some element sampled outside the grid */
  SKOG_TYRE_SLIDING = 1 << 2  /* the friction demand is at the friction limit */
};

typedef struct {
  size_t struct_size;
  double force[3], moment[3];    /* on the wheel centre, world frame */
  double fx, fy, fz, mx, my, mz; /* tyre frame, ISO 8855 */
  double slip_ratio, slip_angle, deflection, rolling_radius;
  double area_superellipse, area_elements, mean_pressure;
  double contact_point[3], contact_normal[3];
  int elements_in_contact, flags;
} skog_tyre_output;
#define SKOG_TYRE_OUTPUT_INIT                                                          \
  {sizeof(skog_tyre_output), {0, 0, 0}, {0, 0, 0}, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, \
   {0, 0, 0}, {0, 0, 0}, 0, 0}

/* Advances the tyre's states by dt (> 0) and computes the forces for the
 * wheel state. Invalid input (NULL, NaN, Inf, dt <= 0): SKOG_EINVAL with the
 * output zeroed. A bottomed tyre (a disc centre at or below the ground):
 * SKOG_ERANGE with the output zeroed, never a force. Never produces NaN. */
SKOG_API int skog_tyre_step(skog_tyre *tyre, const skog_terrain *terrain,
                            const skog_wheel_state *wheel, double dt, skog_tyre_output *out);

/* Per-element state of the last step, for telemetry and pictures. */
typedef struct {
  size_t struct_size;
  int disc, index;            /* disc 0..DISCS-1 from the wheel's right; element 0 points down */
  double theta;               /* element angle from the forward horizontal, rad */
  double deflection;          /* d_i, m */
  double force;               /* radial force F_i, N */
  double pressure;            /* F_i over the element's area, Pa */
  double tip[3];              /* contact point (or free tip), world frame */
  int in_contact;
} skog_tyre_element;
#define SKOG_TYRE_ELEMENT_INIT {sizeof(skog_tyre_element), 0, 0, 0, 0, 0, 0, {0, 0, 0}, 0}

/* Number of elements of the tyre (DISCS * ELEMENTS). */
SKOG_API size_t skog_tyre_element_count(const skog_tyre *tyre);
/* Copies up to n elements into buf, using buf[0].struct_size as the stride
 * and the size of each; returns the number written, or a negative code. */
SKOG_API int skog_tyre_elements(const skog_tyre *tyre, skog_tyre_element *buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_TYRE_H */
