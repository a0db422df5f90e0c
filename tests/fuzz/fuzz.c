/* fuzz: the scratch folder, fixtures and stage runner of the fuzz targets
 * (see fuzz.h).
 *
 * A stage's main ends the process (err_die, usage errors, exit), so it runs
 * in a forked child.  Under libFuzzer the child's coverage would die with
 * it: the child copies the fuzzer's 8-bit counters (the __sancov_cntrs
 * section) into shared memory when it ends, and the parent takes the larger
 * of each pair.  The child ends through _exit or exit, which `make fuzz`
 * wraps (ld --wrap) to make that copy; the sanitizers' death callback makes
 * it too.  A sanitizer's report ends the child with a status of its own,
 * EXIT_SANITIZER: through that callback under libFuzzer, through the
 * sanitizers' exitcode option in the replay.  (Not by reading the child's
 * standard error: the fuzzer learns the strings it is compared with, and
 * a stage echoes its input in its messages.) */
#include "fuzz.h"

#include "schema.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifdef FUZZ_LIBFUZZER
#include <sanitizer/common_interface_defs.h>
#endif

/* The exit status of a child whose sanitizer reported (not a stage's;
 * the literal in the default options below). */
#define EXIT_SANITIZER 86
/* Bytes of a child's standard error read back (reports, messages). */
#define STDERR_MAX 16384

#ifndef FUZZ_LIBFUZZER
/* The replay under the sanitizers (make asan): their reports, leaks among
 * them, end a child with a status of their own, not a stage's 1.  (No
 * effect without them.) */
const char *__asan_default_options(void);
const char *__ubsan_default_options(void);
const char *__asan_default_options(void)
{
    return "exitcode=86";
}
const char *__ubsan_default_options(void)
{
    return "exitcode=86";
}
#endif

static char scratch[4096];
static pid_t scratch_owner;
static char path_buf[4096 + 256];

static _Noreturn void setup_error(const char *what, const char *path)
{
    /* the fuzzer cannot run: not a finding */
    fprintf(stderr, "fuzz: %s %s: %s\n", what, path, strerror(errno));
    _exit(3);
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    return remove(path);
}

