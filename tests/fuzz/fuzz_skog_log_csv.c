/* libFuzzer target: skog-log csv over arbitrary bytes, every row of the
 * first channel and of SKOG_TYRES formatted (fuzz_skog_log.h). */
#include "fuzz_skog_log.h"

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size) {
  sl_csv(ctx, data, size, "SKOG_TYRES");
  char channel[SL_LOG_MAX_CHANNEL + 1];
  first_channel(data, size, channel);
  if (channel[0] && strcmp(channel, "SKOG_TYRES") != 0) sl_csv(ctx, data, size, channel);
}
