/* Materials: Delany-Bazley and Miki against the published values of
 * docs/physics.md §5.6 and against the models' original (cgs) coefficients, the
 * sign of the time convention, the limits of the reflection coefficient,
 * and the parser's messages. */
#include "check.h"
#include "scene_int.h"

#include <complex.h>
#include <math.h>

static void published(void)
{
    struct material db = {MAT_DELANY_BAZLEY, 200e3}, mk = {MAT_MIKI, 200e3};
    /* docs/physics.md §5.6 gives these to 3 decimals: tolerance half a unit of the last digit
     * plus the rounding of the coefficients (0.0571, ...) carried through: 2e-3. */
    double complex z = material_impedance(&db, 100);
    CHECK_NEAR(creal(z), 16.343, 2e-3, "Delany-Bazley, sigma 200 kPa s/m2, 100 Hz: Re Z 16.343");
    CHECK_NEAR(cimag(z), 19.857, 2e-3, "Delany-Bazley, 100 Hz: Im Z 19.857");
    z = material_impedance(&db, 1000);
    CHECK_NEAR(creal(z), 3.703, 2e-3, "Delany-Bazley, 1 kHz: Re Z 3.703");
    CHECK_NEAR(cimag(z), 3.681, 2e-3, "Delany-Bazley, 1 kHz: Im Z 3.681");
    z = material_impedance(&mk, 100);
    CHECK_NEAR(creal(z), 9.526, 2e-3, "Miki, 100 Hz: Re Z 9.526");
    CHECK_NEAR(cimag(z), 13.063, 2e-3, "Miki, 100 Hz: Im Z 13.063");
    /* The original forms: Delany & Bazley 1970 Z = 1 + 9.08 (f/s)^-0.75 + i 11.9 (f/s)^-0.73
     * with s in cgs rayl/cm (1000 Pa s/m2), rho0 = 1.2; Miki 1990 Z = 1 + 5.50 (f/s)^-0.632
     * + i 8.43 (f/s)^-0.632 likewise.  The SI coefficients are these rounded to 3 digits,
     * with exponents 0.754 and 0.732 in D-B's SI form: agreement to 2 % (D-B) and 0.1 %
     * (Miki, the same exponent) over 50 Hz to 5 kHz. */
    double worst_db = 0, worst_mk = 0;
    for (double f = 50; f <= 5000; f *= 1.25) {
        double s_cgs = 200e3 / 1000;
        double complex zdb = 1 + 9.08 * pow(f / s_cgs, -0.75) + I * 11.9 * pow(f / s_cgs, -0.73);
        double complex zmk = 1 + 5.50 * pow(f / s_cgs, -0.632) + I * 8.43 * pow(f / s_cgs, -0.632);
        worst_db = fmax(worst_db, cabs(material_impedance(&db, f) - zdb) / cabs(zdb));
        worst_mk = fmax(worst_mk, cabs(material_impedance(&mk, f) - zmk) / cabs(zmk));
    }
    printf("# largest relative gap to the cgs forms: D-B %.2g, Miki %.2g\n", worst_db, worst_mk);
    CHECK(worst_db < 0.02, "Delany-Bazley agrees with its cgs form within 2 %");
    CHECK(worst_mk < 1e-3, "Miki agrees with its cgs form within 0.1 %");
}

static void convention(void)
{
    struct material db = {MAT_DELANY_BAZLEY, 50e3}, mk = {MAT_MIKI, 20e3};
    int signs = 1;
    for (double f = 20; f < 20000; f *= 2) {
        double complex a = material_impedance(&db, f), b = material_impedance(&mk, f);
        signs &= creal(a) > 1 && cimag(a) > 0 && creal(b) > 1 && cimag(b) > 0;
    }
    CHECK(signs, "e^(-i omega t): Re Z > 1 and Im Z > 0 for both models, 20 Hz to 20 kHz");
    struct material rigid = {MAT_RIGID, 0};
    CHECK(isinf(creal(material_impedance(&rigid, 100))), "rigid: Z is infinite");
}

