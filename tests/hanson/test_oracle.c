/* Hanson's frequency-domain kernel against the time-domain oracle
 * (oracle.c, Farassat 1A for point sources): the oracle's formulas against
 * numerical derivatives of the retarded potentials and against Gutin and
 * Deming, its convergence, then the kernel against it for hover, axial
 * flight, disk angles of attack of +-15 and +-30 degrees at 30-60 m/s and
 * 1P/2P load harmonics, both spins, m = 1..4, eight directions, compact and
 * chordwise-distributed, far away and at the paper's 24 R; a leading-edge-heavy
 * loading shape, which fixes the sign of the chordwise phase. */
#include "bessel.h"
#include "check.h"
#include "geometry.h"
#include "kernel.h"
#include "shape.h"
#include "oracle.c"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include <gsl/gsl_sf_bessel.h>

#define C0 340.0
#define RHO0 1.2
#define R_TIP 0.75
#define OMEGA (0.55 * C0 / R_TIP) /* M_T = 0.55 */

enum { B = 3, NS = 16, KMAX = 2, MMAX = 4, NDIR = 8, NPART = 3 };
enum { PART_L, PART_V, PART_T };

/* A tapered three-bladed rotor: stations 0.2-1 R, chord 88-46 mm, t/c
 * 0.14-0.11, thrust 80-535 N/m, drag a tenth of it plus a profile part;
 * the harmonics of the unsteady cases vary in phase along the span. */
static double complex load_fx[NS][KMAX + 1], load_fp[NS][KMAX + 1];
static struct oracle_station ost[NS];
static struct hanson_station hst[NS], hcompact[NS];

static void make_rotor(void)
{
    const double dz = 0.8 / NS, eps = 1e-4;
    for (int i = 0; i < NS; i++) {
        double z = 0.2 + (i + 0.5) * dz, chord = 0.1 - 0.055 * z, tc = 0.15 - 0.04 * z;
        double fx0 = 500 * z * z + 60, fp0 = 0.1 * fx0 + 15;
        load_fx[i][0] = fx0, load_fp[i][0] = fp0;
        load_fx[i][1] = 0.3 * fx0 * cexp(I * (0.8 + 1.5 * z));
        load_fp[i][1] = 0.25 * fp0 * cexp(I * (z - 0.5));
        load_fx[i][2] = 0.1 * fx0 * cexp(I * (2.0 - z));
        load_fp[i][2] = 0.08 * fp0 * cexp(I * 0.3);
        ost[i] = (struct oracle_station){z * R_TIP, dz * R_TIP, chord, tc, load_fx[i], load_fp[i]};
        hst[i] = (struct hanson_station){z, dz, chord / (2 * R_TIP), tc, load_fx[i], load_fp[i]};
        /* the compact blade: chord -> 0 with tc chord^2 kept (Psi -> 1) */
        hcompact[i] = (struct hanson_station){
            z, dz, eps * chord / (2 * R_TIP), tc / (eps * eps), load_fx[i], load_fp[i]};
    }
}

struct flight {
    const char *name;
    double pitch_deg, gamma_deg, V_mps;
    int K;
};

/* alpha_disk = pitch - gamma (docs/physics.md §1.2); axial flight: V along the
 * thrust axis, gamma = 90 at zero pitch */
static const struct flight cases[] = {
    {"hover", 0, 0, 0, 0},
    {"axial 30 m/s", 0, 90, 30, 0},
    {"a_d +15 30 m/s", 15, 0, 30, 0},
    {"a_d -15 30 m/s climb", 0, 15, 30, 0},
    {"a_d +15 60 m/s descent", 5, -10, 60, 0},
    {"a_d -15 60 m/s", -15, 0, 60, 0},
    {"a_d +30 30 m/s", 30, 0, 30, 0},
    {"a_d -30 30 m/s", -30, 0, 30, 0},
    {"a_d +30 60 m/s descent", 20, -10, 60, 0},
    {"a_d -30 60 m/s", -30, 0, 60, 0},
    {"1P a_d -15 45 m/s", -15, 0, 45, 1},
    {"1P+2P a_d +30 60 m/s", 30, 0, 60, 2},
};
enum { NCASE = sizeof cases / sizeof cases[0] };

/* lat, lon (deg) in H: below, near the disk plane and above, none on a
 * symmetry plane */
