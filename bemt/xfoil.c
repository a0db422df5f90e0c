/* xfoil: polars from XFOIL in batch, one process per (airfoil, Re, Mach),
 * several at once, cached on disk as polar/1 tables (docs/physics.md §3.4). */
#include "xfoil_int.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

#define MAX_COORDS 1480 /* XFOIL's buffer */
#define SHIM_NAME "xfoil_nofpe.so"
/* A bad contour can make XFOIL loop printing NaN (TRCHEK2) at ~16 MB/s; a
 * good run writes ~0.2 MB.  The file-size limit stops the loop with SIGXFSZ
 * long before the timeout and before it fills the disk. */
#define LOG_LIMIT_MB 16
/* The time limit counts CPU time, so that a busy machine does not fail a
 * run; the wall clock stops only a process that sleeps (or waits on
 * something that never comes), after this many times the CPU limit. */
#define WALL_BACKSTOP 20
/* A failed run is retried once with relaxed settings: this many times the
 * iterations, and the sweep in steps this much smaller (each point starts
 * from a nearer converged one); the polar keeps the sweep's own alphas. */
#define RETRY_ITER 2
#define RETRY_SUBSTEPS 2

/* ---- paths ---- */

static int mkdir_p(const char *path, struct err *e)
{
    char buf[PATH_MAX];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return err_set(e, "xfoil: cache directory name too long: %s", path);
    for (char *p = buf + 1;; p++) {
        if (*p != '/' && *p) continue;
        char c = *p;
        *p = 0;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return err_set(e, "xfoil: cannot create the cache directory %s: %s", buf,
                           strerror(errno));
        if (!(*p = c)) break;
    }
    struct stat sb;
    if (stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return err_set(e, "xfoil: cache %s is not a directory", path);
    return 0;
}

static int default_cache(char *out, size_t size, struct err *e)
{
    const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    int n;
    if (xdg && *xdg == '/')
        n = snprintf(out, size, "%s/vtolnoise/polars", xdg);
    else if (home && *home)
        n = snprintf(out, size, "%s/.cache/vtolnoise/polars", home);
    else
        return err_set(e, "xfoil: no cache directory: set XDG_CACHE_HOME or HOME, or give one");
    return n < (int)size ? 0 : err_set(e, "xfoil: cache directory name too long");
}

/* From the running program's folder: ../lib/vtolnoise (build/bin/bemt,
 * PREFIX/bin/bemt), else ../../lib/vtolnoise (the unit tests in build/tests/bemt). */
static int default_shim(char *out, struct err *e)
{
    char self[PATH_MAX];
    if (!realpath("/proc/self/exe", self))
        return err_set(e, "xfoil: cannot find the running program: %s", strerror(errno));
    *strrchr(self, '/') = 0;
    static const char *rel[] = {"/../lib/vtolnoise/" SHIM_NAME, "/../../lib/vtolnoise/" SHIM_NAME};
    char cand[PATH_MAX + 64];
    for (int k = 0; k < 2; k++) {
        snprintf(cand, sizeof cand, "%s%s", self, rel[k]);
        if (realpath(cand, out) && access(out, R_OK) == 0) return 0;
    }
    return err_set(e,
                   "xfoil: the FP-trap shim %s is not in %s/../lib/vtolnoise or "
                   "%s/../../lib/vtolnoise (build it with make, or give its path)",
                   SHIM_NAME, self, self);
}

/* An absolute path of the program, searched on PATH like the shell does:
 * checked here so that a missing XFOIL is one clear message, not one per job. */
static int find_exe(const char *name, char *out, struct err *e)
{
    if (strchr(name, '/')) {
        if (access(name, X_OK) != 0 || !realpath(name, out))
            return err_set(e, "xfoil: cannot run %s: %s", name, strerror(errno));
        return 0;
    }
    const char *path = getenv("PATH");
    for (const char *p = path ? path : "/usr/bin:/bin"; *p;) {
        size_t n = strcspn(p, ":");
        char cand[PATH_MAX + 256];
        snprintf(cand, sizeof cand, "%.*s/%s", (int)(n ? n : 1), n ? p : ".", name);
        if (access(cand, X_OK) == 0 && realpath(cand, out)) return 0;
        p += n + (p[n] == ':');
    }
    return err_set(e, "xfoil: cannot run %s: not found on PATH", name);
}

static int resolve_numbers(const struct xfoil_opts *o, struct settings *st, struct err *e)
{
    st->ncrit = o->ncrit > 0 ? o->ncrit : 9;
    st->iter = o->iter > 0 ? o->iter : 100;
    st->timeout_s = o->timeout_s > 0 ? o->timeout_s : 60;
    if (!(st->timeout_s <= 1e6))
        return err_set(e, "xfoil: a time limit of %g s: at most 1e6 s", st->timeout_s);
    st->wall_s = WALL_BACKSTOP * st->timeout_s;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    st->jobs = o->jobs > 0 ? o->jobs : cores > 0 ? (int)cores : 1;
    int dflt = o->alpha_min_deg == 0 && o->alpha_max_deg == 0 && o->alpha_step_deg == 0;
    st->amin = dflt ? -16 : o->alpha_min_deg;
    st->amax = dflt ? 16 : o->alpha_max_deg;
    st->astep = dflt ? 2 : o->alpha_step_deg;
    if (!(st->amin < 0 && st->amax > 0 && st->astep > 0 && st->astep <= st->amax &&
          st->astep <= -st->amin))
        return err_set(e,
                       "xfoil: alpha sweep %g .. %g step %g: need min < 0 < max and a step "
                       "no larger than either",
                       st->amin, st->amax, st->astep);
    return 0;
}

/* ---- one XFOIL process ---- */

struct proc {
    int job;     /* its place in the list of jobs to run */
    int attempt; /* 1, or 2 for the retry with relaxed settings */
    pid_t pid;
    char dir[PATH_MAX];
    double deadline; /* the wall-clock backstop */
};

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* The coordinates with a name line (a labelled file; the prefix keeps a
 * numeric name such as "4412" from being read as coordinates), and the
 * script of docs/physics.md §3.4, every empty line a Return. */
static int write_inputs(const char *dir, const struct settings *st, const struct xfoil_job *j,
                        int attempt, struct err *e)
{
    int iter = attempt > 1 ? RETRY_ITER * st->iter : st->iter;
    double step = attempt > 1 ? st->astep / RETRY_SUBSTEPS : st->astep;
    char path[PATH_MAX + 8];
    snprintf(path, sizeof path, "%s/a.dat", dir);
    FILE *fp = fopen(path, "w");
    if (!fp) return err_set(e, "%s: %s", path, strerror(errno));
    char label[64];
    xfoil_sanitize(j->name, label, sizeof label);
    fprintf(fp, "vtolnoise %s\n", label);
    for (int i = 0; i < j->n; i++)
        fprintf(fp, "%.12f %.12f\n", j->x[i], j->y[i]);
    int bad = fclose(fp) != 0;
    snprintf(path, sizeof path, "%s/s.in", dir);
    if (!(fp = fopen(path, "w"))) return err_set(e, "%s: %s", path, strerror(errno));
    fprintf(fp,
            "PLOP\nG F\n\nLOAD a.dat\nPANE\nOPER\nVISC %.10g\nMACH %.10g\nVPAR\nN %.10g\n\n"
            "ITER %d\nPACC\np.pol\n\nASEQ 0 %.10g %.10g\nINIT\nASEQ %.10g %.10g %.10g\nPACC\n\n"
            "QUIT\n",
            j->re, j->mach, st->ncrit, iter, st->amax, step, -step, st->amin, -step);
    bad |= fclose(fp) != 0;
    snprintf(path, sizeof path, "%s/p.pol", dir);
    unlink(path); /* an existing polar file is appended to, or prompts */
    return bad ? err_set(e, "cannot write XFOIL's input in %s: %s", dir, strerror(errno)) : 0;
}

static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        const struct dirent *de;
        char path[PATH_MAX + 256];
        while ((de = readdir(d)))
            if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) {
                snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
                unlink(path);
            }
        closedir(d);
    }
    rmdir(dir);
}

