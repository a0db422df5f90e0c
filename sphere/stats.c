/* stats: statistics over a sphere.  See stats.h. */
#include "stats.h"

#include "num.h"
#include "weight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const struct region region_F = {"F", -30, 30, -30, 30};
const struct region region_R = {"R", -30, 30, 150, 210};

static int parse_pair(const char *s, size_t len, double *a, double *b)
{
    const char *colon = memchr(s, ':', len);
    if (!colon) return -1;
    if (num_parse_double(s, (size_t)(colon - s), a) != NUM_OK ||
        num_parse_double(colon + 1, len - (size_t)(colon + 1 - s), b) != NUM_OK)
        return -1;
    return isfinite(*a) && isfinite(*b) && *a <= *b ? 0 : -1;
}

int region_parse(const char *s, struct region *r, struct err *e)
{
    const char *eq = strchr(s, '='), *slash = eq ? strchr(eq, '/') : NULL;
    if (!eq || !slash || eq == s || (size_t)(eq - s) >= sizeof r->name ||
        parse_pair(eq + 1, (size_t)(slash - eq - 1), &r->lat0, &r->lat1) ||
        parse_pair(slash + 1, strlen(slash + 1), &r->lon0, &r->lon1))
        return err_set(e,
                       "region '%s': expected NAME=LAT0:LAT1/LON0:LON1 with LAT0 <= LAT1 and "
                       "LON0 <= LON1",
                       s);
    if (r->lat0 < -90 || r->lat1 > 90 || r->lon1 - r->lon0 > 360)
        return err_set(e, "region '%s': latitudes within -90..90, at most 360 deg of longitude", s);
    memcpy(r->name, s, (size_t)(eq - s));
    r->name[eq - s] = '\0';
    for (const char *p = r->name; *p; p++)
        if (!(*p == '_' || (*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'z') ||
              (*p >= 'A' && *p <= 'Z')))
            return err_set(e, "region '%s': a name of letters, digits and _", s);
    return 0;
}

int region_has(const struct region *r, double lat_deg, double lon_deg)
{
    const double tol = 1e-9;
    if (lat_deg < r->lat0 - tol || lat_deg > r->lat1 + tol) return 0;
    if (r->lon1 - r->lon0 >= 360 - tol) return 1;
    double from = fmod(lon_deg - r->lon0, 360);
    if (from < 0) from += 360;
    if (from > 360 - tol) from -= 360;
    return from <= r->lon1 - r->lon0 + tol;
}

/* The weighted mean of the levels of the directions that keep says. */
static double mean_of(const double *L, int nlat, int nlon, int energy, const struct region *rg,
                      double *w, int *count)
{
    size_t nd = (size_t)nlat * nlon;
    *count = 0;
    for (int i = 0; i < nlat; i++) {
        double sr = sph_cell_sr(nlat, nlon, i);
        for (int j = 0; j < nlon; j++) {
            size_t k = (size_t)i * nlon + j;
            int in =
                !isnan(L[k]) && (!rg || region_has(rg, sph_lat_deg(nlat, i), sph_lon_deg(nlon, j)));
            w[k] = in ? sr : 0;
            *count += in;
        }
    }
    if (*count == 0) return NAN;
    if (energy) return db_mean(L, w, nd);
    double s = 0, ws = 0;
    for (size_t k = 0; k < nd; k++)
        if (w[k] > 0) {
            s += w[k] * L[k];
            ws += w[k];
        }
    return s / ws;
}

int sphere_stats(const double *L, int nlat, int nlon, double radius_m, double rhoc, int energy,
                 const struct region *rg, int nrg, struct sph_stats *out, struct err *e)
{
    size_t nd = (size_t)nlat * nlon;
    long kmin = -1, kmax = -1;
    for (size_t k = 0; k < nd; k++) {
        if (isnan(L[k])) continue;
        if (kmin < 0 || L[k] < L[kmin]) kmin = (long)k;
        if (kmax < 0 || L[k] > L[kmax]) kmax = (long)k;
    }
    if (kmin < 0) return err_set(e, "no level on the sphere is a number");
    out->lmin = L[kmin];
    out->lmin_lat = sph_lat_deg(nlat, (int)(kmin / nlon));
    out->lmin_lon = sph_lon_deg(nlon, (int)(kmin % nlon));
    out->lmax = L[kmax];
    out->lmax_lat = sph_lat_deg(nlat, (int)(kmax / nlon));
    out->lmax_lon = sph_lon_deg(nlon, (int)(kmax % nlon));
    double *w = err_xrealloc(NULL, nd * sizeof *w);
    int count;
    out->lmean = mean_of(L, nlat, nlon, energy, NULL, w, &count);
    /* W = 4 pi r^2 <p^2> / (rho c): Lw = Lmean + 10 lg(4 pi r^2) + 10 lg(p0^2 / (rho c W0)) */
    out->lw = energy ? out->lmean + 10 * log10(4 * M_PI * radius_m * radius_m) +
                           10 * log10(WEIGHT_P_REF_PA * WEIGHT_P_REF_PA / (rhoc * 1e-12))
                     : NAN;
    out->di = energy ? out->lmax - out->lmean : NAN;
    for (int q = 0; q < nrg; q++) {
        out->region[q] = mean_of(L, nlat, nlon, energy, &rg[q], w, &count);
        if (count == 0) {
            free(w);
            return err_set(e,
                           "region %s (lat %g..%g, lon %g..%g) holds no direction of the "
                           "%g x %g deg grid",
                           rg[q].name, rg[q].lat0, rg[q].lat1, rg[q].lon0, rg[q].lon1,
                           180.0 / (nlat - 1), 360.0 / nlon);
        }
    }
    free(w);
    return 0;
}