static const double dirs[NDIR][2] = {{-70, 20}, {-35, 160}, {-50, 290}, {-10, 250},
                                     {3, 75},   {20, 315},  {50, 200},  {80, 120}};

static vec3 dir(int q)
{
    return frame_sphere_dir(dirs[q][0] * M_PI / 180, dirs[q][1] * M_PI / 180);
}

static vec3 hub_of(const struct flight *f, int spin)
{
    return hub_in_heading(f->pitch_deg * M_PI / 180, 0.6, spin * 1.1, -0.4);
}

/* A setup error: one failed check, and no more. */
static void give_up(const char *what)
{
    CHECK(0, what);
    exit(check_done());
}

/* The chordwise loading both sides use (test_shape_sign sets them); NULL:
 * uniform. */
static const struct hanson_shape *kernel_shape;
static double (*oracle_shape)(double xi);

/* The kernel as hanson.c drives it, at the microphone hub + dist d. */
static void kernel_at(const struct flight *f, int spin, int compact, vec3 d, double dist,
                      double complex C[NPART][MMAX])
{
    struct flight_state fs = {f->pitch_deg * M_PI / 180, f->gamma_deg * M_PI / 180, f->V_mps, C0};
    vec3 hub = hub_of(f, spin);
    struct hanson_observer o;
    double ca;
    if (observe(&fs, hub, spin, v3_add(hub, v3_scale(d, dist)), &o, &ca))
        give_up("observe() refused a microphone");
    struct hanson_rotor hr = {.B = B,
                              .R_m = R_TIP,
                              .omega_radps = OMEGA,
                              .c0_mps = C0,
                              .rho0_kgpm3 = RHO0,
                              .M = f->V_mps / C0,
                              .cos_alpha = ca,
                              .K = f->K,
                              .conj_loads = spin < 0,
                              .n = NS,
                              .st = compact ? hcompact : hst,
                              .loading = kernel_shape};
    /* the harmonics together, as hanson.c asks for them */
    static const int ms[MMAX] = {1, 2, 3, 4};
    hanson_harmonics(&hr, &o, MMAX, ms, C[PART_L], C[PART_V]);
    for (int m = 1; m <= MMAX; m++)
        C[PART_T][m - 1] = C[PART_L][m - 1] + C[PART_V][m - 1];
}

static struct oracle_rotor oracle_rotor_of(const struct flight *f, int spin)
{
    double g = f->gamma_deg * M_PI / 180;
    vec3 xhat = f->V_mps > 0 ? v3(cos(g), 0, sin(g)) : v3(1, 0, 0);
    return (struct oracle_rotor){
        B,           spin, f->K,        NS,   OMEGA,
        C0,          RHO0, f->V_mps,    xhat, frame_thrust_axis(f->pitch_deg * M_PI / 180),
        v3(0, 1, 0), ost,  oracle_shape};
}

static void oracle_at(const struct flight *f, int spin, int nchord, int nt, vec3 d, double dist,
                      double complex C[NPART][MMAX])
{
    struct oracle_rotor r = oracle_rotor_of(f, spin);
    if (oracle_harmonics(&r, nchord, v3_scale(d, dist), nt, MMAX, C[PART_L], C[PART_V]))
        give_up("the oracle refused an observer");
    for (int m = 0; m < MMAX; m++)
        C[PART_T][m] = C[PART_L][m] + C[PART_V][m];
}

static double spl(double complex C)
{
    return 20 * log10(sqrt(2) * cabs(C) / 20e-6);
}

