/* BEMT: the element residual and the rotor, against momentum theory, the
 * ideal-twist rotor of docs/physics.md §3.8, an independent blade-element
 * integration (Leishman's closed-form inflow), and the harmonic convention. */
#include "check.h"
#include "disk.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* cl = 2 pi alpha, cd = cd0 */
static void thin(const void *ctx, double alpha, double re, double mach, double *cl, double *cd)
{
    (void)re, (void)mach;
    *cl = 2 * M_PI * alpha;
    *cd = ctx ? *(const double *)ctx : 0;
}

enum { NS = 100 };
static struct station st[NS];

/* strips of equal width from the hub to the tip */
static struct disk make_disk(int B, double R, double hub, double chord, double (*twist)(double),
                             const double *cd0)
{
    for (int i = 0; i < NS; i++) {
        double dr = (R - hub) / NS, r = hub + (i + 0.5) * dr;
        st[i] = (struct station){r, dr, chord, twist(r / R), 0.12, thin, cd0};
    }
    return (struct disk){B, R, hub, NS, st, 0, 0};
}

static double ideal_twist(double x)
{
    return 8 * M_PI / 180 / x;
}
static double linear_twist(double x)
{
    return (14 - 8 * x) * M_PI / 180;
}

static struct disk_flow hover_flow(double omega)
{
    return (struct disk_flow){omega, 1.225, 1.81e-5, 340.3, 0, 0, 1, 0, 36, 0, 2};
}

static void test_ideal_twist(void)
{
    struct disk d = make_disk(4, 1, 0.05, 0.05, ideal_twist, NULL);
    struct disk_flow f = hover_flow(100);
    struct disk_loads L;
    struct err e;
    disk_loads_alloc(&L, NS, 2);
    CHECK(disk_solve(&d, &f, &L, &e) == 0, "ideal-twist rotor solves");
    double A = M_PI, vt = 100, rho = 1.225;
    double CT = L.thrust_N / (rho * A * vt * vt), CP = L.power_W / (rho * A * vt * vt * vt);
    double FM = pow(CT, 1.5) / sqrt(2) / CP;
    char what[160];
    snprintf(what, sizeof what,
             "ideal twist: C_T %.6f (0.007496), C_P %.7f (0.0004688), FM %.4f > 0.97", CT, CP, FM);
    CHECK(fabs(CT - 0.007496) < 2e-4 && fabs(CP - 0.0004688) < 2e-5 && FM > 0.97, what);
    /* inflow lambda = Vy (1 - a') tan(phi) / (Omega R), nearly uniform */
    double lmin = 1, lmax = 0;
    for (int i = 0; i < NS; i++) {
        struct element el = {st[i].r_m, st[i].chord_m, st[i].twist_rad, 0.05, 1, 4, 0, 0,
                             thin,      NULL};
        struct flow fl = {0, 100 * st[i].r_m, rho, 1.81e-5, 340.3};
        struct element_result o;
        element_solve(&el, &fl, &o);
        double lam = fl.Vy_mps * (1 - o.ap) * tan(o.phi_rad) / vt;
        if (st[i].r_m > 0.2) {
            lmin = fmin(lmin, lam);
            lmax = fmax(lmax, lam);
        }
    }
    snprintf(what, sizeof what,
             "ideal twist: lambda in [%.4f, %.4f] (sqrt(C_T/2) = %.4f), spread < 8 %%", lmin, lmax,
             sqrt(CT / 2));
    CHECK((lmax - lmin) / sqrt(CT / 2) < 0.08 && lmin < sqrt(CT / 2) && lmax > sqrt(CT / 2) * 0.98,
          what);
    disk_loads_free(&L);
}

/* Leishman's hover BEMT (small angles, no swirl, F = 1, cl = a alpha):
 * lambda(x) = (sigma a / 16) [sqrt(1 + 32 theta x / (sigma a)) - 1],
 * dC_T = 4 lambda^2 x dx, dC_P,i = lambda dC_T; sigma = B c / (pi R). */
