/* Hanson's kernel against the closed forms and worked examples of
 * docs/physics.md §4.8: source functions, Gutin's loading and
 * Deming's thickness noise, and the identities of the formulation. */
#include "bessel.h"
#include "check.h"
#include "kernel.h"

#include <math.h>
#include <stdio.h>

static double spl(double complex C)
{
    return 20 * log10(sqrt(2) * cabs(C) / 20e-6);
}

static void test_psi(void)
{
    CHECK_NEAR(hanson_psi_V(0), 2.0 / 3, 1e-15, "Psi_V(0) = 2/3");
    CHECK_NEAR(hanson_psi_L(0), 1, 1e-15, "Psi_L(0) = 1");
    CHECK_NEAR(hanson_psi_L(2 * M_PI), 0, 1e-15, "Psi_L(2 pi) = 0");
    CHECK_NEAR(hanson_psi_V(2 * M_PI), 2 / (M_PI * M_PI), 1e-12, "Psi_V(2 pi) = 2/pi^2");
    /* the series and the closed forms meet at 0.1 */
    double a = 0.1 - 1e-12, b = 0.1 + 1e-12;
    CHECK_NEAR(hanson_psi_V(a), hanson_psi_V(b), 1e-10, "Psi_V: series = closed form at 0.1");
    CHECK_NEAR(hanson_psi_L(a), hanson_psi_L(b), 1e-10, "Psi_L: series = closed form at 0.1");
}

/* The Gutin/Deming rotor: B = 2, R = 0.5 m, 4000 rpm, c0 = 340 m/s, r = 10 m. */
static struct hanson_rotor rotor(const struct hanson_station *st, int n)
{
    return (struct hanson_rotor){.B = 2,
                                 .R_m = 0.5,
                                 .omega_radps = 4000 * 2 * M_PI / 60,
                                 .c0_mps = 340,
                                 .rho0_kgpm3 = 1.225,
                                 .cos_alpha = 1,
                                 .n = n,
                                 .st = st};
}

static struct hanson_observer at(double theta_deg, double phi)
{
    double c = cos(theta_deg * M_PI / 180);
    return (struct hanson_observer){10, c, c, phi};
}

static void test_gutin(void)
{
    /* compact loading at R_e = 0.4 m: one strip of width dr with
     * F_x = T / (B dr), F_phi = Q / (B R_e dr) */
    double T = 100, Q = 6, Re = 0.4, dr = 1e-3, R = 0.5;
    static double complex fx[1], fp[1];
    fx[0] = T / (2 * dr), fp[0] = Q / (2 * Re * dr);
    struct hanson_station st = {Re / R, dr / R, 1e-9, 0, fx, fp};
    struct hanson_rotor r = rotor(&st, 1);
    static const double th[3] = {60, 90, 120};
    static const double want[3][3] = {
        {67.32, 60.30, 51.88}, {73.48, 68.70, 62.51}, {79.60, 72.58, 64.16}};
    for (int i = 0; i < 3; i++)
        for (int m = 1; m <= 3; m++) {
            struct hanson_observer o = at(th[i], 0.3);
            double complex CL, CV;
            hanson_harmonic(&r, &o, m, &CL, &CV);
            char what[96];
            snprintf(what, sizeof what, "Gutin theta %g m %d: %.3f dB (%.2f)", th[i], m, spl(CL),
                     want[i][m - 1]);
            CHECK(fabs(spl(CL) - want[i][m - 1]) < 0.01, what);
        }
}

