/* colloc: the mesh, and the Hermite-Simpson transcription of the problem as
 * an NLP (colloc_nlp.h): variables, constraints, the structure and values of
 * their derivatives, and a check of these by differences.  The Ipopt driver
 * is colloc_ipopt.c, the solution's interpolants and checks
 * colloc_solution.c. */
#include "colloc_nlp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Layout */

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
    if (b == 1 && part == 0) return j == i;
    return jnz(o, i, j) || (b != 1 && j == i);
}

int colloc_init(struct colloc *c, const struct ocp *o, int N, const double *tau, struct err *e)
{
    memset(c, 0, sizeof *c);
    if (N < 1) return err_set(e, "collocation needs at least one interval, not %d", N);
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
static int off_T(int nz, int k)
{
    return k * (2 * nz + 1) + nz;
}

static double point_weight(int b, double dt)
{
    return (b == 1 ? 4 : 1) * dt / 6;
}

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

void nlp_init(struct nlp *s, const struct ocp *o, struct colloc *c)
{
    *s = (struct nlp){
        .o = o, .c = c, .nx = o->nx, .nu = o->nu, .nz = o->nx + o->nu, .P = npoints(c->N)};
    colloc_sizes(o, c->N, &s->n, &s->m, &s->nnz_jac, &s->nnz_hess);
    int P = s->P, nx = s->nx, nz = s->nz;
    s->F = xcalloc((size_t)P * nx, sizeof(double));
    s->J = xcalloc((size_t)P * nx * nz, sizeof(double));
    s->G = xcalloc((size_t)P * o->ng + 1, sizeof(double));
    s->GJ = xcalloc((size_t)P * o->ng * nz + 1, sizeof(double));
    s->cost = xcalloc((size_t)2 * P, sizeof(double));
    s->cgrad = xcalloc((size_t)2 * P * nz, sizeof(double));
    s->omega = xcalloc((size_t)P * nx, sizeof(double));
}

void nlp_free(struct nlp *s)
{
    free(s->F), free(s->J), free(s->G), free(s->GJ), free(s->cost), free(s->cgrad);
    free(s->omega);
}

void nlp_pack(const struct nlp *s, const struct colloc *c, double *z)
{
    for (int p = 0; p < s->P; p++)
        memcpy(z + off_point(s->nz, p), c->z + p * s->nz, sizeof(double) * s->nz);
    for (int k = 0; k < c->N; k++)
        z[off_T(s->nz, k)] = c->tf;
}

void nlp_unpack(const struct nlp *s, const double *z, struct colloc *c)
{
    for (int p = 0; p < s->P; p++)
        memcpy(c->z + p * s->nz, z + off_point(s->nz, p), sizeof(double) * s->nz);
    c->tf = z[off_T(s->nz, 0)];
}

static double bound(const double *override, const double *path, int i, double inf)
{
    if (override) return override[i];
    return path ? path[i] : inf;
}

void nlp_bounds(const struct nlp *s, double inf, double *xl, double *xu, double *gl, double *gu,
                double *xs, double *gs)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, P = s->P, N = s->c->N;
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
        if (o->steady[i]) gs[row++] = o->tf_scale / o->x_scale[i];
}

static void eval_points(struct nlp *s, const double *z, int new_x, int jac)
{
    const struct ocp *o = s->o;
    if (new_x || s->xcur != z) s->have_f = s->have_j = 0;
    s->xcur = z;
    if (!s->have_f) {
        for (int p = 0; p < s->P; p++) {
            const double *x = z + off_point(s->nz, p), *u = x + s->nx;
            o->f(o->ctx, x, u, s->F + p * s->nx);
            if (o->ng) o->g(o->ctx, x, u, s->G + p * o->ng);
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
            if (o->ng) o->gjac(o->ctx, x, u, s->GJ + p * o->ng * s->nz);
            if (o->cost) {
                double L[2];
                o->cost(o->ctx, x, u, L, s->cgrad + 2 * p * s->nz, NULL);
            }
        }
        s->have_j = 1;
    }
}

