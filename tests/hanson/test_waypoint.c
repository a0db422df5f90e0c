/* hanson/waypoint: a waypoint's amplitudes against the kernel called
 * directly, rotor by rotor and observer by observer (the layout of the
 * cells, the sqrt 2 of the rms, the hubs in the heading frame, the
 * conjugate loads of spin -1); an observer on a hub; the progress; the
 * checks before the work; the named shapes. */
#include "bessel.h"
#include "check.h"
#include "geometry.h"
#include "kernel.h"
#include "waypoint.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { NS = 12, K = 2 };

static void make_rotor(struct rotor_block *b, const char *name, int spin, double hx, double hy)
{
    *b = (struct rotor_block){.line = 10,
                              .B = 3,
                              .spin = spin,
                              .n = NS,
                              .K = K,
                              .R = 1,
                              .omega = 150,
                              .hx = hx,
                              .hy = hy,
                              .hz = -0.5};
    snprintf(b->name, sizeof b->name, "%s", name);
    b->r = malloc(sizeof(double) * NS), b->dr = malloc(sizeof(double) * NS);
    b->chord = malloc(sizeof(double) * NS), b->tc = malloc(sizeof(double) * NS);
    b->fx = calloc(NS * LOADS_NK, sizeof *b->fx), b->fphi = calloc(NS * LOADS_NK, sizeof *b->fphi);
    b->have = calloc(NS * LOADS_NK, 1);
    for (int s = 0; s < NS; s++) {
        b->r[s] = 0.2 + 0.8 * (s + 0.5) / NS, b->dr[s] = 0.8 / NS, b->chord[s] = 0.1;
        b->tc[s] = 0.12;
        for (int k = 0; k <= K; k++) {
            b->fx[s * LOADS_NK + k] = (300 - 80 * k) * b->r[s] + I * 20 * k;
            b->fphi[s * LOADS_NK + k] = (30 - 8 * k) + I * 3 * k;
            b->have[s * LOADS_NK + k] = 1;
        }
    }
}

static void free_rotor(struct rotor_block *b)
{
    free(b->r), free(b->dr), free(b->chord), free(b->tc), free(b->fx), free(b->fphi), free(b->have);
}

static long calls, last_done, last_total;

static void count(void *ctx, long done, long total)
{
    (void)ctx;
    calls++, last_done = done, last_total = total;
}

/* The kernel at rotor b of wp and observer mic for the harmonics m[0..nm),
 * as the stage must call it. */
static void direct(const struct waypoint *wp, const struct rotor_block *b, vec3 mic, int nm,
                   const int *m, double complex *PV, double complex *PL)
{
    struct flight_state fs = {wp->pitch * M_PI / 180, wp->gamma * M_PI / 180, wp->V, wp->c};
    struct hanson_station st[NS];
    for (int s = 0; s < NS; s++)
        st[s] =
            (struct hanson_station){b->r[s] / b->R, b->dr[s] / b->R,      b->chord[s] / (2 * b->R),
                                    b->tc[s],       b->fx + s * LOADS_NK, b->fphi + s * LOADS_NK};
    struct hanson_observer o;
    double ca;
    observe(&fs, hub_in_heading(fs.pitch_rad, b->hx, b->hy, b->hz), b->spin, mic, &o, &ca);
    struct hanson_rotor hr = {.B = b->B,
                              .R_m = b->R,
                              .omega_radps = b->omega,
                              .c0_mps = wp->c,
                              .rho0_kgpm3 = wp->rho,
                              .M = wp->V / wp->c,
                              .cos_alpha = ca,
                              .K = b->K,
                              .conj_loads = b->spin < 0,
                              .n = b->n,
                              .st = st};
    double complex CL[8], CV[8];
    hanson_harmonics(&hr, &o, nm, m, CL, CV);
    for (int i = 0; i < nm; i++)
        PV[i] = sqrt(2) * CV[i], PL[i] = sqrt(2) * CL[i];
}

