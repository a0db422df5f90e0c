#include "flight.h"

#include "atmos.h"
#include "mapfile.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Callbacks: z = (x[NX], c[FU]) */

static void fl_f(void *ctx, const double *x, const double *u, double *f)
{
    const struct flight *fl = ctx;
    model_f(&fl->m, x, u, f);
}

static void fl_jac(void *ctx, const double *x, const double *u, double *J)
{
    const struct flight *fl = ctx;
    double Jm[NX][NZ];
    model_jacobian(&fl->m, x, u, Jm);
    memset(J, 0, sizeof(double) * NX * FZ);
    for (int i = 0; i < NX; i++)
        for (int j = 0; j < NZ; j++)
            J[i * FZ + j] = Jm[i][j];
}

static void fl_hess(void *ctx, const double *x, const double *u, const double *lam, double *H)
{
    const struct flight *fl = ctx;
    double Hm[NZ][NZ];
    model_hessian(&fl->m, x, u, lam, Hm);
    memset(H, 0, sizeof(double) * FZ * FZ);
    for (int i = 0; i < NZ; i++)
        for (int j = 0; j < NZ; j++)
            H[i * FZ + j] = Hm[i][j];
}

/* Glauert residual F = 2 l s - C_T with l = w_in/vt, mu = u/vt, lw = w/vt,
 * s = sqrt(mu^2 + (l - lw)^2), and its derivatives in (l, mu, lw). */
struct glauert {
    double F, dl, dmu, dlw;
    double ll, lmu, llw, mumu, mulw, lwlw;
};

static void glauert(double l, double mu, double lw, double ct, struct glauert *g)
{
    double d = l - lw, s = sqrt(mu * mu + d * d);
    if (s < 1e-12) s = 1e-12;
    double s3 = s * s * s;
    double sl = d / s, smu = mu / s, slw = -d / s;
    double sll = mu * mu / s3, smumu = d * d / s3, slmu = -d * mu / s3;
    double slwlw = mu * mu / s3, sllw = -mu * mu / s3, smulw = d * mu / s3;
    g->F = 2 * l * s - ct;
    g->dl = 2 * s + 2 * l * sl;
    g->dmu = 2 * l * smu;
    g->dlw = 2 * l * slw;
    g->ll = 4 * sl + 2 * l * sll;
    g->lmu = 2 * smu + 2 * l * slmu;
    g->llw = 2 * slw + 2 * l * sllw;
    g->mumu = 2 * l * smumu;
    g->mulw = 2 * l * smulw;
    g->lwlw = 2 * l * slwlw;
}

static int group_n(const struct flight *fl, int g)
{
    return g == 0 ? fl->m.n_front : fl->m.n_rear;
}

/* The map's power of one of group g's rotors at the state x (z's first NX
 * entries), with its gradient and Hessian in (u, w, C_T) where not NULL. */
static double map_power(const struct flight *fl, const double *z, int g, double grad[RMAP_DIM],
                        double H[RMAP_DIM][RMAP_DIM])
{
    double x[RMAP_DIM] = {z[X_U], z[X_W], z[group_ct[g]]}, P;
    rotormap_eval(fl->map, MAP_POWER, x, &P, grad, H);
    return P;
}

double flight_power(const struct flight *fl, const double *z)
{
    if (fl->map)
        return group_n(fl, 0) * map_power(fl, z, 0, NULL, NULL) +
               group_n(fl, 1) * map_power(fl, z, 1, NULL, NULL);
    double vt = fl->vt_mps, mu = z[X_U] / vt, P = 0;
    double prof = fl->rp.solidity * fl->rp.cd0 / 8 * (1 + 4.65 * mu * mu);
    for (int g = 0; g < 2; g++) {
        double ct = z[group_ct[g]], wi = z[group_wi[g]];
        P += group_n(fl, g) * fl->kP_W * (ct * (fl->rp.k_induced * wi - z[X_W]) / vt + prof);
    }
    return P;
}

