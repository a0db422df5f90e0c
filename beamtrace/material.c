/* material: locally reacting surfaces (docs/physics.md §5.6), time convention
 * e^(-i omega t): a porous ground has Re Z > 0 and Im Z > 0. */
#include "scene_int.h"

#include "num.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Delany & Bazley (1970) take X = rho0 f / sigma with the density of the air
 * the fit was made in; 1.2 kg/m3 is the value the published coefficients
 * (and the checks of docs/physics.md §5.6) go with. */
static const double DB_RHO0 = 1.2;

double complex material_impedance(const struct material *mat, double f_Hz)
{
    switch (mat->model) {
    case MAT_DELANY_BAZLEY: {
        double X = DB_RHO0 * f_Hz / mat->sigma_Pasm2;
        return 1 + 0.0571 * pow(X, -0.754) + I * 0.087 * pow(X, -0.732);
    }
    case MAT_MIKI: { /* Miki (1990): X' = f / sigma, sigma in Pa s/m2 */
        double a = pow(f_Hz / mat->sigma_Pasm2, -0.632);
        return 1 + 0.0699 * a + I * 0.1071 * a;
    }
    case MAT_RIGID: break;
    }
    return INFINITY;
}

double complex material_reflection(const struct material *mat, double f_Hz, double cos_inc)
{
    if (mat->model == MAT_RIGID) return 1;
    double complex zc = material_impedance(mat, f_Hz) * fabs(cos_inc);
    return (zc - 1) / (zc + 1);
}

int material_parse(const char *const *v, int n, struct material *m, char *why, size_t whysz)
{
    if (n >= 1 && strcmp(v[0], "rigid") == 0) {
        if (n != 1) {
            snprintf(why, whysz, "'rigid' takes no value, found '%s'", v[1]);
            return -1;
        }
        m->model = MAT_RIGID;
        m->sigma_Pasm2 = 0;
        return 0;
    }
    int db = n >= 1 && strcmp(v[0], "db") == 0, miki = n >= 1 && strcmp(v[0], "miki") == 0;
    if (!db && !miki) {
        snprintf(why, whysz, "unknown material '%s' (rigid, db SIGMA or miki SIGMA)",
                 n >= 1 ? v[0] : "");
        return -1;
    }
    double sigma;
    if (n != 2 || num_parse_double(v[1], strlen(v[1]), &sigma) != NUM_OK || !(sigma > 0) ||
        !isfinite(sigma)) {
        snprintf(why, whysz, "'%s' takes one flow resistivity in Pa s/m2 (> 0)%s%s%s", v[0],
                 n >= 2 ? ", found '" : "", n >= 2 ? v[1] : "", n >= 2 ? "'" : "");
        return -1;
    }
    m->model = db ? MAT_DELANY_BAZLEY : MAT_MIKI;
    m->sigma_Pasm2 = sigma;
    return 0;
}

const char *surface_name(enum surface_kind k)
{
    switch (k) {
    case SURF_GROUND: return "ground";
    case SURF_ROOF: return "roof";
    case SURF_FACADE: return "facade";
    case SURF_FREE: break;
    }
    return "free";
}
