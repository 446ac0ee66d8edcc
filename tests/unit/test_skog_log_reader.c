/* skog-log's reader and decoder against logs built byte by byte: valid
 * records come back exactly; a truncated final record, garbage, and bad
 * channel or data lengths are each reported and skipped with the records
 * around them kept; messages encoded by lcm-gen's C decode to the same
 * values through the bounded walker, which rejects every truncation,
 * absurd or negative array lengths, bad strings and trailing bytes; the
 * commands (info, csv, stats) run on damaged logs; numbers print in the
 * shortest form that reads back exactly. */
#include <stdlib.h>
#include <string.h>

#include "skog_machine_state_t.h"
#include "skog_run_info_t.h"
#include "skog_tyre_elements_t.h"
#include "skog_tyre_forces_t.h"
#include "sl_cmd.h"
#include "test_util.h"

/* --- building logs ----------------------------------------------------- */

typedef struct {
  uint8_t *b;
  size_t n, cap;
} bytes;

static void put(bytes *o, const void *p, size_t n) {
  if (o->n + n > o->cap) {
    o->cap = (o->n + n) * 2 + 64;
    o->b = realloc(o->b, o->cap);
    assert_non_null(o->b);
  }
  memcpy(o->b + o->n, p, n);
  o->n += n;
}

static void put_be(bytes *o, uint64_t v, int n) {
  uint8_t b[8];
  for (int i = 0; i < n; i++) b[i] = (uint8_t)(v >> (8 * (n - 1 - i)));
  put(o, b, (size_t)n);
}

/* One record; returns its offset. */
static size_t record(bytes *o, int64_t num, int64_t ts, const char *ch, const void *d, size_t n) {
  size_t at = o->n;
  put_be(o, SL_LOG_MAGIC, 4);
  put_be(o, (uint64_t)num, 8);
  put_be(o, (uint64_t)ts, 8);
  put_be(o, strlen(ch), 4);
  put_be(o, n, 4);
  put(o, ch, strlen(ch));
  put(o, d, n);
  return at;
}

static void set_be32(uint8_t *p, uint32_t v) {
  p[0] = (uint8_t)(v >> 24), p[1] = (uint8_t)(v >> 16), p[2] = (uint8_t)(v >> 8), p[3] = (uint8_t)v;
}

/* A deterministic generator of test values. */
static double uniform(unsigned long *s) {
  *s = *s * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*s >> 11) / 9007199254740992.0;
}

/* A skog.tyre_forces_t of n tyres with distinct values, encoded by lcm-gen. */
typedef struct {
  skog_tyre_forces_t m;
  double cols[25][64];
  int32_t ints[2][64];
  uint8_t *enc;
  int size;
} tyres_msg;

static double **tyre_cols(skog_tyre_forces_t *m, int c) {
  double **p[25] = {&m->force_x, &m->force_y, &m->force_z, &m->moment_x, &m->moment_y,
                    &m->moment_z, &m->fx, &m->fy, &m->fz, &m->mx, &m->my, &m->mz,
                    &m->slip_ratio, &m->slip_angle, &m->deflection, &m->rolling_radius,
                    &m->area_superellipse, &m->area_elements, &m->mean_pressure, &m->contact_x,
                    &m->contact_y, &m->contact_z, &m->normal_x, &m->normal_y, &m->normal_z};
  return p[c];
}

static void make_tyres(tyres_msg *t, int n, unsigned long seed) {
  memset(t, 0, sizeof *t);
  t->m.utime = 1234567;
  t->m.step = 1234;
  t->m.distance = 1.25;
  t->m.ntyres = (int16_t)n;
  for (int c = 0; c < 25; c++) {
    *tyre_cols(&t->m, c) = t->cols[c];
    for (int i = 0; i < n; i++) t->cols[c][i] = (uniform(&seed) - 0.5) * 1e5;
  }
  t->m.elements_in_contact = t->ints[0];
  t->m.flags = t->ints[1];
  for (int i = 0; i < n; i++) t->ints[0][i] = 40 + i, t->ints[1][i] = i % 8;
  t->size = skog_tyre_forces_t_encoded_size(&t->m);
  t->enc = malloc((size_t)t->size);
  assert_int_equal(skog_tyre_forces_t_encode(t->enc, 0, t->size, &t->m), t->size);
}

