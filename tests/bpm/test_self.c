/* Unit tests of bpm/self: the section model of NASA RP-1218 against its own
 * closed forms and identities, and against the report's figure cases as an
 * independent implementation of the same equations computed them (values
 * carried over, not this code's output, at exact band centres 10^(n/10) and
 * the caption's Mach number where it gives one; tolerance 0.01 dB, the
 * tabulated values' rounding).  Those values sit within 0.3-1 dB of the
 * report's printed curves (digitised), bluntness within 1.5 dB; this file
 * tests the implementation of the equations, not the equations. */
#include "check.h"
#include "self.h"

#include <math.h>
#include <stdio.h>

#define NU 1.4529e-5
#define C0 340.46

/* A figure case of RP-1218: span 0.4572 m at 1.22 m, Theta = Phi = 90 deg
 * (the directivities 1), in air of NU; the Mach number the caption gives
 * (0: u / C0). */
static struct bpm_section figure(double c, double u, double mach, double alpha, int tripped)
{
    return (struct bpm_section){
        c, 0.4572, 1.22, u, mach > 0 ? mach : u / C0, NU, alpha, tripped, 1, 1, 0, 14, 0, 1};
}

/* The exact 1/3-octave centre nearest f. */
static double band(double f)
{
    return pow(10, round(10 * log10(f)) / 10);
}

struct point {
    double f, want;
};

/* Every point of one mechanism (which: 0 p, 1 s, 2 separation, 3 LBL, 4
 * bluntness, 5 tip) within tol of the table. */
static void check_case(const char *name, const struct bpm_section *s, int which,
                       const struct point *p, int n, double tol)
{
    double worst = 0;
    for (int i = 0; i < n; i++) {
        struct bpm_levels l;
        bpm_section_levels(s, band(p[i].f), &l);
        double v[6] = {l.tbl_p, l.tbl_s, l.sep, l.lbl, l.blunt, l.tip};
        double d = fabs(v[which] - p[i].want);
        if (!(d <= worst)) worst = d;
    }
    char what[160];
    snprintf(what, sizeof what, "%s: %d bands within %.2f dB (worst %.3f)", name, n, tol, worst);
    CHECK(worst <= tol, what);
}

static void test_identities(void)
{
    struct bpm_bl bl;
    bpm_boundary_layer(1, 1e6, 0, 1, &bl);
    CHECK_NEAR(bl.dstar0, 0.009665, 5e-6, "tripped delta*0/c at Re 1e6 (Eq. 3)");
    CHECK_NEAR(bl.delta0, 0.04079, 5e-5, "tripped delta0/c at Re 1e6 (Eq. 2)");
    bpm_boundary_layer(1, 1e6, 0, 0, &bl);
    CHECK_NEAR(bl.dstar0, 0.003917, 5e-6, "untripped delta*0/c at Re 1e6 (Eq. 6)");
    CHECK_NEAR(bl.delta0, 0.02374, 5e-5, "untripped delta0/c at Re 1e6 (Eq. 5)");
    CHECK(bl.dstar_p == bl.dstar0 && bl.dstar_s == bl.dstar0,
          "at zero incidence both sides are delta*0");
    struct bpm_bl lo, hi;
    bpm_boundary_layer(1, 1e6, 4.999999, 1, &lo);
    bpm_boundary_layer(1, 1e6, 5.000001, 1, &hi);
    CHECK(fabs(hi.dstar_s / lo.dstar_s - 1) < 5e-3,
          "the suction side's fits join at 5 deg (0.5 %)");
    CHECK_NEAR(bpm_a(1, 1e6), 0, 1e-4, "A(1) = 0: the peak of the shape");
    CHECK_NEAR(bpm_b(1, 1e6), 0, 1e-3, "B(1) = 0");
    CHECK_NEAR(bpm_a(2, 1e6), -3.6887, 1e-3, "A(2) at Re 1e6");
    CHECK_NEAR(bpm_a(0.5, 1e6), bpm_a(2, 1e6), 1e-12, "A is symmetric in log St");
    CHECK_NEAR(bpm_b(2, 1e6), -7.7048, 1e-3, "B(2) at Re 1e6");
    CHECK_NEAR(bpm_a(pow(10, 1.13), 1e6), -20, 1e-9, "A = -20 at St/St_peak = 10^a0 (a0 = 1.13)");
    CHECK_NEAR(bpm_b(pow(10, 0.56), 1e6), -20, 1e-9, "B = -20 at 10^b0 (b0 = 0.56)");
    CHECK_NEAR(bpm_st1(0.209), 0.05116, 5e-5, "St1 at M 0.209 (Eq. 31)");
    CHECK_NEAR(bpm_st1(0.093), 0.08316, 5e-5, "St1 at M 0.093");
    CHECK_NEAR(bpm_st2(0.3, 12.5) / bpm_st1(0.3), 4.714, 1e-3, "St2/St1 at 12.5 deg (Eq. 34)");
    CHECK_NEAR(bpm_k1(1e5), 134.75, 5e-3, "K1 at Re 1e5 (Eq. 47)");
    CHECK_NEAR(bpm_k1(5e5), 130.309, 5e-3, "K1 at Re 5e5");
    CHECK(bpm_k1(8.0001e5) == 128.5 && bpm_k1(3e6) == 128.5, "K1 = 128.5 above Re 8e5");
    CHECK_NEAR(bpm_dk1(3, 5000), 3 * (1.43 * log10(5000) - 5.29), 1e-12,
               "dK1 below Re_delta*p 5000");
    CHECK(bpm_dk1(3, 5001) == 0, "dK1 is 0 above it");
    CHECK_NEAR(bpm_dh(M_PI / 2, M_PI / 2, 0.3), 1, 1e-12, "Dh = 1 at Theta = Phi = 90 deg");
    CHECK_NEAR(bpm_dl(M_PI / 2, M_PI / 2, 0.3), 1, 1e-12, "Dl = 1 there");
    CHECK_NEAR(bpm_dh(M_PI, M_PI / 2, 0.5), 2 / (0.5 * 0.81), 1e-9,
               "Dh upstream at M 0.5: 2/((1-M)(1-0.2M)^2)");
    CHECK(bpm_dh(0, M_PI / 2, 0.5) == 0, "Dh vanishes downstream");
    double l[3] = {60, 60, -INFINITY};
    CHECK_NEAR(bpm_dbsum(l, 3), 60 + 10 * log10(2), 1e-12,
               "levels add in energy, -inf adds nothing");
}

