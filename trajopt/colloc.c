#include "colloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <IpStdCInterface.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

/* ------------------------------------------------------------------ */
/* Layout */

static int npoints(int N) { return 2 * N + 1; }

static void *xcalloc(size_t n, size_t size)
{
    void *p = err_xrealloc(NULL, n * size);
    memset(p, 0, n * size);
    return p;
}

static int nsteady(const struct ocp *o)
{
    int n = 0;
    for (int i = 0; o->steady && i < o->nx; i++)
        n += o->steady[i] != 0;
    return n;
}

/* Structural nonzeros: of d f_i/d z_j, of d g_r/d z_j, of the point Hessian. */
static int jnz(const struct ocp *o, int i, int j)
{
    return !o->jac_pattern || o->jac_pattern[i * (o->nx + o->nu) + j];
}
static int gnz(const struct ocp *o, int r, int j)
{
    return !o->gjac_pattern || o->gjac_pattern[r * (o->nx + o->nu) + j];
}
static int hnz(const struct ocp *o, int j, int l)
{
    return !o->hess_pattern || o->hess_pattern[j * (o->nx + o->nu) + l];
}

/* Entry (i, j) of a defect block: part 0 Hermite, 1 Simpson; b 0, 1, 2 for
 * the interval's start, midpoint and end. */
static int defect_nz(const struct ocp *o, int part, int b, int i, int j)
{
    if (b == 1 && part == 0)
        return j == i;
    return jnz(o, i, j) || (b != 1 && j == i);
}

void colloc_sizes(const struct ocp *o, int N, int *n, int *m, int *nnz_jac, int *nnz_hess)
{
    int nx = o->nx, nz = nx + o->nu, P = npoints(N), ns = nsteady(o);
    *n = P * nz + 1;
    *m = 2 * N * nx + P * o->ng + ns;
    int per_interval = 0, per_point = 0, steady = 0, hess = 0;
    for (int part = 0; part < 2; part++)
        for (int i = 0; i < nx; i++) {
            for (int b = 0; b < 3; b++)
                for (int j = 0; j < nz; j++)
                    per_interval += defect_nz(o, part, b, i, j);
            per_interval++; /* t_f */
        }
    for (int r = 0; r < o->ng; r++)
        for (int j = 0; j < nz; j++)
            per_point += gnz(o, r, j);
    for (int i = 0; o->steady && i < nx; i++)
        for (int j = 0; o->steady[i] && j < nz; j++)
            steady += jnz(o, i, j);
    for (int j = 0; j < nz; j++)
        for (int l = 0; l <= j; l++)
            hess += hnz(o, j, l);
    *nnz_jac = N * per_interval + P * per_point + steady;
    *nnz_hess = P * hess + P * nz + 1;
}

int colloc_init(struct colloc *c, const struct ocp *o, int N, const double *tau, struct err *e)
{
    memset(c, 0, sizeof *c);
    if (N < 1)
        return err_set(e, "collocation needs at least one interval, not %d", N);
    if (o->nx + o->nu > COLLOC_MAX_NZ)
        return err_set(e, "%d states and controls exceed the limit of %d", o->nx + o->nu,
                       COLLOC_MAX_NZ);
    c->N = N;
    c->nz = o->nx + o->nu;
    c->tau = err_xrealloc(NULL, sizeof(double) * (N + 1));
    c->z = err_xrealloc(NULL, sizeof(double) * npoints(N) * c->nz);
    memset(c->z, 0, sizeof(double) * npoints(N) * c->nz);
    for (int k = 0; k <= N; k++)
        c->tau[k] = tau ? tau[k] : (double)k / N;
    c->tau[0] = 0;
    c->tau[N] = 1;
    for (int k = 0; k < N; k++)
        if (!(c->tau[k + 1] > c->tau[k])) {
            colloc_free(c);
            return err_set(e, "mesh node %d is not after node %d", k + 1, k);
        }
    c->tf = o->tf_scale;
    return 0;
}

void colloc_free(struct colloc *c)
{
    free(c->tau);
    free(c->z);
    c->tau = c->z = NULL;
}

