/* The automatic launch spacing (beamtrace/spacing.h) against its formula:
 * 2 deg for straight rays, sqrt(Phi / (k kappa L^2)) in a linear sound-speed
 * profile, the phase spread it reports, the bounds. */
#include "beamcase.h"
#include "spacing.h"

int main(void)
{
    const double c0 = 340, g = 0.02;
    struct profile *lin = case_linear_c(c0, g), *still = case_linear_c(c0, 0);
    struct profile *uni = profile_uniform(293.15, 101325, 70);
    CHECK(lin && still && uni, "profiles");
    if (!lin || !still || !uni) return check_done();
    double box[6] = {2000, 2000, 0, 0, 2, 2};
    struct spacing_estimate e;
    spacing_auto(uni, v3(0, 0, 150), 100, box, &e);
    CHECK(e.dtheta_deg == SPACING_MAX_DEG && e.grad == 0, "uniform air: 2 deg");
    spacing_auto(still, v3(0, 0, 150), 100, box, &e);
    CHECK(e.dtheta_deg == SPACING_MAX_DEG && e.grad == 0, "a profile without gradients: 2 deg");
    spacing_auto(lin, v3(0, 0, 150), 100, box, &e);
    struct medium m;
    profile_at(lin, e.z_grad, &m);
    double k = 2 * M_PI * 100 / m.c,
           want = sqrt(SPACING_PHI / (k * g / m.c * 2000 * 2000)) * 180 / M_PI;
    char what[200];
    snprintf(what, sizeof what, "linear profile, 2 km, 100 Hz: %.4f deg (formula %.4f)",
             e.dtheta_deg, want);
    CHECK(fabs(e.dtheta_deg - want) < 1e-3 * want && fabs(e.grad - g) < 1e-6, what);
    CHECK(fabs(e.phi - SPACING_PHI) < 1e-9 && fabs(e.range_m - 2000) < 1e-9,
          "the phase spread and range reported");
    double d100 = e.dtheta_deg;
    spacing_auto(lin, v3(0, 0, 150), 400, box, &e);
    CHECK(fabs(e.dtheta_deg - d100 / 2) < 1e-3 * d100, "4 times the frequency: half the spacing");
    double near[6] = {250, 250, 0, 0, 2, 2};
    spacing_auto(lin, v3(0, 0, 150), 100, near, &e);
    CHECK(e.dtheta_deg == SPACING_MAX_DEG && !e.capped,
          "250 m: the formula asks for more than 2 deg: 2");
    double far[6] = {-50000, 50000, -50000, 50000, 0, 2};
    spacing_auto(lin, v3(0, 0, 150), 5000, far, &e);
    CHECK(e.dtheta_deg == SPACING_MIN_DEG && e.capped,
          "70 km at 5 kHz: capped at the smallest spacing");
    profile_free(lin);
    profile_free(still);
    profile_free(uni);
    return check_done();
}