double nlp_objective(struct nlp *s, const double *z, int new_x)
{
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
    return J;
}

void nlp_gradient(struct nlp *s, const double *z, int new_x, double *grad)
{
    int nz = s->nz;
    eval_points(s, z, new_x, 1);
    memset(grad, 0, sizeof(double) * s->n);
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
}

void nlp_constraints(struct nlp *s, const double *z, int new_x, double *g)
{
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
        if (o->steady[i]) g[row++] = s->F[(s->P - 1) * nx + i];
}

/* One Jacobian entry: its place on the structure pass, its value after. */
struct jw {
    int *iRow, *jCol;
    double *val;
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

/* The 2 nx defect rows of interval k from row on: Hermite, then Simpson. */
static void jac_defects(struct nlp *s, struct jw *w, const double *z, int k, int row)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, it = off_T(nz, k), structure = w->iRow != NULL;
    double dt = s->c->tau[k + 1] - s->c->tau[k], h = structure ? 0 : z[it] * dt;
    const double *fa = s->F + 2 * k * nx, *fm = fa + nx, *fb = fm + nx;
    for (int part = 0; part < 2; part++)
        for (int i = 0; i < nx; i++, row++) {
            for (int b = 0; b < 3; b++) {
                int p = 2 * k + b, op = off_point(nz, p);
                const double *Jp = s->J + p * nx * nz;
                for (int j = 0; j < nz; j++) {
                    if (!defect_nz(o, part, b, i, j)) continue;
                    double d = (j == i), Jv = structure ? 0 : Jp[i * nz + j], v;
                    if (part == 0) /* Hermite */
                        v = b == 0 ? -0.5 * d - h / 8 * Jv : b == 1 ? d : -0.5 * d + h / 8 * Jv;
                    else /* Simpson */
                        v = b == 0 ? -d - h / 6 * Jv : b == 1 ? -4 * h / 6 * Jv : d - h / 6 * Jv;
                    put(w, row, op + j, v);
                }
            }
            double vT =
                part == 0 ? -dt / 8 * (fa[i] - fb[i]) : -dt / 6 * (fa[i] + 4 * fm[i] + fb[i]);
            put(w, row, it, structure ? 0 : vT);
        }
}

int nlp_jacobian(struct nlp *s, const double *z, int new_x, int *iRow, int *jCol, double *val)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, row = 0;
    struct jw w = {iRow, jCol, val, 0};
    if (!iRow) eval_points(s, z, new_x, 1);
    for (int k = 0; k < s->c->N; k++, row += 2 * nx)
        jac_defects(s, &w, z, k, row);
    for (int k = 0; k + 1 < s->c->N; k++, row++) {
        put(&w, row, off_T(nz, k), -1);
        put(&w, row, off_T(nz, k + 1), 1);
    }
    for (int p = 0; p < s->P; p++)
        for (int r = 0; r < o->ng; r++, row++)
            for (int j = 0; j < nz; j++)
                if (gnz(o, r, j))
                    put(&w, row, off_point(nz, p) + j, iRow ? 0 : s->GJ[(p * o->ng + r) * nz + j]);
    for (int i = 0; o->steady && i < nx; i++) {
        if (!o->steady[i]) continue;
        int p = s->P - 1;
        for (int j = 0; j < nz; j++)
            if (jnz(o, i, j))
                put(&w, row, off_point(nz, p) + j, iRow ? 0 : s->J[(p * nx + i) * nz + j]);
        row++;
    }
    return w.e;
}

/* Lower triangle: the larger index is the row. */
static void put_sym(struct jw *w, int a, int b, double v)
{
    put(w, a > b ? a : b, a > b ? b : a, v);
}

/* The defects' weights on the f Hessians: omega_p = sum_k T_k eta_kp, and
 * the steady rows' multipliers at the last point. */
