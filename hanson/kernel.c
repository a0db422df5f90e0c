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

void hanson_init(void)
{
    gsl_set_error_handler_off();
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
    int st = gsl_sf_bessel_Jn_e(n, x, &res);
    if (st == GSL_EUNDRFLW)
        return 0;
    return st == GSL_SUCCESS ? sign * res.val : NAN;
}

/* J_n(x) for n = n0..n0+count-1 into J: one downward recurrence when the
 * orders are all >= 0 (GSL's array), else one call each. */
static void bessel_orders(int n0, int count, double x, double *J)
{
    if (n0 >= 0 && x > 0 && gsl_sf_bessel_Jn_array(n0, n0 + count - 1, x, J) == GSL_SUCCESS)
        return;
    for (int i = 0; i < count; i++)
        J[i] = hanson_bessel_j(n0 + i, x);
}

#define KMAX 64

void hanson_harmonic(const struct hanson_rotor *r, const struct hanson_observer *o, int m,
                     double complex *CL, double complex *CV)
{
    const int mB = m * r->B, K = r->K > KMAX ? KMAX : r->K;
    const double MT = r->omega_radps * r->R_m / r->c0_mps;
    const double Dop = 1 - r->M * o->cos_theta;
    const double sin_a = sqrt(fmax(0, 1 - o->cos_theta_a * o->cos_theta_a));
    const double km = mB * r->omega_radps / r->c0_mps;
    const double complex carrier = cexp(I * km * o->r_e_m);
    /* per station, the orders mB - K .. mB + K share one argument */
    double complex accL[2 * KMAX + 1] = {0};
    double complex accV = 0;
    double J[2 * KMAX + 1];
    for (int s = 0; s < r->n; s++) {
        const struct hanson_station *st = &r->st[s];
        double z = st->z;
        double zeta = atan(r->M * r->cos_alpha / (z * MT)), cz = cos(zeta), sz = sin(zeta);
        double arg = mB * z * MT * sin_a / Dop;
        bessel_orders(mB - K, 2 * K + 1, arg, J); /* J[i]: order mB - K + i */
        double lift = mB * z * MT * o->cos_theta_a / Dop;
        for (int k = -K; k <= K; k++) {
            int n = mB - k, ka = abs(k);
            double kx = 2 * st->BD * (n * cz / z + mB * MT * o->cos_theta_a * sz / Dop);
            /* F_-k = conj(F_k); spin -1 takes the conjugate of both */
            int cj = (k < 0) != (r->conj_loads != 0);
            double complex fx = cj ? conj(st->fx[ka]) : st->fx[ka];
            double complex fp = cj ? conj(st->fphi[ka]) : st->fphi[ka];
            double psi = hanson_psi_L(kx);
            accL[k + K] += (lift * fx - n * fp) * psi * J[K - k] * st->dz / z;
        }
        /* thickness: steady, k = 0, order mB */
        double kx0 = 2 * st->BD * (mB * cz / z + mB * MT * o->cos_theta_a * sz / Dop);
        double amp = 2 * mB * st->BD * MT / Dop;
        accV += amp * amp * st->tb * hanson_psi_V(kx0) * J[K] * st->dz;
    }
    double complex sumL = 0;
    for (int k = -K; k <= K; k++)
        sumL += cexp(I * (mB - k) * (o->phi_a_rad - M_PI / 2)) * accL[k + K];
    *CL = I * r->B * carrier / (4 * M_PI * o->r_e_m * Dop) * sumL;
    *CV = -r->rho0_kgpm3 * r->c0_mps * r->c0_mps * r->B * carrier *
          cexp(I * mB * (o->phi_a_rad - M_PI / 2)) / (4 * M_PI * (o->r_e_m / r->R_m) * Dop) * accV;
}
