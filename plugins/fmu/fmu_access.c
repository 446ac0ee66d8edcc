/* fmi3Get and fmi3Set through the value reference table: Float64, Int32
 * and String variables; the other types have no variables here, so any
 * value reference of theirs is refused by name. */
#include <stdlib.h>
#include <string.h>

#include "fmu_instance.h"

static const unsigned GET_STATES = FMU_IN(FMU_INITIALIZATION) | FMU_IN(FMU_STEP) |
                                   FMU_IN(FMU_TERMINATED);

static fmi3Status lookup(const fmu *f, const char *fn, fmi3ValueReference vr, fmu_type type,
                         const fmu_variable **out) {
  static const char *const type_names[] = {"Float64", "Int32", "String"};
  const fmu_variable *v = fmu_find_variable(vr);
  if (!v) return fmu_log(f, fmi3Error, "%s: no variable has value reference %u", fn, vr);
  if (v->type != type)
    return fmu_log(f, fmi3Error, "%s: %s (value reference %u) is %s", fn, v->name, vr,
                   type_names[v->type]);
  *out = v;
  return fmi3OK;
}

static fmi3Status check_count(const fmu *f, const char *fn, size_t nvr, size_t nvalues) {
  if (nvr == nvalues) return fmi3OK;
  return fmu_log(f, fmi3Error, "%s: %zu values for %zu value references (all are scalars)", fn,
                 nvalues, nvr);
}

/* Whether v may be set now: parameters before the tyre is made, inputs
 * until the end. */
static fmi3Status settable(const fmu *f, const char *fn, const fmu_variable *v) {
  if (v->causality == FMU_PARAMETER) {
    if (f->state == FMU_INSTANTIATED || f->state == FMU_INITIALIZATION) return fmi3OK;
    return fmu_log(f, fmi3Error, "%s: %s is a fixed parameter: set it before "
                   "fmi3ExitInitializationMode", fn, v->name);
  }
  if (v->causality == FMU_INPUT) {
    if (f->state <= FMU_STEP) return fmi3OK;
    return fmu_log(f, fmi3Error, "%s: %s cannot be set after fmi3Terminate", fn, v->name);
  }
  return fmu_log(f, fmi3Error, "%s: %s is an %s and cannot be set", fn, v->name,
                 v->causality == FMU_OUTPUT ? "output" : "independent variable");
}

#define VALUE(f, v, T) ((T *)((char *)(f) + (v)->offset))

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, GET_STATES, "fmi3GetFloat64");
  if (s == fmi3OK) s = check_count(f, "fmi3GetFloat64", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3GetFloat64", vr[i], FMU_FLOAT64, &v)) == fmi3OK)
      values[i] = *VALUE(f, v, double);
  }
  return s;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int32 values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, GET_STATES, "fmi3GetInt32");
  if (s == fmi3OK) s = check_count(f, "fmi3GetInt32", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3GetInt32", vr[i], FMU_INT32, &v)) == fmi3OK)
      values[i] = *VALUE(f, v, int);
  }
  return s;
}

fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         fmi3String values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, GET_STATES, "fmi3GetString");
  if (s == fmi3OK) s = check_count(f, "fmi3GetString", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3GetString", vr[i], FMU_STRING, &v)) == fmi3OK)
      values[i] = *VALUE(f, v, char *);
  }
  return s;
}

static const unsigned SET_STATES = FMU_IN(FMU_INSTANTIATED) | FMU_IN(FMU_INITIALIZATION) |
                                   FMU_IN(FMU_STEP) | FMU_IN(FMU_TERMINATED);

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, SET_STATES, "fmi3SetFloat64");
  if (s == fmi3OK) s = check_count(f, "fmi3SetFloat64", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3SetFloat64", vr[i], FMU_FLOAT64, &v)) == fmi3OK &&
        (s = settable(f, "fmi3SetFloat64", v)) == fmi3OK)
      *VALUE(f, v, double) = values[i];
  }
  return s;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int32 values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, SET_STATES, "fmi3SetInt32");
  if (s == fmi3OK) s = check_count(f, "fmi3SetInt32", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3SetInt32", vr[i], FMU_INT32, &v)) == fmi3OK &&
        (s = settable(f, "fmi3SetInt32", v)) == fmi3OK)
      *VALUE(f, v, int) = values[i];
  }
  return s;
}

fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3String values[], size_t nValues) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, SET_STATES, "fmi3SetString");
  if (s == fmi3OK) s = check_count(f, "fmi3SetString", nvr, nValues);
  for (size_t i = 0; s == fmi3OK && i < nvr; i++) {
    const fmu_variable *v = NULL;
    if ((s = lookup(f, "fmi3SetString", vr[i], FMU_STRING, &v)) != fmi3OK ||
        (s = settable(f, "fmi3SetString", v)) != fmi3OK)
      break;
    char *copy = strdup(values[i] ? values[i] : "");
    if (!copy) return fmu_fail(f, "fmi3SetString: out of memory");
    free(*VALUE(f, v, char *));
    *VALUE(f, v, char *) = copy;
  }
  return s;
}

/* The types this FMU has no variables of. */
static fmi3Status no_such_type(fmi3Instance instance, const char *fn, const char *type,
                               const fmi3ValueReference vr[], size_t nvr) {
  fmu *f = instance;
  if (!f) return fmi3Error;
  if (nvr == 0) return fmi3OK;
  return fmu_log(f, fmi3Error, "%s: this FMU has no %s variables (value reference %u)", fn,
                 type, vr ? vr[0] : 0u);
}

#define NO_GET(T, CT)                                                                       \
  fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,  \
                        CT values[], size_t nValues) {                                    \
    (void)values, (void)nValues;                                                          \
    return no_such_type(instance, "fmi3Get" #T, #T, vr, nvr);                             \
  }                                                                                       \
  fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,  \
                        const CT values[], size_t nValues) {                              \
    (void)values, (void)nValues;                                                          \
    return no_such_type(instance, "fmi3Set" #T, #T, vr, nvr);                             \
  }
NO_GET(Float32, fmi3Float32)
NO_GET(Int8, fmi3Int8)
NO_GET(UInt8, fmi3UInt8)
NO_GET(Int16, fmi3Int16)
NO_GET(UInt16, fmi3UInt16)
NO_GET(UInt32, fmi3UInt32)
NO_GET(Int64, fmi3Int64)
NO_GET(UInt64, fmi3UInt64)
NO_GET(Boolean, fmi3Boolean)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         size_t valueSizes[], fmi3Binary values[], size_t nValues) {
  (void)valueSizes, (void)values, (void)nValues;
  return no_such_type(instance, "fmi3GetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         const size_t valueSizes[], const fmi3Binary values[], size_t nValues) {
  (void)valueSizes, (void)values, (void)nValues;
  return no_such_type(instance, "fmi3SetBinary", "Binary", vr, nvr);
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Clock values[]) {
  (void)values;
  return no_such_type(instance, "fmi3GetClock", "Clock", vr, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Clock values[]) {
  (void)values;
  return no_such_type(instance, "fmi3SetClock", "Clock", vr, nvr);
}
