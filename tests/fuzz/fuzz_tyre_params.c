/* libFuzzer target: the tyre property file parser.
 *
 * Any bytes: never a crash, a leak or undefined behaviour. A failure fills
 * the error with its own code and a message that starts "fuzz.tir:LINE:".
 * A success is a parameter set whose every key is in range and that the
 * writer turns into a file that loads back bit-exactly. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "skog/skog.h"
#include "tyre_params.h"

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "fuzz_tyre_params: %s\n", what);
    abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  skog_error err = {0, ""};
  skog_tyre_params *p = NULL;
  int rc = skog_tyre_params_load_memory((const char *)data, size, "fuzz.tir", &p, &err);
  if (rc != SKOG_OK) {
    check(rc < 0 && p == NULL, "a failure returned a set");
    check(err.code == rc, "error code differs from the return value");
    check(strncmp(err.message, "fuzz.tir:", 9) == 0, "message does not name the file");
    check(err.message[9] >= '1' && err.message[9] <= '9', "message has no line number");
    return 0;
  }
  check(p != NULL, "success without a set");
  size_t n = sk_tyre_key_count();
  for (size_t i = 0; i < n; i++) {
    sk_tyre_key_info k;
    double v;
    check(sk_tyre_key_info_at(i, &k) == SKOG_OK, "key table");
    check(skog_tyre_params_get(p, k.name, &v) == SKOG_OK, "get of a table key");
    /* set of the value it holds is accepted: ranges and cross rules hold */
    check(skog_tyre_params_set(p, k.name, v, &err) == SKOG_OK, err.message);
  }
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  if (f) {
    check(sk_tyre_params_write(p, f, "fuzz") == SKOG_OK, "write");
    fclose(f);
    skog_tyre_params *q = NULL;
    check(skog_tyre_params_load_memory(text, len, "rt.tir", &q, &err) == SKOG_OK, err.message);
    for (size_t i = 0; i < n; i++) {
      sk_tyre_key_info k;
      double a, b;
      sk_tyre_key_info_at(i, &k);
      skog_tyre_params_get(p, k.name, &a);
      skog_tyre_params_get(q, k.name, &b);
      check(memcmp(&a, &b, sizeof a) == 0, "round trip changed a value");
    }
    skog_tyre_params_free(q);
    free(text);
  }
  skog_tyre_params_free(p);
  return 0;
}