static void reflection(void)
{
    struct material rigid = {MAT_RIGID, 0}, db = {MAT_DELANY_BAZLEY, 200e3};
    int ones = 1;
    for (double c = 0; c <= 1; c += 0.125)
        ones &= material_reflection(&rigid, 500, c) == 1;
    CHECK(ones, "rigid: R = 1 at every angle");
    double complex g = material_reflection(&db, 500, 0);
    CHECK_NEAR(creal(g), -1, 1e-15, "grazing (cos 0) on a finite impedance: R = -1 (real)");
    CHECK_NEAR(cimag(g), 0, 1e-15, "grazing: R = -1 (imaginary part 0)");
    double complex z = material_impedance(&db, 500), n = material_reflection(&db, 500, 1);
    CHECK_NEAR(cabs(n - (z - 1) / (z + 1)), 0, 1e-15, "normal incidence: R = (Z - 1)/(Z + 1)");
    int passive = 1;
    for (double f = 20; f < 20000; f *= 1.5)
        for (double c = 0.01; c <= 1; c += 0.01)
            passive &= cabs(material_reflection(&db, f, c)) < 1;
    CHECK(passive, "Re Z > 0: |R| < 1 at every angle and frequency (a passive surface)");
    /* A soft ground's |R| has its minimum where Z cos t is nearest 1: |R| falls from normal
     * incidence to the pseudo-Brewster angle, then rises to 1 at grazing. */
    double cb = 1 / cabs(z), rb = cabs(material_reflection(&db, 500, cb));
    CHECK(rb < cabs(n) && rb < cabs(material_reflection(&db, 500, 0.01)),
          "a dip of |R| near cos t = 1/|Z| (the pseudo-Brewster angle)");
    CHECK(material_reflection(&db, 500, -0.5) == material_reflection(&db, 500, 0.5),
          "the sign of cos t does not matter (|cos t| is used)");
}

static void parse(void)
{
    struct material m;
    char why[256];
    const char *a[] = {"rigid"}, *b[] = {"db", "200000"}, *c[] = {"miki", "1.5e4"};
    CHECK(material_parse(a, 1, &m, why, sizeof why) == 0 && m.model == MAT_RIGID, "'rigid'");
    CHECK(material_parse(b, 2, &m, why, sizeof why) == 0 && m.model == MAT_DELANY_BAZLEY &&
              m.sigma_Pasm2 == 200000,
          "'db 200000'");
    CHECK(material_parse(c, 2, &m, why, sizeof why) == 0 && m.model == MAT_MIKI &&
              m.sigma_Pasm2 == 1.5e4,
          "'miki 1.5e4'");
    const char *d[] = {"grass"}, *e[] = {"db"}, *f[] = {"db", "-3"}, *g[] = {"rigid", "1"},
               *h[] = {"miki", "inf"}, *k[] = {"db", "1", "2"};
    CHECK(material_parse(d, 1, &m, why, sizeof why) < 0 && strstr(why, "unknown material 'grass'"),
          "an unknown material is named");
    printf("# %s\n", why);
    CHECK(material_parse(e, 1, &m, why, sizeof why) < 0 && strstr(why, "flow resistivity"),
          "db without a resistivity");
    CHECK(material_parse(f, 2, &m, why, sizeof why) < 0 && strstr(why, "'-3'"),
          "a negative resistivity");
    printf("# %s\n", why);
    CHECK(material_parse(g, 2, &m, why, sizeof why) < 0, "rigid with a value");
    CHECK(material_parse(h, 2, &m, why, sizeof why) < 0, "an infinite resistivity");
    CHECK(material_parse(k, 3, &m, why, sizeof why) < 0, "db with two values");
    CHECK_STR(surface_name(SURF_GROUND), "ground", "surface names: ground");
    CHECK_STR(surface_name(SURF_ROOF), "roof", "roof");
    CHECK_STR(surface_name(SURF_FACADE), "facade", "facade");
    CHECK_STR(surface_name(SURF_FREE), "free", "free");
}

int main(void)
{
    published();
    convention();
    reflection();
    parse();
    return check_done();
}
