/* Flat ground: a receiver on rigid ground reads +6.02 dB re free field at
 * any beam density (the image continuations of docs/physics.md §5.7); elevated
 * receivers against the exact two-ray field; impedance ground against the
 * plane-wave two-ray field and the Weyl-van der Pol solution (computed here,
 * with a Faddeeva function of our own); reciprocity; threads. */
#include "beamcase.h"

#include "atmos.h"

/* The Faddeeva function w(z) = e^(-z^2) erfc(-iz): the Laplace continued
 * fraction for |z| > 6 (upper half-plane), else the integral
 * w(z) = (1/sqrt(pi)) int_0^inf exp(-t^2/4 + i z t) dt (entire in z) by
 * Simpson's rule; the lower half-plane by w(z) = 2 e^(-z^2) - w(-z). */
static double complex faddeeva(double complex z)
{
    if (cimag(z) < 0 && (cabs(z) > 6 || cimag(z) < -2)) return 2 * cexp(-z * z) - faddeeva(-z);
    if (cabs(z) > 6) {
        double complex f = z;
        for (int n = 60; n >= 1; n--)
            f = z - (n / 2.0) / f;
        return I / sqrt(M_PI) / f;
    }
    const int N = 2600; /* h = 0.005 over [0, 13]: e^(-42) beyond */
    double h = 13.0 / N;
    double complex s = 0;
    for (int i = 0; i <= N; i++) {
        double t = i * h, w = i == 0 || i == N ? 1 : i % 2 ? 4 : 2;
        s += w * cexp(-t * t / 4 + I * z * t);
    }
    return s * h / 3 / sqrt(M_PI);
}

/* Weyl-van der Pol (docs/physics.md §5.6): the field of a unit point source
 * (p = e^(ikR)/R) at height hs over a locally reacting plane of normalised
 * impedance Z, at a receiver at height hr and distance d.  plane != 0 gives
 * the plane-wave two-ray field (Q = R_p). */
static double complex wvdp(double k, double complex Z, double hs, double hr, double d, int plane)
{
    double R1 = hypot(d, hs - hr), R2 = hypot(d, hs + hr), c = (hs + hr) / R2;
    double complex Rp = (Z * c - 1) / (Z * c + 1), Q = Rp;
    if (!plane) {
        double complex w = csqrt(I * k * R2 / 2) * (c + 1 / Z);
        double complex F = 1 + I * sqrt(M_PI) * w * faddeeva(w);
        Q = Rp + (1 - Rp) * F;
    }
    return cexp(I * k * R1) / R1 + Q * cexp(I * k * R2) / R2;
}

static double excess_dB(double complex p, double R1)
{
    return 20 * log10(cabs(p) * R1);
}

struct imp_result {
    double worst_pw;     /* vs the plane-wave two-ray field, away from nulls */
    double worst_pw_all; /* the same everywhere */
    double worst_steep;  /* vs Weyl-van der Pol where |w| > 3, away from nulls */
    double most;         /* the largest departure from Weyl-van der Pol */
};

/* Receivers at distances d[0..n) (along a direction of azimuth turned by
 * `turn`) at height hr over a Delany-Bazley ground of flow resistivity
 * sigma, the source at hs: the beams' excess attenuation against the
 * two references, printed as a table. */
