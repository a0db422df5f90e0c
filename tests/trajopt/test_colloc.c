/* Hermite-Simpson collocation on Ipopt against problems with known optima
 * (docs/physics.md §2.7) and the NLP's derivatives against central differences. */
#include "check.h"
#include "colloc.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* ------------------------------------------------------------------ */
/* x'' = u: states (position, velocity), one control */

static void di_f(void *ctx, const double *x, const double *u, double *f)
{
    (void)ctx;
    f[0] = x[1];
    f[1] = u[0];
}
static void di_jac(void *ctx, const double *x, const double *u, double *J)
{
    (void)ctx, (void)x, (void)u;
    memset(J, 0, sizeof(double) * 6);
    J[0 * 3 + 1] = 1;
    J[1 * 3 + 2] = 1;
}
static void di_hess(void *ctx, const double *x, const double *u, const double *lam, double *H)
{
    (void)ctx, (void)x, (void)u, (void)lam;
    memset(H, 0, sizeof(double) * 9);
}
/* Bryson-Denham: L1 = u^2 / 2 */
static void bd_cost(void *ctx, const double *x, const double *u, double L[2], double *grad,
                    double *hess)
{
    (void)ctx, (void)x;
    L[0] = 0.5 * u[0] * u[0];
    L[1] = 0;
    memset(grad, 0, sizeof(double) * 6);
    grad[2] = u[0];
    if (hess) {
        memset(hess, 0, sizeof(double) * 18);
        hess[2 * 3 + 2] = 1;
    }
}

static struct ocp double_integrator(double d, double ulo, double uhi, double tfmax, double *xf,
                                    double *x0)
{
    static double uL[1], uH[1], xs[2], us[1] = {1};
    uL[0] = ulo;
    uH[0] = uhi;
    x0[0] = x0[1] = 0;
    xf[0] = d;
    xf[1] = 0;
    xs[0] = d;
    xs[1] = sqrt(d * uhi);
    struct ocp o = {.nx = 2,
                    .nu = 1,
                    .f = di_f,
                    .jac = di_jac,
                    .hess = di_hess,
                    .c_time = 1,
                    .u_lo = uL,
                    .u_hi = uH,
                    .x0_lo = x0,
                    .x0_hi = x0,
                    .xf_lo = xf,
                    .xf_hi = xf,
                    .tf_lo = 0.01,
                    .tf_hi = tfmax,
                    .x_scale = xs,
                    .u_scale = us,
                    .tf_scale = 2 * sqrt(d / uhi)};
    return o;
}

static double solve_tf(struct ocp *o, int N, double tf0, struct colloc *c)
{
    struct err e;
    if (colloc_init(c, o, N, NULL, &e)) {
        printf("# %s\n", e.msg);
        return NAN;
    }
    c->tf = tf0;
    if (colloc_solve(o, c, NULL, &e)) {
        printf("# %s\n", e.msg);
        return NAN;
    }
    return c->tf;
}

static void test_double_integrator(void)
{
    double x0[2], xf[2];
    struct ocp o = double_integrator(1, -1, 1, 10, xf, x0);
    struct colloc c;
    double tf = solve_tf(&o, 20, 3, &c);
    /* switch at T/2 falls on node 10: the discretisation is exact */
    CHECK_NEAR(tf, 2.0, 1e-6, "double integrator d = 1, a = 1: T* = 2");
    CHECK(c.iterations > 0 && c.status == 0, "Ipopt solved it");
    double x[2], u[1];
    colloc_eval(&o, &c, 0.5, x, u);
    CHECK_NEAR(x[0], 0.125, 1e-6, "position at t = 0.5 from the interpolant: t^2/2");
    CHECK_NEAR(x[1], 0.5, 1e-6, "velocity at t = 0.5");
    CHECK_NEAR(u[0], 1, 1e-6, "control at t = 0.5: full acceleration");
    colloc_eval(&o, &c, 1.5, x, u);
    CHECK_NEAR(x[0], 1 - 0.125, 1e-6, "position at t = 1.5");
    CHECK_NEAR(u[0], -1, 1e-6, "control at t = 1.5: full braking");
    struct err e;
    double errs[2];
    double w = colloc_simulate(&o, &c, errs, &e);
    CHECK(w >= 0 && w < 1e-6, "forward integration of the controls reproduces the states");
    CHECK(colloc_defect(&o, &c) < 1e-8, "defects below 1e-8");
    colloc_free(&c);

    /* d = 4, a = 2: T* = 2 sqrt(2) */
    o = double_integrator(4, -2, 2, 10, xf, x0);
    tf = solve_tf(&o, 40, 2, &c);
    CHECK_NEAR(tf, 2 * sqrt(2.0), 1e-6, "double integrator d = 4, a = 2: T* = 2 sqrt 2");
    colloc_free(&c);
}

