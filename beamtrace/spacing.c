/* spacing: the automatic launch spacing (see spacing.h). */
#include "spacing.h"

#include <math.h>

void spacing_auto(const struct profile *atm, vec3 src, double f_Hz, const double rxbox[6],
                  struct spacing_estimate *out)
{
    double L = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            L = fmax(L, hypot(rxbox[i] - src.x, rxbox[2 + j] - src.y));
    double z0 = fmin(src.z, rxbox[4]), z1 = fmax(src.z, rxbox[5]) + 0.25 * L;
    double t0, t1;
    profile_range(atm, &t0, &t1);
    /* outside the table the profile holds its end values: no gradient */
    z0 = fmax(z0, t0), z1 = fmin(z1, t1);
    out->z0 = z0, out->z1 = z1, out->range_m = L;
    out->grad = 0, out->z_grad = src.z, out->capped = 0;
    struct medium m;
    profile_at(atm, src.z, &m);
    double c = m.c;
    if (!profile_is_homogeneous(atm) && z1 >= z0) {
        /* 1 m steps: the spline's gradient between the table's rows */
        int n = (int)ceil(z1 - z0) + 1;
        for (int i = 0; i <= n; i++) {
            double z = i == n ? z1 : z0 + i;
            if (z > z1) z = z1;
            profile_at(atm, z, &m);
            double g = fabs(m.c1) + hypot(m.vx1, m.vy1);
            if (g > out->grad) out->grad = g, out->z_grad = z, c = m.c;
        }
    }
    out->f_Hz = f_Hz;
    /* Phi = k kappa L^2 dtheta^2 per unit dtheta^2 */
    double per = 2 * M_PI * f_Hz / c * (out->grad / c) * L * L;
    double d = SPACING_MAX_DEG;
    if (per > 0) d = fmin(d, sqrt(SPACING_PHI / per) * 180 / M_PI);
    if (d < SPACING_MIN_DEG) d = SPACING_MIN_DEG, out->capped = 1;
    out->dtheta_deg = d;
    double r = d * M_PI / 180;
    out->phi = per * r * r;
}
