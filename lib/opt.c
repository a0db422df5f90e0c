#include "opt.h"

#include "err.h"
#include "num.h"
#include "rec.h"

#include <errno.h>
#include <locale.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { KEY_HEADER = 1000, KEY_MAX_WORK };

static const struct opt_spec common_specs[] = {
    {"help", 'h', NULL, "print this help and exit"},
    {"version", 'V', NULL, "print the version and exit"},
    {"quiet", 'q', NULL, "do not print warnings"},
    {"verbose", 'v', NULL, "print progress on standard error (repeat for more)"},
    {0, 0, 0, 0},
};

static const struct opt_spec header_spec = {"header", KEY_HEADER, "full|names|none",
                                            "header of the output stream (default full)"};
static const struct opt_spec work_spec = {"max-work", KEY_MAX_WORK, "N",
                                          "refuse a run estimated above N (see the man page)"};

/* A word as the shell would need it: quoted when it holds anything special. */
static void append_word(char **buf, size_t *len, size_t *cap, const char *w)
{
    int plain = *w != '\0';
    for (const char *p = w; *p; p++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./,:@%", *p))
            plain = 0;
    size_t need = *len + 4 * strlen(w) + 4;
    if (need > *cap) {
        *cap = 2 * need;
        *buf = err_xrealloc(*buf, *cap);
    }
    char *o = *buf + *len;
    if (*len) *o++ = ' ';
    if (plain) {
        o = stpcpy(o, w);
    } else {
        /* Double quotes: the history line is written single-quoted in YAML. */
        *o++ = '"';
        for (const char *p = w; *p; p++) {
            if (*p == '"' || *p == '\\' || *p == '$' || *p == '`') *o++ = '\\';
            *o++ = *p;
        }
        *o++ = '"';
        *o = '\0';
    }
    *len = (size_t)(o - *buf);
}

static void add_spec(struct opt_state *st, int *nl, const struct opt_spec *s)
{
    if (*nl >= OPT_MAX) err_die(EXIT_USAGE, "too many options");
    if (s->key > 0 && s->key < 256) {
        size_t n = strlen(st->shorts);
        st->shorts[n++] = (char)s->key;
        if (s->arg) st->shorts[n++] = ':';
        st->shorts[n] = '\0';
    }
    if (s->lng) {
        st->longs[*nl] =
            (struct option){s->lng, s->arg ? required_argument : no_argument, NULL, s->key};
        (*nl)++;
    }
}

void opt_init(struct opt_state *st, const struct opt_prog *prog, int argc, char **argv)
{
    memset(st, 0, sizeof *st);
    st->prog = prog;
    st->argc = argc;
    st->argv = argv;
    st->header_mode = REC_HEADER_FULL;
    st->max_work = prog->work_limit;
    err_init(prog->name);

    /* Messages may follow the user's locale, numbers never do. */
    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");
    signal(SIGPIPE, SIG_DFL);

    /* meta.history line: "prog VERSION: prog args..." */
    char head[128];
    snprintf(head, sizeof head, "%s %s:", prog->name, VTOL_VERSION);
    size_t len = strlen(head), cap = 2 * len + 64;
    char *cmd = err_xrealloc(NULL, cap);
    memcpy(cmd, head, len + 1);
    append_word(&cmd, &len, &cap, prog->name);
    for (int i = 1; i < argc; i++)
        append_word(&cmd, &len, &cap, argv[i]);
    st->command = cmd;

    int nl = 0;
    st->shorts[0] = ':'; /* report missing arguments as ':' */
    st->shorts[1] = '\0';
    for (const struct opt_spec *s = common_specs; s->key; s++)
        add_spec(st, &nl, s);
    if (prog->writes_stream) add_spec(st, &nl, &header_spec);
    if (prog->work_unit) add_spec(st, &nl, &work_spec);
    for (const struct opt_spec *s = prog->specs; s && s->key; s++)
        add_spec(st, &nl, s);
    st->longs[nl] = (struct option){0, 0, 0, 0};
    optind = 1;
    opterr = 0;
}

static void print_spec(const struct opt_spec *s)
{
    char left[96];
    int n = 0;
    if (s->key > 0 && s->key < 256)
        n = snprintf(left, sizeof left, "  -%c%s", s->key, s->lng ? ", " : "");
    else
        n = snprintf(left, sizeof left, "      ");
    if (s->lng)
        n += snprintf(left + n, sizeof left - (size_t)n, "--%s%s%s", s->lng, s->arg ? "=" : "",
                      s->arg ? s->arg : "");
    else if (s->arg)
        n += snprintf(left + n, sizeof left - (size_t)n, " %s", s->arg);
    printf("%-34s %s\n", left, s->help);
}

static _Noreturn void usage(const struct opt_state *st)
{
    const struct opt_prog *p = st->prog;
    printf("Usage: %s %s\n%s\n\nOptions:\n", p->name, p->synopsis, p->summary);
    for (const struct opt_spec *s = p->specs; s && s->key; s++)
        print_spec(s);
    if (p->writes_stream) print_spec(&header_spec);
    if (p->work_unit) print_spec(&work_spec);
    for (const struct opt_spec *s = common_specs; s->key; s++)
        print_spec(s);
    printf("\nSee %s(1).\n", p->name);
    opt_finish();
    exit(0);
}

void opt_usage_error(const struct opt_state *st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fflush(stdout);
    fprintf(stderr, "%s: ", st->prog->name);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\nTry '%s --help'.\n", st->prog->name);
    err_exit(EXIT_USAGE);
}

static const char *optname(const struct opt_state *st, int key, char *buf, size_t n)
{
    for (const struct option *o = st->longs; o->name; o++)
        if (o->val == key) {
            snprintf(buf, n, "--%s", o->name);
            return buf;
        }
    snprintf(buf, n, "-%c", key);
    return buf;
}

int opt_next(struct opt_state *st, const char **arg)
{
    for (;;) {
        int c = getopt_long(st->argc, st->argv, st->shorts, st->longs, NULL);
        *arg = optarg;
        char name[64];
        switch (c) {
        case -1: err_verbosity(st->verbosity); return -1;
        case 'h': usage(st);
        case 'V':
            printf("%s %s\n", st->prog->name, VTOL_VERSION);
            opt_finish();
            exit(0);
        case 'q': st->verbosity = -1; continue;
        case 'v': st->verbosity = st->verbosity < 0 ? 1 : st->verbosity + 1; continue;
        case KEY_HEADER:
            if (strcmp(optarg, "full") == 0)
                st->header_mode = REC_HEADER_FULL;
            else if (strcmp(optarg, "names") == 0)
                st->header_mode = REC_HEADER_NAMES;
            else if (strcmp(optarg, "none") == 0)
                st->header_mode = REC_HEADER_NONE;
            else
                opt_usage_error(st, "--header: expected full, names or none, not '%s'", optarg);
            continue;
        case KEY_MAX_WORK: st->max_work = opt_double(st, "--max-work", optarg, 1, 1e300); continue;
        case ':':
            opt_usage_error(st, "option %s needs an argument",
                            optopt ? optname(st, optopt, name, sizeof name) : st->argv[optind - 1]);
        case '?':
            if (optopt) opt_usage_error(st, "unknown option -%c", optopt);
            opt_usage_error(st, "unknown option %s", st->argv[optind - 1]);
        default: return c;
        }
    }
}

double opt_double(const struct opt_state *st, const char *opt, const char *arg, double lo,
                  double hi)
{
    double v;
    enum num_status s = num_parse_double(arg, strlen(arg), &v);
    if (s != NUM_OK) opt_usage_error(st, "%s: '%s': %s", opt, arg, num_status_str(s));
    if (!(v >= lo && v <= hi)) opt_usage_error(st, "%s: %s is outside [%g, %g]", opt, arg, lo, hi);
    return v;
}

long long opt_int(const struct opt_state *st, const char *opt, const char *arg, long long lo,
                  long long hi)
{
    long long v;
    enum num_status s = num_parse_int(arg, strlen(arg), &v);
    if (s != NUM_OK) opt_usage_error(st, "%s: '%s': %s", opt, arg, num_status_str(s));
    if (v < lo || v > hi) opt_usage_error(st, "%s: %s is outside [%lld, %lld]", opt, arg, lo, hi);
    return v;
}

/* One side of a size: s[0..len), a number (a whole one if how says so) in
 * [lo, hi]. */
static int size_side(const char *s, size_t len, double lo, double hi, unsigned how, double *v)
{
    long long k;
    if (how & OPT_SIZE_WHOLE) {
        if (num_parse_int(s, len, &k) != NUM_OK) return -1;
        *v = (double)k;
    } else if (num_parse_double(s, len, v) != NUM_OK) {
        return -1;
    }
    return *v >= lo && *v <= hi ? 0 : -1;
}

int opt_parse_size(const char *arg, double lo, double hi, unsigned how, double *w, double *h)
{
    const char *x = strchr(arg, 'x');
    double a, b = 0;
    if (!x && !(how & OPT_SIZE_W_ALONE)) return -1;
    if (size_side(arg, x ? (size_t)(x - arg) : strlen(arg), lo, hi, how, &a) ||
        (x && size_side(x + 1, strlen(x + 1), lo, hi, how, &b)))
        return -1;
    *w = a;
    *h = b;
    return 0;
}

void opt_check_work(const struct opt_state *st, double est, const char *what)
{
    if (est <= st->max_work) return;
    err_die(EXIT_DATA, "%s: about %.3g %s, above the limit of %.3g; --max-work=N raises it", what,
            est, st->prog->work_unit, st->max_work);
}

void opt_finish(void)
{
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (bad) err_die(EXIT_DATA, "write error on standard output: %s", strerror(e));
}

void opt_free(struct opt_state *st)
{
    free(st->command);
    st->command = NULL;
}
