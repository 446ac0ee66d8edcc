/* Filling a caller's skog_error from inside the plug-in (libskog's own
 * helper is private to libskog). */
#include <stdarg.h>
#include <stdio.h>

#include "ode_instance.h"

int sk_ode_fail(skog_error *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    err->code = code;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return code;
}

void sk_ode_clear_error(skog_error *err) {
  if (err) {
    err->code = SKOG_OK;
    err->message[0] = '\0';
  }
}
