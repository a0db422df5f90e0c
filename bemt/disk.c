#include "disk.h"

#include "roots.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    if (f->npsi < 1 || f->npsi > 720) return err_set(e, "%d azimuths: need 1 to 720", f->npsi);
    if (d->n < 1 || d->blades < 1 || !(d->R_m > d->r_hub_m) || !(d->r_hub_m >= 0))
        return err_set(e, "the blade needs stations, blades and R > hub radius");
    return 0;
}

/* Loads of one element at one azimuth: the result and its harmonics. */
/* ck, sk: cos(k psi_j) / npsi and sin(k psi_j) / npsi for k = 0..K */
static void accumulate(struct disk_loads *L, int s, int npsi, const double *ck, const double *sk,
                       const struct element_result *o, double sums[5])
{
    for (int k = 0; k <= (npsi > 1 ? L->K : 0); k++) {
        double c = ck[k], sn = sk[k];
        size_t i = (size_t)s * (L->K + 1) + k;
        L->fx_re[i] += o->fx_Npm * c;
        L->fx_im[i] += o->fx_Npm * sn;
        L->fphi_re[i] += o->fphi_Npm * c;
        L->fphi_im[i] += o->fphi_Npm * sn;
    }
    sums[0] += o->alpha_rad, sums[1] += o->cl, sums[2] += o->cd, sums[3] += o->re;
    sums[4] += o->mach;
}

/* Each station has two unknowns: the annulus-mean induced velocity v
 * (along the wake, down through the disk) and the swirl a' (the induced
 * tangential speed Omega r a').  Glauert's momentum with the edgewise speed
 * Ve, U = sqrt(Ve^2 + (Vx + v)^2), balances the azimuth-mean blade loads:
 *     thrust  B <fx>   = 4 pi r   rho F v U,
 *     torque  B <fphi> = 4 pi r^2 rho F Omega a' U.
 * Around the disk the induced velocity is skewed, v (1 + kx (r/R) sin psi),
 * with Coleman's kx = tan(chi/2), chi = atan(Ve / |Vx + v|).  With Ve = 0
 * (hover, axial flow) one azimuth stands for all and this is Ning's residual
 * of element.c exactly (swirl included; tests compare them).  In slow
 * descent, where Ning's phi residual has only the spurious root a -> -1,
 * the bracket on v from 0 upwards finds the working state. */
#define MAX_PSI 720

struct annulus {
    const struct disk *d;
    const struct disk_flow *f;
    const struct element *el;
    double Vx, Ve;
    int npsi;
    double Vy[MAX_PSI], spsi[MAX_PSI]; /* per azimuth: tangential speed, sin psi */
    int rev[MAX_PSI];                  /* reverse flow: no load */
    double q0;                         /* rho c / 2 */
    double a;                          /* the swirl, while v is solved for alone */
};

/* cpsi, spsi: cos and sin of the npsi azimuths */
static void annulus_init(struct annulus *an, const struct disk *d, const struct disk_flow *f,
                         const struct element *el, double Vx, double Ve, int npsi,
                         const double *cpsi, const double *spsi)
{
    an->d = d, an->f = f, an->el = el, an->Vx = Vx, an->Ve = Ve, an->npsi = npsi;
    for (int j = 0; j < npsi; j++) {
        an->Vy[j] = f->omega_radps * el->r_m - f->spin * Ve * cpsi[j];
        an->spsi[j] = spsi[j];
        an->rev[j] = an->Vy[j] <= 0;
    }
    an->q0 = 0.5 * f->rho_kgpm3 * el->chord_m;
    an->a = 0;
}