/* --- the registry ---------------------------------------------------------- */

static void test_registry(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const char *names[] = {"skog.tyre_forces_t", "skog.tyre_elements_t", "skog.machine_state_t",
                         "skog.run_info_t"};
  for (size_t i = 0; i < 4; i++) {
    const sl_type *t = sl_registry_find_name(&reg, names[i]);
    assert_non_null(t);
    assert_true(t->decodable);
    assert_ptr_equal(sl_registry_find(&reg, t->fingerprint), t);
  }
  const sl_type *tf = sl_registry_find_name(&reg, "skog.tyre_forces_t");
  assert_int_equal(tf->fingerprint, __skog_tyre_forces_t_get_hash());
  assert_int_equal(tf->nfields, skog_tyre_forces_t_num_fields());
  assert_int_equal(tf->utime_field, 0);
  assert_int_equal(tf->distance_field, 2);
  /* Every array's length is field 3, ntyres (found through the sentinels). */
  assert_string_equal(tf->fields[3].name, "ntyres");
  for (int i = 4; i < tf->nfields; i++) {
    assert_int_equal(tf->fields[i].ndim, 1);
    assert_int_equal(tf->fields[i].dim_field[0], 3);
  }
  const sl_type *ms = sl_registry_find_name(&reg, "skog.machine_state_t");
  assert_string_equal(ms->fields[4].name, "position");
  assert_int_equal(ms->fields[4].dim_field[0], -1);
  assert_int_equal(ms->fields[4].dim_size[0], 3);
  assert_int_equal(sl_registry_find_name(&reg, "skog.run_info_t")->utime_field, -1);
  assert_null(sl_registry_find(&reg, 0x1234));
  sl_registry_free(&reg);
}

/* --- the walker ------------------------------------------------------------ */

typedef struct {
  sl_value v[4096];
  uint64_t n;
} collected;

static int collect(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)f;
  collected *c = user;
  assert_int_equal(column, c->n);
  if (c->n < 4096) c->v[c->n] = *v;
  c->n++;
  return 0;
}

static void test_walk_roundtrip(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const sl_type *tf = sl_registry_find_name(&reg, "skog.tyre_forces_t");
  const int sizes[] = {0, 1, 8, 64};
  collected *c = malloc(sizeof *c);
  for (size_t s = 0; s < 4; s++) {
    int n = sizes[s];
    tyres_msg t;
    make_tyres(&t, n, 7 + s);
    sl_shape shape;
    char why[128] = "";
    c->n = 0;
    assert_int_equal(sl_walk(tf, t.enc, (size_t)t.size, &shape, collect, c, why, sizeof why), 0);
    /* utime, step, distance, ntyres, 25 double and 2 int arrays of n. */
    assert_int_equal(shape.ncolumns, 4 + 27 * (uint64_t)n);
    assert_int_equal(c->n, shape.ncolumns);
    assert_int_equal(c->v[0].i, 1234567);
    assert_int_equal(c->v[1].i, 1234);
    assert_true(c->v[2].d == 1.25);
    assert_int_equal(c->v[3].i, n);
    for (int col = 0; col < 25; col++)
      for (int i = 0; i < n; i++) /* bit for bit: the walker reads what lcm-gen wrote */
        assert_memory_equal(&c->v[4 + col * n + i].d, &t.cols[col][i], sizeof(double));
    for (int i = 0; i < n; i++) {
      assert_int_equal(c->v[4 + 25 * n + i].i, 40 + i);
      assert_int_equal(c->v[4 + 26 * n + i].i, i % 8);
    }
    /* lcm-gen's own decoder agrees on the same bytes. */
    skog_tyre_forces_t d;
    memset(&d, 0, sizeof d);
    assert_int_equal(skog_tyre_forces_t_decode(t.enc, 0, t.size, &d), t.size);
    for (int i = 0; i < n; i++) assert_true(d.fz[i] == t.cols[8][i]);
    skog_tyre_forces_t_decode_cleanup(&d);
    free(t.enc);
  }
  free(c);
  sl_registry_free(&reg);
}

