/* Instantiation, the modes, and fmi3DoStep: the tyre is stepped once per
 * communication step, by its size, from the inputs set before the call.
 * The outputs it leaves are that step's; they depend on no input set after
 * it (the model structure says so), so a master that holds them over the
 * step it asked for couples the tyre as skog-rig dynamic does. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmu_instance.h"

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  fmu *f = instance;
  if (!f) return fmi3Error;
  for (size_t i = 0; i < nCategories; i++)
    if (!categories || !categories[i] ||
        (strcmp(categories[i], "logStatusError") && strcmp(categories[i], "logStatusWarning") &&
         strcmp(categories[i], "logAll")))
      return fmu_log(f, fmi3Error, "fmi3SetDebugLogging: unknown log category '%s'",
                     categories && categories[i] ? categories[i] : "(null)");
  f->logging_on = loggingOn;
  return fmi3OK;
}

static void free_objects(fmu *f) {
  skog_tyre_free(f->tyre);
  skog_terrain_free(f->terrain);
  f->tyre = NULL;
  f->terrain = NULL;
}

static void reset_values(fmu *f) {
  skog_wheel_state w = SKOG_WHEEL_STATE_INIT;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  f->wheel = w;
  f->out = o;
  f->time = 0;
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate) {
  (void)visible, (void)earlyReturnAllowed, (void)requiredIntermediateVariables,
      (void)intermediateUpdate;
  fmu probe = {.name = (char *)(instanceName ? instanceName : "skog_tyre"),
               .env = instanceEnvironment, .log = logMessage};
  if (!instantiationToken || strcmp(instantiationToken, FMU_INSTANTIATION_TOKEN) != 0) {
    fmu_log(&probe, fmi3Error,
            "fmi3InstantiateCoSimulation: instantiation token '%s' is not this FMU's %s",
            instantiationToken ? instantiationToken : "(null)", FMU_INSTANTIATION_TOKEN);
    return NULL;
  }
  if (eventModeUsed) {
    fmu_log(&probe, fmi3Error, "fmi3InstantiateCoSimulation: this FMU has no event mode "
                               "(hasEventMode=\"false\")");
    return NULL;
  }
  if (nRequiredIntermediateVariables > 0) {
    fmu_log(&probe, fmi3Error, "fmi3InstantiateCoSimulation: this FMU has no intermediate "
                               "variables");
    return NULL;
  }
  fmu *f = calloc(1, sizeof *f);
  if (!f) return NULL;
  f->env = instanceEnvironment;
  f->log = logMessage;
  f->logging_on = loggingOn;
  f->name = strdup(instanceName ? instanceName : "skog_tyre");
  if (resourcePath && *resourcePath) {
    size_t n = strlen(resourcePath);
    f->resource_dir = malloc(n + 2);
    if (f->resource_dir)
      snprintf(f->resource_dir, n + 2, "%s%s", resourcePath,
               resourcePath[n - 1] == '/' ? "" : "/");
  }
  reset_values(f);
  if (!f->name || (resourcePath && *resourcePath && !f->resource_dir) ||
      fmu_set_start_values(f) != 0) {
    fmu_log(&probe, fmi3Error, "fmi3InstantiateCoSimulation: out of memory");
    fmi3FreeInstance(f);
    return NULL;
  }
  f->state = FMU_INSTANTIATED;
  return f;
}

void fmi3FreeInstance(fmi3Instance instance) {
  fmu *f = instance;
  if (!f) return;
  free_objects(f);
  free(f->tyre_file);
  free(f->terrain_file);
  free(f->resource_dir);
  free(f->name);
  free(f);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  fmu *f = instance;
  fmi3Status s = fmu_require(f, FMU_IN(FMU_INSTANTIATED), "fmi3EnterInitializationMode");
  if (s != fmi3OK) return s;
  f->time = startTime;
  f->state = FMU_INITIALIZATION;
  return fmi3OK;
}

/* A relative name is looked up first among the FMU's resources, so that a
 * file shipped inside the FMU needs no path. */
