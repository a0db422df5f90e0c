/* opt: the command-line behaviour every program shares.
 *
 *   -h, --help      usage to stdout, exit 0
 *   -V, --version   version to stdout, exit 0
 *   -q, --quiet     no warnings
 *   -v, --verbose   progress on stderr
 *   --header=full|names|none   (programs that write a record stream)
 *   --max-work=N    (programs that bound their work: see opt_check_work)
 *
 * A program lists its own options in a table of struct opt_spec, calls
 * opt_init() and then opt_next() until it returns -1; the common options are
 * handled inside.  Usage errors exit 2 with a hint; opt_finish() closes stdout
 * checked, so that "> /dev/full" fails with exit 1. */
#ifndef VTOL_OPT_H
#define VTOL_OPT_H

#include <getopt.h>

struct opt_spec {
    const char *lng;  /* long name without "--", or NULL */
    int key;          /* short option character, or a value >= 256 for long-only */
    const char *arg;  /* name of the argument in the usage, NULL if none */
    const char *help; /* one line */
};

struct opt_prog {
    const char *name;             /* program name */
    const char *synopsis;         /* what follows the name in the usage line */
    const char *summary;          /* one line: what the program does */
    const struct opt_spec *specs; /* terminated by an entry with key 0 */
    int writes_stream;            /* 1: accept --header */
    /* Bounded work: a program that estimates its work before it starts names
     * the unit of the estimate ("kernel evaluations") and its default limit;
     * it then accepts --max-work=N.  NULL: no limit, no option. */
    const char *work_unit;
    double work_limit;
};

#define OPT_MAX 64

struct opt_state {
    const struct opt_prog *prog;
    int argc;
    char **argv;
    int header_mode; /* enum rec_header */
    int verbosity;   /* -1, 0, 1, 2 ... */
    double max_work; /* prog->work_limit, or --max-work */
    char *command;   /* "prog VERSION: prog args..." for meta.history */
    char shorts[3 * OPT_MAX + 8];
    struct option longs[OPT_MAX + 8];
};

void opt_init(struct opt_state *st, const struct opt_prog *prog, int argc, char **argv);

/* Returns the key of the next option of the program's own table (arg set to
 * its argument or NULL), or -1 when the options are done; then optind is the
 * index of the first operand. */
int opt_next(struct opt_state *st, const char **arg);

_Noreturn void opt_usage_error(const struct opt_state *st, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Option arguments, range checked; a bad one is a usage error naming the option. */
double opt_double(const struct opt_state *st, const char *opt, const char *arg, double lo,
                  double hi);
long long opt_int(const struct opt_state *st, const char *opt, const char *arg, long long lo,
                  long long hi);

/* A size "WxH" (figure pages in pixels or points), W and H each within
 * [lo, hi]; with OPT_SIZE_WHOLE whole numbers only, with OPT_SIZE_W_ALONE
 * "W" alone too (*h is then 0).  0, or -1 leaving *w and *h alone: the
 * program's usage error then names its option and the form it takes. */
enum { OPT_SIZE_WHOLE = 1, OPT_SIZE_W_ALONE = 2 };
int opt_parse_size(const char *arg, double lo, double hi, unsigned how, double *w, double *h);

/* Bounded work: est is the work of the run in the program's work_unit,
 * estimated from its inputs and options before it starts (what says from
 * what: "--grid 0.1: 6.5e6 directions x 4 harmonics").  Above the limit (or
 * not finite) it prints "prog: WHAT: about EST UNIT, above the limit of
 * LIMIT; --max-work=N raises it" and exits 1. */
void opt_check_work(const struct opt_state *st, double est, const char *what);

/* Flushes and closes stdout; a write error (disk full, closed pipe handled by
 * SIGPIPE) is reported and exits 1. */
void opt_finish(void);

void opt_free(struct opt_state *st);

#ifndef VTOL_VERSION
#define VTOL_VERSION "0.1.0"
#endif

#endif
