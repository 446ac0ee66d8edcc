/* libFuzzer target: the soil file parser.
 *
 * Any bytes: never a crash, a leak or undefined behaviour. A failure fills
 * the error with its own code and a message that starts "fuzz.soil:LINE:".
 * A success is a parameter set whose every key is in range (set of the
 * value it holds is accepted). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "skog/skog.h"
#include "soil_params.h"

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "fuzz_soil_params: %s\n", what);
    abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  skog_error err = {0, ""};
  skog_soil_params *p = NULL;
  int rc = skog_soil_params_load_memory((const char *)data, size, "fuzz.soil", &p, &err);
  if (rc != SKOG_OK) {
    check(rc < 0 && p == NULL, "a failure returned a set");
    check(err.code == rc, "error code differs from the return value");
    check(strncmp(err.message, "fuzz.soil:", 10) == 0, "message does not name the file");
    check(err.message[10] >= '1' && err.message[10] <= '9', "message has no line number");
    check(strchr(err.message, '\n') == NULL, "message is not one line");
    return 0;
  }
  check(p != NULL, "success without a set");
  for (size_t i = 0; i < sk_soil_key_count(); i++) {
    sk_soil_key_info k;
    double v;
    check(sk_soil_key_info_at(i, &k) == SKOG_OK, "key table");
    check(skog_soil_params_get(p, k.name, &v) == SKOG_OK, "get of a table key");
    check(skog_soil_params_set(p, k.name, v, &err) == SKOG_OK, err.message);
  }
  skog_soil_params_free(p);
  return 0;
}
