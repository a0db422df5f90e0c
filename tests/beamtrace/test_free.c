/* Free field: the beam sum follows spherical spreading and the sphere's
 * directivity (docs/physics.md §5.9), and does not depend on the thread count. */
#include "beamcase.h"

#include "atmos.h"

#define NDIST 12
static const double dist[NDIST] = {50, 62.5, 100, 125, 200, 250, 400, 500, 800, 1000, 1600, 2000};

/* A smooth, strongly directional sphere: 1 + 0.6 d_x + 0.3 d_z^2 - 0.2 d_y
 * (0.2 .. 2.1, a 20 dB range), with a phase that varies smoothly over the sphere. */
static double complex directional(vec3 d, void *ctx)
{
    (void)ctx;
    return (1 + 0.6 * d.x + 0.3 * d.z * d.z - 0.2 * d.y) * cexp(I * (2 * d.x + d.y));
}

static double directional_abs(vec3 d)
{
    return 1 + 0.6 * d.x + 0.3 * d.z * d.z - 0.2 * d.y;
}

int main(void)
{
    const double T = 293.15, pa = 101325, rh = 70;
    struct profile *air = profile_uniform(T, pa, rh);
    vec3 src = v3(10, -20, 300);
    /* directions (earth = heading frame at heading 0) away from the launch
     * grid's poles (+-y): down, forward-down, back-up, oblique */
    vec3 dirs[4] = {v3(0, 0, -1), v3_unit(v3(1, 0.3, -1)), v3_unit(v3(-1, 0.2, 0.4)),
                    v3_unit(v3(0.5, -0.6, -0.3))};
    vec3 p[4 * NDIST];
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < NDIST; i++)
            p[k * NDIST + i] = v3_add(src, v3_scale(dirs[k], dist[i]));
    double complex out[4 * NDIST], out2[4 * NDIST];
    struct sphere_grid omni, dir;
    double one = 1.0;
    case_sphere(&omni, 5, case_omni, &one);
    case_sphere(&dir, 5, directional, NULL);
    const double freqs[2] = {100, 1000};
    for (int fi = 0; fi < 2; fi++) {
        struct case_run c = case_defaults();
        c.f_Hz = freqs[fi];
        double alpha = atmos_absorption_dBpm(c.f_Hz, T, pa, rh);
        for (int s = 0; s < 2; s++) {
            const struct sphere_grid *g = s ? &dir : &omni;
            case_field(NULL, air, g, src, p, 4 * NDIST, &c, out, NULL);
            double worst = 0, worst_abs = 0;
            for (int k = 0; k < 4; k++) {
                double pd = s ? directional_abs(dirs[k]) : 1;
                for (int i = 0; i < NDIST; i++) {
                    double L = case_spl(out[k * NDIST + i], 0);
                    double exact = 20 * log10(pd / dist[i] / 20e-6) - alpha * dist[i];
                    worst_abs = fmax(worst_abs, fabs(L - exact));
                    for (int j = i + 1; j < NDIST; j++) {
                        if (dist[j] != 2 * dist[i]) continue;
                        double drop = L - case_spl(out[k * NDIST + j], 0) - alpha * dist[i];
                        worst = fmax(worst, fabs(drop - 20 * log10(2)));
                    }
                }
            }
            char what[200];
            snprintf(what, sizeof what,
                     "%s sphere, %g Hz, 2 deg: 6.02 dB a doubling from 50 m to 2 km within 0.1 "
                     "dB in 4 directions (worst %.3f dB)",
                     s ? "directional" : "omnidirectional", c.f_Hz, worst);
            CHECK(worst < 0.1, what);
            snprintf(what, sizeof what,
                     "%s sphere, %g Hz: the level is the sphere's (directivity, 1/r, ISO "
                     "9613-1) within 0.2 dB (worst %.3f dB)",
                     s ? "directional" : "omnidirectional", c.f_Hz, worst_abs);
            CHECK(worst_abs < 0.2, what);
        }
    }
    /* a finer launch grid converges on the exact level */
    {
        struct case_run c = case_defaults();
        double alpha = atmos_absorption_dBpm(c.f_Hz, T, pa, rh), e2 = 0, e1 = 0;
        case_field(NULL, air, &dir, src, p, 4 * NDIST, &c, out, NULL);
        c.dtheta_deg = 1;
        case_field(NULL, air, &dir, src, p, 4 * NDIST, &c, out2, NULL);
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < NDIST; i++) {
                double exact =
                    20 * log10(directional_abs(dirs[k]) / dist[i] / 20e-6) - alpha * dist[i];
                e2 = fmax(e2, fabs(case_spl(out[k * NDIST + i], 0) - exact));
                e1 = fmax(e1, fabs(case_spl(out2[k * NDIST + i], 0) - exact));
            }
        char what[160];
        snprintf(what, sizeof what,
                 "halving dtheta (2 -> 1 deg) brings the directional field closer: %.3f -> "
                 "%.3f dB",
                 e2, e1);
        CHECK(e1 < e2 && e1 < 0.05, what);
    }
    /* the phase: the phasor turns as e^(i k r) */
    {
        struct case_run c = case_defaults();
        double complex q[2];
        vec3 pp[2] = {v3_add(src, v3(0, 0, -200)), v3_add(src, v3(0, 0, -201))};
        case_field(NULL, air, &omni, src, pp, 2, &c, q, NULL);
        double k = 2 * M_PI * c.f_Hz / atmos_sound_speed(T);
        double dphi = carg(q[1] / q[0]);
        CHECK_NEAR(dphi, remainder(k * 1.0, 2 * M_PI), 2e-3,
                   "the phase advances by k dr between receivers 1 m apart (rad)");
    }
    /* threads: the same sum, bit for bit */
    {
        struct case_run c = case_defaults();
        double d = case_threads(NULL, air, &dir, src, p, 4 * NDIST, &c);
        char what[120];
        snprintf(what, sizeof what, "1 and 2 threads: the same levels (largest difference %.3g dB)",
                 d);
        CHECK(d <= 1e-9, what);
    }
    free(omni.p);
    free(dir.p);
    profile_free(air);
    return check_done();
}
