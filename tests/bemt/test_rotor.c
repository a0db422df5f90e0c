/* rotor: the XFOIL jobs of a blade against the Reynolds and Mach numbers
 * its stations see (worked out here again), the polars gathered from the
 * jobs, the nearest shape that lends its polars, and the tables made. */
#include "check.h"
#include "rotor.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { NST = 10 };

/* Ten stations from 0.1 to 1 m, chord 0.1 m; shape 0 inboard of 0.55 m,
 * shape 1 outboard. */
static void make_blade(struct blade *b)
{
    memset(b, 0, sizeof *b);
    b->shape = calloc(2, sizeof *b->shape);
    b->nshape = 2;
    snprintf(b->shape[0].name, sizeof b->shape[0].name, "root");
    snprintf(b->shape[1].name, sizeof b->shape[1].name, "tip");
    b->n = NST;
    for (int i = 0; i < NST; i++)
        b->st[i] = (struct blade_station){0.1 + 0.1 * i, 0.1, 0.1, 0, 0.12, i < 5 ? 0 : 1};
    b->chord75_m = 0.1;
}

static void test_jobs(void)
{
    struct blade b;
    make_blade(&b);
    double omega = 300, rho = 1.2, mu = 1.8e-5, c = 340;
    struct xfoil_job *jobs;
    int first[3];
    int nj = rotor_xfoil_jobs(&b, omega, rho, mu, c, &jobs, first);
    CHECK(first[0] == 0 && first[1] > 0 && first[2] == nj && nj > first[1],
          "jobs: each shape has its own run of jobs, in order");
    int grid = 1, covers = 1, tight = 1, mach = 1, names = 1;
    for (int k = 0; k < 2; k++) {
        /* the Reynolds numbers the shape's stations see, 45 m/s either way */
        double lo = INFINITY, hi = 0;
        for (int i = 0; i < NST; i++) {
            if (b.st[i].shape != k) continue;
            double vr = omega * b.st[i].r_m;
            lo = fmin(lo, rho * fmax(vr - 45, 0.3 * vr) * 0.1 / mu);
            hi = fmax(hi, rho * hypot(vr + 45, 45) * 0.1 / mu);
        }
        lo = fmax(lo, 5e4);
        const struct xfoil_job *j = jobs + first[k];
        int n = first[k + 1] - first[k];
        for (int q = 0; q < n; q++) {
            double e4 = 4 * log10(j[q].re); /* a whole number: four a decade */
            grid &= fabs(e4 - round(e4)) < 1e-9 &&
                    (q == 0 || fabs(e4 - 4 * log10(j[q - 1].re) - 1) < 1e-9);
            double M = j[q].re * mu / (rho * 0.1) / c;
            double want = M > 0.3 ? round(fmin(M, 0.7) * 100) / 100 : 0;
            mach &= j[q].mach == want;
            names &=
                j[q].name == b.shape[k].name && j[q].x == b.shape[k].x && j[q].n == b.shape[k].n;
        }
        covers &= j[0].re <= lo * (1 + 1e-12) && j[n - 1].re >= hi * (1 - 1e-12);
        tight &= j[0].re > lo / pow(10, 0.25) && j[n - 1].re < hi * pow(10, 0.25);
    }
    CHECK(grid, "jobs: Reynolds numbers 10^(q/4), consecutive");
    CHECK(covers, "jobs: they cover the Reynolds numbers the stations see");
    CHECK(tight, "jobs: no more than one grid step beyond them at either end");
    CHECK(mach, "jobs: Mach 0 up to 0.3 at the 0.75 R chord, then rounded to 0.01, at most 0.7");
    CHECK(names, "jobs: name and outline of their shape");
    free(jobs);
    free(b.shape);
}

