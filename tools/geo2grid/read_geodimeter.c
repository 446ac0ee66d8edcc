/* Geodimeter job and area files: LABEL=VALUE lines, blocks that start at
 * 2= (station), 5= (point) or 62= (reference object), labels in any order
 * within a block. Area data (37/38/39 coordinates) are taken as they are;
 * raw observations are reduced to coordinates from the station setup:
 *
 *   azimuth   a  = HA + w, w = bearing(RO) - HA(RO)   (clockwise from north)
 *   slope     9= S and zenith V:  d = S sin V, dz = S cos V
 *   or        11= d with 10= dz, or with V: dz = d / tan V
 *   E = E_st + d sin a,  N = N_st + d cos a,  Z = Z_st + ih + dz - th
 *
 * where ih is the station's 3=, th the target height 6= (it holds until
 * changed, as the instrument records it only when it changes), and HA, V
 * are the face I readings 7=/8=, or the mean of face I (24=/25=) and face
 * II (17=/18=; HA_II - 180 deg, 360 deg - V_II). docs/geo2grid.md has the
 * whole rule set. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "g2g_read.h"

#define GEO_MAX_LABEL 100

typedef struct {
  const char *s;
  size_t n;
  size_t line;
  int set;
} geo_field;

typedef struct {
  int kind; /* 0: none yet, 2, 5 or 62 */
  const char *name;
  size_t name_len;
  size_t line;
  geo_field f[GEO_MAX_LABEL];
} geo_block;

typedef struct {
  const char *file;
  const g2g_geodimeter_opts *opts;
  g2g_names *names;
  g2g_mesh *out;
  g2g_diag *d;
  int angle_unit, dist_unit;
  double target_height;
  /* the current station */
  int have_station, station_xy, station_z, have_orient, warned_orient;
  const char *station;
  size_t station_len, station_line;
  double se, sn, sz, ih, orient;
  /* point codes already warned about as unmapped */
  char unmapped[16][32];
  size_t nunmapped;
} geo_reader;

static const double GEO_PI = 3.14159265358979323846;

static int is_observation_label(int lab) {
  switch (lab) {
    case 7: case 8: case 9: case 10: case 11: case 17: case 18: case 24: case 25:
      return 1;
    default:
      return 0;
  }
}

/* Labels that only make sense inside a block. */
static int needs_block(int lab) {
  return is_observation_label(lab) || lab == 3 || lab == 4 || lab == 21 ||
         (lab >= 37 && lab <= 39);
}

static const char *bname(const geo_block *b, char *buf, size_t size) {
  snprintf(buf, size, "%d=%.*s", b->kind, (int)(b->name_len < 40 ? b->name_len : 40), b->name);
  return buf;
}

static int field_number(geo_reader *r, const geo_block *b, int lab, double *v) {
  const geo_field *f = &b->f[lab];
  if (g2g_parse_number(f->s, f->n, v) == 0) return 0;
  char q[64];
  return g2g_fail(r->d, "%s:%zu: %d=: %s is not a number", r->file, f->line, lab,
                  g2g_quote(q, sizeof q, f->s, f->n));
}

/* A distance or coordinate label, in metres. */
static int field_length(geo_reader *r, const geo_block *b, int lab, double *v) {
  if (field_number(r, b, lab, v)) return -1;
  if (r->dist_unit == G2G_DIST_FT) *v *= 0.3048; /* the international foot */
  return 0;
}

/* DDD.MMSS[s...]: degrees, then two digits of minutes and two of seconds,
 * further digits decimals of a second. */
