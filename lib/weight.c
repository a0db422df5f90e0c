/* weight: A-weighting and decibel arithmetic.  See weight.h. */
#include "weight.h"

#include <math.h>

/* The pole frequencies of IEC 61672-1 Annex E (E.2-E.5) [Hz]. */
static const double F1_HZ = 20.598997, F2_HZ = 107.65265, F3_HZ = 737.86223, F4_HZ = 12194.217;

/* 20 lg R_A(f) without the normalisation. */
static double a_unnormalised_dB(double f_Hz)
{
    const double f2 = f_Hz * f_Hz;
    const double num = F4_HZ * F4_HZ * f2 * f2;
    const double den = (f2 + F1_HZ * F1_HZ) * sqrt((f2 + F2_HZ * F2_HZ) * (f2 + F3_HZ * F3_HZ)) *
                       (f2 + F4_HZ * F4_HZ);
    return 20.0 * log10(num / den);
}

double weight_a_dB(double f_Hz)
{
    if (!(f_Hz >= 0)) return NAN;
    if (f_Hz == 0) return -INFINITY;
    if (isinf(f_Hz)) return -INFINITY;
    /* A1000 of the standard (-2.000 dB as printed): computed, so that
     * A(1000 Hz) is 0 to the last digit. */
    return a_unnormalised_dB(f_Hz) - a_unnormalised_dB(1000.0);
}

double db_from_prms(double p_Pa)
{
    if (!(p_Pa >= 0)) return NAN;
    return 20.0 * log10(p_Pa / WEIGHT_P_REF_PA);
}

double db_to_prms(double L_dB)
{
    return WEIGHT_P_REF_PA * pow(10.0, L_dB / 20.0);
}

double db_to_energy(double L_dB)
{
    return pow(10.0, L_dB / 10.0);
}

double db_from_energy(double e)
{
    if (!(e >= 0)) return NAN;
    return 10.0 * log10(e);
}

double db_add(double a_dB, double b_dB)
{
    double L[2] = {a_dB, b_dB};
    return db_sum(L, 2);
}

double db_sum(const double *L_dB, size_t n)
{
    double top = -INFINITY;
    size_t itop = 0;
    for (size_t i = 0; i < n; i++) {
        if (isnan(L_dB[i])) return NAN;
        if (L_dB[i] > top) {
            top = L_dB[i];
            itop = i;
        }
    }
    if (isinf(top)) return top;
    double s = 1; /* the largest term, 10^0 */
    for (size_t i = 0; i < n; i++)
        if (i != itop) s += pow(10.0, (L_dB[i] - top) / 10.0);
    return top + 10.0 * log10(s);
}

double db_mean(const double *L_dB, const double *w, size_t n)
{
    double top = -INFINITY, wsum = 0;
    for (size_t i = 0; i < n; i++) {
        if (!(w[i] >= 0)) return NAN;
        if (w[i] == 0) continue;
        if (isnan(L_dB[i])) return NAN;
        wsum += w[i];
        if (L_dB[i] > top) top = L_dB[i];
    }
    if (!(wsum > 0)) return NAN;
    if (isinf(top)) return top;
    double s = 0;
    for (size_t i = 0; i < n; i++)
        if (w[i] > 0) s += w[i] * pow(10.0, (L_dB[i] - top) / 10.0);
    return top + 10.0 * log10(s / wsum);
}
