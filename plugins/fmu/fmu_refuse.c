/* What this FMU does not offer, each refused with a message saying why:
 * Model Exchange and Scheduled Execution (it is a co-simulation FMU), the
 * FMU state (the tyre's relaxation states are inside the library, which
 * has no call to copy them: canGetAndSetFMUState="false"), derivatives,
 * event mode, clocks and configuration mode. The variable dependencies
 * are answered: no output depends directly on an input. */
#include "fmu_instance.h"

static fmi3Status refuse(fmi3Instance instance, const char *fn, const char *why) {
  fmu *f = instance;
  if (!f) return fmi3Error;
  return fmu_log(f, fmi3Error, "%s: not supported: %s", fn, why);
}

#define NOT_CS "this is a co-simulation FMU"
#define NO_STATE "the tyre's state cannot be copied (canGetAndSetFMUState=\"false\")"
#define NO_DERIV "no derivatives are provided (providesDirectionalDerivatives=\"false\")"
#define NO_EVENTS "the FMU has no event mode, clocks or configuration mode"

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String token,
                                          fmi3String resourcePath, fmi3Boolean visible,
                                          fmi3Boolean loggingOn, fmi3InstanceEnvironment env,
                                          fmi3LogMessageCallback logMessage) {
  (void)token, (void)resourcePath, (void)visible, (void)loggingOn;
  fmu probe = {.name = (char *)instanceName, .env = env, .log = logMessage};
  fmu_log(&probe, fmi3Error, "fmi3InstantiateModelExchange: not supported: " NOT_CS);
  return NULL;
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String token, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment env, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption,
    fmi3UnlockPreemptionCallback unlockPreemption) {
  (void)token, (void)resourcePath, (void)visible, (void)loggingOn, (void)clockUpdate,
      (void)lockPreemption, (void)unlockPreemption;
  fmu probe = {.name = (char *)instanceName, .env = env, .log = logMessage};
  fmu_log(&probe, fmi3Error, "fmi3InstantiateScheduledExecution: not supported: " NOT_CS);
  return NULL;
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference vr,
                                               size_t *nDependencies) {
  fmu *f = instance;
  if (!f || !nDependencies) return fmi3Error;
  const fmu_variable *v = fmu_find_variable(vr);
  if (!v || v->causality != FMU_OUTPUT)
    return fmu_log(f, fmi3Error, "fmi3GetNumberOfVariableDependencies: value reference %u is "
                   "not an output", vr);
  *nDependencies = 0; /* computed in fmi3DoStep from the inputs before it */
  return fmi3OK;
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[],
                                       fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
  (void)elementIndicesOfDependent, (void)independents, (void)elementIndicesOfIndependents,
      (void)dependencyKinds;
  size_t n = 0;
  fmi3Status s = fmi3GetNumberOfVariableDependencies(instance, dependent, &n);
  if (s != fmi3OK) return s;
  if (nDependencies != n)
    return fmu_log(instance, fmi3Error, "fmi3GetVariableDependencies: %zu asked, %zu exist",
                   nDependencies, n);
  return fmi3OK;
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
  (void)FMUState;
  return refuse(instance, "fmi3GetFMUState", NO_STATE);
}
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
  (void)FMUState;
  return refuse(instance, "fmi3SetFMUState", NO_STATE);
}
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
  if (FMUState && !*FMUState) return fmi3OK; /* freeing nothing is fine */
  return refuse(instance, "fmi3FreeFMUState", NO_STATE);
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState,
                                      size_t *size) {
  (void)FMUState, (void)size;
  return refuse(instance, "fmi3SerializedFMUStateSize", NO_STATE);
}
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState,
                                 fmi3Byte serializedState[], size_t size) {
  (void)FMUState, (void)serializedState, (void)size;
  return refuse(instance, "fmi3SerializeFMUState", NO_STATE);
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[],
                                   size_t size, fmi3FMUState *FMUState) {
  (void)serializedState, (void)size, (void)FMUState;
  return refuse(instance, "fmi3DeserializeFMUState", NO_STATE);
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference u[],
                                        size_t nu, const fmi3ValueReference k[], size_t nk,
                                        const fmi3Float64 seed[], size_t ns,
                                        fmi3Float64 sensitivity[], size_t nsens) {
  (void)u, (void)nu, (void)k, (void)nk, (void)seed, (void)ns, (void)sensitivity, (void)nsens;
  return refuse(instance, "fmi3GetDirectionalDerivative", NO_DERIV);
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference u[],
                                    size_t nu, const fmi3ValueReference k[], size_t nk,
                                    const fmi3Float64 seed[], size_t ns,
                                    fmi3Float64 sensitivity[], size_t nsens) {
  (void)u, (void)nu, (void)k, (void)nk, (void)seed, (void)ns, (void)sensitivity, (void)nsens;
  return refuse(instance, "fmi3GetAdjointDerivative", NO_DERIV);
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[],
                                    size_t nvr, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues) {
  (void)vr, (void)nvr, (void)orders, (void)values, (void)nValues;
  return refuse(instance, "fmi3GetOutputDerivatives",
                "no output derivatives (maxOutputDerivativeOrder=\"0\")");
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
  return refuse(instance, "fmi3EnterEventMode", NO_EVENTS);
}
fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  return refuse(instance, "fmi3EnterStepMode",
                "there is no event mode to leave (Step Mode follows fmi3ExitInitializationMode)");
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  return refuse(instance, "fmi3EnterConfigurationMode", NO_EVENTS);
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  return refuse(instance, "fmi3ExitConfigurationMode", NO_EVENTS);
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  return refuse(instance, "fmi3EvaluateDiscreteStates", NO_EVENTS);
}
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *a, fmi3Boolean *b,
                                    fmi3Boolean *c, fmi3Boolean *d, fmi3Boolean *e,
                                    fmi3Float64 *t) {
  (void)a, (void)b, (void)c, (void)d, (void)e, (void)t;
  return refuse(instance, "fmi3UpdateDiscreteStates", NO_EVENTS);
}

