#include "kernel.h"

#include "bessel.h"
#include "err.h"
#include "shape.h"

#include <math.h>
#include <stdlib.h>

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

#define KMAX 64
#define NSTACK 128

/* Psi_L and Psi_V of k from sin(k/2) and cos(k/2) (docs/physics.md §4.4). */
static double psi_L_sc(double k, double s)
{
    return fabs(k) < 0.1 ? hanson_psi_L(k) : 2 / k * s;
}

static double psi_V_sc(double k, double s, double c)
{
    return fabs(k) < 0.1 ? hanson_psi_V(k) : 8 / (k * k) * (2 / k * s - c);
}

/* What the harmonics share at each station: the helix angle (tan zeta =
 * M cos alpha / (z M_T)) and sin, cos of half the step of kx in k. */
struct station_geo {
    double cz, sz, sd, cd, d;
};

/* Harmonic m; ph[s] = e^(i kx_0 / 2) of each station (kx_0 = kx at k = 0). */
static void harmonic(const struct hanson_rotor *r, const struct hanson_observer *o, int m,
                     const struct station_geo *g, const double complex *ph, double complex *CL,
                     double complex *CV)
{
    const int mB = m * r->B, K = r->K > KMAX ? KMAX : r->K, nmax = mB + K;
    const double MT = r->omega_radps * r->R_m / r->c0_mps;
    const double Dop = 1 - r->M * o->cos_theta;
    const double cta = o->cos_theta_a, sin_a = sqrt(fmax(0, 1 - cta * cta));
    const double km = mB * r->omega_radps / r->c0_mps;
    const double complex carrier = cexp(I * km * o->r_e_m);
    /* per station, the orders mB - K .. mB + K share one argument */
    double complex accL[2 * KMAX + 1] = {0};
    double complex accV = 0;
    /* the Bessel functions of all stations at once: orders lo .. mB + K */
    const int lo = mB - K > 0 ? mB - K : 0, nrow = nmax - lo + 1, ns = r->n;
    double args[NSTACK], Jstack[NSTACK * 8];
    double *arg = ns <= NSTACK ? args : err_xrealloc(NULL, sizeof(double) * ns);
    double *J = ns * nrow <= NSTACK * 8 ? Jstack : err_xrealloc(NULL, sizeof(double) * ns * nrow);
    for (int s = 0; s < ns; s++)
        arg[s] = mB * r->st[s].z * MT * sin_a / Dop;
    bessel_j_many(nmax, lo, ns, arg, J);
    for (int s = 0; s < ns; s++) {
        const struct hanson_station *st = &r->st[s];
        double z = st->z, cz = g[s].cz, sz = g[s].sz, sd = g[s].sd, cd = g[s].cd, d = g[s].d;
        double lift = mB * z * MT * cta / Dop;
        /* kx is linear in k: kx_k = kx_0 - k d; sin and cos of kx_k / 2 by
         * rotating those of kx_0 / 2 by -+d / 2 */
        double kx0 = 2 * st->BD * (mB * cz / z + mB * MT * cta * sz / Dop);
        double s0 = cimag(ph[s]), c0 = creal(ph[s]);
        for (int dir = -1; dir <= 1; dir += 2) {
            double sk = s0, ck = c0;
            for (int ka = dir < 0 ? 0 : 1; ka <= K; ka++) {
                int k = dir * ka, n = mB - k;
                if (ka > 0) { /* angle kx_k / 2 = kx_(k-dir) / 2 - dir d / 2 */
                    double sn = sk * cd - dir * ck * sd;
                    ck = ck * cd + dir * sk * sd, sk = sn;
                }
                double kx = kx0 - k * d;
                /* F_-k = conj(F_k); spin -1 takes the conjugate of both */
                int cj = (k < 0) != (r->conj_loads != 0);
                double complex fx = cj ? conj(st->fx[ka]) : st->fx[ka];
                double complex fp = cj ? conj(st->fphi[ka]) : st->fphi[ka];
                double Jn = J[(size_t)(abs(n) - lo) * ns + s];
                Jn = n < 0 && n % 2 ? -Jn : Jn;
                double complex psi = r->loading ? shape_psi(r->loading, kx) : psi_L_sc(kx, sk);
                accL[k + K] += (lift * fx - n * fp) * psi * Jn * st->dz / z;
            }
        }
        /* thickness: steady, k = 0, order mB */
        double amp = 2 * mB * st->BD * MT / Dop;
        double complex psi = r->thickness ? shape_psi(r->thickness, kx0) : psi_V_sc(kx0, s0, c0);
        accV += amp * amp * st->tb * psi * J[(size_t)(mB - lo) * ns + s] * st->dz;
    }
    if (arg != args) free(arg);
    if (J != Jstack) free(J);
    double complex sumL = 0;
    for (int k = -K; k <= K; k++)
        sumL += cexp(I * (mB - k) * (o->phi_a_rad - M_PI / 2)) * accL[k + K];
    *CL = I * r->B * carrier / (4 * M_PI * o->r_e_m * Dop) * sumL;
    *CV = -r->rho0_kgpm3 * r->c0_mps * r->c0_mps * r->B * carrier *
          cexp(I * mB * (o->phi_a_rad - M_PI / 2)) / (4 * M_PI * (o->r_e_m / r->R_m) * Dop) * accV;
}

