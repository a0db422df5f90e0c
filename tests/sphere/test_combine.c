/* test_combine: sums, differences, A-weighting and overall levels of
 * spheres against closed forms: two equal incoherent sources +10 lg 2 =
 * 3.0103 dB, a coherent source with itself +20 lg 2 = 6.0206 dB and with its
 * opposite nothing, a sphere less itself 0 dB; A(f) from lib/weight; the
 * overall level the energy sum of the harmonics.  All to round-off (1e-9 dB). */
#include "check.h"
#include "combine.h"
#include "reduce.h"
#include "synth.h"

#include <complex.h>
#include <stdlib.h>

static double level_change(const struct sph *a, const struct sph *b, double *worst_spread)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < sph_ndir(a); k++) {
        double d = sph_spl(b, k) - sph_spl(a, k);
        lo = fmin(lo, d);
        hi = fmax(hi, d);
    }
    *worst_spread = hi - lo;
    return hi;
}

static double half_turn(double lat, double lon)
{
    return phase_lon(lat, lon) + M_PI;
}

static void test_sums(void)
{
    struct sph a, b, s;
    struct err e;
    synth(&a, 5, 100, 46.08, nose_lobe, phase_lon);
    synth(&b, 5, 100, 46.08, nose_lobe, half_turn);
    const struct sph *two[2] = {&a, &a};
    double spread;
    CHECK(sum_spheres(&s, two, 2, 0, "all", &e) == 0, "incoherent sum");
    CHECK_NEAR(level_change(&a, &s, &spread), 10 * log10(2.0), 1e-9,
               "two equal spheres: +3.0103 dB");
    CHECK_NEAR(spread, 0, 1e-9, "... everywhere");
    CHECK(s.pre == NULL && strcmp(s.source, "all") == 0,
          "an incoherent sum has no phase; its name is given");
    sph_free(&s);
    CHECK(sum_spheres(&s, two, 2, 1, "coherent", &e) == 0, "coherent sum");
    CHECK_NEAR(level_change(&a, &s, &spread), 20 * log10(2.0), 1e-9,
               "a sphere with itself: +6.0206 dB");
    CHECK_NEAR(spread, 0, 1e-9, "... everywhere");
    CHECK(s.pre && fabs(s.pre[100] - 2 * a.pre[100]) < 1e-15, "and its phasor is twice the phasor");
    sph_free(&s);
    const struct sph *opposite[2] = {&a, &b};
    sum_spheres(&s, opposite, 2, 1, "x", &e);
    double most = 0;
    for (size_t k = 0; k < sph_ndir(&s); k++)
        most = fmax(most, s.p[k] / a.p[k]);
    CHECK(most < 1e-12, "a sphere with its opposite: nothing left (the phases cancel)");
    sph_free(&s);
    /* three sources: energies add */
    const struct sph *three[3] = {&a, &a, &a};
    sum_spheres(&s, three, 3, 0, "all", &e);
    CHECK_NEAR(level_change(&a, &s, &spread), 10 * log10(3.0), 1e-9, "three equal: +4.7712 dB");
    sph_free(&s);

    /* what does not fit */
    struct sph c;
    synth(&c, 10, 100, 46.08, nose_lobe, NULL);
    const struct sph *mix[2] = {&a, &c};
    CHECK(sum_spheres(&s, mix, 2, 0, "all", &e) == -1 && strstr(e.msg, "grid 10 x 10 deg") &&
              strstr(e.msg, "sphere resample"),
          "spheres on different grids do not add (the message says how to make them fit)");
    sph_free(&c);
    synth(&c, 5, 100, 50, nose_lobe, NULL);
    CHECK(sum_spheres(&s, mix, 2, 0, "all", &e) == -1 && strstr(e.msg, "radius 50 m"),
          "spheres of different radii do not add");
    c.radius_m = 46.08;
    CHECK(sum_spheres(&s, mix, 2, 1, "x", &e) == -1 && strstr(e.msg, "no phase"),
          "a coherent sum needs every phase");
    sph_free(&c);
    synth(&c, 5, 120, 46.08, nose_lobe, phase_lon);
    CHECK(sum_spheres(&s, mix, 2, 1, "x", &e) == -1 && strstr(e.msg, "one frequency"),
          "a coherent sum needs one frequency");
    sph_free(&c);
    sph_free(&a);
    sph_free(&b);
}

