/* The telemetry module against what it writes: a log file read back with
 * skog-log's bounded reader holds every message with every value exact
 * (doubles bit for bit, element floats as the float of the double); the
 * rates publish in the right slots of simulated time; an older caller's
 * smaller structs are read no further than their struct_size; bad options
 * and calls fail with SKOG_EINVAL or SKOG_EIO and a message naming the
 * field; and the demo machine is symmetric on a plane. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "demo_machine.h"
#include "skog_telemetry.h"
#include "skog_soil_state_t.h"
#include "skog_tyre_forces_t.h"
#include "sl_cmd.h"
#include "test_util.h"

static char dir[64];

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/skog-telemetry-test-XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

static const char *path(const char *name) {
  static char p[128];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return p;
}

/* A value that names its step, tyre and column, so a misplaced one shows. */
static double mark(int step, int tyre, int col) { return step * 1000.0 + tyre * 10.0 + col * 0.001; }

static void fill_outputs(skog_tyre_output *out, int n, int step) {
  for (int i = 0; i < n; i++) {
    skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
    double *cols[25] = {&o.force[0], &o.force[1], &o.force[2], &o.moment[0], &o.moment[1],
                        &o.moment[2], &o.fx, &o.fy, &o.fz, &o.mx, &o.my, &o.mz, &o.slip_ratio,
                        &o.slip_angle, &o.deflection, &o.rolling_radius, &o.area_superellipse,
                        &o.area_elements, &o.mean_pressure, &o.contact_point[0],
                        &o.contact_point[1], &o.contact_point[2], &o.contact_normal[0],
                        &o.contact_normal[1], &o.contact_normal[2]};
    for (int c = 0; c < 25; c++) *cols[c] = mark(step, i, c);
    o.elements_in_contact = step + i;
    o.flags = i % 8;
    out[i] = o;
  }
}

/* A log read back: every record of one channel, decoded by the walker. */
typedef struct {
  sl_registry reg;
  const uint8_t *buf;
  size_t len;
  size_t shrunk; /* the length the file had if it was cut while read */
} readback;

static void open_log(readback *r, const char *p) {
  assert_int_equal(sl_registry_init(&r->reg), 0);
  assert_int_equal(sl_read_file(p, &r->buf, &r->len, &r->shrunk), 0);
}

static void close_log(readback *r) {
  sl_free_file(r->buf);
  sl_registry_free(&r->reg);
}

typedef struct {
  double v[2048];
  uint64_t n;
} values;

static int grab(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)f;
  values *x = user;
  if (column < 2048) x->v[column] = (v->prim == SL_FLOAT || v->prim == SL_DOUBLE) ? v->d : (double)v->i;
  x->n = column + 1;
  return 0;
}

/* Calls fn for each decoded message of channel; returns the count. The
 * log must hold nothing the reader had to skip. */
static int each(readback *r, const char *channel, void (*fn)(int k, const values *, void *),
                void *user) {
  sl_log log;
  sl_log_init(&log, r->buf, r->len);
  sl_record rec;
  sl_issue is;
  int k, n = 0;
  values *x = malloc(sizeof *x);
  while ((k = sl_log_next(&log, &rec, &is)) != SL_END) {
    assert_int_equal(k, SL_RECORD);
    if (rec.channel_len != strlen(channel) || memcmp(rec.channel, channel, rec.channel_len)) continue;
    const sl_type *t = sl_registry_find(&r->reg, (int64_t)sl_be64(rec.data));
    assert_non_null(t);
    char why[128];
    x->n = 0;
    if (sl_walk(t, rec.data, rec.data_len, NULL, grab, x, why, sizeof why) != 0) fail_msg("%s", why);
    if (fn) fn(n, x, user);
    n++;
  }
  free(x);
  return n;
}

