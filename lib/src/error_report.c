/* Filling a caller's skog_error (error_report.h): its own file, so that
 * the private text archive (text/tir_text.h) takes it without the rest. */
#include "error_report.h"

#include <stdarg.h>
#include <stdio.h>

int sk_fail(skog_error *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    err->code = code;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return code;
}

void sk_clear_error(skog_error *err) {
  if (err) {
    err->code = SKOG_OK;
    err->message[0] = '\0';
  }
}
