#include "kernel.h"

#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

double hanson_psi_V(double k)
{
    if (fabs(k) < 0.1) {
        double k2 = k * k;
        return 2.0 / 3 - k2 / 60 + k2 * k2 / 6720 - k2 * k2 * k2 / 1451520;
    }
    return 8 / (k * k) * (2 / k * sin(k / 2) - cos(k / 2));
}

double hanson_psi_L(double k)
{
    if (fabs(k) < 0.1) {
        double k2 = k * k;
        return 1 - k2 / 24 + k2 * k2 / 1920;
    }
    return 2 / k * sin(k / 2);
}

double hanson_bessel_j(int n, double x)
{
    int sign = 1;
    if (n < 0) {
        n = -n;
        sign = n % 2 ? -1 : 1;
    }
    if (x < 0) { /* J_n(-x) = (-1)^n J_n(x) */
        x = -x;
        sign *= n % 2 ? -1 : 1;
    }
    gsl_sf_result res;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int st = gsl_sf_bessel_Jn_e(n, x, &res);
    gsl_set_error_handler(old);
    if (st == GSL_EUNDRFLW)
        return 0;
    return st == GSL_SUCCESS ? sign * res.val : NAN;
}

void hanson_harmonic(const struct hanson_rotor *r, const struct hanson_observer *o, int m,
                     double complex *CL, double complex *CV)
{
    const int mB = m * r->B;
    const double MT = r->omega_radps * r->R_m / r->c0_mps;
    const double Dop = 1 - r->M * o->cos_theta;
    const double sin_a = sqrt(fmax(0, 1 - o->cos_theta_a * o->cos_theta_a));
    const double km = mB * r->omega_radps / r->c0_mps;
    const double complex carrier = cexp(I * km * o->r_e_m);
    /* loading: the sum over k = -K..K, F_-k = conj(F_k) */
    double complex sumL = 0;
    for (int k = -r->K; k <= r->K; k++) {
        int n = mB - k, ka = abs(k);
        double complex ph = cexp(I * n * (o->phi_a_rad - M_PI / 2)), acc = 0;
        for (int s = 0; s < r->n; s++) {
            const struct hanson_station *st = &r->st[s];
            double z = st->z;
            double zeta = atan(r->M * r->cos_alpha / (z * MT));
            double kx = 2 * st->BD *
                        (n * cos(zeta) / z + mB * MT * o->cos_theta_a * sin(zeta) / Dop);
            /* F_-k = conj(F_k); spin -1 takes the conjugate of both */
            int cj = (k < 0) != (r->conj_loads != 0);
            double complex fx = cj ? conj(st->fx[ka]) : st->fx[ka];
            double complex fp = cj ? conj(st->fphi[ka]) : st->fphi[ka];
            double arg = mB * z * MT * sin_a / Dop;
            double J = hanson_bessel_j(n, arg);
            acc += ((mB * z * MT * o->cos_theta_a / Dop) * fx * hanson_psi_L(kx) -
                    n * fp * hanson_psi_L(kx)) *
                   J * st->dz / z;
        }
        sumL += ph * acc;
    }
    *CL = I * r->B * carrier / (4 * M_PI * o->r_e_m * Dop) * sumL;
    /* thickness: steady, k = 0 */
    double complex accV = 0;
    for (int s = 0; s < r->n; s++) {
        const struct hanson_station *st = &r->st[s];
        double z = st->z;
        double zeta = atan(r->M * r->cos_alpha / (z * MT));
        double kx = 2 * st->BD * (mB * cos(zeta) / z + mB * MT * o->cos_theta_a * sin(zeta) / Dop);
        double amp = 2 * mB * st->BD * MT / Dop;
        double arg = mB * z * MT * sin_a / Dop;
        accV += amp * amp * st->tb * hanson_psi_V(kx) * hanson_bessel_j(mB, arg) * st->dz;
    }
    *CV = -r->rho0_kgpm3 * r->c0_mps * r->c0_mps * r->B * carrier *
          cexp(I * mB * (o->phi_a_rad - M_PI / 2)) / (4 * M_PI * (o->r_e_m / r->R_m) * Dop) * accV;
}
