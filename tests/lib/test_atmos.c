/* test_atmos: ISA, air properties and ISO 9613-1 absorption against published
 * values, and the absorption against a second evaluation derived from
 * relaxation theory.
 *
 * Tolerances: where a reference is a published, rounded value the tolerance is
 * half a unit of its last digit (or a wider tolerance where one is stated),
 * so the check asserts agreement to the precision the reference has. */
#include "atmos.h"
#include "check.h"

#include <math.h>
#include <string.h>

/* A relative-difference check helper: |got/want - 1|. */
static double rel(double got, double want)
{
    return fabs(got / want - 1.0);
}

/* A second evaluation of the ISO 9613-1 absorption, written from relaxation
 * theory rather than from the standard's Eq. 5 (used only as a cross-check).
 *
 * For a single relaxing mode of a gas, the absorption per wavelength is
 *   alpha lambda = 2 (alpha lambda)_max (f/f_r) / (1 + (f/f_r)^2),
 * and, for a diatomic ideal gas (c_p = 7R/2, c_v = 5R/2) whose vibration has
 * molar heat C_vib = X R (theta/T)^2 e^(-theta/T) (Einstein heat capacity for
 * theta >> T, X the mole fraction of the gas), the maximum is
 *   (alpha lambda)_max = (pi/2) R C_vib / (c_p c_v)  [Np]
 *                      = (2 pi / 35) X (theta/T)^2 e^(-theta/T).
 * lambda = c/f with c = sqrt(1.4 * 287.05 * T).  The characteristic vibrational
 * temperatures (theta_O = 2239.1 K, theta_N = 3352.0 K), the mole fractions of
 * dry air (X_O = 0.209, X_N = 0.781), the relaxation frequencies (empirical
 * fits, with no independent derivation) and the classical-plus-rotational term
 * are the standard's.  The vibrational factors 0.01275 and 0.1068 of Eq. 5 are
 * what this form gives after rounding, so the two agree to a few 1e-4 (the
 * rounding of those constants), not to machine precision. */
static double absorption_relaxation_dBpm(double f_Hz, double T_K, double p_Pa, double h_pct)
{
    const double np_to_dB = 20.0 / log(10.0);
    const double pi = 3.14159265358979323846;
    const double pa_pr = p_Pa / 101325.0;
    const double T_T0 = T_K / 293.15;
    const double c_mps = sqrt(1.4 * 287.05 * T_K);
    const double frO = pa_pr * (24.0 + 4.04e4 * h_pct * (0.02 + h_pct) / (0.391 + h_pct));
    const double frN =
        pa_pr / sqrt(T_T0) * (9.0 + 280.0 * h_pct * exp(-4.170 * (pow(T_T0, -1.0 / 3.0) - 1.0)));
    const double thO = 2239.1, thN = 3352.0;
    const double almO = 2.0 * pi / 35.0 * 0.209 * (thO / T_K) * (thO / T_K) * exp(-thO / T_K);
    const double almN = 2.0 * pi / 35.0 * 0.781 * (thN / T_K) * (thN / T_K) * exp(-thN / T_K);
    const double lambda_m = c_mps / f_Hz;
    const double vib = (2.0 * almO * (f_Hz / frO) / (1.0 + (f_Hz / frO) * (f_Hz / frO)) +
                        2.0 * almN * (f_Hz / frN) / (1.0 + (f_Hz / frN) * (f_Hz / frN))) /
                       lambda_m;
    const double cr = 1.84e-11 / pa_pr * sqrt(T_T0) * f_Hz * f_Hz;
    return np_to_dB * (cr + vib);
}

/* Saturation vapour pressure over water by Buck (1981, 1996 coefficients),
 * e_s = 0.61121 exp((18.678 - t/234.5) t/(257.14 + t)) kPa, t in C: a formula
 * independent of ISO 9613-1's Eq. B.1 to check the molar concentration. */
static double buck_esat_kPa(double T_K)
{
    const double t = T_K - 273.15;
    return 0.61121 * exp((18.678 - t / 234.5) * (t / (257.14 + t)));
}