/* Simpson weight of point p: the quadrature of int_0^1 L dtau. */
static double simpson_weight(const struct colloc *c, int p)
{
    if (p % 2)
        return 4 * (c->tau[p / 2 + 1] - c->tau[p / 2]) / 6;
    int k = p / 2;
    double w = 0;
    if (k > 0)
        w += (c->tau[k] - c->tau[k - 1]) / 6;
    if (k < c->N)
        w += (c->tau[k + 1] - c->tau[k]) / 6;
    return w;
}

/* ------------------------------------------------------------------ */
/* The NLP: callbacks for Ipopt */

struct nlp {
    const struct ocp *o;
    struct colloc *c;
    int nx, nu, nz, P, n, m;
    double *F, *J;      /* per point: f (nx), Jacobian (nx * nz) */
    double *G, *GJ;     /* per point: g (ng), its Jacobian (ng * nz) */
    double *cost, *cgrad; /* per point: L1, L2; gradients (2 nz) */
    int have_f, have_j;
    const double *xcur;
    const struct colloc_options *opt;
    int iterations;
    double *tfrow; /* scratch: the Hessian's t_f row */
};

static void eval_points(struct nlp *s, const double *z, int jac)
{
    const struct ocp *o = s->o;
    if (s->xcur != z)
        s->have_f = s->have_j = 0;
    s->xcur = z;
    if (!s->have_f) {
        for (int p = 0; p < s->P; p++) {
            const double *x = z + p * s->nz, *u = x + s->nx;
            o->f(o->ctx, x, u, s->F + p * s->nx);
            if (o->ng)
                o->g(o->ctx, x, u, s->G + p * o->ng);
            if (o->cost) {
                double grad[2 * COLLOC_MAX_NZ];
                o->cost(o->ctx, x, u, s->cost + 2 * p, grad, NULL);
            }
        }
        s->have_f = 1;
    }
    if (jac && !s->have_j) {
        for (int p = 0; p < s->P; p++) {
            const double *x = z + p * s->nz, *u = x + s->nx;
            o->jac(o->ctx, x, u, s->J + p * s->nx * s->nz);
            if (o->ng)
                o->gjac(o->ctx, x, u, s->GJ + p * o->ng * s->nz);
            if (o->cost) {
                double L[2];
                o->cost(o->ctx, x, u, L, s->cgrad + 2 * p * s->nz, NULL);
            }
        }
        s->have_j = 1;
    }
}

static Bool cb_f(Index n, Number *z, Bool new_x, Number *obj, UserDataPtr user)
{
    (void)n;
    struct nlp *s = user;
    if (new_x)
        s->xcur = NULL;
    eval_points(s, z, 0);
    double tf = z[s->P * s->nz], i1 = 0, i2 = 0;
    for (int p = 0; s->o->cost && p < s->P; p++) {
        double w = simpson_weight(s->c, p);
        i1 += w * s->cost[2 * p];
        i2 += w * s->cost[2 * p + 1];
    }
    *obj = s->o->c_time * tf + tf * i1 + tf * tf * i2;
    return TRUE;
}

static Bool cb_grad_f(Index n, Number *z, Bool new_x, Number *grad, UserDataPtr user)
{
    struct nlp *s = user;
    if (new_x)
        s->xcur = NULL;
    eval_points(s, z, 1);
    memset(grad, 0, sizeof(double) * n);
    double tf = z[s->P * s->nz], dtf = s->o->c_time;
    for (int p = 0; s->o->cost && p < s->P; p++) {
        double w = simpson_weight(s->c, p);
        const double *g1 = s->cgrad + 2 * p * s->nz, *g2 = g1 + s->nz;
        for (int j = 0; j < s->nz; j++)
            grad[p * s->nz + j] = w * (tf * g1[j] + tf * tf * g2[j]);
        dtf += w * (s->cost[2 * p] + 2 * tf * s->cost[2 * p + 1]);
    }
    grad[s->P * s->nz] = dtf;
    return TRUE;
}

