/* polar: airfoil polars, their Viterna-Corrigan extension to +-180 deg and
 * their interpolation in (Re, alpha) (PHYSICS.md §3.4-3.5). */
#ifndef BEMT_POLAR_H
#define BEMT_POLAR_H

#include "err.h"

struct polar {        /* one airfoil at one Reynolds number */
    double re, mach;
    int n;            /* points, alpha increasing */
    double *alpha_rad, *cl, *cd;
};

struct polar_set {    /* one airfoil at several Reynolds numbers */
    char name[128];   /* the airfoil (NACA designation or file name) */
    int n;            /* polars, re increasing */
    struct polar *p;
};

/* Reads a polar/1 table (plain CSV or ECSV: re, alpha_deg, cl, cd, optional
 * cm, mach) into a set: rows grouped by re, sorted by alpha; at least 5
 * points per Re.  Errors name the file and line. */
int polar_read(const char *path, struct polar_set *s, struct err *e);

/* Writes a set as a polar/1 ECSV table (the cache format). */
int polar_write(const char *path, const struct polar_set *s, struct err *e);

/* Extends p in place to [-180, 180] deg by Viterna-Corrigan (aspect ratio
 * ar = R / c(0.75 R)) with the AirfoilPrep branches beyond 90 deg; keeps
 * the table points. */
int polar_extend(struct polar *p, double ar, struct err *e);

/* cl, cd at (re, alpha): linear in alpha within a polar (alpha wrapped to
 * [-pi, pi]), linear in log Re between polars, clamped to the first and
 * last Re.  The polars must be extended. */
void polar_eval(const struct polar_set *s, double re, double alpha_rad, double *cl, double *cd);

void polar_set_free(struct polar_set *s);

#endif