void hanson_harmonics(const struct hanson_rotor *r, const struct hanson_observer *o, int nm,
                      const int *m, double complex *CL, double complex *CV)
{
    const double MT = r->omega_radps * r->R_m / r->c0_mps;
    struct station_geo gs[NSTACK];
    struct station_geo *g = r->n <= NSTACK ? gs : err_xrealloc(NULL, sizeof *g * r->n);
    for (int s = 0; s < r->n; s++) {
        double z = r->st[s].z, tz = r->M * r->cos_alpha / (z * MT);
        g[s].cz = 1 / sqrt(1 + tz * tz), g[s].sz = tz * g[s].cz;
        g[s].d = 2 * r->st[s].BD * g[s].cz / z;
        sincos(g[s].d / 2, &g[s].sd, &g[s].cd);
    }
    /* e^(i kx_0 / 2) is (e^(i B c / 2))^m with kx_0 = m B c: one sincos a
     * station, then products from one harmonic to the next */
    const double Dop = 1 - r->M * o->cos_theta, cta = o->cos_theta_a;
    double complex phs[NSTACK], steps[NSTACK];
    double complex *ph = r->n <= NSTACK ? phs : err_xrealloc(NULL, sizeof *ph * r->n);
    double complex *u = r->n <= NSTACK ? steps : err_xrealloc(NULL, sizeof *u * r->n);
    for (int s = 0; s < r->n; s++) {
        double c = 2 * r->st[s].BD * (g[s].cz / r->st[s].z + MT * cta * g[s].sz / Dop), sn, cs;
        sincos(r->B * c / 2, &sn, &cs);
        u[s] = cs + I * sn;
    }
    int K = r->K > KMAX ? KMAX : r->K;
    for (int i = 0; i < nm; i++) {
        if (m[i] * r->B + K >= HANSON_MAX_ORDER) { /* refused by the stage */
            CL[i] = CV[i] = NAN;
            continue;
        }
        int step = i > 0 ? m[i] - m[i - 1] : 0;
        for (int s = 0; s < r->n; s++) {
            if (step >= 1 && step <= 4) {
                for (int j = 0; j < step; j++)
                    ph[s] *= u[s];
            } else {
                double sn, cs;
                sincos(m[i] * carg(u[s]), &sn, &cs); /* m (B c / 2), mod 2 pi */
                ph[s] = cs + I * sn;
            }
        }
        harmonic(r, o, m[i], g, ph, &CL[i], &CV[i]);
    }
    if (ph != phs) free(ph);
    if (u != steps) free(u);
    if (g != gs) free(g);
}

double hanson_work(int B, int K, int n, int nm, const int *m)
{
    if (K > KMAX) K = KMAX;
    double per_station = 0;
    for (int i = 0; i < nm; i++)
        per_station += 16 + (2 * K + 1) + ((double)m[i] * B + K) / 8;
    return per_station * n;
}

void hanson_harmonic(const struct hanson_rotor *r, const struct hanson_observer *o, int m,
                     double complex *CL, double complex *CV)
{
    hanson_harmonics(r, o, 1, &m, CL, CV);
}
