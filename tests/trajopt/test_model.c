/* Unit tests of trajopt's model (dynamics, derivatives, trim) and vehicle
 * file: the derivatives against central differences of model_f, the trim
 * against the closed forms and published numbers of docs/physics.md §2.3. */
#include "check.h"
#include "model.h"
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The seed's quadrotor at ISA 200 m (docs/physics.md §2.3): m = 455 kg, hubs at
 * x = 2.39 and -2.79 m, A_eq = 0.32 m^2, rho = 1.2017 kg/m^3. */
static struct model seed_model(void)
{
    struct model p = {0};
    p.mass_kg = 455;
    p.g_mps2 = 9.80665;
    p.Iyy_kgm2 = 1600;
    p.rho_kgpm3 = 1.2017;
    p.drag_area_m2 = 0.32;
    p.kT_N = 1.2017 * M_PI * 70.0 * 70.0 * pow(1.92, 4); /* Omega = 70 rad/s */
    p.n_front = p.n_rear = 2;
    p.x_front_m = 2.39;
    p.x_rear_m = -2.79;
    p.v_smooth_mps = 1e-3;
    return p;
}

static void test_derivatives(void)
{
    struct model p = seed_model();
    /* several points, one near hover where the smoothed speed matters */
    double pts[][NZ] = {
        {30, -1.2, 0.05, -200, 200, -0.04, 0.009, 0.008, 1e-4, -2e-4},
        {3, 0.4, -0.1, 5, 200, 0.2, 0.011, 0.007, -5e-4, 5e-4},
        {1e-4, -2e-4, 0.0, 0, 200, 0.0, 0.01, 0.009, 0, 0},
    };
    double lambda[NX] = {0.7, -1.3, 2.1, 0.4, -0.9, 1.7, 0.3, -0.2};
    for (size_t k = 0; k < sizeof pts / sizeof *pts; k++) {
        double *z = pts[k];
        double J[NX][NZ], H[NZ][NZ];
        model_jacobian(&p, z, z + NX, J);
        model_hessian(&p, z, z + NX, lambda, H);
        double jerr = 0, herr = 0;
        for (int j = 0; j < NZ; j++) {
            /* central differences, step scaled to the variable; truncation
             * error O(h^2) ~ 1e-10 relative, round-off ~ 1e-16/h ~ 1e-10 */
            double h = 1e-5 * fmax(1, fabs(z[j]));
            if (k == 2 && (j == X_U || j == X_W)) h = 1e-7; /* inside the 1e-3 m/s smoothing */
            double zp[NZ], zm[NZ], fp[NX], fm[NX], Jp[NX][NZ], Jm[NX][NZ];
            memcpy(zp, z, sizeof zp);
            memcpy(zm, z, sizeof zm);
            zp[j] += h;
            zm[j] -= h;
            model_f(&p, zp, zp + NX, fp);
            model_f(&p, zm, zm + NX, fm);
            model_jacobian(&p, zp, zp + NX, Jp);
            model_jacobian(&p, zm, zm + NX, Jm);
            for (int i = 0; i < NX; i++) {
                double d = (fp[i] - fm[i]) / (2 * h);
                jerr = fmax(jerr, fabs(d - J[i][j]) / fmax(1, fabs(J[i][j])));
            }
            for (int l = 0; l < NZ; l++) {
                double d = 0;
                for (int i = 0; i < NX; i++)
                    d += lambda[i] * (Jp[i][l] - Jm[i][l]) / (2 * h);
                herr = fmax(herr, fabs(d - H[l][j]) / fmax(1, fabs(H[l][j])));
            }
        }
        char what[96];
        snprintf(what, sizeof what, "point %zu: Jacobian = central differences (max rel %.1e)", k,
                 jerr);
        CHECK(jerr < 1e-6, what);
        snprintf(what, sizeof what,
                 "point %zu: Hessian = differences of the Jacobian (max rel %.1e)", k, herr);
        CHECK(herr < 1e-5, what);
    }
}