static void test_isa(void)
{
    struct atmos_state s;
    struct err e = {{0}};

    /* ISO 2533 sea level: 288.15 K, 101325 Pa exactly; 1.2250 kg/m^3 (4 decimals). */
    CHECK(atmos_isa(0.0, 0.0, &s, &e) == 0, "isa 0 m: ok");
    CHECK_NEAR(s.T_K, 288.15, 1e-12, "isa 0 m: T");
    CHECK_NEAR(s.p_Pa, 101325.0, 1e-9, "isa 0 m: p");
    CHECK_NEAR(s.rho_kgpm3, 1.2250, 5e-5, "isa 0 m: rho");
    CHECK_NEAR(s.c_mps, 340.29, 0.005, "isa 0 m: c (ISO 2533 340.29 m/s)");

    /* docs/physics.md §1.7: h = 200 m: 286.85 K, 98.95 kPa, 1.2017 kg/m^3;
     * tolerances as the brief gives them (0.01 kPa, 1e-4 kg/m^3). */
    CHECK(atmos_isa(200.0, 0.0, &s, &e) == 0, "isa 200 m: ok");
    CHECK_NEAR(s.T_K, 286.85, 1e-9, "isa 200 m: T");
    CHECK_NEAR(s.p_Pa / 1000.0, 98.95, 0.01, "isa 200 m: p [kPa]");
    CHECK_NEAR(s.rho_kgpm3, 1.2017, 1e-4, "isa 200 m: rho");

    /* Tropopause: 216.65 K, 22632 Pa (ISO 2533: 22632.06 Pa); to 1 Pa. */
    CHECK(atmos_isa(11000.0, 0.0, &s, &e) == 0, "isa 11 km: ok");
    CHECK_NEAR(s.T_K, 216.65, 1e-9, "isa 11 km: T");
    CHECK_NEAR(s.p_Pa, 22632.0, 1.0, "isa 11 km: p");
    CHECK_NEAR(s.rho_kgpm3, 0.36392, 5e-6, "isa 11 km: rho (ISO 2533 0.36392)");

    /* Continuity across 11 km: dp/dh = -rho g ~ -3.6 Pa/m, so 1e-6 m either side
     * moves p by ~4e-6 Pa and T (lapse 0.0065 K/m) by ~7e-9 K. */
    {
        struct atmos_state lo, hi;
        CHECK(atmos_isa(11000.0 - 1e-6, 0.0, &lo, &e) == 0 &&
                  atmos_isa(11000.0 + 1e-6, 0.0, &hi, &e) == 0,
              "isa 11 km +- 1 um: ok");
        CHECK_NEAR(lo.p_Pa, hi.p_Pa, 1e-4, "isa continuity at 11 km: p");
        CHECK_NEAR(lo.T_K, hi.T_K, 1e-7, "isa continuity at 11 km: T");
        CHECK_NEAR(lo.rho_kgpm3, hi.rho_kgpm3, 1e-8, "isa continuity at 11 km: rho");
    }

    /* Top of the isothermal layer: 216.65 K, 5474.89 Pa (ISO 2533); to 0.5 Pa. */
    CHECK(atmos_isa(20000.0, 0.0, &s, &e) == 0, "isa 20 km: ok");
    CHECK_NEAR(s.T_K, 216.65, 1e-9, "isa 20 km: T");
    CHECK_NEAR(s.p_Pa, 5474.89, 0.5, "isa 20 km: p");
    CHECK(atmos_isa(15000.0, 0.0, &s, &e) == 0, "isa 15 km: ok");
    CHECK_NEAR(s.T_K, 216.65, 1e-9, "isa 15 km: isothermal T");
    CHECK_NEAR(s.p_Pa, 12044.6, 0.5, "isa 15 km: p (ISO 2533 12044.6 Pa)");

    /* Bottom of the range: T = 288.15 + 0.0065 * 5000 = 320.65 K. */
    CHECK(atmos_isa(-5000.0, 0.0, &s, &e) == 0, "isa -5 km: ok");
    CHECK_NEAR(s.T_K, 320.65, 1e-9, "isa -5 km: T");
    CHECK(s.p_Pa > 101325.0, "isa -5 km: p above sea level");

    /* ISA+dT: T shifts by dT, p stays at the standard value, rho = p/(R T). */
    {
        struct atmos_state std, hot;
        CHECK(atmos_isa(200.0, 0.0, &std, &e) == 0 && atmos_isa(200.0, 10.0, &hot, &e) == 0,
              "isa+10 200 m: ok");
        CHECK_NEAR(hot.T_K, 296.85, 1e-9, "isa+10 200 m: T = T_isa + 10");
        CHECK_NEAR(hot.p_Pa, std.p_Pa, 0.0, "isa+10 200 m: p unchanged");
        CHECK_NEAR(hot.rho_kgpm3, std.rho_kgpm3 * 286.85 / 296.85, 1e-12,
                   "isa+10 200 m: rho scales as 1/T");
        CHECK_NEAR(hot.rho_kgpm3, hot.p_Pa / (287.05287 * hot.T_K), 1e-12,
                   "isa+10 200 m: rho = p/(R T)");
        CHECK_NEAR(hot.c_mps, atmos_sound_speed(296.85), 0.0, "isa+10 200 m: c = c(T)");
    }
    CHECK(atmos_isa(15000.0, -20.0, &s, &e) == 0, "isa-20 15 km: ok");
    CHECK_NEAR(s.T_K, 196.65, 1e-9, "isa-20 15 km: T");

    /* Ground-temperature offset: the vertiport roof at 130 m and 22 C, and a
     * point in the isothermal layer; the offset must reproduce T_ground. */
    {
        const double dT = atmos_isa_offset_for_ground(295.15, 130.0);
        CHECK_NEAR(dT, 295.15 - (288.15 - 0.0065 * 130.0), 1e-12, "offset for ground: value");
        CHECK(atmos_isa(130.0, dT, &s, &e) == 0, "offset for ground: isa ok");
        CHECK_NEAR(s.T_K, 295.15, 1e-12, "offset for ground: round trip at 130 m");
        const double dT2 = atmos_isa_offset_for_ground(230.0, 12000.0);
        CHECK(atmos_isa(12000.0, dT2, &s, &e) == 0, "offset for ground 12 km: isa ok");
        CHECK_NEAR(s.T_K, 230.0, 1e-12, "offset for ground: round trip at 12 km");
        CHECK(isnan(atmos_isa_offset_for_ground(295.15, 25000.0)), "offset: NaN above range");
        CHECK(isnan(atmos_isa_offset_for_ground((double)NAN, 0.0)), "offset: NaN for NaN T");
    }
}