static void check_tyres(int k, const values *x, void *user) {
  int n = *(int *)user;
  /* utime, step, distance, ntyres, then 25 double and 2 int arrays of n. */
  assert_int_equal((int64_t)x->v[0], (int64_t)(k + 1) * 1000); /* t = (k + 1) ms */
  assert_int_equal((int64_t)x->v[1], k);
  assert_true(x->v[2] == 0.5 * k);
  assert_int_equal((int)x->v[3], n);
  for (int c = 0; c < 25; c++)
    for (int i = 0; i < n; i++) assert_true(x->v[4 + c * n + i] == mark(k, i, c));
  for (int i = 0; i < n; i++) {
    assert_int_equal((int)x->v[4 + 25 * n + i], k + i);
    assert_int_equal((int)x->v[4 + 26 * n + i], i % 8);
  }
}

static void check_state(int k, const values *x, void *user) {
  (void)user;
  /* utime step distance speed position[3] velocity[3] rpy[3] angular_velocity[3]
   * articulation_yaw articulation_roll nbogies bogie_pitch[2] nwheels wheel_speed[3] */
  assert_int_equal(x->n, 4 + 12 + 2 + 1 + 2 + 1 + 3);
  assert_true(x->v[3] == 1.5);
  assert_true(x->v[4] == k && x->v[6] == -k);
  assert_true(x->v[16] == 0.25 && x->v[17] == -0.125);
  assert_int_equal((int)x->v[18], 2);
  assert_true(x->v[19] == 0.01 * k && x->v[20] == -0.01 * k);
  assert_int_equal((int)x->v[21], 3);
  assert_true(x->v[22] == 1 && x->v[24] == 3);
}

/* The elements a message should hold: all, or those in contact. */
typedef struct {
  const skog_tyre_element *el;
  int all;
} element_check;

static void check_elements(int k, const values *x, void *user) {
  (void)k;
  const element_check *c = user;
  int want[6], n = 0;
  for (int e = 0; e < 6; e++)
    if (c->all || c->el[e].in_contact) want[n++] = e;
  /* utime step tyre ndiscs elements_per_disc nelements, then 10 arrays of n:
   * disc index theta deflection force pressure tip_x tip_y tip_z in_contact */
  assert_int_equal(x->n, 6 + 10 * (uint64_t)n);
  assert_int_equal((int)x->v[3], 2); /* the tyre's layout, whatever is kept */
  assert_int_equal((int)x->v[4], 3);
  assert_int_equal((int)x->v[5], n);
  for (int j = 0; j < n; j++) {
    const skog_tyre_element *e = &c->el[want[j]];
    assert_int_equal((int)x->v[6 + j], e->disc);
    assert_int_equal((int)x->v[6 + n + j], e->index);
    assert_true(x->v[6 + 2 * n + j] == (float)e->theta);
    assert_true(x->v[6 + 3 * n + j] == (float)e->deflection);
    assert_true(x->v[6 + 5 * n + j] == (float)e->pressure);
    assert_true(x->v[6 + 8 * n + j] == (float)e->tip[2]);
    assert_int_equal((int)x->v[6 + 9 * n + j], e->in_contact);
  }
}

