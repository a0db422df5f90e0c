/* colloc: Hermite-Simpson direct collocation (separated form) with free final
 * time, solved by Ipopt with exact sparse first and second derivatives
 * (docs/physics.md §2.4-2.6).
 *
 * The problem is stated in physical units through callbacks; the mesh lives
 * on normalised time tau = t / t_f in [0, 1].  NLP variables are the states
 * and controls at the N + 1 nodes and N midpoints, then t_f:
 *   z = (x_0 u_0 | x_.5 u_.5 | x_1 u_1 | ... | x_N u_N | t_f),
 * point 2k is node k, point 2k + 1 the midpoint of interval k.
 *
 * The cost is J = c_time t_f + t_f int_0^1 L1 dtau + t_f^2 int_0^1 L2 dtau,
 * integrated by Simpson's rule: L1 carries a Lagrange term in time
 * (int L1 dt), L2 the seed's input damping t_f int L2 dt (Eq. 25). */
#ifndef TRAJOPT_COLLOC_H
#define TRAJOPT_COLLOC_H

#include "err.h"

#define COLLOC_MAX_NZ 16 /* states plus controls of one point */

struct ocp {
    int nx, nu, ng; /* states, controls, path constraints per point */
    void *ctx;
    /* dynamics dx/dt = f(x, u); J is nx x (nx + nu) row-major, d f_i/d z_j;
     * H is (nx + nu)^2 full symmetric, sum_i lam_i d^2 f_i / dz dz. */
    void (*f)(void *ctx, const double *x, const double *u, double *f);
    void (*jac)(void *ctx, const double *x, const double *u, double *J);
    void (*hess)(void *ctx, const double *x, const double *u, const double *lam, double *H);
    /* path constraints g_lo <= g(x, u) <= g_hi at every node and midpoint
     * (ng may be 0, then these are unused); layouts as for f. */
    void (*g)(void *ctx, const double *x, const double *u, double *g);
    void (*gjac)(void *ctx, const double *x, const double *u, double *J);
    void (*ghess)(void *ctx, const double *x, const double *u, const double *lam, double *H);
    const double *g_lo, *g_hi, *g_scale;
    /* structural nonzeros (1) of d f/dz (nx x nz), d g/dz (ng x nz) and of
     * the point Hessians of f, g and the costs together (nz x nz,
     * symmetric); NULL: dense.  An entry left out must be zero everywhere. */
    const unsigned char *jac_pattern, *gjac_pattern, *hess_pattern;
    /* running costs L[0] = L1, L[1] = L2 with gradients grad[0..nz) and
     * [nz..2nz), Hessians hess[0..nz^2) and [nz^2..2nz^2) (full); NULL: none */
    void (*cost)(void *ctx, const double *x, const double *u, double L[2], double *grad,
                 double *hess);
    double c_time;
    double obj_scale; /* typical inverse magnitude of J for Ipopt (0: 1) */
    /* bounds along the path, and at the first and last node (these replace
     * the path bounds there; equal bounds fix a value) */
    const double *x_lo, *x_hi, *u_lo, *u_hi;
    const double *x0_lo, *x0_hi, *xf_lo, *xf_hi;
    /* steady[i] != 0: f_i(x_N, u_N) = 0 at the final node; NULL: none */
    const int *steady;
    double tf_lo, tf_hi;
    /* typical magnitudes of states, controls, t_f: the NLP is scaled by them */
    const double *x_scale, *u_scale;
    double tf_scale;
};

struct colloc {
    int N;       /* intervals */
    int nz;      /* nx + nu */
    double *tau; /* N + 1 node times in [0, 1], increasing, tau_0 = 0, tau_N = 1 */
    double *z;   /* (2N + 1) points x nz */
    double tf;
    /* after colloc_solve */
    int status, iterations;
    double objective, constr_viol, cpu_s;
    int derivative_errors; /* entries Ipopt's derivative checker flagged; -1 if it did not run */
};