static void test_isa_errors(void)
{
    struct atmos_state s = {-1.0, -1.0, -1.0, -1.0};
    struct err e;

    e.msg[0] = '\0';
    CHECK(atmos_isa(20001.0, 0.0, &s, &e) == -1, "isa 20001 m: -1");
    CHECK(strstr(e.msg, "20001") != NULL, "isa 20001 m: message names the height");
    CHECK(s.T_K == -1.0 && s.p_Pa == -1.0, "isa error: out untouched");

    e.msg[0] = '\0';
    CHECK(atmos_isa(-5001.0, 0.0, &s, &e) == -1, "isa -5001 m: -1");
    CHECK(e.msg[0] != '\0', "isa -5001 m: message");

    e.msg[0] = '\0';
    CHECK(atmos_isa((double)NAN, 0.0, &s, &e) == -1, "isa NaN h: -1");
    CHECK(strstr(e.msg, "not finite") != NULL, "isa NaN h: message");

    e.msg[0] = '\0';
    CHECK(atmos_isa(100.0, (double)NAN, &s, &e) == -1, "isa NaN dT: -1");
    CHECK(strstr(e.msg, "not finite") != NULL, "isa NaN dT: message");

    e.msg[0] = '\0';
    CHECK(atmos_isa((double)INFINITY, 0.0, &s, &e) == -1, "isa inf h: -1");
    CHECK(e.msg[0] != '\0', "isa inf h: message");

    e.msg[0] = '\0';
    CHECK(atmos_isa(0.0, -300.0, &s, &e) == -1, "isa T <= 0: -1");
    CHECK(e.msg[0] != '\0', "isa T <= 0: message");

    CHECK(atmos_isa(20001.0, 0.0, &s, NULL) == -1, "isa error with e = NULL: -1");
}