static void test_log_roundtrip(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = path("roundtrip.lcm"); /* a plain path: a log file written directly */
  opt.element_rate = 0;            /* every step */
  opt.element_all = 1;
  skog_telemetry *tel = NULL;
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  const char *names[3] = {"left", "right", NULL};
  skog_telemetry_run run = SKOG_TELEMETRY_RUN_INIT;
  run.machine = "test";
  run.dt = 0.001;
  run.ntyres = 3;
  run.tyre_names = names;
  assert_skog_ok(skog_telemetry_run_info(tel, &run, &err), &err);
  int n = 3;
  skog_tyre_output out[3];
  skog_tyre_element el[6];
  for (int e = 0; e < 6; e++) {
    skog_tyre_element x = SKOG_TYRE_ELEMENT_INIT;
    x.disc = e / 3, x.index = e % 3;
    x.theta = 0.1 * e, x.deflection = 0.001 * e, x.force = 100.0 * e, x.pressure = 1e5 / 3 * e;
    x.tip[2] = -0.01 * e, x.in_contact = e % 2;
    el[e] = x;
  }
  for (int k = 0; k < 50; k++) {
    assert_int_equal(skog_telemetry_begin_step(tel, k, (k + 1) * 0.001, 0.5 * k), SKOG_OK);
    fill_outputs(out, n, k);
    assert_int_equal(skog_telemetry_tyres(tel, out, (size_t)n, &err), 1);
    assert_int_equal(skog_telemetry_elements(tel, 1, el, 6, &err), 1);
    double bog[2] = {0.01 * k, -0.01 * k}, spin[3] = {1, 2, 3};
    skog_telemetry_machine m = SKOG_TELEMETRY_MACHINE_INIT;
    m.speed = 1.5;
    m.position[0] = k, m.position[2] = -k;
    m.articulation_yaw = 0.25, m.articulation_roll = -0.125;
    m.nbogies = 2, m.bogie_pitch = bog, m.nwheels = 3, m.wheel_speed = spin;
    assert_int_equal(skog_telemetry_state(tel, &m, &err), 1);
    /* Published once a step: a second call in the same step is not due. */
    assert_int_equal(skog_telemetry_tyres(tel, out, (size_t)n, &err), 0);
  }
  assert_int_equal(skog_telemetry_count(tel, SKOG_TELEMETRY_TYRES), 50);
  assert_int_equal(skog_telemetry_count(tel, SKOG_TELEMETRY_ELEMENTS), 50);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);

  readback r;
  open_log(&r, path("roundtrip.lcm"));
  assert_int_equal(each(&r, "SKOG_TYRES", check_tyres, &n), 50);
  assert_int_equal(each(&r, "SKOG_STATE", check_state, NULL), 50);
  element_check all = {el, 1};
  assert_int_equal(each(&r, "SKOG_ELEMENTS_1", check_elements, &all), 50);
  assert_int_equal(each(&r, "SKOG_ELEMENTS_0", NULL, NULL), 0);
  assert_int_equal(each(&r, "SKOG_RUN", NULL, NULL), 1);

  /* lcm-gen's decoder reads the same bytes to the same values. */
  sl_log log;
  sl_log_init(&log, r.buf, r.len);
  sl_record rec;
  sl_issue is;
  while (sl_log_next(&log, &rec, &is) == SL_RECORD)
    if (rec.channel_len == 10 && memcmp(rec.channel, "SKOG_TYRES", 10) == 0) break;
  skog_tyre_forces_t d;
  memset(&d, 0, sizeof d);
  assert_int_equal(skog_tyre_forces_t_decode(rec.data, 0, (int)rec.data_len, &d), (int)rec.data_len);
  assert_int_equal(d.ntyres, 3);
  assert_true(d.fz[2] == mark(0, 2, 8) && d.normal_z[1] == mark(0, 1, 24));
  skog_tyre_forces_t_decode_cleanup(&d);
  close_log(&r);
}

/* The steps at which a channel published, from its messages' step field. */
static void note_step(int k, const values *x, void *user) {
  int *steps = user;
  if (k < 2000) steps[k] = (int)x->v[1];
}

static void test_rates(void **state) {
  (void)state;
  skog_error err = {0, ""};
  /* dt 1 ms: 20 Hz publishes every 50th step; dt 3 ms: into each 50 ms slot once. */
  const double dts[2] = {0.001, 0.003};
  for (int which = 0; which < 2; which++) {
    double dt = dts[which];
    skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
    opt.url = path("rates.lcm");
    opt.tyre_rate = 100;
    opt.state_rate = -1; /* never */
    skog_telemetry *tel = NULL;
    assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
    skog_tyre_output out[1];
    skog_tyre_element el[1] = {SKOG_TYRE_ELEMENT_INIT};
    skog_telemetry_machine m = SKOG_TELEMETRY_MACHINE_INIT;
    int steps = (int)(1.0 / dt + 0.5);
    for (int k = 0; k < steps; k++) {
      assert_int_equal(skog_telemetry_begin_step(tel, k, (k + 1) * dt, 0), SKOG_OK);
      fill_outputs(out, 1, k);
      assert_true(skog_telemetry_tyres(tel, out, 1, &err) >= 0);
      int due = skog_telemetry_due(tel, SKOG_TELEMETRY_ELEMENTS);
      assert_int_equal(skog_telemetry_elements(tel, 0, el, 1, &err), due);
      assert_int_equal(skog_telemetry_due(tel, SKOG_TELEMETRY_STATE), 0);
      assert_int_equal(skog_telemetry_state(tel, &m, &err), 0);
    }
    assert_int_equal(skog_telemetry_close(tel), SKOG_OK);
    readback r;
    open_log(&r, path("rates.lcm"));
    int *at = calloc(2000, sizeof *at);
    /* 1 s at 20 Hz from the first step: slots 0..19. */
    assert_int_equal(each(&r, "SKOG_ELEMENTS_0", note_step, at), 20);
    for (int s = 0; s < 20; s++) {
      double t = (at[s] + 1) * dt - dt; /* time since the first step */
      assert_int_equal((int)(t * 20 + 1e-9), s); /* one message in each 50 ms slot */
      if (which == 0) assert_int_equal(at[s], 50 * s);
    }
    assert_int_equal(each(&r, "SKOG_TYRES", note_step, at), 100);
    if (which == 0)
      for (int s = 0; s < 100; s++) assert_int_equal(at[s], 10 * s);
    assert_int_equal(each(&r, "SKOG_STATE", NULL, NULL), 0);
    free(at);
    close_log(&r);
  }
}

