/* sphere_rows: a channel's rows as its noise sphere (see sphere_rows.h). */
#include "sphere_rows.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The sorted distinct values of v[0..n) (equal within 1e-9 deg); their count. */
static int distinct(const double *v, int n, double *out)
{
    memcpy(out, v, (size_t)n * sizeof *out);
    qsort(out, (size_t)n, sizeof *out, cmp_double);
    int k = 0;
    for (int i = 0; i < n; i++)
        if (!k || out[i] - out[k - 1] > 1e-9)
            out[k++] = out[i];
    return k;
}

/* What is wrong with the distinct latitudes la[0..nla) and longitudes
 * lo[0..nlo) as a grid, or NULL. */
static const char *not_grid(const double *la, int nla, const double *lo, int nlo)
{
    double dla = nla > 1 ? (la[nla - 1] - la[0]) / (nla - 1) : 180;
    double dlo = 360.0 / nlo;
    for (int i = 1; i < nla; i++)
        if (fabs(la[i] - la[0] - i * dla) > 1e-6)
            return "latitudes not evenly spaced";
    for (int j = 1; j < nlo; j++)
        if (fabs(lo[j] - lo[0] - j * dlo) > 1e-6)
            return "longitudes not evenly spaced over 360 degrees";
    if (nlo < 4)
        return "fewer than 4 longitudes";
    if (nla < 2 || la[0] > -90 + dla + 1e-6 || la[nla - 1] < 90 - dla - 1e-6)
        return "latitudes do not cover -90..90";
    return NULL;
}

/* The rows into the grid g of the distinct latitudes la (step dla) and
 * longitudes lo (step dlo): -1 with f set for a direction given twice or
 * one given by no row (a pole given by one row is given). */
static int fill(struct sphere_grid *g, const double *la, double dla, const double *lo, double dlo,
                const double *lat, const double *lon, const double complex *p, int n,
                struct sphere_rows_fault *f)
{
    int nla = g->nlat, nlo = g->nlon;
    char *seen = err_xrealloc(NULL, (size_t)nla * nlo);
    memset(seen, 0, (size_t)nla * nlo);
    int rc = 0;
    for (int k = 0; k < n && !rc; k++) {
        int i = (int)lround((lat[k] - la[0]) / dla), j = (int)lround((lon[k] - lo[0]) / dlo);
        j %= nlo;
        if (seen[i * nlo + j]++) {
            *f = (struct sphere_rows_fault){ROWS_TWICE, NULL, lat[k], lon[k]};
            rc = -1;
        }
        g->p[i * nlo + j] = p[k];
    }
    /* a pole is one direction: given by one row, it is that row at every
     * longitude (sphere/1, vtolnoise-records(5)) */
    for (int i = 0; i < nla && !rc; i += nla - 1) {
        int given = 0, j0 = 0;
        for (int j = 0; j < nlo; j++)
            if (seen[i * nlo + j])
                given++, j0 = j;
        if (given == 1 && fabs(fabs(la[i]) - 90) < 1e-9)
            for (int j = 0; j < nlo; j++)
                g->p[i * nlo + j] = g->p[i * nlo + j0], seen[i * nlo + j] = 1;
    }
    for (int i = 0; i < nla && !rc; i++)
        for (int j = 0; j < nlo && !rc; j++)
            if (!seen[i * nlo + j]) {
                *f = (struct sphere_rows_fault){ROWS_HOLE, NULL, la[i], lo[j]};
                rc = -1;
            }
    free(seen);
    return rc;
}

int sphere_rows_grid(struct sphere_grid *g, const double *lat_deg, const double *lon_deg,
                     const double complex *p, int n, struct sphere_rows_fault *f)
{
    double *la = err_xrealloc(NULL, (size_t)n * sizeof *la);
    double *lo = err_xrealloc(NULL, (size_t)n * sizeof *lo);
    int nla = distinct(lat_deg, n, la), nlo = distinct(lon_deg, n, lo);
    const char *bad = not_grid(la, nla, lo, nlo);
    int rc = 0;
    if (bad) {
        *f = (struct sphere_rows_fault){ROWS_NOT_GRID, bad, 0, 0};
        rc = -1;
    } else {
        double dla = (la[nla - 1] - la[0]) / (nla - 1), dlo = 360.0 / nlo;
        g->nlat = nla, g->nlon = nlo;
        g->lat0 = la[0] * M_PI / 180, g->dlat = dla * M_PI / 180;
        g->lon0 = lo[0] * M_PI / 180, g->dlon = dlo * M_PI / 180;
        g->p = err_xrealloc(NULL, (size_t)nla * nlo * sizeof *g->p);
        memset(g->p, 0, (size_t)nla * nlo * sizeof *g->p);
        rc = fill(g, la, dla, lo, dlo, lat_deg, lon_deg, p, n, f);
        if (rc) {
            free(g->p);
            g->p = NULL;
        }
    }
    free(la);
    free(lo);
    return rc;
}
