/* resample: radius, grid and rotation.  See resample.h. */
#include "resample.h"

#include "atmos.h"
#include "weight.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

double air_rho(const struct air *a)
{
    return a->p_Pa / (287.05287 * a->T_K);
}

double air_c(const struct air *a)
{
    return atmos_sound_speed(a->T_K);
}

void air_describe(const struct air *a, char *buf, size_t size)
{
    snprintf(buf, size, "T = %g K, rh = %g %%, p = %g Pa", a->T_K, a->rh_pct, a->p_Pa);
}

int resample_radius(struct sph *s, double r2, const struct air *a, struct err *e)
{
    if (s->m == 0)
        return err_set(e,
                       "%s:%ld: source '%s': an overall level (m = 0) has no frequency for "
                       "the absorption; resample the harmonics, then sum them",
                       s->file, s->line, s->source);
    double r1 = s->radius_m, dr = r2 - r1;
    double alpha = atmos_absorption_dBpm(s->f_Hz, a->T_K, a->p_Pa, a->rh_pct);
    if (!isfinite(alpha))
        return err_set(e,
                       "sphere: no ISO 9613-1 absorption at %g Hz in air of T = %g K, "
                       "rh = %g %%, p = %g Pa",
                       s->f_Hz, a->T_K, a->rh_pct, a->p_Pa);
    double gain_dB = -20 * log10(r2 / r1) - alpha * dr;
    double gain = pow(10, gain_dB / 20);
    double complex turn = cexp(I * 2 * M_PI * s->f_Hz / air_c(a) * dr);
    size_t n = sph_ndir(s);
    for (size_t k = 0; k < n; k++) {
        s->p[k] *= gain;
        if (s->pre) {
            double complex P = (s->pre[k] + I * s->pim[k]) * gain * turn;
            s->pre[k] = creal(P);
            s->pim[k] = cimag(P);
        }
        if (s->spla) s->spla[k] += gain_dB;
    }
    s->radius_m = r2;
    return 0;
}

/* out (allocated): in sampled on an nlat x nlon grid at (lat, lon - rot_deg). */
static void interpolate(struct sph *out, const struct sph *in, int nlat, int nlon, double rot_deg)
{
    *out = *in;
    sph_alloc(out, nlat, nlon, 0, in->spla != NULL, in->delta != NULL);
    for (int i = 0; i < nlat; i++)
        for (int j = 0; j < nlon; j++) {
            size_t k = (size_t)i * nlon + j;
            double lat = sph_lat_deg(nlat, i), lon = sph_lon_deg(nlon, j) - rot_deg;
            out->p[k] = sqrt(sph_sample_p2(in, lat, lon));
            if (in->spla) out->spla[k] = sph_sample(in->spla, in->nlat, in->nlon, lat, lon, 1);
            if (in->delta) out->delta[k] = sph_sample(in->delta, in->nlat, in->nlon, lat, lon, 0);
        }
}

void resample_grid(struct sph *out, const struct sph *in, int nlat, int nlon)
{
    interpolate(out, in, nlat, nlon, 0);
}

static void shift_columns(double *v, int nlat, int nlon, int shift)
{
    if (!v) return;
    double *row = err_xrealloc(NULL, (size_t)nlon * sizeof *row);
    for (int i = 0; i < nlat; i++) {
        double *r = v + (size_t)i * nlon;
        for (int j = 0; j < nlon; j++)
            row[((j + shift) % nlon + nlon) % nlon] = r[j];
        for (int j = 0; j < nlon; j++)
            r[j] = row[j];
    }
    free(row);
}

void resample_rotate(struct sph *s, double rot_deg)
{
    double steps = rot_deg / (360.0 / s->nlon);
    if (fabs(steps - nearbyint(steps)) < 1e-9) {
        int shift = (int)(lround(steps) % s->nlon);
        shift_columns(s->p, s->nlat, s->nlon, shift);
        shift_columns(s->pre, s->nlat, s->nlon, shift);
        shift_columns(s->pim, s->nlat, s->nlon, shift);
        shift_columns(s->spla, s->nlat, s->nlon, shift);
        shift_columns(s->delta, s->nlat, s->nlon, shift);
        return;
    }
    struct sph out;
    interpolate(&out, s, s->nlat, s->nlon, rot_deg);
    sph_free(s);
    *s = out;
}