static int parse_dms(const char *s, size_t n, double *deg) {
  size_t k = 0;
  int neg = 0;
  if (k < n && (s[k] == '+' || s[k] == '-')) neg = s[k++] == '-';
  double d = 0;
  size_t nd = 0;
  while (k < n && isdigit((unsigned char)s[k])) {
    d = 10 * d + (s[k++] - '0');
    if (++nd > 6) return -1;
  }
  if (!nd) return -1;
  double mm = 0, ss = 0, scale = 1;
  if (k < n) {
    if (s[k++] != '.') return -1;
    char frac[5] = "0000";
    size_t nf = 0;
    while (k < n && nf < 4 && isdigit((unsigned char)s[k])) frac[nf++] = s[k++];
    mm = (frac[0] - '0') * 10 + (frac[1] - '0');
    ss = (frac[2] - '0') * 10 + (frac[3] - '0');
    while (k < n && isdigit((unsigned char)s[k])) {
      scale /= 10;
      ss += scale * (s[k++] - '0');
      if (scale < 1e-12) return -1;
    }
    if (k != n) return -1;
    if (mm >= 60 || ss >= 60) return -2;
  }
  double v = d + mm / 60 + ss / 3600;
  *deg = neg ? -v : v;
  return 0;
}

/* An angle label in radians, in the current angle unit. */
static int field_angle(geo_reader *r, const geo_block *b, int lab, double *rad) {
  const geo_field *f = &b->f[lab];
  char q[64];
  if (r->angle_unit == G2G_ANGLE_DMS) {
    double deg;
    int rc = parse_dms(f->s, f->n, &deg);
    if (rc == -2)
      return g2g_fail(r->d, "%s:%zu: %d=: %s is not DDD.MMSS (minutes and seconds must be below 60)",
                      r->file, f->line, lab, g2g_quote(q, sizeof q, f->s, f->n));
    if (rc)
      return g2g_fail(r->d, "%s:%zu: %d=: %s is not an angle in DDD.MMSS", r->file, f->line, lab,
                      g2g_quote(q, sizeof q, f->s, f->n));
    *rad = deg * GEO_PI / 180;
    return 0;
  }
  double v;
  if (field_number(r, b, lab, &v)) return -1;
  switch (r->angle_unit) {
    case G2G_ANGLE_DEG: *rad = v * GEO_PI / 180; break;
    case G2G_ANGLE_MIL: *rad = v * GEO_PI / 3200; break;
    default: *rad = v * GEO_PI / 200; break; /* gon */
  }
  if (fabs(*rad) > 8 * GEO_PI)
    return g2g_fail(r->d, "%s:%zu: %d=: angle %s is more than four full circles", r->file,
                    f->line, lab, g2g_quote(q, sizeof q, f->s, f->n));
  return 0;
}

/* x wrapped into (-pi, pi]. */
static double wrap_pi(double x) {
  x = fmod(x, 2 * GEO_PI);
  if (x > GEO_PI) x -= 2 * GEO_PI;
  if (x <= -GEO_PI) x += 2 * GEO_PI;
  return x;
}

/* The horizontal reading of a block: face I (7= or 24=) and face II (17=,
 * minus half a circle), averaged when both are there. 1: none given. */
static int horizontal(geo_reader *r, const geo_block *b, double *ha) {
  int l1 = b->f[24].set ? 24 : b->f[7].set ? 7 : 0;
  double a1 = 0, a2 = 0;
  if (l1 && field_angle(r, b, l1, &a1)) return -1;
  if (b->f[17].set && field_angle(r, b, 17, &a2)) return -1;
  if (!l1 && !b->f[17].set) return 1;
  if (!b->f[17].set) {
    *ha = a1;
    return 0;
  }
  a2 -= GEO_PI;
  if (!l1) {
    *ha = a2;
    return 0;
  }
  double diff = wrap_pi(a2 - a1);
  if (fabs(diff) > 5e-4) { /* about 100": a gross error, not noise */
    char q[64];
    g2g_warn(r->d, "%s:%zu: %s: face I %d= and face II 17= disagree by %.4f gon", r->file,
             b->f[17].line, bname(b, q, sizeof q), l1, diff * 200 / GEO_PI);
  }
  *ha = a1 + diff / 2;
  return 0;
}