static void test_trim(void)
{
    struct model p = seed_model();
    struct err e;
    double x[NX], f[NX], u[NU] = {0, 0};
    double W = 455 * 9.80665;
    /* hover */
    CHECK(model_trim(&p, 0, 200, x, &e) == 0, "hover trims");
    model_f(&p, x, u, f);
    double res = 0;
    for (int i = 0; i < NX; i++)
        res = fmax(res, fabs(f[i]));
    CHECK(res < 1e-9, "hover trim: all rates zero to 1e-9");
    double tf = 2 * p.kT_N * x[X_CTF], tr = 2 * p.kT_N * x[X_CTR];
    CHECK_NEAR(tf, 2403.29, 0.005, "hover: front pair thrust 2403.29 N (docs/physics.md 2.3)");
    CHECK_NEAR(tr, 2058.73, 0.005, "hover: rear pair thrust 2058.73 N");
    CHECK_NEAR(tf + tr, W, 1e-9 * W, "hover: thrusts carry the weight");
    CHECK_NEAR(tf / tr, 2.79 / 2.39, 1e-12, "front/rear split = -x_rear/x_front");
    CHECK(x[X_TH] == 0 && x[X_U] == 0 && x[X_W] == 0, "hover: level, at rest");
    /* cruise at 30 m/s */
    CHECK(model_trim(&p, 30, 200, x, &e) == 0, "cruise trims");
    model_f(&p, x, u, f);
    res = 0;
    for (int i = 0; i < NX; i++)
        if (i != X_XE) /* x_E grows at the flight speed */
            res = fmax(res, fabs(f[i]));
    CHECK(res < 1e-9, "cruise trim: rates zero to 1e-9");
    CHECK_NEAR(f[X_XE], 30, 1e-12, "cruise trim: dx/dt = V");
    /* an earlier draft printed -2.2208 deg; atan(-173.0448/4462.0258) is
     * -2.22091 deg (docs/physics.md §2.3) */
    CHECK_NEAR(x[X_TH] * 180 / M_PI, -2.2208, 2e-4, "cruise: pitch -2.2208 deg (to its print)");
    CHECK_NEAR(x[X_TH], atan(-0.5 * 1.2017 * 900 * 0.32 / W), 1e-15, "cruise: pitch atan(-D/W)");
    tf = 2 * p.kT_N * x[X_CTF];
    tr = 2 * p.kT_N * x[X_CTR];
    double D = 0.5 * 1.2017 * 900 * 0.32;
    CHECK_NEAR(D, 173.04, 0.005, "cruise: drag 173.04 N");
    CHECK_NEAR(tf + tr, 4465.38, 0.005, "cruise: thrust 4465.38 N");
    CHECK_NEAR(tf + tr, sqrt(W * W + D * D), 1e-9, "cruise: T = sqrt(W^2 + D^2)");
    CHECK_NEAR(tf / tr, 1.16736, 5e-6, "cruise: split 1.16736");
    CHECK(model_trim(&p, NAN, 200, x, &e) < 0, "trim refuses nan");
}

