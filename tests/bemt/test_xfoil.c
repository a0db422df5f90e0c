/* xfoil: NACA 4412 against XFOIL's own values (docs/physics.md §3.8), two jobs
 * in parallel, the disk cache, the failures (garbage contour, CPU-time
 * limit, missing program), and the retry with relaxed settings on the real
 * XFOIL.  Uses a private cache under $TMPDIR; the shim is found
 * the default way (../../lib/vtolnoise from build/tests/bemt). */
#include "check.h"
#include "naca.h"
#include "xfoil.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define DEG (M_PI / 180)
enum { NPTS = 161 };

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* files in dir; *tmp counts those that are not finished .ecsv tables */
static int count_files(const char *dir, int *tmp)
{
    DIR *d = opendir(dir);
    int n = 0;
    *tmp = 0;
    if (!d) return -1;
    const struct dirent *de;
    while ((de = readdir(d)))
        if (de->d_name[0] != '.') {
            n++;
            size_t len = strlen(de->d_name);
            *tmp += len < 5 || strcmp(de->d_name + len - 5, ".ecsv") != 0;
        }
    closedir(d);
    return n;
}

static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        const struct dirent *de;
        char p[1024];
        while ((de = readdir(d)))
            if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) {
                snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
                unlink(p);
            }
        closedir(d);
    }
    rmdir(dir);
}

static double cl_at(const struct polar *p, double a_deg)
{
    for (int i = 0; i < p->n; i++)
        if (fabs(p->alpha_rad[i] - a_deg * DEG) < 1e-9) return p->cl[i];
    return NAN;
}

static int same_polar(const struct polar *a, const struct polar *b)
{
    if (a->n != b->n || a->re != b->re || a->mach != b->mach) return 0;
    for (int i = 0; i < a->n; i++)
        if (a->cl[i] != b->cl[i] || a->cd[i] != b->cd[i] ||
            fabs(a->alpha_rad[i] - b->alpha_rad[i]) > 1e-15)
            return 0;
    return 1;
}

static struct xfoil_job job(const char *name, const double *x, const double *y, int n, double re)
{
    struct xfoil_job j = {0};
    j.name = name;
    j.n = n;
    j.x = x;
    j.y = y;
    j.re = re;
    return j;
}

