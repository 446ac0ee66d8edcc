/* The machine file parser and its validation (docs/formats/machine.md).
 *
 * Line oriented: "skog-machine 1" first, then [section] or [section NAME]
 * headers and "key = value" lines; '#' starts a comment. Each section kind
 * has a key table that says which keys it takes, how many numbers, in what
 * range and whether they are required, so that every message can name the
 * file, line, section and key. */
#include "machine.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tir_text.h"
#include "tool_error.h"
#include "tool_util.h"

#define DEG (TOOL_PI / 180.0)

/* --- messages ---------------------------------------------------------------- */


/* --- section kinds and their keys -------------------------------------------- */

enum { S_MACHINE, S_PART, S_JOINT, S_WHEEL, S_DRIVELINE, S_STEERING, S_PAYLOAD, S_COUNT };
static const char *const section_kind[S_COUNT] = {"machine",   "part",     "joint",  "wheel",
                                                  "driveline", "steering", "payload"};
/* Sections that carry a name and may repeat. */
static int kind_named(int k) { return k == S_PART || k == S_JOINT || k == S_WHEEL; }

/* Value kinds. */
enum {
  V_NUM,   /* n numbers, each in [min, max] */
  V_NAME,  /* one name */
  V_NAMES, /* two names */
  V_PATH,  /* the rest of the line, or a double-quoted string */
  V_TYPE,  /* a joint type word */
  V_ROLE   /* a joint role word */
};

typedef struct {
  int section;
  const char *key;
  int kind;
  int n;           /* numbers for V_NUM */
  double min, max; /* each number's range, in the file's units */
  int required;
  const char *unit; /* for messages */
} key_def;

#define BIG 1e6
/* Ranges are generous bounds of plausibility: they catch typos and units
 * (mm for m, t for kg), not design choices. */
static const key_def keys[] = {
    {S_MACHINE, "name", V_NAME, 0, 0, 0, 0, ""},
    {S_MACHINE, "gravity", V_NUM, 1, 0, 100, 0, "m/s^2"},

    {S_PART, "mass", V_NUM, 1, 1e-3, 1e6, 1, "kg"},
    {S_PART, "cg", V_NUM, 3, -100, 100, 1, "m"},
    {S_PART, "inertia", V_NUM, 3, 1e-6, 1e8, 1, "kg m^2"},
    {S_PART, "products", V_NUM, 3, -1e8, 1e8, 0, "kg m^2"},
    {S_PART, "box", V_NUM, 3, 0, 100, 0, "m"},

    {S_JOINT, "type", V_TYPE, 0, 0, 0, 1, ""},
    {S_JOINT, "parts", V_NAMES, 0, 0, 0, 1, ""},
    {S_JOINT, "anchor", V_NUM, 3, -100, 100, 0, "m"},
    {S_JOINT, "axis", V_NUM, 3, -BIG, BIG, 0, ""},
    {S_JOINT, "axis1", V_NUM, 3, -BIG, BIG, 0, ""},
    {S_JOINT, "axis2", V_NUM, 3, -BIG, BIG, 0, ""},
    {S_JOINT, "limits", V_NUM, 2, -180, 180, 0, "deg"},
    {S_JOINT, "limits1", V_NUM, 2, -180, 180, 0, "deg"},
    {S_JOINT, "limits2", V_NUM, 2, -180, 180, 0, "deg"},
    {S_JOINT, "role", V_ROLE, 0, 0, 0, 0, ""},

    {S_WHEEL, "carrier", V_NAME, 0, 0, 0, 1, ""},
    {S_WHEEL, "centre", V_NUM, 3, -100, 100, 1, "m"},
    {S_WHEEL, "axis", V_NUM, 3, -BIG, BIG, 1, ""},
    {S_WHEEL, "mass", V_NUM, 1, 1e-3, 1e5, 1, "kg"},
    {S_WHEEL, "inertia", V_NUM, 2, 1e-6, 1e6, 1, "kg m^2"},
    {S_WHEEL, "tyre", V_PATH, 0, 0, 0, 1, ""},

    /* The drive's bounds are what stays stable at dt = 1 ms, with a margin
     * (docs/formats/machine.md): on track 5, gains of 1000 diverged from a
     * torque of 1.5e4 N m on; at 1e5 N m a speed_kp of 178 diverged, 143 ran;
     * the corner 1e5 N m, kp 50, ki 100 runs. */
    {S_DRIVELINE, "max_wheel_torque", V_NUM, 1, 1e-3, 1e5, 1, "N m"},
    {S_DRIVELINE, "rolling_radius", V_NUM, 1, 0.01, 10, 1, "m"},
    {S_DRIVELINE, "speed_kp", V_NUM, 1, 0, 50, 1, ""},
    {S_DRIVELINE, "speed_ki", V_NUM, 1, 0, 100, 1, "1/s"},
    {S_DRIVELINE, "max_acceleration", V_NUM, 1, 1e-3, 100, 1, "m/s^2"},
    {S_DRIVELINE, "brake_torque", V_NUM, 1, 1e-3, 1e7, 1, "N m"},

    {S_STEERING, "joint", V_NAME, 0, 0, 0, 1, ""},
    {S_STEERING, "max_angle", V_NUM, 1, 0.1, 89, 1, "deg"},
    {S_STEERING, "max_rate", V_NUM, 1, 0.01, 360, 1, "deg/s"},
    {S_STEERING, "max_torque", V_NUM, 1, 1, 1e8, 1, "N m"},
    {S_STEERING, "gain", V_NUM, 1, 0.01, 1000, 1, "1/s"},

    {S_PAYLOAD, "part", V_NAME, 0, 0, 0, 1, ""},
    {S_PAYLOAD, "cg", V_NUM, 3, -100, 100, 1, "m"},
    {S_PAYLOAD, "size", V_NUM, 3, 1e-3, 100, 1, "m"},
    {S_PAYLOAD, "max_mass", V_NUM, 1, 1, 1e6, 1, "kg"},
};
#define NKEYS (sizeof keys / sizeof keys[0])
#define MAX_KEYS_PER_SECTION 16