static Bool cb_g(Index n, Number *z, Bool new_x, Index m, Number *g, UserDataPtr user)
{
    (void)n;
    (void)m;
    struct nlp *s = user;
    const struct ocp *o = s->o;
    if (new_x)
        s->xcur = NULL;
    eval_points(s, z, 0);
    int nx = s->nx, nz = s->nz, row = 0;
    double tf = z[s->P * nz];
    for (int k = 0; k < s->c->N; k++) {
        double h = tf * (s->c->tau[k + 1] - s->c->tau[k]);
        const double *xa = z + 2 * k * nz, *xm = xa + nz, *xb = xm + nz;
        const double *fa = s->F + 2 * k * nx, *fm = fa + nx, *fb = fm + nx;
        for (int i = 0; i < nx; i++)
            g[row++] = xm[i] - 0.5 * (xa[i] + xb[i]) - h / 8 * (fa[i] - fb[i]);
        for (int i = 0; i < nx; i++)
            g[row++] = xb[i] - xa[i] - h / 6 * (fa[i] + 4 * fm[i] + fb[i]);
    }
    for (int p = 0; p < s->P; p++)
        for (int r = 0; r < o->ng; r++)
            g[row++] = s->G[p * o->ng + r];
    for (int i = 0; o->steady && i < nx; i++)
        if (o->steady[i])
            g[row++] = s->F[(s->P - 1) * nx + i];
    return TRUE;
}

static Bool cb_jac(Index n, Number *z, Bool new_x, Index m, Index nele, Index *iRow,
                   Index *jCol, Number *val, UserDataPtr user)
{
    (void)n;
    (void)m;
    struct nlp *s = user;
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, tfcol = s->P * nz, e = 0, row = 0;
    if (!iRow) {
        if (new_x)
            s->xcur = NULL;
        eval_points(s, z, 1);
    }
    double tf = iRow ? 0 : z[tfcol];
    for (int k = 0; k < s->c->N; k++) {
        double dt = s->c->tau[k + 1] - s->c->tau[k], h = tf * dt;
        int pa = 2 * k, pm = pa + 1, pb = pa + 2;
        const double *Ja = s->J + pa * nx * nz, *Jm = s->J + pm * nx * nz,
                     *Jb = s->J + pb * nx * nz;
        const double *fa = s->F + pa * nx, *fm = fa + nx, *fb = fm + nx;
        for (int part = 0; part < 2; part++)
            for (int i = 0; i < nx; i++, row++) {
                for (int b = 0; b < 3; b++) {
                    int p = pa + b;
                    const double *Jp = b == 0 ? Ja : b == 1 ? Jm : Jb;
                    for (int j = 0; j < nz; j++) {
                        if (!defect_nz(o, part, b, i, j))
                            continue;
                        if (iRow) {
                            iRow[e] = row;
                            jCol[e++] = p * nz + j;
                            continue;
                        }
                        double d = (j == i), v;
                        if (part == 0) /* Hermite */
                            v = b == 0 ? -0.5 * d - h / 8 * Jp[i * nz + j]
                              : b == 1 ? d
                                       : -0.5 * d + h / 8 * Jp[i * nz + j];
                        else /* Simpson */
                            v = b == 0 ? -d - h / 6 * Jp[i * nz + j]
                              : b == 1 ? -4 * h / 6 * Jp[i * nz + j]
                                       : d - h / 6 * Jp[i * nz + j];
                        val[e++] = v;
                    }
                }
                if (iRow) {
                    iRow[e] = row;
                    jCol[e] = tfcol;
                } else if (part == 0) {
                    val[e] = -dt / 8 * (fa[i] - fb[i]);
                } else {
                    val[e] = -dt / 6 * (fa[i] + 4 * fm[i] + fb[i]);
                }
                e++;
            }
    }
    for (int p = 0; p < s->P; p++)
        for (int r = 0; r < o->ng; r++, row++)
            for (int j = 0; j < nz; j++) {
                if (!gnz(o, r, j))
                    continue;
                e++;
                if (iRow) {
                    iRow[e - 1] = row;
                    jCol[e - 1] = p * nz + j;
                } else {
                    val[e - 1] = s->GJ[(p * o->ng + r) * nz + j];
                }
            }
    for (int i = 0; o->steady && i < nx; i++) {
        if (!o->steady[i])
            continue;
        int p = s->P - 1;
        for (int j = 0; j < nz; j++) {
            if (!jnz(o, i, j))
                continue;
            if (iRow) {
                iRow[e] = row;
                jCol[e] = p * nz + j;
            } else {
                val[e] = s->J[(p * nx + i) * nz + j];
            }
            e++;
        }
        row++;
    }
    return e == nele;
}

