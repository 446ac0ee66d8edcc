/* libFuzzer target: skog-log plot's data collection (all but the gnuplot
 * call) of the first channel against time and distance, over arbitrary
 * bytes (fuzz_skog_log.h). */
#include "fuzz_skog_log.h"

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size) {
  char channel[SL_LOG_MAX_CHANNEL + 1];
  first_channel(data, size, channel);
  if (!channel[0]) return;
  const char *fields[] = {"fz", "utime", "deflection[0]", "bogie_pitch"};
  sl_plot_data pd;
  for (int against = 0; against < 2; against++)
    if (sl_plot_collect(ctx, data, size, channel, fields, 4, against, &pd) == 0) sl_plot_data_free(&pd);
}