/* Only async-signal-safe calls between fork and exec.  RLIMIT_CPU (whole
 * seconds, a second above the polled limit) is the limit of any process
 * XFOIL starts, which the parent's polling does not see. */
static void child(const char *dir, const char *exe, char **envp, rlim_t cpu_s)
{
    setpgid(0, 0);
    struct rlimit fsize = {LOG_LIMIT_MB << 20, LOG_LIMIT_MB << 20}, core = {0, 0},
                  cpu = {cpu_s, cpu_s + 1};
    setrlimit(RLIMIT_FSIZE, &fsize);
    setrlimit(RLIMIT_CORE, &core);
    setrlimit(RLIMIT_CPU, &cpu);
    signal(SIGXFSZ, SIG_DFL);
    signal(SIGXCPU, SIG_DFL);
    int in = -1, out = -1;
    if (chdir(dir) == 0) {
        in = open("s.in", O_RDONLY);
        out = open("log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    if (in < 0 || out < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0) _exit(126);
    close(in);
    close(out);
    char *argv[] = {(char *)exe, NULL};
    execve(exe, argv, envp);
    static const char msg[] = "vtolnoise: exec of XFOIL failed\n";
    ssize_t w = write(2, msg, sizeof msg - 1);
    (void)w;
    _exit(127);
}

static int start_job(const struct settings *st, const struct xfoil_job *j, int attempt, char **envp,
                     struct proc *pr, struct err *e)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(pr->dir, sizeof pr->dir, "%s/vxf.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(pr->dir))
        return err_set(e, "cannot create a work directory %s: %s", pr->dir, strerror(errno));
    int rc = write_inputs(pr->dir, st, j, attempt, e);
    if (rc == 0 && (pr->pid = fork()) < 0) rc = err_set(e, "fork: %s", strerror(errno));
    if (rc) {
        remove_dir(pr->dir);
        return -1;
    }
    if (pr->pid == 0) child(pr->dir, st->exe, envp, (rlim_t)ceil(st->timeout_s) + 1);
    setpgid(pr->pid, pr->pid); /* both sides, so that a kill finds the group at once */
    pr->attempt = attempt;
    pr->deadline = now_s() + st->wall_s;
    return 0;
}

/* The last non-empty line of XFOIL's log, for messages. */
static void log_tail(const char *dir, char *out, size_t size)
{
    char path[PATH_MAX + 8], line[256];
    snprintf(path, sizeof path, "%s/log", dir);
    *out = 0;
    FILE *fp = fopen(path, "r");
    if (!fp) return;
    while (fgets(line, sizeof line, fp)) {
        char *s = line + strspn(line, " \t");
        s[strcspn(s, "\r\n")] = 0;
        if (*s) snprintf(out, size, "%s", s);
    }
    fclose(fp);
}

enum { TIMED_OUT_CPU = 1, TIMED_OUT_WALL };

static int check_status(const struct proc *pr, int status, int timed_out, const struct settings *st,
                        struct err *e)
{
    char tail[200];
    log_tail(pr->dir, tail, sizeof tail);
    if (timed_out == TIMED_OUT_CPU)
        return err_set(e, "timed out: %g s of CPU time used (killed; log: %s)", st->timeout_s,
                       tail);
    if (timed_out == TIMED_OUT_WALL)
        return err_set(e,
                       "timed out: no end after %g s of wall-clock time, %d times the CPU "
                       "limit, with less CPU time used: asleep or waiting (killed; log: %s)",
                       st->wall_s, WALL_BACKSTOP, tail);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        return err_set(e, "timed out: a process of XFOIL's used %g s of CPU time (log: %s)",
                       ceil(st->timeout_s) + 1, tail);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
        return err_set(e, "XFOIL wrote more than %d MB of log, looping (bad geometry?; log: %s)",
                       LOG_LIMIT_MB, tail);
    if (WIFSIGNALED(status))
        return err_set(e, "killed by signal %d%s", WTERMSIG(status),
                       WTERMSIG(status) == SIGFPE ? " (SIGFPE: is the FP-trap shim loaded?)" : "");
    if (WEXITSTATUS(status) == 127 || WEXITSTATUS(status) == 126)
        return err_set(e, "%s could not be started (%s)", st->exe, tail);
    if (WEXITSTATUS(status) != 0)
        return err_set(e, "exit status %d%s (log: %s)", WEXITSTATUS(status),
                       WEXITSTATUS(status) == 2 ? ", the script ran out: XFOIL asked an "
                                                  "unexpected question"
                                                : "",
                       tail);
    return 0;
}

/* After the process ended: its polar, written to the cache. */
static int finish_job(const struct settings *st, struct xfoil_job *j, const struct proc *pr,
                      int status, int timed_out, struct err *e)
{
    struct xfoil_point *pts = NULL;
    int n = 0;
    char pol[PATH_MAX + 8];
    snprintf(pol, sizeof pol, "%s/p.pol", pr->dir);
    int rc = check_status(pr, status, timed_out, st, e);
    if (rc == 0) rc = xfoil_parse_pol(pol, &pts, &n, e);
    if (rc == 0) rc = xfoil_make_polar(st, pts, n, j, e);
    free(pts);
    remove_dir(pr->dir);
    if (rc == 0) {
        char path[PATH_MAX + 128];
        struct polar_set s = {.n = 1, .p = &j->polar};
        snprintf(s.name, sizeof s.name, "%s", j->name ? j->name : "airfoil");
        xfoil_cache_path(st, j, path, sizeof path);
        struct err we;
        if (polar_write(path, &s, &we) != 0) /* the polar itself is good */
            err_warn("%s (not cached)", we.msg);
    }
    return rc;
}

/* ---- the pool ---- */

static char **child_env(const char *shim)
{
    int n = 0;
    while (environ[n])
        n++;
    char **env = err_xrealloc(NULL, (size_t)(n + 2) * sizeof *env);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (strncmp(environ[i], "LD_PRELOAD=", 11) != 0) env[m++] = environ[i];
    size_t len = strlen(shim) + 12;
    env[m] = err_xrealloc(NULL, len);
    snprintf(env[m], len, "LD_PRELOAD=%s", shim);
    env[m + 1] = NULL;
    return env;
}

static void free_env(char **env)
{
    int m = 0;
    while (env[m + 1])
        m++;
    free(env[m]); /* the LD_PRELOAD entry, the last; the rest are environ's */
    free(env);
}

/* The CPU time (user and system) of a running process in seconds, from
 * /proc/PID/stat (fields 14 and 15, after the parenthesised command); -1
 * if it cannot be read, and then RLIMIT_CPU alone limits it. */
static double cpu_time_s(pid_t pid)
{
    char path[64], buf[1024];
    snprintf(path, sizeof path, "/proc/%ld/stat", (long)pid);
    int fd = open(path, O_RDONLY);
    if (fd < 0) return -1;
    ssize_t n = read(fd, buf, sizeof buf - 1);
    close(fd);
    if (n <= 0) return -1;
    buf[n] = 0;
    const char *p = strrchr(buf, ')');
    unsigned long long utime, stime;
    long tick = sysconf(_SC_CLK_TCK);
    /* state ppid pgrp session tty tpgid flags minflt cminflt majflt cmajflt utime stime */
    if (!p || tick <= 0 ||
        sscanf(p + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &utime, &stime) !=
            2)
        return -1;
    return (double)(utime + stime) / (double)tick;
}

/* A finished or overdue process: 1 if it ended (status set), else 0. */
static int reap(const struct settings *st, struct proc *pr, int *status, int *timed_out)
{
    pid_t w = waitpid(pr->pid, status, WNOHANG);
    if (w == pr->pid || (w < 0 && errno == ECHILD)) {
        *timed_out = 0;
        return 1;
    }
    if (cpu_time_s(pr->pid) >= st->timeout_s)
        *timed_out = TIMED_OUT_CPU;
    else if (now_s() >= pr->deadline)
        *timed_out = TIMED_OUT_WALL;
    else
        return 0;
    kill(-pr->pid, SIGKILL);
    kill(pr->pid, SIGKILL);
    while (waitpid(pr->pid, status, 0) < 0 && errno == EINTR)
        ;
    return 1;
}

static void job_failed(const struct xfoil_job *j, const char *why, struct err *e)
{
    err_set(e, "xfoil: %s at Re %g, Mach %g: %s", j->name ? j->name : "airfoil", j->re, j->mach,
            why);
}

/* The end of a job's run: 0 if it is done (its polar made, or failed[t]
 * and fails[t] set), 1 if it is to run again with relaxed settings. */
static int job_outcome(const struct settings *st, struct xfoil_job *j, int attempt, int rc,
                       const char *why, int t, int *failed, struct err *fails)
{
    if (rc == 0) return 0;
    if (attempt == 1) {
        j->retried = 1;
        snprintf(j->first_why, sizeof j->first_why, "%.511s", why);
        return 1;
    }
    char both[sizeof fails->msg], relaxed[80];
    snprintf(relaxed, sizeof relaxed, "retried with relaxed settings (ITER %d, steps of %g deg)",
             RETRY_ITER * st->iter, st->astep / RETRY_SUBSTEPS);
    if (strcmp(why, j->first_why) == 0)
        snprintf(both, sizeof both, "%.800s (twice: %s)", why, relaxed);
    else
        snprintf(both, sizeof both, "%.450s; %s: %.450s", j->first_why, relaxed, why);
    job_failed(j, both, &fails[t]);
    failed[t] = 1;
    return 0;
}

/* Runs the jobs pend[0..npend) (those not in the cache) with at most
 * st->jobs processes at once, each failed run once more with relaxed
 * settings (queued behind the others); failed[t] and fails[t] get the
 * outcome of pend[t]. */
static int run_pool(const struct settings *st, struct xfoil_job *jobs, const int *pend, int npend,
                    int *runs, int *failed, struct err *fails)
{
    char **env = child_env(st->shim);
    struct proc *pr = err_xrealloc(NULL, (size_t)st->jobs * sizeof *pr);
    /* the runs to start: (index in pend, attempt), first runs then retries */
    int *queue = err_xrealloc(NULL, (size_t)(2 * npend) * sizeof *queue);
    int nqueue = npend, nrun = 0, next = 0, nfail = 0;
    for (int t = 0; t < npend; t++)
        queue[t] = t;
    while (next < nqueue || nrun > 0) {
        while (nrun < st->jobs && next < nqueue) {
            int t = queue[next] % npend, attempt = queue[next] < npend ? 1 : 2;
            struct xfoil_job *j = &jobs[pend[t]];
            struct err e;
            pr[nrun].job = t;
            if (start_job(st, j, attempt, env, &pr[nrun], &e) == 0) {
                nrun++;
                ++*runs;
            } else {
                job_failed(j, e.msg, &fails[t]);
                failed[t] = 1;
            }
            next++;
        }
        int ended = 0;
        for (int k = 0; k < nrun; k++) {
            int status = 0, timed_out = 0;
            if (!reap(st, &pr[k], &status, &timed_out)) continue;
            int t = pr[k].job;
            struct xfoil_job *j = &jobs[pend[t]];
            struct err e;
            int rc = finish_job(st, j, &pr[k], status, timed_out, &e);
            if (job_outcome(st, j, pr[k].attempt, rc, e.msg, t, failed, fails))
                queue[nqueue++] = npend + t;
            pr[k--] = pr[--nrun];
            ended = 1;
        }
        if (!ended && nrun > 0)
            nanosleep(&(struct timespec){0, 5000000}, NULL); /* XFOIL takes ~0.5 s a job */
    }
    for (int t = 0; t < npend; t++)
        nfail += failed[t];
    free(queue);
    free(pr);
    free_env(env);
    return nfail;
}

static int check_job(const struct xfoil_job *j, struct err *e)
{
    char why[120] = "";
    if (!(j->n >= 5 && j->n <= MAX_COORDS) || !j->x || !j->y)
        snprintf(why, sizeof why, "%d coordinates (5 .. %d needed)", j->n, MAX_COORDS);
    else if (!(j->re > 0) || !isfinite(j->re) || !(j->mach >= 0 && j->mach < 1))
        snprintf(why, sizeof why, "Re must be positive and Mach in [0, 1)");
    for (int i = 0; !*why && i < j->n; i++)
        if (!isfinite(j->x[i]) || !isfinite(j->y[i]))
            snprintf(why, sizeof why, "coordinate %d is not finite", i);
    if (*why) job_failed(j, why, e);
    return *why ? -1 : 0;
}

static int prepare(const struct xfoil_opts *o, struct settings *st, struct err *e)
{
    memset(st, 0, sizeof *st);
    if (resolve_numbers(o, st, e)) return -1;
    if (o->cache_dir) {
        if (snprintf(st->cache, sizeof st->cache, "%s", o->cache_dir) >= (int)sizeof st->cache)
            return err_set(e, "xfoil: cache directory name too long");
    } else if (default_cache(st->cache, sizeof st->cache, e)) {
        return -1;
    }
    return mkdir_p(st->cache, e);
}

/* XFOIL and its shim are looked for only when a job is not in the cache. */
static int prepare_exe(const struct xfoil_opts *o, struct settings *st, struct err *e)
{
    if (find_exe(o->exe ? o->exe : "xfoil", st->exe, e)) return -1;
    if (!o->shim) return default_shim(st->shim, e);
    if (!realpath(o->shim, st->shim) || access(st->shim, R_OK) != 0)
        return err_set(e, "xfoil: the FP-trap shim %s: %s", o->shim, strerror(errno));
    return 0;
}

int xfoil_run(const struct xfoil_opts *o, struct xfoil_job *jobs, int njobs, int *xfoil_runs,
              struct err *e)
{
    static const struct xfoil_opts none;
    struct settings st;
    *xfoil_runs = 0;
    if (prepare(o ? o : &none, &st, e)) return -1;
    for (int i = 0; i < njobs; i++) {
        jobs[i].polar = (struct polar){0};
        jobs[i].cache_hit = jobs[i].failed_points = jobs[i].failed = jobs[i].retried = 0;
        jobs[i].why[0] = jobs[i].first_why[0] = 0;
        if (check_job(&jobs[i], e)) return -1;
    }
    int *pend = err_xrealloc(NULL, (size_t)(njobs > 0 ? njobs : 1) * sizeof *pend), npend = 0;
    for (int i = 0; i < njobs; i++) {
        char path[PATH_MAX + 128];
        xfoil_cache_path(&st, &jobs[i], path, sizeof path);
        if ((jobs[i].cache_hit = xfoil_cache_read(path, &jobs[i])))
            jobs[i].failed_points = xfoil_sweep_points(&st) - jobs[i].polar.n;
        else
            pend[npend++] = i;
    }
    int rc = 0;
    if (npend > 0 && (rc = prepare_exe(o ? o : &none, &st, e)) == 0) {
        struct err *fails = err_xrealloc(NULL, (size_t)npend * sizeof *fails);
        int *failed = err_xrealloc(NULL, (size_t)npend * sizeof *failed);
        memset(failed, 0, (size_t)npend * sizeof *failed);
        int nfail = run_pool(&st, jobs, pend, npend, xfoil_runs, failed, fails);
        if (o && o->keep_going) {
            for (int t = 0; t < npend; t++)
                if (failed[t]) {
                    jobs[pend[t]].failed = 1;
                    snprintf(jobs[pend[t]].why, sizeof jobs[pend[t]].why, "%.511s", fails[t].msg);
                    polar_free(&jobs[pend[t]].polar);
                }
            nfail = 0;
        }
        for (int t = 0; t < npend && nfail > 0; t++) /* the first in the caller's order */
            if (failed[t]) {
                rc = nfail > 1 ? err_set(e, "%s (and %d more jobs failed)", fails[t].msg, nfail - 1)
                               : err_set(e, "%s", fails[t].msg);
                break;
            }
        free(failed);
        free(fails);
    }
    free(pend);
    if (rc)
        for (int i = 0; i < njobs; i++)
            polar_free(&jobs[i].polar);
    return rc;
}