/* What one section holds while it is read: every key's line (0 = absent)
 * and its value. */
typedef struct {
  int kind;
  unsigned line;
  char name[MC_NAME_MAX];
  unsigned key_line[NKEYS];
  double num[NKEYS][3];
  char word[NKEYS][2][MC_NAME_MAX];
  char path[MC_PATH_MAX];
} section;

typedef struct {
  const char *name;
  skog_error *err;
  mc_machine *m;
  int seen_single[S_COUNT]; /* line of the unnamed sections already read */
  /* names of parts/joints/wheels as they appear, for the cross references
   * resolved at the end */
  char joint_parts[MC_MAX_JOINTS][2][MC_NAME_MAX];
  unsigned joint_key_line[MC_MAX_JOINTS][NKEYS];
  char wheel_carrier[MC_MAX_WHEELS][MC_NAME_MAX];
  unsigned wheel_carrier_line[MC_MAX_WHEELS];
  char steering_joint[MC_NAME_MAX];
  unsigned steering_joint_line;
  char payload_part[MC_NAME_MAX];
  unsigned payload_part_line;
} reader;

/* "FILE:LINE: [sec NAME]: key: what". */
#if defined(__GNUC__)
__attribute__((format(printf, 6, 7)))
#endif
static int at(reader *r, unsigned line, const section *s, const char *key, int code, const char *fmt,
              ...) {
  char what[160], where[96] = "";
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (s) {
    if (s->name[0])
      snprintf(where, sizeof where, "[%s %s]: ", section_kind[s->kind], s->name);
    else
      snprintf(where, sizeof where, "[%s]: ", section_kind[s->kind]);
  }
  return tool_fail(r->err, code, "%s:%u: %s%s%s%s", r->name, line, where, key ? key : "",
                 key ? ": " : "", what);
}

/* A lone CR inside a line is a blank too (a CRLF's is cut by sk_tir_next_line). */
static int is_space(char c) { return sk_tir_is_space(c) || c == '\r'; }
/* A machine's names may also hold '-' (the tyre file's may not). */
static int is_name_char(char c) { return sk_tir_is_name_char(c) || c == '-'; }

static const char *skip_space(const char *p, const char *end) {
  while (p < end && is_space(*p)) p++;
  return p;
}

/* A name token at p: its length, 0 if none or too long. */
static size_t name_length(const char *p, const char *end) {
  if (p >= end || !sk_tir_is_name_start(*p)) return 0;
  const char *q = p;
  while (q < end && is_name_char(*q)) q++;
  size_t n = (size_t)(q - p);
  return n < MC_NAME_MAX ? n : 0;
}

static const key_def *find_key(int sec, const char *k, size_t n, size_t *index) {
  for (size_t i = 0; i < NKEYS; i++)
    if (keys[i].section == sec && strlen(keys[i].key) == n && memcmp(keys[i].key, k, n) == 0) {
      *index = i;
      return &keys[i];
    }
  return NULL;
}

static int key_index(int sec, const char *k) {
  size_t i;
  return find_key(sec, k, strlen(k), &i) ? (int)i : -1;
}

/* Value of key k in section s (the key must be present). */
static const double *num(const section *s, int sec, const char *k) {
  return s->num[key_index(sec, k)];
}
static int has(const section *s, int sec, const char *k) {
  return s->key_line[key_index(sec, k)] != 0;
}
static unsigned line_of(const section *s, int sec, const char *k) {
  return s->key_line[key_index(sec, k)];
}

