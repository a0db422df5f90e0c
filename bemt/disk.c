#include "disk.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

int disk_loads_alloc(struct disk_loads *L, int n, int K)
{
    memset(L, 0, sizeof *L);
    L->n = n;
    L->K = K;
    size_t nh = (size_t)n * (K + 1);
    double **h[] = {&L->fx_re, &L->fx_im, &L->fphi_re, &L->fphi_im};
    for (int i = 0; i < 4; i++)
        *h[i] = calloc(nh, sizeof(double));
    double **s[] = {&L->aoa_rad, &L->cl, &L->cd, &L->re, &L->mach};
    for (int i = 0; i < 5; i++)
        *s[i] = calloc((size_t)n, sizeof(double));
    return L->fx_re && L->fx_im && L->fphi_re && L->fphi_im && L->aoa_rad && L->cl && L->cd &&
                   L->re && L->mach
               ? 0
               : -1;
}

void disk_loads_free(struct disk_loads *L)
{
    free(L->fx_re), free(L->fx_im), free(L->fphi_re), free(L->fphi_im);
    free(L->aoa_rad), free(L->cl), free(L->cd), free(L->re), free(L->mach);
    memset(L, 0, sizeof *L);
}

static int check_flow(const struct disk *d, const struct disk_flow *f, struct err *e)
{
    if (!(f->omega_radps > 0) || !isfinite(f->omega_radps))
        return err_set(e, "rotor speed %g rad/s is not positive", f->omega_radps);
    if (!(f->rho_kgpm3 > 0) || !(f->mu_Pas > 0) || !(f->c_mps > 0))
        return err_set(e, "air density, viscosity and speed of sound must be positive");
    if (!isfinite(f->V_mps) || !isfinite(f->alpha_disk_rad) || !isfinite(f->collective_rad))
        return err_set(e, "speed, disk angle of attack and collective must be numbers");
    if (f->npsi < 1 || f->npsi > 720)
        return err_set(e, "%d azimuths: need 1 to 720", f->npsi);
    if (d->n < 1 || d->blades < 1 || !(d->R_m > d->r_hub_m) || !(d->r_hub_m >= 0))
        return err_set(e, "the blade needs stations, blades and R > hub radius");
    return 0;
}

/* Loads of one element at one azimuth: the result and its harmonics. */
static void accumulate(struct disk_loads *L, int s, int npsi, double psi,
                       const struct element_result *o, double sums[5])
{
    for (int k = 0; k <= (npsi > 1 ? L->K : 0); k++) {
        double c = cos(k * psi) / npsi, sn = sin(k * psi) / npsi;
        size_t i = (size_t)s * (L->K + 1) + k;
        L->fx_re[i] += o->fx_Npm * c;
        L->fx_im[i] += o->fx_Npm * sn;
        L->fphi_re[i] += o->fphi_Npm * c;
        L->fphi_im[i] += o->fphi_Npm * sn;
    }
    sums[0] += o->alpha_rad, sums[1] += o->cl, sums[2] += o->cd, sums[3] += o->re;
    sums[4] += o->mach;
}

/* The annulus-mean induced velocity v (along the wake, down
 * through the disk) is the one unknown of a station.  Glauert's momentum
 * with the edgewise speed Ve, dT = 4 pi r rho F v sqrt(Ve^2 + (Vx + v)^2) dr,
 * balances the azimuth-mean blade thrust; around the disk the induced
 * velocity is skewed, v (1 + kx (r/R) sin psi) with Coleman's kx =
 * tan(chi/2), chi the wake skew angle atan(Ve / (Vx + v)); the swirl a'
 * comes from each element's torque as in the hover branch of 3.6.  With
 * Ve = 0 (hover, axial flow) one azimuth stands for all, and this is the
 * axial BEM of element.c with F taken at the annulus' mean inflow angle
 * (tests compare them).  Unlike the residual in phi, whose momentum branch
 * in slow descent (0 > Vx > -2 v_h) has only the spurious root a -> -1,
 * the bracket on v from 0 upwards finds the working state, the air still
 * going down through the disk. */
#define MAX_PSI 720
/* The swirl a' of each element is iterated one step per residual call,
 * from its last value, so that it converges with v during the solve; the
 * final loads iterate it to 1e-10 (at most SWIRL_SWEEPS steps). */
#define SWIRL_SWEEPS 12

struct annulus {
    const struct disk *d;
    const struct disk_flow *f;
    const struct element *el;
    double Vx, Ve;
    int npsi;
    /* per azimuth: tangential speed, sin psi, and the swirl a' (warm) */
    double Vy[MAX_PSI], spsi[MAX_PSI], ap[MAX_PSI];
    int rev[MAX_PSI];
    double sig, q0;   /* local solidity B c / (2 pi r); rho c / 2 */
};