static void test_deming(void)
{
    /* parabolic sections of area A = (2/3) t b = 2.0e-4 m^2 from 0.1 to
     * 0.5 m, compact (b -> 0 with t b^2 fixed) */
    enum { N = 400 };
    static struct hanson_station st[N];
    static double complex zero[1];
    double R = 0.5, b = 1e-5, A = 2.0e-4;
    for (int i = 0; i < N; i++) {
        double dr = 0.4 / N, r = 0.1 + (i + 0.5) * dr;
        st[i] = (struct hanson_station){r / R, dr / R, b / (2 * R), 1.5 * A / (b * b), zero, zero};
    }
    struct hanson_rotor ro = rotor(st, N);
    static const double th[2] = {60, 90};
    static const double want[2][3] = {{72.67, 71.00, 66.76}, {75.00, 75.51, 73.41}};
    for (int i = 0; i < 2; i++)
        for (int m = 1; m <= 3; m++) {
            struct hanson_observer o = at(th[i], 0);
            double complex CL, CV;
            hanson_harmonic(&ro, &o, m, &CL, &CV);
            char what[96];
            snprintf(what, sizeof what, "Deming theta %g m %d: %.3f dB (%.2f)", th[i], m, spl(CV),
                     want[i][m - 1]);
            CHECK(fabs(spl(CV) - want[i][m - 1]) < 0.01, what);
        }
}

static void test_identities(void)
{
    double T = 100, Q = 6, Re = 0.4, dr = 1e-3, R = 0.5;
    static double complex fx[2], fp[2];
    fx[0] = T / (2 * dr), fp[0] = Q / (2 * Re * dr);
    fx[1] = 0.2 * fx[0] * cexp(0.4 * I), fp[1] = 0.1 * fp[0];
    struct hanson_station st = {Re / R, dr / R, 0.02, 0.12, fx, fp};
    struct hanson_rotor r = rotor(&st, 1);
    double complex CL, CV, CL2, CV2;
    /* hover: thickness and loading in quadrature */
    struct hanson_observer o = at(75, 0.7);
    hanson_harmonic(&r, &o, 1, &CL, &CV);
    double ph = carg(CL / CV);
    CHECK(fabs(fabs(ph) - M_PI / 2) < 1e-9, "hover: loading and thickness in quadrature");
    double pl = cabs(CL), pv = cabs(CV), pt = cabs(CL + CV);
    CHECK(fabs(pt * pt - (pl * pl + pv * pv)) < 1e-9 * pt * pt && pl + pv > pt * (1 + 1e-4),
          "hover: total^2 = loading^2 + thickness^2, less than the magnitude sum");
    /* steady loads at alpha = 0: |C| does not depend on the azimuth */
    struct hanson_observer o2 = at(75, 2.1);
    hanson_harmonic(&r, &o2, 1, &CL2, &CV2);
    CHECK(fabs(cabs(CL2) - cabs(CL)) < 1e-12 * cabs(CL) &&
              fabs(cabs(CV2) - cabs(CV)) < 1e-12 * cabs(CV),
          "alpha = 0, steady: levels independent of the observer azimuth");
    /* on the axis steady loading and thickness vanish; a harmonic k = mB survives */
    struct hanson_observer ax = at(0, 0);
    hanson_harmonic(&r, &ax, 1, &CL, &CV);
    CHECK(cabs(CL) == 0 && cabs(CV) == 0, "on the axis: no steady loading or thickness noise");
    static double complex fx3[3], fp3[3];
    fx3[0] = fx[0], fp3[0] = fp[0], fx3[2] = 0.1 * fx[0], fp3[2] = 0;
    fx3[1] = 0, fp3[1] = 0;
    struct hanson_station st3 = {Re / R, dr / R, 0.02, 0.12, fx3, fp3};
    struct hanson_rotor r3 = rotor(&st3, 1);
    r3.K = 2; /* mB = 2 for m = 1 */
    hanson_harmonic(&r3, &ax, 1, &CL, &CV);
    CHECK(cabs(CL) > 0, "on the axis: the load harmonic k = mB radiates (J_0)");
    /* unsteady loading makes the azimuth matter */
    r.K = 1;
    hanson_harmonic(&r, &o, 1, &CL, &CV);
    hanson_harmonic(&r, &o2, 1, &CL2, &CV2);
    CHECK(fabs(cabs(CL2) - cabs(CL)) > 1e-3 * cabs(CL),
          "a 1P load harmonic: levels depend on the azimuth");
}

int main(void)
{
    bessel_init();
    test_psi();
    test_gutin();
    test_deming();
    test_identities();
    return check_done();
}
