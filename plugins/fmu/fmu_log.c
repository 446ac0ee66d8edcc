/* Messages to the master, and the state checks every call makes first. */
#include <stdarg.h>
#include <stdio.h>

#include "fmu_instance.h"

static const char *const state_names[] = {"Instantiated", "Initialization Mode", "Step Mode",
                                          "Terminated", "failed (after an error)"};

static void vlog(const fmu *f, fmi3Status status, const char *fmt, va_list ap) {
  if (!f || !f->log || (status < fmi3Error && !f->logging_on)) return;
  char msg[512];
  vsnprintf(msg, sizeof msg, fmt, ap);
  const char *category = status >= fmi3Error ? "logStatusError"
                         : status == fmi3Warning ? "logStatusWarning"
                                                 : "logAll";
  f->log(f->env, status, category, msg);
}

fmi3Status fmu_log(const fmu *f, fmi3Status status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vlog(f, status, fmt, ap);
  va_end(ap);
  return status;
}

fmi3Status fmu_fail(fmu *f, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vlog(f, fmi3Error, fmt, ap);
  va_end(ap);
  f->state = FMU_FAILED;
  return fmi3Error;
}

fmi3Status fmu_require(const fmu *f, unsigned mask, const char *what) {
  if (!f) return fmi3Error;
  if (mask & FMU_IN(f->state)) return fmi3OK;
  return fmu_log(f, fmi3Error, "%s: not allowed when the FMU is %s", what,
                 state_names[f->state]);
}