void flight_rotor(const struct flight *fl, double rho, double ct, double u, double w, double w_in,
                  double *power_W, double *collective_rad)
{
    if (fl->map) {
        double x[RMAP_DIM] = {u, w, ct}, deg;
        rotormap_eval(fl->map, MAP_POWER, x, power_W, NULL, NULL);
        rotormap_eval(fl->map, MAP_COLLECTIVE, x, &deg, NULL, NULL);
        *collective_rad = deg * M_PI / 180;
        return;
    }
    struct rotor_params rp = fl->rp;
    rp.rho_kgpm3 = rho;
    *power_W = rotor_power_W(&rp, rotor_power_coefficient(&rp, ct, u, w, w_in));
    *collective_rad = rotor_collective_rad(&rp, ct, u, w, w_in);
}

double flight_map_excursion(const struct flight *fl, const struct colloc *c, double *t_s,
                            double x[RMAP_DIM])
{
    double worst = 0;
    for (int p = 0; fl->map && p <= 2 * c->N; p++) {
        const double *z = c->z + p * c->nz;
        for (int g = 0; g < 2; g++) {
            double y[RMAP_DIM] = {z[X_U], z[X_W], z[group_ct[g]]};
            int axis;
            double d = rotormap_outside(fl->map, y, &axis);
            if (d > worst) {
                worst = d;
                int k = p / 2;
                double tau = p % 2 ? 0.5 * (c->tau[k] + c->tau[k + 1]) : c->tau[k];
                *t_s = tau * c->tf;
                memcpy(x, y, sizeof y);
            }
        }
    }
    return worst;
}

static void fl_g(void *ctx, const double *x, const double *u, double *g)
{
    const struct flight *fl = ctx;
    double vt = fl->vt_mps, z[FZ];
    memcpy(z, x, sizeof(double) * NX);
    memcpy(z + NX, u, sizeof(double) * FU);
    for (int k = 0; k < 2; k++) {
        struct glauert gl;
        glauert(z[group_wi[k]] / vt, z[X_U] / vt, z[X_W] / vt, z[group_ct[k]], &gl);
        g[G_GLAUERT_F + k] = gl.F;
    }
    /* the power as a fraction of the power available: the unscaled NLP is
     * then of order one throughout, so that finite differences of it (Ipopt's
     * derivative checker) are not lost in the rounding of 1e5 W */
    g[G_POWER] = flight_power(fl, z) / fl->power_available_W;
}

static void fl_gjac(void *ctx, const double *x, const double *u, double *J)
{
    const struct flight *fl = ctx;
    double vt = fl->vt_mps, kap = fl->rp.k_induced;
    memset(J, 0, sizeof(double) * FG * FZ);
    double *Jp = J + G_POWER * FZ;
    double prof = fl->rp.solidity * fl->rp.cd0 / 8;
    for (int k = 0; k < 2; k++) {
        double wi = u[group_wi[k] - NX], ct = x[group_ct[k]];
        struct glauert gl;
        glauert(wi / vt, x[X_U] / vt, x[X_W] / vt, ct, &gl);
        double *Jg = J + (G_GLAUERT_F + k) * FZ;
        Jg[group_wi[k]] = gl.dl / vt;
        Jg[X_U] = gl.dmu / vt;
        Jg[X_W] = gl.dlw / vt;
        Jg[group_ct[k]] = -1;
        if (fl->map) {
            double gr[RMAP_DIM];
            map_power(fl, x, k, gr, NULL);
            Jp[X_U] += group_n(fl, k) * gr[0];
            Jp[X_W] += group_n(fl, k) * gr[1];
            Jp[group_ct[k]] = group_n(fl, k) * gr[2];
            continue;
        }
        double nk = group_n(fl, k) * fl->kP_W;
        Jp[group_ct[k]] = nk * (kap * wi - x[X_W]) / vt;
        Jp[group_wi[k]] = nk * ct * kap / vt;
        Jp[X_W] += -nk * ct / vt;
        Jp[X_U] += nk * prof * 9.3 * x[X_U] / (vt * vt);
    }
    for (int j = 0; j < FZ; j++)
        Jp[j] /= fl->power_available_W;
}

