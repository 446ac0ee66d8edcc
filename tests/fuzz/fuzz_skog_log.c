/* libFuzzer target: skog-log over arbitrary bytes. Every command but the
 * gnuplot call runs on the input as a log (info, csv of the first channel
 * and of SKOG_TYRES, stats, plot's data collection against time and
 * distance), and the bounded decoder runs on the input as a bare message
 * of every type. Nothing may crash, read outside the input, leak, or
 * allocate beyond libFuzzer's -malloc_limit_mb (make fuzz-smoke sets
 * 1024 MB; a hostile array length must cost nothing). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

static int count_value(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)column;
  (void)f;
  size_t *n = user;
  *n += v->prim == SL_STRING ? v->len : 1;
  return 0;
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
  sl_info(&ctx, data, size);
  sl_stats(&ctx, data, size, NULL);
  sl_csv(&ctx, data, size, "SKOG_TYRES");

  /* The first record's channel, whatever it is. */
  sl_log log;
  sl_log_init(&log, data, size);
  sl_record r;
  sl_issue is;
  int k;
  char channel[SL_LOG_MAX_CHANNEL + 1] = "";
  while ((k = sl_log_next(&log, &r, &is)) != SL_END)
    if (k == SL_RECORD) {
      memcpy(channel, r.channel, r.channel_len);
      channel[r.channel_len] = 0;
      break;
    }
  if (channel[0]) {
    sl_csv(&ctx, data, size, channel);
    const char *fields[] = {"fz", "utime", "deflection[0]", "bogie_pitch"};
    sl_plot_data pd;
    for (int against = 0; against < 2; against++)
      if (sl_plot_collect(&ctx, data, size, channel, fields, 4, against, &pd) == 0)
        sl_plot_data_free(&pd);
  }

  /* The input as one message of each type. */
  for (size_t t = 0; t < reg.ntypes; t++) {
    sl_shape shape;
    char why[128];
    size_t n = 0;
    if (sl_walk(&reg.types[t], data, size, &shape, count_value, &n, why, sizeof why) == 0) {
      char name[160];
      for (uint64_t c = 0; c < shape.ncolumns && c < 64; c++)
        sl_column_name(&reg.types[t], &shape, c, name, sizeof name);
    }
  }
  return 0;
}