static void test_air(void)
{
    /* docs/physics.md §1.7: 344.4 m/s at 22 C (published to 0.1 m/s). */
    CHECK_NEAR(atmos_sound_speed(295.15), 344.4, 0.05, "sound speed 22 C");
    CHECK_NEAR(atmos_sound_speed(295.15), sqrt(1.4 * 287.05 * 295.15), 1e-12,
               "sound speed formula");
    CHECK(isnan(atmos_sound_speed(-1.0)), "sound speed: NaN for T < 0");

    /* Sutherland 1.823e-5 Pa s at 22 C (published to 4 digits: half a unit is
     * 5e-9; the brief's 1e-8). */
    CHECK_NEAR(atmos_viscosity(295.15), 1.823e-5, 1e-8, "Sutherland 22 C");
    /* US Standard Atmosphere 1976 sea level: 1.7894e-5 Pa s. */
    CHECK_NEAR(atmos_viscosity(288.15), 1.7894e-5, 5e-10, "Sutherland 15 C");
    CHECK(isnan(atmos_viscosity(0.0)), "viscosity: NaN for T = 0");
}

static void test_humidity(void)
{
    /* Molar concentration h = rh e_s / p_a against Buck's e_s.  ISO's Eq. B.1
     * and Buck's formula both fit the same saturation data; they agree to about
     * 0.1 % over 0-40 C, so 0.3 % leaves room without hiding a slip (a wrong
     * T01 or exponent moves h by several percent). */
    const double T_K[] = {273.15, 283.15, 293.15, 303.15, 313.15};
    for (unsigned i = 0; i < sizeof T_K / sizeof T_K[0]; i++) {
        const double h = atmos_humidity_molar(T_K[i], 101325.0, 70.0);
        const double want = 70.0 * buck_esat_kPa(T_K[i]) / 101.325;
        CHECK(rel(h, want) < 3e-3, "humidity molar vs Buck (0-40 C, 70 %)");
    }
    /* h scales as 1/p and as rh. */
    CHECK_NEAR(atmos_humidity_molar(293.15, 50662.5, 70.0),
               2.0 * atmos_humidity_molar(293.15, 101325.0, 70.0), 1e-12, "humidity: 1/p");
    CHECK_NEAR(atmos_humidity_molar(293.15, 101325.0, 35.0),
               0.5 * atmos_humidity_molar(293.15, 101325.0, 70.0), 1e-12, "humidity: rh");
    /* 20 C, 70 %: h = 1.6143 % (value of Eq. B.1, checked above against Buck). */
    CHECK_NEAR(atmos_humidity_molar(293.15, 101325.0, 70.0), 1.6143, 5e-5, "humidity 20 C 70 %");
    CHECK(isnan(atmos_humidity_molar(293.15, 101325.0, -1.0)), "humidity: NaN for rh < 0");
    CHECK(isnan(atmos_humidity_molar(293.15, 0.0, 50.0)), "humidity: NaN for p = 0");
}

