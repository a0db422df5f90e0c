/* test_grid: the sphere's cells, integrals over the sphere and the statistics
 * against closed forms.
 *
 * The cells tile the sphere exactly (their solid angles add to 4 pi to
 * round-off).  The sound power of an omnidirectional sphere is the closed form
 * W = 4 pi r^2 p^2 / (rho c) to round-off, at any grid.  For a vertical dipole
 * (p^2 = sin^2 lat: 1/3 of the omnidirectional power, directivity index
 * 10 lg 3 = 4.771 dB) the cell sums carry the error of a midpoint rule,
 * O(step^2): 0.002 dB at 5 deg, checked to 0.01 dB. */
#include "check.h"
#include "stats.h"
#include "synth.h"

#include <stdlib.h>

static void test_cells(void)
{
    static const int grids[][2] = {{181, 360}, {37, 72}, {7, 12}, {3, 4}, {19, 24}, {2, 3}};
    for (size_t g = 0; g < sizeof grids / sizeof grids[0]; g++) {
        int nlat = grids[g][0], nlon = grids[g][1];
        double sum = 0;
        for (int i = 0; i < nlat; i++)
            sum += nlon * sph_cell_sr(nlat, nlon, i);
        char what[96];
        snprintf(what, sizeof what, "the %d x %d cells add up to 4 pi", nlat, nlon);
        CHECK_NEAR(sum, 4 * M_PI, 1e-12, what);
    }
    /* the polar cap of a 5 deg grid: 2 pi (1 - cos 2.5 deg), shared by 72 */
    CHECK_NEAR(72 * sph_cell_sr(37, 72, 0), 2 * M_PI * (1 - cos(2.5 * M_PI / 180)), 1e-15,
               "the pole's directions share the polar cap 2 pi (1 - cos(step/2))");
    CHECK_NEAR(sph_cell_sr(37, 72, 18), 2 * M_PI / 72 * 2 * sin(2.5 * M_PI / 180), 1e-15,
               "an equatorial cell: dlon (sin 2.5 - sin -2.5)");
    CHECK_NEAR(sph_cell_sr(37, 72, 3), sph_cell_sr(37, 72, 33), 1e-16,
               "cells mirror about the equator");
}

static void test_power(void)
{
    const double rhoc = 400; /* so that 10 lg(400 / rho c) = 0 */
    struct region rg[2] = {region_F, region_R};
    struct sph s;
    double steps[] = {1, 5, 30};
    for (int q = 0; q < 3; q++) {
        synth(&s, steps[q], 100, 10, omni, NULL);
        double *L = malloc(sph_ndir(&s) * sizeof *L);
        struct err e;
        sph_levels(&s, V_SPL, L, &e);
        struct sph_stats st;
        CHECK(sphere_stats(L, s.nlat, s.nlon, 10, rhoc, 1, rg, 2, &st, &e) == 0,
              "stats of an omnidirectional sphere");
        double L1 = db_from_prms(1);
        char what[120];
        snprintf(what, sizeof what,
                 "omnidirectional 93.98 dB at 10 m (%g deg grid): Lw = L + 10 lg(4 pi 100 m^2)",
                 steps[q]);
        CHECK_NEAR(st.lw, L1 + 10 * log10(4 * M_PI * 100), 1e-9, what);
        CHECK_NEAR(st.lmean, L1, 1e-9, "its mean level is its level");
        CHECK_NEAR(st.di, 0, 1e-9, "its directivity index is 0");
        CHECK_NEAR(st.region[0], L1, 1e-9, "region F of a constant field");
        free(L);
        sph_free(&s);
    }
    /* rho c of air at 20 C: Lw = L + 10 lg(4 pi r^2) + 10 lg(400 / 413.3) */
    synth(&s, 10, 100, 46.08, omni, NULL);
    double *L = malloc(sph_ndir(&s) * sizeof *L);
    struct err e;
    sph_levels(&s, V_SPL, L, &e);
    struct sph_stats st;
    sphere_stats(L, s.nlat, s.nlon, 46.08, 413.3, 1, NULL, 0, &st, &e);
    double W = 4 * M_PI * 46.08 * 46.08 * 1.0 / 413.3;
    CHECK_NEAR(st.lw, 10 * log10(W / 1e-12), 1e-9,
               "sound power of 1 Pa at 46.08 m, rho c 413.3: W = 4 pi r^2 p^2 / rho c");
    free(L);
    sph_free(&s);

    synth(&s, 5, 100, 1, dipole_z, NULL);
    L = malloc(sph_ndir(&s) * sizeof *L);
    sph_levels(&s, V_SPL, L, &e);
    sphere_stats(L, s.nlat, s.nlon, 1, rhoc, 1, NULL, 0, &st, &e);
    CHECK_NEAR(st.lw, 10 * log10(4 * M_PI / 3 / 400 / 1e-12), 0.01,
               "vertical dipole (5 deg): W = 4 pi r^2 p_max^2 / (3 rho c) to 0.01 dB");
    CHECK_NEAR(st.di, 10 * log10(3.0), 0.01, "its directivity index is 10 lg 3 = 4.77 dB");
    CHECK(st.lmax_lat == -90 && fabs(st.lmax - db_from_prms(1)) < 1e-9,
          "its maximum, 1 Pa, is at the first pole in grid order (-90)");
    CHECK(isinf(st.lmin) && st.lmin < 0 && st.lmin_lat == 0,
          "its minimum, -inf, is on the equator");
    free(L);
    sph_free(&s);
}