/* The soil channel (skog.soil_state_t): due with the tyres whether or not
 * they were published first, its values back through the walker and
 * lcm-gen's decoder, an older caller's shorter skog_soil_tyre_info read
 * with its own struct_size as the stride and no further, and bad input
 * refused. */
typedef struct { /* skog_soil_tyre_info without elements_on_soil */
  size_t struct_size;
  double sinkage, compaction_resistance, compaction_work, distance;
} older_soil_info;

static void check_soil(int k, const values *x, void *user) {
  int n = *(int *)user, step = 10 * k;
  /* utime step distance ntyres, 4 double and 1 int array of n, 3 scalars */
  assert_int_equal(x->n, 4 + 5 * (uint64_t)n + 3);
  assert_int_equal((int64_t)x->v[1], step);
  assert_int_equal((int)x->v[3], n);
  for (int i = 0; i < n; i++) {
    assert_true(x->v[4 + i] == mark(step, i, 0));         /* sinkage */
    assert_true(x->v[4 + n + i] == mark(step, i, 1));     /* compaction_resistance */
    assert_true(x->v[4 + 2 * n + i] == mark(step, i, 2)); /* compaction_work */
    assert_true(x->v[4 + 3 * n + i] == mark(step, i, 3)); /* rut_depth */
    /* elements_on_soil: the older struct has none */
    assert_int_equal((int)x->v[4 + 4 * n + i], k % 2 ? 0 : 7 + i);
  }
  assert_true(x->v[4 + 5 * n] == 0.25 && x->v[5 + 5 * n] == 1e4 + step);
  assert_int_equal((int64_t)x->v[6 + 5 * n], 1234);
}