static void fl_ghess(void *ctx, const double *x, const double *u, const double *lam, double *H)
{
    const struct flight *fl = ctx;
    double vt = fl->vt_mps, v2 = vt * vt, kap = fl->rp.k_induced;
    double prof = fl->rp.solidity * fl->rp.cd0 / 8;
    const double lam_P = lam[G_POWER] / fl->power_available_W; /* g is P / P_available */
    memset(H, 0, sizeof(double) * FZ * FZ);
#define ADD(a, b, v)                                                                               \
    do {                                                                                           \
        H[(a)*FZ + (b)] += (v);                                                                    \
        if ((a) != (b)) H[(b)*FZ + (a)] += (v);                                                    \
    } while (0)
    for (int k = 0; k < 2; k++) {
        int wi = group_wi[k], ct = group_ct[k];
        struct glauert gl;
        glauert(u[wi - NX] / vt, x[X_U] / vt, x[X_W] / vt, x[ct], &gl);
        double l = lam[G_GLAUERT_F + k] / v2;
        ADD(wi, wi, l * gl.ll);
        ADD(wi, X_U, l * gl.lmu);
        ADD(wi, X_W, l * gl.llw);
        ADD(X_U, X_U, l * gl.mumu);
        ADD(X_U, X_W, l * gl.mulw);
        ADD(X_W, X_W, l * gl.lwlw);
        if (fl->map) {
            double Hp[RMAP_DIM][RMAP_DIM];
            const int ix[RMAP_DIM] = {X_U, X_W, ct};
            map_power(fl, x, k, NULL, Hp);
            for (int a = 0; a < RMAP_DIM; a++)
                for (int b = 0; b <= a; b++)
                    ADD(ix[a], ix[b], lam_P * group_n(fl, k) * Hp[a][b]);
            continue;
        }
        double lp = lam_P * group_n(fl, k) * fl->kP_W;
        ADD(ct, wi, lp * kap / vt);
        ADD(ct, X_W, -lp / vt);
        ADD(X_U, X_U, lp * prof * 9.3 / v2);
    }
#undef ADD
}

/* L1 = w_energy P, L2 = rate_weight (dC_T,f^2 + dC_T,r^2) */
static void fl_cost(void *ctx, const double *x, const double *u, double L[2], double *grad,
                    double *hess)
{
    struct flight *fl = ctx;
    double z[FZ], Jg[FG * FZ], Hg[FZ * FZ];
    memcpy(z, x, sizeof(double) * NX);
    memcpy(z + NX, u, sizeof(double) * FU);
    memset(grad, 0, sizeof(double) * 2 * FZ);
    L[0] = L[1] = 0;
    if (fl->w_energy > 0) {
        L[0] = fl->w_energy * flight_power(fl, z);
        fl_gjac(ctx, x, u, Jg);
        for (int j = 0; j < FZ; j++)
            grad[j] = fl->w_energy * fl->power_available_W * Jg[G_POWER * FZ + j];
    }
    double rw = fl->rate_weight;
    L[1] = rw * (u[F_DCTF] * u[F_DCTF] + u[F_DCTR] * u[F_DCTR]);
    grad[FZ + NX + F_DCTF] = 2 * rw * u[F_DCTF];
    grad[FZ + NX + F_DCTR] = 2 * rw * u[F_DCTR];
    if (!hess) return;
    memset(hess, 0, sizeof(double) * 2 * FZ * FZ);
    if (fl->w_energy > 0) {
        double lam[FG] = {0, 0, fl->w_energy * fl->power_available_W};
        fl_ghess(ctx, x, u, lam, Hg);
        memcpy(hess, Hg, sizeof Hg);
    }
    double *H2 = hess + FZ * FZ;
    H2[(NX + F_DCTF) * FZ + NX + F_DCTF] = 2 * rw;
    H2[(NX + F_DCTR) * FZ + NX + F_DCTR] = 2 * rw;
}