static void annulus_init(struct annulus *an, const struct disk *d, const struct disk_flow *f,
                         const struct element *el, double Vx, double Ve, int npsi)
{
    an->d = d, an->f = f, an->el = el, an->Vx = Vx, an->Ve = Ve, an->npsi = npsi;
    for (int j = 0; j < npsi; j++) {
        double psi = 2 * M_PI * j / npsi;
        an->Vy[j] = f->omega_radps * el->r_m - f->spin * Ve * cos(psi);
        an->spsi[j] = sin(psi);
        an->ap[j] = 0;
        an->rev[j] = an->Vy[j] <= 0;
    }
    an->sig = el->blades * el->chord_m / (2 * M_PI * el->r_m);
    an->q0 = 0.5 * f->rho_kgpm3 * el->chord_m;
}

static double annulus_F(const struct annulus *an, double v)
{
    const struct element *el = an->el;
    double ua = an->Vx + v, ut = an->f->omega_radps * el->r_m;
    double sp = fmax(fabs(ua) / sqrt(ua * ua + ut * ut), 1e-12), F = 1;
    if (el->tip_loss)
        F *= 2 / M_PI * acos(exp(-el->blades / 2.0 * (el->r_tip_m / el->r_m - 1) / sp));
    if (el->hub_loss)
        F *= 2 / M_PI * acos(exp(-el->blades / 2.0 * (el->r_m / el->r_hub_m - 1) / sp));
    return fmax(F, 1e-12);
}

/* The element at azimuth j for the annulus-mean induced velocity v, skew
 * factor kx and loss F; sweeps updates the swirl a' that many times (it
 * starts from the last value at this azimuth). */
static void annulus_element(struct annulus *an, double v, double kx, double F, int j,
                            int sweeps, struct element_result *o)
{
    const struct element *el = an->el;
    const struct disk_flow *f = an->f;
    double Vy = an->Vy[j];
    double ua = an->Vx + v * (1 + kx * el->r_m / el->r_tip_m * an->spsi[j]);
    double ap = an->ap[j], ut = 0, W = 0, sp = 0, cp = 1;
    for (int it = 0; it <= sweeps; it++) {
        ut = Vy * (1 - ap);
        W = sqrt(ua * ua + ut * ut);
        sp = ua / W, cp = ut / W;
        o->phi_rad = atan2(ua, ut);
        o->alpha_rad = el->pitch_rad - o->phi_rad;
        o->re = f->rho_kgpm3 * W * el->chord_m / f->mu_Pas;
        o->mach = W / f->c_mps;
        el->airfoil(el->airfoil_ctx, o->alpha_rad, o->re, o->mach, &o->cl, &o->cd);
        if (it == sweeps)
            break;
        double ct = o->cl * sp + o->cd * cp;
        double den = 4 * F * sp * cp;
        double kp = ct * an->sig / (fabs(den) > 1e-9 ? den : 1e-9);
        double next = fabs(kp + 1) > 1e-6 ? kp / (1 + kp) : 0;
        next = fmax(fmin(next, 0.5), -0.5);
        if (fabs(next - ap) < 1e-11) {
            ap = next;
            break; /* converged: W, phi and the polar are those of ap */
        }
        /* damped after a few plain steps: near reverse flow the plain
         * iteration can cycle */
        ap = it < 4 ? next : 0.5 * (ap + next);
    }
    an->ap[j] = ap;
    double q = an->q0 * W * W;
    o->W_mps = W;
    o->fx_Npm = (o->cl * cp - o->cd * sp) * q;
    o->fphi_Npm = (o->cl * sp + o->cd * cp) * q;
    o->ap = ap;
    o->F = F;
    o->found = 1;
}

static double skew(const struct annulus *an, double v)
{
    /* Coleman: kx = tan(chi / 2), chi = atan(Ve / |Vx + v|) */
    double ua = fabs(an->Vx + v) + 1e-12, Ve = an->Ve;
    return Ve / (sqrt(Ve * Ve + ua * ua) + ua); /* tan(chi/2) without trig */
}

/* Azimuth-mean blade thrust per metre minus the momentum thrust per metre,
 * with the swirl moved sweeps steps towards its fixed point. */
static double annulus_g(struct annulus *an, double v, int sweeps)
{
    double F = annulus_F(an, v), kx = skew(an, v), mean = 0;
    for (int j = 0; j < an->npsi; j++) {
        if (an->rev[j])
            continue;
        struct element_result o;
        annulus_element(an, v, kx, F, j, sweeps, &o);
        mean += o.fx_Npm;
    }
    mean /= an->npsi;
    double ua = an->Vx + v;
    return an->el->blades * mean -
           4 * M_PI * an->el->r_m * an->f->rho_kgpm3 * F * v * sqrt(an->Ve * an->Ve + ua * ua);
}

