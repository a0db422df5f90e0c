/* test_sphere_rows: a channel's rows of sphere/1 as the sphere the beams
 * start from.  A pole is one direction, and sphere/1 may give it by a single
 * row (vtolnoise-records(5), sphere(1)): such a sphere is the same sphere as
 * the one whose pole is repeated at every longitude, node for node, and its
 * field at the receivers is the same to the bit.  Rows in any order land on
 * their nodes; holes and directions given twice are named, and grids that
 * are not sphere/1's (cell centres, a pole short) are refused. */
#include "beamcase.h"
#include "sphere_rows.h"

#define STEP 10
#define NLAT (180 / STEP + 1)
#define NLON (360 / STEP)

struct rows {
    int n;
    double lat[NLAT * NLON + 4], lon[NLAT * NLON + 4];
    double complex p[NLAT * NLON + 4]; /* and a few more rows */
};

/* A directive source: a dipole along z plus a lobe to the left, with a
 * phase that turns with longitude; the poles one value each. */
static double complex level(double lat, double lon)
{
    if (fabs(lat) == 90) return lat > 0 ? 0.02 : 0.05 - 0.01 * I;
    double r = M_PI / 180;
    return (0.05 * fabs(sin(lat * r)) + 0.02 * (1 + cos(lat * r) * sin(lon * r))) *
           cexp(I * lon * r);
}

/* The rows, the poles at every longitude or (single_poles) at lon 0 only,
 * from the north pole down (not grid order). */
static void rows(struct rows *r, int single_poles)
{
    r->n = 0;
    for (int i = NLAT - 1; i >= 0; i--)
        for (int j = 0; j < NLON; j++) {
            double lat = -90 + STEP * i, lon = STEP * j;
            if (single_poles && fabs(lat) == 90 && j > 0) continue;
            r->lat[r->n] = lat, r->lon[r->n] = lon, r->p[r->n] = level(lat, lon);
            r->n++;
        }
}

static void test_single_pole(void)
{
    static struct rows all, one;
    rows(&all, 0);
    rows(&one, 1);
    struct sphere_grid ga, g1;
    struct sphere_rows_fault f;
    CHECK(sphere_rows_grid(&ga, all.lat, all.lon, all.p, all.n, &f) == 0 && ga.nlat == NLAT &&
              ga.nlon == NLON,
          "a 10 deg sphere: 19 x 36 nodes");
    int ok = 1;
    for (int i = 0; i < NLAT; i++)
        for (int j = 0; j < NLON; j++)
            ok &= ga.p[i * NLON + j] == level(-90 + STEP * i, STEP * j);
    CHECK(ok, "rows in any order land on their nodes");
    if (!CHECK(sphere_rows_grid(&g1, one.lat, one.lon, one.p, one.n, &f) == 0,
               "a sphere whose poles are one row each is a sphere (it was 'a hole at lat -90, lon "
               "10')"))
        return;
    CHECK(g1.nlat == ga.nlat && g1.nlon == ga.nlon && g1.lat0 == ga.lat0 && g1.dlat == ga.dlat &&
              g1.lon0 == ga.lon0 && g1.dlon == ga.dlon &&
              memcmp(g1.p, ga.p, (size_t)NLAT * NLON * sizeof *g1.p) == 0,
          "and the same sphere, node for node, as the poles given at every longitude");
    /* the field of both at a few receivers over rigid ground, bit for bit */
    struct scene *sc = case_scene("ground_z_m = 0\nground_material = rigid\n");
    struct profile *atm = profile_uniform(293.15, 101325, 70);
    vec3 src = v3(0, 0, 120), p[4] = {{0, 0, 0}, {150, 40, 1.5}, {-300, -80, 0}, {60, 200, 20}};
    struct case_run c = case_defaults();
    double complex fa[4], f1[4];
    CHECK(sc && atm && case_field(sc, atm, &ga, src, p, 4, &c, fa, NULL) == 0 &&
              case_field(sc, atm, &g1, src, p, 4, &c, f1, NULL) == 0 &&
              memcmp(fa, f1, sizeof fa) == 0 && cabs(fa[0]) > 0,
          "the field of the one-row poles is the field of the full poles, to the bit");
    scene_free(sc);
    profile_free(atm);
    free(ga.p);
    free(g1.p);
    /* a pole given at two longitudes is neither one direction nor all */
    rows(&one, 1);
    one.lat[one.n] = -90, one.lon[one.n] = 20, one.p[one.n] = 0.05, one.n++;
    CHECK(sphere_rows_grid(&g1, one.lat, one.lon, one.p, one.n, &f) == -1 && f.kind == ROWS_HOLE &&
              f.lat_deg == -90 && f.lon_deg == 10,
          "a pole of two rows has holes at its other longitudes");
}

static void test_faults(void)
{
    static struct rows r;
    struct sphere_grid g;
    struct sphere_rows_fault f;
    rows(&r, 0);
    r.lat[r.n] = 0, r.lon[r.n] = 50, r.p[r.n] = 1, r.n++;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, r.n, &f) == -1 && f.kind == ROWS_TWICE &&
              f.lat_deg == 0 && f.lon_deg == 50,
          "a direction given twice is named");
    rows(&r, 0);
    for (int k = 0; k < r.n; k++)
        if (r.lat[k] == -40 && r.lon[k] == 120)
            r.lat[k] = r.lat[r.n - 1], r.lon[k] = r.lon[r.n - 1], r.n--;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, r.n, &f) == -1 && f.kind == ROWS_HOLE &&
              f.lat_deg == -40 && f.lon_deg == 120,
          "a hole is named");
    rows(&r, 0);
    int m = 0;
    for (int k = 0; k < r.n; k++)
        if (fmod(r.lon[k], 120) == 0)
            r.lat[m] = r.lat[k], r.lon[m] = r.lon[k], r.p[m] = r.p[k], m++;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, m, &f) == -1 && f.kind == ROWS_NOT_GRID &&
              strcmp(f.why, "fewer than 4 longitudes") == 0,
          "3 longitudes are too few for the interpolation");
    /* cell centres, or a sphere short of a pole: not sphere/1, which sphere
     * refuses too (beamtrace took them before lib/sphgrid) */
    rows(&r, 0);
    m = 0;
    for (int k = 0; k < r.n; k++)
        if (r.lat[k] < 90)
            r.lat[m] = r.lat[k] + STEP / 2.0, r.lon[m] = r.lon[k], r.p[m] = r.p[k], m++;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, m, &f) == -1 && f.kind == ROWS_NOT_GRID &&
              strcmp(f.why, "latitudes do not cover -90..90") == 0,
          "latitudes -85 .. 85 are refused");
    for (int k = 0; k < m; k++)
        r.lat[k] -= STEP / 2.0;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, m, &f) == -1 && f.kind == ROWS_NOT_GRID &&
              strcmp(f.why, "latitudes do not cover -90..90") == 0,
          "latitudes -90 .. 80, without the north pole, are refused");
    rows(&r, 0);
    for (int k = 0; k < r.n; k++)
        r.lon[k] += STEP / 2.0;
    CHECK(sphere_rows_grid(&g, r.lat, r.lon, r.p, r.n, &f) == -1 && f.kind == ROWS_NOT_GRID &&
              strcmp(f.why, "longitudes do not start at 0") == 0,
          "longitudes 5 .. 355 are refused");
}

int main(void)
{
    test_single_pole();
    test_faults();
    return check_done();
}
