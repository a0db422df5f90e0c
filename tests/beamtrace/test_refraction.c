/* Refraction over the ground: the shadow zone of an upward-refracting
 * (linear) sound-speed profile begins where the limiting ray, the circle
 * through the source that grazes the ground, touches it (docs/physics.md §5.9):
 * x_g = sqrt(2 R h_s - h_s^2), R = c0 / |g|. */
#include "beamcase.h"

int main(void)
{
    const double c0 = 340, g = -0.1, hs = 50, R = c0 / -g, xg = sqrt(2 * R * hs - hs * hs);
    struct profile *up = case_linear_c(c0, g), *still = case_linear_c(c0, 0);
    struct scene *rigid = case_scene("ground_z_m = 0\nground_material = rigid\n");
    CHECK(up && still && rigid, "profiles and scene load");
    if (!up || !still || !rigid) return check_done();
    double one = 1;
    struct sphere_grid omni;
    case_sphere(&omni, 5, case_omni, &one);
    enum { N = 29 };
    vec3 p[N], src = v3(0, 0, hs);
    double x[N];
    for (int i = 0; i < N; i++) {
        x[i] = xg * (0.2 + 0.1 * i);
        p[i] = v3(x[i] * 0.8, x[i] * 0.6, 0);
    }
    struct case_run c = case_defaults();
    c.dtheta_deg = 1;
    c.f_Hz = 500;
    double complex a[N], b[N];
    case_field(rigid, up, &omni, src, p, N, &c, a, NULL);
    case_field(rigid, still, &omni, src, p, N, &c, b, NULL);
    double lit = 0, deep = 1e9, edge = NAN;
    for (int i = 0; i < N; i++) {
        double rel = case_spl(a[i], 0) - case_spl(b[i], 0);
        printf("# x / x_g %.2f: %.2f dB re still air\n", x[i] / xg, rel);
        if (x[i] <= 0.6 * xg) lit = fmax(lit, fabs(rel));
        if (x[i] >= 2 * xg) deep = fmin(deep, -rel);
        if (isnan(edge) && rel < -6) edge = x[i] / xg;
    }
    char what[200];
    snprintf(what, sizeof what,
             "x_g = %.0f m: up to 0.6 x_g the level is within 1.5 dB of still air (%.2f dB)", xg,
             lit);
    CHECK(lit < 1.5, what);
    snprintf(what, sizeof what,
             "the level falls 6 dB below still air between x_g and 1.5 x_g (at %.2f x_g)", edge);
    CHECK(edge >= 1 && edge <= 1.5, what);
    snprintf(what, sizeof what, "beyond 2 x_g the shadow is more than 20 dB deep (%.1f dB)", deep);
    CHECK(deep > 20, what);
    free(omni.p);
    scene_free(rigid);
    profile_free(up);
    profile_free(still);
    return check_done();
}