/* Parses the value of one key (text [p, end), comment already cut). */
static int parse_value(reader *r, section *s, unsigned line, const key_def *kd, size_t ki,
                       const char *p, const char *end) {
  p = skip_space(p, end);
  while (end > p && is_space(end[-1])) end--;
  char shown[64];
  switch (kd->kind) {
    case V_NUM: {
      for (int i = 0; i < kd->n; i++) {
        p = skip_space(p, end);
        if (p >= end)
          return at(r, line, s, kd->key, SKOG_EFORMAT, "expected %d number%s, got %d", kd->n,
                    kd->n > 1 ? "s" : "", i);
        size_t n = 0;
        while (p + n < end && !is_space(p[n])) n++;
        if (n > 64 || !sk_tir_number_syntax(p, n)) {
          sk_tir_printable(shown, sizeof shown, p, n);
          return at(r, line, s, kd->key, SKOG_EFORMAT, "'%s' is not a number", shown);
        }
        double v = sk_tir_parse_number(p, n);
        if (!isfinite(v) || v < kd->min || v > kd->max)
          return at(r, line, s, kd->key, SKOG_ERANGE, "%.*s is out of range [%g, %g]%s%s", (int)n, p,
                    kd->min, kd->max, kd->unit[0] ? " " : "", kd->unit);
        s->num[ki][i] = v;
        p += n;
      }
      p = skip_space(p, end);
      if (p < end)
        return at(r, line, s, kd->key, SKOG_EFORMAT, "expected %d number%s, got more", kd->n,
                  kd->n > 1 ? "s" : "");
      return SKOG_OK;
    }
    case V_NAME:
    case V_NAMES:
    case V_TYPE:
    case V_ROLE: {
      int count = kd->kind == V_NAMES ? 2 : 1;
      for (int i = 0; i < count; i++) {
        p = skip_space(p, end);
        size_t n = name_length(p, end);
        if (n == 0 || (p + n < end && !is_space(p[n]))) {
          size_t m = 0;
          while (p + m < end && !is_space(p[m])) m++;
          if (m == 0)
            return at(r, line, s, kd->key, SKOG_EFORMAT, "expected %s", count == 2 ? "two names" : "a name");
          sk_tir_printable(shown, sizeof shown, p, m);
          return at(r, line, s, kd->key, SKOG_EFORMAT,
                    "'%s' is not a name (a letter or _, then letters, digits, _ or -, at most %d)",
                    shown, MC_NAME_MAX - 1);
        }
        memcpy(s->word[ki][i], p, n);
        s->word[ki][i][n] = '\0';
        p += n;
      }
      p = skip_space(p, end);
      if (p < end)
        return at(r, line, s, kd->key, SKOG_EFORMAT, "unexpected text after the %s",
                  count == 2 ? "two names" : "name");
      if (kd->kind == V_TYPE) {
        const char *w = s->word[ki][0];
        if (strcmp(w, "fixed") && strcmp(w, "hinge") && strcmp(w, "universal"))
          return at(r, line, s, kd->key, SKOG_EFORMAT,
                    "'%s' is not a joint type (fixed, hinge, universal)", w);
      }
      if (kd->kind == V_ROLE) {
        const char *w = s->word[ki][0];
        if (strcmp(w, "none") && strcmp(w, "bogie_front") && strcmp(w, "bogie_rear"))
          return at(r, line, s, kd->key, SKOG_EFORMAT,
                    "'%s' is not a role (none, bogie_front, bogie_rear)", w);
      }
      return SKOG_OK;
    }
    case V_PATH: {
      size_t n;
      if (p < end && *p == '"') {
        const char *q = memchr(p + 1, '"', (size_t)(end - p - 1));
        if (!q) return at(r, line, s, kd->key, SKOG_EFORMAT, "unterminated quoted path");
        if (skip_space(q + 1, end) != end)
          return at(r, line, s, kd->key, SKOG_EFORMAT, "unexpected text after the quoted path");
        p++;
        n = (size_t)(q - p);
      } else {
        n = (size_t)(end - p);
      }
      if (n == 0) return at(r, line, s, kd->key, SKOG_EFORMAT, "empty path");
      if (n >= MC_PATH_MAX)
        return at(r, line, s, kd->key, SKOG_ERANGE, "path longer than %d bytes", MC_PATH_MAX - 1);
      for (size_t i = 0; i < n; i++)
        if ((unsigned char)p[i] < 0x20)
          return at(r, line, s, kd->key, SKOG_EFORMAT, "control character in the path");
      memcpy(s->path, p, n);
      s->path[n] = '\0';
      return SKOG_OK;
    }
  }
  return SKOG_OK;
}

/* --- turning a finished section into the machine ------------------------------ */

static int unit_vector(reader *r, const section *s, int sec, const char *k, double out[3]) {
  const double *v = num(s, sec, k);
  double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 1e-9) || !isfinite(n))
    return at(r, line_of(s, sec, k), s, k, SKOG_ERANGE, "the axis has no length");
  for (int i = 0; i < 3; i++) out[i] = v[i] / n;
  return SKOG_OK;
}

static int limits(reader *r, const section *s, const char *k, double *lo, double *hi) {
  *lo = 1, *hi = -1; /* none */
  if (!has(s, S_JOINT, k)) return SKOG_OK;
  const double *v = num(s, S_JOINT, k);
  if (!(v[0] < v[1]))
    return at(r, line_of(s, S_JOINT, k), s, k, SKOG_ERANGE, "the lower limit %g is not below the upper %g",
              v[0], v[1]);
  *lo = v[0] * DEG, *hi = v[1] * DEG;
  return SKOG_OK;
}