/* The zenith angle: 8= or 25= face I, 18= face II (360 deg - V_II). */
static int zenith(geo_reader *r, const geo_block *b, double *v) {
  int l1 = b->f[25].set ? 25 : b->f[8].set ? 8 : 0;
  double v1 = 0, v2 = 0;
  if (l1 && field_angle(r, b, l1, &v1)) return -1;
  if (b->f[18].set && field_angle(r, b, 18, &v2)) return -1;
  if (!l1 && !b->f[18].set) return 1;
  if (b->f[18].set) v2 = 2 * GEO_PI - v2;
  *v = !l1 ? v2 : !b->f[18].set ? v1 : 0.5 * (v1 + v2);
  int lab = l1 ? l1 : 18;
  if (!(*v > 0 && *v < GEO_PI)) {
    char q[64];
    return g2g_fail(r->d, "%s:%zu: %s: zenith angle is not between 0 and 200 gon in face I",
                    r->file, b->f[lab].line, bname(b, q, sizeof q));
  }
  return 0;
}

/* Reads 37/38/39 of a block: 1 if none of them is there. */
static int coordinates(geo_reader *r, const geo_block *b, double *e, double *n, double *z,
                       int *has_z, int need_z) {
  char q[64];
  if (!b->f[37].set && !b->f[38].set && !b->f[39].set) return 1;
  if (!b->f[37].set || !b->f[38].set)
    return g2g_fail(r->d, "%s:%zu: %s: %s= missing (a coordinate needs 37= northing and 38= easting)",
                    r->file, b->line, bname(b, q, sizeof q), b->f[37].set ? "38" : "37");
  if (field_length(r, b, 37, n) || field_length(r, b, 38, e)) return -1;
  *has_z = b->f[39].set;
  if (*has_z && field_length(r, b, 39, z)) return -1;
  if (!*has_z && need_z)
    return g2g_fail(r->d, "%s:%zu: %s: 39= missing: a terrain point needs an elevation", r->file,
                    b->line, bname(b, q, sizeof q));
  if (!*has_z) *z = 0;
  return 0;
}

static int set_units(geo_reader *r, const char *s, size_t n, size_t line) {
  char q[64];
  if (n != 4 || !isdigit((unsigned char)s[0]) || !isdigit((unsigned char)s[1]) ||
      !isdigit((unsigned char)s[2]) || !isdigit((unsigned char)s[3]))
    return g2g_fail(r->d, "%s:%zu: 23=: %s is not a 4-digit unit code", r->file, line,
                    g2g_quote(q, sizeof q, s, n));
  int dist = s[2] - '0', ang = s[3] - '0';
  if (dist < 1 || dist > 2)
    return g2g_fail(r->d, "%s:%zu: 23=: distance unit %d (3rd digit) is not 1 (metre) or 2 (foot)",
                    r->file, line, dist);
  if (ang < 1 || ang > 4)
    return g2g_fail(r->d,
                    "%s:%zu: 23=: angle unit %d (4th digit) is not 1 (gon), 2 (DDD.MMSS), 3 "
                    "(degree) or 4 (mil)",
                    r->file, line, ang);
  if (!r->opts->dist_unit) r->dist_unit = dist;
  if (!r->opts->angle_unit) r->angle_unit = ang;
  return 0;
}

static double code_friction(geo_reader *r, const geo_block *b) {
  if (!b->f[4].set || !r->opts->ncodes) return -1;
  const geo_field *f = &b->f[4];
  for (size_t k = 0; k < r->opts->ncodes; k++)
    if (strlen(r->opts->codes[k].code) == f->n && memcmp(r->opts->codes[k].code, f->s, f->n) == 0)
      return r->opts->codes[k].mu;
  for (size_t k = 0; k < r->nunmapped; k++)
    if (strlen(r->unmapped[k]) == f->n && memcmp(r->unmapped[k], f->s, f->n) == 0) return -1;
  char q[64];
  g2g_warn(r->d, "%s:%zu: 4=: point code %s has no friction in the code table: the default is used",
           r->file, f->line, g2g_quote(q, sizeof q, f->s, f->n));
  if (r->nunmapped < 16 && f->n < 32) {
    memcpy(r->unmapped[r->nunmapped], f->s, f->n);
    r->unmapped[r->nunmapped++][f->n] = '\0';
  }
  return -1;
}