static Bool cb_hess(Index n, Number *z, Bool new_x, Number sigma, Index m, Number *lam,
                    Bool new_lambda, Index nele, Index *iRow, Index *jCol, Number *val,
                    UserDataPtr user)
{
    (void)n;
    (void)m;
    (void)new_lambda;
    struct nlp *s = user;
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, P = s->P, tfcol = P * nz, e = 0;
    if (iRow) {
        for (int p = 0; p < P; p++)
            for (int j = 0; j < nz; j++)
                for (int l = 0; l <= j; l++) {
                    if (!hnz(o, j, l))
                        continue;
                    iRow[e] = p * nz + j;
                    jCol[e++] = p * nz + l;
                }
        for (int p = 0; p < P; p++)
            for (int j = 0; j < nz; j++, e++) {
                iRow[e] = tfcol;
                jCol[e] = p * nz + j;
            }
        iRow[e] = jCol[e] = tfcol;
        return e + 1 == nele;
    }
    if (new_x)
        s->xcur = NULL;
    eval_points(s, z, 1);
    double tf = z[tfcol];
    /* eta[p]: the defect multipliers' weight on f at point p, divided by t_f */
    double *eta = xcalloc((size_t)P * nx, sizeof(double));
    for (int k = 0; k < s->c->N; k++) {
        double dt = s->c->tau[k + 1] - s->c->tau[k];
        const double *lh = lam + 2 * k * nx, *ls = lh + nx;
        double *ea = eta + 2 * k * nx, *em = ea + nx, *eb = em + nx;
        for (int i = 0; i < nx; i++) {
            ea[i] += -dt / 8 * lh[i] - dt / 6 * ls[i];
            em[i] += -4 * dt / 6 * ls[i];
            eb[i] += dt / 8 * lh[i] - dt / 6 * ls[i];
        }
    }
    const double *lg = lam + 2 * s->c->N * nx, *lsteady = lg + P * o->ng;
    double tftf = 0;
    double *tfrow = s->tfrow;
    for (int p = 0; p < P; p++) {
        const double *x = z + p * nz, *u = x + nx;
        double w[COLLOC_MAX_NZ], H[COLLOC_MAX_NZ * COLLOC_MAX_NZ], Hs[COLLOC_MAX_NZ * COLLOC_MAX_NZ];
        for (int i = 0; i < nx; i++)
            w[i] = tf * eta[p * nx + i];
        if (p == P - 1 && o->steady)
            for (int i = 0, r = 0; i < nx; i++)
                if (o->steady[i])
                    w[i] += lsteady[r++];
        o->hess(o->ctx, x, u, w, H);
        if (o->ng) {
            o->ghess(o->ctx, x, u, lg + p * o->ng, Hs);
            for (int j = 0; j < nz * nz; j++)
                H[j] += Hs[j];
        }
        double wq = simpson_weight(s->c, p);
        for (int j = 0; j < nz; j++) {
            double t = 0;
            for (int i = 0; i < nx; i++)
                t += eta[p * nx + i] * s->J[(p * nx + i) * nz + j];
            tfrow[p * nz + j] = t;
        }
        if (o->cost) {
            double L[2], grad[2 * COLLOC_MAX_NZ], Hc[2 * COLLOC_MAX_NZ * COLLOC_MAX_NZ];
            o->cost(o->ctx, x, u, L, grad, Hc);
            for (int j = 0; j < nz * nz; j++)
                H[j] += sigma * wq * (tf * Hc[j] + tf * tf * Hc[nz * nz + j]);
            for (int j = 0; j < nz; j++)
                tfrow[p * nz + j] += sigma * wq * (grad[j] + 2 * tf * grad[nz + j]);
            tftf += sigma * 2 * wq * L[1];
        }
        for (int j = 0; j < nz; j++)
            for (int l = 0; l <= j; l++)
                if (hnz(o, j, l))
                    val[e++] = H[j * nz + l];
    }
    memcpy(val + e, tfrow, sizeof(double) * P * nz);
    e += P * nz;
    val[e++] = tftf;
    free(eta);
    return e == nele;
}

