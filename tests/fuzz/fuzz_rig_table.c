/* libFuzzer target: the measured-table parser of skog-rig and skog-fit
 * (tools/rig-common/rig_table.c, docs/formats/tables.md), included whole.
 *
 * Any bytes: never a crash, a leak or undefined behaviour. A failure fills
 * the error with its own code and a one-line message that starts
 * "fuzz.csv:LINE:". A success is a table with a header, a units row, at
 * least one data row of finite SI values, a strictly increasing first
 * column and a known unit in every column. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/rig-common/rig_table.c"

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "fuzz_rig_table: %s\n", what);
    abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  skog_error err = {0, ""};
  rig_table *t = NULL;
  int rc = rig_table_parse((const char *)data, size, "fuzz.csv", &t, &err);
  if (rc != SKOG_OK) {
    check(rc < 0 && t == NULL, "a failure returned a table");
    check(err.code == rc, "error code differs from the return value");
    check(strncmp(err.message, "fuzz.csv", 8) == 0, "message does not name the file");
    check(err.message[8] == ':' , "message has no line");
    check(strchr(err.message, '\n') == NULL, "message is not one line");
    return 0;
  }
  check(t != NULL && t->ncol >= 1 && t->nrow >= 1, "success without rows");
  check(t->header_line >= 1 && t->units_line > t->header_line, "header and units lines");
  for (int c = 0; c < t->ncol; c++) {
    int dim;
    double scale;
    check(rig_unit_lookup(t->col[c].unit, &dim, &scale) == 0 && dim == t->col[c].dim &&
              scale == t->col[c].scale, "a column's unit");
  }
  for (size_t r = 0; r < t->nrow; r++) {
    for (int c = 0; c < t->ncol; c++) check(isfinite(rig_table_at(t, r, c)), "a value is not finite");
    check(r == 0 || rig_table_at(t, r, 0) > rig_table_at(t, r - 1, 0), "first column not increasing");
    check(t->line[r] > t->units_line && (r == 0 || t->line[r] > t->line[r - 1]), "row lines");
  }
  for (int a = 0; a < t->nattr; a++) {
    double v;
    skog_error e = {0, ""};
    /* every lookup is safe, whatever the value */
    (void)rig_table_attr_quantity(t, t->attr[a].key, RIG_DIM_LENGTH, 0, &v, &e);
    check(rig_table_attr(t, t->attr[a].key) != NULL, "attribute lookup");
  }
  int idx;
  (void)rig_table_column(t, "fz", RIG_DIM_FORCE, 1, &idx, &err);
  rig_table_free(t);
  return 0;
}
