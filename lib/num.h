/* num: strict, locale-proof number parsing and exact round-trip printing.
 *
 * Parsing takes a whole field (no leading or trailing characters), in the C
 * locale whatever the process locale is.  Printing gives the shortest decimal
 * form that reads back to the same double, with nan, inf and -inf spelled
 * canonically (never glibc's "-nan"). */
#ifndef VTOL_NUM_H
#define VTOL_NUM_H

#include <stddef.h>

enum num_status {
    NUM_OK = 0,
    NUM_EMPTY,  /* the field is empty */
    NUM_SYNTAX, /* not a number, or characters after it */
    NUM_RANGE,  /* overflows the type */
};

/* Parses s[0..len) as a double.  Accepts [+-]digits[.digits][(e|E)[+-]digits],
 * "nan", "inf", "infinity" (any case, inf with a sign).  Underflow to a
 * subnormal or zero is not an error. */
enum num_status num_parse_double(const char *s, size_t len, double *out);

/* Parses s[0..len) as a 64-bit signed integer: [+-]digits only. */
enum num_status num_parse_int(const char *s, size_t len, long long *out);

/* A human-readable reason for a status ("not a number", ...). */
const char *num_status_str(enum num_status st);

/* The longest text num_format_double writes, with its NUL. */
#define NUM_BUFSIZE 32

/* Writes the shortest round-trip form of x into buf (NUM_BUFSIZE bytes) and
 * returns its length. */
int num_format_double(double x, char *buf);

/* Parses a list "a,b,c" or ranges "1-10", "1-10:2" of integers into out[0..max);
 * returns the count, or -1 on a syntax error or more than max values. */
int num_parse_int_list(const char *s, long long *out, int max);

#endif