/* Structural nonzeros of the model, the path constraints and the costs. */
static void set_row(unsigned char *pat, int row, const int *cols, int n)
{
    for (int k = 0; k < n; k++)
        pat[row * FZ + cols[k]] = 1;
}

static void set_sym(unsigned char *hess_pat, int a, int b)
{
    hess_pat[a * FZ + b] = hess_pat[b * FZ + a] = 1;
}

static void build_patterns(struct flight *fl)
{
    unsigned char *jac_pat = fl->jac_pat, *gjac_pat = fl->gjac_pat, *hess_pat = fl->hess_pat;
    const int WF = NX + F_WIF, WR = NX + F_WIR, DF = NX + F_DCTF, DR = NX + F_DCTR;
    const int fu[] = {X_U, X_W, X_Q, X_TH}, fw[] = {X_U, X_W, X_Q, X_TH, X_CTF, X_CTR},
              fq[] = {X_CTF, X_CTR}, fx[] = {X_U, X_W, X_TH}, fth[] = {X_Q}, fcf[] = {DF},
              fcr[] = {DR};
    memset(jac_pat, 0, sizeof fl->jac_pat);
    set_row(jac_pat, X_U, fu, 4);
    set_row(jac_pat, X_W, fw, 6);
    set_row(jac_pat, X_Q, fq, 2);
    set_row(jac_pat, X_XE, fx, 3);
    set_row(jac_pat, X_H, fx, 3);
    set_row(jac_pat, X_TH, fth, 1);
    set_row(jac_pat, X_CTF, fcf, 1);
    set_row(jac_pat, X_CTR, fcr, 1);
    const int gf[] = {X_U, X_W, X_CTF, WF}, gr[] = {X_U, X_W, X_CTR, WR},
              gp[] = {X_U, X_W, X_CTF, X_CTR, WF, WR};
    memset(gjac_pat, 0, sizeof fl->gjac_pat);
    set_row(gjac_pat, G_GLAUERT_F, gf, 4);
    set_row(gjac_pat, G_GLAUERT_R, gr, 4);
    set_row(gjac_pat, G_POWER, gp, fl->map ? 4 : 6); /* the map's power has no w_in */
    unsigned char *h = hess_pat;
    memset(h, 0, sizeof fl->hess_pat);
    /* drag V u, V w; the q w, q u terms; gravity and kinematics in theta */
    set_sym(h, X_U, X_U), set_sym(h, X_U, X_W), set_sym(h, X_W, X_W);
    set_sym(h, X_Q, X_W), set_sym(h, X_Q, X_U);
    set_sym(h, X_TH, X_TH), set_sym(h, X_U, X_TH), set_sym(h, X_W, X_TH);
    /* Glauert in (w_in, u, w); the input damping */
    set_sym(h, WF, WF), set_sym(h, WF, X_U), set_sym(h, WF, X_W);
    set_sym(h, WR, WR), set_sym(h, WR, X_U), set_sym(h, WR, X_W);
    set_sym(h, DF, DF), set_sym(h, DR, DR);
    if (fl->map) {
        /* the map's power: dense in (u, w, C_T) of each group */
        set_sym(h, X_CTF, X_CTF), set_sym(h, X_CTF, X_U), set_sym(h, X_CTF, X_W);
        set_sym(h, X_CTR, X_CTR), set_sym(h, X_CTR, X_U), set_sym(h, X_CTR, X_W);
    } else {
        /* the momentum power: C_T w_in, C_T w */
        set_sym(h, X_CTF, WF), set_sym(h, X_CTF, X_W), set_sym(h, X_CTR, WR),
            set_sym(h, X_CTR, X_W);
    }
}

