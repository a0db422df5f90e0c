/* rotor: Glauert inflow, power and collective of one rotor.  See rotor.h. */
#include "rotor.h"

#include <float.h>
#include <math.h>

/* Tip speed Omega R, or NaN if R or Omega is not a positive finite number. */
static double tip_speed(const struct rotor_params *p)
{
    if (!p || !isfinite(p->R_m) || !isfinite(p->omega_radps) || !(p->R_m > 0) ||
        !(p->omega_radps > 0))
        return NAN;
    return p->omega_radps * p->R_m;
}

int rotor_params_check(const struct rotor_params *p, struct err *e)
{
    if (!p) return err_set(e, "rotor: no rotor parameters");
    const struct {
        const char *name;
        double v;
        int zero_ok; /* 1: >= 0, 0: > 0, 2: any finite value */
    } f[] = {
        {"R_m", p->R_m, 0},
        {"omega_radps", p->omega_radps, 0},
        {"rho_kgpm3", p->rho_kgpm3, 0},
        {"solidity", p->solidity, 0},
        {"cd0", p->cd0, 1},
        {"k_induced", p->k_induced, 0},
        {"lift_slope_prad", p->lift_slope_prad, 0},
        {"twist_rad", p->twist_rad, 2},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        if (!isfinite(f[i].v)) return err_set(e, "rotor: %s is not finite (%g)", f[i].name, f[i].v);
        if (f[i].zero_ok == 0 && !(f[i].v > 0))
            return err_set(e, "rotor: %s must be positive (%g)", f[i].name, f[i].v);
        if (f[i].zero_ok == 1 && f[i].v < 0)
            return err_set(e, "rotor: %s must not be negative (%g)", f[i].name, f[i].v);
    }
    return 0;
}

/* Glauert in non-dimensional form: g(l) = 2 l sqrt(mu^2 + (l - lw)^2), and
 * its derivative dg/dl = 2 s + 2 l (l - lw)/s, s = sqrt(mu^2 + (l - lw)^2)
 * (= 2 s for l = 0 whatever s). */
static double glauert_g(double l, double mu, double lw)
{
    return 2.0 * l * hypot(mu, l - lw);
}

static double glauert_dg(double l, double mu, double lw)
{
    double s = hypot(mu, l - lw);
    if (s == 0) return 2.0 * l > 0 ? INFINITY : 0.0; /* |l - lw| kink at mu = 0 (C_T = 0) */
    return 2.0 * s + 2.0 * l * (l - lw) / s;
}

/* The root of g(l) = ct in [lo, hi], where g(lo) <= ct <= g(hi) and g is
 * increasing on [lo, hi]: Newton from x0, falling back to bisection whenever
 * a Newton step would leave the bracket or would not be half the step before
 * (Numerical Recipes' rtsafe).  Ends when the step or the bracket is a few
 * ulps of the root, which takes < 10 iterations except near a fold. */
static double glauert_bracketed(double ct, double mu, double lw, double lo, double hi, double x0)
{
    if (glauert_g(lo, mu, lw) - ct >= 0) return lo;
    if (glauert_g(hi, mu, lw) - ct <= 0) return hi;
    double x = (x0 > lo && x0 < hi) ? x0 : 0.5 * (lo + hi);
    double dx_old = hi - lo;
    for (int it = 0; it < 400; it++) {
        double f = glauert_g(x, mu, lw) - ct;
        if (f == 0) return x;
        if (f < 0)
            lo = x;
        else
            hi = x;
        if (hi - lo <= 2.0 * DBL_EPSILON * hi) return x;
        double df = glauert_dg(x, mu, lw);
        double xn = (df > 0 && isfinite(df)) ? x - f / df : NAN;
        if (!(xn > lo && xn < hi) || fabs(2.0 * f) > fabs(dx_old * df))
            xn = lo + 0.5 * (hi - lo); /* bisect */
        dx_old = xn - x;
        if (fabs(dx_old) <= 2.0 * DBL_EPSILON * fabs(xn)) return xn;
        x = xn;
    }
    return x; /* not reached: 400 halvings take any bracket below an ulp */
}

/* The largest root l >= 0 of g(l) = ct (ct > 0), see rotor.h. */
static double glauert_largest_root(double ct, double mu, double lw)
{
    const double lh = sqrt(0.5 * ct);
    /* Upper bounds (g(hi) >= ct):  g(l) >= 2 l |l - lw| gives
     * hi = max(lw, 0) + lh;  g(l) >= 2 l sqrt(mu^2 + min(lw, 0)^2) gives
     * ct / (2 sqrt(mu^2 + min(lw,0)^2)) (the forward-flight and climb limit). */
    double hi = (lw > 0 ? lw : 0.0) + lh;
    double ff = 2.0 * hypot(mu, lw < 0 ? lw : 0.0);
    if (mu * mu * 8.0 >= lw * lw || lw <= 0) {
        /* g' >= 0 on l >= 0: one root in [0, hi]. */
        if (ff > 0 && ct / ff < hi) hi = ct / ff;
        return glauert_bracketed(ct, mu, lw, 0.0, hi, hi);
    }
    /* lw > 2 sqrt(2) |mu|: local maximum at l1, local minimum at l2 (roots of
     * 2 l^2 - 3 lw l + lw^2 + mu^2 = 0); no cancellation, both terms >= 0. */
    double disc = sqrt((lw - 2.0 * M_SQRT2 * fabs(mu)) * (lw + 2.0 * M_SQRT2 * fabs(mu)));
    double l1 = 0.25 * (3.0 * lw - disc);
    double l2 = 0.25 * (3.0 * lw + disc);
    if (glauert_g(l2, mu, lw) <= ct) /* the hover branch exists: it is beyond l2 */
        return glauert_bracketed(ct, mu, lw, l2, hi, hi);
    /* Past the fold: the windmill-brake root, the only one, below l1. */
    return glauert_bracketed(ct, mu, lw, 0.0, l1, 0.5 * l1);
}