static void test_vehicle(void)
{
    struct vehicle v;
    struct err e;
    CHECK(vehicle_load("tests/data/test.vehicle", &v, &e) == 0, "the test vehicle loads");
    CHECK(v.nrotors == 4 && v.n_front == 2 && v.n_rear == 2, "two front and two rear rotors");
    CHECK(v.x_front_m == 2.39 && v.x_rear_m == -2.79, "group hub positions");
    CHECK(v.rotor[1].spin == -1 && strcmp(v.rotor[1].name, "fr") == 0, "rotor fr spins -1");
    CHECK_NEAR(v.twist_rad, -12 * M_PI / 180, 1e-15, "twist in radians");
    CHECK_NEAR(v.hub_radius_m, 0.2 * 1.92, 1e-15, "default hub radius 0.2 R");
    const char *bad[][2] = {
        {"spin = 1 -1 0 1\n", "key 'spin': value 3, 0, is outside {-1, 1}"},
        {"hub_x_m = 2.39 2.30 -2.79 -2.79\n", "must share one hub x"},
        {"hub_y_m = 1 2 3\n", "3 values for 4 rotors"},
        {"R_m = -1\n", "key 'R_m': -1 is outside (0, 100]"},
        {"solidity = 0\n", "key 'solidity': 0 is outside (0, 1]"},
        {"twist_deg = -91\n", "key 'twist_deg': -91 is outside [-90, 90]"},
        {"blades = 33\n", "key 'blades': 33 is outside [1, 32]"},
        {"hub_x_m = 2 2 2 2\n", "both ahead of and behind"},
        {"rotors = fl fl rl rr\n", "rotor 'fl' is named twice"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        /* the test vehicle with one key replaced */
        char path[] = "/tmp/test_vehicle.XXXXXX";
        int fd = mkstemp(path);
        FILE *out = fdopen(fd, "w"), *in = fopen("tests/data/test.vehicle", "r");
        char line[512];
        size_t keylen = strcspn(bad[k][0], " ");
        while (fgets(line, sizeof line, in))
            fputs(strncmp(line, bad[k][0], keylen) == 0 && line[keylen] == ' ' ? bad[k][0] : line,
                  out);
        fclose(in);
        fclose(out);
        int st = vehicle_load(path, &v, &e);
        char what[160];
        snprintf(what, sizeof what, "vehicle error: %s", bad[k][1]);
        CHECK(st < 0 && strstr(e.msg, bad[k][1]) && strstr(e.msg, path), what);
        remove(path);
    }
    /* rotor_map resolves against the vehicle file's directory, as blade_file */
    char path[] = "/tmp/test_vehicle.XXXXXX";
    int fd = mkstemp(path);
    FILE *out = fdopen(fd, "w"), *in = fopen("tests/data/test.vehicle", "r");
    char line[512];
    while (fgets(line, sizeof line, in))
        fputs(line, out);
    fputs("rotor_map = maps/quad1.rotormap  # a comment\n", out);
    fclose(in);
    fclose(out);
    int st = vehicle_load(path, &v, &e);
    CHECK(st == 0 && strcmp(v.rotor_map, "/tmp/maps/quad1.rotormap") == 0,
          "rotor_map resolves against the vehicle file's directory");
    remove(path);
    CHECK(vehicle_load("tests/data/test.vehicle", &v, &e) == 0 && v.rotor_map[0] == 0,
          "no rotor_map key: an empty path");
}

/* The flight-path angle through hover: atan2 itself at V >= 0.1 m/s, 0 at
 * V = 0, no flip for a vanishing backward velocity, continuous at the
 * blend's edge. */
static void test_path_angle(void)
{
    double Vh = MODEL_GAMMA_HOLD_MPS, worst = 0;
    for (int k = 0; k < 360; k++) {
        double a = k * M_PI / 180, V = Vh * (1 + k % 7);
        worst = fmax(
            worst, fabs(model_path_angle(V * cos(a), V * sin(a)) - atan2(V * sin(a), V * cos(a))));
    }
    char what[160];
    snprintf(what, sizeof what, "gamma is atan2(hdot, xdot) at V >= %g m/s (%.2g rad)", Vh, worst);
    CHECK(worst == 0, what);
    CHECK(model_path_angle(0, 0) == 0, "gamma = 0 at V = 0");
    /* trajopt's own hover end, --at 15.4 s of the approach: xdot -6.2e-6,
     * hdot 1.7e-8 m/s gave gamma = 179.85 deg */
    double g = model_path_angle(-6.2e-6, 1.7e-8) * 180 / M_PI;
    snprintf(what, sizeof what, "a vanishing backward velocity: gamma %.3g deg, not 180", g);
    CHECK(fabs(g) < 0.01, what);
    double jump = 0, step = 0;
    char wide[240];
    for (int k = -80; k <= 80; k++) {
        double a = k * M_PI / 180;
        double lo = model_path_angle(Vh * (1 - 1e-9) * cos(a), Vh * (1 - 1e-9) * sin(a));
        double hi = model_path_angle(Vh * (1 + 1e-9) * cos(a), Vh * (1 + 1e-9) * sin(a));
        jump = fmax(jump, fabs(hi - lo));
        /* and along a forward path decelerating to hover, small steps */
        for (int i = 1; i <= 200; i++) {
            double V0 = Vh * 1.5 * i / 200, V1 = Vh * 1.5 * (i - 1) / 200;
            step = fmax(step, fabs(model_path_angle(V0 * cos(a), V0 * sin(a)) -
                                   model_path_angle(V1 * cos(a), V1 * sin(a))));
        }
    }
    snprintf(wide, sizeof wide,
             "continuous at V = %g m/s (%.2g rad) and along forward paths to hover, directions "
             "within 80 deg of level (largest step %.3g deg in steps of %g m/s)",
             Vh, jump, step * 180 / M_PI, Vh * 1.5 / 200);
    CHECK(jump < 1e-8 && step * 180 / M_PI < 3, wide);
}

int main(void)
{
    test_derivatives();
    test_trim();
    test_vehicle();
    test_path_angle();
    return check_done();
}