static void test_amplitudes(struct waypoint *wp)
{
    struct err e;
    struct observers ob;
    observers_sphere(24, 30, &ob);
    const int m[] = {1, 3, 2};
    struct hanson_plan plan = {3, m, NULL, NULL};
    struct hanson_amps a;
    calls = 0;
    CHECK(hanson_waypoint(wp, &ob, &plan, count, NULL, &a, &e) == 0, "a waypoint's amplitudes");
    CHECK(a.nm == 3 && a.ndir == ob.n && a.nrot == 2, "... harmonics x observers x rotors");
    double worst = 0;
    for (int q = 0; q < ob.n; q++)
        for (int i = 0; i < 2; i++) {
            double complex PV[3], PL[3];
            direct(wp, &wp->rot[i], ob.mic[q], 3, m, PV, PL);
            for (int mi = 0; mi < 3; mi++) {
                size_t c = ((size_t)mi * ob.n + q) * 2 + i;
                worst = fmax(worst, cabs(a.PV[c] - PV[mi]) + cabs(a.PL[c] - PL[mi]));
            }
        }
    CHECK(worst == 0, "each cell [(mi ndir + q) nrot + i] is sqrt 2 times the kernel's, exactly");
    CHECK(calls >= ob.n && last_done == ob.n && last_total == ob.n,
          "the progress: every observer, done = total at the end");
    /* the closed-form shapes by name are the kernel's own */
    struct hanson_plan named = {3, m, "parabolic", "uniform"};
    struct hanson_amps b;
    CHECK(hanson_waypoint(wp, &ob, &named, NULL, NULL, &b, &e) == 0 &&
              memcmp(a.PV, b.PV, sizeof *a.PV * 3 * ob.n * 2) == 0 &&
              memcmp(a.PL, b.PL, sizeof *a.PL * 3 * ob.n * 2) == 0,
          "parabolic and uniform by name: the closed forms");
    hanson_amps_free(&b);
    struct hanson_plan naca = {3, m, "naca", "flatplate"};
    CHECK(hanson_waypoint(wp, &ob, &naca, NULL, NULL, &b, &e) == 0 && b.PV[5] != a.PV[5] &&
              b.PL[5] != a.PL[5],
          "naca and flatplate: tabulated, other amplitudes");
    hanson_amps_free(&b);
    struct hanson_plan none = {3, m, NULL, "nosuch-shape.csv"};
    CHECK(hanson_waypoint(wp, &ob, &none, NULL, NULL, &b, &e) == -1 &&
              strstr(e.msg, "nosuch-shape.csv"),
          "a shape table that cannot be read: -1, the file named");
    hanson_amps_free(&a);
    observers_free(&ob);
}

static void test_hub(struct waypoint *wp)
{
    struct err e;
    vec3 hub = hub_in_heading(wp->pitch * M_PI / 180, wp->rot[1].hx, wp->rot[1].hy, wp->rot[1].hz);
    vec3 mic[2] = {v3(30, 0, 0), hub};
    double lat[2] = {0}, lon[2] = {0}, rad[2] = {30, 1};
    struct observers ob = {2, mic, lat, lon, rad};
    const int m[] = {1};
    struct hanson_plan plan = {1, m, NULL, NULL};
    struct hanson_amps a;
    CHECK(hanson_waypoint(wp, &ob, &plan, NULL, NULL, &a, &e) == HANSON_ON_HUB && !a.PV,
          "an observer on a hub: HANSON_ON_HUB, no amplitudes");
}

static void test_checks(struct waypoint *wp)
{
    struct err e;
    const int m[] = {1, 5}, big[] = {1, 1365};
    CHECK(hanson_check(wp, 2, m, &e) == 0, "complete loads: checked");
    CHECK(hanson_check(wp, 2, big, &e) == -1 &&
              !strcmp(e.msg, "w.ecsv:10: rotor 'front': harmonic 1365 of 3 blades with K = 2: "
                             "m B + K must stay below 4096"),
          "m B + K = 4097: refused, the rotor's line named");
    wp->rot[1].have[4 * LOADS_NK + 2] = 0;
    CHECK(
        hanson_check(wp, 2, m, &e) == -1 &&
            !strcmp(e.msg, "w.ecsv: waypoint 7, rotor 'rear', station 4 lacks harmonic 2 (K = 2)"),
        "a station without a harmonic: refused");
    wp->rot[1].have[4 * LOADS_NK + 2] = 1;
    double w = hanson_work(3, K, NS, 2, m);
    CHECK(hanson_waypoint_work(wp, 2, m) == 2 * w, "the work: the rotors' kernel terms added");
}

int main(void)
{
    bessel_init();
    struct rotor_block rot[2];
    make_rotor(&rot[0], "front", 1, 1.5, 1);
    make_rotor(&rot[1], "rear", -1, -1.5, -1);
    struct waypoint wp = {.file = "w.ecsv",
                          .wp = 7,
                          .line = 3,
                          .pitch = 8,
                          .gamma = -3,
                          .V = 25,
                          .rho = 1.2,
                          .c = 340,
                          .nrot = 2,
                          .cap = 2,
                          .rot = rot};
    test_amplitudes(&wp);
    test_hub(&wp);
    test_checks(&wp);
    free_rotor(&rot[0]), free_rotor(&rot[1]);
    return check_done();
}
