/* The tools' way of filling a skog_error: a code and a one-line message,
 * the report the library gives (lib/src/error_report.h is private to the
 * library, so the tools have this one of their own). */
#ifndef SKOG_TOOL_ERROR_H
#define SKOG_TOOL_ERROR_H

#include "skog/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stores code and the printf-formatted message in err (when not NULL) and
 * returns code, so that a caller can write: return tool_fail(err, ...); */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int tool_fail(skog_error *err, int code, const char *fmt, ...);

/* err says "no error" (when not NULL). */
void tool_clear_error(skog_error *err);

#ifdef __cplusplus
}
#endif
#endif
