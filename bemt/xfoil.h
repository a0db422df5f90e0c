/* xfoil: polars from XFOIL (Debian xfoil 6.99) in batch, cached on disk
 * (PHYSICS.md §3.4). */
#ifndef BEMT_XFOIL_H
#define BEMT_XFOIL_H

#include "err.h"
#include "polar.h"

struct xfoil_opts {
    const char *exe;        /* "xfoil" (on PATH) if NULL */
    const char *shim;       /* the LD_PRELOAD library that turns XFOIL's FP traps off;
                               NULL: xfoil_nofpe.so in ../lib/vtolnoise/ from the running
                               program's folder (build/bin, PREFIX/bin), else in
                               ../../lib/vtolnoise/ (the unit tests in build/tests/bemt) */
    const char *cache_dir;  /* cache of polar/1 tables (created if absent); NULL:
                               $XDG_CACHE_HOME/vtolnoise/polars or
                               ~/.cache/vtolnoise/polars */
    double ncrit;           /* 9 if 0 */
    int iter;               /* 100 if 0 */
    double timeout_s;       /* per XFOIL process, 60 if 0 */
    int jobs;               /* XFOIL processes at once; 0: the number of cores */
    double alpha_min_deg, alpha_max_deg, alpha_step_deg; /* -16, 16, 2 if all 0 */
    int keep_going;         /* 1: a failed job is marked (failed, why), the call succeeds */
};

struct xfoil_job {          /* one airfoil at one Re and Mach */
    const char *name;       /* for the cache key and messages */
    int n;
    const double *x, *y;    /* normalised coordinates, XFOIL order */
    double re, mach;
    /* results */
    struct polar polar;     /* table points only (not extended) */
    int cache_hit;          /* 1: read from the cache, XFOIL not run */
    int failed_points;      /* alphas XFOIL did not converge at */
    int failed;             /* keep_going: 1 if this job failed, why says how */
    char why[256];
};

/* Runs every job (from the cache where it can, else XFOIL, up to jobs
 * processes in parallel) and fills their polars.  A job whose XFOIL fails
 * (exit, timeout, NaN, fewer than 5 converged points, CL not increasing
 * through the linear range |alpha| <= max(5 deg, step)) fails the call with
 * a message naming the airfoil and Re; the other jobs still run (and are
 * cached), but on failure no job holds a polar.  XFOIL and the shim are
 * looked for only if some job is not in the cache.  A cache file is named
 * <name>.re<Re>.<key>.ecsv, key = 64-bit FNV-1a of the script version, the
 * coordinates' bits, Re, Mach, Ncrit, iter and the sweep; it is written
 * through a temporary file and a rename.  failed_points counts the sweep's
 * alphas missing from the polar.  *xfoil_runs counts the XFOIL processes
 * started.  Each process runs in its own mkdtemp directory under $TMPDIR
 * (or /tmp), removed afterwards, and is killed (its process group) after
 * timeout_s; a file-size limit of 16 MB stops one sooner that loops
 * printing NaN over a bad contour.  Free the polars with polar_free. */
int xfoil_run(const struct xfoil_opts *o, struct xfoil_job *jobs, int njobs, int *xfoil_runs,
              struct err *e);

#endif