static double annulus_F(const struct annulus *an, double v, double a)
{
    const struct element *el = an->el;
    double ua = an->Vx + v, ut = an->f->omega_radps * el->r_m * (1 - a);
    double sp = fmax(fabs(ua) / sqrt(ua * ua + ut * ut), 1e-12), F = 1;
    if (el->tip_loss)
        F *= 2 / M_PI * acos(exp(-el->blades / 2.0 * (el->r_tip_m / el->r_m - 1) / sp));
    if (el->hub_loss)
        F *= 2 / M_PI * acos(exp(-el->blades / 2.0 * (el->r_m / el->r_hub_m - 1) / sp));
    return fmax(F, 1e-12);
}

static double skew(const struct annulus *an, double v)
{
    /* Coleman: kx = tan(chi / 2), chi = atan(Ve / |Vx + v|), without trig */
    double ua = fabs(an->Vx + v) + 1e-12, Ve = an->Ve;
    return Ve / (sqrt(Ve * Ve + ua * ua) + ua);
}

/* The element at azimuth j. */
static void annulus_element(const struct annulus *an, double v, double a, double kx, int j,
                            struct element_result *o)
{
    const struct element *el = an->el;
    const struct disk_flow *f = an->f;
    double ua = an->Vx + v * (1 + kx * el->r_m / el->r_tip_m * an->spsi[j]);
    double ut = an->Vy[j] - f->omega_radps * el->r_m * a;
    double W = sqrt(ua * ua + ut * ut), sp = ua / W, cp = ut / W;
    o->phi_rad = ut > 0 ? atan(ua / ut) : atan2(ua, ut); /* atan: the cheaper */
    o->alpha_rad = el->pitch_rad - o->phi_rad;
    o->re = f->rho_kgpm3 * W * el->chord_m / f->mu_Pas;
    o->mach = W / f->c_mps;
    el->airfoil(el->airfoil_ctx, o->alpha_rad, o->re, o->mach, &o->cl, &o->cd);
    double q = an->q0 * W * W;
    o->W_mps = W;
    o->fx_Npm = (o->cl * cp - o->cd * sp) * q;
    o->fphi_Npm = (o->cl * sp + o->cd * cp) * q;
    o->a = v;
    o->ap = a;
    o->found = 1;
}

/* The two residuals: blade minus momentum thrust and torque per metre. */
static void annulus_eval(const struct annulus *an, double v, double a, double *R1, double *R2)
{
    double F = annulus_F(an, v, a), kx = skew(an, v), fx = 0, fphi = 0;
    for (int j = 0; j < an->npsi; j++) {
        if (an->rev[j]) continue;
        struct element_result o;
        annulus_element(an, v, a, kx, j, &o);
        fx += o.fx_Npm;
        fphi += o.fphi_Npm;
    }
    const struct element *el = an->el;
    double ua = an->Vx + v, U = sqrt(an->Ve * an->Ve + ua * ua), r = el->r_m;
    double m = 4 * M_PI * r * an->f->rho_kgpm3 * F * U;
    *R1 = el->blades * fx / an->npsi - m * v;
    *R2 = el->blades * fphi / an->npsi - m * r * an->f->omega_radps * a;
}

/* The swirl that balances the torque at v, a held in the loads: one
 * fixed-point step a = B <fphi> / (4 pi r^2 rho F Omega U). */
static double swirl_step(const struct annulus *an, double v, double a)
{
    double R1, R2;
    annulus_eval(an, v, a, &R1, &R2);
    const struct element *el = an->el;
    double ua = an->Vx + v, U = sqrt(an->Ve * an->Ve + ua * ua), r = el->r_m;
    double m = 4 * M_PI * r * r * an->f->rho_kgpm3 * annulus_F(an, v, a) * U * an->f->omega_radps;
    double next = a + R2 / m;
    return fmax(fmin(next, 0.5), -0.5);
}

/* Newton on (v, a) from a guess: a difference Jacobian at the start, then
 * Broyden's rank-one updates (one residual evaluation a step).  Returns 1
 * on convergence (steps below 1e-11 relative), 0 otherwise. */
