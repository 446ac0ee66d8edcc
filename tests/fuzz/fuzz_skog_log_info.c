/* libFuzzer target: skog-log info (the reader, every record's decode and
 * the problems found) over arbitrary bytes (fuzz_skog_log.h). */
#include "fuzz_skog_log.h"

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size) { sl_info(ctx, data, size); }
