#include "airtab.h"

#include <math.h>
#include <stdlib.h>

int airtab_make(const struct polar_set *s, double step_deg, struct airtab *t, struct err *e)
{
    if (s->n < 1) return err_set(e, "%s: no polars", s->name);
    double h = (step_deg > 0 ? step_deg : 0.25) * M_PI / 180;
    t->nre = s->n;
    t->na = (int)ceil(2 * M_PI / h) + 1;
    t->da = 2 * M_PI / (t->na - 1);
    t->a0 = -M_PI;
    t->logre = malloc(sizeof(double) * t->nre);
    t->cl = malloc(sizeof(double) * t->nre * t->na);
    t->cd = malloc(sizeof(double) * t->nre * t->na);
    if (!t->logre || !t->cl || !t->cd) return err_set(e, "out of memory");
    for (int q = 0; q < t->nre; q++) {
        t->logre[q] = log(s->p[q].re);
        /* one polar at a time: polar_eval of a set holding only it */
        struct polar_set one = *s;
        one.n = 1;
        one.p = &s->p[q];
        for (int i = 0; i < t->na; i++)
            polar_eval(&one, s->p[q].re, t->a0 + i * t->da, &t->cl[q * t->na + i],
                       &t->cd[q * t->na + i]);
    }
    return 0;
}

void airtab_free(struct airtab *t)
{
    free(t->logre), free(t->cl), free(t->cd);
    t->logre = t->cl = t->cd = NULL;
}

void airtab_eval(const void *ctx, double alpha, double re, double mach, double *cl, double *cd)
{
    (void)mach;
    const struct airtab *t = ctx;
    /* alpha into [-pi, pi]: remainder() is exact for any finite alpha, where
     * alpha - 2 pi floor(...) loses every digit at 1e300; the index is
     * clamped as well, so that no angle (nan, inf) reads outside the table */
    if (alpha < -M_PI || alpha >= M_PI) alpha = remainder(alpha, 2 * M_PI);
    double x = (alpha - t->a0) / t->da;
    if (!(x >= 0)) x = 0;
    if (x > t->na - 1) x = t->na - 1;
    int i = (int)x;
    if (i > t->na - 2) i = t->na - 2;
    double fa = x - i;
    int q = 0;
    double fr = 0;
    if (t->nre > 1) {
        double lr = log(re);
        if (lr <= t->logre[0]) {
            q = 0, fr = 0;
        } else if (lr >= t->logre[t->nre - 1]) {
            q = t->nre - 2, fr = 1;
        } else {
            while (q + 2 < t->nre && t->logre[q + 1] < lr)
                q++;
            fr = (lr - t->logre[q]) / (t->logre[q + 1] - t->logre[q]);
        }
    }
    const double *l0 = t->cl + q * t->na + i, *d0 = t->cd + q * t->na + i;
    double c0 = l0[0] + fa * (l0[1] - l0[0]), e0 = d0[0] + fa * (d0[1] - d0[0]);
    if (t->nre == 1 || fr == 0) {
        *cl = c0, *cd = e0;
        return;
    }
    const double *l1 = l0 + t->na, *d1 = d0 + t->na;
    double c1 = l1[0] + fa * (l1[1] - l1[0]), e1 = d1[0] + fa * (d1[1] - d1[0]);
    *cl = c0 + fr * (c1 - c0);
    *cd = e0 + fr * (e1 - e0);
}