void flight_ocp(struct flight *fl, struct ocp *o)
{
    build_patterns(fl);
    const struct mission *mis = &fl->mis;
    *o = (struct ocp){.nx = NX,
                      .nu = FU,
                      .ng = FG,
                      .ctx = fl,
                      .f = fl_f,
                      .jac = fl_jac,
                      .hess = fl_hess,
                      .g = fl_g,
                      .gjac = fl_gjac,
                      .ghess = fl_ghess,
                      .g_lo = fl->g_lo,
                      .g_hi = fl->g_hi,
                      .g_scale = fl->g_scale,
                      .jac_pattern = fl->jac_pat,
                      .gjac_pattern = fl->gjac_pat,
                      .hess_pattern = fl->hess_pat,
                      .cost = fl_cost,
                      .c_time = mis->cost == COST_ENERGY ? 0 : 1,
                      .x_lo = fl->x_lo,
                      .x_hi = fl->x_hi,
                      .u_lo = fl->u_lo,
                      .u_hi = fl->u_hi,
                      .x0_lo = fl->x0_lo,
                      .x0_hi = fl->x0_hi,
                      .xf_lo = fl->xf_lo,
                      .xf_hi = fl->xf_hi,
                      .steady = fl->steady,
                      .tf_lo = 0.5,
                      .tf_hi = mis->t_max_s,
                      .x_scale = fl->x_scale,
                      .u_scale = fl->u_scale};
    double V = mis->cruise_speed_mps;
    o->tf_scale =
        V / (fl->m.g_mps2 * tan(mis->pitch_max_rad)) + 2 * mis->pitch_max_rad / mis->q_max_radps;
    if (o->tf_scale > mis->t_max_s) o->tf_scale = mis->t_max_s;
    o->obj_scale = 1 / o->tf_scale;
}

void flight_guess(const struct flight *fl, const struct ocp *o, struct colloc *c)
{
    int app = fl->mis.manoeuvre == MISSION_APPROACH;
    double tf = o->tf_scale, V = fl->mis.cruise_speed_mps;
    c->tf = tf;
    for (int p = 0; p <= 2 * c->N; p++) {
        int k = p / 2;
        double tau = p % 2 ? 0.5 * (c->tau[k] + c->tau[k + 1]) : c->tau[k];
        double *z = c->z + p * c->nz;
        /* speed falls (approach) or rises (departure) linearly in time */
        double s = app ? 1 - tau : tau;
        for (int i = 0; i < NX; i++)
            z[i] = (1 - tau) * fl->start[i] + tau * fl->end[i];
        double th = (app ? 1 : -1) * 0.7 * fl->mis.pitch_max_rad * sin(M_PI * tau);
        z[X_TH] = th + (1 - tau) * fl->start[X_TH] + tau * fl->end[X_TH];
        z[X_Q] = (app ? 1 : -1) * 0.7 * fl->mis.pitch_max_rad * M_PI / tf * cos(M_PI * tau);
        z[X_Q] = fmax(fmin(z[X_Q], 0.9 * fl->mis.q_max_radps), -0.9 * fl->mis.q_max_radps);
        z[X_U] = V * s * cos(z[X_TH]);
        z[X_W] = V * s * sin(z[X_TH]);
        if (app)
            z[X_XE] = fl->end[X_XE] - V * tf * (1 - tau) * (1 - tau) / 2;
        else
            z[X_XE] = fl->start[X_XE] + V * tf * tau * tau / 2;
        z[NX + F_DCTF] = (fl->end[X_CTF] - fl->start[X_CTF]) / tf;
        z[NX + F_DCTR] = (fl->end[X_CTR] - fl->start[X_CTR]) / tf;
        struct err e;
        for (int g = 0; g < 2; g++) {
            double wi;
            if (rotor_inflow(&fl->rp, z[group_ct[g]], z[X_U], z[X_W], &wi, &e))
                wi = o->u_scale[F_WIF];
            z[group_wi[g]] = wi;
        }
    }
}

