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

/* ------------------------------------------------------------------ */
/* The NLP
 *
 * Ipopt sees t_f once per node 0..N-1 (T_k, used by interval k), tied by
 * T_k+1 = T_k: every constraint then touches one interval, and the KKT
 * matrix is banded; one t_f shared by all defects is a dense column whose
 * fill made MUMPS superlinear in N.  Variables, interval by interval:
 *   [x_k u_k T_k | x_k+.5 u_k+.5] ... [x_N u_N];
 * rows: the 2 nx defects of each interval, the N - 1 ties, the path
 * constraints at every point, the steady rows.
 * The cost splits over the intervals, each with its own T_k:
 *   J = c_time T_0 + sum_k sum_{p in k} w_kp (T_k L1_p + T_k^2 L2_p),
 * w_kp the interval's Simpson weights (dtau/6, 4 dtau/6, dtau/6). */

/* Offsets in the NLP vector: of point p's (x, u), of T_k. */
static int off_point(int nz, int p)
{
    return p / 2 * (2 * nz + 1) + (p % 2 ? nz + 1 : 0);
}
static int off_T(int nz, int k) { return k * (2 * nz + 1) + nz; }

static double point_weight(int b, double dt) { return (b == 1 ? 4 : 1) * dt / 6; }

void colloc_sizes(const struct ocp *o, int N, int *n, int *m, int *nnz_jac, int *nnz_hess)
{
    int nx = o->nx, nz = nx + o->nu, P = npoints(N), ns = nsteady(o);
    *n = N * (2 * nz + 1) + nz;
    *m = 2 * N * nx + (N - 1) + P * o->ng + ns;
    int per_interval = 0, per_point = 0, steady = 0, hess = 0;
    for (int part = 0; part < 2; part++)
        for (int i = 0; i < nx; i++) {
            for (int b = 0; b < 3; b++)
                for (int j = 0; j < nz; j++)
                    per_interval += defect_nz(o, part, b, i, j);
            per_interval++; /* T_k */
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
    *nnz_jac = N * per_interval + 2 * (N - 1) + P * per_point + steady;
    /* point blocks; per interval T_k with its three points, and T_k^2 */
    *nnz_hess = P * hess + N * (3 * nz + 1);
}

double colloc_work(const struct ocp *o, int N)
{
    int n, m, nnz_jac, nnz_hess;
    colloc_sizes(o, N, &n, &m, &nnz_jac, &nnz_hess);
    return (double)n + m + nnz_jac + nnz_hess;
}

struct nlp {
    const struct ocp *o;
    struct colloc *c;
    int nx, nu, nz, P, n, m;
    double *F, *J;        /* per point: f (nx), Jacobian (nx * nz) */
    double *G, *GJ;       /* per point: g (ng), its Jacobian (ng * nz) */
    double *cost, *cgrad; /* per point: L1, L2; gradients (2 nz) */
    int have_f, have_j;
    const double *xcur;
    const struct colloc_options *opt;
    int iterations;
    double *omega;        /* scratch: per point, the weights of the f Hessians */
};

static void nlp_alloc(struct nlp *s)
{
    const struct ocp *o = s->o;
    int P = s->P, nx = s->nx, nz = s->nz;
    s->F = xcalloc((size_t)P * nx, sizeof(double));
    s->J = xcalloc((size_t)P * nx * nz, sizeof(double));
    s->G = xcalloc((size_t)P * o->ng + 1, sizeof(double));
    s->GJ = xcalloc((size_t)P * o->ng * nz + 1, sizeof(double));
    s->cost = xcalloc((size_t)2 * P, sizeof(double));
    s->cgrad = xcalloc((size_t)2 * P * nz, sizeof(double));
    s->omega = xcalloc((size_t)P * nx, sizeof(double));
}

static void nlp_free(struct nlp *s)
{
    free(s->F), free(s->J), free(s->G), free(s->GJ), free(s->cost), free(s->cgrad);
    free(s->omega);
}

/* The NLP vector from c, and back. */
static void pack(const struct nlp *s, const struct colloc *c, double *z)
{
    for (int p = 0; p < s->P; p++)
        memcpy(z + off_point(s->nz, p), c->z + p * s->nz, sizeof(double) * s->nz);
    for (int k = 0; k < c->N; k++)
        z[off_T(s->nz, k)] = c->tf;
}

static void unpack(const struct nlp *s, const double *z, struct colloc *c)
{
    for (int p = 0; p < s->P; p++)
        memcpy(c->z + p * s->nz, z + off_point(s->nz, p), sizeof(double) * s->nz);
    c->tf = z[off_T(s->nz, 0)];
}

static void eval_points(struct nlp *s, const double *z, int new_x, int jac)
{
    const struct ocp *o = s->o;
    if (new_x || s->xcur != z)
        s->have_f = s->have_j = 0;
    s->xcur = z;
    if (!s->have_f) {
        for (int p = 0; p < s->P; p++) {
            const double *x = z + off_point(s->nz, p), *u = x + s->nx;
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
            const double *x = z + off_point(s->nz, p), *u = x + s->nx;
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
    eval_points(s, z, new_x, 0);
    double J = s->o->c_time * z[off_T(s->nz, 0)];
    for (int k = 0; s->o->cost && k < s->c->N; k++) {
        double T = z[off_T(s->nz, k)], dt = s->c->tau[k + 1] - s->c->tau[k];
        for (int b = 0; b < 3; b++) {
            double w = point_weight(b, dt);
            const double *L = s->cost + 2 * (2 * k + b);
            J += w * (T * L[0] + T * T * L[1]);
        }
    }
    *obj = J;
    return TRUE;
}

static Bool cb_grad_f(Index n, Number *z, Bool new_x, Number *grad, UserDataPtr user)
{
    struct nlp *s = user;
    int nz = s->nz;
    eval_points(s, z, new_x, 1);
    memset(grad, 0, sizeof(double) * n);
    grad[off_T(nz, 0)] = s->o->c_time;
    for (int k = 0; s->o->cost && k < s->c->N; k++) {
        int it = off_T(nz, k);
        double T = z[it], dt = s->c->tau[k + 1] - s->c->tau[k];
        for (int b = 0; b < 3; b++) {
            int p = 2 * k + b;
            double w = point_weight(b, dt);
            const double *L = s->cost + 2 * p, *g1 = s->cgrad + 2 * p * nz, *g2 = g1 + nz;
            double *gp = grad + off_point(nz, p);
            for (int j = 0; j < nz; j++)
                gp[j] += w * (T * g1[j] + T * T * g2[j]);
            grad[it] += w * (L[0] + 2 * T * L[1]);
        }
    }
    return TRUE;
}

static Bool cb_g(Index n, Number *z, Bool new_x, Index m, Number *g, UserDataPtr user)
{
    (void)n;
    (void)m;
    struct nlp *s = user;
    const struct ocp *o = s->o;
    eval_points(s, z, new_x, 0);
    int nx = s->nx, nz = s->nz, row = 0;
    for (int k = 0; k < s->c->N; k++) {
        double h = z[off_T(nz, k)] * (s->c->tau[k + 1] - s->c->tau[k]);
        const double *xa = z + off_point(nz, 2 * k), *xm = z + off_point(nz, 2 * k + 1),
                     *xb = z + off_point(nz, 2 * k + 2);
        const double *fa = s->F + 2 * k * nx, *fm = fa + nx, *fb = fm + nx;
        for (int i = 0; i < nx; i++)
            g[row++] = xm[i] - 0.5 * (xa[i] + xb[i]) - h / 8 * (fa[i] - fb[i]);
        for (int i = 0; i < nx; i++)
            g[row++] = xb[i] - xa[i] - h / 6 * (fa[i] + 4 * fm[i] + fb[i]);
    }
    for (int k = 0; k + 1 < s->c->N; k++)
        g[row++] = z[off_T(nz, k + 1)] - z[off_T(nz, k)];
    for (int p = 0; p < s->P; p++)
        for (int r = 0; r < o->ng; r++)
            g[row++] = s->G[p * o->ng + r];
    for (int i = 0; o->steady && i < nx; i++)
        if (o->steady[i])
            g[row++] = s->F[(s->P - 1) * nx + i];
    return TRUE;
}

/* One Jacobian entry: its place on the structure pass, its value after. */
struct jw {
    Index *iRow, *jCol;
    Number *val;
    int e;
};

static void put(struct jw *w, int row, int col, double v)
{
    if (w->iRow) {
        w->iRow[w->e] = row;
        w->jCol[w->e] = col;
    } else {
        w->val[w->e] = v;
    }
    w->e++;
}

static Bool cb_jac(Index n, Number *z, Bool new_x, Index m, Index nele, Index *iRow,
                   Index *jCol, Number *val, UserDataPtr user)
{
    (void)n;
    (void)m;
    struct nlp *s = user;
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, row = 0;
    struct jw w = {iRow, jCol, val, 0};
    if (!iRow)
        eval_points(s, z, new_x, 1);
    for (int k = 0; k < s->c->N; k++) {
        int it = off_T(nz, k);
        double dt = s->c->tau[k + 1] - s->c->tau[k], h = iRow ? 0 : z[it] * dt;
        const double *fa = s->F + 2 * k * nx, *fm = fa + nx, *fb = fm + nx;
        for (int part = 0; part < 2; part++)
            for (int i = 0; i < nx; i++, row++) {
                for (int b = 0; b < 3; b++) {
                    int p = 2 * k + b, op = off_point(nz, p);
                    const double *Jp = s->J + p * nx * nz;
                    for (int j = 0; j < nz; j++) {
                        if (!defect_nz(o, part, b, i, j))
                            continue;
                        double d = (j == i), Jv = iRow ? 0 : Jp[i * nz + j], v;
                        if (part == 0) /* Hermite */
                            v = b == 0 ? -0.5 * d - h / 8 * Jv : b == 1 ? d : -0.5 * d + h / 8 * Jv;
                        else /* Simpson */
                            v = b == 0 ? -d - h / 6 * Jv : b == 1 ? -4 * h / 6 * Jv : d - h / 6 * Jv;
                        put(&w, row, op + j, v);
                    }
                }
                double vT = part == 0 ? -dt / 8 * (fa[i] - fb[i])
                                      : -dt / 6 * (fa[i] + 4 * fm[i] + fb[i]);
                put(&w, row, it, iRow ? 0 : vT);
            }
    }
    for (int k = 0; k + 1 < s->c->N; k++, row++) {
        put(&w, row, off_T(nz, k), -1);
        put(&w, row, off_T(nz, k + 1), 1);
    }
    for (int p = 0; p < s->P; p++)
        for (int r = 0; r < o->ng; r++, row++)
            for (int j = 0; j < nz; j++)
                if (gnz(o, r, j))
                    put(&w, row, off_point(nz, p) + j,
                        iRow ? 0 : s->GJ[(p * o->ng + r) * nz + j]);
    for (int i = 0; o->steady && i < nx; i++) {
        if (!o->steady[i])
            continue;
        int p = s->P - 1;
        for (int j = 0; j < nz; j++)
            if (jnz(o, i, j))
                put(&w, row, off_point(nz, p) + j, iRow ? 0 : s->J[(p * nx + i) * nz + j]);
        row++;
    }
    return w.e == nele;
}

/* Lower triangle: the larger index is the row. */
static void put_sym(struct jw *w, int a, int b, double v)
{
    put(w, a > b ? a : b, a > b ? b : a, v);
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
    int nx = s->nx, nz = s->nz, P = s->P, N = s->c->N;
    struct jw w = {iRow, jCol, val, 0};
    if (!iRow)
        eval_points(s, z, new_x, 1);
    /* the defects' weights on the f Hessians: omega_p = sum_k T_k eta_kp */
    const double *lg = lam + 2 * N * nx + (N - 1), *lsteady = lg + P * o->ng;
    if (!iRow) {
        memset(s->omega, 0, sizeof(double) * P * nx);
        for (int k = 0; k < N; k++) {
            double dt = s->c->tau[k + 1] - s->c->tau[k], T = z[off_T(nz, k)];
            const double *lh = lam + 2 * k * nx, *ls = lh + nx;
            double *ea = s->omega + 2 * k * nx, *em = ea + nx, *eb = em + nx;
            for (int i = 0; i < nx; i++) {
                ea[i] += T * (-dt / 8 * lh[i] - dt / 6 * ls[i]);
                em[i] += T * (-4 * dt / 6 * ls[i]);
                eb[i] += T * (dt / 8 * lh[i] - dt / 6 * ls[i]);
            }
        }
        if (o->steady)
            for (int i = 0, r = 0; i < nx; i++)
                if (o->steady[i])
                    s->omega[(P - 1) * nx + i] += lsteady[r++];
    }
    /* point blocks */
    for (int p = 0; p < P; p++) {
        int op = off_point(nz, p);
        double H[COLLOC_MAX_NZ * COLLOC_MAX_NZ] = {0};
        if (!iRow) {
            const double *x = z + op, *u = x + nx;
            double Hs[COLLOC_MAX_NZ * COLLOC_MAX_NZ];
            o->hess(o->ctx, x, u, s->omega + p * nx, H);
            if (o->ng) {
                o->ghess(o->ctx, x, u, lg + p * o->ng, Hs);
                for (int j = 0; j < nz * nz; j++)
                    H[j] += Hs[j];
            }
            if (o->cost) {
                double L[2], grad[2 * COLLOC_MAX_NZ], Hc[2 * COLLOC_MAX_NZ * COLLOC_MAX_NZ];
                o->cost(o->ctx, x, u, L, grad, Hc);
                /* the intervals that hold p, with their T and weights */
                for (int side = 0; side < 2; side++) {
                    int k = p % 2 ? p / 2 : p / 2 - 1 + side;
                    if ((p % 2 && side) || k < 0 || k >= N)
                        continue;
                    int b = p - 2 * k;
                    double T = z[off_T(nz, k)];
                    double wq = sigma * point_weight(b, s->c->tau[k + 1] - s->c->tau[k]);
                    for (int j = 0; j < nz * nz; j++)
                        H[j] += wq * (T * Hc[j] + T * T * Hc[nz * nz + j]);
                }
            }
        }
        for (int j = 0; j < nz; j++)
            for (int l = 0; l <= j; l++)
                if (hnz(o, j, l))
                    put(&w, op + j, op + l, H[j * nz + l]);
    }
    /* T_k with the points of interval k, and T_k^2 */
    for (int k = 0; k < N; k++) {
        int it = off_T(nz, k);
        double dt = s->c->tau[k + 1] - s->c->tau[k], T = iRow ? 0 : z[it], tt = 0;
        const double *lh = lam + 2 * k * nx, *ls = lh + nx;
        for (int b = 0; b < 3; b++) {
            int p = 2 * k + b, op = off_point(nz, p);
            double wq = point_weight(b, dt), eta[COLLOC_MAX_NZ], grad[2 * COLLOC_MAX_NZ] = {0};
            double L[2] = {0, 0};
            if (!iRow) {
                for (int i = 0; i < nx; i++)
                    eta[i] = b == 0 ? -dt / 8 * lh[i] - dt / 6 * ls[i]
                           : b == 1 ? -4 * dt / 6 * ls[i]
                                    : dt / 8 * lh[i] - dt / 6 * ls[i];
                if (o->cost) {
                    const double *x = z + op;
                    o->cost(o->ctx, x, x + nx, L, grad, NULL);
                }
                tt += sigma * 2 * wq * L[1];
            }
            for (int j = 0; j < nz; j++) {
                double v = 0;
                if (!iRow) {
                    for (int i = 0; i < nx; i++)
                        v += eta[i] * s->J[(p * nx + i) * nz + j];
                    v += sigma * wq * (grad[j] + 2 * T * grad[nz + j]);
                }
                put_sym(&w, it, op + j, v);
            }
        }
        put(&w, it, it, tt);
    }
    return w.e == nele;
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
    static const struct colloc_options none = {0};
    if (!opt)
        opt = &none;
    struct nlp s = {.o = o, .c = c, .nx = o->nx, .nu = o->nu, .nz = o->nx + o->nu,
                    .P = npoints(c->N), .opt = opt};
    int nnz_jac, nnz_hess;
    colloc_sizes(o, c->N, &s.n, &s.m, &nnz_jac, &nnz_hess);
    int nx = s.nx, nz = s.nz, P = s.P, n = s.n, m = s.m, N = c->N;
    double *xl = xcalloc(n, sizeof(double)), *xu = xcalloc(n, sizeof(double));
    double *gl = xcalloc(m, sizeof(double)), *gu = xcalloc(m, sizeof(double));
    double *xs = xcalloc(n, sizeof(double)), *gs = xcalloc(m, sizeof(double));
    double *z = xcalloc(n, sizeof(double));
    const double inf = 2e19;
    for (int p = 0; p < P; p++) {
        int op = off_point(nz, p);
        const double *ol = p == 0 ? o->x0_lo : p == P - 1 ? o->xf_lo : NULL;
        const double *oh = p == 0 ? o->x0_hi : p == P - 1 ? o->xf_hi : NULL;
        for (int i = 0; i < nx; i++) {
            xl[op + i] = bound(ol, o->x_lo, i, -inf);
            xu[op + i] = bound(oh, o->x_hi, i, inf);
            xs[op + i] = 1 / o->x_scale[i];
        }
        for (int j = 0; j < o->nu; j++) {
            xl[op + nx + j] = o->u_lo ? o->u_lo[j] : -inf;
            xu[op + nx + j] = o->u_hi ? o->u_hi[j] : inf;
            xs[op + nx + j] = 1 / o->u_scale[j];
        }
    }
    for (int k = 0; k < N; k++) {
        xl[off_T(nz, k)] = o->tf_lo;
        xu[off_T(nz, k)] = o->tf_hi;
        xs[off_T(nz, k)] = 1 / o->tf_scale;
    }
    int row = 0;
    for (int k = 0; k < N; k++)
        for (int part = 0; part < 2; part++)
            for (int i = 0; i < nx; i++, row++)
                gs[row] = 1 / o->x_scale[i];
    for (int k = 0; k + 1 < N; k++, row++)
        gs[row] = 1 / o->tf_scale;
    for (int p = 0; p < P; p++)
        for (int r = 0; r < o->ng; r++, row++) {
            gl[row] = o->g_lo[r];
            gu[row] = o->g_hi[r];
            gs[row] = 1 / o->g_scale[r];
        }
    for (int i = 0; o->steady && i < nx; i++)
        if (o->steady[i])
            gs[row++] = o->tf_scale / o->x_scale[i];
    pack(&s, c, z);
    /* start inside the bounds */
    for (int j = 0; j < n; j++)
        z[j] = fmin(fmax(z[j], xl[j]), xu[j]);
    nlp_alloc(&s);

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
    set_num(ip, "tol", opt->tol > 0 ? opt->tol : 1e-9);
    set_num(ip, "constr_viol_tol", opt->constr_tol > 0 ? opt->constr_tol : 1e-8);
    set_int(ip, "max_iter", opt->max_iter > 0 ? opt->max_iter : 3000);
    set_num(ip, "max_cpu_time", opt->max_cpu_s > 0 ? opt->max_cpu_s : 600);
    /* monotone: fewer iterations and a third of the time of adaptive here */
    set_str(ip, "mu_strategy", "monotone");
    set_str(ip, "nlp_scaling_method", "user-scaling");
    SetIpoptProblemScaling(ip, o->obj_scale > 0 ? o->obj_scale : 1.0, xs, gs);
    if (opt->print_level > 0) {
        set_int(ip, "print_level", opt->print_level);
        set_str(ip, "print_timing_statistics", "yes");
    }
    if (opt->derivative_test_file) {
        /* Ipopt's checker compares the first and second derivatives with
         * finite differences at the start point and marks each entry whose
         * relative error passes derivative_test_tol with a '*' */
        set_str(ip, "derivative_test", "second-order");
        set_num(ip, "derivative_test_tol", 1e-4);
        set_str(ip, "output_file", opt->derivative_test_file);
        set_int(ip, "file_print_level", 4);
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

    unpack(&s, z, c);
    c->derivative_errors = -1;
    if (opt->derivative_test_file) {
        FILE *fp = fopen(opt->derivative_test_file, "r");
        char line[512];
        int ran = 0, flagged = 0;
        while (fp && fgets(line, sizeof line, fp)) {
            if (strstr(line, "derivative checker"))
                ran = 1;
            if (line[0] == '*' && line[1] == ' ')
                flagged++;
        }
        if (fp)
            fclose(fp);
        c->derivative_errors = ran ? flagged : -1;
    }
    c->status = st;
    c->objective = obj;
    c->constr_viol = colloc_defect(o, c);
    c->iterations = s.iterations;
    c->cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (st != Solve_Succeeded && st != Solved_To_Acceptable_Level)
        rc = err_set(e, "Ipopt failed: %s (status %d)", status_text(st), (int)st);
    else if (st == Solved_To_Acceptable_Level)
        err_warn("Ipopt: %s", status_text(st));
out:
    if (ip)
        FreeIpoptProblem(ip);
    free(xl), free(xu), free(gl), free(gu), free(xs), free(gs), free(z);
    nlp_free(&s);
    return rc;
}

/* Central differences of the NLP's own functions against its analytic
 * derivatives at the point in c, with the given multipliers (or a fixed
 * pattern), and the T_k spread a little so that the ties are exercised. */
double colloc_check_derivatives(const struct ocp *o, const struct colloc *c, double sigma,
                                const double *lambda)
{
    static const struct colloc_options none = {0};
    struct nlp s = {.o = o, .c = (struct colloc *)c, .nx = o->nx, .nu = o->nu,
                    .nz = o->nx + o->nu, .P = npoints(c->N), .opt = &none};
    int nj, nh;
    colloc_sizes(o, c->N, &s.n, &s.m, &nj, &nh);
    int n = s.n, m = s.m;
    nlp_alloc(&s);
    double *z = xcalloc(n, sizeof(double)), *lam = xcalloc(m, sizeof(double));
    int *ri = xcalloc(nj + nh, sizeof(int)), *ci = xcalloc(nj + nh, sizeof(int));
    double *jv = xcalloc(nj, sizeof(double)), *hv = xcalloc(nh, sizeof(double));
    double *gp = xcalloc(m, sizeof(double)), *gm = xcalloc(m, sizeof(double));
    double *Lp = xcalloc(n, sizeof(double)), *Lm = xcalloc(n, sizeof(double));
    double *Jd = xcalloc((size_t)m * n, sizeof(double)), *Hd = xcalloc((size_t)n * n, sizeof(double));
    pack(&s, c, z);
    for (int k = 0; k < c->N; k++)
        z[off_T(s.nz, k)] *= 1 + 0.01 * k;
    for (int i = 0; i < m; i++)
        lam[i] = lambda ? lambda[i] : (i % 2 ? -1.0 : 1.0) * (1 + 0.1 * (i % 7));
    cb_jac(n, z, TRUE, m, nj, ri, ci, NULL, &s);
    cb_jac(n, z, TRUE, m, nj, NULL, NULL, jv, &s);
    for (int k = 0; k < nj; k++)
        Jd[(size_t)ri[k] * n + ci[k]] += jv[k];
    int *hr = ri + nj, *hc = ci + nj;
    cb_hess(n, z, TRUE, sigma, m, lam, TRUE, nh, hr, hc, NULL, &s);
    cb_hess(n, z, TRUE, sigma, m, lam, TRUE, nh, NULL, NULL, hv, &s);
    double worst = 0;
    for (int k = 0; k < nh; k++) {
        if (hr[k] < hc[k])
            worst = 1; /* not the lower triangle */
        Hd[(size_t)hr[k] * n + hc[k]] += hv[k];
        if (hr[k] != hc[k])
            Hd[(size_t)hc[k] * n + hr[k]] += hv[k];
    }
    /* the Lagrangian's gradient sigma grad f + J' lam, differenced */
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        for (int side = 0; side < 2; side++) {
            double *g = side ? gm : gp, *L = side ? Lm : Lp;
            z[j] = zj + (side ? -hstep : hstep);
            cb_g(n, z, TRUE, m, g, &s);
            cb_grad_f(n, z, TRUE, L, &s);
            cb_jac(n, z, TRUE, m, nj, NULL, NULL, jv, &s);
            for (int i = 0; i < n; i++)
                L[i] *= sigma;
            for (int k = 0; k < nj; k++)
                L[ci[k]] += lam[ri[k]] * jv[k];
        }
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
    double f1, f2;
    cb_grad_f(n, z, TRUE, Lp, &s);
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        z[j] = zj + hstep;
        cb_f(n, z, TRUE, &f1, &s);
        z[j] = zj - hstep;
        cb_f(n, z, TRUE, &f2, &s);
        z[j] = zj;
        worst = fmax(worst, fabs((f1 - f2) / (2 * hstep) - Lp[j]) / fmax(1, fabs(Lp[j])));
    }
    nlp_free(&s);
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