static void test_leishman(void)
{
    double B = 3, R = 2, c = 0.15, hub = 0.2, vt = 150, rho = 1.225, cd0 = 0;
    struct disk d = make_disk(3, R, hub, c, linear_twist, &cd0);
    struct disk_flow f = hover_flow(vt / R);
    struct disk_loads L;
    struct err e;
    disk_loads_alloc(&L, NS, 2);
    disk_solve(&d, &f, &L, &e);
    double CT = L.thrust_N / (rho * M_PI * R * R * vt * vt);
    double CP = L.power_W / (rho * M_PI * R * R * vt * vt * vt);
    double sig = B * c / (M_PI * R), a = 2 * M_PI, ct = 0, cp = 0;
    int n = 20000;
    for (int i = 0; i < n; i++) {
        double dx = (1 - hub / R) / n, x = hub / R + (i + 0.5) * dx;
        double lam = sig * a / 16 * (sqrt(1 + 32 * linear_twist(x) * x / (sig * a)) - 1);
        ct += 4 * lam * lam * x * dx;
        cp += 4 * lam * lam * lam * x * dx;
    }
    char what[160];
    snprintf(what, sizeof what,
             "linear twist, hover: C_T %.6f vs Leishman %.6f (%.2f %%), C_P %.7f vs %.7f (%.2f %%)",
             CT, ct, 100 * (CT / ct - 1), CP, cp, 100 * (CP / cp - 1));
    /* small-angle and swirl differences: within 2 % and 3 % */
    CHECK(fabs(CT / ct - 1) < 0.02 && fabs(CP / cp - 1) < 0.03, what);
    /* momentum theory: ideal power T v_h below the rotor's, FM < 1 */
    double P_ideal = pow(L.thrust_N, 1.5) / sqrt(2 * rho * M_PI * R * R);
    snprintf(what, sizeof what, "momentum: ideal power %.1f W <= BEMT %.1f W (FM %.3f)", P_ideal,
             L.power_W, P_ideal / L.power_W);
    CHECK(P_ideal <= L.power_W && P_ideal / L.power_W > 0.85, what);
    disk_loads_free(&L);
}

static void test_continuity(void)
{
    /* the hover branch and the general one meet at |Vx| = 1e-4 Vy */
    double cd0 = 0.01;
    struct element el = {1.2, 0.15, 10 * M_PI / 180, 0.2, 2, 3, 1, 1, thin, &cd0};
    double Vy = 150 * 1.2 / 2;
    struct element_result h, g, c;
    struct flow fh = {0.99e-4 * Vy, Vy, 1.225, 1.81e-5, 340.3};
    struct flow fg = {1.01e-4 * Vy, Vy, 1.225, 1.81e-5, 340.3};
    struct flow fc = {0.5, Vy, 1.225, 1.81e-5, 340.3};
    element_solve(&el, &fh, &h);
    element_solve(&el, &fg, &g);
    element_solve(&el, &fc, &c);
    char what[160];
    snprintf(what, sizeof what,
             "hover and general branches agree at Vx = 1e-4 Vy: fx %.6f vs %.6f, fphi %.6f vs %.6f",
             h.fx_Npm, g.fx_Npm, h.fphi_Npm, g.fphi_Npm);
    CHECK(h.found && g.found && fabs(h.fx_Npm / g.fx_Npm - 1) < 1e-3 &&
              fabs(h.fphi_Npm / g.fphi_Npm - 1) < 1e-3,
          what);
    snprintf(what, sizeof what, "a small climb (0.5 m/s) lowers the thrust a little: %.4f < %.4f",
             c.fx_Npm, g.fx_Npm);
    CHECK(c.fx_Npm < g.fx_Npm && c.fx_Npm > 0.95 * g.fx_Npm, what);
    /* the residual is zero at the root */
    struct element_result o;
    double R = element_residual(&el, &fg, g.phi_rad, &o);
    CHECK(fabs(R) < 1e-9, "the residual vanishes at the root");
}