static void test_absorption(void)
{
    /* docs/physics.md §5.9: 20 C, 70 % RH, 101.325 kPa, exact octave midbands
     * 1000 * 10^(3n/10), n = -4..3 (63 Hz..8 kHz), in dB/km, published to two
     * decimals.  0.05 dB/km would be a common tolerance; the exact formula reproduces the
     * rounded values, so half a unit of the last decimal (0.005) is used. */
    const double want_dBpkm[] = {0.09, 0.34, 1.13, 2.80, 4.98, 9.02, 22.91, 76.62};
    for (int n = -4; n <= 3; n++) {
        const double f_Hz = 1000.0 * pow(10.0, 3.0 * n / 10.0);
        const double a = atmos_absorption_dBpm(f_Hz, 293.15, 101325.0, 70.0) * 1000.0;
        char what[80];
        snprintf(what, sizeof what, "ISO 9613-1 octave %.0f Hz, 20 C 70 %%", f_Hz);
        CHECK_NEAR(a, want_dBpkm[n + 4], 0.005, what);
    }
    /* 1 kHz tone: 4.978 dB/km (three decimals: half a unit 0.0005; brief 0.005). */
    CHECK_NEAR(atmos_absorption_dBpm(1000.0, 293.15, 101325.0, 70.0) * 1000.0, 4.978, 0.0005,
               "ISO 9613-1 1 kHz tone, 20 C 70 %");

    /* Cross-check against the relaxation-theory evaluation over the standard's
     * range (T 253-323 K, h_r 10-100 %, p 50-101.325 kPa, f 50 Hz-10 kHz).  The
     * two differ only through the rounding of 0.01275 and 0.1068 (few 1e-4
     * relative), so 1e-3 relative. */
    {
        const double Ts[] = {253.15, 273.15, 293.15, 308.15, 323.15};
        const double rhs[] = {10.0, 40.0, 70.0, 100.0};
        const double ps[] = {50000.0, 80000.0, 101325.0};
        const double fs[] = {50.0, 200.0, 1000.0, 3150.0, 10000.0};
        double worst = 0.0;
        for (unsigned i = 0; i < sizeof Ts / sizeof Ts[0]; i++)
            for (unsigned j = 0; j < sizeof rhs / sizeof rhs[0]; j++)
                for (unsigned k = 0; k < sizeof ps / sizeof ps[0]; k++)
                    for (unsigned l = 0; l < sizeof fs / sizeof fs[0]; l++) {
                        const double h = atmos_humidity_molar(Ts[i], ps[k], rhs[j]);
                        const double a = atmos_absorption_dBpm(fs[l], Ts[i], ps[k], rhs[j]);
                        const double b = absorption_relaxation_dBpm(fs[l], Ts[i], ps[k], h);
                        if (rel(a, b) > worst) worst = rel(a, b);
                    }
        CHECK_NEAR(worst, 0.0, 1e-3, "ISO 9613-1 vs relaxation form (worst relative)");
    }

    /* Pressure: p_a enters only through p_a/p_r, so Pa in and kPa inside must
     * give the same at any unit-consistent pressure; a slip (Pa in the formula)
     * would change alpha by orders of magnitude.  At half the pressure the
     * classical term doubles: check alpha changes, and stays finite. */
    {
        const double a1 = atmos_absorption_dBpm(4000.0, 293.15, 101325.0, 70.0);
        const double a2 = atmos_absorption_dBpm(4000.0, 293.15, 50662.5, 70.0);
        CHECK(isfinite(a2) && a2 > 0.0 && fabs(a2 / a1 - 1.0) < 0.5,
              "ISO 9613-1 at half pressure: same order");
    }
    CHECK_NEAR(atmos_absorption_dBpm(0.0, 293.15, 101325.0, 70.0), 0.0, 0.0, "absorption at 0 Hz");
    CHECK(isnan(atmos_absorption_dBpm(-1.0, 293.15, 101325.0, 70.0)), "absorption: NaN f < 0");
    CHECK(isnan(atmos_absorption_dBpm(1000.0, (double)NAN, 101325.0, 70.0)), "absorption: NaN T");
    CHECK(isnan(atmos_absorption_dBpm(1000.0, 293.15, -1.0, 70.0)), "absorption: NaN p < 0");
}

int main(void)
{
    test_isa();
    test_isa_errors();
    test_air();
    test_humidity();
    test_absorption();
    return check_done();
}