static void test_regions(void)
{
    struct region r;
    struct err e;
    CHECK(region_has(&region_F, 0, 350) && region_has(&region_F, 30, 30) &&
              !region_has(&region_F, 0, 31),
          "F holds lon 350 and its edges, not lon 31");
    CHECK(region_has(&region_R, -30, 180) && !region_has(&region_R, 31, 180) &&
              !region_has(&region_R, 0, 140),
          "R holds lon 180 at lat -30, not lat 31 or lon 140");
    CHECK(region_parse("down=-90:-60/0:360", &r, &e) == 0 && region_has(&r, -70, 123) &&
              !region_has(&r, -50, 0),
          "a region of all longitudes");
    CHECK(region_parse("x=10:0/0:10", &r, &e) == -1, "LAT0 > LAT1 is refused");
    CHECK(region_parse("x=0:10", &r, &e) == -1, "a region needs both boxes");
    CHECK(region_parse("a b=0:10/0:10", &r, &e) == -1, "a region name is letters, digits and _");
    CHECK(region_parse("x=-95:0/0:10", &r, &e) == -1, "latitudes stay within -90..90");
    /* a region between the grid directions holds none */
    struct sph s;
    synth(&s, 30, 100, 1, omni, NULL);
    double *L = malloc(sph_ndir(&s) * sizeof *L);
    sph_levels(&s, V_SPL, L, &e);
    region_parse("thin=10:20/0:360", &r, &e);
    struct sph_stats st;
    CHECK(sphere_stats(L, s.nlat, s.nlon, 1, 400, 1, &r, 1, &st, &e) == -1 &&
              strstr(e.msg, "holds no direction"),
          "a region holding no grid direction is an error");
    /* an arithmetic mean for differences */
    for (size_t k = 0; k < sph_ndir(&s); k++) {
        double lat = sph_lat_deg(s.nlat, (int)(k / s.nlon));
        L[k] = lat > 0 ? 2 : lat < 0 ? -2 : 0;
    }
    sphere_stats(L, s.nlat, s.nlon, 1, 400, 0, NULL, 0, &st, &e);
    CHECK_NEAR(st.lmean, 0, 1e-12, "differences +2 above and -2 below the equator average to 0");
    CHECK(isnan(st.lw) && isnan(st.di), "differences have no sound power or directivity index");
    free(L);
    sph_free(&s);
}

static void test_sample(void)
{
    struct sph s;
    synth(&s, 5, 100, 1, nose_lobe, NULL);
    CHECK_NEAR(sph_sample_p2(&s, 25, 40), s.p[23 * 72 + 8] * s.p[23 * 72 + 8], 1e-15,
               "sampling at a grid direction gives its value");
    double a = s.p[18 * 72 + 71], b = s.p[18 * 72 + 0];
    CHECK_NEAR(sph_sample_p2(&s, 0, 357.5), (a * a + b * b) / 2, 1e-15,
               "between lon 355 and 0 the energies average (longitude wraps)");
    CHECK_NEAR(sph_sample_p2(&s, 0, -2.5), (a * a + b * b) / 2, 1e-15, "lon -2.5 is lon 357.5");
    CHECK_NEAR(sph_sample_p2(&s, -90, 123), s.p[0] * s.p[0], 1e-15, "the pole is a grid row");
    double Ls[4] = {0}, *L = malloc(sph_ndir(&s) * sizeof *L);
    struct err e;
    sph_levels(&s, V_SPL, L, &e);
    Ls[0] = sph_sample(L, s.nlat, s.nlon, 0, 2.5, 1);
    CHECK_NEAR(Ls[0], db_from_energy((db_to_energy(L[18 * 72]) + db_to_energy(L[18 * 72 + 1])) / 2),
               1e-12, "levels sample as energies");
    CHECK(sph_levels(&s, V_SPLA, L, &e) == -1 && strstr(e.msg, "no spla_dBA"),
          "a sphere without spla_dBA says so");
    free(L);
    sph_free(&s);
}

int main(void)
{
    test_cells();
    test_power();
    test_regions();
    test_sample();
    return check_done();
}