/* The rotor solver (annulus-mean inflow, disk.c) against Ning's element
 * residual (element.c), two methods written separately: hover and climb,
 * without tip losses (they take F at different inflow angles). */
static void test_two_methods(void)
{
    double cd0 = 0.01;
    struct disk d = make_disk(3, 1.92, 0.25, 0.29, linear_twist, &cd0);
    struct disk_loads L;
    struct err e;
    disk_loads_alloc(&L, NS, 2);
    double Vs[3] = {0, 2, 10};
    double fx_psi[NS] = {0};
    for (int k = 0; k < 3; k++) {
        struct disk_flow f = hover_flow(70);
        f.V_mps = Vs[k];
        f.alpha_disk_rad = -M_PI / 2; /* climb: the air enters from the thrust side */
        L.fx_psi = fx_psi;
        disk_solve(&d, &f, &L, &e);
        L.fx_psi = NULL;
        /* station by station where the annulus makes thrust (inboard, in a fast
         * climb, the windmilling annuli have several momentum roots and the two
         * residuals need not pick the same) */
        double worst = 0;
        int compared = 0;
        for (int i = 0; i < NS; i++) {
            struct element el = {
                st[i].r_m, st[i].chord_m, st[i].twist_rad, d.r_hub_m, d.R_m, 3, 0, 0, thin, &cd0};
            struct flow fl = {Vs[k], 70 * st[i].r_m, 1.225, 1.81e-5, 340.3};
            struct element_result o;
            element_solve(&el, &fl, &o);
            if (o.a < 0 || fx_psi[i] <= 0) continue;
            worst = fmax(worst, fabs(fx_psi[i] / o.fx_Npm - 1));
            compared++;
        }
        char what[160];
        snprintf(what, sizeof what,
                 "climb %g m/s: annulus and Ning residual agree to %.1e at %d thrusting stations",
                 Vs[k], worst, compared);
        CHECK(worst < 1e-6 && compared > NS / 2, what);
    }
    /* slow descent: the working state, more thrust than hover at one collective */
    struct disk_flow f = hover_flow(70);
    disk_solve(&d, &f, &L, &e);
    double Th = L.thrust_N;
    f.V_mps = 3;
    f.alpha_disk_rad = M_PI / 2;
    disk_solve(&d, &f, &L, &e);
    char what[128];
    snprintf(what, sizeof what, "descent 3 m/s: thrust %.1f N > hover %.1f N, every station solved",
             L.thrust_N, Th);
    CHECK(L.thrust_N > Th && L.unsolved == 0, what);
    /* continuity across V -> 0 in edgewise flow */
    f.alpha_disk_rad = 0;
    f.V_mps = 1e-3;
    disk_solve(&d, &f, &L, &e);
    snprintf(what, sizeof what, "V = 1 mm/s edgewise: thrust %.6f N vs hover %.6f N", L.thrust_N,
             Th);
    CHECK(L.npsi == 36 && fabs(L.thrust_N / Th - 1) < 1e-4, what);
    disk_loads_free(&L);
}