/* Keys a joint of this type may not carry. */
static int forbid(reader *r, const section *s, const char *k, const char *type) {
  if (has(s, S_JOINT, k))
    return at(r, line_of(s, S_JOINT, k), s, k, SKOG_EKEY, "not a key of a %s joint", type);
  return SKOG_OK;
}
static int need(reader *r, const section *s, int sec, const char *k) {
  if (!has(s, sec, k))
    return at(r, s->line, s, k, SKOG_EKEY, "missing");
  return SKOG_OK;
}

static int finish_joint(reader *r, const section *s) {
  mc_machine *m = r->m;
  mc_joint *j = &m->joints[m->njoints];
  memset(j, 0, sizeof *j);
  memcpy(j->name, s->name, sizeof j->name);
  j->line = s->line;
  int kt = key_index(S_JOINT, "type"), kp = key_index(S_JOINT, "parts");
  const char *type = s->word[kt][0];
  int rc;
  j->lo1 = j->lo2 = 1, j->hi1 = j->hi2 = -1;
  if (strcmp(type, "fixed") == 0) {
    j->type = MC_JOINT_FIXED;
    const char *no[] = {"anchor", "axis", "axis1", "axis2", "limits", "limits1", "limits2", "role"};
    for (size_t i = 0; i < sizeof no / sizeof no[0]; i++)
      if ((rc = forbid(r, s, no[i], "fixed"))) return rc;
  } else if (strcmp(type, "hinge") == 0) {
    j->type = MC_JOINT_HINGE;
    const char *no[] = {"axis1", "axis2", "limits1", "limits2"};
    for (size_t i = 0; i < sizeof no / sizeof no[0]; i++)
      if ((rc = forbid(r, s, no[i], "hinge"))) return rc;
    if ((rc = need(r, s, S_JOINT, "anchor")) || (rc = need(r, s, S_JOINT, "axis"))) return rc;
    if ((rc = unit_vector(r, s, S_JOINT, "axis", j->axis1))) return rc;
    if ((rc = limits(r, s, "limits", &j->lo1, &j->hi1))) return rc;
  } else {
    j->type = MC_JOINT_UNIVERSAL;
    const char *no[] = {"axis", "limits", "role"};
    for (size_t i = 0; i < sizeof no / sizeof no[0]; i++)
      if ((rc = forbid(r, s, no[i], "universal"))) return rc;
    if ((rc = need(r, s, S_JOINT, "anchor")) || (rc = need(r, s, S_JOINT, "axis1")) ||
        (rc = need(r, s, S_JOINT, "axis2")))
      return rc;
    if ((rc = unit_vector(r, s, S_JOINT, "axis1", j->axis1))) return rc;
    if ((rc = unit_vector(r, s, S_JOINT, "axis2", j->axis2))) return rc;
    double d = j->axis1[0] * j->axis2[0] + j->axis1[1] * j->axis2[1] + j->axis1[2] * j->axis2[2];
    /* ODE's universal joint keeps its axes at right angles */
    if (fabs(d) > 1e-6)
      return at(r, line_of(s, S_JOINT, "axis2"), s, "axis2", SKOG_ERANGE,
                "not at right angles to axis1 (cos %.3g)", d);
    if ((rc = limits(r, s, "limits1", &j->lo1, &j->hi1))) return rc;
    if ((rc = limits(r, s, "limits2", &j->lo2, &j->hi2))) return rc;
  }
  if (has(s, S_JOINT, "anchor")) memcpy(j->anchor, num(s, S_JOINT, "anchor"), sizeof j->anchor);
  j->role = MC_ROLE_NONE;
  if (has(s, S_JOINT, "role")) {
    const char *w = s->word[key_index(S_JOINT, "role")][0];
    j->role = strcmp(w, "bogie_front") == 0 ? MC_ROLE_BOGIE_FRONT
              : strcmp(w, "bogie_rear") == 0 ? MC_ROLE_BOGIE_REAR
                                             : MC_ROLE_NONE;
  }
  memcpy(r->joint_parts[m->njoints], s->word[kp], sizeof r->joint_parts[0]);
  memcpy(r->joint_key_line[m->njoints], s->key_line, sizeof s->key_line);
  m->njoints++;
  return SKOG_OK;
}

/* Inertia about the cg must be that of a real body: ODE asserts on one that
 * is not positive definite. */
static int check_inertia(reader *r, const section *s, unsigned line, const double I[6]) {
  if (!mc_inertia_physical(I, 1e-9)) {
    double ev[3];
    mc_inertia_eigen(I, ev);
    return at(r, line, s, "inertia", SKOG_ERANGE,
              "not a real body's inertia: principal moments %g %g %g must be positive and each at "
              "most the sum of the other two",
              ev[0], ev[1], ev[2]);
  }
  return SKOG_OK;
}