static void test_soil(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = path("soil.lcm");
  opt.tyre_rate = 100;
  opt.max_tyres = 4;
  skog_telemetry *tel = NULL;
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  int n = 3;
  skog_soil_tyre_info info[3];
  older_soil_info older[3];
  double rut[3];
  skog_tyre_output out[3];
  for (int k = 0; k < 100; k++) {
    assert_int_equal(skog_telemetry_begin_step(tel, k, (k + 1) * 0.001, 0), SKOG_OK);
    for (int i = 0; i < n; i++) {
      skog_soil_tyre_info in = SKOG_SOIL_TYRE_INFO_INIT;
      in.sinkage = mark(k, i, 0), in.compaction_resistance = mark(k, i, 1);
      in.compaction_work = mark(k, i, 2), in.elements_on_soil = 7 + i;
      info[i] = in;
      older[i] = (older_soil_info){sizeof older[i], in.sinkage, in.compaction_resistance,
                                   in.compaction_work, 0};
      rut[i] = mark(k, i, 3);
    }
    skog_telemetry_soil_state so = SKOG_TELEMETRY_SOIL_STATE_INIT;
    /* every other message from the older struct */
    so.ntyres = n, so.rut_depth = rut;
    so.tyres = k % 20 ? (const skog_soil_tyre_info *)(const void *)older : info;
    so.stats.rut_depth_max = 0.25, so.stats.compaction_work = 1e4 + k, so.stats.nodes_touched = 1234;
    fill_outputs(out, n, k);
    int due = skog_telemetry_due(tel, SKOG_TELEMETRY_SOIL);
    assert_int_equal(due, k % 10 == 0);
    if (k % 20 == 0) assert_true(skog_telemetry_tyres(tel, out, (size_t)n, &err) >= 0);
    assert_int_equal(skog_telemetry_soil(tel, &so, &err), due);
    assert_int_equal(skog_telemetry_soil(tel, &so, &err), 0); /* once a step */
  }
  assert_int_equal(skog_telemetry_count(tel, SKOG_TELEMETRY_SOIL), 10);
  /* refused: more tyres than max_tyres, arrays missing, no struct_size */
  assert_int_equal(skog_telemetry_begin_step(tel, 100, 0.2, 0), SKOG_OK);
  skog_telemetry_soil_state bad = SKOG_TELEMETRY_SOIL_STATE_INIT;
  bad.ntyres = 5, bad.tyres = info, bad.rut_depth = rut;
  assert_int_equal(skog_telemetry_soil(tel, &bad, &err), SKOG_EINVAL);
  bad.ntyres = 2, bad.rut_depth = NULL;
  assert_int_equal(skog_telemetry_soil(tel, &bad, &err), SKOG_EINVAL);
  bad.struct_size = 0;
  assert_int_equal(skog_telemetry_soil(tel, &bad, &err), SKOG_EINVAL);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);

  readback r;
  open_log(&r, path("soil.lcm"));
  assert_int_equal(each(&r, "SKOG_SOIL", check_soil, &n), 10);
  assert_int_equal(each(&r, "SKOG_TYRES", NULL, NULL), 5);
  sl_log log;
  sl_log_init(&log, r.buf, r.len);
  sl_record rec;
  sl_issue is;
  while (sl_log_next(&log, &rec, &is) == SL_RECORD)
    if (rec.channel_len == 9 && memcmp(rec.channel, "SKOG_SOIL", 9) == 0) break;
  skog_soil_state_t d;
  memset(&d, 0, sizeof d);
  assert_int_equal(skog_soil_state_t_decode(rec.data, 0, (int)rec.data_len, &d), (int)rec.data_len);
  assert_int_equal(d.ntyres, 3);
  assert_true(d.rut_depth[2] == mark(0, 2, 3) && d.sinkage[1] == mark(0, 1, 0));
  assert_int_equal(d.elements_on_soil[2], 9);
  assert_int_equal(d.nodes_touched, 1234);
  skog_soil_state_t_decode_cleanup(&d);
  close_log(&r);
}

