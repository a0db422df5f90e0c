/* colloc_nlp: the Hermite-Simpson transcription of colloc.h's problem as an
 * NLP (colloc.c): its variables with their bounds and scales, its objective
 * and constraints, and the structure and values of their derivatives, in
 * plain C types.  colloc_ipopt.c hands them to Ipopt; colloc.c's derivative
 * check calls them directly.  Private to trajopt/colloc*.c. */
#ifndef TRAJOPT_COLLOC_NLP_H
#define TRAJOPT_COLLOC_NLP_H

#include "colloc.h"

#include <string.h>

/* Points of a mesh of N intervals: its nodes and midpoints. */
static inline int npoints(int N)
{
    return 2 * N + 1;
}

static inline void *xcalloc(size_t n, size_t size)
{
    void *p = err_xrealloc(NULL, n * size);
    memset(p, 0, n * size);
    return p;
}

/* The NLP of one solve: sizes and the per-point values of the problem's
 * callbacks at the last point z they were asked at. */
struct nlp {
    const struct ocp *o;
    struct colloc *c;
    int nx, nu, nz, P, n, m;
    int nnz_jac, nnz_hess;
    double *F, *J;        /* per point: f (nx), Jacobian (nx * nz) */
    double *G, *GJ;       /* per point: g (ng), its Jacobian (ng * nz) */
    double *cost, *cgrad; /* per point: L1, L2; gradients (2 nz) */
    int have_f, have_j;
    const double *xcur;
    double *omega; /* scratch: per point, the weights of the f Hessians */
};

/* Sizes s for the problem o on c's mesh and allocates its scratch; nlp_free
 * frees it. */
void nlp_init(struct nlp *s, const struct ocp *o, struct colloc *c);
void nlp_free(struct nlp *s);

/* The NLP vector z (s->n) from c, and back. */
void nlp_pack(const struct nlp *s, const struct colloc *c, double *z);
void nlp_unpack(const struct nlp *s, const double *z, struct colloc *c);

/* Lower and upper bounds of the variables (xl, xu: s->n) and constraints
 * (gl, gu: s->m), and the scale factors Ipopt multiplies them by (xs, gs);
 * inf stands for no bound. */
void nlp_bounds(const struct nlp *s, double inf, double *xl, double *xu, double *gl, double *gu,
                double *xs, double *gs);

/* The objective, its gradient (s->n) and the constraints (s->m) at z;
 * new_x: z differs from the last call's. */
double nlp_objective(struct nlp *s, const double *z, int new_x);
void nlp_gradient(struct nlp *s, const double *z, int new_x, double *grad);
void nlp_constraints(struct nlp *s, const double *z, int new_x, double *g);

/* The constraint Jacobian and the lower triangle of the Lagrangian Hessian
 * (objective factor sigma, multipliers lam): with iRow, jCol not NULL their
 * structure (z, lam and val unused), else their values into val, in the
 * same order.  Both return the number of entries, s->nnz_jac and
 * s->nnz_hess. */
int nlp_jacobian(struct nlp *s, const double *z, int new_x, int *iRow, int *jCol, double *val);
int nlp_hessian(struct nlp *s, const double *z, int new_x, double sigma, const double *lam,
                int *iRow, int *jCol, double *val);

#endif
