/* test_resample: a sphere at another radius follows 20 lg(r2/r1) plus the
 * ISO 9613-1 absorption over r2 - r1 (at 1 kHz, 20 C, 70 %, 101.325 kPa the
 * standard's table gives 4.98 dB/km, docs/physics.md §5.9 4.978 dB/km: checked to
 * 0.005 dB over 1 km); its phasor turns by k (r2 - r1); regridding onto a
 * coarser grid of the same nodes keeps them exactly; turning by a whole number
 * of steps moves columns exactly, by part of a step interpolates (a smooth
 * pattern turned and turned back is within 0.2 dB on a 5 deg grid). */
#include "check.h"
#include "resample.h"
#include "synth.h"

#include <complex.h>
#include <stdlib.h>

static const struct air iso_ref = {293.15, 70, 101325};

static void test_radius(void)
{
    struct sph s;
    struct err e;
    synth(&s, 5, 1000, 100, nose_lobe, phase_lon);
    double L0 = sph_spl(&s, 333), a0 = carg(s.pre[333] + I * s.pim[333]);
    CHECK(resample_radius(&s, 1100, &iso_ref, &e) == 0, "resample to 1100 m");
    CHECK_NEAR(sph_spl(&s, 333) - L0, -20 * log10(11.0) - 4.978, 0.005,
               "100 m -> 1100 m at 1 kHz: -20 lg 11 - 4.978 dB (ISO 9613-1, 1 km)");
    CHECK(s.radius_m == 1100, "the radius is the new one");
    double k = 2 * M_PI * 1000 / air_c(&iso_ref);
    double turn = carg((s.pre[333] + I * s.pim[333]) / cexp(I * a0));
    double want = remainder(k * 1000, 2 * M_PI);
    CHECK_NEAR(remainder(turn - want, 2 * M_PI), 0, 1e-9, "the phasor turns by k (r2 - r1)");
    CHECK_NEAR(hypot(s.pre[333], s.pim[333]), s.p[333], 1e-15 * s.p[333] + 1e-300,
               "and keeps its modulus p_rms");
    /* and back: the absorption is given back */
    CHECK(resample_radius(&s, 100, &iso_ref, &e) == 0 && fabs(sph_spl(&s, 333) - L0) < 1e-9,
          "back to 100 m: the level it had");
    sph_free(&s);
    /* at 33 Hz the air hardly absorbs: spherical spreading alone, to 0.01 dB */
    synth(&s, 30, 33.42, 46.08, omni, NULL);
    resample_radius(&s, 2 * 46.08, &iso_ref, &e);
    CHECK_NEAR(sph_spl(&s, 0), db_from_prms(1) - 20 * log10(2.0), 0.01,
               "twice the radius: -6.02 dB");
    s.m = 0;
    CHECK(resample_radius(&s, 10, &iso_ref, &e) == -1 && strstr(e.msg, "no frequency"),
          "an overall sphere has no frequency to absorb at");
    sph_free(&s);
}

static void test_grid_rotate(void)
{
    struct sph s, g;
    synth(&s, 5, 100, 10, nose_lobe, NULL);
    resample_grid(&g, &s, 13, 24); /* 15 deg */
    int same = 1;
    for (int i = 0; i < 13; i++)
        for (int j = 0; j < 24; j++)
            same &= fabs(g.p[i * 24 + j] - s.p[(3 * i) * 72 + 3 * j]) <=
                    1e-12 * s.p[(3 * i) * 72 + 3 * j];
    CHECK(same, "5 deg onto 15 deg: the common directions keep their values");
    CHECK(g.pre == NULL, "regridding drops the phase");
    sph_free(&g);

    struct sph r;
    sph_copy(&r, &s);
    resample_rotate(&r, 90);
    CHECK(fabs(r.p[18 * 72 + 18] - s.p[18 * 72 + 0]) < 1e-15,
          "turned by 90 deg: the nose lobe looks left (lon 90)");
    resample_rotate(&r, -90);
    int back = 1;
    for (size_t k = 0; k < sph_ndir(&s); k++)
        back &= r.p[k] == s.p[k];
    CHECK(back, "and turned back it is as it was, exactly");
    resample_rotate(&r, 2.5);
    resample_rotate(&r, -2.5);
    double worst = 0;
    for (size_t k = 0; k < sph_ndir(&s); k++)
        worst = fmax(worst, fabs(sph_spl(&r, k) - sph_spl(&s, k)));
    CHECK(worst < 0.2, "half a step forth and back: within 0.2 dB (interpolated)");
    sph_free(&r);
    sph_free(&s);
}

static void test_air(void)
{
    CHECK_NEAR(air_rho(&iso_ref), 1.2041, 0.0001, "air at 20 C, 101.325 kPa: rho = 1.2041 kg/m3");
    CHECK_NEAR(air_c(&iso_ref), 343.2, 0.05, "c = 343.2 m/s");
    char buf[128];
    air_describe(&iso_ref, buf, sizeof buf);
    CHECK_STR(buf, "T = 293.15 K, rh = 70 %, p = 101325 Pa", "the air as the history states it");
}

int main(void)
{
    test_radius();
    test_grid_rotate();
    test_air();
    return check_done();
}
