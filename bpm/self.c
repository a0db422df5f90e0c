/* self: airfoil self-noise of a section (NASA RP-1218).  See self.h. */
#include "self.h"

#include <math.h>

static double sq(double x)
{
    return x * x;
}

/* ---- the boundary layer (Eqs. 2-16) ---- */

/* Suction side over zero incidence: delta*_s / delta*0 and delta_s / delta0. */
static void suction(double a, int tripped, double *dstar, double *delta)
{
    if (tripped) {
        if (a <= 5)
            *dstar = pow(10, 0.0679 * a), *delta = pow(10, 0.0311 * a);
        else if (a <= 12.5)
            *dstar = 0.381 * pow(10, 0.1516 * a), *delta = 0.3468 * pow(10, 0.1231 * a);
        else
            *dstar = 14.296 * pow(10, 0.0258 * a), *delta = 5.718 * pow(10, 0.0258 * a);
    } else {
        if (a <= 7.5)
            *dstar = pow(10, 0.0679 * a), *delta = pow(10, 0.03114 * a);
        else if (a <= 12.5)
            *dstar = 0.0162 * pow(10, 0.3066 * a), *delta = 0.0303 * pow(10, 0.2336 * a);
        else
            *dstar = 52.42 * pow(10, 0.0258 * a), *delta = 12 * pow(10, 0.0258 * a);
    }
}

void bpm_boundary_layer(double c, double re, double alpha_deg, int tripped, struct bpm_bl *bl)
{
    double L = log10(re), a = fmin(fabs(alpha_deg), 25);
    if (tripped) {
        bl->delta0 = c * pow(10, 1.892 - 0.9045 * L + 0.0596 * L * L);
        bl->dstar0 = c * (re <= 3e5 ? 0.0601 * pow(re, -0.114)
                                    : pow(10, 3.411 - 1.5397 * L + 0.1059 * L * L));
    } else {
        bl->delta0 = c * pow(10, 1.6569 - 0.9045 * L + 0.0596 * L * L);
        bl->dstar0 = c * pow(10, 3.0187 - 1.5397 * L + 0.1059 * L * L);
    }
    bl->delta_p = bl->delta0 * pow(10, -0.04175 * a + 0.00106 * a * a);
    bl->dstar_p = bl->dstar0 * pow(10, -0.0432 * a + 0.00113 * a * a);
    double ds, d;
    suction(a, tripped, &ds, &d);
    bl->dstar_s = bl->dstar0 * ds, bl->delta_s = bl->delta0 * d;
}

/* ---- TBL-TE and separation: the spectral shapes (Eqs. 31-50) ---- */

double bpm_st1(double mach)
{
    return 0.02 * pow(mach, -0.6);
}

double bpm_st2(double mach, double alpha_deg)
{
    double a = fabs(alpha_deg), st1 = bpm_st1(mach);
    if (a < 1.333) return st1;
    if (a <= 12.5) return st1 * pow(10, 0.0054 * sq(a - 1.333));
    return 4.72 * st1;
}

double bpm_k1(double re)
{
    if (re < 2.47e5) return -4.31 * log10(re) + 156.3;
    if (re <= 8.0e5) return -9.0 * log10(re) + 181.6;
    return 128.5;
}

double bpm_dk1(double alpha_deg, double re_dstar_p)
{
    return re_dstar_p <= 5000 ? fabs(alpha_deg) * (1.43 * log10(re_dstar_p) - 5.29) : 0;
}

double bpm_k2(double re, double mach, double alpha_deg)
{
    double a = fabs(alpha_deg);
    double gamma = 27.094 * mach + 3.31, gamma0 = 23.43 * mach + 4.651;
    double beta = 72.65 * mach + 10.74, beta0 = -34.19 * mach - 13.82;
    double k1 = bpm_k1(re);
    if (a < gamma0 - gamma) return k1 - 1000;
    if (a <= gamma0 + gamma) return k1 + sqrt(sq(beta) - sq(beta / gamma) * sq(a - gamma0)) + beta0;
    return k1 - 12; /* RP-1218's jump, not a continuous join */
}

static double a_min(double a)
{
    if (a < 0.204) return sqrt(67.552 - 886.788 * a * a) - 8.219;
    if (a <= 0.244) return -32.665 * a + 3.981;
    return -142.795 * a * a * a + 103.656 * a * a - 57.757 * a + 6.006;
}

static double a_max(double a)
{
    if (a < 0.13) return sqrt(67.552 - 886.788 * a * a) - 8.219;
    if (a <= 0.321) return -15.901 * a + 1.098;
    return -4.669 * a * a * a + 3.491 * a * a - 16.699 * a + 1.149;
}

