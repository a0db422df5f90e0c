/* A building on rigid ground: the geometric shadow behind it is deeper than
 * 15 dB at high frequency; the illuminated side gains from the facade's
 * reflection; a receiver on the facade reads the field of the scene
 * without the building doubled (+6.02 dB, the wall's image), and the result
 * does not depend on the thread count. */
#include "beamcase.h"

#include "atmos.h"

/* The mean square of n phasors, in dB re 20 uPa. */
static double mean_dB(const double complex *p, int n)
{
    double e = 0;
    for (int i = 0; i < n; i++)
        e += creal(p[i] * conj(p[i]));
    return 10 * log10(e / n / 4e-10);
}

int main(void)
{
    struct profile *air = profile_uniform(293.15, 101325, 70);
    struct scene *open_ = case_scene("ground_z_m = 0\nground_material = rigid\n");
    struct scene *bld = case_scene("ground_z_m = 0\nground_material = rigid\n"
                                   "building_material = rigid\nbox_m = 100 -40 130 40 20\n");
    CHECK(open_ && bld, "the scenes load");
    if (!open_ || !bld) return check_done();
    double one = 1;
    struct sphere_grid omni;
    case_sphere(&omni, 5, case_omni, &one);
    vec3 src = v3(0, 0, 10);
    struct case_run c = case_defaults();
    c.f_Hz = 2000;
    /* behind: the shadow of the roof edge (the ray over it is 20 m above
     * these receivers) */
    enum { NB = 12, NF = 16 };
    vec3 pb[NB], pf[NF], pw[4];
    /* facade receivers where the open ground's two rays add up (|p R1| >
     * 1.3: away from the interference nulls, where a point's level is
     * hypersensitive) */
    int nw = 0;
    double k = 2 * M_PI * 2000 / atmos_sound_speed(293.15);
    for (double z = 2; z < 18 && nw < 4; z += 0.5) {
        double y = -9 + 4.5 * nw, R1 = sqrt(1e4 + y * y + (z - 10) * (z - 10));
        double R2 = sqrt(1e4 + y * y + (z + 10) * (z + 10));
        if (cabs(1 + R1 / R2 * cexp(I * k * (R2 - R1))) > 1.3) pw[nw++] = v3(100, y, z);
    }
    for (int i = 0; i < NB; i++)
        pb[i] = v3(145 + 5 * (i % 6), i < 6 ? -5 : 5, 1.5);
    for (int i = 0; i < NF; i++)
        pf[i] = v3(60 + 2.5 * i, 3, 2);
    double complex b1[NB], b0[NB], f1[NF], f0[NF], w1[4], w0[4];
    case_field(bld, air, &omni, src, pb, NB, &c, b1, NULL);
    case_field(open_, air, &omni, src, pb, NB, &c, b0, NULL);
    case_field(bld, air, &omni, src, pf, NF, &c, f1, NULL);
    case_field(open_, air, &omni, src, pf, NF, &c, f0, NULL);
    case_field(bld, air, &omni, src, pw, nw, &c, w1, NULL);
    case_field(open_, air, &omni, src, pw, nw, &c, w0, NULL);
    double shadow = 1e9;
    for (int i = 0; i < NB; i++)
        shadow = fmin(shadow, case_spl(b0[i], 0) - (cabs(b1[i]) > 0 ? case_spl(b1[i], 0) : -300));
    char what[200];
    snprintf(what, sizeof what,
             "2 kHz: the shadow behind the building is deeper than 15 dB (at least %.1f dB)",
             shadow);
    CHECK(shadow > 15, what);
    double gain = mean_dB(f1, NF) - mean_dB(f0, NF);
    snprintf(what, sizeof what,
             "the illuminated side, 5 to 40 m before the facade, gains from its reflection: "
             "%+.2f dB on average (between 1 and 3.5 dB)",
             gain);
    CHECK(gain > 1 && gain < 3.5, what);
    double worst = 0;
    for (int i = 0; i < nw; i++)
        worst = fmax(worst, fabs(case_spl(w1[i], 0) - case_spl(w0[i], 0) - 20 * log10(2)));
    snprintf(
        what, sizeof what,
        "%d receivers on the facade: +6.02 dB re the open ground within 0.5 dB (worst %.3f dB)", nw,
        worst);
    CHECK(worst < 0.5 && nw == 4, what);
    /* threads, with reflections on the building */
    double d = case_threads(bld, air, &omni, src, pf, NF, &c);
    snprintf(what, sizeof what, "1 and 2 threads with a building: the same levels (%.3g dB)", d);
    CHECK(d <= 1e-9, what);
    free(omni.p);
    scene_free(open_);
    scene_free(bld);
    profile_free(air);
    return check_done();
}