static void test_naca4412(const char *cache, const double *x, const double *y, struct polar *keep)
{
    struct xfoil_opts o = {0};
    o.cache_dir = cache;
    struct xfoil_job j[2] = {job("NACA 4412", x, y, NPTS, 1e5), job("NACA 4412", x, y, NPTS, 1e6)};
    struct err e;
    int runs = -1;
    double t0 = now_s();
    int rc = xfoil_run(&o, j, 2, &runs, &e);
    double t1 = now_s();
    CHECK(rc == 0, rc ? e.msg : "NACA 4412 at Re 1e5 and 1e6 in one call");
    if (rc) return;
    printf("# first call: %d XFOIL runs in %.2f s (parallel)\n", runs, t1 - t0);
    CHECK(runs == 2 && !j[0].cache_hit && !j[1].cache_hit, "two XFOIL processes, no cache hit");
    /* docs/physics.md §3.8: XFOIL's own NACA 4412 (open trailing edge, thickness
     * added vertically); ours closes the TE and offsets normal to the camber
     * line, which costs 4-8 % of CL.  XFOIL's 4412 with its TE closed (GDES,
     * TGAP 0 0.8; measured with Debian's 6.99, same script) is nearer. */
    static const double ref0[2] = {0.4377, 0.4739}, ref10[2] = {1.3736, 1.4356};
    static const double tgap0[2] = {0.4315, 0.4472}, tgap10[2] = {1.3171, 1.3278};
    for (int k = 0; k < 2; k++) {
        double c0 = cl_at(&j[k].polar, 0), c10 = cl_at(&j[k].polar, 10);
        printf("# Re %g: %d points, %d failed; CL(0) %.4f (XFOIL's NACA 4412: %.4f, closed TE "
               "%.4f), CL(10) %.4f (%.4f, %.4f)\n",
               j[k].re, j[k].polar.n, j[k].failed_points, c0, ref0[k], tgap0[k], c10, ref10[k],
               tgap10[k]);
        char what[120];
        snprintf(what, sizeof what, "Re %g: CL(0) = %.4f within 0.4 .. 0.5", j[k].re, c0);
        CHECK(c0 >= 0.4 && c0 <= 0.5, what);
        snprintf(what, sizeof what, "Re %g: CL(0) within 10%% of %.4f", j[k].re, ref0[k]);
        CHECK(fabs(c0 / ref0[k] - 1) < 0.10, what);
        snprintf(what, sizeof what, "Re %g: CL(10) = %.4f within 10%% of %.4f", j[k].re, c10,
                 ref10[k]);
        CHECK(fabs(c10 / ref10[k] - 1) < 0.10, what);
        snprintf(what, sizeof what, "Re %g: CL(0), CL(10) within 7%% of XFOIL's closed-TE 4412",
                 j[k].re);
        CHECK(fabs(c0 / tgap0[k] - 1) < 0.07 && fabs(c10 / tgap10[k] - 1) < 0.07, what);
        int inc = 1;
        for (int i = 1; i < j[k].polar.n; i++)
            inc &= j[k].polar.alpha_rad[i] > j[k].polar.alpha_rad[i - 1];
        CHECK(inc && j[k].polar.n >= 12 && j[k].polar.n + j[k].failed_points == 17,
              "sorted, at least 12 of the 17 alphas, failed points counted");
    }
    int tmp, nfiles = count_files(cache, &tmp);
    CHECK(nfiles == 2 && tmp == 0, "two cache files, no temporary left");

    struct xfoil_job k[2] = {job("NACA 4412", x, y, NPTS, 1e5), job("NACA 4412", x, y, NPTS, 1e6)};
    t0 = now_s();
    rc = xfoil_run(&o, k, 2, &runs, &e);
    t1 = now_s();
    CHECK(rc == 0 && runs == 0 && k[0].cache_hit && k[1].cache_hit,
          "second call: zero XFOIL runs, both from the cache");
    printf("# second call: %d XFOIL runs in %.4f s\n", runs, t1 - t0);
    CHECK(rc == 0 && same_polar(&j[0].polar, &k[0].polar) && same_polar(&j[1].polar, &k[1].polar),
          "cached polars identical to the computed ones");
    CHECK(rc == 0 && k[0].failed_points == j[0].failed_points &&
              k[1].failed_points == j[1].failed_points,
          "failed points the same from the cache");
    for (int i = 0; i < 2; i++)
        polar_free(&k[i].polar);

    /* a cached job needs no XFOIL at all */
    o.exe = "/nonexistent/xfoil";
    rc = xfoil_run(&o, k, 1, &runs, &e);
    CHECK(rc == 0 && runs == 0 && k[0].cache_hit && same_polar(&k[0].polar, &j[0].polar),
          "from the cache even with no XFOIL program");
    polar_free(&k[0].polar);
    /* a new Re does */
    k[0] = job("NACA 4412", x, y, NPTS, 3e5);
    rc = xfoil_run(&o, k, 1, &runs, &e);
    CHECK(rc < 0 && runs == 0 && strstr(e.msg, "/nonexistent/xfoil"),
          "a missing XFOIL program: clear error");
    printf("# %s\n", e.msg);
    o.exe = NULL;
    o.shim = "/nonexistent/shim.so";
    rc = xfoil_run(&o, k, 1, &runs, &e);
    CHECK(rc < 0 && runs == 0 && strstr(e.msg, "/nonexistent/shim.so"), "a missing shim: error");
    printf("# %s\n", e.msg);
    o.shim = NULL;
    /* a CPU-time limit shorter than any XFOIL run: killed, retried once
     * (the relaxed settings need more time, not less), killed again */
    o.timeout_s = 0.05;
    t0 = now_s();
    rc = xfoil_run(&o, k, 1, &runs, &e);
    t1 = now_s();
    CHECK(rc < 0 && runs == 2 && strstr(e.msg, "timed out: 0.05 s of CPU time") &&
              strstr(e.msg, "NACA 4412") && strstr(e.msg, "Re 300000") && t1 - t0 < 2,
          "a CPU-time limit kills XFOIL, the retry too; the error names the airfoil and Re");
    CHECK(k[0].retried && strstr(k[0].first_why, "CPU time") &&
              strstr(e.msg, "retried with relaxed settings (ITER 200, steps of 1 deg)"),
          "the retry is recorded, and its reason");
    printf("# %s (%.2f s)\n", e.msg, t1 - t0);
    nfiles = count_files(cache, &tmp);
    CHECK(nfiles == 2 && tmp == 0 && k[0].polar.n == 0, "no cache file, no polar after failures");
    /* a copy of Re 1e5's, for the retry */
    polar_alloc(keep, j[0].polar.n);
    keep->re = j[0].polar.re;
    memcpy(keep->alpha_rad, j[0].polar.alpha_rad, sizeof(double) * (size_t)keep->n);
    memcpy(keep->cl, j[0].polar.cl, sizeof(double) * (size_t)keep->n);
    for (int i = 0; i < 2; i++) {
        rc = polar_extend(&j[i].polar, 10, &e);
        CHECK(rc == 0 && j[i].polar.alpha_rad[0] == -M_PI &&
                  j[i].polar.alpha_rad[j[i].polar.n - 1] == M_PI,
              rc ? e.msg : "XFOIL's polar extends to +-180 deg");
        polar_free(&j[i].polar);
    }
}

/* The retry's script with the real XFOIL: a wrapper that fails every run
 * at the normal ITER 100 and runs XFOIL on the retry's (ITER 200, half
 * steps).  The polar keeps the sweep's alphas and is close to a clean one. */