static void test_sets_and_nearest(void)
{
    struct blade b;
    make_blade(&b);
    struct xfoil_job jobs[4] = {
        {.re = 1e5}, {.re = 2e5, .failed = 1}, {.re = 3e5}, {.re = 4e5, .failed = 1}};
    for (int q = 0; q < 4; q++) {
        polar_alloc(&jobs[q].polar, 1);
        jobs[q].polar.re = jobs[q].re;
    }
    int first[3] = {0, 3, 4};
    struct polar_set sets[2] = {0};
    rotor_sets_from_jobs(&b, jobs, first, sets);
    CHECK(sets[0].n == 2 && sets[0].p[0].re == 1e5 && sets[0].p[1].re == 3e5 &&
              strcmp(sets[0].name, "root") == 0,
          "sets: the jobs that did not fail, in order, named after their shape");
    CHECK(sets[1].n == 0 && strcmp(sets[1].name, "tip") == 0,
          "sets: a shape whose jobs all failed is empty");
    CHECK(rotor_nearest_shape(&b, sets, 1) == 0, "nearest: the tip takes the root's polars");
    struct polar_set none[2] = {0};
    CHECK(rotor_nearest_shape(&b, none, 0) == -1, "nearest: -1 when no shape has polars");
    /* three shapes */
    for (int i = 0; i < NST; i++)
        b.st[i].shape = i < 4 ? 0 : i < 7 ? 1 : 2;
    struct polar_set three[3] = {{.n = 1}, {.n = 0}, {.n = 1}};
    CHECK(rotor_nearest_shape(&b, three, 1) == 0,
          "nearest: shape 1 from 0.5 m takes shape 0's (0.4 m), not shape 2's (0.8 m)");
    for (int i = 0; i < NST; i++)
        b.st[i].shape = i < 2 ? 0 : i < 7 ? 2 : 1;
    CHECK(rotor_nearest_shape(&b, three, 1) == 2,
          "nearest: shape 1 from 0.8 m takes shape 2's (0.7 m), not shape 0's (0.2 m)");
    three[2].n = 0;
    CHECK(rotor_nearest_shape(&b, three, 1) == 0, "nearest: only shapes with polars lend them");
    polar_set_free(&sets[0]);
    polar_set_free(&sets[1]);
    for (int q = 1; q < 4; q += 2)
        polar_free(&jobs[q].polar);
    free(b.shape);
}

/* A thin airfoil tabulated -20..20 deg at two Reynolds numbers. */
static void thin_set(struct polar_set *s, const char *name)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", name);
    s->n = 2;
    s->p = calloc(2, sizeof *s->p);
    for (int q = 0; q < 2; q++) {
        struct polar *p = &s->p[q];
        polar_alloc(p, 21);
        p->re = q ? 1e6 : 1e5;
        for (int i = 0; i < 21; i++) {
            double a = (-10 + i) * M_PI / 180;
            p->alpha_rad[i] = a;
            p->cl[i] = 2 * M_PI * a * (i == 20 ? 0.8 : 1); /* stalled at 10 deg */
            p->cd[i] = 0.01 + a * a;
        }
    }
}

static void test_aero(void)
{
    struct blade b;
    make_blade(&b);
    struct polar_set *sets = calloc(2, sizeof *sets);
    thin_set(&sets[0], "root");
    thin_set(&sets[1], "tip");
    struct rotor_aero ra;
    struct err e;
    int rc = rotor_aero_make(&ra, &b, sets, 1.0, &e);
    CHECK(rc == 0, "aero: tables made");
    int st_ok = 1;
    for (int i = 0; i < NST; i++)
        st_ok &= ra.stations[i].r_m == b.st[i].r_m && ra.stations[i].chord_m == b.st[i].chord_m &&
                 ra.stations[i].airfoil_ctx == &ra.tabs[b.st[i].shape];
    CHECK(st_ok, "aero: each station takes its shape's table");
    CHECK(sets[0].p[0].alpha_rad[0] <= -M_PI + 1e-9 &&
              sets[0].p[0].alpha_rad[sets[0].p[0].n - 1] >= M_PI - 1e-9,
          "aero: the polars extended to +-180 deg");
    double cl, cd;
    airtab_eval(ra.stations[0].airfoil_ctx, 5 * M_PI / 180, 1e5, 0, &cl, &cd);
    CHECK_NEAR(cl, 2 * M_PI * 5 * M_PI / 180, 2e-3, "aero: cl of the table at 5 deg");
    rotor_aero_free(&ra);
    CHECK(ra.sets == NULL, "aero: freed");
    free(b.shape);
}

int main(void)
{
    test_jobs();
    test_sets_and_nearest();
    test_aero();
    return check_done();
}