/* colloc_options.progress: every iteration, in order, the last one the
 * solve's count; colloc itself writes nothing to stdout or stderr. */
struct progress_log {
    int calls, last, in_order;
};

static void log_progress(void *ctx, int iter, int restoration, double objective, double constr_viol)
{
    (void)restoration, (void)objective, (void)constr_viol;
    struct progress_log *pl = ctx;
    pl->in_order = pl->in_order && iter == pl->last + 1;
    pl->last = iter;
    pl->calls++;
}

static void test_progress(void)
{
    double x0[2], xf[2];
    struct ocp o = double_integrator(1, -1, 1, 10, xf, x0);
    struct colloc c;
    struct err e;
    struct progress_log pl = {0, -1, 1};
    struct colloc_options opt = {.progress = log_progress, .progress_ctx = &pl};
    FILE *sink = tmpfile();
    int fd = sink ? fileno(sink) : -1, keep_out = dup(1), keep_err = dup(2);
    fflush(stdout);
    int ok = fd >= 0 && keep_out >= 0 && keep_err >= 0 && dup2(fd, 1) >= 0 && dup2(fd, 2) >= 0;
    int rc = -1;
    if (ok && colloc_init(&c, &o, 20, NULL, &e) == 0) {
        c.tf = 3;
        rc = colloc_solve(&o, &c, &opt, &e);
    }
    fflush(stdout);
    dup2(keep_out, 1), dup2(keep_err, 2);
    off_t written = fd >= 0 ? lseek(fd, 0, SEEK_END) : -1;
    if (sink) fclose(sink);
    if (keep_out >= 0) close(keep_out);
    if (keep_err >= 0) close(keep_err);
    CHECK(ok && rc == 0, "a solve with a progress callback");
    CHECK(pl.in_order && pl.calls == c.iterations + 1 && pl.last == c.iterations,
          "progress: iterations 0 .. the solve's count, in order");
    CHECK(written == 0, "colloc_solve writes nothing to stdout or stderr");
    if (rc == 0) colloc_free(&c);
}

static void test_bang_bang(void)
{
    double x0[2], xf[2];
    struct ocp o = double_integrator(300, -2, 1, 35, xf, x0);
    o.tf_lo = 0;
    static const int Ns[] = {10, 20, 40, 80};
    static const double want[] = {3.8e-2, 9.4e-3, 2.3e-3, 5.9e-4};
    double prev = NAN;
    for (int i = 0; i < 4; i++) {
        struct colloc c;
        double tf = solve_tf(&o, Ns[i], 25, &c);
        char what[128];
        snprintf(what, sizeof what, "BangBang N = %d: t_f - 30 = %.3g (docs/physics.md 2.7: %.2g)",
                 Ns[i], tf - 30, want[i]);
        /* the switch at t = 20 is off the nodes: O(h^2), within 30 % of the
         * published sequence */
        CHECK(tf > 30 && fabs(tf - 30 - want[i]) < 0.3 * want[i], what);
        if (i > 0) {
            double r = prev / (tf - 30);
            snprintf(what, sizeof what, "BangBang error ratio N = %d -> %d: %.2f (O(h^2): 4)",
                     Ns[i - 1], Ns[i], r);
            CHECK(r > 3 && r < 5, what);
        }
        prev = tf - 30;
        double x[2];
        colloc_eval(&o, &c, 20, x, NULL);
        if (i == 3)
            CHECK_NEAR(x[1], 20, 0.2,
                       "BangBang N = 80: v_max = 20 at the switch (one interval: 0.375 m/s)");
        colloc_free(&c);
    }
}

