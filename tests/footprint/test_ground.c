/* test_ground: ground/1 rows into waypoint energies: the incoherent sum of
 * harmonics, the A-weighting (against the IEC 61672-1 formula written here
 * again, and its published values), and every check of a whole stream.
 *
 * Tolerances: one energy sum and log10 of levels of ~70 dB: 1e-12 dB.  The
 * A-weighting check against the standard's table: 0.01 dB (its rounding). */
#include "check.h"
#include "ground.h"
#include "metric.h"
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct text {
    const char *s;
    size_t pos, len;
};

static ssize_t read_text(void *ctx, char *buf, size_t n)
{
    struct text *t = ctx;
    size_t k = t->len - t->pos < n ? t->len - t->pos : n;
    memcpy(buf, t->s + t->pos, k);
    t->pos += k;
    return (ssize_t)k;
}

/* The ground/1 header as lib/rec writes it, from the schema, but for its
 * meta.trailer and "# end" lines: the rows are added by hand, as another tool
 * would write them. */
static char *header(void)
{
    static const char *cols[] = {"wp",   "t_s",  "m",       "f_Hz",  "rx_m",
                                 "ry_m", "rz_m", "surface", "spl_dB"};
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    struct err e;
    struct rec_writer *w = rec_writer_new(fp, "mem", "ground/1", REC_HEADER_FULL);
    for (int k = 0; k < 9; k++)
        rec_w_schema_col(w, cols[k], &e);
    rec_w_begin(w, &e);
    rec_w_end(w, &e);
    fclose(fp);
    char *declared = strstr(buf, "#   trailer: true\n"), *end = strstr(buf, "# end: 0 rows\n");
    if (end) *end = '\0';
    if (declared) memmove(declared, declared + 18, strlen(declared + 18) + 1);
    return buf;
}

static int header_lines(void)
{
    char *h = header();
    int n = 0;
    for (char *p = h; *p; p++)
        n += *p == '\n';
    free(h);
    return n;
}

/* Reads header + rows with options o into g; the status of read and finish. */
static int load(const char *rows, const struct ground_opts *o, struct ground *g, struct err *e)
{
    char *h = header();
    char *s = malloc(strlen(h) + strlen(rows) + 1);
    strcpy(s, h);
    strcat(s, rows);
    free(h);
    struct text t = {s, 0, strlen(s)};
    memset(g, 0, sizeof *g);
    struct rec_reader *r = rec_open_fn(read_text, &t, "mem.ecsv", "ground/1", 0, e);
    int rc = r ? ground_read(r, o, g, e) : -1;
    if (!rc) rc = ground_finish(g, o, e);
    if (r) rec_close(r);
    free(s);
    return rc;
}

static const struct ground_opts all = {NULL, 0, 0, 0, 0xf, 0};

/* IEC 61672-1 (E.6): R_A from the standard's poles. */
static double iec_ra(double f)
{
    double f1 = 20.598997, f2 = 107.65265, f3 = 737.86223, f4 = 12194.217, f2sq = f * f;
    return f4 * f4 * f2sq * f2sq /
           ((f2sq + f1 * f1) * sqrt((f2sq + f2 * f2) * (f2sq + f3 * f3)) * (f2sq + f4 * f4));
}

/* A(f) = 20 lg R_A(f) - A_1000, with A_1000 = 20 lg R_A(1000 Hz) unrounded
 * (the standard's +2.00 dB is it rounded to 0.01 dB). */
static double iec_a(double f)
{
    return 20 * log10(iec_ra(f) / iec_ra(1000));
}

static void test_incoherent(void)
{
    struct ground g;
    struct err e;
    int rc = load("0,0,1,1000,0,0,0,ground,70\n0,0,2,1000.5,0,0,0,ground,70\n", &all, &g, &e);
    CHECK(rc == 0, "two harmonics at one receiver");
    if (rc == 0) {
        CHECK_NEAR(10 * log10(g.wp[0].E[0]), 70 + 10 * log10(2), 1e-12,
                   "two equal harmonics sum to +3.0103 dB (incoherently)");
        CHECK_NEAR(10 * log10(2), 3.0103, 5e-5, "10 lg 2 = 3.0103 dB");
    }
    ground_free(&g);
}

