/* colloc_ipopt: colloc_solve, the transcription of colloc_nlp.h handed to
 * Ipopt through its C interface: the evaluation callbacks, the options and
 * scaling, and the solve with Ipopt's own output kept off stdout. */
#include "colloc_nlp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <IpStdCInterface.h>

_Static_assert(sizeof(Index) == sizeof(int) && sizeof(Number) == sizeof(double),
               "Ipopt's Index and Number are int and double");
_Static_assert((int)Solve_Succeeded == COLLOC_SOLVED &&
                   (int)Solved_To_Acceptable_Level == COLLOC_ACCEPTABLE,
               "colloc's statuses are Ipopt's");

/* A bound beyond Ipopt's nlp_lower_bound_inf and nlp_upper_bound_inf
 * (-+1e19): no bound. */
#define IPOPT_INF 2e19

/* What Ipopt's callbacks see: the NLP and the caller's options. */
struct solve {
    struct nlp nlp;
    const struct colloc_options *opt;
    int iterations; /* the last iteration Ipopt reported */
};

static Bool cb_f(Index n, Number *z, Bool new_x, Number *obj, UserDataPtr user)
{
    (void)n;
    *obj = nlp_objective(&((struct solve *)user)->nlp, z, new_x);
    return TRUE;
}

static Bool cb_grad_f(Index n, Number *z, Bool new_x, Number *grad, UserDataPtr user)
{
    (void)n;
    nlp_gradient(&((struct solve *)user)->nlp, z, new_x, grad);
    return TRUE;
}

static Bool cb_g(Index n, Number *z, Bool new_x, Index m, Number *g, UserDataPtr user)
{
    (void)n;
    (void)m;
    nlp_constraints(&((struct solve *)user)->nlp, z, new_x, g);
    return TRUE;
}

static Bool cb_jac(Index n, Number *z, Bool new_x, Index m, Index nele, Index *iRow, Index *jCol,
                   Number *val, UserDataPtr user)
{
    (void)n;
    (void)m;
    return nlp_jacobian(&((struct solve *)user)->nlp, z, new_x, iRow, jCol, val) == nele;
}

static Bool cb_hess(Index n, Number *z, Bool new_x, Number sigma, Index m, Number *lam,
                    Bool new_lambda, Index nele, Index *iRow, Index *jCol, Number *val,
                    UserDataPtr user)
{
    (void)n;
    (void)m;
    (void)new_lambda;
    return nlp_hessian(&((struct solve *)user)->nlp, z, new_x, sigma, lam, iRow, jCol, val) == nele;
}

static Bool cb_progress(Index mode, Index iter, Number obj, Number inf_pr, Number inf_du, Number mu,
                        Number d_norm, Number reg, Number alpha_du, Number alpha_pr, Index ls,
                        UserDataPtr user)
{
    (void)inf_du, (void)mu, (void)d_norm, (void)reg, (void)alpha_du, (void)alpha_pr, (void)ls;
    struct solve *sv = user;
    sv->iterations = iter;
    if (sv->opt->progress)
        sv->opt->progress(sv->opt->progress_ctx, (int)iter, mode != 0, obj, inf_pr);
    return TRUE;
}

const char *colloc_status_text(int st)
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

/* Ipopt's options (never an ipopt.opt file), and the NLP's scaling xs, gs. */
static void set_options(IpoptProblem ip, const struct ocp *o, const struct colloc_options *opt,
                        double *xs, double *gs)
{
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
}

/* The entries flagged in the derivative checker's report, or -1 if it did
 * not run. */
static int count_flagged(const char *path)
{
    FILE *fp = fopen(path, "r");
    char line[512];
    int ran = 0, flagged = 0;
    while (fp && fgets(line, sizeof line, fp)) {
        if (strstr(line, "derivative checker")) ran = 1;
        if (line[0] == '*' && line[1] == ' ') flagged++;
    }
    if (fp) fclose(fp);
    return ran ? flagged : -1;
}

/* IpoptSolve from z, with fd 1 pointed at stderr: Ipopt writes to stdout,
 * the record stream. */
static int solve_off_stdout(IpoptProblem ip, double *z, double *obj, struct solve *sv,
                            enum ApplicationReturnStatus *st, struct err *e)
{
    fflush(stdout);
    int keep = dup(1);
    if (keep < 0 || dup2(2, 1) < 0) return err_set(e, "cannot redirect Ipopt's output");
    *st = IpoptSolve(ip, z, NULL, obj, NULL, NULL, NULL, sv);
    fflush(stdout);
    dup2(keep, 1);
    close(keep);
    return 0;
}

int colloc_solve(const struct ocp *o, struct colloc *c, const struct colloc_options *opt,
                 struct err *e)
{
    static const struct colloc_options none = {0};
    struct solve sv = {.opt = opt ? opt : &none};
    opt = sv.opt;
    nlp_init(&sv.nlp, o, c);
    const struct nlp *s = &sv.nlp;
    int n = s->n, m = s->m;
    double *xl = xcalloc(n, sizeof(double)), *xu = xcalloc(n, sizeof(double));
    double *gl = xcalloc(m, sizeof(double)), *gu = xcalloc(m, sizeof(double));
    double *xs = xcalloc(n, sizeof(double)), *gs = xcalloc(m, sizeof(double));
    double *z = xcalloc(n, sizeof(double));
    nlp_bounds(s, IPOPT_INF, xl, xu, gl, gu, xs, gs);
    nlp_pack(s, c, z);
    /* start inside the bounds */
    for (int j = 0; j < n; j++)
        z[j] = fmin(fmax(z[j], xl[j]), xu[j]);

    IpoptProblem ip = CreateIpoptProblem(n, xl, xu, m, gl, gu, s->nnz_jac, s->nnz_hess, 0, cb_f,
                                         cb_g, cb_grad_f, cb_jac, cb_hess);
    int rc = 0;
    double obj = 0;
    enum ApplicationReturnStatus st = Internal_Error;
    if (!ip) {
        rc = err_set(e, "Ipopt refused the problem (%d variables, %d constraints)", n, m);
        goto out;
    }
    set_options(ip, o, opt, xs, gs);
    clock_t c0 = clock();
    if ((rc = solve_off_stdout(ip, z, &obj, &sv, &st, e)) < 0) goto out;
    nlp_unpack(s, z, c);
    c->derivative_errors =
        opt->derivative_test_file ? count_flagged(opt->derivative_test_file) : -1;
    c->status = st;
    c->objective = obj;
    c->constr_viol = colloc_defect(o, c);
    c->iterations = sv.iterations;
    c->cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (st != Solve_Succeeded && st != Solved_To_Acceptable_Level)
        rc = err_set(e, "Ipopt failed: %s (status %d)", colloc_status_text(st), (int)st);
out:
    if (ip) FreeIpoptProblem(ip);
    free(xl), free(xu), free(gl), free(gu), free(xs), free(gs), free(z);
    nlp_free(&sv.nlp);
    return rc;
}