static void test_struct_size(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = path("sizes.lcm");
  skog_telemetry *tel = NULL;
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  assert_int_equal(skog_telemetry_begin_step(tel, 0, 0.001, 0), SKOG_OK);
  /* A stride larger than the struct (the caller's own wrapper around each
   * output) is honoured: the second tyre is found where it is. */
  typedef struct {
    skog_tyre_output o;
    double extra[4];
  } wrapped;
  wrapped w[2];
  memset(w, 0x7f, sizeof w); /* what must not be read */
  for (int i = 0; i < 2; i++) {
    skog_tyre_output o;
    fill_outputs(&o, 1, 0);
    memcpy(&w[i].o, &o, offsetof(skog_tyre_output, area_superellipse));
    w[i].o.fz = 1000 + i;
    w[i].o.struct_size = sizeof(wrapped);
  }
  assert_int_equal(skog_telemetry_tyres(tel, &w[0].o, 2, &err), 1);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);
  readback r;
  open_log(&r, path("sizes.lcm"));
  values *x = malloc(sizeof *x);
  sl_log log;
  sl_log_init(&log, r.buf, r.len);
  sl_record rec;
  sl_issue is;
  while (sl_log_next(&log, &rec, &is) == SL_RECORD) {
    const sl_type *t = sl_registry_find(&r.reg, (int64_t)sl_be64(rec.data));
    if (strcmp(t->name, "skog.tyre_forces_t") != 0) continue;
    char why[128];
    x->n = 0;
    assert_int_equal(sl_walk(t, rec.data, rec.data_len, NULL, grab, x, why, sizeof why), 0);
  }
  assert_true(x->v[4 + 8 * 2 + 0] == 1000 && x->v[4 + 8 * 2 + 1] == 1001); /* fz of both */
  assert_true(x->v[4 + 0 * 2 + 1] == mark(0, 0, 0));                     /* force_x[1] */
  free(x);
  close_log(&r);

  /* An older, shorter skog_tyre_output (up to rolling_radius): the areas,
   * pressure, contact and counts are published as 0, never read. */
  opt.url = path("sizes2.lcm");
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  assert_int_equal(skog_telemetry_begin_step(tel, 0, 0.001, 0), SKOG_OK);
  skog_tyre_output o;
  fill_outputs(&o, 1, 0);
  skog_tyre_output old[1];
  memset(old, 0x7f, sizeof old);
  memcpy(old, &o, offsetof(skog_tyre_output, area_superellipse));
  old[0].struct_size = offsetof(skog_tyre_output, area_superellipse);
  /* One tyre: the stride does not matter, the fields past it do. */
  assert_int_equal(skog_telemetry_tyres(tel, old, 1, &err), 1);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);
  open_log(&r, path("sizes2.lcm"));
  x = malloc(sizeof *x);
  sl_log_init(&log, r.buf, r.len);
  while (sl_log_next(&log, &rec, &is) == SL_RECORD) {
    const sl_type *t = sl_registry_find(&r.reg, (int64_t)sl_be64(rec.data));
    char why[128];
    x->n = 0;
    assert_int_equal(sl_walk(t, rec.data, rec.data_len, NULL, grab, x, why, sizeof why), 0);
  }
  assert_true(x->v[4 + 15] == mark(0, 0, 15)); /* rolling_radius: inside */
  for (int c = 16; c < 25; c++) assert_true(x->v[4 + c] == 0); /* past struct_size */
  assert_true(x->v[4 + 25] == 0 && x->v[4 + 26] == 0);
  free(x);
  close_log(&r);
}

static void test_errors(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_telemetry *tel = (skog_telemetry *)&err; /* must come back NULL */
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  assert_int_equal(skog_telemetry_open(NULL, &tel, &err), SKOG_EINVAL);
  assert_null(tel);
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EINVAL); /* no url */
  assert_non_null(strstr(err.message, "url"));
  opt.url = path("e.lcm");
  opt.element_rate = NAN;
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "element_rate"));
  opt.element_rate = 20;
  opt.max_tyres = 40000;
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "max_tyres"));
  opt.max_tyres = 2;
  opt.prefix = "A_PREFIX_FAR_TOO_LONG_FOR_ANY_LCM_CHANNEL_NAME_";
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EINVAL);
  assert_non_null(strstr(err.message, "prefix"));
  opt.prefix = NULL;
  opt.url = "a?b.lcm";
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EINVAL);
  opt.url = "/nonexistent-skog-dir/x.lcm";
  assert_int_equal(skog_telemetry_open(&opt, &tel, &err), SKOG_EIO);
  assert_non_null(strstr(err.message, "/nonexistent-skog-dir/x.lcm"));
  assert_null(tel);

  opt.url = path("e.lcm");
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  skog_tyre_output out[3];
  fill_outputs(out, 3, 0);
  assert_int_equal(skog_telemetry_tyres(tel, out, 3, &err), SKOG_EINVAL); /* before a step */
  assert_int_equal(skog_telemetry_due(tel, SKOG_TELEMETRY_TYRES), 0);
  assert_int_equal(skog_telemetry_begin_step(tel, 0, NAN, 0), SKOG_EINVAL);
  assert_int_equal(skog_telemetry_begin_step(tel, 0, 1.0, INFINITY), SKOG_EINVAL);
  assert_int_equal(skog_telemetry_begin_step(tel, 0, 1.0, 0), SKOG_OK);
  assert_int_equal(skog_telemetry_begin_step(tel, 1, 0.5, 0), SKOG_EINVAL); /* backwards */
  assert_int_equal(skog_telemetry_tyres(tel, out, 3, &err), SKOG_EINVAL); /* max_tyres 2 */
  assert_non_null(strstr(err.message, "max_tyres"));
  skog_tyre_element el[1] = {SKOG_TYRE_ELEMENT_INIT};
  assert_int_equal(skog_telemetry_elements(tel, -1, el, 1, &err), SKOG_EINVAL);
  skog_telemetry_machine m = SKOG_TELEMETRY_MACHINE_INIT;
  m.nbogies = 2; /* and no angles */
  assert_int_equal(skog_telemetry_state(tel, &m, &err), SKOG_EINVAL);
  skog_telemetry_run run = SKOG_TELEMETRY_RUN_INIT;
  run.ntyres = 3;
  assert_int_equal(skog_telemetry_run_info(tel, &run, &err), SKOG_EINVAL);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);
  assert_int_equal(skog_telemetry_close(NULL), SKOG_OK);
}

