/* Shared by the unit tests: cmocka and a tolerance assertion that says
 * what it compared. */
#ifndef SKOG_TEST_UTIL_H
#define SKOG_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "skog/skog.h"

/* |a - b| <= tol, printing both values and the tolerance when it fails. */
#define assert_near(a, b, tol)                                                         \
  do {                                                                                 \
    double a_ = (a), b_ = (b), t_ = (tol);                                             \
    if (!(fabs(a_ - b_) <= t_)) {                                                      \
      print_error("%s = %.17g, %s = %.17g, |diff| %.3g > tol %.3g\n", #a, a_, #b, b_, \
                  fabs(a_ - b_), t_);                                                  \
      fail();                                                                          \
    }                                                                                  \
  } while (0)

/* Asserts a skog call returned SKOG_OK, printing the error message if not
 * (errp: the skog_error the call filled, never NULL). */
#define assert_skog_ok(call, errp)                                                          \
  do {                                                                                      \
    int rc_ = (call);                                                                       \
    if (rc_ != SKOG_OK) {                                                                   \
      print_error("%s returned %d (%s): %s\n", #call, rc_, skog_strerror(rc_), (errp)->message); \
      fail();                                                                               \
    }                                                                                       \
  } while (0)

#endif