/* For Brent: one swirl step a call. */
static double annulus_residual(double v, void *p)
{
    return annulus_g(p, v, 1);
}

/* The secant method from the inner neighbour's v, one residual a step, the
 * swirl converging with v; fails (0) on a step larger than half of 1 + |v|,
 * a flat or non-finite residual, or no convergence in 16 steps. */
static int annulus_secant(struct annulus *an, double v0, double *v_out)
{
    double x0 = v0, g0 = annulus_g(an, x0, 1);
    double x1 = 1.02 * v0 + 0.01, g1 = annulus_g(an, x1, 1);
    for (int k = 0; k < 16; k++) {
        if (g1 == g0 || !isfinite(g1))
            return 0;
        double x2 = x1 - g1 * (x1 - x0) / (g1 - g0);
        if (!isfinite(x2) || fabs(x2 - x1) > 0.5 * (1 + fabs(x1)))
            return 0;
        x0 = x1, g0 = g1;
        x1 = x2, g1 = annulus_g(an, x1, 1);
        if (fabs(x1 - x0) < 1e-10 * (1 + fabs(x1))) {
            *v_out = x1;
            return 1;
        }
    }
    return 0;
}

/* Two secant steps with the swirl converged: the root of the consistent
 * residual, from Brent's root of the one-step one. */
static double annulus_polish(struct annulus *an, double v)
{
    for (int k = 0; k < 2; k++) {
        double dv = 1e-5 * (1 + fabs(v));
        double g0 = annulus_g(an, v, SWIRL_SWEEPS), g1 = annulus_g(an, v + dv, SWIRL_SWEEPS);
        if (g1 == g0 || !isfinite(g0) || !isfinite(g1))
            break;
        double step = -g0 * dv / (g1 - g0);
        if (fabs(step) > 0.1 * (1 + fabs(v)))
            break; /* not a small correction: keep Brent's */
        v += step;
        if (fabs(step) < 1e-10 * (1 + fabs(v)))
            break;
    }
    return v;
}

/* Brackets v and solves by Brent.  With a guess (the neighbouring
 * station's v) the bracket starts +-10 % about it and widens; without, it
 * starts at 0 and steps outwards (up for thrust, down for a windmilling
 * annulus).  Returns 0 if no root within 200 m/s. */
static int annulus_solve(struct annulus *an, double guess, int have_guess, double *v_out)
{
    gsl_function fn = {annulus_residual, (void *)an};
    double lo = 0, hi = 0, glo, ghi;
    int found = 0;
    if (have_guess) {
        double w = 0.1 * fabs(guess) + 0.05;
        for (int it = 0; it < 12 && !found; it++, w *= 2) {
            lo = guess - w, hi = guess + w;
            glo = annulus_residual(lo, (void *)an);
            ghi = annulus_residual(hi, (void *)an);
            found = glo * ghi <= 0;
        }
    }
    if (!found) {
        double g0 = annulus_residual(0, (void *)an), dir = g0 >= 0 ? 1 : -1, prev = 0, gp = g0;
        for (double step = 0.5; step <= 200 && !found; step *= 1.6) {
            double x = dir * step, g = annulus_residual(x, (void *)an);
            if (g * gp <= 0) {
                lo = fmin(prev, x), hi = fmax(prev, x);
                found = 1;
            }
            prev = x, gp = g;
        }
    }
    if (!found)
        return 0;
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &fn, lo, hi);
    double root = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
            break;
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                   1e-7, 1e-9) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    *v_out = root;
    return 1;
}

