/* Skog telemetry: skog_tyre_output, skog_tyre_element and the machine
 * state into the lcm-gen types of lcmtypes/, encoded by lcm-gen's C and
 * published with lcm_publish, or queued for the log writer thread
 * (log_writer.h) when the destination is a log file.
 *
 * Every buffer is sized at open (the tyre message) or grown on first use
 * (the element message), so a step allocates nothing: at 1 kHz the cost of
 * logging is the encoding and one buffered write per message. */
#include "skog_telemetry.h"

#include <lcm/lcm.h>

#include "log_writer.h"
#include "tcpq_probe.h"
#include "tool_error.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>

#include "skog_machine_state_t.h"
#include "skog_run_info_t.h"
#include "skog_soil_state_t.h"
#include "skog_tyre_elements_t.h"
#include "skog_tyre_forces_t.h"

/* LCM 1.3 refuses channel names longer than 63 bytes; the longest of ours
 * is SKOG_ELEMENTS_ with a five-digit tyre index. */
#define TEL_CHANNEL_MAX 64
#define TEL_PREFIX_MAX (TEL_CHANNEL_MAX - 1 - (int)sizeof SKOG_TELEMETRY_CHANNEL_ELEMENTS - 5)
#define TEL_DEFAULT_MAX_TYRES 64
/* Simulated time beyond this (about 31 700 years) is a caller's bug, and
 * keeps t * 1e6 and the rate slots far inside int64_t. */
#define TEL_T_MAX 1e12

/* The double columns of skog.tyre_forces_t, in the order of the .lcm file,
 * and where each comes from in skog_tyre_output. */
#define OUT_OFF(field) offsetof(skog_tyre_output, field)
static const size_t tyre_column_src[] = {
    OUT_OFF(force[0]),         OUT_OFF(force[1]),      OUT_OFF(force[2]),
    OUT_OFF(moment[0]),        OUT_OFF(moment[1]),     OUT_OFF(moment[2]),
    OUT_OFF(fx),               OUT_OFF(fy),            OUT_OFF(fz),
    OUT_OFF(mx),               OUT_OFF(my),            OUT_OFF(mz),
    OUT_OFF(slip_ratio),       OUT_OFF(slip_angle),    OUT_OFF(deflection),
    OUT_OFF(rolling_radius),   OUT_OFF(area_superellipse), OUT_OFF(area_elements),
    OUT_OFF(mean_pressure),    OUT_OFF(contact_point[0]), OUT_OFF(contact_point[1]),
    OUT_OFF(contact_point[2]), OUT_OFF(contact_normal[0]), OUT_OFF(contact_normal[1]),
    OUT_OFF(contact_normal[2]),
};
#define TYRE_COLUMNS (sizeof tyre_column_src / sizeof tyre_column_src[0])

struct skog_telemetry {
  lcm_t *lcm;            /* a URL LCM serves; or */
  tel_writer *writer;    /* a log file of our own */
  char ch_tyres[TEL_CHANNEL_MAX], ch_state[TEL_CHANNEL_MAX], ch_run[TEL_CHANNEL_MAX];
  char ch_elements[TEL_CHANNEL_MAX]; /* the prefix and SKOG_ELEMENTS_; the index follows */
  char ch_soil[TEL_CHANNEL_MAX];
  double rate[3];                    /* by channel class */
  int element_all;
  int64_t last_slot[3];
  int due[3];
  int soil_due; /* with the tyres, and not cleared by them */
  int64_t count[5];

  int started;
  double t0, t;
  int64_t step, utime;
  double distance;

  int max_tyres;
  skog_tyre_forces_t tyres;
  double *tyre_cols;     /* TYRE_COLUMNS * max_tyres */
  int32_t *tyre_ints;    /* 2 * max_tyres */
  double *soil_cols;     /* 4 * max_tyres: the soil message's double arrays */
  int32_t *soil_ints;    /* max_tyres */
  double **tyre_dst[TYRE_COLUMNS];