static Bool cb_progress(Index mode, Index iter, Number obj, Number inf_pr, Number inf_du,
                        Number mu, Number d_norm, Number reg, Number alpha_du,
                        Number alpha_pr, Index ls, UserDataPtr user)
{
    (void)inf_du, (void)mu, (void)d_norm, (void)reg, (void)alpha_du, (void)alpha_pr, (void)ls;
    struct nlp *s = user;
    s->iterations = iter;
    if (s->opt->verbose <= 0)
        return TRUE;
    fprintf(stderr, "%s: ipopt iteration %d%s: objective %.9g, constraint violation %.3g\n",
            s->opt->prog ? s->opt->prog : "colloc", (int)iter, mode ? " (restoration)" : "",
            obj, inf_pr);
    return TRUE;
}

static const char *status_text(int st)
{
    switch (st) {
    case Solve_Succeeded: return "solved";
    case Solved_To_Acceptable_Level: return "solved to an acceptable level only";
    case Infeasible_Problem_Detected: return "the problem is locally infeasible";
    case Search_Direction_Becomes_Too_Small: return "the search direction became too small";
    case Diverging_Iterates: return "the iterates diverged";
    case User_Requested_Stop: return "stopped by the user";
    case Feasible_Point_Found: return "a feasible point was found";
    case Maximum_Iterations_Exceeded: return "the maximum number of iterations was exceeded";
    case Restoration_Failed: return "the restoration phase failed";
    case Error_In_Step_Computation: return "error in the step computation";
    case Maximum_CpuTime_Exceeded: return "the maximum CPU time was exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "not enough degrees of freedom";
    case Invalid_Problem_Definition: return "invalid problem definition";
    case Invalid_Option: return "invalid option";
    case Invalid_Number_Detected: return "an invalid number (nan or inf) was computed";
    default: return "internal error";
    }
}

static void set_str(IpoptProblem p, const char *k, const char *v)
{
    AddIpoptStrOption(p, (char *)k, (char *)v);
}
static void set_num(IpoptProblem p, const char *k, double v)
{
    AddIpoptNumOption(p, (char *)k, v);
}
static void set_int(IpoptProblem p, const char *k, int v)
{
    AddIpoptIntOption(p, (char *)k, v);
}

static double bound(const double *override, const double *path, int i, double inf)
{
    if (override)
        return override[i];
    return path ? path[i] : inf;
}