static int annulus_newton(const struct annulus *an, double *vp, double *ap, int max)
{
    double v = *vp, a = *ap, R1, R2, A1, A2, B1, B2;
    double dv = 1e-6 * (1 + fabs(v)), da = 1e-7;
    annulus_eval(an, v, a, &R1, &R2);
    annulus_eval(an, v + dv, a, &A1, &A2);
    annulus_eval(an, v, a + da, &B1, &B2);
    double J[4] = {(A1 - R1) / dv, (B1 - R1) / da, (A2 - R2) / dv, (B2 - R2) / da};
    for (int it = 0; it < max; it++) {
        double det = J[0] * J[3] - J[1] * J[2];
        if (!isfinite(det) || det == 0) return 0;
        double sv = -(R1 * J[3] - J[1] * R2) / det, sa = -(J[0] * R2 - J[2] * R1) / det;
        if (!isfinite(sv) || !isfinite(sa) || fabs(sv) > 0.5 * (1 + fabs(v)) || fabs(sa) > 0.2)
            return 0;
        v += sv, a += sa;
        if (fabs(sv) < 1e-11 * (1 + fabs(v)) && fabs(sa) < 1e-11) {
            *vp = v, *ap = a;
            return 1;
        }
        double N1, N2;
        annulus_eval(an, v, a, &N1, &N2);
        /* Broyden: J += (dR - J s) s' / (s' s), s = (sv, sa) scaled alike */
        double y1 = N1 - R1, y2 = N2 - R2;
        double r1 = y1 - (J[0] * sv + J[1] * sa), r2 = y2 - (J[2] * sv + J[3] * sa);
        double ss = sv * sv + sa * sa;
        if (ss > 0) {
            J[0] += r1 * sv / ss, J[1] += r1 * sa / ss;
            J[2] += r2 * sv / ss, J[3] += r2 * sa / ss;
        }
        R1 = N1, R2 = N2;
    }
    return 0;
}

/* v alone with the swirl held at an->a, for Brent. */
static double annulus_residual(double v, void *p)
{
    const struct annulus *an = p;
    double R1, R2;
    annulus_eval(an, v, an->a, &R1, &R2);
    return R1;
}

/* Brackets v and solves by Brent, the swirl held.  With a guess the
 * bracket starts +-10 % about it and widens; without, it starts at 0 and
 * steps outwards (up for thrust, down for a windmilling annulus).  Returns
 * 0 if no root within 200 m/s. */
static int annulus_bracket_solve(struct annulus *an, double guess, int have_guess, double *v_out)
{
    double lo = 0, hi = 0, glo, ghi;
    int found = 0;
    if (have_guess) {
        double w = 0.1 * fabs(guess) + 0.05;
        for (int it = 0; it < 12 && !found; it++, w *= 2) {
            lo = guess - w, hi = guess + w;
            glo = annulus_residual(lo, an);
            ghi = annulus_residual(hi, an);
            found = glo * ghi <= 0;
        }
    }
    if (!found) {
        double g0 = annulus_residual(0, an), dir = g0 >= 0 ? 1 : -1, prev = 0, gp = g0;
        for (double step = 0.5; step <= 200 && !found; step *= 1.6) {
            double x = dir * step, g = annulus_residual(x, an);
            if (g * gp <= 0) {
                lo = fmin(prev, x), hi = fmax(prev, x);
                found = 1;
            }
            prev = x, gp = g;
        }
    }
    if (!found) return 0;
    *v_out = root_brent(annulus_residual, an, lo, hi, 1e-10, 1e-11, 200);
    return 1;
}

/* A station: Newton from the inner neighbour's (v, a); else v by brackets
 * and Brent with the swirl updated between solves, then Newton to finish. */
