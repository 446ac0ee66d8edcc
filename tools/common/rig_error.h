/* The tools' way of filling a skog_error: a code and a one-line message,
 * the same report the library gives (lib/src/error_report.h is private to
 * the library, so the tools keep their own three lines). */
#ifndef RIG_ERROR_H
#define RIG_ERROR_H

#include <stdarg.h>
#include <stdio.h>

#include "skog/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline int rig_fail(skog_error *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    err->code = code;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return code;
}

static inline void rig_clear_error(skog_error *err) {
  if (err) err->code = 0, err->message[0] = '\0';
}

#ifdef __cplusplus
}
#endif
#endif
