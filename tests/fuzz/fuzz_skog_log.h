/* The skog-log libFuzzer targets, split so that each reaches 10^7
 * executions within an hour (one target running every command on every
 * input managed 414 a second):
 *
 *   fuzz_skog_log_info    info: the reader, every record decoded, problems
 *   fuzz_skog_log_stats   stats of every channel
 *   fuzz_skog_log_plot    plot's data collection against time and distance
 *   fuzz_skog_log_csv     csv (every row formatted) of the first channel
 *                         and of SKOG_TYRES
 *   fuzz_skog_log_decode  the bounded decoder on the input as a bare
 *                         message of every type
 *
 * A target includes this file and defines fuzz_one(ctx, data, size).
 * Nothing may crash, read outside the input, leak, or allocate beyond
 * libFuzzer's -malloc_limit_mb (a hostile array length must cost nothing). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

static void fuzz_one(sl_ctx *ctx, const uint8_t *data, size_t size);

/* The first record's channel, whatever it is ("" when none). */
static void first_channel(const uint8_t *data, size_t size, char channel[SL_LOG_MAX_CHANNEL + 1]) {
  sl_log log;
  sl_log_init(&log, data, size);
  sl_record r;
  sl_issue is;
  int k;
  channel[0] = 0;
  while ((k = sl_log_next(&log, &r, &is)) != SL_END)
    if (k == SL_RECORD) {
      memcpy(channel, r.channel, r.channel_len);
      channel[r.channel_len] = 0;
      return;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* Built once: the registry is read-only after init. */
  static sl_registry reg;
  static FILE *null;
  static int ready;
  if (!ready) {
    if (sl_registry_init(&reg) != 0) abort();
    null = fopen("/dev/null", "w");
    if (!null) abort();
    ready = 1;
  }
  sl_ctx ctx = {null, null, &reg, "fuzz", ""};
  fuzz_one(&ctx, data, size);
  return 0;
}