static void test_retry(const char *cache, const char *tmp, const double *x, const double *y,
                       const struct polar *clean)
{
    char exe[600];
    snprintf(exe, sizeof exe, "%s/test_xfoil.%ld.wrap", tmp, (long)getpid());
    FILE *fp = fopen(exe, "w");
    if (!fp) {
        CHECK(0, "cannot write the wrapper");
        return;
    }
    fprintf(fp, "#!/bin/sh\ntee s.copy > /dev/null\n"
                "if grep -qx 'ITER 100' s.copy; then echo flaky; exit 1; fi\n"
                "exec /usr/bin/xfoil < s.copy\n");
    fclose(fp);
    chmod(exe, 0755);
    struct xfoil_opts o = {0};
    o.cache_dir = cache;
    o.exe = exe;
    struct xfoil_job j = job("NACA 4412", x, y, NPTS, 1e5);
    j.mach = 0.01; /* not the clean job's cache file */
    struct err e;
    int runs = -1;
    int rc = xfoil_run(&o, &j, 1, &runs, &e);
    CHECK(rc == 0 && runs == 2 && j.retried && strstr(j.first_why, "exit status 1 (log: flaky)"),
          rc ? e.msg : "a run that fails at ITER 100: retried, and the retry succeeds");
    if (rc == 0) {
        int on_grid = 1, compared = 0;
        double dmax = 0, dstall = 0; /* |CL - clean CL| from -6 deg up, and below */
        for (int i = 0; i < j.polar.n; i++) {
            double a = j.polar.alpha_rad[i] / DEG, d = fabs(j.polar.cl[i] - cl_at(clean, a));
            on_grid &= fabs(a / 2 - round(a / 2)) < 1e-9;
            if (!isfinite(d)) continue;
            if (a >= -6)
                dmax = fmax(dmax, d), compared++;
            else
                dstall = fmax(dstall, d);
        }
        printf("# retry: %d points (clean run %d), %d failed; CL off the clean run's by %.4f at "
               "most from -6 deg up (%d points), %.4f in the negative stall (separated: the "
               "path matters)\n",
               j.polar.n, clean->n, j.failed_points, dmax, compared, dstall);
        CHECK(on_grid && j.polar.n + j.failed_points == 17 && j.polar.n >= 12,
              "the retry's polar holds the sweep's alphas only (its half steps dropped)");
        CHECK(compared >= 8 && dmax < 0.005,
              "the retry's CL within 0.005 of the clean run's from -6 deg to the positive stall "
              "(Mach 0.01 against 0)");
    }
    polar_free(&j.polar);
    unlink(exe);
}

static void test_garbage(const char *cache)
{
    /* a self-intersecting zigzag: the "upper" and "lower" surfaces cross
     * each other ten times */
    enum { N = 81 };
    double x[N], y[N];
    for (int i = 0; i < N; i++) {
        double s = (double)i / (N - 1);
        x[i] = fabs(1 - 2 * s);
        y[i] = (i % 2 ? 0.08 : -0.08) * (s < 0.5 ? 1 : -1) * sin(M_PI * x[i] * 5 + 0.3);
    }
    x[0] = x[N - 1] = 1, y[0] = y[N - 1] = 0;
    struct xfoil_opts o = {0};
    o.cache_dir = cache;
    o.timeout_s = 10;
    struct xfoil_job j[2] = {job("zigzag", x, y, N, 2e5), job("zigzag", x, y, N, 4e5)};
    struct err e;
    int runs = -1;
    double t0 = now_s();
    int rc = xfoil_run(&o, j, 2, &runs, &e);
    double t1 = now_s();
    CHECK(rc < 0 && strstr(e.msg, "zigzag") && strstr(e.msg, "Re 200000"),
          "a garbage contour: an error naming the airfoil and Re");
    printf("# %s (%.2f s, %d runs)\n", e.msg, t1 - t0, runs);
    CHECK(t1 - t0 < 24, "within the time limit of a run and its retry");
    CHECK(j[0].polar.n == 0 && j[1].polar.n == 0, "no polar held after the failure");
    int tmp, nfiles = count_files(cache, &tmp);
    CHECK(tmp == 0, "no half-written cache file");
    printf("# cache holds %d files\n", nfiles);
}

int main(void)
{
    if (access("/usr/bin/xfoil", X_OK) != 0) {
        printf("# skip: /usr/bin/xfoil is not installed\nok - xfoil tests skipped\n");
        return check_done();
    }
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char cache[512];
    snprintf(cache, sizeof cache, "%s/test_xfoil.%ld.cache", tmp, (long)getpid());
    double x[NPTS], y[NPTS];
    struct err e;
    CHECK(naca4_coords("4412", NPTS, x, y, &e) == 0, "NACA 4412 coordinates");
    double t0 = now_s();
    struct polar clean = {0};
    test_naca4412(cache, x, y, &clean);
    test_retry(cache, tmp, x, y, &clean);
    polar_free(&clean);
    test_garbage(cache);
    remove_tree(cache);
    printf("# total %.2f s\n", now_s() - t0);
    return check_done();
}
