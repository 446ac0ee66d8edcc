/* Private: filling a caller's skog_error.
 *
 * Internal names start with sk_ (the public ones with skog_); they are
 * hidden by -fvisibility=hidden and never exported. */
#ifndef SK_ERROR_REPORT_H
#define SK_ERROR_REPORT_H

#include "skog/error.h"

/* Stores code and a printf-formatted message in err (if not NULL) and
 * returns code, so that a caller can write: return sk_fail(err, ...); */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int sk_fail(skog_error *err, int code, const char *fmt, ...);

void sk_clear_error(skog_error *err);

#endif