static void test_weighting(void)
{
    CHECK_NEAR(iec_a(100), -19.14, 0.01, "the test's A(100 Hz) = -19.14 dB (IEC table)");
    CHECK_NEAR(iec_a(1000), 0, 1e-15, "the test's A(1 kHz) = 0 dB");
    CHECK_NEAR(-20 * log10(iec_ra(1000)), 2.00, 0.005, "the standard's normaliser, +2.00 dB");
    struct ground g;
    struct err e;
    /* waypoint 0: 100 Hz at 80 dB and 1 kHz at 60 dB; waypoint 1: 90 dB and 50 dB */
    const char *rows = "0,0,1,100,5,5,0,ground,80\n0,0,10,1000,5,5,0,ground,60\n"
                       "1,2,1,100,5,5,0,ground,90\n1,2,10,1000,5,5,0,ground,50\n";
    int rc = load(rows, &all, &g, &e);
    CHECK(rc == 0, "two waypoints, harmonics at 100 Hz and 1 kHz");
    if (rc) return;
    double la[2], l[2];
    la[0] = 10 * log10(pow(10, (80 + iec_a(100)) / 10) + pow(10, (60 + iec_a(1000)) / 10));
    la[1] = 10 * log10(pow(10, (90 + iec_a(100)) / 10) + pow(10, (50 + iec_a(1000)) / 10));
    l[0] = 10 * log10(pow(10, 8) + pow(10, 6)), l[1] = 10 * log10(pow(10, 9) + pow(10, 5));
    double E[2] = {g.wp[0].E[0], g.wp[1].E[0]}, EA[2] = {g.wp[0].EA[0], g.wp[1].EA[0]}, dt[2];
    double t[2] = {g.wp[0].t_s, g.wp[1].t_s};
    metric_durations(t, 2, dt);
    CHECK_NEAR(10 * log10(EA[0]), la[0], 1e-9, "L_A,n: each harmonic weighted at its f_Hz");
    CHECK_NEAR(metric_value(MET_LAMAX, E, EA, dt, 2, 2), fmax(la[0], la[1]), 1e-9,
               "LAmax = the larger A-weighted instantaneous level");
    CHECK_NEAR(metric_value(MET_LMAX, E, EA, dt, 2, 2), fmax(l[0], l[1]), 1e-9,
               "Lmax = the larger unweighted level, harmonics summed");
    CHECK_NEAR(metric_value(MET_SEL, E, EA, dt, 2, 2),
               10 * log10(pow(10, la[0] / 10) + pow(10, la[1] / 10)), 1e-9,
               "SEL of two waypoints 2 s apart: 1 s each");
    ground_free(&g);
}

static void test_selection(void)
{
    const char *rows = "0,0,1,100,0,0,0,ground,80\n0,0,2,200,0,0,0,ground,70\n"
                       "0,0,1,100,0,0,30,roof,81\n0,0,2,200,0,0,30,roof,71\n"
                       "3,1,1,100,0,0,0,ground,60\n3,1,2,200,0,0,0,ground,50\n"
                       "3,1,1,100,0,0,30,roof,61\n3,1,2,200,0,0,30,roof,51\n";
    struct ground g;
    struct err e;
    long long h2[1] = {2};
    struct ground_opts o = {h2, 1, 1, 3, 1u << SURF_ROOF, 0};
    int rc = load(rows, &o, &g, &e);
    CHECK(rc == 0 && g.nwp == 1 && g.rx.n == 1 && g.wp[0].nh == 1,
          "--wp 3 -H 2 --surface roof keep one waypoint, harmonic and receiver");
    if (!rc) CHECK_NEAR(10 * log10(g.wp[0].E[0]), 51, 1e-12, "... and its level");
    ground_free(&g);
    o = (struct ground_opts){NULL, 0, 1, 7, 0xf, 0};
    CHECK(load(rows, &o, &g, &e) < 0 && strstr(e.msg, "--wp 7: no such waypoint"),
          "--wp of a waypoint the stream lacks");
    ground_free(&g);
}