int disk_solve(const struct disk *d, const struct disk_flow *f, struct disk_loads *L,
               struct err *e)
{
    if (check_flow(d, f, e))
        return -1;
    double edge = f->V_mps * cos(f->alpha_disk_rad); /* edgewise speed */
    int npsi = (f->steady || fabs(edge) < 1e-6) ? 1 : f->npsi;
    if (npsi > 1 && 2 * f->K >= npsi)
        return err_set(e, "%d harmonics need more than %d azimuths", f->K, 2 * f->K);
    L->npsi = npsi;
    L->reverse = L->unsolved = 0;
    if (L->fx_psi)
        memset(L->fx_psi, 0, sizeof(double) * d->n * npsi);
    size_t nh = (size_t)d->n * (L->K + 1);
    memset(L->fx_re, 0, nh * sizeof(double));
    memset(L->fx_im, 0, nh * sizeof(double));
    memset(L->fphi_re, 0, nh * sizeof(double));
    memset(L->fphi_im, 0, nh * sizeof(double));
    double Vx = -f->V_mps * sin(f->alpha_disk_rad), T = 0, Q = 0, v_prev = 0;
    int have_prev = 0;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    for (int s = 0; s < d->n; s++) {
        const struct station *st = &d->st[s];
        struct element el = {st->r_m, st->chord_m, st->twist_rad + f->collective_rad,
                             d->r_hub_m, d->R_m, d->blades, d->tip_loss, d->hub_loss,
                             st->airfoil, st->airfoil_ctx};
        double sums[5] = {0};
        int solved = 0;
        {
            static struct annulus an;
            annulus_init(&an, d, f, &el, Vx, f->steady ? 0 : edge, npsi);
            double v;
            /* the bracket starts about the inner neighbour's v */
            int ok = have_prev && annulus_secant(&an, v_prev, &v);
            if (!ok) {
                for (int j = 0; j < npsi; j++)
                    an.ap[j] = 0;
                ok = annulus_solve(&an, v_prev, have_prev, &v);
                if (ok)
                    v = annulus_polish(&an, v);
            }
            if (!ok) {
                L->unsolved += npsi;
                have_prev = 0;
            } else {
                v_prev = v, have_prev = 1;
                double F = annulus_F(&an, v), kx = skew(&an, v);
                for (int j = 0; j < npsi; j++) {
                    if (an.rev[j]) {
                        L->reverse++;
                        continue;
                    }
                    struct element_result o;
                    annulus_element(&an, v, kx, F, j, SWIRL_SWEEPS, &o);
                    accumulate(L, s, npsi, 2 * M_PI * j / npsi, &o, sums);
                    if (L->fx_psi)
                        L->fx_psi[(size_t)s * npsi + j] = o.fx_Npm;
                    solved++;
                }
            }
        }
        /* the section's means over the azimuths it was solved at */
        double m = solved ? 1.0 / solved : NAN;
        L->aoa_rad[s] = sums[0] * m, L->cl[s] = sums[1] * m, L->cd[s] = sums[2] * m;
        L->re[s] = sums[3] * m, L->mach[s] = sums[4] * m;
        size_t i0 = (size_t)s * (L->K + 1);
        L->fx_im[i0] = L->fphi_im[i0] = 0; /* F_0 is real */
        T += d->blades * L->fx_re[i0] * st->dr_m;
        Q += d->blades * L->fphi_re[i0] * st->r_m * st->dr_m;
    }
    gsl_set_error_handler(old);
    L->thrust_N = T;
    L->torque_Nm = Q;
    L->power_W = Q * f->omega_radps;
    return 0;
}

struct trim_ctx {
    const struct disk *d;
    struct disk_flow f;
    struct disk_loads *L;
    double target;
    int failed;
};

static double trim_fn(double dtheta, void *p)
{
    struct trim_ctx *c = p;
    struct disk_flow f = c->f;
    f.collective_rad += dtheta;
    struct err e;
    if (disk_solve(c->d, &f, c->L, &e)) {
        c->failed = 1;
        return NAN;
    }
    return c->L->thrust_N - c->target;
}

int disk_trim(const struct disk *d, struct disk_flow *f, double thrust_N, struct disk_loads *L,
              struct err *e)
{
    if (check_flow(d, f, e))
        return -1;
    struct trim_ctx c = {d, *f, L, thrust_N, 0};
    const double span = 25 * M_PI / 180;
    /* widen [-s, s] about the start until the thrust error changes sign */
    double lo = 0, hi = 0, flo = trim_fn(0, &c), fhi = flo;
    for (double s = M_PI / 180; s <= span * (1 + 1e-9) && flo * fhi > 0 && !c.failed;
         s = fmin(1.5 * s, s < span ? span : 2 * span)) {
        lo = -s, hi = s;
        flo = trim_fn(lo, &c);
        fhi = trim_fn(hi, &c);
    }
    if (c.failed || !(flo * fhi <= 0))
        return err_set(e, "no collective within 25 deg of %.3g deg gives %.6g N (%.6g to %.6g N)",
                       f->collective_rad * 180 / M_PI, thrust_N, thrust_N + flo,
                       thrust_N + fhi);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_function fn = {trim_fn, &c};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &fn, lo, hi);
    double root = 0.5 * (lo + hi);
    for (int it = 0; it < 100; it++) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
            break;
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                   1e-10, 0) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    gsl_set_error_handler(old);
    f->collective_rad += root;
    return disk_solve(d, f, L, e);
}