static void test_harmonics(void)
{
    double cd0 = 0.01;
    struct disk d = make_disk(3, 1.92, 0.25, 0.29, linear_twist, &cd0);
    d.tip_loss = d.hub_loss = 1;
    struct disk_loads L;
    struct err e;
    disk_loads_alloc(&L, NS, 17);
    struct disk_flow f = hover_flow(70);
    f.K = 17;
    disk_solve(&d, &f, &L, &e);
    CHECK(L.npsi == 1, "hover: one azimuth");
    double worst = 0;
    for (int i = 0; i < NS * 18; i++)
        if (i % 18) worst = fmax(worst, hypot(L.fx_re[i], L.fx_im[i]));
    CHECK(worst == 0, "hover: no harmonics");
    f.V_mps = 20;
    f.alpha_disk_rad = M_PI / 2;
    disk_solve(&d, &f, &L, &e);
    CHECK(L.npsi == 1, "axial flow (alpha_disk = 90 deg): one azimuth, no harmonics");
    /* edgewise: harmonics grow with V cos alpha */
    double f1[3];
    double Vs[3] = {5, 15, 30};
    int s = NS * 3 / 4;
    for (int k = 0; k < 3; k++) {
        f.V_mps = Vs[k];
        f.alpha_disk_rad = 5 * M_PI / 180;
        f.npsi = 36;
        disk_solve(&d, &f, &L, &e);
        f1[k] = hypot(L.fx_re[s * 18 + 1], L.fx_im[s * 18 + 1]);
    }
    char what[160];
    snprintf(what, sizeof what, "edgewise: |F_1| at 0.75 R grows with V: %.2f, %.2f, %.2f N/m",
             f1[0], f1[1], f1[2]);
    CHECK(f1[0] < f1[1] && f1[1] < f1[2] && f1[0] > 0, what);
    /* the convention: F(psi_j) = F_0 + 2 Re sum_k F_k e^(-i k psi_j) (+ the Nyquist term) */
    double fx_psi[NS * 36] = {0};
    L.fx_psi = fx_psi;
    disk_solve(&d, &f, &L, &e);
    L.fx_psi = NULL;
    double err = 0, nyq = 0;
    for (int j = 0; j < 36; j++)
        nyq += fx_psi[s * 36 + j] * (j % 2 ? -1 : 1) / 36;
    for (int j = 0; j < 36; j++) {
        double psi = 2 * M_PI * j / 36;
        double rec = L.fx_re[s * 18] + nyq * (j % 2 ? -1 : 1);
        for (int k = 1; k <= 17; k++)
            rec += 2 * (L.fx_re[s * 18 + k] * cos(k * psi) + L.fx_im[s * 18 + k] * sin(k * psi));
        err = fmax(err, fabs(rec - fx_psi[s * 36 + j]));
    }
    snprintf(what, sizeof what,
             "F(psi_j) = F_0 + 2 Re sum F_k e^(-i k psi_j) + Nyquist: rebuilt to %.2g N/m", err);
    CHECK(err < 1e-9 * fabs(L.fx_re[s * 18]), what);
    /* spin -1 advances at psi = 0: F_1 changes sign */
    double re1 = L.fx_re[s * 18 + 1];
    f.spin = -1;
    disk_solve(&d, &f, &L, &e);
    CHECK(fabs(L.fx_re[s * 18 + 1] + re1) < 1e-9 * fabs(re1),
          "spin -1 mirrors the load: Re F_1 changes sign");
    disk_loads_free(&L);
}

static void test_trim_and_errors(void)
{
    double cd0 = 0.01;
    struct disk d = make_disk(3, 1.92, 0.25, 0.29, linear_twist, &cd0);
    d.tip_loss = d.hub_loss = 1;
    struct disk_loads L;
    struct err e;
    disk_loads_alloc(&L, NS, 2);
    struct disk_flow f = hover_flow(70);
    f.V_mps = 30;
    f.alpha_disk_rad = -5 * M_PI / 180;
    CHECK(disk_trim(&d, &f, 1200, &L, &e) == 0, "trim to 1200 N in cruise");
    char what[128];
    snprintf(what, sizeof what, "trimmed thrust %.9g N at collective %.4f deg", L.thrust_N,
             f.collective_rad * 180 / M_PI);
    CHECK(fabs(L.thrust_N - 1200) < 1e-6, what);
    CHECK(disk_trim(&d, &f, 1e7, &L, &e) < 0, "an impossible thrust is refused");
    f.omega_radps = 0;
    CHECK(disk_solve(&d, &f, &L, &e) < 0, "Omega = 0 is refused");
    f.omega_radps = 70;
    f.V_mps = NAN;
    CHECK(disk_solve(&d, &f, &L, &e) < 0, "a nan speed is refused");
    disk_loads_free(&L);
}

int main(void)
{
    test_ideal_twist();
    test_leishman();
    test_continuity();
    test_two_methods();
    test_harmonics();
    test_trim_and_errors();
    return check_done();
}