int colloc_solve(const struct ocp *o, struct colloc *c, const struct colloc_options *opt,
                 struct err *e)
{
    struct nlp s = {.o = o, .c = c, .nx = o->nx, .nu = o->nu, .nz = o->nx + o->nu,
                    .P = npoints(c->N), .opt = opt};
    int nnz_jac, nnz_hess;
    colloc_sizes(o, c->N, &s.n, &s.m, &nnz_jac, &nnz_hess);
    int nx = s.nx, nz = s.nz, P = s.P, n = s.n, m = s.m;
    double *xl = err_xrealloc(NULL, sizeof(double) * n), *xu = err_xrealloc(NULL, sizeof(double) * n);
    double *gl = err_xrealloc(NULL, sizeof(double) * m), *gu = err_xrealloc(NULL, sizeof(double) * m);
    double *xs = err_xrealloc(NULL, sizeof(double) * n), *gs = err_xrealloc(NULL, sizeof(double) * m);
    double *z = err_xrealloc(NULL, sizeof(double) * n);
    const double inf = 2e19;
    for (int p = 0; p < P; p++) {
        for (int i = 0; i < nx; i++) {
            const double *ol = p == 0 ? o->x0_lo : p == P - 1 ? o->xf_lo : NULL;
            const double *oh = p == 0 ? o->x0_hi : p == P - 1 ? o->xf_hi : NULL;
            xl[p * nz + i] = bound(ol, o->x_lo, i, -inf);
            xu[p * nz + i] = bound(oh, o->x_hi, i, inf);
            xs[p * nz + i] = 1 / o->x_scale[i];
        }
        for (int j = 0; j < o->nu; j++) {
            xl[p * nz + nx + j] = o->u_lo ? o->u_lo[j] : -inf;
            xu[p * nz + nx + j] = o->u_hi ? o->u_hi[j] : inf;
            xs[p * nz + nx + j] = 1 / o->u_scale[j];
        }
    }
    xl[n - 1] = o->tf_lo;
    xu[n - 1] = o->tf_hi;
    xs[n - 1] = 1 / o->tf_scale;
    int row = 0;
    for (int k = 0; k < c->N; k++)
        for (int part = 0; part < 2; part++)
            for (int i = 0; i < nx; i++, row++) {
                gl[row] = gu[row] = 0;
                gs[row] = 1 / o->x_scale[i];
            }
    for (int p = 0; p < P; p++)
        for (int r = 0; r < o->ng; r++, row++) {
            gl[row] = o->g_lo[r];
            gu[row] = o->g_hi[r];
            gs[row] = 1 / o->g_scale[r];
        }
    for (int i = 0; o->steady && i < nx; i++)
        if (o->steady[i]) {
            gl[row] = gu[row] = 0;
            gs[row++] = o->tf_scale / o->x_scale[i];
        }
    memcpy(z, c->z, sizeof(double) * (n - 1));
    z[n - 1] = c->tf;
    /* start inside the bounds */
    for (int j = 0; j < n; j++)
        z[j] = fmin(fmax(z[j], xl[j]), xu[j]);

    s.F = err_xrealloc(NULL, sizeof(double) * P * nx);
    s.J = err_xrealloc(NULL, sizeof(double) * P * nx * nz);
    s.G = err_xrealloc(NULL, sizeof(double) * (P * o->ng + 1));
    s.GJ = err_xrealloc(NULL, sizeof(double) * (P * o->ng * nz + 1));
    s.cost = xcalloc((size_t)2 * P, sizeof(double));
    s.cgrad = xcalloc((size_t)2 * P * nz, sizeof(double));
    s.tfrow = xcalloc((size_t)P * nz, sizeof(double));

    IpoptProblem ip = CreateIpoptProblem(n, xl, xu, m, gl, gu, nnz_jac, nnz_hess, 0, cb_f,
                                         cb_g, cb_grad_f, cb_jac, cb_hess);
    int rc = 0;
    if (!ip) {
        rc = err_set(e, "Ipopt refused the problem (%d variables, %d constraints)", n, m);
        goto out;
    }
    set_str(ip, "option_file_name", "");
    set_int(ip, "print_level", 0);
    set_str(ip, "sb", "yes");
    set_num(ip, "tol", opt && opt->tol > 0 ? opt->tol : 1e-9);
    set_num(ip, "constr_viol_tol", opt && opt->constr_tol > 0 ? opt->constr_tol : 1e-8);
    set_int(ip, "max_iter", opt && opt->max_iter > 0 ? opt->max_iter : 3000);
    set_num(ip, "max_cpu_time", opt && opt->max_cpu_s > 0 ? opt->max_cpu_s : 600);
    /* monotone: fewer iterations and a third of the time of adaptive here */
    set_str(ip, "mu_strategy", "monotone");
    set_str(ip, "nlp_scaling_method", "user-scaling");
    SetIpoptProblemScaling(ip, o->obj_scale > 0 ? o->obj_scale : 1.0, xs, gs);
    if (opt && opt->derivative_test) {
        set_str(ip, "derivative_test", opt->derivative_test > 1 ? "second-order" : "first-order");
        set_int(ip, "print_level", 4);
        set_num(ip, "derivative_test_tol", 1e-5);
        set_int(ip, "max_iter", 0);
    }
    struct colloc_options none = {0};
    if (!opt)
        s.opt = opt = &none;
    if (opt->print_level > 0) {
        set_int(ip, "print_level", opt->print_level);
        set_str(ip, "print_timing_statistics", "yes");
    }
    SetIntermediateCallback(ip, cb_progress);