/* At alpha* = 0 the two sides are equal and separation is off; doubling U
 * with Re held (nu doubled) and f raised by 2^0.4 (St1 ~ M^-0.6 and
 * St ~ f delta* / U) raises both sides by 50 log 2. */
static void test_scaling(void)
{
    struct bpm_section s = figure(0.3048, 40, 0, 0, 1);
    struct bpm_levels a, b;
    bpm_section_levels(&s, 1000, &a);
    CHECK(fabs(a.tbl_p - a.tbl_s) < 1e-9 && a.sep == -INFINITY,
          "alpha* 0: pressure and suction sides equal, no separation");
    struct bpm_section t = s;
    t.u *= 2, t.mach *= 2, t.nu *= 2;
    bpm_section_levels(&t, 1000 * pow(2, 0.4), &b);
    CHECK_NEAR(b.tbl_s - a.tbl_s, 50 * log10(2), 1e-9,
               "TBL-TE goes as U^5 at fixed Strouhal number");
    s.alpha_deg = 14;
    bpm_section_levels(&s, 1000, &a);
    CHECK(a.tbl_p == -INFINITY && a.tbl_s == -INFINITY && a.sep > 0, "deep stall: separation only");
}

static void test_figures(void)
{
    struct bpm_section s = figure(0.3048, 31.7, 0.093, 0, 1);
    static const struct point f11d[] = {{316, 39.37},  {631, 44.13},  {794, 44.69},
                                        {1000, 44.15}, {1995, 39.40}, {10000, 24.57}};
    check_case("Fig. 11d, TBL-TE suction side (c 30.48 cm, 31.7 m/s, tripped)", &s, 1, f11d, 6,
               0.01);
    s = figure(0.1016, 71.3, 0.209, 0, 1);
    static const struct point f26a[] = {
        {1000, 52.18}, {3162, 59.01}, {5012, 56.58}, {19953, 44.70}};
    check_case("Fig. 26a, TBL-TE suction side (c 10.16 cm, 71.3 m/s)", &s, 1, f26a, 4, 0.01);
    s.alpha_deg = 6.7;
    static const struct point f28p[] = {{1000, 43.32}, {6310, 54.70}};
    static const struct point f28s[] = {{1000, 64.94}, {3162, 57.14}};
    static const struct point f28a[] = {{631, 65.57}, {1000, 71.46}, {3162, 54.55}};
    check_case("Fig. 28a, pressure side at alpha* 6.7 deg", &s, 0, f28p, 2, 0.01);
    check_case("Fig. 28a, suction side", &s, 1, f28s, 2, 0.01);
    check_case("Fig. 28a, separation", &s, 2, f28a, 3, 0.01);
    s = figure(0.1524, 71.3, 0.209, 2.7, 0);
    static const struct point f54a[] = {
        {3981, 77.88}, {5012, 83.56}, {6310, 80.62}, {10000, 64.59}};
    check_case("Fig. 54a, LBL-VS (c 15.24 cm, alpha* 2.7 deg, untripped)", &s, 3, f54a, 4, 0.01);
    s = figure(0.1524, 71.3, 0, 10.8, 1);
    s.alpha_tip_deg = 0.71 * 10.8;
    static const struct point f91[] = {{3162, 51.83}, {5012, 52.91}, {10000, 49.95}};
    check_case("Fig. 91, tip vortex (rounded, alpha'_tip 0.71 x 10.8 deg)", &s, 5, f91, 3, 0.01);
    s = figure(0.6096, 69.5, 0, 0, 1);
    s.h = 1.1e-3, s.psi_deg = 14;
    static const struct point f98b[] = {{1000, 47.38}, {3162, 55.30}, {5012, 58.20}, {6310, 51.55}};
    check_case("Fig. 98b, bluntness (c 60.96 cm, h 1.1 mm, Psi 14 deg)", &s, 4, f98b, 4, 0.01);
}

int main(void)
{
    test_identities();
    test_scaling();
    test_figures();
    return check_done();
}