static int finish_section(reader *r, section *s) {
  mc_machine *m = r->m;
  int rc;
  /* required keys */
  for (size_t i = 0; i < NKEYS; i++)
    if (keys[i].section == s->kind && keys[i].required && !s->key_line[i])
      return at(r, s->line, s, keys[i].key, SKOG_EKEY, "missing");
  switch (s->kind) {
    case S_MACHINE:
      if (has(s, S_MACHINE, "name"))
        memcpy(m->name, s->word[key_index(S_MACHINE, "name")][0], sizeof m->name);
      if (has(s, S_MACHINE, "gravity")) m->gravity = num(s, S_MACHINE, "gravity")[0];
      return SKOG_OK;
    case S_PART: {
      mc_part *p = &m->parts[m->nparts];
      memset(p, 0, sizeof *p);
      memcpy(p->name, s->name, sizeof p->name);
      p->line = s->line;
      p->mass = num(s, S_PART, "mass")[0];
      memcpy(p->cg, num(s, S_PART, "cg"), sizeof p->cg);
      memcpy(p->inertia, num(s, S_PART, "inertia"), 3 * sizeof(double));
      if (has(s, S_PART, "products")) memcpy(p->inertia + 3, num(s, S_PART, "products"), 3 * sizeof(double));
      if (has(s, S_PART, "box")) memcpy(p->box, num(s, S_PART, "box"), sizeof p->box);
      if ((rc = check_inertia(r, s, line_of(s, S_PART, has(s, S_PART, "products") ? "products" : "inertia"),
                              p->inertia)))
        return rc;
      m->nparts++;
      return SKOG_OK;
    }
    case S_JOINT:
      return finish_joint(r, s);
    case S_WHEEL: {
      mc_wheel *w = &m->wheels[m->nwheels];
      memset(w, 0, sizeof *w);
      memcpy(w->name, s->name, sizeof w->name);
      w->line = s->line;
      memcpy(w->centre, num(s, S_WHEEL, "centre"), sizeof w->centre);
      if ((rc = unit_vector(r, s, S_WHEEL, "axis", w->axis))) return rc;
      w->mass = num(s, S_WHEEL, "mass")[0];
      w->i_spin = num(s, S_WHEEL, "inertia")[0];
      w->i_other = num(s, S_WHEEL, "inertia")[1];
      /* a body of revolution: I_spin <= 2 I_other (the flat disc is the limit) */
      if (w->i_spin > 2 * w->i_other * (1 + 1e-9))
        return at(r, line_of(s, S_WHEEL, "inertia"), s, "inertia", SKOG_ERANGE,
                  "spin moment %g exceeds twice the transverse moment %g: no real wheel",
                  w->i_spin, w->i_other);
      memcpy(w->tyre, s->path, sizeof w->tyre);
      memcpy(r->wheel_carrier[m->nwheels], s->word[key_index(S_WHEEL, "carrier")][0], MC_NAME_MAX);
      r->wheel_carrier_line[m->nwheels] = line_of(s, S_WHEEL, "carrier");
      m->nwheels++;
      return SKOG_OK;
    }
    case S_DRIVELINE: {
      mc_driveline *d = &m->driveline;
      d->max_wheel_torque = num(s, S_DRIVELINE, "max_wheel_torque")[0];
      d->rolling_radius = num(s, S_DRIVELINE, "rolling_radius")[0];
      d->speed_kp = num(s, S_DRIVELINE, "speed_kp")[0];
      d->speed_ki = num(s, S_DRIVELINE, "speed_ki")[0];
      d->max_acceleration = num(s, S_DRIVELINE, "max_acceleration")[0];
      d->brake_torque = num(s, S_DRIVELINE, "brake_torque")[0];
      return SKOG_OK;
    }
    case S_STEERING: {
      mc_steering *st = &m->steering;
      st->present = 1;
      st->max_angle = num(s, S_STEERING, "max_angle")[0] * DEG;
      st->max_rate = num(s, S_STEERING, "max_rate")[0] * DEG;
      st->max_torque = num(s, S_STEERING, "max_torque")[0];
      st->gain = num(s, S_STEERING, "gain")[0];
      memcpy(r->steering_joint, s->word[key_index(S_STEERING, "joint")][0], MC_NAME_MAX);
      r->steering_joint_line = line_of(s, S_STEERING, "joint");
      return SKOG_OK;
    }
    case S_PAYLOAD: {
      mc_payload *pl = &m->payload;
      pl->present = 1;
      memcpy(pl->cg, num(s, S_PAYLOAD, "cg"), sizeof pl->cg);
      memcpy(pl->size, num(s, S_PAYLOAD, "size"), sizeof pl->size);
      pl->max_mass = num(s, S_PAYLOAD, "max_mass")[0];
      memcpy(r->payload_part, s->word[key_index(S_PAYLOAD, "part")][0], MC_NAME_MAX);
      r->payload_part_line = line_of(s, S_PAYLOAD, "part");
      return SKOG_OK;
    }
  }
  return SKOG_OK;
}

/* --- lookups -------------------------------------------------------------------- */