    /* Ipopt writes to stdout, the record stream: point fd 1 at stderr */
    fflush(stdout);
    int keep = dup(1);
    if (keep < 0 || dup2(2, 1) < 0) {
        rc = err_set(e, "cannot redirect Ipopt's output");
        goto out;
    }
    double obj = 0;
    clock_t c0 = clock();
    enum ApplicationReturnStatus st = IpoptSolve(ip, z, NULL, &obj, NULL, NULL, NULL, &s);
    fflush(stdout);
    dup2(keep, 1);
    close(keep);

    memcpy(c->z, z, sizeof(double) * (n - 1));
    c->tf = z[n - 1];
    c->status = st;
    c->objective = obj;
    c->constr_viol = colloc_defect(o, c);
    c->iterations = s.iterations;
    c->cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (st != Solve_Succeeded && st != Solved_To_Acceptable_Level &&
        !(opt->derivative_test && st == Maximum_Iterations_Exceeded))
        rc = err_set(e, "Ipopt failed: %s (status %d)", status_text(st), (int)st);
    else if (st == Solved_To_Acceptable_Level)
        err_warn("Ipopt: %s", status_text(st));
out:
    if (ip)
        FreeIpoptProblem(ip);
    free(xl), free(xu), free(gl), free(gu), free(xs), free(gs), free(z);
    free(s.F), free(s.J), free(s.G), free(s.GJ), free(s.cost), free(s.cgrad), free(s.tfrow);
    return rc;
}

/* Central differences of the NLP's own functions against its analytic
 * derivatives at the point in c, with the given multipliers (or 1, -1, ...). */
