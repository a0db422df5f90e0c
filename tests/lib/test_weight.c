/* test_weight: the A-weighting against the table of IEC 61672-1 and the
 * decibel arithmetic against closed forms.
 *
 * IEC 61672-1 (Table 3) gives A at the nominal one-third-octave frequencies,
 * computed at the exact base-10 frequencies 1000 * 10^(n/10) Hz and rounded to
 * 0.1 dB; the analytic form must therefore lie within half a unit of the last
 * digit, 0.05 dB, of every entry (tighter than the 0.1 dB the task asks).
 * docs/physics.md §6.1 gives eight values to 0.01 dB: within one unit of
 * their last digit, 0.01 dB (A(63.10 Hz) is checked here as -26.20, the
 * rounding of an earlier draft; the analytic form gives -26.193, which IEC's
 * -26.2 at 63 Hz confirms, and docs/physics.md prints -26.19). */
#include "check.h"
#include "weight.h"

#include <math.h>
#include <stdio.h>

/* IEC 61672-1:2013 Table 3, A-weighting [dB], bands n = -20 (10 Hz) .. 13
 * (20 kHz). */
static const struct {
    const char *nominal;
    double A_dB;
} iec_table[] = {
    {"10", -70.4},   {"12.5", -63.4}, {"16", -56.7},   {"20", -50.5},   {"25", -44.7},
    {"31.5", -39.4}, {"40", -34.6},   {"50", -30.2},   {"63", -26.2},   {"80", -22.5},
    {"100", -19.1},  {"125", -16.1},  {"160", -13.4},  {"200", -10.9},  {"250", -8.6},
    {"315", -6.6},   {"400", -4.8},   {"500", -3.2},   {"630", -1.9},   {"800", -0.8},
    {"1000", 0.0},   {"1250", 0.6},   {"1600", 1.0},   {"2000", 1.2},   {"2500", 1.3},
    {"3150", 1.2},   {"4000", 1.0},   {"5000", 0.5},   {"6300", -0.1},  {"8000", -1.1},
    {"10000", -2.5}, {"12500", -4.3}, {"16000", -6.6}, {"20000", -9.3},
};

static void test_a_weighting(void)
{
    int n0 = -20;
    for (size_t i = 0; i < sizeof iec_table / sizeof iec_table[0]; i++) {
        double f = 1000.0 * pow(10.0, (n0 + (int)i) / 10.0);
        char what[96];
        snprintf(what, sizeof what, "A(%s Hz) = %.1f dB (IEC 61672-1 Table 3, to 0.05 dB)",
                 iec_table[i].nominal, iec_table[i].A_dB);
        CHECK_NEAR(weight_a_dB(f), iec_table[i].A_dB, 0.05 + 1e-9, what);
    }
    static const double physics[][2] = {{100, -19.14},   {31.62, -39.44}, {63.10, -26.20},
                                        {125.9, -16.10}, {1995, 1.20},    {3981, 0.97},
                                        {7943, -1.11}};
    for (size_t i = 0; i < sizeof physics / sizeof physics[0]; i++) {
        char what[80];
        snprintf(what, sizeof what, "A(%g Hz) = %.2f dB (docs/physics.md 6.1, to 0.01 dB)",
                 physics[i][0], physics[i][1]);
        CHECK_NEAR(weight_a_dB(physics[i][0]), physics[i][1], 0.01 + 1e-9, what);
    }
    CHECK_NEAR(weight_a_dB(1000), 0, 1e-12, "A(1000 Hz) = 0 to round-off (the normalisation)");
    /* The standard prints A1000 = -2.000 dB: the computed one rounds to it. */
    CHECK_NEAR(weight_a_dB(1000) - (-2.0), 2.0, 1e-12, "A1000 is a constant offset");
    CHECK(isinf(weight_a_dB(0)) && weight_a_dB(0) < 0, "A(0) = -inf");
    CHECK(isnan(weight_a_dB(-1)) && isnan(weight_a_dB(NAN)),
          "A of a negative or NaN frequency is NaN");
    /* The low-frequency asymptote: R_A ~ f^4 f4^2/(f1^2 f2 f3 f4^2), 80 dB per decade. */
    CHECK_NEAR(weight_a_dB(0.01) - weight_a_dB(0.1), -80, 1e-3,
               "A falls 80 dB a decade far below the poles (f^4)");
    CHECK_NEAR(weight_a_dB(1e7) - weight_a_dB(1e6), -40, 1e-2,
               "A falls 40 dB a decade far above the poles (f^-2)");
}