static void hess_weights(struct nlp *s, const double *z, const double *lam, const double *lsteady)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, P = s->P, N = s->c->N;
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
            if (o->steady[i]) s->omega[(P - 1) * nx + i] += lsteady[r++];
}

/* The Hessian block of point p in its own (x, u), full: the dynamics'
 * (weighted by omega), the path constraints' (multipliers lg) and the
 * costs' in the intervals that hold p, with their T and weights. */
static void hess_point(struct nlp *s, const double *z, int p, double sigma, const double *lg,
                       double *H)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, N = s->c->N;
    const double *x = z + off_point(nz, p), *u = x + nx;
    double Hs[COLLOC_MAX_NZ * COLLOC_MAX_NZ];
    o->hess(o->ctx, x, u, s->omega + p * nx, H);
    if (o->ng) {
        o->ghess(o->ctx, x, u, lg + p * o->ng, Hs);
        for (int j = 0; j < nz * nz; j++)
            H[j] += Hs[j];
    }
    if (!o->cost) return;
    double L[2], grad[2 * COLLOC_MAX_NZ], Hc[2 * COLLOC_MAX_NZ * COLLOC_MAX_NZ];
    o->cost(o->ctx, x, u, L, grad, Hc);
    for (int side = 0; side < 2; side++) {
        int k = p % 2 ? p / 2 : p / 2 - 1 + side;
        if ((p % 2 && side) || k < 0 || k >= N) continue;
        int b = p - 2 * k;
        double T = z[off_T(nz, k)];
        double wq = sigma * point_weight(b, s->c->tau[k + 1] - s->c->tau[k]);
        for (int j = 0; j < nz * nz; j++)
            H[j] += wq * (T * Hc[j] + T * T * Hc[nz * nz + j]);
    }
}

/* T_k with the points of interval k, and T_k^2. */
static void hess_time(struct nlp *s, struct jw *w, const double *z, int k, double sigma,
                      const double *lam)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, it = off_T(nz, k), structure = w->iRow != NULL;
    double dt = s->c->tau[k + 1] - s->c->tau[k], T = structure ? 0 : z[it], tt = 0;
    const double *lh = structure ? NULL : lam + 2 * k * nx, *ls = structure ? NULL : lh + nx;
    for (int b = 0; b < 3; b++) {
        int p = 2 * k + b, op = off_point(nz, p);
        double wq = point_weight(b, dt), eta[COLLOC_MAX_NZ], grad[2 * COLLOC_MAX_NZ] = {0};
        double L[2] = {0, 0};
        if (!structure) {
            for (int i = 0; i < nx; i++)
                eta[i] = b == 0   ? -dt / 8 * lh[i] - dt / 6 * ls[i]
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
            if (!structure) {
                for (int i = 0; i < nx; i++)
                    v += eta[i] * s->J[(p * nx + i) * nz + j];
                v += sigma * wq * (grad[j] + 2 * T * grad[nz + j]);
            }
            put_sym(w, it, op + j, v);
        }
    }
    put(w, it, it, tt);
}

int nlp_hessian(struct nlp *s, const double *z, int new_x, double sigma, const double *lam,
                int *iRow, int *jCol, double *val)
{
    const struct ocp *o = s->o;
    int nx = s->nx, nz = s->nz, P = s->P, N = s->c->N;
    struct jw w = {iRow, jCol, val, 0};
    const double *lg = NULL;
    if (!iRow) {
        eval_points(s, z, new_x, 1);
        lg = lam + 2 * N * nx + (N - 1);
        hess_weights(s, z, lam, lg + P * o->ng);
    }
    for (int p = 0; p < P; p++) {
        int op = off_point(nz, p);
        double H[COLLOC_MAX_NZ * COLLOC_MAX_NZ] = {0};
        if (!iRow) hess_point(s, z, p, sigma, lg, H);
        for (int j = 0; j < nz; j++)
            for (int l = 0; l <= j; l++)
                if (hnz(o, j, l)) put(&w, op + j, op + l, H[j * nz + l]);
    }
    for (int k = 0; k < N; k++)
        hess_time(s, &w, z, k, sigma, lam);
    return w.e;
}

