/* Numbers as the tools read them: from the command line, and from the
 * text of a file whatever the locale. */
#ifndef SKOG_TOOL_NUMBER_H
#define SKOG_TOOL_NUMBER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A command-line value, all of s (strtod's grammar): 0 and *out, -1 when
 * s is not a number, -2 when it is not finite (inf, nan, an overflow). An
 * underflow (1e-320) is a number, as small as it looks. */
int tool_option_number(const char *s, double *out);

/* [+-] (digits [. digits] | . digits) [(e|E) [+-] digits], all of s[0..n):
 * a file's number (no inf, nan, hex or blanks, which strtod takes). */
int tool_number_syntax(const char *s, size_t n);

/* s[0..n) read with a '.' whatever LC_NUMERIC says: 0 and *out, -1 when it
 * is not tool_number_syntax or longer than 64 bytes, -2 when it is not
 * finite (an overflow; an underflow is a number). */
int tool_parse_number(const char *s, size_t n, double *out);

#ifdef __cplusplus
}
#endif
#endif