static void test_bryson_denham(void)
{
    static double x0[2] = {0, 1}, xf[2] = {0, -1}, xl[2] = {-1e19, -1e19}, xh[2] = {1.0 / 9, 1e19},
                  xs[2] = {0.1, 1}, us[1] = {5};
    struct ocp o = {.nx = 2,
                    .nu = 1,
                    .f = di_f,
                    .jac = di_jac,
                    .hess = di_hess,
                    .cost = bd_cost,
                    .c_time = 0,
                    .x_lo = xl,
                    .x_hi = xh,
                    .x0_lo = x0,
                    .x0_hi = x0,
                    .xf_lo = xf,
                    .xf_hi = xf,
                    .tf_lo = 1,
                    .tf_hi = 1,
                    .x_scale = xs,
                    .u_scale = us,
                    .tf_scale = 1};
    for (int N = 30; N <= 120; N *= 2) {
        struct colloc c;
        struct err e;
        colloc_init(&c, &o, N, NULL, &e);
        c.tf = 1;
        int rc = colloc_solve(&o, &c, NULL, &e);
        char what[128];
        snprintf(what, sizeof what, "Bryson-Denham l = 1/9, N = %d: J = %.6f (J* = 4)", N,
                 c.objective);
        /* x is piecewise cubic in t (the arcs' u is linear or 0): HS is
         * nearly exact, limited by the arc junctions falling between nodes */
        CHECK(rc == 0 && fabs(c.objective - 4) < 1e-4, what);
        colloc_free(&c);
    }
}

/* ------------------------------------------------------------------ */
/* A nonlinear problem with every term, for the derivative check */