static double b_min(double b)
{
    if (b < 0.13) return sqrt(16.888 - 886.788 * b * b) - 4.109;
    if (b <= 0.145) return -83.607 * b + 8.138;
    return -817.810 * b * b * b + 355.210 * b * b - 135.024 * b + 10.619;
}

static double b_max(double b)
{
    if (b < 0.10) return sqrt(16.888 - 886.788 * b * b) - 4.109;
    if (b <= 0.187) return -31.313 * b + 1.854; /* the listing's slope; the text's -31.330 */
    return -80.541 * b * b * b + 44.174 * b * b - 39.381 * b + 2.344;
}

/* a0 and b0 of Eqs. 38 and 44: where the shape is 20 dB down. */
static double edge(double re, double lo, double k, double hi)
{
    if (re < 9.52e4) return lo;
    if (re <= 8.57e5) return -k * sq(re - 8.57e5) + hi;
    return hi;
}

double bpm_a(double st_ratio, double re)
{
    double a = fabs(log10(st_ratio)), a0 = edge(re, 0.57, 9.57e-13, 1.13);
    double ar = (-20 - a_min(a0)) / (a_max(a0) - a_min(a0));
    return a_min(a) + ar * (a_max(a) - a_min(a));
}

double bpm_b(double st_ratio, double re)
{
    double b = fabs(log10(st_ratio)), b0 = edge(re, 0.30, 4.48e-13, 0.56);
    double br = (-20 - b_min(b0)) / (b_max(b0) - b_min(b0));
    return b_min(b) + br * (b_max(b) - b_min(b));
}

/* ---- directivity (App. B) ---- */

double bpm_dh(double theta, double phi, double mach)
{
    double mc = 0.8 * mach, ct = cos(theta);
    return 2 * sq(sin(theta / 2)) * sq(sin(phi)) / ((1 + mach * ct) * sq(1 + (mach - mc) * ct));
}

double bpm_dl(double theta, double phi, double mach)
{
    return sq(sin(theta)) * sq(sin(phi)) / pow(1 + mach * cos(theta), 4);
}

/* ---- the mechanisms ---- */

/* 10 log of the scaling of a level: a thickness x, M^n, span, D, r_e. */
static double scale(double x, double mach, double n, double L, double d, double r_e)
{
    return 10 * log10(x * pow(mach, n) * L * d / (r_e * r_e));
}

/* TBL-TE (Eqs. 24-27) and separation, deep stall above min(gamma0, 12.5). */
static void tbl_te(const struct bpm_section *s, const struct bpm_bl *bl, double f,
                   struct bpm_levels *o)
{
    double re = s->u * s->c / s->nu, a = fabs(s->alpha_deg), m = s->mach;
    double st1 = bpm_st1(m), st2 = bpm_st2(m, a), k1 = bpm_k1(re), k2 = bpm_k2(re, m, a);
    double st_p = f * bl->dstar_p / s->u, st_s = f * bl->dstar_s / s->u;
    double stall = fmin(23.43 * m + 4.651, 12.5);
    if (a > stall) {
        o->tbl_p = o->tbl_s = -INFINITY;
        o->sep = scale(bl->dstar_s, m, 5, s->L, s->dl, s->r_e) + bpm_a(st_s / st2, 3 * re) + k2;
        return;
    }
    double dk1 = bpm_dk1(a, s->u * bl->dstar_p / s->nu);
    o->tbl_p = scale(bl->dstar_p, m, 5, s->L, s->dh, s->r_e) + bpm_a(st_p / st1, re) + k1 - 3 + dk1;
    o->tbl_s = scale(bl->dstar_s, m, 5, s->L, s->dh, s->r_e) + bpm_a(st_s / ((st1 + st2) / 2), re) +
               k1 - 3;
    o->sep = k2 < k1 - 999
                 ? -INFINITY
                 : scale(bl->dstar_s, m, 5, s->L, s->dh, s->r_e) + bpm_b(st_s / st2, re) + k2;
}

/* LBL-VS (Eqs. 53-60), on an untripped boundary layer. */
static double g1(double e)
{
    double l = log10(e);
    if (e <= 0.5974) return 39.8 * l - 11.12;
    if (e <= 0.8545) return 98.409 * l + 2.0;
    if (e <= 1.17) return -5.076 + sqrt(2.484 - 506.25 * l * l);
    if (e <= 1.674) return -98.409 * l + 2.0;
    return -39.8 * l - 11.12;
}

static double g2(double d)
{
    double l = log10(d);
    if (d <= 0.3237) return 77.852 * l + 15.328;
    if (d <= 0.5689) return 65.188 * l + 9.125;
    if (d <= 1.7579) return -114.052 * l * l;
    if (d <= 3.0889) return -65.188 * l + 9.125;
    return -77.852 * l + 15.328;
}