/* colloc_solve's progress: Ipopt's iterations on stderr (-v). */
static void print_iteration(void *ctx, int iter, int restoration, double objective,
                            double constr_viol)
{
    (void)ctx;
    fprintf(stderr, "trajopt: ipopt iteration %d%s: objective %.9g, constraint violation %.3g\n",
            iter, restoration ? " (restoration)" : "", objective, constr_viol);
}

int flight_solve(struct flight *fl, struct ocp *o, struct colloc *c, int N, double tol, int maxref,
                 int verbose, struct err *e)
{
    flight_ocp(fl, o);
    if (colloc_init(c, o, N, NULL, e)) return -1;
    flight_guess(fl, o, c);
    struct colloc_options co = {.progress = verbose > 0 ? print_iteration : NULL,
                                .print_level = verbose > 1 ? 5 : 0};
    co.derivative_test_file = fl->derivative_test_file;
    for (int ref = 0;; ref++) {
        if (colloc_solve(o, c, &co, e)) return -1;
        if (c->status == COLLOC_ACCEPTABLE) err_warn("Ipopt: %s", colloc_status_text(c->status));
        if (co.derivative_test_file) {
            if (c->derivative_errors < 0)
                return err_set(e, "Ipopt's derivative checker did not report (%s)",
                               co.derivative_test_file);
            if (verbose >= 0)
                fprintf(stderr,
                        "trajopt: Ipopt's derivative checker (second order, relative "
                        "tolerance 1e-4, at the start point): %d entries flagged\n",
                        c->derivative_errors);
            if (c->derivative_errors > 0)
                return err_set(e,
                               "Ipopt's derivative checker flags %d entries of the gradient, "
                               "Jacobian or Hessian: see %s",
                               c->derivative_errors, co.derivative_test_file);
            co.derivative_test_file = NULL;
        }
        double errs[NX];
        double worst = colloc_simulate(o, c, errs, e);
        if (worst < 0) return -1;
        if (verbose >= 0)
            fprintf(stderr,
                    "trajopt: Ipopt: %s after %d iterations (%.3g s): N = %d, t_f = %.6g s, "
                    "objective %.9g, defect %.2g, forward check %.2g\n",
                    c->status == 0 ? "solved" : "acceptable", c->iterations, c->cpu_s, c->N, c->tf,
                    c->objective, c->constr_viol, worst);
        if (worst <= tol) return 0;
        if (ref >= maxref) {
            static const char *const nm[NX] = {"u", "w",     "q",         "x",
                                               "h", "theta", "C_T,front", "C_T,rear"};
            int iw = 0;
            for (int i = 1; i < NX; i++)
                if (errs[i] > errs[iw]) iw = i;
            return err_set(e,
                           "the forward integration of the controls departs from the "
                           "collocated states by %.3g state scales (in %s) with N = %d, "
                           "above --check-tol %g: give more intervals",
                           worst, nm[iw], c->N, tol);
        }
        double work = colloc_work(o, 2 * c->N);
        if (fl->max_work > 0 && work > fl->max_work)
            return err_set(e,
                           "the forward check is off by %.3g state scales with N = %d; refining "
                           "the mesh to N = %d: about %.3g %s, above the limit of %.3g; "
                           "--max-work=N raises it",
                           worst, c->N, 2 * c->N, work, COLLOC_WORK_UNIT, fl->max_work);
        struct colloc fine;
        if (colloc_init(&fine, o, 2 * c->N, NULL, e)) return -1;
        colloc_resample(o, c, &fine);
        colloc_free(c);
        *c = fine;
        if (verbose >= 0) fprintf(stderr, "trajopt: refining the mesh to N = %d\n", c->N);
    }
}
