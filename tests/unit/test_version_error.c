/* The version calls agree with the header, every error code has its own
 * name, and error reports are filled and truncated safely. */
#include <string.h>

#include "error_report.h"
#include "test_util.h"

static void version_matches_header(void **state) {
  (void)state;
  assert_int_equal(skog_version_number(), SKOG_VERSION_NUMBER);
  assert_string_equal(skog_version_string(), SKOG_VERSION_STRING);
  char expect[32];
  snprintf(expect, sizeof expect, "%d.%d.%d", SKOG_VERSION_MAJOR, SKOG_VERSION_MINOR,
           SKOG_VERSION_PATCH);
  assert_string_equal(skog_version_string(), expect);
}

static void every_code_has_a_distinct_name(void **state) {
  (void)state;
  const int codes[] = {SKOG_OK,     SKOG_NOHIT,    SKOG_EINVAL, SKOG_ENOMEM,
                       SKOG_EIO,    SKOG_EFORMAT,  SKOG_EOUTSIDE, SKOG_ERANGE,
                       SKOG_EKEY,   SKOG_EUNSUPPORTED, SKOG_ECALLBACK};
  const size_t n = sizeof codes / sizeof codes[0];
  const char *unknown = skog_strerror(12345);
  assert_non_null(unknown);
  for (size_t i = 0; i < n; i++) {
    const char *a = skog_strerror(codes[i]);
    assert_non_null(a);
    assert_true(strcmp(a, unknown) != 0);
    for (size_t j = 0; j < i; j++) assert_true(strcmp(a, skog_strerror(codes[j])) != 0);
  }
}

static void errors_are_filled_and_truncated(void **state) {
  (void)state;
  skog_error err;
  assert_int_equal(sk_fail(&err, SKOG_EFORMAT, "%s:%d: %s: bad", "f.grid", 7, "nx"), SKOG_EFORMAT);
  assert_int_equal(err.code, SKOG_EFORMAT);
  assert_string_equal(err.message, "f.grid:7: nx: bad");
  char long_text[1000];
  memset(long_text, 'x', sizeof long_text - 1);
  long_text[sizeof long_text - 1] = '\0';
  sk_fail(&err, SKOG_EINVAL, "%s", long_text);
  assert_int_equal(strlen(err.message), sizeof err.message - 1);
  assert_int_equal(sk_fail(NULL, SKOG_EIO, "no report wanted"), SKOG_EIO);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(version_matches_header),
      cmocka_unit_test(every_code_has_a_distinct_name),
      cmocka_unit_test(errors_are_filled_and_truncated),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
