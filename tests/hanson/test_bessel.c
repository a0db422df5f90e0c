/* The Bessel functions of hanson/bessel.c: GSL's J_n at a worked value and
 * its symmetries, the kernel's recurrence against GSL, and the many-argument
 * form (orders lo..nmax, arguments in chunks) against the one-argument one. */
#include "bessel.h"
#include "check.h"

#include <math.h>
#include <stdio.h>

static void test_gsl(void)
{
    double x = 2 * (4000 * 2 * M_PI / 60) * 0.4 * sin(M_PI / 3) / 340; /* 0.85359 */
    CHECK_NEAR(bessel_j(2, x), 8.5664e-2, 1e-6,
               "J_2(0.8536) of Gutin's theta = 60 (docs/physics.md 4.8)");
    CHECK_NEAR(bessel_j(-3, 1.7), -bessel_j(3, 1.7), 1e-15, "J_-3 = -J_3");
    CHECK_NEAR(bessel_j(-4, 1.7), bessel_j(4, 1.7), 1e-15, "J_-4 = J_4");
    CHECK(bessel_j(60, 1e-4) == 0, "J_60(1e-4) underflows to 0, no abort");
    CHECK_NEAR(bessel_j(3, -1.7), -bessel_j(3, 1.7), 1e-15, "J_3(-x) = -J_3(x)");
    CHECK_NEAR(bessel_j(0, 0), 1, 0, "J_0(0) = 1");
}

/* The kernel's Bessel recurrence against GSL (one call per order):
 * orders 0..130, arguments from 1e-6 to 3 n and negative, within
 * 1e-13 + 1e-11 |J|: the recurrence is normalised by a sum of up to ~400
 * terms of order 1, ~1e-14 of rounding, as large as GSL's own error
 * estimate there (8e-15 at J_103(330)); far above the argument, where J is
 * tiny, it is relative.  0 (or below 1e-280) where GSL underflows. */
static void test_bessel_recurrence(void)
{
    static double J[131];
    double worst = 0, worst_tiny = 0;
    int zero_ok = 1;
    for (int nmax = 1; nmax <= 130; nmax += 3)
        for (double x = 1e-6; x < 3.0 * nmax; x *= 1.07)
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                bessel_j_all(nmax, sgn * x, J);
                for (int n = 0; n <= nmax; n++) {
                    double ref = bessel_j(n, sgn * x);
                    if (ref == 0) {
                        zero_ok &= fabs(J[n]) < 1e-290;
                        continue;
                    }
                    if (fabs(ref) > 1e-280)
                        worst = fmax(worst, fabs(J[n] - ref) / (1e-13 + 1e-11 * fabs(ref)));
                    else
                        worst_tiny = fmax(worst_tiny, fabs(J[n]) / 1e-280);
                }
            }
    char what[160];
    snprintf(what, sizeof what,
             "Miller recurrence = GSL's J_n within 1e-13 + 1e-11 |J|, orders 0..130, |x| <= 3n "
             "(worst %.2f of it)",
             worst);
    CHECK(worst < 1, what);
    CHECK(zero_ok && worst_tiny < 1,
          "Miller recurrence is 0 (or below 1e-280) where GSL underflows");
    bessel_j_all(5, 0, J);
    CHECK(J[0] == 1 && J[1] == 0 && J[5] == 0, "J_n(0) = delta_n0");
}

/* bessel_j_many: 150 arguments (three chunks of the recurrence, the
 * largest argument setting each chunk's start), orders lo..nmax of a
 * harmonic's band, the same as bessel_j_all argument by argument within
 * 1e-13 + 1e-11 |J|, and each argument's row untouched by its neighbours. */
static void test_many(void)
{
    enum { NS = 150, LO = 27, NMAX = 63 };
    static double x[NS], J[(NMAX - LO + 1) * NS], one[NMAX + 1];
    for (int s = 0; s < NS; s++)
        x[s] = (s % 2 ? -1 : 1) * (0.01 + 0.6 * s);
    bessel_j_many(NMAX, LO, NS, x, J);
    double worst = 0;
    for (int s = 0; s < NS; s++) {
        bessel_j_all(NMAX, x[s], one);
        for (int n = LO; n <= NMAX; n++)
            worst =
                fmax(worst, fabs(J[(n - LO) * NS + s] - one[n]) / (1e-13 + 1e-11 * fabs(one[n])));
    }
    char what[160];
    snprintf(what, sizeof what,
             "many arguments at once = one at a time, orders %d..%d, %d arguments (worst %.2f of "
             "1e-13 + 1e-11 |J|)",
             LO, NMAX, NS, worst);
    CHECK(worst < 1, what);
    double x1 = 5, J1[NMAX - LO + 1];
    bessel_j_many(NMAX, LO, 1, &x1, J1);
    CHECK_NEAR(J1[30 - LO], bessel_j(30, 5), 1e-13 + 1e-11 * fabs(bessel_j(30, 5)),
               "J_30(5) from orders 27..63 of one argument = GSL's");
}

int main(void)
{
    bessel_init();
    test_gsl();
    test_bessel_recurrence();
    test_many();
    return check_done();
}
