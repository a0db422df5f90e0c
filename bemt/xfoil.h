/* xfoil: polars from XFOIL (Debian xfoil 6.99) in batch, cached on disk
 * (docs/physics.md §3.4). */
#ifndef BEMT_XFOIL_H
#define BEMT_XFOIL_H

#include "err.h"
#include "polar.h"

struct xfoil_opts {
    const char *exe;       /* "xfoil" (on PATH) if NULL */
    const char *shim;      /* the LD_PRELOAD library that turns XFOIL's FP traps off;
                              NULL: xfoil_nofpe.so in ../lib/vtolnoise/ from the running
                              program's folder (build/bin, PREFIX/bin), else in
                              ../../lib/vtolnoise/ (the unit tests in build/tests/bemt) */
    const char *cache_dir; /* cache of polar/1 tables (created if absent); NULL:
                              $XDG_CACHE_HOME/vtolnoise/polars or
                              ~/.cache/vtolnoise/polars */
    double ncrit;          /* 9 if 0 */
    int iter;              /* 100 if 0 */
    double timeout_s;      /* CPU seconds per XFOIL run, 60 if 0; a run that sleeps is
                              killed after 20 times that of wall-clock time */
    int jobs;              /* XFOIL processes at once; 0: the number of cores */
    double alpha_min_deg, alpha_max_deg, alpha_step_deg; /* -16, 16, 2 if all 0 */
    int keep_going; /* 1: a failed job is marked (failed, why), the call succeeds */
};

struct xfoil_job {    /* one airfoil at one Re and Mach */
    const char *name; /* for the cache key and messages */
    int n;
    const double *x, *y; /* normalised coordinates, XFOIL order */
    double re, mach;
    /* results */
    struct polar polar; /* table points only (not extended) */
    int cache_hit;      /* 1: read from the cache, XFOIL not run */
    int failed_points;  /* alphas XFOIL did not converge at */
    int failed;         /* keep_going: 1 if this job failed, why says how */
    char why[512];
    int retried; /* 1: the first run failed (first_why says how) and XFOIL ran
                    again with relaxed settings */
    char first_why[512];
};

/* Runs every job (from the cache where it can, else XFOIL, up to jobs
 * processes in parallel) and fills their polars.  A run fails on its exit
 * status, a signal, the time limit, NaN, fewer than 5 converged points, or
 * CL not increasing through the linear range |alpha| <= max(5 deg, step);
 * a failed run is retried once with relaxed settings (twice the iterations,
 * the sweep in half steps, the polar kept at the sweep's alphas).  A job
 * whose retry fails too fails the call with a message naming the airfoil
 * and Re and both reasons; the other jobs still run (and are cached), but
 * on failure no job holds a polar.  The time limit counts the CPU time of
 * the process (polled from /proc, and RLIMIT_CPU for it and every process
 * it starts), so that it does not depend on the machine's load; only a
 * process that sleeps meets the wall-clock backstop of 20 times the limit.
 * XFOIL and the shim are looked for only if some job is not in the cache.
 * A cache file is named <name>.re<Re>.<key>.ecsv, key = 64-bit FNV-1a of
 * the script version, the coordinates' bits, Re, Mach, Ncrit, iter and the
 * sweep; it is written through a temporary file and a rename, and only for
 * a polar that was computed.  failed_points counts the sweep's alphas
 * missing from the polar.  *xfoil_runs counts the XFOIL processes started,
 * retries included.  Each process runs in its own mkdtemp directory under
 * $TMPDIR (or /tmp), removed afterwards, in its own process group (killed
 * whole); a file-size limit of 16 MB stops one sooner that loops printing
 * NaN over a bad contour.  Free the polars with polar_free. */
int xfoil_run(const struct xfoil_opts *o, struct xfoil_job *jobs, int njobs, int *xfoil_runs,
              struct err *e);

#endif