static void test_walk_hostile_lengths(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const sl_type *tf = sl_registry_find_name(&reg, "skog.tyre_forces_t");
  tyres_msg t;
  make_tyres(&t, 8, 3);
  char why[128];
  /* ntyres is bytes 32-33: fingerprint, utime, step, distance before it. */
  const struct { uint16_t n; const char *why; } cases[] = {
      {0x7fff, "array longer"}, /* 32767 tyres: far more than the bytes left */
      {0xffff, "negative"},     /* -1 */
      {0x8000, "negative"},     /* -32768 */
      {9, ""},                  /* one tyre more than encoded: runs out somewhere */
      {7, "after the last"},    /* one fewer: bytes left over */
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    uint8_t *b = malloc((size_t)t.size);
    memcpy(b, t.enc, (size_t)t.size);
    b[32] = (uint8_t)(cases[k].n >> 8), b[33] = (uint8_t)cases[k].n;
    why[0] = 0;
    assert_int_equal(sl_walk(tf, b, (size_t)t.size, NULL, NULL, NULL, why, sizeof why), -1);
    if (!strstr(why, cases[k].why)) fail_msg("ntyres 0x%04x: '%s'", cases[k].n, why);
    free(b);
  }
  /* Every truncation fails, and reads nothing past its end (ASan). */
  for (int len = 0; len < t.size; len++) {
    uint8_t *b = malloc((size_t)(len ? len : 1));
    memcpy(b, t.enc, (size_t)len);
    assert_int_equal(sl_walk(tf, b, (size_t)len, NULL, NULL, NULL, why, sizeof why), -1);
    free(b);
  }
  /* Another type's fingerprint is not this type. */
  const sl_type *ms = sl_registry_find_name(&reg, "skog.machine_state_t");
  assert_int_equal(sl_walk(ms, t.enc, (size_t)t.size, NULL, NULL, NULL, why, sizeof why), -1);

  /* An element message claiming 2^31 - 1 elements. */
  const sl_type *te = sl_registry_find_name(&reg, "skog.tyre_elements_t");
  float f[4] = {1, 2, 3, 4};
  int16_t id[4] = {0, 0, 1, 1};
  int8_t in[4] = {0, 1, 0, 1};
  skog_tyre_elements_t e = {5, 6, 1, 2, 2, 4, id, id, f, f, f, f, f, f, f, in};
  int es = skog_tyre_elements_t_encoded_size(&e);
  uint8_t *eb = malloc((size_t)es);
  assert_int_equal(skog_tyre_elements_t_encode(eb, 0, es, &e), es);
  sl_shape shape;
  assert_int_equal(sl_walk(te, eb, (size_t)es, &shape, NULL, NULL, why, sizeof why), 0);
  assert_int_equal(shape.ncolumns, 6 + 10 * 4); /* 6 scalars, 10 arrays of 4 */
  set_be32(eb + 8 + 8 + 8 + 2 + 2 + 2, 0x7fffffff);
  assert_int_equal(sl_walk(te, eb, (size_t)es, NULL, NULL, NULL, why, sizeof why), -1);
  assert_non_null(strstr(why, "disc: array longer"));
  free(eb);
  free(t.enc);
  sl_registry_free(&reg);
}

