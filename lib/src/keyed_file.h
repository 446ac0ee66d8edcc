/* Private: a keyed text file, read against a format's table of keys: the
 * tyre property file (tyre_params_file.c) and the soil file
 * (soil_params.c). Both are TeimOrbit text (text/tir_text.h) with the same
 * header, units and model keys and the same rules for sections, keys,
 * duplicates and values; here those rules live once, and each format
 * gives its names, its keys and what it does with the numbers read.
 *
 * A load: the lines are read, every number kept as written with the line
 * it stands on; then PROPERTY_FILE_FORMAT and every required key must be
 * there, and the units are settled (PRESSURE, when not given, is
 * FORCE/LENGTH^2); then the format's finish turns the raw values into its
 * parameter set. Every error is "FILE:LINE: KEY: what is wrong". */
#ifndef SK_KEYED_FILE_H
#define SK_KEYED_FILE_H

#include <stddef.h>

#include "skog/error.h"
#include "text/tir_text.h"

/* The sections every keyed file begins with; a format's own follow them
 * (its section_names[0..2] are these three). */
enum { SK_KF_SEC_MDI_HEADER, SK_KF_SEC_UNITS, SK_KF_SEC_MODEL };

/* The keys that are not parameters: the header, the model's identification
 * and one unit per quantity of [UNITS]. Each takes a quoted string except
 * FILE_VERSION. */
enum { SK_KF_FILE_TYPE, SK_KF_FILE_VERSION, SK_KF_FILE_FORMAT, SK_KF_PROPERTY_FILE_FORMAT,
       SK_KF_UNIT0 };
#define SK_KF_NMETA (SK_KF_UNIT0 + SK_U_COUNT)

/* What the reader needs of one of a format's keys. */
typedef struct {
  const char *name; /* upper case; matched case-insensitively */
  int section;
  int required; /* a file must give it */
} sk_kf_key;

typedef struct sk_kf_reader sk_kf_reader;

typedef struct {
  const char *what;            /* the kind of file in messages: "soil file" */
  const char *file_type;       /* FILE_TYPE's value: "soil" */
  const char *property_format; /* PROPERTY_FILE_FORMAT's value: "SKOGSOIL" */
  const char *property_what;   /* what another PROPERTY_FILE_FORMAT is not: "a soil file" */
  const char *const *section_names;
  int sections;
  size_t keys;
  void (*key_at)(size_t i, sk_kf_key *out); /* 0 <= i < keys */
  void *(*params_new)(void);                /* every key's default; NULL: out of memory */
  void (*params_free)(void *params);
  /* After the checks above: the raw values into params, in its units, and
   * its own ranges and rules. SKOG_OK or the error (sk_kf_fail_at). */
  int (*finish)(const sk_kf_reader *r, void *params);
} sk_kf_format;

/* What the lines gave, for the format's finish. */
struct sk_kf_reader {
  const sk_kf_format *format;
  const char *name; /* the file's name in messages */
  skog_error *err;
  unsigned lines;                  /* lines read so far; at the end, the file's last line */
  unsigned *key_line;              /* per key: the line it stands on, 0 when absent */
  double *raw;                     /* per key: as written, in the file's units */
  unsigned meta_line[SK_KF_NMETA]; /* likewise for the header, model and unit keys */
  double unit_si[SK_U_COUNT];      /* SI value of the file's unit of each quantity */
  unsigned *section_first, *section_last; /* per section, 0 when absent */
  int section;                            /* the current one, -1 before the first */
};

/* "FILE:LINE: KEY: what is wrong" (without "KEY: " when key is NULL) into
 * r's error; returns code. */
#define sk_kf_fail_at(r, line, code, key, ...) \
  sk_tir_fail_at((r)->name, (r)->err, (line), (code), (key), __VA_ARGS__)

/* The format's parameter set read from text[0..size) named name (NULL:
 * "<memory>") into *out, or NULL and the error. */
int sk_kf_load_memory(const sk_kf_format *format, const char *text, size_t size, const char *name,
                      void **out, skog_error *err);
/* Likewise from the file at path. */
int sk_kf_load(const sk_kf_format *format, const char *path, void **out, skog_error *err);

#endif
