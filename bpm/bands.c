/* bands: 1/3-octave bands and their Doppler shift.  See bands.h. */
#include "bands.h"

#include <math.h>

double bands_centre(int n)
{
    return pow(10, n / 10.0);
}

void bands_edges(int n, double *lo, double *hi)
{
    *lo = pow(10, (n - 0.5) / 10), *hi = pow(10, (n + 0.5) / 10);
}

double bands_shift(const double *src, int n0, int nsrc, double d, double *out, int m0, int nout)
{
    double lost = 0;
    for (int i = 0; i < nsrc; i++) {
        if (!(src[i] > 0)) continue;
        double lo, hi;
        bands_edges(n0 + i, &lo, &hi);
        lo *= d, hi *= d;
        double density = src[i] / (hi - lo), kept = 0;
        /* the output bands the moved band can touch */
        int first = (int)floor(10 * log10(lo) + 0.5) - m0,
            last = (int)ceil(10 * log10(hi) - 0.5) - m0;
        for (int m = first < 0 ? 0 : first; m <= last && m < nout; m++) {
            double a, b;
            bands_edges(m0 + m, &a, &b);
            double w = fmin(b, hi) - fmax(a, lo);
            if (w > 0) out[m] += density * w, kept += density * w;
        }
        lost += src[i] - kept;
    }
    return lost;
}

double bands_doppler(const double r[3], const double v_src[3], const double x[3], double mach_obs,
                     double c0)
{
    double vr = (v_src[0] * r[0] + v_src[1] * r[1] + v_src[2] * r[2]) / c0;
    double xr = x[0] * r[0] + x[1] * r[1] + x[2] * r[2];
    return (1 - mach_obs * xr) / (1 - vr);
}
