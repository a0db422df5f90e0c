#include "rotor.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Reynolds numbers on a grid of 4 a decade, from 5e4 up, covering what the
 * stations of one shape see at speeds up to V_max. */
#define RE_PER_DECADE 4
#define V_MAX_MPS 45.0

static void re_range(const struct blade *b, int shape, double omega, double rho, double mu,
                     double *lo, double *hi)
{
    *lo = INFINITY, *hi = 0;
    for (int i = 0; i < b->n; i++) {
        const struct blade_station *s = &b->st[i];
        if (s->shape != shape) continue;
        double vr = omega * s->r_m, c = s->chord_m;
        *lo = fmin(*lo, rho * fmax(vr - V_MAX_MPS, 0.3 * vr) * c / mu);
        *hi = fmax(*hi, rho * hypot(vr + V_MAX_MPS, V_MAX_MPS) * c / mu);
    }
    *lo = fmax(*lo, 5e4);
    *hi = fmax(*hi, *lo);
}

int rotor_xfoil_jobs(const struct blade *b, double omega, double rho, double mu, double c_mps,
                     struct xfoil_job **jobs_out, int *first)
{
    int cap = 0, nj = 0;
    struct xfoil_job *jobs = NULL;
    for (int k = 0; k < b->nshape; k++) {
        double lo, hi;
        re_range(b, k, omega, rho, mu, &lo, &hi);
        first[k] = nj;
        int k0 = (int)floor(log10(lo) * RE_PER_DECADE), k1 = (int)ceil(log10(hi) * RE_PER_DECADE);
        for (int q = k0; q <= k1; q++) {
            if (nj == cap) jobs = err_xrealloc(jobs, sizeof *jobs * (cap = cap ? 2 * cap : 16));
            double re = pow(10, (double)q / RE_PER_DECADE);
            /* Karman-Tsien where the section's speed passes Mach 0.3 */
            double W = re * mu / (rho * b->chord75_m), M = W / c_mps;
            memset(&jobs[nj], 0, sizeof jobs[nj]);
            jobs[nj].name = b->shape[k].name;
            jobs[nj].n = b->shape[k].n;
            jobs[nj].x = b->shape[k].x;
            jobs[nj].y = b->shape[k].y;
            jobs[nj].re = re;
            jobs[nj].mach = M > 0.3 ? round(fmin(M, 0.7) * 100) / 100 : 0;
            nj++;
        }
    }
    first[b->nshape] = nj;
    *jobs_out = jobs;
    return nj;
}

void rotor_sets_from_jobs(const struct blade *b, struct xfoil_job *jobs, const int *first,
                          struct polar_set *sets)
{
    for (int k = 0; k < b->nshape; k++) {
        struct polar_set *s = &sets[k];
        snprintf(s->name, sizeof s->name, "%s", b->shape[k].name);
        s->p = err_xrealloc(NULL, sizeof *s->p * (size_t)(first[k + 1] - first[k] + 1));
        for (int q = first[k]; q < first[k + 1]; q++)
            if (!jobs[q].failed) s->p[s->n++] = jobs[q].polar;
    }
}

int rotor_nearest_shape(const struct blade *b, const struct polar_set *sets, int k)
{
    double rk = -1, best = INFINITY;
    int pick = -1;
    for (int i = 0; i < b->n; i++)
        if (b->st[i].shape == k && rk < 0) rk = b->st[i].r_m;
    for (int i = 0; i < b->n; i++)
        if (sets[b->st[i].shape].n && fabs(b->st[i].r_m - rk) < best)
            best = fabs(b->st[i].r_m - rk), pick = b->st[i].shape;
    return pick;
}

/* What XFOIL did: the retries (-v), and a polar it could not compute is an
 * error, for the results must not depend on which runs failed
 * (allow_substitute accepts that). */
static int check_xfoil(const struct xfoil_job *jobs, int nj, int allow_substitute, int *nfailed,
                       int *nretried, struct err *e)
{
    *nfailed = *nretried = 0;
    for (int q = 0; q < nj; q++) {
        *nretried += jobs[q].retried;
        *nfailed += jobs[q].failed;
        if (jobs[q].retried && !jobs[q].failed && err_is_verbose())
            err_warn("xfoil: %s at Re %g, Mach %g: %s; the retry with relaxed settings "
                     "succeeded",
                     jobs[q].name, jobs[q].re, jobs[q].mach, jobs[q].first_why);
    }
    if (*nfailed && !allow_substitute) {
        for (int q = 0; q < nj; q++)
            if (jobs[q].failed) err_print("%s", jobs[q].why);
        return err_set(e,
                       "XFOIL could not compute %d of %d polars (each retried once); "
                       "--allow-substitute takes the neighbours' instead",
                       *nfailed, nj);
    }
    return 0;
}

