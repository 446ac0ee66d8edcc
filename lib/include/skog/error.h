/* Error codes and the error report that fallible calls fill in. */
#ifndef SKOG_ERROR_H
#define SKOG_ERROR_H

#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every fallible call returns SKOG_OK or one of the negative codes below.
 * Positive values are non-error outcomes documented per call (for example
 * SKOG_NOHIT from skog_terrain_raycast). */
enum {
  SKOG_OK = 0,
  SKOG_NOHIT = 1,         /* raycast: no crossing within max_dist */
  SKOG_EINVAL = -1,       /* invalid argument (NULL, NaN, Inf, bad size) */
  SKOG_ENOMEM = -2,       /* out of memory */
  SKOG_EIO = -3,          /* a file could not be opened, read or written */
  SKOG_EFORMAT = -4,      /* a file is malformed, truncated or inconsistent */
  SKOG_EOUTSIDE = -5,     /* query outside the grid; the edge-held value is returned */
  SKOG_ERANGE = -6,       /* a value is out of its allowed range */
  SKOG_EKEY = -7,         /* unknown or missing key */
  SKOG_EUNSUPPORTED = -8, /* valid request that this build or object does not serve */
  SKOG_ECALLBACK = -9,    /* a user callback reported failure */
  SKOG_ENOCONV = -10      /* an iterative solve (the tyre's ring) did not converge */
};

/* Filled by fallible calls when the caller passes one (it may be NULL).
 * message names the file, line and key where there is one. */
typedef struct {
  int code;
  char message[256];
} skog_error;

/* A short, static, English name for a code; never NULL. */
SKOG_API const char *skog_strerror(int code);

#ifdef __cplusplus
}
#endif
#endif /* SKOG_ERROR_H */