/* A prefix on every channel; elements in contact only by default. */
static void test_prefix(void **state) {
  (void)state;
  skog_error err = {0, ""};
  skog_telemetry_options opt = SKOG_TELEMETRY_OPTIONS_INIT;
  opt.url = path("prefix.lcm");
  opt.prefix = "M2_";
  opt.element_rate = 0;
  skog_telemetry *tel = NULL;
  assert_skog_ok(skog_telemetry_open(&opt, &tel, &err), &err);
  skog_tyre_output out[1];
  fill_outputs(out, 1, 0);
  /* By default only the elements in contact: 1, 3 and 5 of these 6. */
  skog_tyre_element el[6];
  for (int e = 0; e < 6; e++) {
    skog_tyre_element x = SKOG_TYRE_ELEMENT_INIT;
    x.disc = e / 3, x.index = e % 3, x.pressure = 1000.0 * e, x.in_contact = e % 2;
    el[e] = x;
  }
  assert_int_equal(skog_telemetry_begin_step(tel, 0, 0.001, 0), SKOG_OK);
  assert_int_equal(skog_telemetry_tyres(tel, out, 1, &err), 1);
  assert_int_equal(skog_telemetry_elements(tel, 12, el, 6, &err), 1);
  assert_int_equal(skog_telemetry_close(tel), SKOG_OK);
  readback r;
  open_log(&r, path("prefix.lcm"));
  assert_int_equal(each(&r, "M2_SKOG_TYRES", NULL, NULL), 1);
  element_check contact = {el, 0};
  assert_int_equal(each(&r, "M2_SKOG_ELEMENTS_12", check_elements, &contact), 1);
  assert_int_equal(each(&r, "SKOG_TYRES", NULL, NULL), 0);
  close_log(&r);
}

static void test_demo_machine(void **state) {
  (void)state;
  skog_error err = {0, ""};
  demo_config cfg = DEMO_CONFIG_INIT;
  cfg.stones = 0;
  cfg.time = 0.2;
  demo_machine *d = NULL;
  assert_skog_ok(demo_create(&cfg, &d, &err), &err);
  for (int k = 0; k < 200; k++) assert_skog_ok(demo_step(d, NULL, &err), &err);
  /* On a plane every tyre sees the same ground and the same wheel state
   * but for its y: the same load to rounding (1e-9 relative). */
  const skog_tyre_output *o = demo_outputs(d);
  assert_true(o[0].fz > 1000); /* 4 cm into a forestry tyre: kilonewtons */
  for (int i = 1; i < 8; i++) assert_near(o[i].fz, o[0].fz, 1e-9 * o[0].fz);
  assert_string_equal(demo_tyre_names(d)[7], "rear_right_2");
  demo_free(d);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_log_roundtrip), cmocka_unit_test(test_rates),
      cmocka_unit_test(test_struct_size),   cmocka_unit_test(test_errors),
      cmocka_unit_test(test_prefix),        cmocka_unit_test(test_demo_machine),
      cmocka_unit_test(test_soil),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