/* A shape XFOIL failed at every Re takes the polars of the shape at the
 * nearest station. */
static int substitute_shapes(const struct blade *b, struct polar_set *sets,
                             const struct xfoil_job *jobs, const int *first, struct err *e)
{
    for (int k = 0; k < b->nshape; k++) {
        if (sets[k].n) continue;
        int pick = rotor_nearest_shape(b, sets, k);
        if (pick < 0)
            return err_set(e, "XFOIL: no polar for any airfoil of the blade: %s",
                           jobs[first[k]].why);
        err_warn("%s: no XFOIL polar; using those of %s", b->shape[k].name, b->shape[pick].name);
        free(sets[k].p);
        polar_set_copy(&sets[k], &sets[pick]);
    }
    return 0;
}

static void say_xfoil(const struct blade *b, const struct xfoil_job *jobs, int nj, int runs,
                      int nfailed, int nretried)
{
    for (int q = 0; q < nj; q++)
        if (jobs[q].failed && err_is_verbose()) err_warn("%s", jobs[q].why);
    if (runs) err_warn("XFOIL ran %d times for %d polars (%d airfoils)", runs, nj, b->nshape);
    if (runs && err_is_verbose())
        err_warn("XFOIL: %d of %d runs failed and were retried with relaxed settings, %d of "
                 "those succeeded",
                 nretried, runs - nretried, nretried - nfailed);
    if (nfailed)
        err_warn("XFOIL failed for %d of %d polars, each retried once (-v names them); "
                 "--allow-substitute: those Reynolds numbers take their neighbours', a "
                 "shape without any takes the nearest shape's",
                 nfailed, nj);
}

struct polar_set *rotor_polars_xfoil(const struct blade *b, const struct xfoil_opts *xo,
                                     int allow_substitute, double omega, double rho, double mu,
                                     double c_mps, struct err *e)
{
    struct xfoil_job *jobs;
    int *first = err_xrealloc(NULL, sizeof *first * (size_t)(b->nshape + 1));
    int nj = rotor_xfoil_jobs(b, omega, rho, mu, c_mps, &jobs, first);
    int runs = 0, nfailed, nretried;
    struct polar_set *sets = NULL;
    if (xfoil_run(xo, jobs, nj, &runs, e) == 0 &&
        check_xfoil(jobs, nj, allow_substitute, &nfailed, &nretried, e) == 0) {
        sets = err_xrealloc(NULL, sizeof *sets * (size_t)b->nshape);
        memset(sets, 0, sizeof *sets * (size_t)b->nshape);
        rotor_sets_from_jobs(b, jobs, first, sets);
        say_xfoil(b, jobs, nj, runs, nfailed, nretried);
        if (substitute_shapes(b, sets, jobs, first, e)) {
            for (int k = 0; k < b->nshape; k++)
                polar_set_free(&sets[k]);
            free(sets);
            sets = NULL;
        }
    }
    free(jobs);
    free(first);
    return sets;
}

int rotor_aero_make(struct rotor_aero *ra, const struct blade *b, struct polar_set *sets,
                    double R_m, struct err *e)
{
    memset(ra, 0, sizeof *ra);
    ra->nshape = b->nshape;
    ra->sets = sets;
    double ar = R_m / b->chord75_m;
    for (int k = 0; k < b->nshape; k++)
        for (int q = 0; q < sets[k].n; q++)
            if (polar_extend(&sets[k].p[q], ar, e))
                return err_prefix(e, "polar of %s at Re %g", sets[k].name, sets[k].p[q].re);
    for (int k = 0; k < b->nshape; k++)
        if (airtab_make(&sets[k], 0, &ra->tabs[k], e)) return -1;
    for (int s = 0; s < b->n; s++)
        ra->stations[s] = (struct station){
            b->st[s].r_m, b->st[s].dr_m, b->st[s].chord_m,         b->st[s].twist_rad,
            b->st[s].tc,  airtab_eval,   &ra->tabs[b->st[s].shape]};
    return 0;
}

void rotor_aero_free(struct rotor_aero *ra)
{
    for (int k = 0; ra->sets && k < ra->nshape; k++) {
        airtab_free(&ra->tabs[k]);
        polar_set_free(&ra->sets[k]);
    }
    free(ra->sets);
    ra->sets = NULL;
}
