/* sphgrid: the grid of directions of a sphere/1 sphere, from its rows.  See
 * sphgrid.h. */
#include "sphgrid.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double sphgrid_lat_deg(int nlat, int i)
{
    return -90 + 180.0 * i / (nlat - 1);
}

double sphgrid_lon_deg(int nlon, int j)
{
    return 360.0 * j / nlon;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Adds key k to the open-addressing set (key, used, cap): 1 if it is new. */
static int set_insert(long long *key, unsigned char *used, size_t cap, long long k)
{
    size_t h = (size_t)((unsigned long long)k * 0x9E3779B97F4A7C15ull >> 20) & (cap - 1);
    while (used[h] && key[h] != k)
        h = (h + 1) & (cap - 1);
    if (used[h]) return 0;
    used[h] = 1;
    key[h] = k;
    return 1;
}

/* Keeps in v, sorted, one of each run of its n values that lie within 1e-7 of
 * each other, and returns their count.  A grid repeats a few hundred values
 * tens of thousands of times: they are found with a hash set on the values
 * rounded to 1e-8 first, and only the distinct ones are sorted. */
static size_t sort_unique(double *v, size_t n)
{
    size_t cap = 1024, m = 0;
    long long *key = err_xrealloc(NULL, cap * sizeof *key);
    unsigned char *used = memset(err_xrealloc(NULL, cap), 0, cap);
    for (size_t i = 0; i < n; i++) {
        if (2 * (m + 1) > cap) { /* grow: rehash the distinct values kept in v[0..m) */
            cap *= 2;
            key = err_xrealloc(key, cap * sizeof *key);
            used = memset(err_xrealloc(used, cap), 0, cap);
            for (size_t j = 0; j < m; j++)
                set_insert(key, used, cap, llround(v[j] * 1e8));
        }
        if (set_insert(key, used, cap, llround(v[i] * 1e8))) v[m++] = v[i];
    }
    free(key);
    free(used);
    qsort(v, m, sizeof *v, cmp_double);
    size_t u = 0;
    for (size_t i = 0; i < m; i++)
        if (u == 0 || v[i] - v[u - 1] > 1e-7) v[u++] = v[i];
    return u;
}

/* The step of the evenly spaced sorted values u[0..n), or -1 if they are not. */
static double even_step(const double *u, size_t n)
{
    if (n < 2) return -1;
    double step = (u[n - 1] - u[0]) / (double)(n - 1);
    for (size_t k = 0; k < n; k++)
        if (fabs(u[k] - (u[0] + (double)k * step)) > 1e-6) return -1;
    return step;
}

/* lon in 0..360, 360 less round-off being 0. */
static double wrap_lon(double lon)
{
    lon = fmod(lon, 360);
    if (lon < 0) lon += 360;
    if (lon > 360 - 1e-7) lon = 0;
    return lon;
}

static int fail(struct sphgrid_error *f, enum sphgrid_fault fault, size_t n, double lo, double hi,
                double step)
{
    memset(f, 0, sizeof *f);
    f->fault = fault, f->n = n, f->lo = lo, f->hi = hi, f->step = step;
    return -1;
}

static int lat_grid(const double *lat, size_t n, int partial, int *nlat, struct sphgrid_error *f)
{
    double *u = memcpy(err_xrealloc(NULL, n * sizeof *u), lat, n * sizeof *u);
    size_t nu = sort_unique(u, n);
    double step = even_step(u, nu), lo = u[0], hi = u[nu - 1];
    free(u);
    if (step <= 0) return fail(f, SPHGRID_LAT_UNEVEN, nu, lo, hi, step);
    *nlat = (int)lround(180 / step) + 1;
    if (fabs((*nlat - 1) * step - 180) > 1e-6) return fail(f, SPHGRID_LAT_STEP, nu, lo, hi, step);
    double off = (lo + 90) / step;
    if (!partial && (fabs(lo + 90) > 1e-6 || fabs(hi - 90) > 1e-6))
        return fail(f, SPHGRID_LAT_RANGE, nu, lo, hi, step);
    if (fabs(off - nearbyint(off)) > 1e-6) return fail(f, SPHGRID_LAT_OFFSET, nu, lo, hi, step);
    return 0;
}

/* The longitudes are those of the rows off the poles, whose longitude says
 * nothing (of all rows where only the poles are given). */
static int lon_grid(const double *lat, const double *lon, size_t n, int partial, int *nlon,
                    struct sphgrid_error *f)
{
    double *u = err_xrealloc(NULL, n * sizeof *u);
    size_t m = 0;
    for (size_t k = 0; k < n; k++)
        if (fabs(lat[k]) < 90 - 1e-7) u[m++] = wrap_lon(lon[k]);
    if (m == 0)
        for (size_t k = 0; k < n; k++)
            u[m++] = wrap_lon(lon[k]);
    size_t nu = sort_unique(u, m);
    /* 0 and 360 - 1e-8 may both survive the wrap: one value */
    if (nu > 1 && u[nu - 1] > 360 - 1e-6) nu--;
    double step = even_step(u, nu), lo = u[0], hi = u[nu - 1];
    free(u);
    if (step <= 0) return fail(f, SPHGRID_LON_UNEVEN, nu, lo, hi, step);
    *nlon = (int)lround(360 / step);
    if (fabs(*nlon * step - 360) > 1e-6) return fail(f, SPHGRID_LON_STEP, nu, lo, hi, step);
    if (!partial && (fabs(lo) > 1e-6 || (int)nu != *nlon))
        return fail(f, SPHGRID_LON_RANGE, nu, lo, hi, step);
    return 0;
}

/* Each row into its direction of g: -1 with f set for a row off the grid or
 * a direction given twice. */
static int place_rows(const double *lat, const double *lon, size_t n, const struct sphgrid *g,
                      size_t *row_of, struct sphgrid_error *f)
{
    int nlat = g->nlat, nlon = g->nlon;
    double dlat = 180.0 / (nlat - 1), dlon = 360.0 / nlon;
    for (size_t q = 0; q < n; q++) {
        double lo = wrap_lon(lon[q]);
        long i = lround((lat[q] + 90) / dlat), j = lround(lo / dlon) % nlon;
        double off_lon = fabs(lo - j * dlon);
        if (fabs(lat[q] - sphgrid_lat_deg(nlat, (int)i)) > 1e-6 ||
            fmin(off_lon, 360 - off_lon) > 1e-6) {
            fail(f, SPHGRID_OFF_GRID, 0, 0, 0, 0);
            f->row = q;
            return -1;
        }
        size_t k = (size_t)i * nlon + (size_t)j;
        if (row_of[k] != SPHGRID_NONE) {
            fail(f, SPHGRID_TWICE, 0, 0, 0, 0);
            f->row = q, f->first = row_of[k];
            return -1;
        }
        row_of[k] = q;
    }
    return 0;
}

/* A pole given by one row: the same direction at every longitude. */
static void spread_poles(const struct sphgrid *g, size_t *row_of)
{
    for (int i = 0; i < g->nlat; i += g->nlat - 1) {
        size_t *row = row_of + (size_t)i * g->nlon, given = 0, q = 0;
        for (int j = 0; j < g->nlon; j++)
            if (row[j] != SPHGRID_NONE) given++, q = row[j];
        if (given == 1)
            for (int j = 0; j < g->nlon; j++)
                row[j] = q;
    }
}

int sphgrid_build(const double *lat_deg, const double *lon_deg, size_t n, int partial,
                  struct sphgrid *g, size_t **row_of, struct sphgrid_error *f)
{
    *row_of = NULL;
    if (n == 0) return fail(f, SPHGRID_NO_ROWS, 0, 0, 0, 0);
    if (lat_grid(lat_deg, n, partial, &g->nlat, f) ||
        lon_grid(lat_deg, lon_deg, n, partial, &g->nlon, f))
        return -1;
    size_t nd = (size_t)g->nlat * (size_t)g->nlon;
    size_t *at = err_xrealloc(NULL, nd * sizeof *at);
    for (size_t k = 0; k < nd; k++)
        at[k] = SPHGRID_NONE;
    if (place_rows(lat_deg, lon_deg, n, g, at, f)) {
        free(at);
        return -1;
    }
    spread_poles(g, at);
    for (size_t k = 0; k < nd && !partial; k++)
        if (at[k] == SPHGRID_NONE) {
            fail(f, SPHGRID_MISSING, 0, 0, 0, 0);
            f->lat_deg = sphgrid_lat_deg(g->nlat, (int)(k / g->nlon));
            f->lon_deg = sphgrid_lon_deg(g->nlon, (int)(k % g->nlon));
            free(at);
            return -1;
        }
    *row_of = at;
    return 0;
}
