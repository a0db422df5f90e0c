/* bessel: J_n for the kernel, one order from GSL (the reference) and all
 * orders of many arguments by a recurrence (docs/physics.md §4.6). */
#include "bessel.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

void bessel_init(void)
{
    gsl_set_error_handler_off();
}

double bessel_j(int n, double x)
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
    if (st == GSL_EUNDRFLW) return 0;
    return st == GSL_SUCCESS ? sign * res.val : NAN;
}

/* Miller's downward recurrence normalised by J_0 + 2 (J_2 + J_4 + ...) = 1:
 * about 70 multiply-adds an argument for a rotor's orders and arguments,
 * where two GSL calls cost far more, and the ns recurrences are independent,
 * so the processor overlaps them.  The recurrence starts well above the
 * order and the argument (the start's error decays below 1e-12); values that
 * would overflow are rescaled on the way down, and orders far above the
 * argument come out as the tiny numbers, or 0, they are.  Tested against
 * GSL. */
void bessel_j_many(int nmax, int lo, int ns, const double *x, double *J)
{
    enum { CHUNK = 64 };
    for (int s0 = 0; s0 < ns; s0 += CHUNK) {
        int n_s = ns - s0 < CHUNK ? ns - s0 : CHUNK;
        double two_x[CHUNK], jn[CHUNK], jn1[CHUNK], norm[CHUNK], xmax = 0;
        for (int s = 0; s < n_s; s++) {
            double ax = fabs(x[s0 + s]);
            xmax = ax > xmax ? ax : xmax;
            two_x[s] = ax < 1e-300 ? 1 : 2 / ax;
            jn[s] = 1e-280, jn1[s] = 0, norm[s] = 0;
        }
        /* the start: above both nmax and x, J_N / J_(N-1) is about
         * x / (N + sqrt(N^2 - x^2)); go up until their product, the start's
         * weight against J_nmax, is below 1e-17, for the largest argument */
        int top = nmax > xmax ? nmax : (int)fmin(ceil(xmax), 1e6);
        for (double prod = 1; prod > 1e-17 && xmax > 1e-300;) {
            top++;
            prod *= xmax / (top + sqrt(fmax(0, (double)top * top - xmax * xmax)));
        }
        top += 4;
        top += top % 2;
        for (int n = top; n > 0; n--) {
            double w = (n - 1) % 2 == 0 && n > 1 ? 2 : 0;
            int big = 0;
            for (int s = 0; s < n_s; s++) {                /* independent chains, overlapped */
                double jm = n * two_x[s] * jn[s] - jn1[s]; /* J_(n-1) */
                jn1[s] = jn[s], jn[s] = jm;
                norm[s] += w * jm;
                big |= fabs(jm) > 1e250;
            }
            if (big) /* rescale what is kept (rare: x far below n) */
                for (int s = 0; s < n_s; s++) {
                    if (!(fabs(jn[s]) > 1e250)) continue;
                    jn[s] *= 1e-250, jn1[s] *= 1e-250, norm[s] *= 1e-250;
                    for (int k = n > lo ? n : lo; k <= nmax; k++)
                        J[(size_t)(k - lo) * ns + s0 + s] *= 1e-250;
                }
            if (n - 1 >= lo && n - 1 <= nmax)
                memcpy(J + (size_t)(n - 1 - lo) * ns + s0, jn, sizeof(double) * n_s);
        }
        for (int s = 0; s < n_s; s++) {
            double xs = x[s0 + s], inv = 1 / (norm[s] + jn[s]); /* + J_0 */
            for (int n = lo; n <= nmax; n++) {
                double *v = J + (size_t)(n - lo) * ns + s0 + s;
                if (fabs(xs) < 1e-300)
                    *v = n == 0;
                else /* J_n(-x) = (-1)^n J_n(x) */
                    *v *= xs < 0 && n % 2 ? -inv : inv;
            }
        }
    }
}

void bessel_j_all(int nmax, double x, double *J)
{
    bessel_j_many(nmax, 0, 1, &x, J);
}
