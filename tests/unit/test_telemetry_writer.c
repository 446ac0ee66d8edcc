/* The threaded log writer (tools/telemetry/log_writer.h): with the
 * smallest ring, tens of thousands of messages of every size, some larger
 * than half the ring (written on the publisher's thread), come out of the
 * writer thread all present, in order, byte for byte, as LCM log records;
 * the writer never drops (a full ring makes the publisher wait); a disk
 * that fills up makes put and close report it; closing right after opening
 * leaves a valid empty log. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "log_writer.h"
#include "sl_log.h"
#include "test_util.h"

static char dir[64];

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/skog-writer-test-XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

/* Message k: its length, and byte i of it, both from k alone. */
static size_t msg_len(unsigned k) {
  unsigned h = k * 2654435761u;
  if (k % 97 == 0) return 20000 + h % 5000; /* over half of the 32 KiB ring */
  return h % 3000;                          /* 0 to 3 kB, as telemetry is */
}
static uint8_t msg_byte(unsigned k, size_t i) { return (uint8_t)(k * 31 + i * 7); }

static void test_order_and_content(void **state) {
  (void)state;
  char path[128], why[256];
  snprintf(path, sizeof path, "%s/w.lcm", dir);
  tel_writer *w = NULL;
  assert_int_equal(tel_writer_open(path, 1, &w, why, sizeof why), 0); /* rounds up to 32 KiB */
  const unsigned n = 20000;
  uint8_t *buf = malloc(30000);
  for (unsigned k = 0; k < n; k++) {
    size_t len = msg_len(k);
    for (size_t i = 0; i < len; i++) buf[i] = msg_byte(k, i);
    char ch[32];
    snprintf(ch, sizeof ch, "CH_%u", k % 5);
    assert_int_equal(tel_writer_put(w, ch, buf, len), 0);
  }
  free(buf);
  assert_int_equal(tel_writer_close(w), 0);

  const uint8_t *b;
  size_t len;
  size_t shrunk; /* the length the file had if it was cut while read */
  assert_int_equal(sl_read_file(path, &b, &len, &shrunk), 0);
  sl_log log;
  sl_log_init(&log, b, len);
  sl_record r;
  sl_issue is;
  unsigned k = 0;
  int64_t last_ts = 0;
  int kind;
  while ((kind = sl_log_next(&log, &r, &is)) != SL_END) {
    assert_int_equal(kind, SL_RECORD); /* nothing skipped, nothing cut */
    assert_true(k < n);
    char ch[32];
    snprintf(ch, sizeof ch, "CH_%u", k % 5);
    assert_int_equal(r.channel_len, strlen(ch));
    assert_memory_equal(r.channel, ch, r.channel_len);
    assert_int_equal(r.eventnum, k);
    assert_true(r.timestamp >= last_ts); /* stamped in publishing order */
    last_ts = r.timestamp;
    assert_int_equal(r.data_len, msg_len(k));
    for (size_t i = 0; i < r.data_len; i++)
      if (r.data[i] != msg_byte(k, i)) fail_msg("message %u byte %zu", k, i);
    k++;
  }
  assert_int_equal(k, n);
  sl_free_file(b);
}

static void test_empty_log(void **state) {
  (void)state;
  char path[128], why[256];
  snprintf(path, sizeof path, "%s/empty.lcm", dir);
  tel_writer *w = NULL;
  assert_int_equal(tel_writer_open(path, 0, &w, why, sizeof why), 0);
  assert_int_equal(tel_writer_close(w), 0);
  assert_int_equal(access(path, F_OK), 0);
  assert_int_equal(tel_writer_close(NULL), 0);
}

static void test_failures(void **state) {
  (void)state;
  char why[256] = "";
  tel_writer *w = (tel_writer *)why;
  assert_int_equal(tel_writer_open("/nonexistent-skog-dir/x.lcm", 0, &w, why, sizeof why), -1);
  assert_null(w);
  assert_non_null(strstr(why, "/nonexistent-skog-dir/x.lcm"));
  /* A full disk: writes fail when the writer flushes; put reports it once
   * it is known, and close reports it in any case. */
  if (access("/dev/full", W_OK) != 0) return;
  assert_int_equal(tel_writer_open("/dev/full", 0, &w, why, sizeof why), 0);
  uint8_t buf[2000];
  memset(buf, 1, sizeof buf);
  int failed = 0;
  for (int k = 0; k < 5000 && !failed; k++) failed = tel_writer_put(w, "X", buf, sizeof buf) != 0;
  (void)failed; /* whether put saw it yet depends on the writer's timing */
  assert_int_equal(tel_writer_close(w), -1);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_order_and_content),
      cmocka_unit_test(test_empty_log),
      cmocka_unit_test(test_failures),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