int rotor_inflow(const struct rotor_params *p, double ct, double u_mps, double w_mps,
                 double *w_in_mps, struct err *e)
{
    if (!w_in_mps) return err_set(e, "rotor_inflow: no output");
    *w_in_mps = NAN;
    if (!p) return err_set(e, "rotor_inflow: no rotor parameters");
    if (!isfinite(p->R_m) || !(p->R_m > 0))
        return err_set(e, "rotor_inflow: radius must be positive and finite (%g m)", p->R_m);
    if (!isfinite(p->omega_radps) || !(p->omega_radps > 0))
        return err_set(e, "rotor_inflow: rotational speed must be positive and finite (%g rad/s)",
                       p->omega_radps);
    if (!isfinite(ct)) return err_set(e, "rotor_inflow: thrust coefficient is not finite (%g)", ct);
    if (ct < 0) return err_set(e, "rotor_inflow: negative thrust coefficient (%g)", ct);
    if (!isfinite(u_mps) || !isfinite(w_mps))
        return err_set(e, "rotor_inflow: velocity is not finite (u %g, w %g m/s)", u_mps, w_mps);
    const double vt = tip_speed(p);
    if (ct == 0) {
        *w_in_mps = 0.0;
        return 0;
    }
    const double mu = u_mps / vt, lw = w_mps / vt;
    if (!isfinite(mu) || !isfinite(lw))
        return err_set(e, "rotor_inflow: velocity %g, %g m/s overflows at tip speed %g m/s", u_mps,
                       w_mps, vt);
    *w_in_mps = vt * glauert_largest_root(ct, mu, lw);
    return 0;
}

int rotor_inflow_grad(const struct rotor_params *p, double ct, double u, double w, double w_in,
                      double *d_dct, double *d_du, double *d_dw)
{
    if (d_dct) *d_dct = NAN;
    if (d_du) *d_du = NAN;
    if (d_dw) *d_dw = NAN;
    const double vt = tip_speed(p);
    if (!isfinite(vt) || !isfinite(ct) || !isfinite(u) || !isfinite(w) || !isfinite(w_in) ||
        w_in < 0)
        return -1;
    const double mu = u / vt, lw = w / vt, l = w_in / vt;
    const double s = hypot(mu, l - lw);
    if (!(s > 0)) return -1;
    const double F_l = 2.0 * s + 2.0 * l * (l - lw) / s;
    if (!(F_l > 0) || !isfinite(F_l)) return -1;
    const double F_mu = 2.0 * l * mu / s;
    const double F_lw = -2.0 * l * (l - lw) / s;
    if (d_dct) *d_dct = vt / F_l;
    if (d_du) *d_du = -F_mu / F_l;
    if (d_dw) *d_dw = -F_lw / F_l;
    return 0;
}

double rotor_power_coefficient(const struct rotor_params *p, double ct, double u, double w,
                               double w_in)
{
    const double vt = tip_speed(p);
    if (!isfinite(vt)) return NAN;
    const double mu = u / vt;
    return ct * (p->k_induced * w_in - w) / vt +
           0.125 * p->solidity * p->cd0 * (1.0 + 4.65 * mu * mu);
}

double rotor_power_W(const struct rotor_params *p, double cp)
{
    if (!p) return NAN;
    const double vt = p->omega_radps * p->R_m;
    return p->rho_kgpm3 * M_PI * vt * vt * vt * p->R_m * p->R_m * cp;
}

double rotor_thrust_N(const struct rotor_params *p, double ct)
{
    if (!p) return NAN;
    const double vt = p->omega_radps * p->R_m;
    return p->rho_kgpm3 * M_PI * vt * vt * p->R_m * p->R_m * ct;
}

double rotor_collective_rad(const struct rotor_params *p, double ct, double u, double w,
                            double w_in)
{
    const double vt = tip_speed(p);
    if (!isfinite(vt)) return NAN;
    const double sa = p->solidity * p->lift_slope_prad;
    if (!(sa > 0)) return NAN;
    const double mu = u / vt, lam = (w_in - w) / vt;
    return 3.0 * (2.0 * ct / sa + 0.125 * p->twist_rad * mu * mu + 0.5 * lam) /
           (1.0 + 1.5 * mu * mu);
}