/* A named point becomes known (and a terrain point when terrain is set). */
static int define(geo_reader *r, const geo_block *b, double e, double n, double z, int has_z,
                  int terrain, double mu) {
  g2g_named *k = g2g_names_find(r->names, b->name, b->name_len);
  char q[64];
  if (k && k->index != (size_t)-1) {
    if (terrain)
      g2g_warn(r->d, "%s:%zu: %s: point already surveyed (%s:%zu): the first is kept", r->file,
               b->line, bname(b, q, sizeof q), k->file, k->line);
    return 0;
  }
  if (!k) {
    k = g2g_names_add(r->names, b->name, b->name_len);
    if (!k) return g2g_fail(r->d, "%s:%zu: out of memory", r->file, b->line);
    k->x = e;
    k->y = n;
    k->z = z;
    k->has_z = has_z;
    k->file = r->file;
    k->line = b->line;
  }
  if (terrain && has_z) {
    k->index = r->out->npts;
    if (!k->has_z) { /* known in plan only until now */
      k->z = z;
      k->has_z = 1;
    }
    if (g2g_check_point(r->d, r->file, b->line, e, n, z, mu)) return -1;
    if (g2g_mesh_add_point(r->out, e, n, z, mu))
      return g2g_fail(r->d, "%s:%zu: out of memory", r->file, b->line);
  }
  return 0;
}

static int station_block(geo_reader *r, const geo_block *b) {
  char q[64];
  r->have_station = 1;
  r->have_orient = 0;
  r->warned_orient = 0;
  r->station = b->name;
  r->station_len = b->name_len;
  r->station_line = b->line;
  r->ih = 0;
  if (b->f[3].set) {
    if (field_length(r, b, 3, &r->ih)) return -1;
  } else {
    g2g_warn(r->d, "%s:%zu: %s: no instrument height (3=): taken as 0", r->file, b->line,
             bname(b, q, sizeof q));
  }
  int has_z = 0;
  int rc = coordinates(r, b, &r->se, &r->sn, &r->sz, &has_z, 0);
  if (rc < 0) return -1;
  if (rc == 0) {
    r->station_xy = 1;
    r->station_z = has_z;
    return define(r, b, r->se, r->sn, r->sz, has_z, r->opts->with_stations, code_friction(r, b));
  }
  const g2g_named *k = g2g_names_find(r->names, b->name, b->name_len);
  r->station_xy = k != NULL;
  r->station_z = k && k->has_z;
  if (k) {
    r->se = k->x;
    r->sn = k->y;
    r->sz = k->z;
  }
  return 0;
}

static int need_station(geo_reader *r, const geo_block *b) {
  char q[64];
  if (!r->have_station)
    return g2g_fail(r->d, "%s:%zu: %s: observation before any station (2=)", r->file, b->line,
                    bname(b, q, sizeof q));
  if (!r->station_xy)
    return g2g_fail(r->d,
                    "%s:%zu: 2=%.*s: station has no coordinates: give 37=, 38=, 39= in its block "
                    "or read an area file that has them first",
                    r->file, r->station_line, (int)(r->station_len < 40 ? r->station_len : 40),
                    r->station);
  return 0;
}

static int reference_block(geo_reader *r, const geo_block *b) {
  char q[64];
  if (need_station(r, b)) return -1;
  double ha = 0, bearing = 0;
  int rc = horizontal(r, b, &ha);
  if (rc < 0) return -1;
  int have_reading = rc == 0;
  double e, n, z;
  int has_z = 0;
  int rcc = coordinates(r, b, &e, &n, &z, &has_z, 0);
  if (rcc < 0) return -1;
  if (rcc == 0 && define(r, b, e, n, z, has_z, r->opts->with_stations, code_friction(r, b)))
    return -1;
  if (b->f[21].set) {
    if (field_angle(r, b, 21, &bearing)) return -1;
    /* 21= alone: the circle was set to read the bearing at the reference. */
    r->orient = have_reading ? bearing - ha : 0;
  } else {
    const g2g_named *k = rcc == 0 ? NULL : g2g_names_find(r->names, b->name, b->name_len);
    if (rcc != 0 && !k)
      return g2g_fail(r->d,
                      "%s:%zu: %s: no bearing: needs 21= or coordinates (37=, 38=) of the "
                      "reference object",
                      r->file, b->line, bname(b, q, sizeof q));
    if (k) {
      e = k->x;
      n = k->y;
    }
    if (!have_reading)
      return g2g_fail(r->d, "%s:%zu: %s: no horizontal reading (7=, or 24=/17=) to the reference object",
                      r->file, b->line, bname(b, q, sizeof q));
    if (hypot(e - r->se, n - r->sn) < 1e-6)
      return g2g_fail(r->d, "%s:%zu: %s: reference object is at the station", r->file, b->line,
                      bname(b, q, sizeof q));
    bearing = atan2(e - r->se, n - r->sn);
    r->orient = bearing - ha;
  }
  r->have_orient = 1;
  return 0;
}

