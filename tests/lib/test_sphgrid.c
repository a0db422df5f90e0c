/* test_sphgrid: the sphere/1 grid of directions from rows in any order: where
 * each row lands, a pole given by one row, longitudes as -180..180, and each
 * way rows fail to be a grid (vtolnoise-records(5), sphere/1). */
#include "check.h"
#include "sphgrid.h"

#include <stdlib.h>

#define MAXROWS 4096

struct rows {
    size_t n;
    double lat[MAXROWS], lon[MAXROWS];
};

static void add(struct rows *r, double lat, double lon)
{
    r->lat[r->n] = lat, r->lon[r->n] = lon, r->n++;
}

/* A grid of step_deg (latitudes from -90 to 90, longitudes from lon0 by
 * step_deg, nlon of them); single_poles: a pole is one row at lon0. */
static void grid(struct rows *r, double step_deg, double lon0, int nlon, int single_poles)
{
    r->n = 0;
    int nlat = (int)lround(180 / step_deg) + 1;
    for (int i = 0; i < nlat; i++)
        for (int j = 0; j < nlon; j++)
            if (!(single_poles && (i == 0 || i == nlat - 1) && j > 0))
                add(r, -90 + step_deg * i, lon0 + step_deg * j);
}

static int build(const struct rows *r, int partial, struct sphgrid *g, size_t **at,
                 struct sphgrid_error *f)
{
    return sphgrid_build(r->lat, r->lon, r->n, partial, g, at, f);
}

/* Each row of a full grid lands on its own direction, in any order. */
static void test_places(void)
{
    static struct rows r;
    grid(&r, 30, 0, 12, 0);
    for (size_t k = 0; k < r.n / 2; k++) { /* reversed */
        double a = r.lat[k], b = r.lon[k];
        r.lat[k] = r.lat[r.n - 1 - k], r.lon[k] = r.lon[r.n - 1 - k];
        r.lat[r.n - 1 - k] = a, r.lon[r.n - 1 - k] = b;
    }
    struct sphgrid g;
    struct sphgrid_error f;
    size_t *at;
    CHECK(build(&r, 0, &g, &at, &f) == 0 && g.nlat == 7 && g.nlon == 12, "a 30 deg grid: 7 x 12");
    int ok = 1;
    for (int i = 0; i < g.nlat; i++)
        for (int j = 0; j < g.nlon; j++) {
            size_t q = at[(size_t)i * g.nlon + j];
            ok &= r.lat[q] == sphgrid_lat_deg(g.nlat, i) && r.lon[q] == sphgrid_lon_deg(g.nlon, j);
        }
    CHECK(ok, "every direction is the row of its latitude and longitude");
    free(at);
    for (size_t k = 0; k < r.n; k++)
        if (r.lon[k] > 180) r.lon[k] -= 360;
    CHECK(build(&r, 0, &g, &at, &f) == 0 && g.nlon == 12 && r.lon[at[1 * 12 + 9]] == -90,
          "longitudes as -180..180: lon -90 is lon 270");
    free(at);
}

/* A pole given by one row is that row at every longitude of the pole: the
 * same grid as the pole given at every longitude with that row's values. */
static void test_single_pole(void)
{
    static struct rows one, all;
    grid(&one, 10, 0, 36, 1);
    grid(&all, 10, 0, 36, 0);
    struct sphgrid g1, ga;
    struct sphgrid_error f;
    size_t *a1, *aa;
    CHECK(build(&one, 0, &g1, &a1, &f) == 0 && build(&all, 0, &ga, &aa, &f) == 0 &&
              g1.nlat == ga.nlat && g1.nlon == ga.nlon,
          "a sphere whose poles are single rows is a sphere/1 grid, the same as with full poles");
    int same = 1, poles = 1;
    for (int i = 0; i < g1.nlat; i++)
        for (int j = 0; j < g1.nlon; j++) {
            size_t k = (size_t)i * g1.nlon + j;
            same &= one.lat[a1[k]] == all.lat[aa[k]];
            if (i == 0 || i == g1.nlat - 1)
                poles &= a1[k] == a1[(size_t)i * g1.nlon];
            else
                same &= one.lon[a1[k]] == all.lon[aa[k]];
        }
    CHECK(same, "off the poles the rows land alike");
    CHECK(poles && a1[0] == 0 && one.lat[a1[g1.nlat * g1.nlon - 1]] == 90,
          "every longitude of a pole is its one row");
    free(a1);
    free(aa);
    /* a pole given at two longitudes is neither one row nor all */
    grid(&one, 10, 0, 36, 1);
    add(&one, -90, 10);
    CHECK(build(&one, 0, &g1, &a1, &f) == -1 && f.fault == SPHGRID_MISSING && f.lat_deg == -90 &&
              f.lon_deg == 20 && !a1,
          "a pole of two rows misses its other longitudes");
}