double colloc_check_derivatives(const struct ocp *o, const struct colloc *c, double sigma,
                                const double *lambda)
{
    struct colloc_options none = {0};
    struct nlp s = {.o = o, .c = (struct colloc *)c, .nx = o->nx, .nu = o->nu,
                    .nz = o->nx + o->nu, .P = npoints(c->N), .opt = &none};
    int nj, nh;
    colloc_sizes(o, c->N, &s.n, &s.m, &nj, &nh);
    int n = s.n, m = s.m;
    s.F = err_xrealloc(NULL, sizeof(double) * s.P * s.nx);
    s.J = err_xrealloc(NULL, sizeof(double) * s.P * s.nx * s.nz);
    s.G = err_xrealloc(NULL, sizeof(double) * (s.P * o->ng + 1));
    s.GJ = err_xrealloc(NULL, sizeof(double) * (s.P * o->ng * s.nz + 1));
    s.cost = xcalloc((size_t)2 * s.P, sizeof(double));
    s.cgrad = xcalloc((size_t)2 * s.P * s.nz, sizeof(double));
    s.tfrow = xcalloc((size_t)s.P * s.nz, sizeof(double));
    double *z = err_xrealloc(NULL, sizeof(double) * n), *lam = err_xrealloc(NULL, sizeof(double) * m);
    int *ri = err_xrealloc(NULL, sizeof(int) * (nj + nh)), *ci = err_xrealloc(NULL, sizeof(int) * (nj + nh));
    double *jv = err_xrealloc(NULL, sizeof(double) * nj), *hv = err_xrealloc(NULL, sizeof(double) * nh);
    double *gp = err_xrealloc(NULL, sizeof(double) * m), *gm = err_xrealloc(NULL, sizeof(double) * m);
    double *Lp = err_xrealloc(NULL, sizeof(double) * n), *Lm = err_xrealloc(NULL, sizeof(double) * n);
    double *Jd = xcalloc((size_t)m * n, sizeof(double)), *Hd = xcalloc((size_t)n * n, sizeof(double));
    memcpy(z, c->z, sizeof(double) * (n - 1));
    z[n - 1] = c->tf;
    for (int i = 0; i < m; i++)
        lam[i] = lambda ? lambda[i] : (i % 2 ? -1.0 : 1.0) * (1 + 0.1 * (i % 7));
    cb_jac(n, z, TRUE, m, nj, ri, ci, NULL, &s);
    cb_jac(n, z, TRUE, m, nj, NULL, NULL, jv, &s);
    for (int k = 0; k < nj; k++)
        Jd[(size_t)ri[k] * n + ci[k]] += jv[k];
    int *hr = ri + nj, *hc = ci + nj;
    cb_hess(n, z, TRUE, sigma, m, lam, TRUE, nh, hr, hc, NULL, &s);
    cb_hess(n, z, TRUE, sigma, m, lam, TRUE, nh, NULL, NULL, hv, &s);
    for (int k = 0; k < nh; k++) {
        Hd[(size_t)hr[k] * n + hc[k]] += hv[k];
        if (hr[k] != hc[k])
            Hd[(size_t)hc[k] * n + hr[k]] += hv[k];
    }
    /* gradient of the Lagrangian sigma f + lam' g, from the analytic Jacobian */
    double worst = 0;
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        z[j] = zj + hstep;
        cb_g(n, z, TRUE, m, gp, &s);
        cb_grad_f(n, z, TRUE, Lp, &s);
        cb_jac(n, z, TRUE, m, nj, NULL, NULL, jv, &s);
        for (int i = 0; i < n; i++)
            Lp[i] *= sigma;
        for (int k = 0; k < nj; k++)
            Lp[ci[k]] += lam[ri[k]] * jv[k];
        z[j] = zj - hstep;
        cb_g(n, z, TRUE, m, gm, &s);
        cb_grad_f(n, z, TRUE, Lm, &s);
        cb_jac(n, z, TRUE, m, nj, NULL, NULL, jv, &s);
        for (int i = 0; i < n; i++)
            Lm[i] *= sigma;
        for (int k = 0; k < nj; k++)
            Lm[ci[k]] += lam[ri[k]] * jv[k];
        z[j] = zj;
        for (int i = 0; i < m; i++) {
            double fd = (gp[i] - gm[i]) / (2 * hstep), an = Jd[(size_t)i * n + j];
            worst = fmax(worst, fabs(fd - an) / fmax(1, fabs(an)));
        }
        for (int i = 0; i < n; i++) {
            double fd = (Lp[i] - Lm[i]) / (2 * hstep), an = Hd[(size_t)i * n + j];
            worst = fmax(worst, fabs(fd - an) / fmax(1, fabs(an)));
        }
    }
    /* the objective's gradient */
    double f0, f1, f2;
    cb_grad_f(n, z, TRUE, Lp, &s);
    cb_f(n, z, TRUE, &f0, &s);
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        z[j] = zj + hstep;
        cb_f(n, z, TRUE, &f1, &s);
        z[j] = zj - hstep;
        cb_f(n, z, TRUE, &f2, &s);
        z[j] = zj;
        worst = fmax(worst, fabs((f1 - f2) / (2 * hstep) - Lp[j]) / fmax(1, fabs(Lp[j])));
    }
    free(s.F), free(s.J), free(s.G), free(s.GJ), free(s.cost), free(s.cgrad), free(s.tfrow);
    free(z), free(lam), free(ri), free(ci), free(jv), free(hv), free(gp), free(gm);
    free(Lp), free(Lm), free(Jd), free(Hd);
    return worst;
}

/* ------------------------------------------------------------------ */
/* Interpolation, simulation, checks */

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
        if (!isfinite(dydt[i]))
            return GSL_EBADFUNC;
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