static int reduce(geo_reader *r, const geo_block *b, double mu) {
  char q[64];
  if (need_station(r, b)) return -1;
  double ha, v = 0;
  int rc = horizontal(r, b, &ha);
  if (rc < 0) return -1;
  if (rc)
    return g2g_fail(r->d, "%s:%zu: %s: no horizontal angle (7=, or 24=/17=)", r->file, b->line,
                    bname(b, q, sizeof q));
  int rz = zenith(r, b, &v);
  if (rz < 0) return -1;
  double dist, dz;
  if (b->f[9].set) {
    double s;
    if (field_length(r, b, 9, &s)) return -1;
    if (s < 0)
      return g2g_fail(r->d, "%s:%zu: 9=: slope distance is negative", r->file, b->f[9].line);
    if (rz)
      return g2g_fail(r->d, "%s:%zu: %s: slope distance 9= needs a zenith angle (8=, or 25=/18=)",
                      r->file, b->line, bname(b, q, sizeof q));
    dist = s * sin(v);
    dz = s * cos(v);
  } else if (b->f[11].set) {
    if (field_length(r, b, 11, &dist)) return -1;
    if (dist < 0)
      return g2g_fail(r->d, "%s:%zu: 11=: horizontal distance is negative", r->file,
                      b->f[11].line);
    if (b->f[10].set) {
      if (field_length(r, b, 10, &dz)) return -1;
    } else if (!rz) {
      dz = dist * cos(v) / sin(v);
    } else {
      return g2g_fail(r->d, "%s:%zu: %s: no height: needs 10= or a zenith angle (8=, or 25=/18=)",
                      r->file, b->line, bname(b, q, sizeof q));
    }
  } else {
    return g2g_fail(r->d, "%s:%zu: %s: no distance (9= slope or 11= horizontal)", r->file, b->line,
                    bname(b, q, sizeof q));
  }
  if (!r->station_z)
    return g2g_fail(r->d, "%s:%zu: 2=%.*s: station has no elevation (39=), which %s needs", r->file,
                    r->station_line, (int)(r->station_len < 40 ? r->station_len : 40), r->station,
                    bname(b, q, sizeof q));
  if (!r->have_orient) {
    if (!r->warned_orient)
      g2g_warn(r->d, "%s:%zu: 2=%.*s: no reference object (62=): horizontal angles are taken as bearings",
               r->file, r->station_line, (int)(r->station_len < 40 ? r->station_len : 40),
               r->station);
    r->warned_orient = 1;
    r->orient = 0;
  }
  double az = ha + r->orient;
  double e = r->se + dist * sin(az);
  double n = r->sn + dist * cos(az);
  double z = r->sz + r->ih + dz - r->target_height;
  return define(r, b, e, n, z, 1, 1, mu);
}

static int point_block(geo_reader *r, const geo_block *b) {
  char q[64];
  double mu = code_friction(r, b);
  double e, n, z;
  int has_z;
  int rc = coordinates(r, b, &e, &n, &z, &has_z, 1);
  if (rc < 0) return -1;
  if (rc == 0) return define(r, b, e, n, z, 1, 1, mu);
  for (int lab = 0; lab < GEO_MAX_LABEL; lab++)
    if (b->f[lab].set && is_observation_label(lab)) return reduce(r, b, mu);
  g2g_warn(r->d, "%s:%zu: %s: no coordinates or observations: skipped", r->file, b->line,
           bname(b, q, sizeof q));
  return 0;
}

