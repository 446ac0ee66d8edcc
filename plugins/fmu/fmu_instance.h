/* The tyre FMU's instance: its parameters, inputs and outputs, the Skog
 * objects made from them, and the FMI 3.0 co-simulation state machine.
 * Shared by the files of plugins/fmu; nothing here is exported. */
#ifndef FMU_INSTANCE_H
#define FMU_INSTANCE_H

#include <stddef.h>

#include "fmi3Functions.h"
#include "skog/skog.h"

#define FMU_MODEL_IDENTIFIER "skog_tyre"
/* Changes whenever the variables change (fmu_variables.c). */
#define FMU_INSTANTIATION_TOKEN "{5b0c0e1e-5c06-4d2b-9f3a-7a1e0c0f0101}"

typedef enum {
  FMU_INSTANTIATED,
  FMU_INITIALIZATION,
  FMU_STEP,
  FMU_TERMINATED,
  FMU_FAILED /* after an error: only fmi3Reset and fmi3FreeInstance */
} fmu_state;

typedef struct {
  fmu_state state;
  char *name;
  char *resource_dir; /* ends in '/', or NULL */
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
  int logging_on;

  /* parameters (fixed: read at fmi3ExitInitializationMode) */
  char *tyre_file;    /* "" : the library's default tyre */
  char *terrain_file; /* "" : the plane z = 0 */
  double ground_mu;   /* friction of that plane */
  int obstacle_kind;  /* 0: none; else SKOG_OBSTACLE_* */
  double obstacle_centre[3], obstacle_rotation[4], obstacle_size[3], obstacle_mu;

  /* inputs and outputs */
  skog_wheel_state wheel;
  skog_tyre_output out;
  double time;

  skog_terrain *terrain;
  skog_tyre *tyre;
} fmu;

/* Logs through the master's callback (errors always, the rest when
 * logging is on) and returns status. */
fmi3Status fmu_log(const fmu *f, fmi3Status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Logs an error, puts the instance in FMU_FAILED and returns fmi3Error. */
fmi3Status fmu_fail(fmu *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* fmi3OK when f is in one of the states of the mask (1 << state), else
 * logs that `what` is not allowed now and returns fmi3Error. */
fmi3Status fmu_require(const fmu *f, unsigned mask, const char *what);
#define FMU_IN(s) (1u << (s))

/* The value reference table (fmu_variables.c). */
typedef enum { FMU_FLOAT64, FMU_INT32, FMU_STRING } fmu_type;
typedef enum { FMU_PARAMETER, FMU_INPUT, FMU_OUTPUT, FMU_INDEPENDENT } fmu_causality;
typedef struct {
  unsigned vr;
  const char *name;
  fmu_type type;
  fmu_causality causality;
  size_t offset; /* of the value in fmu */
  const char *start; /* as the model description writes it; NULL for outputs */
  const char *unit;  /* NULL: none */
  const char *description;
} fmu_variable;

extern const fmu_variable fmu_variables[];
extern const size_t fmu_variable_count;
const fmu_variable *fmu_find_variable(unsigned vr);
/* Sets every variable to its start value (strings are strdup'ed). */
int fmu_set_start_values(fmu *f);

#endif /* FMU_INSTANCE_H */
