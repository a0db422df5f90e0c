/* polar: reading polar/1 tables, the Viterna-Corrigan extension against
 * the formulas of docs/physics.md §3.5 written out by hand, interpolation. */
#include "airtab.h"
#include "check.h"
#include "polar.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEG (M_PI / 180)

static char scratch[512];

static const char *scratch_file(const char *tag, const char *text)
{
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(scratch, sizeof scratch, "%s/test_polar.%ld.%s", dir, (long)getpid(), tag);
    FILE *fp = fopen(scratch, "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
    return scratch;
}

static void test_read(void)
{
    struct err e;
    struct polar_set s;
    /* two Re, rows shuffled, a comment line and an ignored cm column */
    const char *path = scratch_file("plain.csv", "# hand-made\n"
                                                 "re,alpha_deg,cl,cd,cm\n"
                                                 "1e6,4,0.9,0.007,-0.1\n"
                                                 "1e5,0,0.44,0.011,-0.1\n"
                                                 "1e6,-4,0.03,0.008,-0.1\n"
                                                 "1e5,-4,0.02,0.012,-0.1\n"
                                                 "1e6,0,0.47,0.0069,-0.1\n"
                                                 "1e5,8,1.2,0.02,-0.1\n"
                                                 "1e5,4,0.86,0.013,-0.1\n"
                                                 "1e6,8,1.3,0.012,-0.1\n"
                                                 "1e5,-8,-0.4,0.02,-0.1\n"
                                                 "1e6,-8,-0.41,0.012,-0.1\n"
                                                 "1e6,12,1.5,0.02,-0.1\n"
                                                 "1e5,12,1.3,0.03,-0.1\n");
    int rc = polar_read(path, &s, &e);
    CHECK(rc == 0, rc ? e.msg : "plain CSV read");
    if (rc == 0) {
        CHECK(s.n == 2 && s.p[0].re == 1e5 && s.p[1].re == 1e6, "two polars, re increasing");
        CHECK(s.p[0].n == 6 && s.p[1].n == 6, "six points each");
        int sorted = 1;
        for (int k = 0; k < s.n; k++)
            for (int i = 1; i < s.p[k].n; i++)
                sorted &= s.p[k].alpha_rad[i] > s.p[k].alpha_rad[i - 1];
        CHECK(sorted, "alpha sorted within each Re");
        CHECK(s.p[0].alpha_rad[0] == -8 * DEG && s.p[0].cl[0] == -0.4 && s.p[0].cd[5] == 0.03,
              "values in place (1e5: -8 deg first, 12 deg last)");
        CHECK(s.p[1].cl[2] == 0.47 && s.p[1].cd[2] == 0.0069 && s.p[1].mach == 0,
              "1e6 at 0 deg: cl 0.47, cd 0.0069, mach 0 when absent");
        char name[64];
        snprintf(name, sizeof name, "test_polar.%ld.plain", (long)getpid());
        CHECK_STR(s.name, name, "named after the file, without its extension");
    }
    /* ECSV written by polar_write reads back bit for bit */
    char ecsv[512];
    snprintf(ecsv, sizeof ecsv, "%s", scratch_file("out.ecsv", ""));
    if (rc == 0) {
        s.p[0].mach = 0.1;
        s.p[0].cl[1] = 0.1 + 0.2; /* not a short decimal */
        CHECK(polar_write(ecsv, &s, &e) == 0, "polar_write");
        struct polar_set t;
        rc = polar_read(ecsv, &t, &e);
        CHECK(rc == 0, rc ? e.msg : "ECSV read back");
        int same = rc == 0 && t.n == s.n;
        for (int k = 0; same && k < s.n; k++) {
            same &= t.p[k].n == s.p[k].n && t.p[k].re == s.p[k].re && t.p[k].mach == s.p[k].mach;
            for (int i = 0; same && i < s.p[k].n; i++)
                same &= t.p[k].cl[i] == s.p[k].cl[i] && t.p[k].cd[i] == s.p[k].cd[i] &&
                        fabs(t.p[k].alpha_rad[i] - s.p[k].alpha_rad[i]) < 1e-15;
        }
        CHECK(same, "ECSV round trip: same points, exact cl, cd, re, mach");
        if (rc == 0) polar_set_free(&t);
        polar_set_free(&s);
    }
    unlink(ecsv);

    const char *bad = scratch_file("bad.csv", "re,alpha_deg,cl,cd\n"
                                              "1e5,-4,0.02,0.012\n"
                                              "1e5,0,0.44,0.011\n"
                                              "1e5,x4,0.86,0.013\n");
    char want[600];
    snprintf(want, sizeof want, "%s:4:", bad);
    CHECK(polar_read(bad, &s, &e) < 0 && strstr(e.msg, want), "a bad field: error names file:4");
    printf("# %s\n", e.msg);
    bad = scratch_file("few.csv", "re,alpha_deg,cl,cd\n"
                                  "1e5,-4,0.02,0.012\n"
                                  "1e5,0,0.44,0.011\n"
                                  "1e5,4,0.86,0.013\n");
    CHECK(polar_read(bad, &s, &e) < 0 && strstr(e.msg, "at least 5"), "3 points at one Re: error");
    printf("# %s\n", e.msg);
    bad = scratch_file("dup.csv", "re,alpha_deg,cl,cd\n"
                                  "1e5,-4,0.02,0.012\n1e5,0,0.44,0.011\n1e5,4,0.86,0.013\n"
                                  "1e5,8,1.2,0.02\n1e5,0,0.45,0.011\n");
    snprintf(want, sizeof want, "%s:6:", bad);
    CHECK(polar_read(bad, &s, &e) < 0 && strstr(e.msg, want) && strstr(e.msg, "repeats"),
          "a repeated alpha: error names file:6");
    printf("# %s\n", e.msg);
    bad = scratch_file("neg.csv", "re,alpha_deg,cl,cd\n1e5,0,0.44,-0.011\n");
    snprintf(want, sizeof want, "%s:2:", bad);
    CHECK(polar_read(bad, &s, &e) < 0 && strstr(e.msg, want), "negative cd: error names file:2");
    unlink(bad);
    CHECK(polar_read("/nonexistent/p.csv", &s, &e) < 0, "a missing file: error");
    unlink(scratch_file("plain.csv", ""));
    unlink(scratch_file("bad.csv", ""));
    unlink(scratch_file("few.csv", ""));
    unlink(scratch_file("dup.csv", ""));
}

/* ---- Viterna-Corrigan, written independently in degrees ---- */

struct vcref {
    double as, cls, cds, cdmax; /* match point (deg), CD_max */
};

static void vc_pos(const struct vcref *v, double a_deg, double *cl, double *cd)
{
    double a = fmax(a_deg * DEG, 1e-4), as = v->as * DEG;
    double A1 = v->cdmax / 2, B1 = v->cdmax;
    double A2 = (v->cls - v->cdmax * sin(as) * cos(as)) * sin(as) / pow(cos(as), 2);
    double B2 = (v->cds - v->cdmax * pow(sin(as), 2)) / cos(as);
    *cl = A1 * sin(2 * a) + A2 * pow(cos(a), 2) / sin(a);
    *cd = B1 * pow(sin(a), 2) + B2 * cos(a);
}

static struct polar make_table(const double *a_deg, const double *cl, const double *cd, int n)
{
    struct polar p;
    polar_alloc(&p, n);
    p.re = 1e5;
    p.mach = 0;
    for (int i = 0; i < n; i++)
        p.alpha_rad[i] = a_deg[i] * DEG, p.cl[i] = cl[i], p.cd[i] = cd[i];
    return p;
}

static void eval1(struct polar *p, double a_deg, double *cl, double *cd)
{
    struct polar_set s = {.n = 1, .p = p};
    polar_eval(&s, p->re, a_deg * DEG, cl, cd);
}

/* largest change of cl, cd between samples 0.01 deg apart over [-180, 180] */
static void max_jumps(struct polar *p, double *jcl, double *jcd, double *cdmin)
{
    double cl0, cd0, cl, cd;
    eval1(p, -180, &cl0, &cd0);
    *jcl = *jcd = 0;
    *cdmin = cd0;
    for (int i = 1; i <= 36000; i++) {
        eval1(p, -180 + 0.01 * i, &cl, &cd);
        *jcl = fmax(*jcl, fabs(cl - cl0));
        *jcd = fmax(*jcd, fabs(cd - cd0));
        *cdmin = fmin(*cdmin, cd);
        cl0 = cl, cd0 = cd;
    }
}

static void test_viterna_end_stall(void)
{
    /* T1: stall at the last point (14 deg), table starts at -8 > -14 deg */
    enum { N = 23 };
    double a[N], cl[N], cd[N];
    for (int i = 0; i < N; i++)
        a[i] = -8 + i, cl[i] = 0.1 * (a[i] + 4), cd[i] = 0.01 + 1e-4 * a[i] * a[i];
    struct polar p = make_table(a, cl, cd, N);
    struct err e;
    double ar = 10;
    int rc = polar_extend(&p, ar, &e);
    CHECK(rc == 0, rc ? e.msg : "T1 extended");
    if (rc) return;
    CHECK(p.alpha_rad[0] == -M_PI && p.alpha_rad[p.n - 1] == M_PI, "T1 spans -180 .. 180 deg");
    int inc = 1;
    for (int i = 1; i < p.n; i++)
        inc &= p.alpha_rad[i] > p.alpha_rad[i - 1];
    CHECK(inc, "T1 alpha strictly increasing");
    int kept = 1;
    for (int i = 0; i < N; i++) {
        double c, d;
        eval1(&p, a[i], &c, &d);
        kept &= c == cl[i] && d == cd[i];
    }
    CHECK(kept, "T1 every table point kept exactly");
    struct vcref v = {14, cl[N - 1], cd[N - 1], 1.11 + 0.018 * ar};
    double c, d, rc_, rd;
    eval1(&p, 90, &c, &d);
    CHECK_NEAR(d, 1.29, 1e-12, "T1 CD(90) = CD_max = 1.11 + 0.018 AR");
    CHECK_NEAR(c, 0, 1e-12, "T1 CL(90) = 0");
    eval1(&p, 14 + 1e-7, &c, &d);
    CHECK_NEAR(c, v.cls, 1e-6, "T1 CL continuous at the match point");
    CHECK_NEAR(d, v.cds, 1e-6, "T1 CD continuous at the match point");
    /* hand values at grid angles (1 deg steps from 14 deg) */
    static const double at[] = {45, 120, 170, -60, -120, -175, -11, 30, 160};
    for (size_t k = 0; k < sizeof at / sizeof *at; k++) {
        double x = at[k];
        if (x > 14 && x <= 90) {
            vc_pos(&v, x, &rc_, &rd);
        } else if (x > 90 && x <= 166) {
            vc_pos(&v, 180 - x, &rc_, &rd);
            rc_ *= -0.7;
        } else if (x > 166) {
            vc_pos(&v, 180 - x, &rc_, &rd);
            rc_ = 0.7 * v.cls * (x - 180) / 14;
        } else if (x >= -90 && x <= -14) {
            vc_pos(&v, -x, &rc_, &rd);
            rc_ *= -0.7;
        } else if (x >= -166 && x < -90) {
            vc_pos(&v, x + 180, &rc_, &rd);
            rc_ *= 0.7;
        } else if (x < -166) {
            vc_pos(&v, x + 180, &rc_, &rd);
            rc_ = 0.7 * v.cls * (x + 180) / 14;
        } else { /* -14 .. -8: linear from (-0.7 CL_s, CD_s) to the first point */
            double t = (x + 14) / (-8 + 14);
            rc_ = -0.7 * v.cls + t * (cl[0] + 0.7 * v.cls);
            rd = v.cds + t * (cd[0] - v.cds);
        }
        rd = fmax(rd, 1e-4);
        eval1(&p, x, &c, &d);
        char what[120];
        snprintf(what, sizeof what, "T1 CL(%g deg) = %.6f by hand", x, rc_);
        CHECK_NEAR(c, rc_, 1e-9, what);
        snprintf(what, sizeof what, "T1 CD(%g deg) = %.6f by hand", x, rd);
        CHECK_NEAR(d, rd, 1e-9, what);
    }
    double c1, d1;
    eval1(&p, 180, &c, &d);
    eval1(&p, -180, &c1, &d1);
    CHECK(c == 0 && c1 == 0, "T1 CL(+-180) = 0");
    CHECK_NEAR(d, d1, 1e-15, "T1 CD(180) = CD(-180)");
    printf("# T1 CD(180) = %.6g (the VC branch at 0: B2 = CD_s - CD_max sin^2 a_s ..., floored)\n",
           d);
    eval1(&p, 179.999, &c, &d);
    eval1(&p, -179.999, &c1, &d1);
    CHECK(fabs(c) < 1e-4 && fabs(c1) < 1e-4 && fabs(d - d1) < 1e-4,
          "T1 continuous across +-180 deg");
    eval1(&p, 200, &c, &d);
    eval1(&p, -160, &c1, &d1);
    CHECK(c == c1 && d == d1, "T1 alpha wraps: 200 deg is -160 deg");
    double jcl, jcd, cdmin;
    max_jumps(&p, &jcl, &jcd, &cdmin);
    char what[120];
    snprintf(what, sizeof what, "T1 continuous: largest step %.2g in CL, %.2g in CD per 0.01 deg",
             jcl, jcd);
    CHECK(jcl < 2e-3 && jcd < 2e-3, what);
    CHECK(cdmin >= 1e-4, "T1 CD >= 1e-4 everywhere");
    polar_free(&p);
}

static void test_viterna_interior_stall(void)
{
    /* T2: -16 .. 16 by 2, CL max at 12 deg (interior), CL min at -14 deg
     * (interior, below -12): beyond them the points are post-stall */
    enum { N = 17 };
    double a[N], cl[N], cd[N];
    for (int i = 0; i < N; i++) {
        a[i] = -16 + 2 * i;
        cl[i] = 0.1 * (a[i] + 2);
        cd[i] = 0.01 + 2e-4 * a[i] * a[i];
    }
    cl[15] = 1.3, cl[16] = 1.2; /* 12 deg (i = 14): 1.4, the maximum */
    cl[0] = -1.0, cl[1] = -1.3; /* -14 deg: the minimum */
    struct polar p = make_table(a, cl, cd, N);
    struct err e;
    int rc = polar_extend(&p, 80, &e);
    CHECK(rc == 0, rc ? e.msg : "T2 extended");
    if (rc) return;
    double c, d;
    int kept = 1;
    for (int i = 1; i <= 14; i++) {
        eval1(&p, a[i], &c, &d);
        kept &= c == cl[i] && d == cd[i];
    }
    CHECK(kept, "T2 table points from -14 to 12 deg kept");
    eval1(&p, 16, &c, &d);
    struct vcref v = {12, 1.4, cd[14], 2.01};
    double rc_, rd;
    vc_pos(&v, 16, &rc_, &rd);
    CHECK_NEAR(c, rc_, 1e-9, "T2 CL(16 deg) from VC matched at 12 deg, not the table");
    eval1(&p, 90, &c, &d);
    CHECK_NEAR(d, 2.01, 1e-12, "T2 AR 80 > 50: CD_max = 2.01");
    eval1(&p, 12 + 1e-7, &c, &d);
    CHECK_NEAR(c, 1.4, 1e-6, "T2 CL continuous at the interior match point");
    eval1(&p, -14 - 1e-7, &c, &d);
    CHECK_NEAR(c, -1.3, 1e-5, "T2 CL continuous at the negative match point (below -a_s)");
    CHECK_NEAR(d, cd[1], 1e-5, "T2 CD continuous at the negative match point");
    double jcl, jcd, cdmin;
    max_jumps(&p, &jcl, &jcd, &cdmin);
    char what[120];
    snprintf(what, sizeof what, "T2 continuous: largest step %.2g in CL, %.2g in CD per 0.01 deg",
             jcl, jcd);
    CHECK(jcl < 2e-3 && jcd < 2e-3, what);
    /* a CD larger than the formula's CD_max raises it */
    polar_free(&p);
    cd[8] = 2.5;
    p = make_table(a, cl, cd, N);
    CHECK(polar_extend(&p, 10, &e) == 0, "T3 extended");
    eval1(&p, 90, &c, &d);
    CHECK_NEAR(d, 2.5, 1e-12, "T3 CD_max >= the table's largest CD");
    polar_free(&p);
    /* no positive stall: CL falls everywhere */
    for (int i = 0; i < N; i++)
        cl[i] = -0.1 * a[i];
    p = make_table(a, cl, cd, N);
    CHECK(polar_extend(&p, 10, &e) < 0, "a table without a positive CL maximum: error");
    printf("# %s\n", e.msg);
    polar_free(&p);
}

static void test_eval(void)
{
    enum { N = 11 };
    double a[N], cl0[N], cd0[N], cl1[N], cd1[N];
    for (int i = 0; i < N; i++) {
        a[i] = -8 + 2 * i;
        cl0[i] = 0.1 * (a[i] + 4), cd0[i] = 0.012 + 1e-4 * a[i] * a[i];
        cl1[i] = 0.11 * (a[i] + 4), cd1[i] = 0.007 + 1e-4 * a[i] * a[i];
    }
    struct polar p[2] = {make_table(a, cl0, cd0, N), make_table(a, cl1, cd1, N)};
    p[1].re = 1e6;
    struct err e;
    CHECK(polar_extend(&p[0], 10, &e) == 0 && polar_extend(&p[1], 10, &e) == 0,
          "two polars extended");
    struct polar_set s = {"test", 2, p};
    double c, d;
    int exact = 1;
    for (int i = 0; i < N; i++) {
        polar_eval(&s, 1e5, a[i] * DEG, &c, &d);
        exact &= c == cl0[i] && d == cd0[i];
        polar_eval(&s, 1e6, a[i] * DEG, &c, &d);
        exact &= c == cl1[i] && d == cd1[i];
    }
    CHECK(exact, "exact at the table points of both Re");
    polar_eval(&s, 1e5, 3 * DEG, &c, &d);
    CHECK_NEAR(c, 0.5 * (cl0[5] + cl0[6]), 1e-14, "linear in alpha between points (CL)");
    CHECK_NEAR(d, 0.5 * (cd0[5] + cd0[6]), 1e-14, "linear in alpha between points (CD)");
    polar_eval(&s, sqrt(1e5 * 1e6), 4 * DEG, &c, &d);
    CHECK_NEAR(c, 0.5 * (cl0[6] + cl1[6]), 1e-14, "linear in log Re: the geometric mean halves");
    polar_eval(&s, pow(10, 5.25), 4 * DEG, &c, &d);
    CHECK_NEAR(d, 0.75 * cd0[6] + 0.25 * cd1[6], 1e-14, "linear in log Re at a quarter");
    polar_eval(&s, 2e4, 4 * DEG, &c, &d);
    CHECK(c == cl0[6] && d == cd0[6], "clamped below the first Re");
    polar_eval(&s, 5e7, 4 * DEG, &c, &d);
    CHECK(c == cl1[6] && d == cd1[6], "clamped above the last Re");
    double c2, d2;
    polar_eval(&s, 3e5, 100 * DEG, &c, &d);
    polar_eval(&s, 3e5, (100 - 720) * DEG, &c2, &d2);
    CHECK_NEAR(c, c2, 1e-12, "alpha wrapped by 360 deg");

    /* the resampled table: the same wrap for any finite angle, and no read
     * outside it for any angle (1e300 rad once lost every digit in the wrap
     * and indexed far outside the table) */
    struct airtab t;
    CHECK(airtab_make(&s, 0.25, &t, &e) == 0, "airtab of the two polars");
    airtab_eval(&t, 100 * DEG, 3e5, 0, &c, &d);
    airtab_eval(&t, (100 - 720) * DEG, 3e5, 0, &c2, &d2);
    CHECK_NEAR(c, c2, 1e-12, "airtab: alpha wrapped by 360 deg");
    const double huge[] = {1e20, -1e20, 1e300, -1e300, DBL_MAX, -DBL_MAX};
    int same = 1;
    for (int i = 0; i < (int)(sizeof huge / sizeof *huge); i++) {
        double w = remainder(huge[i], 2 * M_PI), cw, dw;
        airtab_eval(&t, huge[i], 3e5, 0, &c, &d);
        airtab_eval(&t, w, 3e5, 0, &cw, &dw);
        same &= c == cw && d == dw && isfinite(c) && isfinite(d);
    }
    CHECK(same, "airtab: 1e20 .. DBL_MAX rad read as their exact remainder by 2 pi");
    int inside = 1;
    const double odd[] = {INFINITY, -INFINITY, NAN, M_PI, -M_PI};
    for (int i = 0; i < (int)(sizeof odd / sizeof *odd); i++) {
        c = d = NAN;
        airtab_eval(&t, odd[i], 3e5, 0, &c, &d);
        inside &= isfinite(c) && isfinite(d);
    }
    CHECK(inside, "airtab: inf, nan and +-pi read inside the table (finite cl, cd)");
    airtab_free(&t);
    polar_free(&p[0]);
    polar_free(&p[1]);
}

int main(void)
{
    test_read();
    test_viterna_end_stall();
    test_viterna_interior_stall();
    test_eval();
    return check_done();
}