static int close_block(geo_reader *r, const geo_block *b) {
  if (!b->kind) return 0;
  if (b->f[23].set && set_units(r, b->f[23].s, b->f[23].n, b->f[23].line)) return -1;
  if (b->f[6].set && field_length(r, b, 6, &r->target_height)) return -1;
  switch (b->kind) {
    case 2: return station_block(r, b);
    case 62: return reference_block(r, b);
    default: return point_block(r, b);
  }
}

static int is_blank(int c) { return c == ' ' || c == '\t'; }

int g2g_read_geodimeter(const char *name, const char *data, size_t len,
                        const g2g_geodimeter_opts *opts, g2g_names *names, g2g_mesh *out,
                        g2g_diag *d) {
  geo_reader r;
  memset(&r, 0, sizeof r);
  r.file = name;
  r.opts = opts;
  r.names = names;
  r.out = out;
  r.d = d;
  r.angle_unit = opts->angle_unit ? opts->angle_unit : G2G_ANGLE_GON;
  r.dist_unit = opts->dist_unit ? opts->dist_unit : G2G_DIST_M;
  geo_block b;
  memset(&b, 0, sizeof b);
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0, records = 0;
  char q[64];
  while ((s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    while (n && is_blank(*s)) s++, n--;
    while (n && is_blank(s[n - 1])) n--;
    if (!n) continue;
    const char *eq = memchr(s, '=', n);
    if (!eq)
      return g2g_fail(d, "%s:%zu: expected LABEL=VALUE, found %s", name, line,
                      g2g_quote(q, sizeof q, s, n));
    size_t ln = (size_t)(eq - s);
    while (ln && is_blank(s[ln - 1])) ln--;
    int lab = 0;
    if (ln == 0 || ln > 4)
      return g2g_fail(d, "%s:%zu: label %s is not a number of 1 to 4 digits", name, line,
                      g2g_quote(q, sizeof q, s, ln));
    for (size_t k = 0; k < ln; k++) {
      if (!isdigit((unsigned char)s[k]))
        return g2g_fail(d, "%s:%zu: label %s is not a number", name, line,
                        g2g_quote(q, sizeof q, s, ln));
      lab = 10 * lab + (s[k] - '0');
    }
    const char *v = eq + 1;
    size_t vn = n - (size_t)(v - s);
    while (vn && is_blank(*v)) v++, vn--;
    records++;
    if (lab == 2 || lab == 5 || lab == 62) {
      if (close_block(&r, &b)) return -1;
      memset(&b, 0, sizeof b);
      if (!vn) return g2g_fail(d, "%s:%zu: %d=: empty point number", name, line, lab);
      b.kind = lab;
      b.name = v;
      b.name_len = vn;
      b.line = line;
      continue;
    }
    if (lab >= GEO_MAX_LABEL) continue; /* instrument and job data we do not use */
    if (!b.kind) {
      if (lab == 23) {
        if (set_units(&r, v, vn, line)) return -1;
      } else if (lab == 6) {
        geo_block tmp;
        memset(&tmp, 0, sizeof tmp);
        tmp.f[6] = (geo_field){v, vn, line, 1};
        if (field_length(&r, &tmp, 6, &r.target_height)) return -1;
      } else if (needs_block(lab)) {
        return g2g_fail(d, "%s:%zu: %d=: outside a station (2=) or point (5=) block", name, line,
                        lab);
      }
      continue;
    }
    if (b.f[lab].set)
      return g2g_fail(d, "%s:%zu: %d=: given twice in block %s (first at line %zu)", name, line,
                      lab, bname(&b, q, sizeof q), b.f[lab].line);
    b.f[lab] = (geo_field){v, vn, line, 1};
  }
  if (close_block(&r, &b)) return -1;
  if (!records) return g2g_fail(d, "%s:1: no Geodimeter records (LABEL=VALUE lines)", name);
  return 0;
}
