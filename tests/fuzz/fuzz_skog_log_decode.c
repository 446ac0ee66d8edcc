/* libFuzzer target: skog-log's bounded decoder on arbitrary bytes as one
 * message of each type it knows, with every column named
 * (fuzz_skog_log.h). */
#include "fuzz_skog_log.h"

static int count_value(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  (void)f;
  size_t *n = user;
  *n += v->prim == SL_STRING ? v->len : 1;
  return 0;
}

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size) {
  const sl_registry *reg = ctx->reg;
  for (size_t t = 0; t < reg->ntypes; t++) {
    sl_shape shape;
    char why[128];
    size_t n = 0;
    if (sl_walk(&reg->types[t], data, size, &shape, count_value, &n, why, sizeof why) == 0) {
      char name[160];
      for (uint64_t c = 0; c < shape.ncolumns && c < 64; c++)
        sl_column_name(&reg->types[t], &shape, c, name, sizeof name);
    }
  }
}