/* Central differences of the NLP's own functions against its analytic
 * derivatives at the point in c, with the given multipliers (or a fixed
 * pattern), and the T_k spread a little so that the ties are exercised. */
double colloc_check_derivatives(const struct ocp *o, const struct colloc *c, double sigma,
                                const double *lambda)
{
    struct nlp s;
    nlp_init(&s, o, (struct colloc *)c);
    int n = s.n, m = s.m, nj = s.nnz_jac, nh = s.nnz_hess;
    double *z = xcalloc(n, sizeof(double)), *lam = xcalloc(m, sizeof(double));
    int *ri = xcalloc(nj + nh, sizeof(int)), *ci = xcalloc(nj + nh, sizeof(int));
    double *jv = xcalloc(nj, sizeof(double)), *hv = xcalloc(nh, sizeof(double));
    double *gp = xcalloc(m, sizeof(double)), *gm = xcalloc(m, sizeof(double));
    double *Lp = xcalloc(n, sizeof(double)), *Lm = xcalloc(n, sizeof(double));
    double *Jd = xcalloc((size_t)m * n, sizeof(double)),
           *Hd = xcalloc((size_t)n * n, sizeof(double));
    nlp_pack(&s, c, z);
    for (int k = 0; k < c->N; k++)
        z[off_T(s.nz, k)] *= 1 + 0.01 * k;
    for (int i = 0; i < m; i++)
        lam[i] = lambda ? lambda[i] : (i % 2 ? -1.0 : 1.0) * (1 + 0.1 * (i % 7));
    nlp_jacobian(&s, z, 1, ri, ci, NULL);
    nlp_jacobian(&s, z, 1, NULL, NULL, jv);
    for (int k = 0; k < nj; k++)
        Jd[(size_t)ri[k] * n + ci[k]] += jv[k];
    int *hr = ri + nj, *hc = ci + nj;
    nlp_hessian(&s, z, 1, sigma, lam, hr, hc, NULL);
    nlp_hessian(&s, z, 1, sigma, lam, NULL, NULL, hv);
    double worst = 0;
    for (int k = 0; k < nh; k++) {
        if (hr[k] < hc[k]) worst = 1; /* not the lower triangle */
        Hd[(size_t)hr[k] * n + hc[k]] += hv[k];
        if (hr[k] != hc[k]) Hd[(size_t)hc[k] * n + hr[k]] += hv[k];
    }
    /* the Lagrangian's gradient sigma grad f + J' lam, differenced */
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        for (int side = 0; side < 2; side++) {
            double *g = side ? gm : gp, *L = side ? Lm : Lp;
            z[j] = zj + (side ? -hstep : hstep);
            nlp_constraints(&s, z, 1, g);
            nlp_gradient(&s, z, 1, L);
            nlp_jacobian(&s, z, 1, NULL, NULL, jv);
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
    nlp_gradient(&s, z, 1, Lp);
    for (int j = 0; j < n; j++) {
        double zj = z[j], hstep = 1e-6 * fmax(1, fabs(zj));
        z[j] = zj + hstep;
        double f1 = nlp_objective(&s, z, 1);
        z[j] = zj - hstep;
        double f2 = nlp_objective(&s, z, 1);
        z[j] = zj;
        worst = fmax(worst, fabs((f1 - f2) / (2 * hstep) - Lp[j]) / fmax(1, fabs(Lp[j])));
    }
    nlp_free(&s);
    free(z), free(lam), free(ri), free(ci), free(jv), free(hv), free(gp), free(gm);
    free(Lp), free(Lm), free(Jd), free(Hd);
    return worst;
}
