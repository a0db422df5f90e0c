/* xfoil: polars from XFOIL (Debian xfoil 6.99) in batch, cached on disk
 * (PHYSICS.md §3.4). */
#ifndef BEMT_XFOIL_H
#define BEMT_XFOIL_H

#include "err.h"
#include "polar.h"

struct xfoil_opts {
    const char *exe;        /* "xfoil" (on PATH) if NULL */
    const char *shim;       /* the LD_PRELOAD library that turns XFOIL's FP traps off;
                               NULL: next to the running program (../lib/vtolnoise/) */
    const char *cache_dir;  /* cache of polar/1 tables; NULL: $XDG_CACHE_HOME/vtolnoise or
                               ~/.cache/vtolnoise */
    double ncrit;           /* 9 if 0 */
    int iter;               /* 100 if 0 */
    double timeout_s;       /* per XFOIL process, 60 if 0 */
    int jobs;               /* XFOIL processes at once; 0: the number of cores */
    double alpha_min_deg, alpha_max_deg, alpha_step_deg; /* -16, 16, 2 if all 0 */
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
};

/* Runs every job (from the cache where it can, else XFOIL, up to jobs
 * processes in parallel) and fills their polars.  A job whose XFOIL fails
 * (exit, timeout, NaN, fewer than 5 converged points, CL not increasing
 * through the linear range) fails the call with a message naming the
 * airfoil and Re.  *xfoil_runs counts the XFOIL processes started. */
int xfoil_run(const struct xfoil_opts *o, struct xfoil_job *jobs, int njobs, int *xfoil_runs,
              struct err *e);

#endif
