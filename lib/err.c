#include "err.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include <string.h>

/* The program name and verbosity are set once by main and read afterwards:
 * the only process-wide state of the library. */
static const char *prog_name = "vtolnoise";
static int verbosity = 0;

int err_vset(struct err *e, const char *fmt, va_list ap)
{
    if (e) vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    return -1;
}

int err_set(struct err *e, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    err_vset(e, fmt, ap);
    va_end(ap);
    return -1;
}

int err_prefix(struct err *e, const char *fmt, ...)
{
    if (!e) return -1;
    /* both parts copied out first: the arguments may point into e->msg */
    char old[sizeof e->msg], pre[sizeof e->msg];
    memcpy(old, e->msg, sizeof old);
    old[sizeof old - 1] = '\0';
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(pre, sizeof pre, fmt, ap);
    va_end(ap);
    /* pre ": " old, cut at the buffer (by hand: snprintf would warn of it) */
    const char *part[3] = {pre, ": ", old};
    size_t n = 0;
    for (int i = 0; i < 3; i++) {
        size_t k = strnlen(part[i], sizeof e->msg - 1 - n);
        memcpy(e->msg + n, part[i], k);
        n += k;
    }
    e->msg[n] = '\0';
    return -1;
}

void err_init(const char *argv0)
{
    if (argv0 && *argv0) {
        const char *slash = strrchr(argv0, '/');
        prog_name = slash ? slash + 1 : argv0;
    }
}

const char *err_prog(void)
{
    return prog_name;
}

void err_verbosity(int level)
{
    verbosity = level;
}

int err_is_verbose(void)
{
    return verbosity > 0;
}

static void vprint(const char *kind, const char *fmt, va_list ap)
{
    fflush(stdout);
    fprintf(stderr, "%s: %s", prog_name, kind);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void err_warn(const char *fmt, ...)
{
    if (verbosity < 0) return;
    va_list ap;
    va_start(ap, fmt);
    vprint("warning: ", fmt, ap);
    va_end(ap);
}

void err_info(const char *fmt, ...)
{
    if (verbosity < 1) return;
    va_list ap;
    va_start(ap, fmt);
    vprint("", fmt, ap);
    va_end(ap);
}

void err_print(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprint("", fmt, ap);
    va_end(ap);
}

void err_exit(int status)
{
    fflush(NULL);
    _exit(status);
}

void err_die(int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprint("", fmt, ap);
    va_end(ap);
    err_exit(status);
}

void *err_xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) err_die(EXIT_DATA, "out of memory");
    return q;
}
