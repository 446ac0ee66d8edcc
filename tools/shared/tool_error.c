/* Filling a skog_error (tool_error.h). */
#include "tool_error.h"

#include <stdarg.h>
#include <stdio.h>

int tool_fail(skog_error *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    err->code = code;
    vsnprintf(err->message, sizeof err->message, fmt, ap); /* a long message is cut, not overrun */
    va_end(ap);
  }
  return code;
}

void tool_clear_error(skog_error *err) {
  if (err) err->code = SKOG_OK, err->message[0] = '\0';
}
