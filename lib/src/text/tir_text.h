/* Private: the text of TeimOrbit property files (the layout of ADAMS .tir
 * files: [SECTION] blocks, KEY = value lines, $ comments, single-quoted
 * strings), shared by the tyre property file (tyre_params.c) and the soil
 * file (soil_params.c). Lexing, numbers whatever the locale, units, the
 * file read into memory. The sections and keys of those two files are
 * read by lib/src/keyed_file.c, each file giving its own table.
 *
 * Also the line and number grammar of the tools' files (skog-sim's
 * machine file, the rig tables, survey files): this folder is the one part
 * of lib/src a tool may include (-Ilib/src/text); its objects go into the
 * tools' archive (tools/shared/build.mk), never the library's other
 * internals. Nothing here is exported by libskog. */
#ifndef SK_TIR_TEXT_H
#define SK_TIR_TEXT_H

#include <stddef.h>

#include "skog/error.h"

#define SK_TIR_MAX_LINE 1024                  /* bytes of one line, without its end */
#define SK_TIR_MAX_FILE (16u * 1024u * 1024u) /* a property file is a few kB */

int sk_tir_upper(int c);
/* Case-insensitive: a (n bytes) equals the NUL-terminated b. */
int sk_tir_name_equal(const char *a, size_t n, const char *b);
/* A printable, bounded copy of untrusted text for a message. */
void sk_tir_printable(char *dst, size_t cap, const char *s, size_t n);

int sk_tir_is_space(char c);
int sk_tir_is_name_start(char c);
int sk_tir_is_name_char(char c);

/* [+-] (digits [. digits] | . digits) [(e|E) [+-] digits], all of s[0..n). */
int sk_tir_number_syntax(const char *s, size_t n);
/* strtod of a checked number (n <= SK_TIR_MAX_LINE) whatever the locale. */
double sk_tir_parse_number(const char *s, size_t n);
/* %.17g with a '.' whatever the locale: exact for every double. */
void sk_tir_format_number(char *buf, size_t cap, double v);
/* Only blanks or a comment in s[0..n). */
int sk_tir_rest_is_blank(const char *s, size_t n);

/* A value after '=': a single-quoted string or a bare token, then blanks or
 * a comment. SKOG_OK, or SKOG_EFORMAT with the reason in why. */
typedef struct {
  int quoted;
  const char *s;
  size_t n;
} sk_tir_value;
int sk_tir_read_value(const char *s, size_t n, sk_tir_value *v, char *why, size_t cap);

/* A control character or NUL in a line: SKOG_EFORMAT with the reason. */
int sk_tir_check_bytes(const char *s, size_t n, char *why, size_t cap);

/* The next line of text[0..size) from *pos (a UTF-8 byte-order mark at 0
 * skipped, CRLF taken as LF): 1 with *line and *n, 0 at the end. */
int sk_tir_next_line(const char *text, size_t size, size_t *pos, const char **line, size_t *n);

/* "NAME:LINE: KEY: what is wrong" (without "KEY: " when key is NULL) into
 * err; returns code. */
int sk_tir_fail_at(const char *name, skog_error *err, unsigned line, int code, const char *key,
                   const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* What a TeimOrbit reader does with its lines: a [SECTION] line and a
 * KEY = value line (from their first non-blank byte), and, after every
 * line read without error, end_line. ctx is the reader's. */
typedef struct {
  int (*section)(void *ctx, const char *s, size_t n);
  int (*key)(void *ctx, const char *s, size_t n);
  void (*end_line)(void *ctx);
} sk_tir_lines;

/* Reads text line by line, *line counting them (the handlers' errors name
 * it; 1 after an empty file): a line longer than SK_TIR_MAX_LINE or with a
 * control byte is an error of the file `name`, blank and $ comment lines
 * are skipped, anything else that is not a section or a key is refused.
 * SKOG_OK, or the first error. */
int sk_tir_read_lines(const char *text, size_t size, const char *name, skog_error *err,
                      unsigned *line, const sk_tir_lines *h, void *ctx);

/* The base quantities a [UNITS] section may choose. */
enum { SK_U_LENGTH, SK_U_FORCE, SK_U_ANGLE, SK_U_MASS, SK_U_TIME, SK_U_PRESSURE, SK_U_COUNT };
extern const char *const sk_tir_unit_keys[SK_U_COUNT];
/* A unit name of quantity q: its SI value, 0 if unknown. */
double sk_tir_unit_value(int q, const char *s, size_t n);
/* "meter, metre, m, ..." for a message. */
void sk_tir_unit_list(int q, char *buf, size_t cap);

/* The whole file at path (at most max bytes) in a malloc'd buffer, read in
 * chunks so that pipes work and no size is trusted. what names the kind of
 * file in messages ("tyre property file"). */
int sk_tir_read_file(const char *path, size_t max, const char *what, char **text, size_t *size,
                     skog_error *err);

#endif