static void test_walk_strings(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const sl_type *ri = sl_registry_find_name(&reg, "skog.run_info_t");
  char *names[2] = {"front \"left\"", "rear"};
  skog_run_info_t r = {99, "skog 0.1.0", "valmet840", "skog", 0.001, 0, 0, 20, 2, names};
  int size = skog_run_info_t_encoded_size(&r);
  uint8_t *b = malloc((size_t)size);
  assert_int_equal(skog_run_info_t_encode(b, 0, size, &r), size);
  collected *c = malloc(sizeof *c);
  c->n = 0;
  char why[128];
  assert_int_equal(sl_walk(ri, b, (size_t)size, NULL, collect, c, why, sizeof why), 0);
  assert_int_equal(c->n, 11);
  assert_int_equal(c->v[1].len, strlen("skog 0.1.0"));
  assert_memory_equal(c->v[1].s, "skog 0.1.0", c->v[1].len);
  assert_memory_equal(c->v[9].s, names[0], strlen(names[0]));
  /* The CSV form doubles the quotes. */
  char *text = NULL;
  size_t tn = 0;
  FILE *m = open_memstream(&text, &tn);
  sl_print_value(m, &c->v[9]);
  fclose(m);
  assert_string_equal(text, "\"front \"\"left\"\"\"");
  free(text);
  /* software's length is at offset 16 (fingerprint, wall_utime). */
  const uint32_t bad_len[] = {0, 0x7fffffff, 0xffffffff, (uint32_t)size};
  for (size_t k = 0; k < 4; k++) {
    uint8_t *x = malloc((size_t)size);
    memcpy(x, b, (size_t)size);
    set_be32(x + 16, bad_len[k]);
    assert_int_equal(sl_walk(ri, x, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
    free(x);
  }
  /* A string without its NUL. */
  b[16 + 4 + strlen("skog 0.1.0")] = 'x';
  assert_int_equal(sl_walk(ri, b, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
  free(c);
  free(b);
  sl_registry_free(&reg);
}

static void test_column_names(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const sl_type *tf = sl_registry_find_name(&reg, "skog.tyre_forces_t");
  tyres_msg t;
  make_tyres(&t, 8, 1);
  sl_shape s;
  char why[128], name[64];
  assert_int_equal(sl_walk(tf, t.enc, (size_t)t.size, &s, NULL, NULL, why, sizeof why), 0);
  const struct { uint64_t col; const char *name; } want[] = {
      {0, "utime"}, {3, "ntyres"}, {4, "force_x[0]"}, {11, "force_x[7]"},
      {4 + 8 * 8 + 3, "fz[3]"}, {4 + 26 * 8 + 7, "flags[7]"}};
  for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
    assert_int_equal(sl_column_name(tf, &s, want[k].col, name, sizeof name), 0);
    assert_string_equal(name, want[k].name);
  }
  assert_int_equal(sl_column_name(tf, &s, s.ncolumns, name, sizeof name), -1);
  /* A fixed array. */
  const sl_type *ms = sl_registry_find_name(&reg, "skog.machine_state_t");
  double bog[2] = {0.1, -0.1}, spin[4] = {1, 2, 3, 4};
  skog_machine_state_t m = {1, 2, 3, 4, {5, 6, 7}, {0}, {0}, {0}, 0, 0, 2, bog, 4, spin};
  int size = skog_machine_state_t_encoded_size(&m);
  uint8_t *b = malloc((size_t)size);
  assert_int_equal(skog_machine_state_t_encode(b, 0, size, &m), size);
  assert_int_equal(sl_walk(ms, b, (size_t)size, &s, NULL, NULL, why, sizeof why), 0);
  assert_int_equal(sl_column_name(ms, &s, 6, name, sizeof name), 0);
  assert_string_equal(name, "position[2]");
  assert_int_equal(sl_column_name(ms, &s, s.ncolumns - 1, name, sizeof name), 0);
  assert_string_equal(name, "wheel_speed[3]");
  free(b);
  free(t.enc);
  sl_registry_free(&reg);
}

/* --- the log reader -------------------------------------------------------- */

typedef struct {
  int kind;          /* SL_RECORD or SL_ISSUE */
  size_t offset;
  char channel[32];
  int issue;
  size_t bytes;
} event;

/* Reads the whole log into at most 16 events. */
static int read_all(const bytes *o, event *ev) {
  sl_log log;
  sl_log_init(&log, o->b, o->n);
  sl_record r;
  sl_issue is;
  int n = 0, k;
  while ((k = sl_log_next(&log, &r, &is)) != SL_END) {
    assert_true(n < 16);
    memset(&ev[n], 0, sizeof ev[n]);
    ev[n].kind = k;
    if (k == SL_RECORD) {
      ev[n].offset = r.offset;
      memcpy(ev[n].channel, r.channel, r.channel_len < 31 ? r.channel_len : 31);
      /* Every record lies inside the buffer. */
      assert_true(r.data + r.data_len <= o->b + o->n);
    } else {
      ev[n].offset = is.offset;
      ev[n].issue = is.kind;
      ev[n].bytes = is.bytes;
    }
    n++;
  }
  return n;
}

static void three(bytes *o, size_t at[3]) {
  memset(o, 0, sizeof *o);
  at[0] = record(o, 0, 100, "A", "0123456789", 10);
  at[1] = record(o, 1, 200, "BB", "abc", 3);
  at[2] = record(o, 2, 300, "CCC", "xyzxyzxyz", 9);
}

static void test_log_valid(void **state) {
  (void)state;
  bytes o;
  size_t at[3];
  three(&o, at);
  sl_log log;
  sl_log_init(&log, o.b, o.n);
  sl_record r;
  sl_issue is;
  assert_int_equal(sl_log_next(&log, &r, &is), SL_RECORD);
  assert_int_equal(r.eventnum, 0);
  assert_int_equal(r.timestamp, 100);
  assert_int_equal(r.channel_len, 1);
  assert_int_equal(r.data_len, 10);
  assert_memory_equal(r.data, "0123456789", 10);
  assert_int_equal(sl_log_next(&log, &r, &is), SL_RECORD);
  assert_int_equal(r.timestamp, 200);
  assert_int_equal(sl_log_next(&log, &r, &is), SL_RECORD);
  assert_memory_equal(r.channel, "CCC", 3);
  assert_int_equal(sl_log_next(&log, &r, &is), SL_END);
  sl_log_init(&log, o.b, 0);
  assert_int_equal(sl_log_next(&log, &r, &is), SL_END);
  free(o.b);
}

static void test_log_truncated(void **state) {
  (void)state;
  bytes o;
  size_t at[3];
  three(&o, at);
  size_t full = o.n;
  /* The last record cut anywhere: in its magic, header, channel or data. */
  for (size_t len = at[2] + 1; len < full; len++) {
    o.n = len;
    event ev[16];
    int n = read_all(&o, ev);
    assert_int_equal(n, 3);
    assert_int_equal(ev[0].kind, SL_RECORD);
    assert_int_equal(ev[1].kind, SL_RECORD);
    assert_int_equal(ev[2].kind, SL_ISSUE);
    assert_int_equal(ev[2].issue, SL_ISSUE_TRUNCATED);
    assert_int_equal(ev[2].offset, at[2]);
    assert_int_equal(ev[2].bytes, len - at[2]);
  }
  free(o.b);
}

static void test_log_garbage_and_bad_lengths(void **state) {
  (void)state;
  event ev[16];
  /* Garbage between records. */
  bytes o;
  memset(&o, 0, sizeof o);
  size_t a = record(&o, 0, 1, "A", "1234", 4);
  size_t g = o.n;
  put(&o, "hello", 5);
  record(&o, 1, 2, "B", "5678", 4);
  int n = read_all(&o, ev);
  assert_int_equal(n, 3);
  assert_int_equal(ev[0].offset, a);
  assert_int_equal(ev[1].issue, SL_ISSUE_SKIPPED);
  assert_int_equal(ev[1].offset, g);
  assert_int_equal(ev[1].bytes, 5);
  assert_string_equal(ev[2].channel, "B");
  free(o.b);

  /* The middle record's lengths bad in every way: it alone is skipped. */
  const struct { int field; uint32_t v; } bad[] = {
      {24, 0x7fffffff}, /* data length 2 GiB */
      {24, 0xffffffff}, /* data length -1 */
      {24, 0x80000000}, /* data length INT32_MIN */
      {20, 0},          /* empty channel */
      {20, 300},        /* channel longer than the limit */
      {20, 0xffffffff}, /* channel length -1 */
      {0, 0xdeadbeef},  /* no magic */
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    size_t at[3];
    three(&o, at);
    set_be32(o.b + at[1] + bad[k].field, bad[k].v);
    n = read_all(&o, ev);
    assert_int_equal(n, 3);
    assert_string_equal(ev[0].channel, "A");
    assert_int_equal(ev[1].kind, SL_ISSUE);
    assert_int_equal(ev[1].issue, SL_ISSUE_SKIPPED);
    assert_int_equal(ev[1].offset, at[1]);
    assert_int_equal(ev[1].bytes, at[2] - at[1]);
    assert_string_equal(ev[2].channel, "CCC");
    free(o.b);
  }
  /* A channel name with a control byte. */
  size_t at[3];
  three(&o, at);
  o.b[at[1] + SL_LOG_HEADER] = '\n';
  n = read_all(&o, ev);
  assert_int_equal(n, 3);
  assert_int_equal(ev[1].issue, SL_ISSUE_SKIPPED);
  free(o.b);
  /* A data length one too long swallows the next magic byte: the record
   * comes back (its data will not decode), the next is skipped, the third kept. */
  three(&o, at);
  set_be32(o.b + at[0] + 24, 11);
  n = read_all(&o, ev);
  assert_int_equal(n, 3);
  assert_string_equal(ev[0].channel, "A");
  assert_int_equal(ev[1].issue, SL_ISSUE_SKIPPED);
  assert_string_equal(ev[2].channel, "CCC");
  free(o.b);
  /* Nothing but garbage. */
  memset(&o, 0, sizeof o);
  put(&o, "not an LCM log at all, just text\n", 33);
  n = read_all(&o, ev);
  assert_int_equal(n, 1);
  assert_int_equal(ev[0].issue, SL_ISSUE_SKIPPED);
  assert_int_equal(ev[0].bytes, 33);
  free(o.b);
}

/* --- the commands on a damaged log ---------------------------------------- */

static char *run_cmd(int which, const bytes *o, const char *channel, int *rc, char *why) {
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  char *text = NULL, *warn = NULL;
  size_t tn = 0, wn = 0;
  FILE *out = open_memstream(&text, &tn), *err = open_memstream(&warn, &wn);
  sl_ctx ctx = {out, err, &reg, "test.lcm", ""};
  if (which == 0) *rc = sl_info(&ctx, o->b, o->n);
  else if (which == 1) *rc = sl_csv(&ctx, o->b, o->n, channel);
  else *rc = sl_stats(&ctx, o->b, o->n, channel);
  fclose(out);
  fclose(err);
  snprintf(why, 256, "%s|%s", ctx.why, warn);
  free(warn);
  sl_registry_free(&reg);
  return text;
}

static void damaged_log(bytes *o) {
  memset(o, 0, sizeof *o);
  for (int k = 0; k < 10; k++) {
    tyres_msg t;
    make_tyres(&t, 8, (unsigned long)k);
    t.m.utime = 1000 * (k + 1);
    t.m.step = k;
    free(t.enc);
    t.size = skog_tyre_forces_t_encoded_size(&t.m);
    t.enc = malloc((size_t)t.size);
    skog_tyre_forces_t_encode(t.enc, 0, t.size, &t.m);
    if (k == 4) t.enc[32] = 0x7f; /* an absurd tyre count: rejected, alone */
    record(o, k, 1000000 + k, "SKOG_TYRES", t.enc, (size_t)t.size);
    free(t.enc);
  }
  uint8_t alien[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 9};
  record(o, 10, 1000011, "SOMEONE_ELSE", alien, sizeof alien);
  record(o, 11, 1000012, "SKOG_TYRES", "cut", 3);
  o->n -= 2; /* the final record cut */
}

static void test_commands_on_damage(void **state) {
  (void)state;
  bytes o;
  damaged_log(&o);
  int rc;
  char why[256];
  char *text = run_cmd(0, &o, NULL, &rc, why);
  assert_int_equal(rc, 0);
  /* SKOG_TYRES: 10 records, 1 bad; the unknown channel listed. */
  char *line = strstr(text, "\nSKOG_TYRES ");
  assert_non_null(line);
  char type[64];
  unsigned long long count, badn;
  assert_int_equal(sscanf(line, " SKOG_TYRES %63s %*s %llu %llu", type, &count, &badn), 3);
  assert_string_equal(type, "skog.tyre_forces_t");
  assert_int_equal(count, 10);
  assert_int_equal(badn, 1);
  line = strstr(text, "\nSOMEONE_ELSE ");
  assert_non_null(line);
  assert_non_null(strstr(line, "unknown"));
  assert_non_null(strstr(text, "truncated final record"));
  /* The missing step 4 is a gap of 2 ms in a 1 ms channel. */
  assert_non_null(strstr(text, "SKOG_TYRES: 1 gaps"));
  assert_non_null(strstr(why, "truncated final record"));
  free(text);

  /* csv keeps the 9 good rows and says what it skipped. */
  text = run_cmd(1, &o, "SKOG_TYRES", &rc, why);
  assert_int_equal(rc, 0);
  int lines = 0;
  for (char *p = text; *p; p++) lines += *p == '\n';
  assert_int_equal(lines, 1 + 9);
  assert_true(strncmp(text, "log_timestamp,utime,step,distance,ntyres,force_x[0],", 52) == 0);
  assert_non_null(strstr(why, "1 bad"));
  free(text);
  text = run_cmd(1, &o, "NOPE", &rc, why);
  assert_int_equal(rc, 1);
  assert_non_null(strstr(why, "no channel NOPE (channels: SKOG_TYRES, SOMEONE_ELSE)"));
  free(text);
  text = run_cmd(1, &o, "SOMEONE_ELSE", &rc, why);
  assert_int_equal(rc, 1);
  assert_non_null(strstr(why, "not a type skog-log knows"));
  free(text);

  /* stats over the 9: step is 0..9 without 4. */
  text = run_cmd(2, &o, "SKOG_TYRES", &rc, why);
  assert_int_equal(rc, 0);
  line = strstr(text, "\n  step ");
  assert_non_null(line);
  double mn, mean, mx;
  assert_int_equal(sscanf(line, " step %llu %lf %lf %lf", &count, &mn, &mean, &mx), 4);
  assert_int_equal(count, 9);
  assert_true(mn == 0 && mx == 9);
  assert_near(mean, 41.0 / 9, 1e-12); /* (45 - 4) / 9 */
  free(text);
  free(o.b);
}

/* A channel whose arrays change length: one table, as wide as the longest
 * message, the cells a shorter one lacks left empty. */
static void test_csv_variable_arrays(void **state) {
  (void)state;
  bytes o;
  memset(&o, 0, sizeof o);
  const int counts[3] = {2, 4, 0};
  for (int m = 0; m < 3; m++) {
    float f[4] = {0.5f, 1.5f, 2.5f, 3.5f};
    int16_t id[4] = {7, 8, 9, 10};
    int8_t in[4] = {1, 1, 1, 1};
    skog_tyre_elements_t e = {1000 * (m + 1), m, 3, 5, 72, counts[m], id, id, f, f, f, f, f, f, f, in};
    int size = skog_tyre_elements_t_encoded_size(&e);
    uint8_t *b = malloc((size_t)size);
    assert_int_equal(skog_tyre_elements_t_encode(b, 0, size, &e), size);
    record(&o, m, 100 + m, "SKOG_ELEMENTS_3", b, (size_t)size);
    free(b);
  }
  int rc;
  char why[256];
  char *text = run_cmd(1, &o, "SKOG_ELEMENTS_3", &rc, why);
  assert_int_equal(rc, 0);
  char *lines[4] = {text, NULL, NULL, NULL};
  for (int l = 1; l < 4; l++) {
    lines[l] = strchr(lines[l - 1], '\n');
    assert_non_null(lines[l]);
    *lines[l]++ = 0;
  }
  /* log_timestamp, 6 scalars, 10 arrays of 4 columns: 47 cells a line. */
  for (int l = 0; l < 4; l++) {
    int cells = 1;
    for (char *p = lines[l]; *p && *p != '\n'; p++) cells += *p == ',';
    assert_int_equal(cells, 47);
  }
  assert_non_null(strstr(lines[0], ",nelements,disc[0],disc[1],disc[2],disc[3],index[0],"));
  /* Two elements: disc 7 and 8, then two empty cells before index[0]. */
  assert_non_null(strstr(lines[1], ",2,7,8,,,7,8,,,0.5,1.5,,,"));
  assert_non_null(strstr(lines[2], ",4,7,8,9,10,7,8,9,10,0.5,1.5,2.5,3.5,"));
  assert_non_null(strstr(lines[3], ",0,,,,,,,,,"));
  free(text);
  /* stats counts each column over the messages that have it. */
  text = run_cmd(2, &o, "SKOG_ELEMENTS_3", &rc, why);
  assert_int_equal(rc, 0);
  unsigned long long n;
  assert_int_equal(sscanf(strstr(text, "\n  disc[1] "), " disc[1] %llu", &n), 1);
  assert_int_equal(n, 2);
  assert_int_equal(sscanf(strstr(text, "\n  disc[3] "), " disc[3] %llu", &n), 1);
  assert_int_equal(n, 1);
  free(text);
  free(o.b);
}

/* plot's lines carry the run's tyre names ("fz[1] rear") and its y axis
 * the fields with their units; without a run message the names stay. */
static void test_plot_labels(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  bytes o;
  memset(&o, 0, sizeof o);
  char *names[2] = {"front", "rear"};
  skog_run_info_t r = {99, "skog 0.1.0", "valmet840", "skog", 0.001, 0, 0, 20, 2, names};
  int size = skog_run_info_t_encoded_size(&r);
  uint8_t *b = malloc((size_t)size);
  assert_int_equal(skog_run_info_t_encode(b, 0, size, &r), size);
  record(&o, 0, 100, "SKOG_RUN", b, (size_t)size);
  free(b);
  size_t without_run = o.n;
  tyres_msg t;
  make_tyres(&t, 2, 7);
  record(&o, 1, 101, "SKOG_TYRES", t.enc, (size_t)t.size);
  bytes only = {NULL, 0, 0};
  put(&only, o.b + without_run, o.n - without_run);
  sl_ctx ctx = {NULL, NULL, &reg, "test.lcm", ""};
  const char *fields[] = {"fz", "slip_ratio"};
  sl_plot_data pd;
  assert_int_equal(sl_plot_collect(&ctx, o.b, o.n, "SKOG_TYRES", fields, 2, SL_AGAINST_TIME, &pd), 0);
  assert_int_equal(pd.ncols, 4);
  assert_string_equal(pd.names[0], "fz[0] front");
  assert_string_equal(pd.names[1], "fz[1] rear");
  assert_string_equal(pd.names[3], "slip_ratio[1] rear");
  assert_string_equal(pd.ylabel, "fz (N), slip_ratio (-)");
  sl_plot_data_free(&pd);
  assert_int_equal(sl_plot_collect(&ctx, only.b, only.n, "SKOG_TYRES", fields, 1, SL_AGAINST_TIME, &pd), 0);
  assert_string_equal(pd.names[1], "fz[1]");
  assert_string_equal(pd.ylabel, "fz (N)");
  sl_plot_data_free(&pd);
  free(t.enc);
  free(only.b);
  free(o.b);
  sl_registry_free(&reg);
}

static void test_format(void **state) {
  (void)state;
  char b[40];
  sl_format_double(b, sizeof b, 0.1);
  assert_string_equal(b, "0.1");
  sl_format_double(b, sizeof b, 1.0 / 3);
  assert_true(strtod(b, NULL) == 1.0 / 3);
  sl_format_float(b, sizeof b, 0.1f);
  assert_string_equal(b, "0.1");
  unsigned long s = 99;
  for (int k = 0; k < 10000; k++) {
    double v = (uniform(&s) - 0.5) * pow(10, (int)(uniform(&s) * 600) - 300);
    sl_format_double(b, sizeof b, v);
    assert_true(strtod(b, NULL) == v);
    float f = (float)v;
    sl_format_float(b, sizeof b, f);
    assert_true(strtof(b, NULL) == f);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_registry),
      cmocka_unit_test(test_walk_roundtrip),
      cmocka_unit_test(test_walk_hostile_lengths),
      cmocka_unit_test(test_walk_strings),
      cmocka_unit_test(test_column_names),
      cmocka_unit_test(test_log_valid),
      cmocka_unit_test(test_log_truncated),
      cmocka_unit_test(test_log_garbage_and_bad_lengths),
      cmocka_unit_test(test_commands_on_damage),
      cmocka_unit_test(test_csv_variable_arrays),
      cmocka_unit_test(test_plot_labels),
      cmocka_unit_test(test_format),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