static int annulus_solve(struct annulus *an, int have_guess, double *v, double *a)
{
    double v0 = *v, a0 = *a;
    if (have_guess && annulus_newton(an, v, a, 8)) return 1;
    *v = v0, *a = have_guess ? a0 : 0;
    for (int outer = 0; outer < 40; outer++) {
        an->a = *a;
        if (!annulus_bracket_solve(an, *v, have_guess || outer > 0, v)) return 0;
        double next = swirl_step(an, *v, *a);
        if (fabs(next - *a) < 1e-6) break;
        *a = next;
    }
    double vn = *v, an_ = *a;
    if (annulus_newton(an, &vn, &an_, 8)) *v = vn, *a = an_;
    return 1;
}

/* cos, sin of the azimuths psi_j = 2 pi j / npsi, and the harmonics' weights
 * cos(k psi_j) / npsi, sin(k psi_j) / npsi at [j * (K + 1) + k]. */
static void azimuth_tables(int npsi, int K, double *cpsi, double *spsi, double *ck, double *sk)
{
    for (int j = 0; j < npsi; j++) {
        double psi = 2 * M_PI * j / npsi;
        cpsi[j] = cos(psi);
        spsi[j] = sin(psi);
        for (int k = 0; k <= K; k++) {
            ck[j * (K + 1) + k] = cos(k * psi) / npsi;
            sk[j * (K + 1) + k] = sin(k * psi) / npsi;
        }
    }
}

