/* xfoil_int: what the parts of bemt's XFOIL driver share (xfoil.c runs the
 * processes; xfoil_files.c the cache and XFOIL's polar file). */
#ifndef BEMT_XFOIL_INT_H
#define BEMT_XFOIL_INT_H

#include "xfoil.h"

#include <limits.h>
#include <stddef.h>

struct settings {
    char exe[PATH_MAX], shim[PATH_MAX], cache[PATH_MAX];
    double ncrit, timeout_s, wall_s, amin, amax, astep;
    int iter, jobs;
};

/* A point of XFOIL's polar file. */
struct xfoil_point {
    double alpha_deg, cl, cd;
};

/* name with every character but letters, digits, - _ . made _ ("airfoil"
 * if empty), into out. */
void xfoil_sanitize(const char *name, char *out, size_t size);
/* The cache file of job j (its name, Re and a key of everything that makes
 * its polar), into out. */
void xfoil_cache_path(const struct settings *st, const struct xfoil_job *j, char *out, size_t size);
/* 1 with j->polar filled if the cache file at path holds j's polar. */
int xfoil_cache_read(const char *path, struct xfoil_job *j);
/* The points of the sweep, alpha up from 0 and down from -step. */
int xfoil_sweep_points(const struct settings *st);
/* The rows of XFOIL's polar file at path, malloc'd into *pts.  0, or -1. */
int xfoil_parse_pol(const char *path, struct xfoil_point **pts, int *npts, struct err *e);
/* j's polar from the points p (sorted in place) if they make one.  0, or -1. */
int xfoil_make_polar(const struct settings *st, struct xfoil_point *p, int n, struct xfoil_job *j,
                     struct err *e);

#endif
