/* polar: airfoil polars, their Viterna-Corrigan extension to +-180 deg and
 * their interpolation in (Re, alpha) (docs/physics.md §3.4-3.5). */
#ifndef BEMT_POLAR_H
#define BEMT_POLAR_H

#include "err.h"

struct polar { /* one airfoil at one Reynolds number */
    double re, mach;
    int n; /* points, alpha increasing */
    double *alpha_rad, *cl, *cd;
};

struct polar_set {  /* one airfoil at several Reynolds numbers */
    char name[128]; /* the airfoil (NACA designation or file name) */
    int n;          /* polars, re increasing */
    struct polar *p;
};

/* Reads a polar/1 table (plain CSV or ECSV: re, alpha_deg, cl, cd, optional
 * cm (ignored), mach) into a set named after the file's base name: rows in
 * any order, grouped by re, sorted by alpha; at least 5 points per Re, no
 * repeated alpha, one mach per Re.  Errors name the file and line. */
int polar_read(const char *path, struct polar_set *s, struct err *e);

/* Writes a set as a polar/1 ECSV table (the cache format; re, alpha_deg,
 * cl, cd, mach, the name in meta.history) through a temporary file and a
 * rename, so that no reader sees half a table and a failure leaves none. */
int polar_write(const char *path, const struct polar_set *s, struct err *e);

/* Extends p in place to [-180, 180] deg by Viterna-Corrigan (aspect ratio
 * ar = R / c(0.75 R), CD_max = 1.11 + 0.018 ar, 2.01 above ar = 50, at least
 * the table's largest CD) with the AirfoilPrep branches beyond 90 deg,
 * tabulated 1 deg apart or closer.  The match points are the largest CL
 * (the last point if that is the largest) and the smallest CL left of it
 * (the first point if that is the smallest): the table points between them
 * are kept exactly, those beyond them (post-stall XFOIL points) are replaced
 * by the extension.  A table that already spans -180 .. 180 deg is left as
 * it is; one that reaches +-90 deg but not +-180 deg is an error, as is one
 * without a positive-alpha CL maximum (messages do not name the polar: the
 * caller adds the airfoil and Re). */
int polar_extend(struct polar *p, double ar, struct err *e);

/* cl, cd at (re, alpha): linear in alpha within a polar (alpha wrapped to
 * [-pi, pi]), linear in log Re between polars, clamped to the first and
 * last Re.  The polars must be extended. */
void polar_eval(const struct polar_set *s, double re, double alpha_rad, double *cl, double *cd);

/* Allocates p's three arrays for n points (n set, values not); polar_free
 * frees them (and sets n to 0); polar_set_free frees every polar of s. */
void polar_alloc(struct polar *p, int n);
void polar_free(struct polar *p);
void polar_set_free(struct polar_set *s);
/* dst gets its own copy of src's polars (dst's name is left as it is). */
void polar_set_copy(struct polar_set *dst, const struct polar_set *src);

#endif
