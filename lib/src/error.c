/* Error names (skog_strerror). */
#include "skog/error.h"

const char *skog_strerror(int code) {
  switch (code) {
    case SKOG_OK: return "success";
    case SKOG_NOHIT: return "no hit";
    case SKOG_EINVAL: return "invalid argument";
    case SKOG_ENOMEM: return "out of memory";
    case SKOG_EIO: return "input/output error";
    case SKOG_EFORMAT: return "malformed file";
    case SKOG_EOUTSIDE: return "outside the grid";
    case SKOG_ERANGE: return "value out of range";
    case SKOG_EKEY: return "unknown or missing key";
    case SKOG_EUNSUPPORTED: return "not supported";
    case SKOG_ECALLBACK: return "callback failed";
    case SKOG_ENOCONV: return "did not converge";
    default: return "unknown error code";
  }
}