int disk_solve(const struct disk *d, const struct disk_flow *f, struct disk_loads *L, struct err *e)
{
    if (check_flow(d, f, e)) return -1;
    double edge = f->V_mps * cos(f->alpha_disk_rad); /* edgewise speed */
    int npsi = (f->steady || fabs(edge) < 1e-6) ? 1 : f->npsi;
    if (npsi > 1 && 2 * f->K >= npsi)
        return err_set(e, "%d harmonics need more than %d azimuths", f->K, 2 * f->K);
    L->npsi = npsi;
    L->reverse = L->unsolved = 0;
    if (L->fx_psi) memset(L->fx_psi, 0, sizeof(double) * d->n * npsi);
    size_t nh = (size_t)d->n * (L->K + 1);
    memset(L->fx_re, 0, nh * sizeof(double));
    memset(L->fx_im, 0, nh * sizeof(double));
    memset(L->fphi_re, 0, nh * sizeof(double));
    memset(L->fphi_im, 0, nh * sizeof(double));
    double Vx = -f->V_mps * sin(f->alpha_disk_rad), T = 0, Q = 0, v_prev = 0, a_prev = 0;
    double cpsi[MAX_PSI], spsi[MAX_PSI];
    double *ck = err_xrealloc(NULL, sizeof(double) * npsi * (L->K + 1));
    double *sk = err_xrealloc(NULL, sizeof(double) * npsi * (L->K + 1));
    azimuth_tables(npsi, L->K, cpsi, spsi, ck, sk);
    int have_prev = 0;
    for (int s = 0; s < d->n; s++) {
        const struct station *st = &d->st[s];
        struct element el = {st->r_m,        st->chord_m, st->twist_rad + f->collective_rad,
                             d->r_hub_m,     d->R_m,      d->blades,
                             d->tip_loss,    d->hub_loss, st->airfoil,
                             st->airfoil_ctx};
        double sums[5] = {0};
        int solved = 0;
        {
            struct annulus an;
            annulus_init(&an, d, f, &el, Vx, f->steady ? 0 : edge, npsi, cpsi, spsi);
            double v = v_prev, a = a_prev;
            int ok = annulus_solve(&an, have_prev, &v, &a);
            if (!ok) {
                L->unsolved += npsi;
                have_prev = 0;
            } else {
                v_prev = v, a_prev = a, have_prev = 1;
                double kx = skew(&an, v);
                for (int j = 0; j < npsi; j++) {
                    if (an.rev[j]) {
                        L->reverse++;
                        continue;
                    }
                    struct element_result o;
                    annulus_element(&an, v, a, kx, j, &o);
                    accumulate(L, s, npsi, ck + (size_t)j * (L->K + 1), sk + (size_t)j * (L->K + 1),
                               &o, sums);
                    if (L->fx_psi) L->fx_psi[(size_t)s * npsi + j] = o.fx_Npm;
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
    free(ck);
    free(sk);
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
    if (check_flow(d, f, e)) return -1;
    struct trim_ctx c = {d, *f, L, thrust_N, 0};
    const double span = 25 * M_PI / 180, deg = M_PI / 180;
    const double tol = 5e-10 * fabs(thrust_N) + 1e-9;
    /* Secant steps on the thrust error from the start, safeguarded: a step
     * is at most 4 times the one before (the first at most 4 deg), within +-25
     * deg, and once the error has changed sign the root is kept bracketed
     * (bisection when a secant step would leave the bracket, or when three
     * steps have not halved it).  The thrust is close to linear in the collective, so
     * this takes 3 to 5 solves where a bracket search and Brent took 10 to
     * 20. */
    /* The first step from blade element theory in hover with the inflow's
     * feedback taken as halving it: dT/dtheta = rho A (Omega R)^2 sigma a / 12
     * with a = 2 pi; sigma from the stations' chords. */
    double chord_dr = 0;
    for (int s = 0; s < d->n; s++)
        chord_dr += d->st[s].chord_m * d->st[s].dr_m;
    double sigma = d->blades * chord_dr / (M_PI * d->R_m * (d->R_m - d->r_hub_m));
    double vt = f->omega_radps * d->R_m;
    double slope = f->rho_kgpm3 * M_PI * d->R_m * d->R_m * vt * vt * sigma * 2 * M_PI / 12;
    if (!(slope > 0)) slope = fabs(thrust_N) / deg + 1;
    double x = 0, fx = trim_fn(0, &c), xp = NAN, fp = NAN;
    double lo = NAN, hi = NAN, width = INFINITY, tmin = fx, tmax = fx;
    int slow = 0;
    for (int it = 0; it < 80 && !c.failed; it++) {
        if (fabs(fx) <= tol) {
            f->collective_rad += x;
            return 0; /* L holds the loads at x */
        }
        if (fx < 0 && (isnan(lo) || x > lo)) lo = x;
        if (fx > 0 && (isnan(hi) || x < hi)) hi = x;
        double xn;
        if (!isnan(xp) && fx != fp)
            xn = x - fx * (x - xp) / (fx - fp);
        else
            xn = x - fx / slope;
        if (!isnan(lo) && !isnan(hi)) {
            double wnow = fabs(hi - lo);
            if (wnow <= 0.5 * width)
                width = wnow, slow = 0;
            else if (++slow >= 3)
                width = wnow, slow = 0, xn = NAN;
            if (!(xn > fmin(lo, hi) && xn < fmax(lo, hi))) xn = 0.5 * (lo + hi);
            if (wnow < 1e-14) break;
        } else {
            double step = isnan(xp) ? 4 * deg : 4 * fmax(fabs(x - xp), deg / 4);
            if (!isfinite(xn) || fabs(xn - x) > step) xn = x + (fx < 0 ? step : -step);
            xn = fmax(-span, fmin(span, xn));
            if (xn == x) break; /* at the end of the range, still short */
        }
        xp = x, fp = fx;
        x = xn;
        fx = trim_fn(x, &c);
        tmin = fmin(tmin, fx), tmax = fmax(tmax, fx);
    }
    if (c.failed || !isfinite(fx) || isnan(lo) || isnan(hi))
        return err_set(e, "no collective within 25 deg of %.3g deg gives %.6g N (%.6g to %.6g N)",
                       f->collective_rad * 180 / M_PI, thrust_N, thrust_N + tmin, thrust_N + tmax);
    /* bracketed but not to tolerance (a kink in the thrust): the best end */
    f->collective_rad += x;
    return disk_solve(d, f, L, e);
}