static void nl_f(void *ctx, const double *x, const double *u, double *f)
{
    (void)ctx;
    f[0] = x[1] * x[1] + sin(x[0]) * u[0];
    f[1] = exp(0.3 * x[0]) * u[1] - x[0] * x[1] * u[0];
}
static void nl_jac(void *ctx, const double *x, const double *u, double *J)
{
    (void)ctx;
    J[0] = cos(x[0]) * u[0];
    J[1] = 2 * x[1];
    J[2] = sin(x[0]);
    J[3] = 0;
    J[4] = 0.3 * exp(0.3 * x[0]) * u[1] - x[1] * u[0];
    J[5] = -x[0] * u[0];
    J[6] = -x[0] * x[1];
    J[7] = exp(0.3 * x[0]);
}
static void nl_hess(void *ctx, const double *x, const double *u, const double *l, double *H)
{
    (void)ctx;
    memset(H, 0, sizeof(double) * 16);
    /* f0: d2/dx0^2 = -sin x0 u0, d2/dx1^2 = 2, d2/dx0 du0 = cos x0 */
    H[0] += l[0] * -sin(x[0]) * u[0];
    H[5] += l[0] * 2;
    H[2] += l[0] * cos(x[0]);
    H[8] += l[0] * cos(x[0]);
    /* f1: d2/dx0^2 = 0.09 e u1, dx0 du1 = 0.3 e, dx0 dx1 = -u0, dx0 du0 = -x1, dx1 du0 = -x0 */
    double ex = exp(0.3 * x[0]);
    H[0] += l[1] * 0.09 * ex * u[1];
    H[3] += l[1] * 0.3 * ex;
    H[12] += l[1] * 0.3 * ex;
    H[1] += l[1] * -u[0];
    H[4] += l[1] * -u[0];
    H[2] += l[1] * -x[1];
    H[8] += l[1] * -x[1];
    H[6] += l[1] * -x[0];
    H[9] += l[1] * -x[0];
}
static void nl_g(void *ctx, const double *x, const double *u, double *g)
{
    (void)ctx;
    g[0] = x[0] * x[0] * u[1] + u[0];
}
static void nl_gjac(void *ctx, const double *x, const double *u, double *J)
{
    (void)ctx;
    J[0] = 2 * x[0] * u[1];
    J[1] = 0;
    J[2] = 1;
    J[3] = x[0] * x[0];
}
static void nl_ghess(void *ctx, const double *x, const double *u, const double *l, double *H)
{
    (void)ctx;
    memset(H, 0, sizeof(double) * 16);
    H[0] = l[0] * 2 * u[1];
    H[3] = H[12] = l[0] * 2 * x[0];
}
static void nl_cost(void *ctx, const double *x, const double *u, double L[2], double *g, double *H)
{
    (void)ctx;
    L[0] = x[0] * x[1] + u[1] * u[1];
    L[1] = u[0] * u[0] * x[0];
    double g1[4] = {x[1], x[0], 0, 2 * u[1]}, g2[4] = {u[0] * u[0], 0, 0, 2 * u[0] * x[0]};
    g2[2] = 2 * u[0] * x[0];
    g2[3] = 0;
    memcpy(g, g1, sizeof g1);
    memcpy(g + 4, g2, sizeof g2);
    if (H) {
        memset(H, 0, sizeof(double) * 32);
        H[1] = H[4] = 1;
        H[15] = 2;
        H[16 + 2] = H[16 + 8] = 2 * u[0];
        H[16 + 10] = 2 * x[0];
    }
}

static void test_derivatives(void)
{
    static const double one[2] = {1, 1}, glo[1] = {-1}, ghi[1] = {1};
    static const int steady[2] = {1, 0};
    struct ocp o = {.nx = 2,
                    .nu = 2,
                    .ng = 1,
                    .f = nl_f,
                    .jac = nl_jac,
                    .hess = nl_hess,
                    .g = nl_g,
                    .gjac = nl_gjac,
                    .ghess = nl_ghess,
                    .g_lo = glo,
                    .g_hi = ghi,
                    .g_scale = one,
                    .cost = nl_cost,
                    .c_time = 0.7,
                    .steady = steady,
                    .tf_lo = 0,
                    .tf_hi = 10,
                    .x_scale = one,
                    .u_scale = one,
                    .tf_scale = 1};
    struct colloc c;
    struct err e;
    colloc_init(&c, &o, 3, NULL, &e);
    for (int i = 0; i < 7 * 4; i++)
        c.z[i] = 0.3 + 0.1 * sin(1.7 * i);
    c.tf = 1.3;
    double w = colloc_check_derivatives(&o, &c, 0.8, NULL);
    char what[96];
    snprintf(what, sizeof what, "NLP Jacobian, gradient, Hessian vs central differences: %.2g", w);
    CHECK(w < 1e-6, what);
    /* a wrong model Hessian must be caught */
    o.hess = di_hess;
    CHECK(colloc_check_derivatives(&o, &c, 0.8, NULL) > 1e-3, "a wrong Hessian is detected");
    colloc_free(&c);
    int n, m, nj, nh;
    double x0[2], xf[2];
    struct ocp q = double_integrator(1, -1, 1, 10, xf, x0);
    colloc_sizes(&q, 50, &n, &m, &nj, &nh);
    CHECK(n == 50 * 7 + 3 && m == 200 + 49,
          "sizes: N (2 nz + 1) + nz variables (t_f per interval), 2 N nx defects, N - 1 ties");
}

int main(void)
{
    test_derivatives();
    test_double_integrator();
    test_progress();
    test_bang_bang();
    test_bryson_denham();
    return check_done();
}