static void test_diff(void)
{
    struct sph a, b, d;
    struct err e;
    synth(&a, 5, 100, 46.08, nose_lobe, NULL);
    synth(&b, 5, 100, 46.08, omni, NULL);
    a.p[0] = 0; /* one direction silent in a */
    b.p[0] = 0; /* and in b: no difference there */
    b.p[1] = 0;
    CHECK(diff_spheres(&d, &a, &a, V_SPL, &e) == 0, "diff");
    int zero = 1;
    for (size_t k = 1; k < sph_ndir(&d); k++)
        zero &= d.delta[k] == 0;
    CHECK(zero && isnan(d.delta[0]), "a sphere less itself: 0 dB (nan where both are silent)");
    sph_free(&d);
    diff_spheres(&d, &a, &b, V_SPL, &e);
    CHECK_NEAR(d.delta[500], sph_spl(&a, 500) - db_from_prms(1), 1e-12,
               "the difference is L_a - L_b");
    CHECK(isinf(d.delta[1]) && d.delta[1] > 0, "+inf over a silent direction of b");
    CHECK(d.p[500] == a.p[500], "the difference keeps a's levels");
    sph_free(&d);
    CHECK(diff_spheres(&d, &a, &b, V_SPLA, &e) == -1 && strstr(e.msg, "no spla_dBA"),
          "a difference of A-weighted levels needs them");
    sph_free(&a);
    sph_free(&b);
}

static void test_weighting(void)
{
    struct sph h1, h3, o;
    struct err e;
    synth(&h1, 10, 33.42, 46.08, nose_lobe, NULL);
    synth(&h3, 10, 100.27, 46.08, omni, NULL);
    h3.m = 3;
    CHECK(weight_sphere(&h1, &e) == 0 && weight_sphere(&h3, &e) == 0, "weight_sphere");
    CHECK_NEAR(h1.spla[40] - sph_spl(&h1, 40), weight_a_dB(33.42), 1e-12,
               "spla = spl + A(33.42 Hz)");
    CHECK_NEAR(h3.spla[7] - sph_spl(&h3, 7), -19.1, 0.05,
               "A(100.27 Hz), -19.1 dB as IEC at 100 Hz, is applied");
    const struct sph *hs[2] = {&h1, &h3};
    CHECK(overall_spheres(&o, hs, 2, &e) == 0, "overall_spheres");
    CHECK(o.m == 0 && o.f_Hz == 0, "an overall sphere has m = 0, f = 0");
    CHECK_NEAR(sph_spl(&o, 40), db_add(sph_spl(&h1, 40), sph_spl(&h3, 40)), 1e-9,
               "OASPL = the energy sum of the harmonics");
    CHECK_NEAR(o.spla[40], db_add(h1.spla[40], h3.spla[40]), 1e-9,
               "OASPL(A) = the energy sum of the A-weighted harmonics");
    struct sph again;
    const struct sph *oo[1] = {&o};
    CHECK(overall_spheres(&again, oo, 1, &e) == -1 && strstr(e.msg, "already an overall"),
          "an overall sphere does not reduce again");
    CHECK(weight_sphere(&o, &e) == 0, "an overall sphere keeps its own A-weighted level");
    const struct sph *dup[2] = {&h1, &h1};
    CHECK(overall_spheres(&again, dup, 2, &e) == -1 && strstr(e.msg, "twice"),
          "a harmonic counted twice is an error");
    sph_free(&o);
    sph_free(&h1);
    sph_free(&h3);
}

int main(void)
{
    test_sums();
    test_diff();
    test_weighting();
    return check_done();
}