/* A stream that must fail, with the message holding want. */
static void bad(const char *rows, const struct ground_opts *o, const char *want, const char *what)
{
    struct ground g;
    struct err e;
    int rc = load(rows, o, &g, &e);
    char name[1300];
    snprintf(name, sizeof name, "%s: '%s'", what, rc ? e.msg : "(no error)");
    CHECK(rc < 0 && strstr(e.msg, want), name);
    ground_free(&g);
}

static void test_bad(void)
{
    char want[64];
    snprintf(want, sizeof want, "mem.ecsv:%d: column 9 'spl_dB': the level is nan",
             header_lines() + 2);
    bad("0,0,1,100,0,0,0,ground,70\n0,0,1,100,1,0,0,ground,nan\n", &all, want,
        "a nan level, with its file, line and column");
    bad("", &all, "no rows: an empty stream", "an empty stream");
    bad("0,0,1,100,0,0,0,ground,70\n0,0,1,100,0,0,0,ground,70\n", &all, "a second row",
        "a row twice");
    bad("0,0,1,100,0,0,0,ground,70\n0,0,2,200,0,0,0,ground,70\n1,1,1,100,0,0,0,ground,70\n", &all,
        "waypoint 1 has no harmonic 2", "mixed harmonics: one waypoint lacks one");
    bad("0,0,1,100,0,0,0,ground,70\n0,0,1,100,1,0,0,ground,70\n1,1,1,100,0,0,0,ground,70\n", &all,
        "has no level at waypoint 1", "a receiver missing at a waypoint");
    bad("0,0,1,100,0,0,0,ground,70\n0,0.5,1,100,1,0,0,ground,70\n", &all,
        "waypoint 0 is at t = 0.5 s here", "two times for one waypoint");
    bad("0,0,1,100,0,0,0,ground,70\n0,0,1,101,1,0,0,ground,70\n", &all, "are two runs mixed",
        "two frequencies for one harmonic");
    bad("0,0,1,100,0,0,0,ground,70\n1,0,1,100,0,0,0,ground,70\n", &all, "are both at t = 0",
        "two waypoints at one time");
    bad("0,0,1,100,0,0,0,lawn,70\n", &all, "unknown surface 'lawn'", "an unknown surface");
    bad("0,0,1,0,0,0,0,ground,70\n", &all, "must be positive", "a frequency of 0 Hz");
    bad("0,0,1,100,0,0,0,ground,inf\n", &all, "column 9 'spl_dB': outside [-inf, 300]: 'inf'",
        "a level of +inf");
    long long h5[1] = {5};
    struct ground_opts o = {h5, 1, 0, 0, 0xf, 0};
    bad("0,0,1,100,0,0,0,ground,70\n", &o, "no rows left", "-H of a harmonic not in the stream");
    long long h12[2] = {1, 2};
    o = (struct ground_opts){h12, 2, 0, 0, 0xf, 0};
    bad("0,0,1,100,0,0,0,ground,70\n", &o, "-H: waypoint 0 has no harmonic 2",
        "-H of a harmonic one waypoint lacks");
}

static void test_allow_nan(void)
{
    struct ground g;
    struct err e;
    struct ground_opts o = all;
    o.allow_nan = 1;
    int rc = load("0,0,1,100,0,0,0,ground,70\n0,0,1,100,1,0,0,ground,nan\n"
                  "1,1,1,100,0,0,0,ground,70\n1,1,1,100,1,0,0,ground,70\n",
                  &o, &g, &e);
    CHECK(rc == 0 && g.nan_rows == 1 && g.nan_line == header_lines() + 2,
          "--allow-nan: the nan row is counted, with its line");
    if (!rc) {
        double E[2] = {g.wp[0].E[1], g.wp[1].E[1]}, dt[2] = {0.5, 0.5};
        CHECK(isnan(metric_value(MET_LMAX, E, E, dt, 2, 1)) &&
                  isnan(metric_value(MET_SEL, E, E, dt, 2, 1)),
              "... and its receiver's metrics are nan, not a level of zero energy");
        double F[2] = {g.wp[0].E[0], g.wp[1].E[0]};
        CHECK_NEAR(metric_value(MET_LMAX, F, F, dt, 2, 1), 70, 1e-12,
                   "... the other receiver is untouched");
    }
    ground_free(&g);
}

int main(void)
{
    test_incoherent();
    test_weighting();
    test_selection();
    test_bad();
    test_allow_nan();
    return check_done();
}