static void test_db(void)
{
    CHECK_NEAR(db_from_prms(20e-6), 0, 1e-12, "20 uPa is 0 dB");
    CHECK_NEAR(db_from_prms(1), 93.979400086720375, 1e-12, "1 Pa is 93.9794 dB");
    CHECK_NEAR(db_to_prms(93.979400086720375), 1, 1e-14, "93.9794 dB is 1 Pa");
    CHECK(isinf(db_from_prms(0)) && db_from_prms(0) < 0, "0 Pa is -inf dB");
    CHECK(db_to_prms(-INFINITY) == 0, "-inf dB is 0 Pa");
    CHECK(isnan(db_from_prms(-1)), "a negative pressure has no level");
    CHECK_NEAR(db_from_energy(db_to_energy(37.25)), 37.25, 1e-12, "energy round trip");

    CHECK_NEAR(db_add(60, 60), 60 + 10 * log10(2.0), 1e-12, "60 dB + 60 dB = 63.0103 dB");
    CHECK_NEAR(db_add(60, 50), 60.413926851582250, 1e-12, "60 dB + 50 dB = 60.4139 dB");
    CHECK_NEAR(db_add(1000, 1000), 1000 + 10 * log10(2.0), 1e-9,
               "1000 dB + 1000 dB does not overflow");
    CHECK_NEAR(db_add(-1000, -1000), -1000 + 10 * log10(2.0), 1e-9,
               "-1000 dB + -1000 dB does not underflow");
    CHECK(db_add(42, -INFINITY) == 42, "-inf adds nothing");
    double none[3] = {-INFINITY, -INFINITY, -INFINITY};
    CHECK(isinf(db_sum(none, 3)) && db_sum(none, 3) < 0, "a sum of -inf levels is -inf");
    CHECK(isinf(db_sum(none, 0)) && db_sum(none, 0) < 0, "an empty sum is -inf");
    double ten[10];
    for (int i = 0; i < 10; i++)
        ten[i] = 70;
    CHECK_NEAR(db_sum(ten, 10), 80, 1e-12, "ten equal levels sum to +10 dB");
    double withnan[2] = {50, NAN};
    CHECK(isnan(db_sum(withnan, 2)), "NaN propagates through a sum");
    double withinf[2] = {50, INFINITY};
    CHECK(isinf(db_sum(withinf, 2)) && db_sum(withinf, 2) > 0, "+inf dominates a sum");

    double L[3] = {60, 70, -INFINITY}, w[3] = {1, 1, 2};
    CHECK_NEAR(db_mean(L, w, 3), 10 * log10((1e6 + 1e7) / 4), 1e-12,
               "weighted energy mean of 60, 70 and -inf dB with weights 1, 1, 2");
    double Lc[4] = {55, 55, 55, 55}, wc[4] = {0.1, 3, 0, 7};
    CHECK_NEAR(db_mean(Lc, wc, 4), 55, 1e-12, "the mean of a constant level is that level");
    double Ln[2] = {55, NAN}, wn[2] = {1, 0};
    CHECK_NEAR(db_mean(Ln, wn, 2), 55, 1e-12, "a term of weight 0 is left out, even NaN");
    double wneg[2] = {1, -1};
    CHECK(isnan(db_mean(Lc, wneg, 2)), "a negative weight gives NaN");
    double wzero[2] = {0, 0};
    CHECK(isnan(db_mean(Lc, wzero, 2)), "weights summing to 0 give NaN");
}

int main(void)
{
    test_a_weighting();
    test_db();
    return check_done();
}
