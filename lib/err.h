/* err: diagnostics in the form "prog: file:line: message", and error values.
 *
 * Library code never prints and never exits: it fills a struct err and returns
 * -1.  Programs (main) decide what to print and how to exit, through err_die(),
 * err_warn() and err_info(), which prefix the program name set by err_init(). */
#ifndef VTOL_ERR_H
#define VTOL_ERR_H

#include <stdarg.h>
#include <stddef.h>

enum { EXIT_DATA = 1, EXIT_USAGE = 2 };

/* An error value: a message with its place already in it ("file:line: ..."). */
struct err {
    char msg[1024];
};

/* Formats into e->msg (if e is not NULL) and returns -1, so that library code
 * can write `return err_set(e, "%s:%ld: bad", file, line);`. */
int err_set(struct err *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int err_vset(struct err *e, const char *fmt, va_list ap);

/* Puts the formatted text and ": " before the message already in e (if e is
 * not NULL) and returns -1: `return err_prefix(e, "%s:%ld", file, line);`.
 * The old message is copied first, so it may be one of the arguments; never
 * pass e->msg to err_set, whose output would overwrite its own input. */
int err_prefix(struct err *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Program-level diagnostics.  verbosity: -1 quiet (no warnings), 0 normal,
 * 1 verbose (err_info prints). */
void err_init(const char *argv0);
const char *err_prog(void);
void err_verbosity(int level);
int err_is_verbose(void);
void err_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void err_info(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "prog: message", whatever the verbosity: the caller decides when (a
 * summary that -q silences, the lines of an error before err_die). */
void err_print(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Ends the process at once after flushing stdio: error exits do not free
 * what the program holds, and a leak checker (LSan) checks only the exits
 * that go through exit().  err_die and usage errors end this way. */
_Noreturn void err_exit(int status);
_Noreturn void err_die(int status, const char *fmt, ...)
    __attribute__((format(printf, 2, 3), noreturn));

/* realloc that never returns NULL: running out of memory ends the program
 * with "prog: out of memory", exit 1. */
void *err_xrealloc(void *p, size_t n);

#endif