  skog_tyre_elements_t elements;
  float *element_cols;   /* 7 * element_cap */
  int16_t *element_ids;  /* 2 * element_cap: disc, index */
  int8_t *element_contact;
  size_t element_cap;

  uint8_t *enc;          /* the encoding buffer, grown to the largest message */
  size_t enc_cap;
};


/* Room for an encoded message of size bytes. */
static int enc_reserve(skog_telemetry *tel, size_t size) {
  if (size <= tel->enc_cap) return SKOG_OK;
  uint8_t *p = realloc(tel->enc, size);
  if (!p) return SKOG_ENOMEM;
  tel->enc = p;
  tel->enc_cap = size;
  return SKOG_OK;
}

static int publish(skog_telemetry *tel, const char *channel, int size, int encoded,
                   skog_error *err) {
  if (encoded < 0 || encoded != size)
    return tool_fail(err, SKOG_EINVAL, "telemetry: %s: message did not encode", channel);
  if (tel->writer) {
    if (tel_writer_put(tel->writer, channel, tel->enc, (size_t)encoded) != 0)
      return tool_fail(err, SKOG_EIO, "telemetry: %s: writing the log failed", channel);
  } else if (lcm_publish(tel->lcm, channel, tel->enc, (unsigned)encoded) != 0) {
    return tool_fail(err, SKOG_EIO, "telemetry: %s: LCM could not publish", channel);
  }
  return SKOG_OK;
}

/* Where the telemetry goes: a log file of our own (a plain path, or
 * file://PATH?mode=w) with its path in path[], or a URL for lcm_create in
 * url[] (path[0] == 0). */
static int destination(const char *in, char *url, char *path, size_t n, skog_error *err) {
  url[0] = path[0] = 0;
  if (!in || !*in) return tool_fail(err, SKOG_EINVAL, "telemetry: url: empty");
  const char *p = NULL;
  size_t len = 0;
  if (!strstr(in, "://")) {
    if (strchr(in, '?'))
      return tool_fail(err, SKOG_EINVAL, "telemetry: url: a log path may not hold '?': %s", in);
    p = in;
    len = strlen(in);
  } else if (strncmp(in, "file://", 7) == 0) {
    const char *q = strchr(in + 7, '?');
    if (q && strcmp(q, "?mode=w") == 0) {
      p = in + 7;
      len = (size_t)(q - p);
    }
  }
  if (p) {
    if (len == 0) return tool_fail(err, SKOG_EINVAL, "telemetry: url: no log path in %s", in);
    if (len >= n) return tool_fail(err, SKOG_EINVAL, "telemetry: url: too long");
    memcpy(path, p, len);
    path[len] = 0;
    return SKOG_OK;
  }
  if (strlen(in) >= n) return tool_fail(err, SKOG_EINVAL, "telemetry: url: too long");
  memcpy(url, in, strlen(in) + 1);
  return SKOG_OK;
}

static int check_rate(double r, const char *name, skog_error *err) {
  if (!isfinite(r))
    return tool_fail(err, SKOG_EINVAL, "telemetry: %s: not a finite rate", name);
  return SKOG_OK;
}

