/* libFuzzer target: skog-log stats of every channel over arbitrary bytes
 * (fuzz_skog_log.h). */
#include "fuzz_skog_log.h"

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size) { sl_stats(ctx, data, size, NULL); }