/* Clock intervals and shifts: the parameters are unnamed in the macro so
 * that nothing is unused. */
#define NO_CLOCK(name, ...)                                                              \
  fmi3Status name(fmi3Instance instance, const fmi3ValueReference *vr, size_t nvr,     \
                  __VA_ARGS__) {                                                       \
    (void)vr, (void)nvr;                                                               \
    return refuse(instance, #name, NO_EVENTS);                                         \
  }
NO_CLOCK(fmi3GetIntervalDecimal, fmi3Float64 *, fmi3IntervalQualifier *)
NO_CLOCK(fmi3GetIntervalFraction, fmi3UInt64 *, fmi3UInt64 *, fmi3IntervalQualifier *)
NO_CLOCK(fmi3GetShiftDecimal, fmi3Float64 *)
NO_CLOCK(fmi3GetShiftFraction, fmi3UInt64 *, fmi3UInt64 *)
NO_CLOCK(fmi3SetIntervalDecimal, const fmi3Float64 *)
NO_CLOCK(fmi3SetIntervalFraction, const fmi3UInt64 *, const fmi3UInt64 *)
NO_CLOCK(fmi3SetShiftDecimal, const fmi3Float64 *)
NO_CLOCK(fmi3SetShiftFraction, const fmi3UInt64 *, const fmi3UInt64 *)

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clock,
                                      fmi3Float64 activationTime) {
  (void)clock, (void)activationTime;
  return refuse(instance, "fmi3ActivateModelPartition", NOT_CS);
}

/* Model Exchange functions. */
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
  return refuse(instance, "fmi3EnterContinuousTimeMode", NOT_CS);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSet,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminate) {
  (void)noSet, (void)enterEventMode, (void)terminate;
  return refuse(instance, "fmi3CompletedIntegratorStep", NOT_CS);
}
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
  (void)time;
  return refuse(instance, "fmi3SetTime", NOT_CS);
}
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t n) {
  (void)x, (void)n;
  return refuse(instance, "fmi3SetContinuousStates", NOT_CS);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 dx[], size_t n) {
  (void)dx, (void)n;
  return refuse(instance, "fmi3GetContinuousStateDerivatives", NOT_CS);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 z[], size_t n) {
  (void)z, (void)n;
  return refuse(instance, "fmi3GetEventIndicators", NOT_CS);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t n) {
  (void)x, (void)n;
  return refuse(instance, "fmi3GetContinuousStates", NOT_CS);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t n) {
  (void)x, (void)n;
  return refuse(instance, "fmi3GetNominalsOfContinuousStates", NOT_CS);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *n) {
  (void)n;
  return refuse(instance, "fmi3GetNumberOfEventIndicators", NOT_CS);
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *n) {
  (void)n;
  return refuse(instance, "fmi3GetNumberOfContinuousStates", NOT_CS);
}