static double comp(vec3 v, int a)
{
    return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

static vec3 shifted(vec3 x, int a, double d)
{
    return v3(x.x + (a == 0) * d, x.y + (a == 1) * d, x.z + (a == 2) * d);
}

/* The oracle's own geometry (docs/physics.md §1.3): at
 * psi = 0 (left) a spin +1 blade moves aft (-x_b), a spin -1 blade
 * forward; in a vertical climb the leading half of the chord is ahead
 * along the motion and above the trailing half, at zeta = atan(V / Omega r). */
static void test_kinematics(void)
{
    struct flight climb = {"", 0, 90, 30, 0};
    for (int spin = 1; spin >= -1; spin -= 2) {
        struct oracle_rotor r = oracle_rotor_of(&climb, spin);
        int n1, n2;
        struct source *mid = make_sources(&r, 1, &n1), *two = make_sources(&r, 2, &n2);
        if (!mid || !two) give_up("make_sources");
        struct state s, s1, s2; /* the tip's mid-chord and its two Gauss points */
        source_state(&r, &mid[n1 - 1], 0, 0, NULL, &s);
        source_state(&r, &two[n2 - 2], 0, 0, NULL, &s1);
        source_state(&r, &two[n2 - 1], 0, 0, NULL, &s2);
        vec3 w = v3_sub(s.v, v3_scale(r.xhat, r.V_mps)), chord = v3_sub(s2.y, s1.y);
        double zeta = atan2(r.V_mps, OMEGA * ost[NS - 1].r_m);
        char what[120];
        snprintf(what, sizeof what, "oracle: spin %+d at psi = 0 moves %s (docs/physics.md 1.3)",
                 spin, spin > 0 ? "aft" : "forward");
        CHECK(fabs(w.x + spin * OMEGA * ost[NS - 1].r_m) < 1e-9 && fabs(w.y) + fabs(w.z) < 1e-9,
              what);
        snprintf(what, sizeof what,
                 "oracle: spin %+d, climb: the chord lies on the helix, leading edge "
                 "ahead and up",
                 spin);
        CHECK(fabs(atan2(chord.z, -spin * chord.x) - zeta) < 1e-3 && fabs(chord.y) < 1e-3, what);
        free(mid);
        free(two);
    }
}

/* Formulation 1A and the point-volume thickness against numerical
 * derivatives of the retarded potentials they expand, p_L = -div phiL and
 * p_T = rho0 d^2 phiT / dt^2 (fourth-order differences, steps 1 mm and
 * 1 us: truncation and rounding ~1e-9 of p), near (2 R) and farther (24 R),
 * for a distributed blade at incidence with 1P and 2P loads, spin -1. */
static void test_formulas(void)
{
    struct oracle_rotor r = oracle_rotor_of(&cases[NCASE - 1], -1);
    const int nc = 3;
    static const double dist[2] = {2, 24}, off[4] = {-2, -1, 1, 2};
    double errL = 0, errT = 0, topL = 0, topT = 0;
    int bad = 0;
    for (int i = 0; i < 2; i++)
        for (int k = 0; k < 2; k++) {
            vec3 x = v3_scale(dir(2 + 3 * i), dist[i] * R_TIP);
            double t = 0.004 + 0.007 * k + dist[i] * R_TIP / C0, pL, pT, div = 0, g[5];
            bad |= oracle_pressure(&r, nc, x, t, &pL, &pT);
            for (int a = 0; a < 3; a++) {
                double f[4];
                for (int s = 0; s < 4; s++) {
                    vec3 phi;
                    bad |= oracle_potentials(&r, nc, shifted(x, a, off[s] * 1e-3), t, &phi, &g[0]);
                    f[s] = comp(phi, a);
                }
                div += (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / 12e-3;
            }
            for (int s = 0; s < 5; s++) {
                vec3 phi;
                bad |= oracle_potentials(&r, nc, x, t + (s - 2) * 1e-6, &phi, &g[s]);
            }
            double d2 = (-g[0] + 16 * g[1] - 30 * g[2] + 16 * g[3] - g[4]) / 12e-12;
            errL = fmax(errL, fabs(pL + div)), topL = fmax(topL, fabs(pL));
            errT = fmax(errT, fabs(pT - RHO0 * d2)), topT = fmax(topT, fabs(pT));
        }
    char what[160];
    CHECK(!bad, "oracle: Newton's emission times converge at 2 R and 24 R");
    snprintf(what, sizeof what,
             "oracle: Farassat 1A = -div of the retarded force potential to %.1e of p (<= 1e-6)",
             errL / topL);
    CHECK(errL <= 1e-6 * topL, what);
    snprintf(what, sizeof what,
             "oracle: point-volume thickness = rho0 d2/dt2 of the retarded volume to %.1e of p (<= "
             "1e-6)",
             errT / topT);
    CHECK(errT <= 1e-6 * topT, what);
}

/* The source-time harmonics against the observer-time route: the pressure
 * of all three blades sampled at the moving observer (Newton's emission
 * times, 192 samples a revolution) and its DFT at m B Omega. */
static void test_source_time(void)
{
    struct oracle_rotor r = oracle_rotor_of(&cases[NCASE - 2], -1);
    const int nc = 3, N = 192;
    double worst = 0;
    int bad = 0;
    for (int i = 0; i < 2; i++) {
        vec3 S = v3_scale(dir(1 + 3 * i), (i ? 24 : 3) * R_TIP);
        double complex CL[MMAX], CV[MMAX], OL[MMAX] = {0}, OV[MMAX] = {0};
        bad |= oracle_harmonics(&r, nc, S, 128, MMAX, CL, CV);
        for (int n = 0; n < N; n++) {
            double t = n * 2 * M_PI / (OMEGA * N), pL, pT;
            bad |= oracle_pressure(&r, nc, v3_add(S, v3_scale(r.xhat, r.V_mps * t)), t, &pL, &pT);
            for (int m = 0; m < MMAX; m++) {
                double complex e = cexp(I * (m + 1) * B * OMEGA * t) / N;
                OL[m] += pL * e, OV[m] += pT * e;
            }
        }
        for (int m = 0; m < MMAX; m++)
            worst = fmax(
                worst, fmax(cabs(OL[m] - CL[m]) / cabs(CL[m]), cabs(OV[m] - CV[m]) / cabs(CV[m])));
    }
    char what[160];
    snprintf(what, sizeof what,
             "oracle: source-time harmonics = DFT of the sampled signal of all blades to %.1e "
             "(<= 1e-6; 3 R and 24 R, 1P at incidence, m = 1..4)",
             worst);
    CHECK(!bad && worst <= 1e-6, what);
}

/* Gutin's compact loading and Deming's compact thickness (docs/physics.md §4.8's
 * rotor: B = 2, R = 0.5 m, 4000 rpm, T = 100 N, Q = 6 N m at 0.4 m; blade
 * 0.1-0.5 m of area 2.0e-4 m^2) from their closed forms, at 500 m. */
static void test_closed_forms(void)
{
    enum { NDEM = 40 };
    const double W = 4000 * 2 * M_PI / 60, c = 340, rho = 1.225, T = 100, Q = 6, Re = 0.4,
                 dr = 1e-3, dist = 500, A = 2.0e-4, b = 0.05;
    static double complex gx[1], gp[1], zero[1];
    gx[0] = T / (2 * dr), gp[0] = Q / (2 * Re * dr);
    static struct oracle_station gut[1], dem[NDEM];
    gut[0] = (struct oracle_station){Re, dr, 1e-3, 0, gx, gp};
    for (int i = 0; i < NDEM; i++)
        dem[i] = (struct oracle_station){
            0.1 + (i + 0.5) * 0.4 / NDEM, 0.4 / NDEM, b, 1.5 * A / (b * b), zero, zero};
    struct oracle_rotor r = {2, 1,           0,           1,           W,   c,   rho,
                             0, v3(1, 0, 0), v3(0, 0, 1), v3(0, 1, 0), gut, NULL};
    double worstG = 0, worstD = 0;
    for (int i = 0; i < 3; i++) {
        double th = (60 + 30 * i) * M_PI / 180;
        vec3 S = v3_scale(v3(sin(th) * cos(0.3), sin(th) * sin(0.3), cos(th)), dist);
        double complex CL[3], CV[3];
        r.st = gut, r.n = 1;
        oracle_harmonics(&r, 1, S, 64, 3, CL, CV);
        for (int m = 1; m <= 3; m++) {
            double mB = 2 * m, x = mB * W * Re * sin(th) / c;
            double p = mB * W / (2 * sqrt(2) * M_PI * c * dist) *
                       fabs(T * cos(th) - Q * c / (W * Re * Re)) *
                       fabs(gsl_sf_bessel_Jn((int)mB, x));
            worstG = fmax(worstG, fabs(spl(CL[m - 1]) - 20 * log10(p / 20e-6)));
        }
        r.st = dem, r.n = NDEM;
        oracle_harmonics(&r, 1, S, 64, 3, CL, CV);
        for (int m = 1; m <= 3; m++) {
            double mB = 2 * m, sum = 0;
            for (int k = 0; k < NDEM; k++)
                sum +=
                    A * gsl_sf_bessel_Jn((int)mB, mB * W * dem[k].r_m * sin(th) / c) * dem[k].dr_m;
            double p = rho * mB * mB * W * W * 2 / (2 * sqrt(2) * M_PI * dist) * fabs(sum);
            worstD = fmax(worstD, fabs(spl(CV[m - 1]) - 20 * log10(p / 20e-6)));
        }
    }
    char what[160];
    snprintf(what, sizeof what,
             "oracle: Gutin's loading, theta 60/90/120, m = 1..3, to %.4f dB (<= 0.01)", worstG);
    CHECK(worstG <= 0.01, what);
    snprintf(what, sizeof what,
             "oracle: Deming's thickness, theta 60/90/120, m = 1..3, to %.4f dB (<= 0.01)", worstD);
    CHECK(worstD <= 0.01, what);
}

/* The source sampling of the comparisons: NT source times a revolution,
 * NC Gauss-Legendre points a chord; the distances (in R) of the
 * comparisons: FAR, MID (for the extrapolation to r -> infinity) and the
 * paper's sphere radius. */
enum { NT = 64, NC = 4 };
#define FAR 4000.0
#define MID 1000.0
#define NEAR 24.0

struct field {
    double complex K[NDIR][NPART][MMAX], O[NDIR][NPART][MMAX];
    double top[NPART][MMAX]; /* the oracle's loudest direction, dB */
};

static void field_at(const struct flight *f, int spin, int compact, double dist_R, int nc, int nt,
                     struct field *F)
{
    for (int q = 0; q < NDIR; q++) {
        kernel_at(f, spin, compact, dir(q), dist_R * R_TIP, F->K[q]);
        oracle_at(f, spin, compact ? 1 : nc, nt, dir(q), dist_R * R_TIP, F->O[q]);
    }
    for (int p = 0; p < NPART; p++)
        for (int m = 0; m < MMAX; m++) {
            F->top[p][m] = -1e9;
            for (int q = 0; q < NDIR; q++)
                F->top[p][m] = fmax(F->top[p][m], spl(F->O[q][p][m]));
        }
}

/* Deep nulls (near the axis, high m) are left out: more than 40 dB below
 * the loudest of the eight directions for that part and harmonic. */
static double below_top(const struct field *F, int q, int p, int m)
{
    return F->top[p][m] - spl(F->O[q][p][m]);
}

static double diff_dB(const struct field *F, int q, int p, int m)
{
    return spl(F->K[q][p][m]) - spl(F->O[q][p][m]);
}

/* The oracle converged: NT and NC doubled change no level above the null
 * cut by 0.005 dB, at 24 R and far, for the two hardest cases (60 m/s with
 * 1P + 2P, spin -1, and a_d -30 at 60 m/s, spin +1), compact and
 * distributed.  The chordwise distribution itself moves the levels by
 * several tenths of a dB at m = 4 (reported), so the distributed
 * comparison is not the compact one again. */
static void test_convergence(void)
{
    static struct field A, F2;
    double worst = 0, chord = 0;
    static const struct {
        int c, spin;
    } hard[2] = {{NCASE - 1, -1}, {NCASE - 3, 1}};
    for (int h = 0; h < 2; h++)
        for (int compact = 0; compact <= 1; compact++)
            for (int d = 0; d < 2; d++) {
                const int c = hard[h].c, spin = hard[h].spin;
                double dist = d ? FAR : NEAR;
                field_at(&cases[c], spin, compact, dist, NC, NT, &A);
                field_at(&cases[c], spin, compact, dist, 2 * NC, 2 * NT, &F2);
                for (int q = 0; q < NDIR; q++)
                    for (int p = 0; p < NPART; p++)
                        for (int m = 0; m < MMAX; m++)
                            if (below_top(&A, q, p, m) <= 40)
                                worst = fmax(worst, fabs(spl(A.O[q][p][m]) - spl(F2.O[q][p][m])));
                if (compact) continue;
                static struct field Cf;
                field_at(&cases[c], spin, 1, dist, NC, NT, &Cf);
                for (int q = 0; q < NDIR; q++)
                    for (int p = 0; p < NPART; p++)
                        if (below_top(&A, q, p, MMAX - 1) <= 40)
                            chord = fmax(
                                chord, fabs(spl(A.O[q][p][MMAX - 1]) - spl(Cf.O[q][p][MMAX - 1])));
            }
    char what[200];
    snprintf(what, sizeof what,
             "oracle converged: %d -> %d source times, %d -> %d chord points change the levels "
             "by %.6f dB (<= 0.005)",
             NT, 2 * NT, NC, 2 * NC, worst);
    CHECK(worst <= 0.005, what);
    snprintf(what, sizeof what,
             "oracle: the chordwise distribution moves m = 4 by up to %.2f dB from the compact "
             "blade (>= 0.1: the distributed test is a test)",
             chord);
    CHECK(chord >= 0.1, what);
}

/* The kernel against the oracle.  Far away (FAR = 4000 R) the far-field
 * truncation of the kernel is below 0.03 dB; the test is 0.1 dB on each of
 * loading, thickness and total, and 0.01 rad on the total's phase (the
 * rms phasor of sphere/1).  The difference falls as 1/r (the parts in
 * hover as 1/r^2: there it is a phase error to first order, which only the
 * total sees), so its Richardson limit from 1000 R and 4000 R,
 * (4 d(4000) - d(1000)) / 3, is what a formulation error would leave:
 * asserted below 0.01 dB.  At the paper's 24 R the far-field form is off
 * by the same truncation, now large: harmonic m is a spinning mode of
 * order n = mB, whose far field starts only where n (n + 1) / (2 k_m r),
 * the first correction of the spherical Hankel function h_n(k_m r), is
 * small -- 0.15 rad at m = 1 and 0.49 rad at m = 4 here: the phase error of
 * the hover thickness at 24 R (test_near_field) -- together with the wavefront
 * curvature k_m R^2 / (2 r) (0.14 rad at m = 4) and the 1/r change across
 * the disk (R / r = 4 %).  Loading and thickness take different shares of
 * it, so their sum moves most.  Asserted within 2 dB within 10 dB of the
 * loudest direction and 10 dB above the null cut, and checked to follow the
 * 1/r law from 4000 R within a factor of 2 for nine points in ten of those
 * that differ by more than 0.05 dB. */
struct summary {
    double far[NPART], lim[NPART], near10[NPART], near40[NPART], phase;
    int skipped, compared;
};

static void compare_run(const struct flight *f, int spin, int compact, struct summary *s,
                        int *law_ok, int *law_n)
{
    static struct field Fa, Mi, Ne;
    field_at(f, spin, compact, FAR, NC, NT, &Fa);
    field_at(f, spin, compact, MID, NC, NT, &Mi);
    field_at(f, spin, compact, NEAR, NC, NT, &Ne);
    memset(s, 0, sizeof *s);
    for (int q = 0; q < NDIR; q++)
        for (int p = 0; p < NPART; p++)
            for (int m = 0; m < MMAX; m++) {
                if (below_top(&Fa, q, p, m) > 40) {
                    s->skipped++;
                    continue;
                }
                s->compared++;
                double df = diff_dB(&Fa, q, p, m), dm = diff_dB(&Mi, q, p, m);
                s->far[p] = fmax(s->far[p], fabs(df));
                s->lim[p] = fmax(s->lim[p], fabs((FAR / MID * df - dm) / (FAR / MID - 1)));
                if (p == PART_T)
                    s->phase = fmax(s->phase, fabs(carg(Fa.K[q][p][m] / Fa.O[q][p][m])));
                if (below_top(&Ne, q, p, m) > 40) continue;
                double dn = diff_dB(&Ne, q, p, m);
                s->near40[p] = fmax(s->near40[p], fabs(dn));
                if (below_top(&Ne, q, p, m) <= 10) s->near10[p] = fmax(s->near10[p], fabs(dn));
                if (fabs(dn) > 0.05) {
                    double ratio = dn / (df * FAR / NEAR);
                    (*law_n)++;
                    *law_ok += ratio >= 0.5 && ratio <= 2;
                }
            }
}

/* The hover thickness at 24 R lags the far-field form by the first
 * near-field term of the spinning mode, n (n + 1) / (2 k_m r), n = m B; what
 * is left is smaller than the next term, the ring's own curvature
 * k_m R^2 / (2 r) (measured: half of it at the most). */
static void test_near_field(void)
{
    static struct field F;
    field_at(&cases[0], 1, 0, NEAR, NC, NT, &F);
    double worst = 0, lag_max = 0;
    for (int q = 0; q < NDIR; q++)
        for (int m = 0; m < MMAX; m++) {
            if (below_top(&F, q, PART_V, m) > 40) continue;
            double n = (m + 1) * B, k = n * OMEGA / C0, r = NEAR * R_TIP,
                   lag = n * (n + 1) / (2 * k * r);
            double rest = carg(F.K[q][PART_V][m] / F.O[q][PART_V][m]) + lag;
            worst = fmax(worst, fabs(rest) / (k * R_TIP * R_TIP / (2 * r)));
            lag_max = fmax(lag_max, lag);
        }
    char what[200];
    snprintf(what, sizeof what,
             "hover, 24 R: the kernel's thickness phase = the oracle's - n (n + 1) / (2 k r) (up "
             "to %.2f "
             "rad) within %.2f k R^2 / (2 r) (<= 1)",
             lag_max, worst);
    CHECK(worst <= 1, what);
}

static double max3(const double *v)
{
    return fmax(v[0], fmax(v[1], v[2]));
}

static void test_kernel(void)
{
    static struct summary S[NCASE][2][2]; /* case, spin +1/-1, compact/distributed */
    int law_ok = 0, law_n = 0;
    for (int c = 0; c < NCASE; c++)
        for (int si = 0; si < 2; si++)
            for (int model = 0; model < 2; model++) {
                struct summary *s = &S[c][si][model];
                int spin = si ? -1 : 1;
                compare_run(&cases[c], spin, model == 0, s, &law_ok, &law_n);
                char what[300];
                snprintf(what, sizeof what,
                         "%s, spin %+d, %s, %.0f R: |dB| loading %.4f thickness %.4f total %.4f "
                         "(<= 0.1), phase %.4f rad (<= 0.01), r -> inf %.4f dB (<= 0.01); %d of %d "
                         "points in nulls skipped",
                         cases[c].name, spin, model ? "distributed" : "compact", FAR, s->far[0],
                         s->far[1], s->far[2], s->phase, max3(s->lim), s->skipped,
                         s->skipped + s->compared);
                CHECK(max3(s->far) <= 0.1 && s->phase <= 0.01 && max3(s->lim) <= 0.01, what);
                snprintf(
                    what, sizeof what,
                    "%s, spin %+d, %s, 24 R: |dB| within 10 dB of the top %.2f (<= 2), above the "
                    "null cut %.2f (<= 10)",
                    cases[c].name, spin, model ? "distributed" : "compact", max3(s->near10),
                    max3(s->near40));
                CHECK(max3(s->near10) <= 2 && max3(s->near40) <= 10, what);
            }
    char what[200];
    snprintf(what, sizeof what,
             "24 R: %d of %d differences > 0.05 dB are the 4000 R difference scaled by 1/r "
             "within a factor of 2 (>= 90 %%)",
             law_ok, law_n);
    CHECK(law_n > 0 && law_ok >= 0.9 * law_n, what);
    /* the table of the README: the worst of both spins */
    printf("# max |kernel - oracle| dB over 8 directions and m = 1..4, both spins (L loading, V "
           "thickness, T total)\n");
    printf("# %-24s %-11s | %4.0f R: L      V      T     | r->inf | 24 R (<10 dB of top): L    V   "
           " T  | 24 R all\n",
           "case", "blade", FAR);
    for (int c = 0; c < NCASE; c++)
        for (int model = 0; model < 2; model++) {
            double far[NPART], n10[NPART], lim = 0, n40 = 0;
            for (int p = 0; p < NPART; p++) {
                far[p] = n10[p] = 0;
                for (int si = 0; si < 2; si++) {
                    const struct summary *s = &S[c][si][model];
                    far[p] = fmax(far[p], s->far[p]);
                    n10[p] = fmax(n10[p], s->near10[p]);
                    lim = fmax(lim, s->lim[p]);
                    n40 = fmax(n40, s->near40[p]);
                }
            }
            printf("# %-24s %-11s |        %.4f %.4f %.4f | %.4f |                      %.2f %.2f "
                   "%.2f | %.2f\n",
                   cases[c].name, model ? "distributed" : "compact", far[0], far[1], far[2], lim,
                   n10[0], n10[1], n10[2], n40);
        }
}

/* A loading weighted towards the leading edge, 2 (1 - xi), in the oracle's
 * chordwise sources, against the kernel given the same shape as a table
 * (hanson/shape.c: x from mid-chord, the leading edge at -1/2): within
 * 0.1 dB far away; the mirrored table (weighted aft) must miss somewhere by
 * more, so the test fixes the sign of the chordwise phase.  A wide-chord
 * blade (three times the chord) makes the chord count. */
static double le_heavy(double xi)
{
    return 2 * (1 - xi);
}

static void test_shape_sign(void)
{
    struct err e;
    char fwd[512], aft[512];
    const char *tmp = getenv("TMPDIR");
    snprintf(fwd, sizeof fwd, "%s/vtolnoise-oracle-fwd-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    snprintf(aft, sizeof aft, "%s/vtolnoise-oracle-aft-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    int f1 = mkstemp(fwd), f2 = mkstemp(aft);
    if (f1 < 0 || f2 < 0) give_up("temporary files");
    FILE *a = fdopen(f1, "w"), *b = fdopen(f2, "w");
    fprintf(a, "x_c,f\n0,2\n1,0\n"), fclose(a);
    fprintf(b, "x_c,f\n0,0\n1,2\n"), fclose(b);
    struct hanson_shape Sf, Sa;
    if (shape_build(&Sf, fwd, 'L', 200, &e) || shape_build(&Sa, aft, 'L', 200, &e))
        give_up("shape_build");
    unlink(fwd), unlink(aft);
    for (int i = 0; i < NS; i++) { /* three times the chord */
        ost[i].chord_m *= 3, hst[i].BD *= 3;
    }
    static const int which[2] = {NCASE - 2, NCASE - 1};
    double worst = 0, mirror = 0;
    oracle_shape = le_heavy;
    for (int c = 0; c < 2; c++)
        for (int spin = 1; spin >= -1; spin -= 2) {
            static double complex O[NDIR][NPART][MMAX], Kf[NDIR][NPART][MMAX],
                Ka[NDIR][NPART][MMAX];
            for (int q = 0; q < NDIR; q++) {
                oracle_at(&cases[which[c]], spin, 16, NT, dir(q), FAR * R_TIP, O[q]);
                kernel_shape = &Sf;
                kernel_at(&cases[which[c]], spin, 0, dir(q), FAR * R_TIP, Kf[q]);
                kernel_shape = &Sa;
                kernel_at(&cases[which[c]], spin, 0, dir(q), FAR * R_TIP, Ka[q]);
            }
            /* the null cut of the other comparisons: 40 dB below the loudest */
            for (int p = 0; p < NPART; p++)
                for (int m = 0; m < MMAX; m++) {
                    double top = -1e9;
                    for (int q = 0; q < NDIR; q++)
                        top = fmax(top, spl(O[q][p][m]));
                    for (int q = 0; q < NDIR; q++) {
                        if (top - spl(O[q][p][m]) > 40) continue;
                        worst = fmax(worst, fabs(spl(Kf[q][p][m]) - spl(O[q][p][m])));
                        mirror = fmax(mirror, fabs(spl(Ka[q][p][m]) - spl(O[q][p][m])));
                    }
                }
        }
    oracle_shape = NULL, kernel_shape = NULL;
    for (int i = 0; i < NS; i++) {
        ost[i].chord_m /= 3, hst[i].BD /= 3;
    }
    shape_free(&Sf), shape_free(&Sa);
    char what[200];
    snprintf(what, sizeof what,
             "kernel with a leading-edge-heavy loading table = oracle within 0.1 dB at 4000 R "
             "(worst %.4f dB; 1P and 1P+2P cases, both spins, m = 1..4)",
             worst);
    CHECK(worst < 0.1, what);
    snprintf(what, sizeof what,
             "the mirrored table (trailing-edge heavy) misses the oracle by %.2f dB (> 0.3): the "
             "chordwise phase's sign is tested",
             mirror);
    CHECK(mirror > 0.3, what);
}

int main(void)
{
    bessel_init();
    make_rotor();
    test_kinematics();
    test_formulas();
    test_source_time();
    test_closed_forms();
    test_convergence();
    test_near_field();
    test_kernel();
    test_shape_sign();
    return check_done();
}