int mc_find_part(const mc_machine *m, const char *name) {
  for (int i = 0; i < m->nparts; i++)
    if (strcmp(m->parts[i].name, name) == 0) return i;
  return -1;
}
int mc_find_wheel(const mc_machine *m, const char *name) {
  for (int i = 0; i < m->nwheels; i++)
    if (strcmp(m->wheels[i].name, name) == 0) return i;
  return -1;
}
int mc_find_joint(const mc_machine *m, const char *name) {
  for (int i = 0; i < m->njoints; i++)
    if (strcmp(m->joints[i].name, name) == 0) return i;
  return -1;
}

/* --- the whole machine: references and topology -------------------------------- */

static int find_root(int *parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

static int resolve(reader *r) {
  mc_machine *m = r->m;
  if (m->nparts == 0) return tool_fail(r->err, SKOG_EFORMAT, "%s: no [part] section", r->name);
  if (m->nwheels == 0) return tool_fail(r->err, SKOG_EFORMAT, "%s: no [wheel] section", r->name);
  if (!r->seen_single[S_DRIVELINE])
    return tool_fail(r->err, SKOG_EFORMAT, "%s: no [driveline] section", r->name);
  /* names: unique across parts and wheels (both become bodies), and joints */
  for (int i = 0; i < m->nparts; i++) {
    for (int k = 0; k < i; k++)
      if (strcmp(m->parts[i].name, m->parts[k].name) == 0)
        return tool_fail(r->err, SKOG_EFORMAT, "%s:%u: [part %s]: name already used on line %u",
                       r->name, m->parts[i].line, m->parts[i].name, m->parts[k].line);
  }
  for (int i = 0; i < m->nwheels; i++) {
    int p = mc_find_part(m, m->wheels[i].name);
    if (p >= 0)
      return tool_fail(r->err, SKOG_EFORMAT, "%s:%u: [wheel %s]: name already used by the part on line %u",
                     r->name, m->wheels[i].line, m->wheels[i].name, m->parts[p].line);
    for (int k = 0; k < i; k++)
      if (strcmp(m->wheels[i].name, m->wheels[k].name) == 0)
        return tool_fail(r->err, SKOG_EFORMAT, "%s:%u: [wheel %s]: name already used on line %u",
                       r->name, m->wheels[i].line, m->wheels[i].name, m->wheels[k].line);
  }
  for (int i = 0; i < m->njoints; i++)
    for (int k = 0; k < i; k++)
      if (strcmp(m->joints[i].name, m->joints[k].name) == 0)
        return tool_fail(r->err, SKOG_EFORMAT, "%s:%u: [joint %s]: name already used on line %u",
                       r->name, m->joints[i].line, m->joints[i].name, m->joints[k].line);
  /* joints' parts */
  int kp = key_index(S_JOINT, "parts");
  for (int i = 0; i < m->njoints; i++) {
    mc_joint *j = &m->joints[i];
    unsigned line = r->joint_key_line[i][kp];
    for (int k = 0; k < 2; k++) {
      j->part[k] = mc_find_part(m, r->joint_parts[i][k]);
      if (j->part[k] < 0)
        return tool_fail(r->err, SKOG_EKEY, "%s:%u: [joint %s]: parts: no part named '%s'%s", r->name,
                       line, j->name, r->joint_parts[i][k],
                       mc_find_wheel(m, r->joint_parts[i][k]) >= 0
                           ? " (a wheel turns on its carrier; it takes no joint)"
                           : "");
    }
    if (j->part[0] == j->part[1])
      return tool_fail(r->err, SKOG_EFORMAT, "%s:%u: [joint %s]: parts: a part joined to itself",
                     r->name, line, j->name);
  }
  for (int i = 0; i < m->nwheels; i++) {
    m->wheels[i].carrier = mc_find_part(m, r->wheel_carrier[i]);
    if (m->wheels[i].carrier < 0)
      return tool_fail(r->err, SKOG_EKEY, "%s:%u: [wheel %s]: carrier: no part named '%s'", r->name,
                     r->wheel_carrier_line[i], m->wheels[i].name, r->wheel_carrier[i]);
  }
  if (m->steering.present) {
    m->steering.joint = mc_find_joint(m, r->steering_joint);
    if (m->steering.joint < 0)
      return tool_fail(r->err, SKOG_EKEY, "%s:%u: [steering]: joint: no joint named '%s'", r->name,
                     r->steering_joint_line, r->steering_joint);
    if (m->joints[m->steering.joint].type != MC_JOINT_UNIVERSAL)
      return tool_fail(r->err, SKOG_EFORMAT,
                     "%s:%u: [steering]: joint: '%s' is not a universal joint (its first axis steers, "
                     "its second rolls)",
                     r->name, r->steering_joint_line, r->steering_joint);
  }
  if (m->payload.present) {
    m->payload.part = mc_find_part(m, r->payload_part);
    if (m->payload.part < 0)
      return tool_fail(r->err, SKOG_EKEY, "%s:%u: [payload]: part: no part named '%s'", r->name,
                     r->payload_part_line, r->payload_part);
  }
  /* topology: fixed joints merge parts into bodies; the other joints and
   * the wheels' revolutes must then join the bodies into one tree */
  int parent[MC_MAX_PARTS];
  for (int i = 0; i < m->nparts; i++) parent[i] = i;
  for (int i = 0; i < m->njoints; i++) {
    const mc_joint *j = &m->joints[i];
    if (j->type != MC_JOINT_FIXED) continue;
    int a = find_root(parent, j->part[0]), b = find_root(parent, j->part[1]);
    if (a == b)
      return tool_fail(r->err, SKOG_EFORMAT,
                     "%s:%u: [joint %s]: parts: '%s' and '%s' are already fixed together", r->name,
                     r->joint_key_line[i][kp], j->name, m->parts[j->part[0]].name, m->parts[j->part[1]].name);
    parent[a < b ? b : a] = a < b ? a : b;
  }
  /* the moving joints on the merged bodies: a tree, no loop */
  int tree[MC_MAX_PARTS];
  for (int i = 0; i < m->nparts; i++) tree[i] = find_root(parent, i);
  for (int i = 0; i < m->njoints; i++) {
    const mc_joint *j = &m->joints[i];
    if (j->type == MC_JOINT_FIXED) continue;
    int a = find_root(tree, find_root(parent, j->part[0]));
    int b = find_root(tree, find_root(parent, j->part[1]));
    if (a == b)
      return tool_fail(r->err, SKOG_EFORMAT,
                     "%s:%u: [joint %s]: parts: '%s' and '%s' are already joined: the joint would "
                     "close a loop",
                     r->name, r->joint_key_line[i][kp], j->name, m->parts[j->part[0]].name, m->parts[j->part[1]].name);
    tree[a < b ? b : a] = a < b ? a : b;
  }
  for (int i = 0; i < m->nparts; i++)
    if (find_root(tree, find_root(parent, i)) != find_root(tree, find_root(parent, 0)))
      return tool_fail(r->err, SKOG_EFORMAT,
                     "%s:%u: [part %s]: not joined to '%s' by any chain of joints", r->name,
                     m->parts[i].line, m->parts[i].name, m->parts[0].name);
  return SKOG_OK;
}

/* --- the parser ---------------------------------------------------------------- */

static int parse_header(reader *r, unsigned line, const char *p, const char *end, section *s) {
  /* p at '[' */
  const char *q = memchr(p, ']', (size_t)(end - p));
  if (!q) return at(r, line, NULL, NULL, SKOG_EFORMAT, "section header without ']'");
  if (skip_space(q + 1, end) != end)
    return at(r, line, NULL, NULL, SKOG_EFORMAT, "unexpected text after the section header");
  const char *a = skip_space(p + 1, q);
  size_t n = name_length(a, q);
  char shown[64];
  int kind = -1;
  for (int k = 0; k < S_COUNT; k++)
    if (n == strlen(section_kind[k]) && memcmp(a, section_kind[k], n) == 0) kind = k;
  if (kind < 0) {
    size_t m = 0;
    while (a + m < q && !is_space(a[m])) m++;
    sk_tir_printable(shown, sizeof shown, a, m);
    return at(r, line, NULL, NULL, SKOG_EFORMAT,
              "'[%s': unknown section (machine, part, joint, wheel, driveline, steering, payload)", shown);
  }
  const char *b = skip_space(a + n, q);
  size_t nn = name_length(b, q);
  const char *c = skip_space(b + nn, q);
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->line = line;
  if (kind_named(kind)) {
    if (nn == 0 || c != q)
      return at(r, line, NULL, NULL, SKOG_EFORMAT,
                "[%s NAME]: expected one name (a letter or _, then letters, digits, _ or -, at most %d)",
                section_kind[kind], MC_NAME_MAX - 1);
    memcpy(s->name, b, nn);
    s->name[nn] = '\0';
    int cap = kind == S_PART ? MC_MAX_PARTS : kind == S_JOINT ? MC_MAX_JOINTS : MC_MAX_WHEELS;
    int have = kind == S_PART ? r->m->nparts : kind == S_JOINT ? r->m->njoints : r->m->nwheels;
    if (have >= cap)
      return at(r, line, s, NULL, SKOG_ERANGE, "more than %d %s sections", cap, section_kind[kind]);
  } else {
    if (b != q)
      return at(r, line, NULL, NULL, SKOG_EFORMAT, "[%s] takes no name", section_kind[kind]);
    if (r->seen_single[kind])
      return at(r, line, s, NULL, SKOG_EFORMAT, "section repeated (first on line %d)",
                r->seen_single[kind]);
    r->seen_single[kind] = (int)line;
  }
  return SKOG_OK;
}

int mc_parse(const char *text, size_t size, const char *name, mc_machine *out, skog_error *err) {
  tool_clear_error(err);
  if (!out) return tool_fail(err, SKOG_EINVAL, "out is NULL");
  if (!name) name = "(machine)";
  memset(out, 0, sizeof *out);
  snprintf(out->source, sizeof out->source, "%s", name);
  out->gravity = 9.81;
  snprintf(out->name, sizeof out->name, "machine");
  if (!text && size) return tool_fail(err, SKOG_EINVAL, "text is NULL");
  if (size > MC_MAX_FILE)
    return tool_fail(err, SKOG_ERANGE, "%s: larger than %u bytes: not a machine file", name, MC_MAX_FILE);
  reader *r = calloc(1, sizeof *r);
  section *s = calloc(1, sizeof *s);
  if (!r || !s) {
    free(r), free(s);
    return tool_fail(err, SKOG_ENOMEM, "out of memory");
  }
  r->name = name, r->err = err, r->m = out;
  int rc = SKOG_OK, have_section = 0, seen_tag = 0;
  unsigned line = 0;
  size_t pos = 0, len;
  const char *p;
  while (rc == SKOG_OK && sk_tir_next_line(text, size, &pos, &p, &len)) {
    const char *le = p + len;
    line++;
    if ((size_t)(le - p) > MC_MAX_LINE) {
      rc = at(r, line, NULL, NULL, SKOG_EFORMAT, "line longer than %d bytes", MC_MAX_LINE);
      break;
    }
    if (memchr(p, '\0', (size_t)(le - p))) {
      rc = at(r, line, NULL, NULL, SKOG_EFORMAT, "NUL byte: not a text file");
      break;
    }
    /* cut the comment, outside a quoted string */
    const char *ce = p;
    int quoted = 0;
    while (ce < le && (quoted || *ce != '#')) {
      if (*ce == '"') quoted = !quoted;
      ce++;
    }
    const char *a = skip_space(p, ce), *b = ce;
    while (b > a && is_space(b[-1])) b--;
    if (a == b) continue;
    if (!seen_tag) {
      static const char tag[] = "skog-machine";
      size_t n = sizeof tag - 1;
      const char *v = skip_space(a + n, b);
      if ((size_t)(b - a) < n || memcmp(a, tag, n) != 0 || v == a + n) {
        rc = at(r, line, NULL, NULL, SKOG_EFORMAT, "expected 'skog-machine 1' before anything else");
        break;
      }
      if (!(b - v == 1 && *v == '1')) {
        char shown[64];
        sk_tir_printable(shown, sizeof shown, v, (size_t)(b - v));
        rc = at(r, line, NULL, NULL, SKOG_EUNSUPPORTED, "format version '%s' is not served (1 is)", shown);
        break;
      }
      seen_tag = 1;
      continue;
    }
    if (*a == '[') {
      if (have_section && (rc = finish_section(r, s))) break;
      if ((rc = parse_header(r, line, a, b, s))) break;
      have_section = 1;
      continue;
    }
    /* key = value */
    size_t kn = 0;
    while (a + kn < b && (is_name_char(a[kn]))) kn++;
    const char *eq = skip_space(a + kn, b);
    char shown[64];
    if (kn == 0 || eq >= b || *eq != '=') {
      sk_tir_printable(shown, sizeof shown, a, (size_t)(b - a));
      rc = at(r, line, have_section ? s : NULL, NULL, SKOG_EFORMAT, "'%s': expected key = value", shown);
      break;
    }
    if (!have_section) {
      sk_tir_printable(shown, sizeof shown, a, kn);
      rc = at(r, line, NULL, shown, SKOG_EFORMAT, "key before the first [section]");
      break;
    }
    size_t ki;
    const key_def *kd = find_key(s->kind, a, kn, &ki);
    if (!kd) {
      sk_tir_printable(shown, sizeof shown, a, kn);
      rc = at(r, line, s, shown, SKOG_EKEY, "unknown key");
      break;
    }
    if (s->key_line[ki]) {
      rc = at(r, line, s, kd->key, SKOG_EFORMAT, "repeated (first on line %u)", s->key_line[ki]);
      break;
    }
    s->key_line[ki] = line;
    rc = parse_value(r, s, line, kd, ki, eq + 1, b);
  }
  if (rc == SKOG_OK && !seen_tag)
    rc = tool_fail(err, SKOG_EFORMAT, "%s: empty: expected 'skog-machine 1'", name);
  if (rc == SKOG_OK && have_section) rc = finish_section(r, s);
  if (rc == SKOG_OK) rc = resolve(r);
  free(r);
  free(s);
  if (rc != SKOG_OK) memset(out, 0, sizeof *out); /* no half-filled machine */
  return rc;
}

int mc_load(const char *path, mc_machine *out, skog_error *err) {
  if (!out) return tool_fail(err, SKOG_EINVAL, "out is NULL");
  memset(out, 0, sizeof *out);
  if (!path) return tool_fail(err, SKOG_EINVAL, "path is NULL");
  char *buf;
  size_t n;
  /* one byte over the limit read, so that mc_parse names the limit */
  int rc = sk_tir_read_file(path, MC_MAX_FILE + 1, "machine file", &buf, &n, err);
  if (rc != SKOG_OK) return rc;
  rc = mc_parse(buf, n, path, out, err);
  free(buf);
  return rc;
}