struct colloc_options {
    double tol;        /* Ipopt tol (default 1e-9 if 0) */
    double constr_tol; /* Ipopt constr_viol_tol (default 1e-8 if 0) */
    int max_iter;      /* default 3000 if 0 */
    double max_cpu_s;  /* default 600 if 0 */
    /* not NULL: called after every Ipopt iteration with its number, 1 in
     * the restoration phase, the objective and the constraint violation */
    void (*progress)(void *ctx, int iter, int restoration, double objective, double constr_viol);
    void *progress_ctx;
    int print_level; /* > 0: Ipopt's own log at this level, on stderr */
    /* not NULL: Ipopt's own derivative checker (second order) runs at the
     * start point, its report goes to this file, and colloc_solve counts the
     * entries it flags into c->derivative_errors */
    const char *derivative_test_file;
};

/* Allocates N intervals on a uniform mesh (tau NULL) or the given nodes.
 * z is zeroed; tf = tf_scale. */
int colloc_init(struct colloc *c, const struct ocp *o, int N, const double *tau, struct err *e);
void colloc_free(struct colloc *c);

static inline double *colloc_node(struct colloc *c, int k)
{
    return c->z + (size_t)2 * k * c->nz;
}
static inline double *colloc_mid(struct colloc *c, int k)
{
    return c->z + (size_t)(2 * k + 1) * c->nz;
}

/* Number of NLP variables, constraints, Jacobian and Hessian nonzeros. */
void colloc_sizes(const struct ocp *o, int N, int *n, int *m, int *nnz_jac, int *nnz_hess);

/* Bounded work: the size of the solve on N intervals, the nonzeros of the
 * KKT matrix Ipopt factors (its diagonal, n + m, and the nonzeros of the
 * constraint Jacobian and of the Lagrangian Hessian). */
#define COLLOC_WORK_UNIT "KKT nonzeros"
double colloc_work(const struct ocp *o, int N);

/* Solves from the guess in c (states, controls, t_f) and leaves the
 * solution there.  Status COLLOC_SOLVED and COLLOC_ACCEPTABLE return 0 (the
 * caller may warn of the second); any other status fails with Ipopt's
 * reason.  Ipopt never writes to stdout; colloc prints nothing. */
enum { COLLOC_SOLVED = 0, COLLOC_ACCEPTABLE = 1 };
int colloc_solve(const struct ocp *o, struct colloc *c, const struct colloc_options *opt,
                 struct err *e);

/* Ipopt's status st in words. */
const char *colloc_status_text(int st);

/* State and control at time t in [0, t_f] from the solution's own
 * interpolants: the cubic Hermite polynomial in x per interval (through
 * x_k, x_k+.5, x_k+1), the quadratic through u_k, u_k+.5, u_k+1. */
void colloc_eval(const struct ocp *o, const struct colloc *c, double t, double *x, double *u);

/* Integrates dx/dt = f(x, u(t)) from x_0 with the interpolated controls
 * (GSL odeiv2, Runge-Kutta-Prince-Dormand 8(9), adaptive, rel and abs tol
 * 1e-10 of the state scales) and returns in err[i] the largest difference
 * from the collocated x_i at the nodes divided by x_scale[i]; the largest of
 * these is the return value, or -1 with e set if the integrator failed. */
double colloc_simulate(const struct ocp *o, const struct colloc *c, double *err, struct err *e);

/* Fills fine (N_fine intervals, already initialised) from coarse by
 * interpolation: a warm start on a finer mesh. */
void colloc_resample(const struct ocp *o, const struct colloc *coarse, struct colloc *fine);

/* Largest scaled defect of the collocation constraints (a check). */
double colloc_defect(const struct ocp *o, const struct colloc *c);

/* The largest error, relative to max(1, |value|), of the NLP's analytic
 * constraint Jacobian, objective gradient and Lagrangian Hessian (objective
 * factor sigma, multipliers lambda, or a fixed pattern if NULL) against
 * central differences at the point in c.  For tests: O(n^2) memory. */
double colloc_check_derivatives(const struct ocp *o, const struct colloc *c, double sigma,
                                const double *lambda);

#endif