static struct imp_result impedance_case(const struct scene *sc, const struct profile *air,
                                        const struct sphere_grid *g, double sigma, double f,
                                        double hs, double hr, const double *d, int n, int turn)
{
    double T, pa, rh;
    profile_air(air, 0, &T, &pa, &rh);
    double k = 2 * M_PI * f / atmos_sound_speed(T), alpha = atmos_absorption_dBpm(f, T, pa, rh);
    struct material db = {MAT_DELANY_BAZLEY, sigma};
    double complex Z = material_impedance(&db, f);
    vec3 p[16], src = v3(0, 0, hs);
    for (int i = 0; i < n; i++)
        p[i] = turn ? v3(d[i] * 0.6, -d[i] * 0.8, hr) : v3(0, d[i], hr);
    struct case_run c = case_defaults();
    c.f_Hz = f;
    double complex out[16];
    case_field(sc, air, g, src, p, n, &c, out, NULL);
    struct imp_result r = {0, 0, 0, 0};
    for (int i = 0; i < n; i++) {
        double R1 = hypot(d[i], hs - hr), R2 = hypot(d[i], hs + hr);
        double got = case_spl(out[i], 0) - 20 * log10(1 / 20e-6) + alpha * R1 + 20 * log10(R1);
        double pw = excess_dB(wvdp(k, Z, hs, hr, d[i], 1), R1);
        double sw = excess_dB(wvdp(k, Z, hs, hr, d[i], 0), R1);
        double complex w = csqrt(I * k * R2 / 2) * ((hs + hr) / R2 + 1 / Z);
        printf("# ground %g kPa s/m2, %g Hz, hs %g m, hr %g m, d %5.0f m: beams %7.2f dB, "
               "plane-wave two-ray %7.2f dB, Weyl-van der Pol %7.2f dB, |w| %.2f\n",
               sigma / 1000, f, hs, hr, d[i], got, pw, sw, cabs(w));
        r.worst_pw_all = fmax(r.worst_pw_all, fabs(got - pw));
        if (pw > -6) r.worst_pw = fmax(r.worst_pw, fabs(got - pw));
        if (cabs(w) > 3 && sw > -6) r.worst_steep = fmax(r.worst_steep, fabs(got - sw));
        r.most = fmax(r.most, fabs(got - sw));
    }
    return r;
}