static void test_faults(void)
{
    static struct rows r;
    struct sphgrid g;
    struct sphgrid_error f;
    size_t *at;
    r.n = 0;
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_NO_ROWS, "no rows");
    grid(&r, 10, 0, 36, 0);
    for (size_t k = 0; k < r.n; k++)
        if (r.lat[k] == -40 && r.lon[k] == 120)
            r.lat[k] = r.lat[r.n - 1], r.lon[k] = r.lon[r.n - 1], r.n--;
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_MISSING && f.lat_deg == -40 &&
              f.lon_deg == 120,
          "a hole is named by its direction");
    grid(&r, 10, 0, 36, 0);
    add(&r, 0, 50);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_TWICE && f.row == r.n - 1 &&
              r.lat[f.first] == 0 && r.lon[f.first] == 50,
          "a direction given twice: both rows named");
    grid(&r, 10, 0, 36, 0);
    add(&r, 0, 370);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_TWICE, "lon 370 is lon 10");
    grid(&r, 10, 0, 36, 1);
    r.lon[0] = 5;
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_OFF_GRID && f.row == 0,
          "a pole row between the grid's longitudes is off the grid");
    grid(&r, 10, 0, 36, 0);
    for (size_t k = 0; k < r.n; k++)
        if (r.lat[k] == 0) r.lat[k] = 5;
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LAT_UNEVEN, "uneven latitudes");
    r.n = 0;
    for (int i = 0; i < 26; i++)
        for (int j = 0; j < 4; j++)
            add(&r, -90 + 7.0 * i, 90.0 * j);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LAT_STEP && f.step == 7,
          "a latitude step of 7 deg does not divide 180");
    r.n = 0;
    for (int i = 0; i < 18; i++)
        for (int j = 0; j < 36; j++)
            add(&r, -85 + 10.0 * i, 10.0 * j);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LAT_RANGE && f.lo == -85 &&
              f.hi == 85,
          "cell centres -85 .. 85 are not a sphere/1 grid: it holds the poles");
    grid(&r, 10, 5, 36, 0);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LON_RANGE && f.lo == 5,
          "longitudes from 5 deg are not a sphere/1 grid: they start at 0");
    r.n = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 10; j++)
            add(&r, -90 + 90.0 * i, 35.0 * j);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LON_STEP && f.step == 35,
          "a longitude step of 35 deg does not divide 360");
    r.n = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            add(&r, -90 + 90.0 * i, j * j * 10.0);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LON_UNEVEN && f.n == 4,
          "uneven longitudes");
}

/* partial: a hemisphere, its other half left to the caller */
static void test_partial(void)
{
    static struct rows r;
    struct sphgrid g;
    struct sphgrid_error f;
    size_t *at;
    r.n = 0;
    for (int i = 0; i < 10; i++)
        for (int j = 0; j < 36; j++)
            add(&r, -90 + 10.0 * i, 10.0 * j);
    CHECK(build(&r, 0, &g, &at, &f) == -1 && f.fault == SPHGRID_LAT_RANGE,
          "a hemisphere is not a sphere");
    CHECK(build(&r, 1, &g, &at, &f) == 0 && g.nlat == 19 && g.nlon == 36 && at[0] == 0 &&
              at[9 * 36 + 35] == r.n - 1 && at[10 * 36] == SPHGRID_NONE &&
              at[19 * 36 - 1] == SPHGRID_NONE,
          "partial: a hemisphere, the directions above it given by no row");
    free(at);
    for (size_t k = 0; k < r.n; k++)
        r.lat[k] += 5;
    CHECK(build(&r, 1, &g, &at, &f) == -1 && f.fault == SPHGRID_LAT_OFFSET,
          "partial: latitudes off the steps from -90");
}

int main(void)
{
    test_places();
    test_single_pole();
    test_faults();
    test_partial();
    return check_done();
}
