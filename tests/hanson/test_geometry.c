/* The retarded geometry of docs/physics.md §4.1-4.2 and the spin mirror. */
#include "bessel.h"
#include "check.h"
#include "geometry.h"

#include <math.h>
#include <stdio.h>

static void test_hover_and_frames(void)
{
    struct flight_state fs = {0, 0, 0, 340};
    struct hanson_observer o;
    double ca;
    vec3 hub = v3(0, 0, 0);
    CHECK(observe(&fs, hub, 1, v3(0, 10, 0), &o, &ca) == 0, "an observer to the left");
    CHECK_NEAR(o.r_e_m, 10, 1e-12, "hover: r_e = |S|");
    CHECK_NEAR(o.phi_a_rad, 0, 1e-15, "left of the hub: phi' = 0 (psi origin)");
    CHECK_NEAR(o.cos_theta_a, 0, 1e-15, "in the disk plane: theta' = 90 deg");
    observe(&fs, hub, 1, v3(-10, 0, 0), &o, &ca);
    CHECK_NEAR(o.phi_a_rad, M_PI / 2, 1e-15, "spin +1: aft is phi' = 90 deg");
    observe(&fs, hub, -1, v3(-10, 0, 0), &o, &ca);
    CHECK_NEAR(o.phi_a_rad, -M_PI / 2, 1e-15, "spin -1: aft is phi' = -90 deg");
    observe(&fs, hub, 1, v3(0, 0, 10), &o, &ca);
    CHECK_NEAR(o.cos_theta_a, 1, 1e-15, "above a level rotor: on the thrust axis");
    vec3 h = hub_in_heading(0.2, 2.39, 2.1, -1.73);
    CHECK_NEAR(h.x, 2.39 * cos(0.2) - 1.73 * sin(0.2), 1e-15, "hub in H: x");
    CHECK_NEAR(h.y, -2.1, 1e-15, "hub in H: body right is H's -y");
    CHECK_NEAR(h.z, 2.39 * sin(0.2) + 1.73 * cos(0.2), 1e-15,
               "hub in H: above the CG when z_b < 0");
}

static void test_moving(void)
{
    double pitch = 15 * M_PI / 180;
    struct flight_state fs = {pitch, 0, 30, 340};
    struct hanson_observer o;
    double ca;
    vec3 hub = hub_in_heading(pitch, 2.39, -2.1, -1.73), mic = v3(20, 30, -35);
    CHECK(observe(&fs, hub, 1, mic, &o, &ca) == 0, "a moving observer");
    double M = 30.0 / 340;
    vec3 S = v3_sub(mic, hub), x = v3(1, 0, 0);
    vec3 src = v3_sub(v3(0, 0, 0), v3_scale(x, M * o.r_e_m)); /* the hub then, relative */
    CHECK_NEAR(v3_norm(v3_sub(S, src)), o.r_e_m, 1e-9, "the hub r_e / c0 ago was r_e from the mic");
    double cv = S.x / v3_norm(S), sv2 = 1 - cv * cv;
    CHECK_NEAR(o.cos_theta, M * sv2 + cv * sqrt(1 - M * M * sv2), 1e-12,
               "cos theta (docs/physics.md 4.2)");
    CHECK_NEAR(ca, -sin(pitch), 1e-15, "cos alpha = x.a = -sin alpha_d");
    struct flight_state sup = {0, 0, 400, 340};
    CHECK(observe(&sup, hub, 1, mic, &o, &ca) < 0, "M >= 1 is refused");
    CHECK(observe(&fs, hub, 1, hub, &o, &ca) < 0, "an observer on the hub is refused");
}

/* Spin -1 at (x, -y, z) heard at (d_x, -d_y, d_z) equals spin +1 at
 * (x, y, z) heard at d, up to (-1)^(mB), with conj(F_k) (docs/physics.md §4.1).  The
 * mirrored rotor's loads are what bemt gives it: its psi is the other's
 * pi - psi, so F_k(-) = (-1)^k conj(F_k(+)). */
static void test_mirror(void)
{
    enum { N = 10, K = 2 };
    static double complex fx[N][K + 1], fp[N][K + 1], gx[N][K + 1], gp[N][K + 1];
    static struct hanson_station st[N], sm[N];
    for (int i = 0; i < N; i++) {
        double z = 0.2 + 0.08 * i;
        for (int k = 0; k <= K; k++) {
            fx[i][k] = (k ? 0.3 / k : 1) * 400 * z * cexp(I * (0.7 * k + z));
            fp[i][k] = (k ? 0.2 / k : 1) * 40 * z * cexp(I * (0.3 * k - z));
        }
        fx[i][0] = creal(fx[i][0]), fp[i][0] = creal(fp[i][0]);
        for (int k = 0; k <= K; k++) {
            gx[i][k] = (k % 2 ? -1 : 1) * conj(fx[i][k]);
            gp[i][k] = (k % 2 ? -1 : 1) * conj(fp[i][k]);
        }
        st[i] = (struct hanson_station){z, 0.08, 0.07, 0.12, fx[i], fp[i]};
        sm[i] = (struct hanson_station){z, 0.08, 0.07, 0.12, gx[i], gp[i]};
    }
    double pitch = -10 * M_PI / 180;
    struct flight_state fs = {pitch, 0, 35, 340};
    vec3 hp = hub_in_heading(pitch, 2.39, 2.1, -1.73),
         hm = hub_in_heading(pitch, 2.39, -2.1, -1.73);
    double worst = 0;
    for (int j = 0; j < 6; j++) {
        vec3 d =
            v3_scale(frame_sphere_dir((-60 + 25 * j) * M_PI / 180, (20 + 55 * j) * M_PI / 180), 46);
        vec3 dm = v3(d.x, -d.y, d.z);
        struct hanson_observer op, om;
        double cap, cam;
        observe(&fs, hp, 1, d, &op, &cap);
        observe(&fs, hm, -1, dm, &om, &cam);
        struct hanson_rotor rp = {.B = 3,
                                  .R_m = 1.92,
                                  .omega_radps = 70,
                                  .c0_mps = 340,
                                  .rho0_kgpm3 = 1.2,
                                  .M = 35.0 / 340,
                                  .cos_alpha = cap,
                                  .K = K,
                                  .n = N,
                                  .st = st};
        struct hanson_rotor rm = rp;
        rm.cos_alpha = cam;
        rm.conj_loads = 1;
        rm.st = sm;
        for (int m = 1; m <= 3; m++) {
            double complex Lp, Vp, Lm, Vm;
            hanson_harmonic(&rp, &op, m, &Lp, &Vp);
            hanson_harmonic(&rm, &om, m, &Lm, &Vm);
            worst = fmax(worst, cabs((Lp + Vp) - (m * 3 % 2 ? -1 : 1) * (Lm + Vm)) / cabs(Lp + Vp));
        }
    }
    char what[96];
    snprintf(what, sizeof what,
             "spin mirror: P(+) = (-1)^(mB) P(-) to %.1e over 6 directions, m = 1..3", worst);
    CHECK(worst < 1e-12, what);
}

int main(void)
{
    bessel_init();
    test_hover_and_frames();
    test_moving();
    test_mirror();
    return check_done();
}
