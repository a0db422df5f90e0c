/* colloc_solution: the solution of a collocation (colloc.h) between its
 * points: its interpolants, the forward integration of its controls that
 * checks it, its resampling on a finer mesh and its largest defect. */
#include "colloc_nlp.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

static int interval_of(const struct colloc *c, double tau)
{
    int lo = 0, hi = c->N - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (c->tau[mid] <= tau)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

static void eval_in(const struct ocp *o, const struct colloc *c, int k, double t, double *x,
                    double *u)
{
    int nx = o->nx, nz = c->nz;
    double dt = c->tau[k + 1] - c->tau[k], h = c->tf * dt;
    double s = (t / c->tf - c->tau[k]) / dt;
    const double *za = c->z + 2 * k * nz, *zm = za + nz, *zb = zm + nz;
    if (x) {
        double fa[COLLOC_MAX_NZ], fb[COLLOC_MAX_NZ];
        o->f(o->ctx, za, za + nx, fa);
        o->f(o->ctx, zb, zb + nx, fb);
        double s2 = s * s, s3 = s2 * s;
        double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
        for (int i = 0; i < nx; i++)
            x[i] = h00 * za[i] + h10 * h * fa[i] + h01 * zb[i] + h11 * h * fb[i];
    }
    if (u) {
        double la = 2 * (s - 0.5) * (s - 1), lm = -4 * s * (s - 1), lb = 2 * s * (s - 0.5);
        for (int j = 0; j < o->nu; j++)
            u[j] = la * za[nx + j] + lm * zm[nx + j] + lb * zb[nx + j];
    }
}

void colloc_eval(const struct ocp *o, const struct colloc *c, double t, double *x, double *u)
{
    double tau = c->tf > 0 ? t / c->tf : 0;
    tau = fmin(fmax(tau, 0), 1);
    eval_in(o, c, interval_of(c, tau), tau * c->tf, x, u);
}

struct sim {
    const struct ocp *o;
    const struct colloc *c;
    int k;
};

static int sim_rhs(double t, const double y[], double dydt[], void *params)
{
    struct sim *s = params;
    double u[COLLOC_MAX_NZ];
    eval_in(s->o, s->c, s->k, t, NULL, u);
    s->o->f(s->o->ctx, y, u, dydt);
    for (int i = 0; i < s->o->nx; i++)
        if (!isfinite(dydt[i])) return GSL_EBADFUNC;
    return GSL_SUCCESS;
}

double colloc_simulate(const struct ocp *o, const struct colloc *c, double *errs, struct err *e)
{
    int nx = o->nx;
    struct sim s = {o, c, 0};
    gsl_odeiv2_system sys = {sim_rhs, NULL, (size_t)nx, &s};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_scaled_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3 * c->tf / c->N, 1e-10, 1e-10, 1, 0, o->x_scale);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    double y[COLLOC_MAX_NZ], worst = 0;
    memcpy(y, c->z, sizeof(double) * nx);
    for (int i = 0; i < nx; i++)
        errs[i] = 0;
    double t = 0;
    for (int k = 0; k < c->N; k++) {
        s.k = k;
        double t1 = c->tf * c->tau[k + 1];
        gsl_odeiv2_driver_reset(d);
        int st = gsl_odeiv2_driver_apply(d, &t, t1, y);
        if (st != GSL_SUCCESS) {
            worst = -1;
            err_set(e, "the forward integration failed in interval %d (t = %g s): %s", k, t,
                    gsl_strerror(st));
            break;
        }
        const double *xb = c->z + (2 * k + 2) * c->nz;
        for (int i = 0; i < nx; i++) {
            double d_i = fabs(y[i] - xb[i]) / o->x_scale[i];
            errs[i] = fmax(errs[i], d_i);
            worst = fmax(worst, d_i);
        }
    }
    gsl_set_error_handler(old);
    gsl_odeiv2_driver_free(d);
    return worst;
}

void colloc_resample(const struct ocp *o, const struct colloc *coarse, struct colloc *fine)
{
    fine->tf = coarse->tf;
    for (int p = 0; p < npoints(fine->N); p++) {
        int k = p / 2;
        double tau = p % 2 ? 0.5 * (fine->tau[k] + fine->tau[k + 1]) : fine->tau[k];
        double *z = fine->z + p * fine->nz;
        colloc_eval(o, coarse, tau * coarse->tf, z, z + o->nx);
    }
}

double colloc_defect(const struct ocp *o, const struct colloc *c)
{
    int nx = o->nx, nz = c->nz;
    double worst = 0, fa[COLLOC_MAX_NZ], fm[COLLOC_MAX_NZ], fb[COLLOC_MAX_NZ];
    for (int k = 0; k < c->N; k++) {
        double h = c->tf * (c->tau[k + 1] - c->tau[k]);
        const double *za = c->z + 2 * k * nz, *zm = za + nz, *zb = zm + nz;
        o->f(o->ctx, za, za + nx, fa);
        o->f(o->ctx, zm, zm + nx, fm);
        o->f(o->ctx, zb, zb + nx, fb);
        for (int i = 0; i < nx; i++) {
            double dh = zm[i] - 0.5 * (za[i] + zb[i]) - h / 8 * (fa[i] - fb[i]);
            double ds = zb[i] - za[i] - h / 6 * (fa[i] + 4 * fm[i] + fb[i]);
            worst = fmax(worst, fmax(fabs(dh), fabs(ds)) / o->x_scale[i]);
        }
    }
    return worst;
}
