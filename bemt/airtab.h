/* airtab: a polar set resampled for speed: every polar on one uniform
 * alpha grid over [-180, 180] deg, so that a look-up is arithmetic (no
 * search), linear in alpha and in log Re like polar_eval. */
#ifndef BEMT_AIRTAB_H
#define BEMT_AIRTAB_H

#include "err.h"
#include "polar.h"

struct airtab {
    int nre, na;     /* Reynolds numbers, alpha points */
    double *logre;   /* nre, increasing */
    double a0, da;   /* alpha grid: a0 + i da, i = 0..na-1, rad */
    double *cl, *cd; /* nre x na */
};

/* Samples the (extended) set at step_deg (0.25 if 0). */
int airtab_make(const struct polar_set *s, double step_deg, struct airtab *t, struct err *e);
void airtab_free(struct airtab *t);

/* An airfoil_fn (element.h) with ctx = a struct airtab. */
void airtab_eval(const void *ctx, double alpha_rad, double re, double mach, double *cl, double *cd);

#endif