int main(void)
{
    /* the Faddeeva function against published values and itself */
    CHECK_NEAR(creal(faddeeva(0)), 1, 1e-9, "w(0) = 1");
    CHECK_NEAR(creal(faddeeva(I)), 0.427583576155807, 1e-9, "w(i) = e erfc(1)");
    CHECK_NEAR(cimag(faddeeva(1)), 0.607157705841394, 1e-9, "Im w(1) = 2 D(1)/sqrt(pi)");
    {
        double complex a = faddeeva((6 + 1e-9) * cexp(I * 0.3)),
                       b = faddeeva((6 - 1e-9) * cexp(I * 0.3));
        CHECK(cabs(a - b) < 1e-6 * cabs(a),
              "w is continuous where the continued fraction takes over");
    }
    const double T = 293.15, pa = 101325, rh = 70, c0 = atmos_sound_speed(T);
    struct profile *air = profile_uniform(T, pa, rh);
    struct scene *rigid = case_scene("ground_z_m = 0\nground_material = rigid\n");
    struct scene *grass = case_scene("ground_z_m = 0\nground_material = db 200000\n");
    CHECK(rigid && grass, "the ground scenes load");
    if (!rigid || !grass) return check_done();
    double one = 1.0;
    struct sphere_grid omni;
    case_sphere(&omni, 5, case_omni, &one);

    /* 1. receivers on rigid ground: +6.02 dB, whatever the beam density */
    {
        static const double d[6] = {20, 50, 100, 200, 500, 1000};
        vec3 p[6], src = v3(0, 0, 30);
        for (int i = 0; i < 6; i++)
            p[i] = v3(d[i] * 0.8, d[i] * 0.6, 0);
        static const double dt[3] = {1, 2, 4};
        for (int j = 0; j < 3; j++) {
            struct case_run c = case_defaults();
            c.dtheta_deg = dt[j];
            c.f_Hz = 250;
            double complex g[6], f[6];
            case_field(rigid, air, &omni, src, p, 6, &c, g, NULL);
            case_field(NULL, air, &omni, src, p, 6, &c, f, NULL);
            double worst = 0;
            for (int i = 0; i < 6; i++)
                worst = fmax(worst, fabs(case_spl(g[i], 0) - case_spl(f[i], 0) - 20 * log10(2)));
            char what[160];
            snprintf(what, sizeof what,
                     "rigid ground, receivers on it, dtheta %g deg: +6.02 dB re free field within "
                     "0.1 dB from 20 m to 1 km (worst %.3f dB)",
                     dt[j], worst);
            CHECK(worst < 0.1, what);
        }
    }
    /* 2. elevated receiver over rigid ground: the two-ray field; docs/physics.md
     * §5.9 gives 2.40, 5.86, 5.98, 6.02, 6.02 dB (hs 5 m, hr 1 m, 100 Hz,
     * c = 343 m/s); here c is that of 20 C air */
    {
        static const double d[5] = {10, 50, 100, 500, 1000},
                            pub[5] = {2.40, 5.86, 5.98, 6.02, 6.02};
        double k = 2 * M_PI * 100 / c0, worst = 0, worst_pub = 0;
        vec3 p[5], src = v3(0, 0, 5);
        for (int i = 0; i < 5; i++)
            p[i] = v3(d[i], 0, 1);
        struct case_run c = case_defaults();
        double complex g[5];
        case_field(rigid, air, &omni, src, p, 5, &c, g, NULL);
        for (int i = 0; i < 5; i++) {
            double R1 = hypot(d[i], 4), alpha = atmos_absorption_dBpm(100, T, pa, rh);
            double got = case_spl(g[i], 0) - 20 * log10(1 / 20e-6) + alpha * R1 + 20 * log10(R1);
            double exact = excess_dB(
                cexp(I * k * R1) / R1 + cexp(I * k * hypot(d[i], 6)) / hypot(d[i], 6), R1);
            worst = fmax(worst, fabs(got - exact));
            worst_pub = fmax(worst_pub, fabs(exact - pub[i]));
        }
        CHECK(worst_pub < 0.02, "the two-ray reference reproduces docs/physics.md 5.9");
        char what[160];
        snprintf(what, sizeof what,
                 "rigid ground, hs 5 m, hr 1 m, 100 Hz, 10 m to 1 km: the exact two-ray excess "
                 "attenuation within 0.5 dB (worst %.3f dB)",
                 worst);
        CHECK(worst < 0.5, what);
    }
    /* 2b. interference at 500 Hz, hs 10 m, hr 2 m: the two-ray field away
     * from its nulls (exact excess above -6 dB) */
    {
        enum { N = 40 };
        double k = 2 * M_PI * 500 / c0, alpha = atmos_absorption_dBpm(500, T, pa, rh);
        vec3 p[N], src = v3(0, 0, 10);
        for (int i = 0; i < N; i++)
            p[i] = v3(5 * pow(1.12, i), 0, 2);
        struct case_run c = case_defaults();
        c.f_Hz = 500;
        double complex g[N];
        case_field(rigid, air, &omni, src, p, N, &c, g, NULL);
        double worst = 0;
        int used = 0;
        for (int i = 0; i < N; i++) {
            double d = p[i].x, R1 = hypot(d, 8), R2 = hypot(d, 12);
            double exact = excess_dB(cexp(I * k * R1) / R1 + cexp(I * k * R2) / R2, R1);
            if (exact < -6) continue;
            used++;
            double got = case_spl(g[i], 0) - 20 * log10(1 / 20e-6) + alpha * R1 + 20 * log10(R1);
            worst = fmax(worst, fabs(got - exact));
        }
        char what[200];
        snprintf(what, sizeof what,
                 "rigid ground, 500 Hz, hs 10 m, hr 2 m, 5 m to 400 m: the two-ray field within "
                 "0.5 dB at %d receivers away from nulls (worst %.3f dB)",
                 used, worst);
        CHECK(worst < 0.5 && used > 25, what);
    }
    /* 3. impedance ground (Delany-Bazley, 200 kPa s/m2): per-beam plane-wave
     * reflection against the plane-wave two-ray field and Weyl-van der Pol */
    {
        static const double d[8] = {5, 10, 20, 50, 100, 200, 500, 1000};
        struct imp_result r = impedance_case(grass, air, &omni, 200000, 500, 10, 1.5, d, 8, 0);
        char what[200];
        snprintf(what, sizeof what,
                 "impedance ground, 500 Hz: the beams follow the plane-wave two-ray field within "
                 "0.5 dB (worst %.3f dB)",
                 r.worst_pw);
        CHECK(r.worst_pw < 0.5, what);
        snprintf(what, sizeof what,
                 "impedance ground: and Weyl-van der Pol within 1 dB where the numerical distance "
                 "|w| > 3 (worst %.3f dB)",
                 r.worst_steep);
        CHECK(r.worst_steep < 1, what);
    }
    /* 3b. where the plane-wave reflection departs from Weyl-van der Pol:
     * near grazing over soft ground at low frequency, where the ground wave
     * (|w| of order 1) carries the field */
    {
        static const double d[5] = {50, 100, 200, 400, 800};
        struct scene *soft = case_scene("ground_z_m = 0\nground_material = db 50000\n");
        struct imp_result r = impedance_case(soft, air, &omni, 50000, 100, 2, 1.5, d, 5, 1);
        char what[200];
        snprintf(what, sizeof what,
                 "near grazing the beams still give the plane-wave field within 0.5 dB (worst %.3f "
                 "dB) and miss the ground wave: up to %.1f dB below Weyl-van der Pol",
                 r.worst_pw_all, r.most);
        CHECK(r.worst_pw_all < 0.5 && r.most > 1, what);
        scene_free(soft);
    }
    /* 4. reciprocity: source and receiver swapped, over rigid and
     * impedance ground, in uniform air and in downward and upward
     * refracting gradients (curved rays, launched from either end) */
    {
        struct scene *sc[2] = {rigid, grass};
        struct profile *atm[3] = {air, case_linear_c(340, 0.08), case_linear_c(340, -0.03)};
        double worst = 0, worst_refr = 0;
        for (int s = 0; s < 2; s++)
            for (int q = 0; q < 3; q++) {
                vec3 a = v3(0, 0, 15), b = v3(180, 60, 2);
                struct case_run c = case_defaults();
                c.f_Hz = 200;
                double complex ab, ba;
                case_field(sc[s], atm[q], &omni, a, &b, 1, &c, &ab, NULL);
                case_field(sc[s], atm[q], &omni, b, &a, 1, &c, &ba, NULL);
                printf("# reciprocity, ground %d, profile %d: %.3f and %.3f dB\n", s, q,
                       case_spl(ab, 0), case_spl(ba, 0));
                double d = fabs(case_spl(ab, 0) - case_spl(ba, 0));
                if (q)
                    worst_refr = fmax(worst_refr, d);
                else
                    worst = fmax(worst, d);
            }
        profile_free(atm[1]);
        profile_free(atm[2]);
        char what[160];
        snprintf(what, sizeof what,
                 "reciprocity over rigid and impedance ground: swapped source and receiver within "
                 "0.5 dB (worst %.3f dB)",
                 worst);
        CHECK(worst < 0.5, what);
        snprintf(what, sizeof what,
                 "and in downward and upward refracting gradients within 1 dB (worst %.3f dB)",
                 worst_refr);
        CHECK(worst_refr < 1, what);
    }
    /* 5. threads, with reflections */
    {
        enum { N = 30 };
        vec3 p[N], src = v3(0, 0, 40);
        for (int i = 0; i < N; i++)
            p[i] = v3(10 * i - 100, 3 * i, i % 3 ? 0 : 1.5);
        struct case_run c = case_defaults();
        double dmax = case_threads(grass, air, &omni, src, p, N, &c);
        char what[120];
        snprintf(what, sizeof what,
                 "1 and 2 threads over impedance ground: the same levels (%.3g dB)", dmax);
        CHECK(dmax <= 1e-9, what);
    }
    free(omni.p);
    scene_free(rigid);
    scene_free(grass);
    profile_free(air);
    return check_done();
}