static void remove_scratch(void)
{
    /* a child that calls exit() must not remove its parent's folder */
    if (scratch[0] && getpid() == scratch_owner)
        nftw(scratch, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

const char *fuzz_dir(void)
{
    if (!scratch[0]) {
        const char *tmp = getenv("TMPDIR");
        snprintf(scratch, sizeof scratch, "%s/vtolnoise-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
        if (!mkdtemp(scratch)) setup_error("cannot make", scratch);
        scratch_owner = getpid();
        atexit(remove_scratch);
    }
    return scratch;
}

static const char *scratch_path(const char *name)
{
    snprintf(path_buf, sizeof path_buf, "%s/%s", fuzz_dir(), name);
    return path_buf;
}

const char *fuzz_file(const char *name, const void *data, size_t size)
{
    const char *path = scratch_path(name);
    FILE *f = fopen(path, "wb");
    if (!f || (size && fwrite(data, 1, size, f) != size) || fclose(f) != 0)
        setup_error("cannot write", path);
    return path;
}

const char *fuzz_fixture(const char *src, const char *name, const char *extra)
{
    char from[4096];
    snprintf(from, sizeof from, "%s/%s", FUZZ_ROOT, src);
    FILE *in = fopen(from, "rb");
    if (!in) setup_error("cannot read the fixture", from);
    const char *path = scratch_path(name);
    FILE *out = fopen(path, "wb");
    if (!out) setup_error("cannot write", path);
    char buf[8192];
    for (size_t k; (k = fread(buf, 1, sizeof buf, in)) > 0;)
        if (fwrite(buf, 1, k, out) != k) setup_error("cannot write", path);
    fclose(in);
    if (extra && fputs(extra, out) == EOF) setup_error("cannot write", path);
    if (fclose(out) != 0) setup_error("cannot write", path);
    return path;
}

const char *fuzz_names_row(const char *schema)
{
    static char row[4096];
    const struct schema *sc = schema_find(schema);
    if (!sc) {
        errno = EINVAL;
        setup_error("no schema", schema);
        return NULL; /* not reached; for the static checker */
    }
    size_t n = 0;
    row[0] = '\0';
    for (int i = 0; i < sc->nfields; i++)
        if (sc->fields[i].required)
            n +=
                (size_t)snprintf(row + n, sizeof row - n, "%s%s", n ? "," : "", sc->fields[i].name);
    snprintf(row + n, sizeof row - n, "\n");
    return row;
}

const uint8_t *fuzz_join(const char *text, const uint8_t *data, size_t size, size_t *n)
{
    static uint8_t *buf;
    static size_t cap;
    size_t k = strlen(text);
    *n = k + size;
    if (*n + 1 > cap) {
        cap = 2 * (*n + 1);
        buf = realloc(buf, cap);
        if (!buf) setup_error("out of memory for", "an input");
    }
    memcpy(buf, text, k);
    if (size) memcpy(buf + k, data, size);
    return buf;
}

void fuzz_finding(const char *fmt, ...)
{
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
#ifdef FUZZ_LIBFUZZER
    fprintf(stderr, "==fuzz== finding: %s\n", msg);
    remove_scratch(); /* abort() runs no atexit handler */
    abort();
#else
    fuzz_replay_findings++;
    printf("not ok - %s: finding: %s\n", fuzz_replay_input ? fuzz_replay_input : "(input)", msg);
    fflush(stdout);
#endif
}

/* --- the child's coverage (libFuzzer only) --- */

#ifdef FUZZ_LIBFUZZER
extern uint8_t __start___sancov_cntrs[] __attribute__((weak));
extern uint8_t __stop___sancov_cntrs[] __attribute__((weak));
static uint8_t *shared_cov;
static size_t ncov;
static volatile sig_atomic_t in_child;
static int child_status;

_Noreturn void __real__exit(int status);
_Noreturn void __real_exit(int status);
_Noreturn void __wrap__exit(int status);
_Noreturn void __wrap_exit(int status);

static void cov_out(void)
{
    if (in_child && shared_cov) memcpy(shared_cov, __start___sancov_cntrs, ncov);
}

void __wrap__exit(int status)
{
    cov_out();
    __real__exit(status);
}

/* exit() in the child: the stage's atexit handlers run, then child_atexit
 * (registered first in the child, so run last) ends it with this status
 * before the handlers of the fuzzer's process (its leak check among them). */
void __wrap_exit(int status)
{
    child_status = status;
    __real_exit(status);
}

static void child_atexit(void)
{
    fflush(NULL);
    cov_out();
    __real__exit(child_status);
}

static void child_death(void)
{
    cov_out();
    __real__exit(EXIT_SANITIZER);
}

/* abort() and friends: libFuzzer's handler would treat the child as the
 * fuzzer; print the stack instead and die of the signal. */
static void child_signal(int sig)
{
    __sanitizer_print_stack_trace();
    cov_out();
    signal(sig, SIG_DFL);
    raise(sig);
}

static void cov_setup(void)
{
    if (shared_cov || !__start___sancov_cntrs) return;
    ncov = (size_t)(__stop___sancov_cntrs - __start___sancov_cntrs);
    shared_cov =
        mmap(NULL, ncov ? ncov : 1, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (shared_cov == MAP_FAILED) setup_error("cannot map", "the shared counters");
}

static void cov_in(void)
{
    for (size_t i = 0; i < ncov; i++)
        if (shared_cov[i] > __start___sancov_cntrs[i]) __start___sancov_cntrs[i] = shared_cov[i];
}
#endif

/* --- running a stage --- */

static void child(int (*main_fn)(int, char **), int argc, char **argv, const char *in,
                  const char *err)
{
    setpgid(0, 0);
    int fd0 = open(in, O_RDONLY), fd1 = open("/dev/null", O_WRONLY),
        fd2 = open(err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd0 < 0 || fd1 < 0 || fd2 < 0 || dup2(fd0, 0) < 0 || dup2(fd1, 1) < 0 || dup2(fd2, 2) < 0)
        _exit(EXIT_SANITIZER + 1);
    close(fd0), close(fd1), close(fd2);
    static const int plain[] = {SIGALRM, SIGINT, SIGTERM, SIGUSR1, SIGUSR2, SIGXFSZ, SIGPIPE};
    for (size_t i = 0; i < sizeof plain / sizeof plain[0]; i++)
        signal(plain[i], SIG_DFL);
#ifdef FUZZ_LIBFUZZER
    in_child = 1;
    atexit(child_atexit);
    __sanitizer_set_death_callback(child_death);
    static const int fatal[] = {SIGABRT, SIGILL, SIGFPE, SIGBUS};
    for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++)
        signal(fatal[i], child_signal);
#endif
    exit(main_fn(argc, argv));
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The child's standard error, NUL-terminated, at most STDERR_MAX bytes. */
static size_t read_stderr(const char *path, char *buf)
{
    size_t n = 0;
    FILE *f = fopen(path, "rb");
    if (f) {
        n = fread(buf, 1, STDERR_MAX, f);
        fclose(f);
    }
    buf[n] = '\0';
    return n;
}

static void print_stderr(const char *prog, const char *text)
{
#ifdef FUZZ_LIBFUZZER
    fprintf(stderr, "==fuzz== standard error of %s:\n%s", prog, text);
#else
    /* indented, after the "not ok" line */
    for (const char *p = text; *p;) {
        const char *nl = strchr(p, '\n');
        int len = nl ? (int)(nl - p) : (int)strlen(p);
        printf("    %.*s\n", len, p);
        p += len + (nl != NULL);
    }
#endif
}

int fuzz_stage(int (*main_fn)(int, char **), int argc, char **argv, const uint8_t *data,
               size_t size)
{
    static double timeout_s;
    if (timeout_s == 0) {
        const char *t = getenv("FUZZ_STAGE_TIMEOUT");
        timeout_s = t && atof(t) > 0 ? atof(t) : 10;
        setenv("OMP_NUM_THREADS", "1", 1);
    }
    char in[4096 + 256], err[4096 + 256];
    snprintf(in, sizeof in, "%s", fuzz_file(".stdin", data, size));
    snprintf(err, sizeof err, "%s/.stderr", fuzz_dir());
#ifdef FUZZ_LIBFUZZER
    cov_setup();
    if (shared_cov) memset(shared_cov, 0, ncov);
#endif
    fflush(NULL);
    double t0 = now_s();
    pid_t pid = fork();
    if (pid < 0) setup_error("cannot fork", argv[0]);
    if (pid == 0) child(main_fn, argc, argv, in, err);
    int st = 0, hung = 0;
    long sleep_ns = 20000;
    for (;;) {
        pid_t r = waitpid(pid, &st, WNOHANG);
        if (r == pid) break;
        if (r < 0 && errno != EINTR) setup_error("cannot wait for", argv[0]);
        if (now_s() - t0 > timeout_s) {
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
            while (waitpid(pid, &st, 0) < 0 && errno == EINTR)
                ;
            hung = 1;
            break;
        }
        struct timespec ts = {0, sleep_ns};
        nanosleep(&ts, NULL);
        if (sleep_ns < 2000000) sleep_ns *= 2;
    }
    kill(-pid, SIGKILL); /* what the stage may have started */
#ifdef FUZZ_LIBFUZZER
    cov_in();
#endif
    static char text[STDERR_MAX + 1];
    read_stderr(err, text);
    char what[256];
    if (hung)
        snprintf(what, sizeof what, "%s: hang: killed after %g s", argv[0], timeout_s);
    else if (WIFSIGNALED(st))
        snprintf(what, sizeof what, "%s: killed by signal %d (%s)", argv[0], WTERMSIG(st),
                 strsignal(WTERMSIG(st)));
    else if (WEXITSTATUS(st) == EXIT_SANITIZER)
        snprintf(what, sizeof what, "%s: a sanitizer reported", argv[0]);
    else if (WEXITSTATUS(st) > 2)
        snprintf(what, sizeof what, "%s: exit status %d", argv[0], WEXITSTATUS(st));
    else {
        if (getenv("FUZZ_VERBOSE"))
            fprintf(stderr, "==fuzz== %s: exit status %d\n%s", argv[0], WEXITSTATUS(st), text);
        return WEXITSTATUS(st);
    }
#ifdef FUZZ_LIBFUZZER
    print_stderr(argv[0], text);
    fuzz_finding("%s", what);
#else
    fuzz_finding("%s", what);
    print_stderr(argv[0], text);
#endif
    return -1;
}