int skog_telemetry_open(const skog_telemetry_options *opt, skog_telemetry **out,
                        skog_error *err) {
  if (out) *out = NULL;
  if (!opt || !out || opt->struct_size < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: options: NULL or no struct_size");
  /* Read no more of the options than the caller's struct holds. */
  skog_telemetry_options o = SKOG_TELEMETRY_OPTIONS_INIT;
  memcpy(&o, opt, opt->struct_size < sizeof o ? opt->struct_size : sizeof o);
  int rc;
  if ((rc = check_rate(o.tyre_rate, "tyre_rate", err)) != SKOG_OK ||
      (rc = check_rate(o.state_rate, "state_rate", err)) != SKOG_OK ||
      (rc = check_rate(o.element_rate, "element_rate", err)) != SKOG_OK)
    return rc;
  const char *prefix = o.prefix ? o.prefix : "";
  if ((int)strlen(prefix) > TEL_PREFIX_MAX)
    return tool_fail(err, SKOG_EINVAL, "telemetry: prefix: longer than %d bytes", TEL_PREFIX_MAX);
  int max_tyres = o.max_tyres == 0 ? TEL_DEFAULT_MAX_TYRES : o.max_tyres;
  if (max_tyres < 1 || max_tyres > INT16_MAX)
    return tool_fail(err, SKOG_EINVAL, "telemetry: max_tyres: %d is not 1 to %d", o.max_tyres,
                    INT16_MAX);
  char url[4096], log_path[4096];
  if ((rc = destination(o.url, url, log_path, sizeof url, err)) != SKOG_OK) return rc;

  skog_telemetry *tel = calloc(1, sizeof *tel);
  if (!tel) return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  snprintf(tel->ch_tyres, sizeof tel->ch_tyres, "%s" SKOG_TELEMETRY_CHANNEL_TYRES, prefix);
  snprintf(tel->ch_state, sizeof tel->ch_state, "%s" SKOG_TELEMETRY_CHANNEL_STATE, prefix);
  snprintf(tel->ch_run, sizeof tel->ch_run, "%s" SKOG_TELEMETRY_CHANNEL_RUN, prefix);
  snprintf(tel->ch_elements, sizeof tel->ch_elements, "%s" SKOG_TELEMETRY_CHANNEL_ELEMENTS, prefix);
  snprintf(tel->ch_soil, sizeof tel->ch_soil, "%s" SKOG_TELEMETRY_CHANNEL_SOIL, prefix);
  tel->rate[SKOG_TELEMETRY_TYRES] = o.tyre_rate;
  tel->rate[SKOG_TELEMETRY_STATE] = o.state_rate;
  tel->rate[SKOG_TELEMETRY_ELEMENTS] = o.element_rate;
  for (int c = 0; c < 3; c++) tel->last_slot[c] = -1;
  tel->max_tyres = max_tyres;
  tel->element_all = o.element_all != 0;

  skog_tyre_forces_t *m = &tel->tyres;
  double **dst[TYRE_COLUMNS] = {
      &m->force_x,    &m->force_y,       &m->force_z,        &m->moment_x,        &m->moment_y,
      &m->moment_z,   &m->fx,            &m->fy,             &m->fz,              &m->mx,
      &m->my,         &m->mz,            &m->slip_ratio,     &m->slip_angle,      &m->deflection,
      &m->rolling_radius, &m->area_superellipse, &m->area_elements, &m->mean_pressure,
      &m->contact_x,  &m->contact_y,     &m->contact_z,      &m->normal_x,        &m->normal_y,
      &m->normal_z};
  memcpy(tel->tyre_dst, dst, sizeof dst);
  tel->tyre_cols = calloc(TYRE_COLUMNS * (size_t)max_tyres, sizeof *tel->tyre_cols);
  tel->tyre_ints = calloc(2 * (size_t)max_tyres, sizeof *tel->tyre_ints);
  tel->soil_cols = calloc(4 * (size_t)max_tyres, sizeof *tel->soil_cols);
  tel->soil_ints = calloc((size_t)max_tyres, sizeof *tel->soil_ints);
  if (!tel->tyre_cols || !tel->tyre_ints || !tel->soil_cols || !tel->soil_ints) {
    skog_telemetry_close(tel);
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  }
  for (size_t c = 0; c < TYRE_COLUMNS; c++) *tel->tyre_dst[c] = tel->tyre_cols + c * (size_t)max_tyres;
  m->elements_in_contact = tel->tyre_ints;
  m->flags = tel->tyre_ints + max_tyres;
  m->ntyres = (int16_t)max_tyres;
  if (enc_reserve(tel, (size_t)skog_tyre_forces_t_encoded_size(m)) != SKOG_OK) {
    skog_telemetry_close(tel);
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  }

  char why_tcpq[512];
  if (log_path[0]) {
    char why[256];
    if (tel_writer_open(log_path, o.log_buffer, &tel->writer, why, sizeof why) != 0) {
      skog_telemetry_close(tel);
      return tool_fail(err, SKOG_EIO, "telemetry: %s", why);
    }
  } else if (tcpq_probe(url, why_tcpq, sizeof why_tcpq) != 0) {
    skog_telemetry_close(tel);
    return tool_fail(err, SKOG_EIO, "telemetry: %s: cannot connect to the LCM tcpq server (%s)", url, why_tcpq);
  } else if (!(tel->lcm = lcm_create(url))) {
    skog_telemetry_close(tel);
    return tool_fail(err, SKOG_EIO, "telemetry: LCM cannot open %s", url);
  }
  *out = tel;
  return SKOG_OK;
}

int skog_telemetry_run_info(skog_telemetry *tel, const skog_telemetry_run *run, skog_error *err) {
  if (!tel || !run || run->struct_size < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: run_info: NULL or no struct_size");
  skog_telemetry_run r = SKOG_TELEMETRY_RUN_INIT;
  memcpy(&r, run, run->struct_size < sizeof r ? run->struct_size : sizeof r);
  if (r.ntyres < 0 || r.ntyres > tel->max_tyres)
    return tool_fail(err, SKOG_EINVAL, "telemetry: run_info: ntyres %d is not 0 to %d", r.ntyres,
                    tel->max_tyres);
  char(*fallback)[16] = calloc((size_t)r.ntyres + 1, sizeof *fallback);
  char **names = calloc((size_t)r.ntyres + 1, sizeof *names);
  if (!fallback || !names) {
    free(fallback);
    free(names);
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  }
  for (int i = 0; i < r.ntyres; i++) {
    snprintf(fallback[i], sizeof fallback[i], "tyre_%d", i);
    const char *name = r.tyre_names && r.tyre_names[i] ? r.tyre_names[i] : fallback[i];
    names[i] = (char *)name; /* lcm-gen's struct is not const; it only reads */
  }
  struct timeval now;
  gettimeofday(&now, NULL);
  skog_run_info_t msg = {
      .wall_utime = (int64_t)now.tv_sec * 1000000 + now.tv_usec,
      .software = (char *)("skog " SKOG_VERSION_STRING),
      .machine = (char *)(r.machine ? r.machine : ""),
      .contact = (char *)(r.contact ? r.contact : ""),
      .dt = isfinite(r.dt) ? r.dt : 0,
      .tyre_rate = tel->rate[SKOG_TELEMETRY_TYRES],
      .state_rate = tel->rate[SKOG_TELEMETRY_STATE],
      .element_rate = tel->rate[SKOG_TELEMETRY_ELEMENTS],
      .ntyres = (int16_t)r.ntyres,
      .tyre_names = names,
  };
  int size = skog_run_info_t_encoded_size(&msg);
  int rc = enc_reserve(tel, (size_t)size);
  if (rc == SKOG_OK)
    rc = publish(tel, tel->ch_run, size, skog_run_info_t_encode(tel->enc, 0, size, &msg), err);
  else
    tool_fail(err, rc, "telemetry: out of memory");
  free(fallback);
  free(names);
  if (rc == SKOG_OK) tel->count[SKOG_TELEMETRY_RUN]++;
  return rc;
}

static int slot_due(skog_telemetry *tel, int c) {
  double r = tel->rate[c];
  if (r < 0) return 0;
  if (r == 0) return 1;
  /* The slot of t at rate r; a step publishes when it enters a new slot,
   * so the rate holds whether or not dt divides 1/r. The 1e-9 keeps an
   * exact multiple (t = 0.05 at 20 Hz) in its own slot despite rounding. */
  double s = floor((tel->t - tel->t0) * r + 1e-9);
  int64_t slot = s > 9e18 ? INT64_MAX : (int64_t)s;
  if (slot <= tel->last_slot[c]) return 0;
  tel->last_slot[c] = slot;
  return 1;
}

int skog_telemetry_begin_step(skog_telemetry *tel, int64_t step, double t, double distance) {
  if (!tel || !isfinite(t) || fabs(t) > TEL_T_MAX || !isfinite(distance)) return SKOG_EINVAL;
  if (tel->started && t < tel->t) return SKOG_EINVAL;
  if (!tel->started) {
    tel->started = 1;
    tel->t0 = t;
  }
  tel->t = t;
  tel->step = step;
  tel->utime = llround(t * 1e6);
  tel->distance = distance;
  for (int c = 0; c < 3; c++) tel->due[c] = slot_due(tel, c);
  tel->soil_due = tel->due[SKOG_TELEMETRY_TYRES];
  return SKOG_OK;
}

int skog_telemetry_due(const skog_telemetry *tel, int channel_class) {
  if (!tel || channel_class < 0 || channel_class > 4 || channel_class == SKOG_TELEMETRY_RUN ||
      !tel->started)
    return 0;
  return channel_class == SKOG_TELEMETRY_SOIL ? tel->soil_due : tel->due[channel_class];
}

/* Whether the caller's struct (of struct_size bytes) holds the field that
 * starts at off and is len bytes long. */
static int has(size_t struct_size, size_t off, size_t len) {
  return off + len <= struct_size;
}

int skog_telemetry_tyres(skog_telemetry *tel, const skog_tyre_output *out, size_t ntyres,
                         skog_error *err) {
  if (!tel || (!out && ntyres > 0))
    return tool_fail(err, SKOG_EINVAL, "telemetry: tyres: NULL");
  if (!tel->started)
    return tool_fail(err, SKOG_EINVAL, "telemetry: tyres: no skog_telemetry_begin_step yet");
  if (!tel->due[SKOG_TELEMETRY_TYRES]) return 0;
  if (ntyres > (size_t)tel->max_tyres)
    return tool_fail(err, SKOG_EINVAL, "telemetry: tyres: %zu tyres, max_tyres is %d", ntyres,
                    tel->max_tyres);
  size_t stride = ntyres ? out[0].struct_size : 0;
  if (ntyres && stride < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: tyres: struct_size %zu", stride);
  skog_tyre_forces_t *m = &tel->tyres;
  m->utime = tel->utime;
  m->step = tel->step;
  m->distance = tel->distance;
  m->ntyres = (int16_t)ntyres;
  for (size_t i = 0; i < ntyres; i++) {
    const char *o = (const char *)out + i * stride;
    for (size_t c = 0; c < TYRE_COLUMNS; c++) {
      double v = 0;
      if (has(stride, tyre_column_src[c], sizeof v)) memcpy(&v, o + tyre_column_src[c], sizeof v);
      (*tel->tyre_dst[c])[i] = v;
    }
    int n = 0, flags = 0;
    if (has(stride, OUT_OFF(elements_in_contact), sizeof n))
      memcpy(&n, o + OUT_OFF(elements_in_contact), sizeof n);
    if (has(stride, OUT_OFF(flags), sizeof flags)) memcpy(&flags, o + OUT_OFF(flags), sizeof flags);
    m->elements_in_contact[i] = n;
    m->flags[i] = flags;
  }
  /* The buffer was sized at open for max_tyres. */
  int size = skog_tyre_forces_t_encoded_size(m);
  int rc = publish(tel, tel->ch_tyres, size, skog_tyre_forces_t_encode(tel->enc, 0, size, m), err);
  if (rc != SKOG_OK) return rc;
  tel->due[SKOG_TELEMETRY_TYRES] = 0;
  tel->count[SKOG_TELEMETRY_TYRES]++;
  return 1;
}

static int element_reserve(skog_telemetry *tel, size_t n) {
  if (n <= tel->element_cap) return SKOG_OK;
  float *cols = realloc(tel->element_cols, 7 * n * sizeof *cols);
  if (!cols) return SKOG_ENOMEM;
  tel->element_cols = cols;
  int8_t *contact = realloc(tel->element_contact, n);
  if (!contact) return SKOG_ENOMEM;
  tel->element_contact = contact;
  int16_t *ids = realloc(tel->element_ids, 2 * n * sizeof *ids);
  if (!ids) return SKOG_ENOMEM;
  tel->element_ids = ids;
  tel->element_cap = n;
  skog_tyre_elements_t *m = &tel->elements;
  m->disc = ids;
  m->index = ids + n;
  m->theta = cols;
  m->deflection = cols + n;
  m->force = cols + 2 * n;
  m->pressure = cols + 3 * n;
  m->tip_x = cols + 4 * n;
  m->tip_y = cols + 5 * n;
  m->tip_z = cols + 6 * n;
  m->in_contact = contact;
  return SKOG_OK;
}

#define EL_OFF(field) offsetof(skog_tyre_element, field)

int skog_telemetry_elements(skog_telemetry *tel, int tyre, const skog_tyre_element *el,
                            size_t n, skog_error *err) {
  if (!tel || (!el && n > 0)) return tool_fail(err, SKOG_EINVAL, "telemetry: elements: NULL");
  if (!tel->started)
    return tool_fail(err, SKOG_EINVAL, "telemetry: elements: no skog_telemetry_begin_step yet");
  if (!tel->due[SKOG_TELEMETRY_ELEMENTS]) return 0;
  if (tyre < 0 || tyre > 99999)
    return tool_fail(err, SKOG_EINVAL, "telemetry: elements: tyre %d is not 0 to 99999", tyre);
  /* DISCS * ELEMENTS is at most 15 * 1440 (docs/formats/tyre.md); allow
   * far more, but keep the count inside the message's int32_t. */
  if (n > (1u << 24))
    return tool_fail(err, SKOG_EINVAL, "telemetry: elements: %zu elements", n);
  size_t stride = n ? el[0].struct_size : 0;
  if (n && stride < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: elements: struct_size %zu", stride);
  if (element_reserve(tel, n ? n : 1) != SKOG_OK)
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  skog_tyre_elements_t *m = &tel->elements;
  int max_disc = -1, max_index = -1;
  size_t kept = 0;
  for (size_t k = 0; k < n; k++) {
    const char *e = (const char *)el + k * stride;
    int disc = 0, index = 0, contact = 0;
    double theta = 0, d = 0, f = 0, p = 0, tip[3] = {0, 0, 0};
    if (has(stride, EL_OFF(disc), sizeof disc)) memcpy(&disc, e + EL_OFF(disc), sizeof disc);
    if (has(stride, EL_OFF(index), sizeof index)) memcpy(&index, e + EL_OFF(index), sizeof index);
    if (has(stride, EL_OFF(in_contact), sizeof contact))
      memcpy(&contact, e + EL_OFF(in_contact), sizeof contact);
    if (disc < 0 || disc >= INT16_MAX || index < 0 || index >= INT16_MAX)
      return tool_fail(err, SKOG_EINVAL, "telemetry: elements: disc %d or index %d out of range",
                      disc, index);
    /* The tyre's layout counts every element, the message only those kept. */
    if (disc > max_disc) max_disc = disc;
    if (index > max_index) max_index = index;
    if (!contact && !tel->element_all) continue;
    if (has(stride, EL_OFF(theta), sizeof theta)) memcpy(&theta, e + EL_OFF(theta), sizeof theta);
    if (has(stride, EL_OFF(deflection), sizeof d)) memcpy(&d, e + EL_OFF(deflection), sizeof d);
    if (has(stride, EL_OFF(force), sizeof f)) memcpy(&f, e + EL_OFF(force), sizeof f);
    if (has(stride, EL_OFF(pressure), sizeof p)) memcpy(&p, e + EL_OFF(pressure), sizeof p);
    if (has(stride, EL_OFF(tip), sizeof tip)) memcpy(tip, e + EL_OFF(tip), sizeof tip);
    m->disc[kept] = (int16_t)disc;
    m->index[kept] = (int16_t)index;
    m->theta[kept] = (float)theta;
    m->deflection[kept] = (float)d;
    m->force[kept] = (float)f;
    m->pressure[kept] = (float)p;
    m->tip_x[kept] = (float)tip[0];
    m->tip_y[kept] = (float)tip[1];
    m->tip_z[kept] = (float)tip[2];
    m->in_contact[kept] = contact ? 1 : 0;
    kept++;
  }
  m->utime = tel->utime;
  m->step = tel->step;
  m->tyre = (int16_t)tyre;
  m->ndiscs = (int16_t)(max_disc + 1);
  m->elements_per_disc = (int16_t)(max_index + 1);
  m->nelements = (int32_t)kept;
  char channel[TEL_CHANNEL_MAX + 8];
  snprintf(channel, sizeof channel, "%s%d", tel->ch_elements, tyre);
  int size = skog_tyre_elements_t_encoded_size(m);
  if (enc_reserve(tel, (size_t)size) != SKOG_OK)
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  int rc = publish(tel, channel, size, skog_tyre_elements_t_encode(tel->enc, 0, size, m), err);
  if (rc != SKOG_OK) return rc;
  tel->count[SKOG_TELEMETRY_ELEMENTS]++;
  return 1;
}

#define MS_OFF(field) offsetof(skog_telemetry_machine, field)

int skog_telemetry_state(skog_telemetry *tel, const skog_telemetry_machine *in, skog_error *err) {
  if (!tel || !in || in->struct_size < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: state: NULL or no struct_size");
  if (!tel->started)
    return tool_fail(err, SKOG_EINVAL, "telemetry: state: no skog_telemetry_begin_step yet");
  if (!tel->due[SKOG_TELEMETRY_STATE]) return 0;
  skog_telemetry_machine s = SKOG_TELEMETRY_MACHINE_INIT;
  memcpy(&s, in, in->struct_size < sizeof s ? in->struct_size : sizeof s);
  if (s.nbogies < 0 || s.nbogies > INT16_MAX || (s.nbogies > 0 && !s.bogie_pitch) ||
      s.nwheels < 0 || s.nwheels > INT16_MAX || (s.nwheels > 0 && !s.wheel_speed))
    return tool_fail(err, SKOG_EINVAL, "telemetry: state: nbogies %d or nwheels %d without data",
                    s.nbogies, s.nwheels);
  skog_machine_state_t m;
  memset(&m, 0, sizeof m);
  m.utime = tel->utime;
  m.step = tel->step;
  m.distance = tel->distance;
  m.speed = s.speed;
  memcpy(m.position, s.position, sizeof m.position);
  memcpy(m.velocity, s.velocity, sizeof m.velocity);
  memcpy(m.rpy, s.rpy, sizeof m.rpy);
  memcpy(m.angular_velocity, s.angular_velocity, sizeof m.angular_velocity);
  m.articulation_yaw = s.articulation_yaw;
  m.articulation_roll = s.articulation_roll;
  m.nbogies = (int16_t)s.nbogies;
  m.bogie_pitch = (double *)s.bogie_pitch; /* encode only reads */
  m.nwheels = (int16_t)s.nwheels;
  m.wheel_speed = (double *)s.wheel_speed;
  int size = skog_machine_state_t_encoded_size(&m);
  if (enc_reserve(tel, (size_t)size) != SKOG_OK)
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  int rc = publish(tel, tel->ch_state, size, skog_machine_state_t_encode(tel->enc, 0, size, &m), err);
  if (rc != SKOG_OK) return rc;
  tel->due[SKOG_TELEMETRY_STATE] = 0;
  tel->count[SKOG_TELEMETRY_STATE]++;
  return 1;
}

#define ST_OFF(field) offsetof(skog_soil_tyre_info, field)

int skog_telemetry_soil(skog_telemetry *tel, const skog_telemetry_soil_state *in, skog_error *err) {
  if (!tel || !in || in->struct_size < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: soil: NULL or no struct_size");
  if (!tel->started)
    return tool_fail(err, SKOG_EINVAL, "telemetry: soil: no skog_telemetry_begin_step yet");
  if (!tel->soil_due) return 0;
  skog_telemetry_soil_state s = SKOG_TELEMETRY_SOIL_STATE_INIT;
  memcpy(&s, in, in->struct_size < sizeof s ? in->struct_size : sizeof s);
  if (s.ntyres < 0 || s.ntyres > tel->max_tyres || (s.ntyres > 0 && (!s.tyres || !s.rut_depth)))
    return tool_fail(err, SKOG_EINVAL, "telemetry: soil: ntyres %d (max_tyres %d) or no data",
                    s.ntyres, tel->max_tyres);
  size_t stride = s.ntyres ? s.tyres[0].struct_size : 0;
  if (s.ntyres && stride < sizeof(size_t))
    return tool_fail(err, SKOG_EINVAL, "telemetry: soil: struct_size %zu", stride);
  const size_t n = (size_t)s.ntyres;
  double *cols = tel->soil_cols;
  int32_t *ints = tel->soil_ints;
  for (size_t i = 0; i < n; i++) {
    const char *t = (const char *)s.tyres + i * stride;
    const size_t src[3] = {ST_OFF(sinkage), ST_OFF(compaction_resistance), ST_OFF(compaction_work)};
    for (int c = 0; c < 3; c++) {
      double v = 0;
      if (has(stride, src[c], sizeof v)) memcpy(&v, t + src[c], sizeof v);
      cols[c * n + i] = v;
    }
    cols[3 * n + i] = s.rut_depth[i];
    int on = 0;
    if (has(stride, ST_OFF(elements_on_soil), sizeof on)) memcpy(&on, t + ST_OFF(elements_on_soil), sizeof on);
    ints[i] = on;
  }
  skog_soil_state_t m;
  memset(&m, 0, sizeof m);
  m.utime = tel->utime;
  m.step = tel->step;
  m.distance = tel->distance;
  m.ntyres = (int16_t)n;
  m.sinkage = cols, m.compaction_resistance = cols + n, m.compaction_work = cols + 2 * n;
  m.rut_depth = cols + 3 * n, m.elements_on_soil = ints;
  m.rut_depth_max = s.stats.rut_depth_max;
  m.work_total = s.stats.compaction_work;
  m.nodes_touched = s.stats.nodes_touched > INT64_MAX ? INT64_MAX : (int64_t)s.stats.nodes_touched;
  int size = skog_soil_state_t_encoded_size(&m);
  if (enc_reserve(tel, (size_t)size) != SKOG_OK)
    return tool_fail(err, SKOG_ENOMEM, "telemetry: out of memory");
  int rc = publish(tel, tel->ch_soil, size, skog_soil_state_t_encode(tel->enc, 0, size, &m), err);
  if (rc != SKOG_OK) return rc;
  tel->soil_due = 0;
  tel->count[SKOG_TELEMETRY_SOIL]++;
  return 1;
}

int64_t skog_telemetry_count(const skog_telemetry *tel, int channel_class) {
  if (!tel || channel_class < 0 || channel_class > 4) return 0;
  return tel->count[channel_class];
}

int skog_telemetry_close(skog_telemetry *tel) {
  if (!tel) return SKOG_OK;
  int rc = tel_writer_close(tel->writer) == 0 ? SKOG_OK : SKOG_EIO;
  if (tel->lcm) lcm_destroy(tel->lcm);
  free(tel->tyre_cols);
  free(tel->tyre_ints);
  free(tel->soil_cols);
  free(tel->soil_ints);
  free(tel->element_cols);
  free(tel->element_contact);
  free(tel->element_ids);
  free(tel->enc);
  free(tel);
  return rc;
}