static double lbl_vs(const struct bpm_section *s, const struct bpm_bl *bl, double f)
{
    double re = s->u * s->c / s->nu, a = fabs(s->alpha_deg);
    double st1 = re <= 1.3e5 ? 0.18 : re <= 4e5 ? 0.001756 * pow(re, 0.3931) : 0.28;
    double st_peak = st1 * pow(10, -0.04 * a), st = f * bl->delta_p / s->u;
    double re0 = a <= 3 ? pow(10, 0.215 * a + 4.978) : pow(10, 0.120 * a + 5.263);
    return scale(bl->delta_p, s->mach, 5, s->L, s->dh, s->r_e) + g1(st / st_peak) + g2(re / re0) +
           171.04 - 3.03 * a;
}

/* TEB-VS (Eqs. 70-82): g of Eqs. 76-82 at x (h / delta*_avg) and eta. */
static double g5(double x, double eta)
{
    double mu = x < 0.25    ? 0.1211
                : x <= 0.62 ? -0.2175 * x + 0.1755
                : x < 1.15  ? -0.0308 * x + 0.0596
                            : 0.0242;
    double m = x <= 0.02   ? 0
               : x <= 0.5  ? 68.724 * x - 1.35
               : x <= 0.62 ? 308.475 * x - 121.23
               : x <= 1.15 ? 224.811 * x - 69.354
               : x <= 1.2  ? 1583.28 * x - 1631.592
                           : 268.344;
    if (m < 0) m = 0;
    double eta0 = -sqrt(m * m * pow(mu, 4) / (6.25 + m * m * mu * mu));
    double k = 2.5 * sqrt(1 - sq(eta0 / mu)) - 2.5 - m * eta0;
    if (eta < eta0) return m * eta + k;
    if (eta < 0) return 2.5 * sqrt(1 - sq(eta / mu)) - 2.5;
    if (eta < 0.03616) return sqrt(1.5625 - 1194.99 * eta * eta) - 1.25;
    return -155.543 * eta + 4.375;
}

static double teb_vs(const struct bpm_section *s, const struct bpm_bl *bl, double f)
{
    if (!(s->h > 0)) return -INFINITY;
    double psi = s->psi_deg, x = s->h / ((bl->dstar_p + bl->dstar_s) / 2);
    double st = f * s->h / s->u;
    double peak = x >= 0.2 ? (0.212 - 0.0045 * psi) / (1 + 0.235 / x - 0.0132 / (x * x))
                           : 0.1 * x + 0.095 - 0.00243 * psi;
    double g4 = x <= 5 ? 17.5 * log10(x) + 157.5 - 1.114 * psi : 169.7 - 1.114 * psi;
    double eta = log10(st / peak);
    double g14 = g5(x, eta), g0 = g5(6.724 * x * x - 4.019 * x + 1.107, eta);
    double g = g0 + 0.0714 * psi * (g14 - g0);
    /* the code listing's clamps */
    if (g > 0) g = 0;
    double cap = g5(0.25, eta);
    if (g > cap) g = cap;
    return scale(s->h, s->mach, 5.5, s->L, s->dh, s->r_e) + g4 + g;
}

/* Tip vortex (Eqs. 61-67): no span; alpha'_tip as given. */
static double tip_vortex(const struct bpm_section *s, double f)
{
    double at = fabs(s->alpha_tip_deg);
    double l = s->c * (s->rounded_tip ? 0.008 * at
                       : at <= 2      ? 0.0230 + 0.0169 * at
                                      : 0.0378 + 0.0095 * at);
    double mmax = (1 + 0.036 * at) * s->mach, umax = s->u / s->mach * mmax;
    double st = f * l / umax;
    return 10 * log10(s->mach * s->mach * pow(mmax, 3) * l * l * s->dh / (s->r_e * s->r_e)) -
           30.5 * sq(log10(st) + 0.3) + 126;
}

void bpm_section_levels(const struct bpm_section *s, double f, struct bpm_levels *out)
{
    struct bpm_bl bl;
    bpm_boundary_layer(s->c, s->u * s->c / s->nu, s->alpha_deg, s->tripped, &bl);
    tbl_te(s, &bl, f, out);
    out->lbl = s->tripped ? -INFINITY : lbl_vs(s, &bl, f); /* bl is the untripped one */
    out->blunt = teb_vs(s, &bl, f);
    out->tip = s->alpha_tip_deg != 0 ? tip_vortex(s, f) : -INFINITY;
}

double bpm_dbsum(const double *l, int n)
{
    double e = 0;
    for (int i = 0; i < n; i++)
        if (l[i] > -INFINITY) e += pow(10, l[i] / 10);
    return e > 0 ? 10 * log10(e) : -INFINITY;
}