static const char *resolve(const fmu *f, const char *name, char *buf, size_t size) {
  if (name[0] == '/' || !f->resource_dir) return name;
  snprintf(buf, size, "%s%s", f->resource_dir, name);
  return access(buf, R_OK) == 0 ? buf : name;
}

static fmi3Status make_objects(fmu *f) {
  skog_error err = {0, ""};
  skog_tyre_params *params = NULL;
  char path[4096];
  int rc = f->tyre_file[0]
               ? skog_tyre_params_load(resolve(f, f->tyre_file, path, sizeof path), &params, &err)
               : skog_tyre_params_default(&params, &err);
  if (rc == SKOG_OK) rc = skog_tyre_create(params, &f->tyre, &err);
  skog_tyre_params_free(params);
  if (rc != SKOG_OK) return fmu_fail(f, "tyreFile: %s", err.message);
  rc = f->terrain_file[0]
           ? skog_terrain_load(resolve(f, f->terrain_file, path, sizeof path), &f->terrain, &err)
           : skog_terrain_create_plane(0, 0, 0, f->ground_mu, &f->terrain, &err);
  if (rc != SKOG_OK)
    return fmu_fail(f, "%s: %s", f->terrain_file[0] ? "terrainFile" : "groundMu", err.message);
  if (f->obstacle_kind != 0) {
    skog_obstacle ob = SKOG_OBSTACLE_INIT;
    ob.kind = f->obstacle_kind;
    memcpy(ob.centre, f->obstacle_centre, sizeof ob.centre);
    memcpy(ob.rotation, f->obstacle_rotation, sizeof ob.rotation);
    memcpy(ob.size, f->obstacle_size, sizeof ob.size);
    ob.mu = f->obstacle_mu;
    if (skog_terrain_add_obstacle(f->terrain, &ob, &err) != SKOG_OK)
      return fmu_fail(f, "obstacle: %s", err.message);
  }
  return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, FMU_IN(FMU_INITIALIZATION), "fmi3ExitInitializationMode");
  if (s != fmi3OK) return s;
  free_objects(f);
  if ((s = make_objects(f)) != fmi3OK) return s;
  f->state = FMU_STEP;
  return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime) {
  (void)noSetFMUStatePriorToCurrentPoint, (void)currentCommunicationPoint;
  fmu *f = instance;
  if (eventHandlingNeeded) *eventHandlingNeeded = fmi3False;
  if (terminateSimulation) *terminateSimulation = fmi3False;
  if (earlyReturn) *earlyReturn = fmi3False;
  if (lastSuccessfulTime && f) *lastSuccessfulTime = f->time;
  fmi3Status s = fmu_require(f, FMU_IN(FMU_STEP), "fmi3DoStep");
  if (s != fmi3OK) return s;
  if (!(communicationStepSize > 0))
    return fmu_log(f, fmi3Error, "fmi3DoStep: communication step size %g must be > 0",
                   communicationStepSize);
  int rc = skog_tyre_step(f->tyre, f->terrain, &f->wheel, communicationStepSize, &f->out);
  if (rc != SKOG_OK)
    return fmu_fail(f, "fmi3DoStep at t = %g: the tyre step failed (%s): check the inputs "
                    "(finite, axis of unit length)", f->time, skog_strerror(rc));
  f->time += communicationStepSize;
  if (lastSuccessfulTime) *lastSuccessfulTime = f->time;
  return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
  fmu *f = instance;
  fmi3Status s = fmu_require(f, FMU_IN(FMU_STEP) | FMU_IN(FMU_INITIALIZATION), "fmi3Terminate");
  if (s != fmi3OK) return s;
  f->state = FMU_TERMINATED;
  return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
  fmu *f = instance;
  if (!f) return fmi3Error;
  free_objects(f);
  reset_values(f);
  if (fmu_set_start_values(f) != 0) return fmu_fail(f, "fmi3Reset: out of memory");
  f->state = FMU_INSTANTIATED;
  return fmi3OK;
}
