/* Sections cut from meshes: analytic outlines, round trips through the
 * blade generator's loft (docs/physics.md §3.8), copies of one mesh in every STL
 * form, a hole in the mesh, cuts that miss, and the quad1 blade. */
#include "check.h"
#include "loft.h"
#include "naca.h"
#include "rec.h"
#include "section.h"
#include "stl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEG (M_PI / 180)
/* the parts of a table interval, as bemt-genblade cuts them by default */
enum { NP = 201, MAXST = 32, SUB = 4 };

static char scratch[4][512];

static const char *tmp_path(int i, const char *ext)
{
    const char *dir = getenv("TMPDIR");
    snprintf(scratch[i], sizeof scratch[i], "%s/test_section.%ld.%d.%s", dir && *dir ? dir : "/tmp",
             (long)getpid(), i, ext);
    return scratch[i];
}

/* Distance from (x, y) to a fine NACA 0012 outline. */
static double off_outline(double x, double y)
{
    enum { NF = 8001 };
    static double fx[NF], fy[NF];
    struct err e;
    if (fx[0] == 0) naca4_coords("0012", NF, fx, fy, &e);
    double best = HUGE_VAL;
    for (int i = 0; i + 1 < NF; i++) {
        double dx = fx[i + 1] - fx[i], dy = fy[i + 1] - fy[i], l2 = dx * dx + dy * dy;
        double u = l2 > 0 ? ((x - fx[i]) * dx + (y - fy[i]) * dy) / l2 : 0;
        u = fmin(fmax(u, 0), 1);
        best = fmin(best, hypot(x - fx[i] - u * dx, y - fy[i] - u * dy));
    }
    return best;
}

/* --- an outline measured directly: exact TE, LE, chord and twist --- */

static void measure_outlines(void)
{
    struct err e;
    static struct section s;
    double x[NP], y[NP], tz[NP][2];
    struct loft_station st = {1.0, 0.2, 12 * DEG, x, y};
    naca4_coords("0012", NP, x, y, &e);
    for (int i = 0; i < NP - 1; i++)
        loft_place(&st, x[i], y[i], tz[i]);
    CHECK(section_measure((const double(*)[2])tz, NP - 1, 0, &s, &e) == 0, "0012 outline measured");
    CHECK_NEAR(s.chord_m, 0.2, 1e-12, "0012: chord, the LE a vertex");
    CHECK_NEAR(s.twist_deg, 12, 1e-9, "0012: twist");
    CHECK_NEAR(s.tc, 0.12, 2e-4, "0012: t/c");
    CHECK(s.n == 201 && s.x[0] == 1 && s.y[0] == 0 && s.x[200] == 1 && s.x[100] == 0,
          "0012: 201 points, TE first and last, LE in the middle");
    double area = 0, err_shape = 0;
    for (int i = 0; i + 1 < s.n; i++)
        area += s.x[i] * s.y[i + 1] - s.x[i + 1] * s.y[i];
    for (int i = 0; i < s.n; i++)
        err_shape = fmax(err_shape, off_outline(s.x[i], s.y[i]));
    CHECK(area > 0 && s.y[50] > 0 && s.y[150] < 0, "0012: counter-clockwise, upper side first");
    char what[128];
    snprintf(what, sizeof what, "0012: resampled points on the analytic outline (%.2g)", err_shape);
    CHECK(err_shape < 1e-4, what);
    /* 10 t times the integral of the closed-TE half thickness / 5t */
    CHECK_NEAR(s.area_m2, 0.680883 * 0.12 * 0.2 * 0.2, 1e-3 * 0.680883 * 0.12 * 0.2 * 0.2,
               "0012: area 0.6809 t c^2");

    /* cambered: the farthest point from the TE lies off the NACA chord
     * line, 0.18 deg up and 3e-4 c ahead (with 1481 points: 0.1769 deg,
     * 1 + 3.05e-4): the offset the round trips below carry */
    naca4_coords("4412", NP, x, y, &e);
    st.twist_rad = 0;
    for (int i = 0; i < NP - 1; i++)
        loft_place(&st, x[i], y[i], tz[i]);
    CHECK(section_measure((const double(*)[2])tz, NP - 1, 0, &s, &e) == 0, "4412 outline measured");
    CHECK_NEAR(s.twist_deg, 0.177, 0.01, "4412: the LE's offset from the chord line, in twist");
    CHECK_NEAR(s.chord_m / 0.2, 1 + 3.05e-4, 2e-6, "4412: ... and in chord");

    /* blunt TE: the open-TE NACA 0012 (Abbott's -0.1015), base from the
     * lower to the upper corner; TE = the base's midpoint */
    int n = 0, half = (NP - 1) / 2;
    for (int i = 0; i <= half; i++) {
        double xc = 0.5 * (1 + cos(M_PI * i / half));
        double th = 0.6 * (0.2969 * sqrt(xc) - 0.1260 * xc - 0.3516 * xc * xc +
                           0.2843 * xc * xc * xc - 0.1015 * xc * xc * xc * xc);
        x[n] = xc, y[n] = th, n++;
    }
    for (int i = half - 1; i >= 0; i--)
        x[n] = x[i], y[n] = -y[i], n++;
    st.twist_rad = -7 * DEG;
    for (int i = 0; i < n; i++)
        loft_place(&st, x[i], y[i], tz[i]);
    CHECK(section_measure((const double(*)[2])tz, n, 151, &s, &e) == 0, "blunt outline measured");
    CHECK_NEAR(s.chord_m, 0.2, 1e-12, "blunt TE: chord from the base's midpoint");
    CHECK_NEAR(s.twist_deg, -7, 1e-6, "blunt TE: twist from the base's midpoint");
    CHECK(s.n == 151, "151 points asked, 151 given");
    CHECK(section_measure((const double(*)[2])tz, n, 150, &s, &e) < 0, "even point count refused");
}

/* --- lofted blades --- */

struct blade {
    int n;
    double r[MAXST], chord[MAXST], twist_deg[MAXST];
    double xy[MAXST][2 * NP];
    struct loft_station st[MAXST];
};

static void blade_add(struct blade *b, double r, double chord, double twist_deg, const char *foil)
{
    struct err e;
    int k = b->n++;
    b->r[k] = r, b->chord[k] = chord, b->twist_deg[k] = twist_deg;
    naca4_coords(foil, NP, b->xy[k], b->xy[k] + NP, &e);
    b->st[k] = (struct loft_station){r, chord, twist_deg * DEG, b->xy[k], b->xy[k] + NP};
}

/* The table's chord and twist at r, linear between rows. */
static void interp(const struct blade *b, double r, double *chord, double *twist)
{
    int k = 0;
    while (k + 2 < b->n && r > b->r[k + 1])
        k++;
    double f = (r - b->r[k]) / (b->r[k + 1] - b->r[k]);
    *chord = b->chord[k] + f * (b->chord[k + 1] - b->chord[k]);
    *twist = b->twist_deg[k] + f * (b->twist_deg[k + 1] - b->twist_deg[k]);
}

static int cmp(const void *a, const void *b)
{
    long long x = *(const long long *)a, y = *(const long long *)b;
    return x < y ? -1 : x > y;
}

/* Every directed edge once and its reverse once: closed, consistently wound. */
static int closed_manifold(const struct stl_mesh *m)
{
    int ne = 3 * m->nt, ok = 1;
    long long *fw = malloc((size_t)ne * sizeof *fw), *bw = malloc((size_t)ne * sizeof *bw);
    for (int t = 0; t < m->nt; t++)
        for (int k = 0; k < 3; k++) {
            long long a = m->t[t][k], b = m->t[t][(k + 1) % 3];
            fw[3 * t + k] = a * m->nv + b;
            bw[3 * t + k] = b * m->nv + a;
        }
    qsort(fw, (size_t)ne, sizeof *fw, cmp);
    qsort(bw, (size_t)ne, sizeof *bw, cmp);
    for (int i = 0; i < ne && ok; i++)
        ok = fw[i] == bw[i] && (i == 0 || fw[i] != fw[i - 1]);
    free(fw);
    free(bw);
    return ok;
}

/* Slices m at r and checks the table's chord and twist; returns the
 * errors through *dc (relative) and *dt (degrees). */
static int slice_check(const struct stl_mesh *m, const struct blade *b, double r, double tol_c,
                       double tol_t, double *dc, double *dt, double *tc)
{
    static struct section s;
    struct err e;
    double chord, twist;
    interp(b, r, &chord, &twist);
    if (section_cut(m, r, 0, &s, &e)) {
        printf("# r = %g: %s\n", r, e.msg);
        return 0;
    }
    if (getenv("SECTION_DEBUG"))
        printf("# r %.6f chord %.6f (%.6f) twist %.4f (%.4f) tc %.5f\n", r, s.chord_m, chord,
               s.twist_deg, twist, s.tc);
    *dc = fmax(*dc, fabs(s.chord_m / chord - 1));
    *dt = fmax(*dt, fabs(s.twist_deg - twist));
    if (tc) *tc = fmax(*tc, fabs(s.tc / 0.12 - 1));
    return fabs(s.chord_m / chord - 1) <= tol_c && fabs(s.twist_deg - twist) <= tol_t;
}

static void round_trip(void)
{
    static struct blade b;
    struct stl_mesh m;
    struct err e;
    /* R = 1 m, chord 0.12 -> 0.06 m, twist 20 -> 4 deg, 4412 */
    for (int k = 0; k < 9; k++) {
        double r = 0.2 + 0.1 * k;
        blade_add(&b, r, 0.12 - 0.06 * (r - 0.2) / 0.8, 20 - 16 * (r - 0.2) / 0.8, "4412");
    }
    CHECK(loft_blade(b.st, b.n, NP, SUB, &m, &e) == 0, "analytic blade lofted");
    CHECK(closed_manifold(&m), "the loft is a closed, consistently wound manifold");
    CHECK(stl_signed_volume(&m) > 0, "its normals point outwards (positive volume)");
    double dc = 0, dt = 0, dtc = 0;
    int ok = 1;
    for (int k = 0; k < b.n; k++) /* the root and tip are cut just inside */
        ok &= slice_check(&m, &b, b.r[k], 1e-3, 0.3, &dc, &dt, &dtc);
    char what[160];
    snprintf(what, sizeof what,
             "at the table radii: chord within %.2g rel., twist within "
             "%.3f deg, t/c within %.2g rel.",
             dc, dt, dtc);
    CHECK(ok, what);
    CHECK(dtc < 0.03, "t/c within 3 % of 0.12");
    static struct section s;
    CHECK(section_cut(&m, 0.2 * (1 - 2e-6), 0, &s, &e) < 0 && strstr(e.msg, "misses"),
          "just inside the root the cut misses");
    CHECK(section_cut(&m, 1.05, 0, &s, &e) < 0 && strstr(e.msg, "r = 1.05 m") &&
              strstr(e.msg, "misses"),
          "beyond the tip: an error naming r");
    CHECK(section_cut(&m, 0.1, 0, &s, &e) < 0 && strstr(e.msg, "r = 0.1 m"),
          "inside the root: an error naming r");
    printf("# %s\n", e.msg);
    stl_free(&m);
}

/* --- one mesh in every STL form gives one section --- */

static int same_section(const struct section *a, const struct section *b, double tol)
{
    if (a->n != b->n || fabs(a->chord_m - b->chord_m) > tol * a->chord_m ||
        fabs(a->twist_deg - b->twist_deg) > tol * 1e3 || fabs(a->tc - b->tc) > tol ||
        fabs(a->area_m2 - b->area_m2) > tol * a->area_m2)
        return 0;
    for (int i = 0; i < a->n; i++)
        if (fabs(a->x[i] - b->x[i]) > tol || fabs(a->y[i] - b->y[i]) > tol) return 0;
    return 1;
}

static void write_mm_ascii(const char *path, const struct stl_mesh *m)
{
    FILE *fp = fopen(path, "w");
    fprintf(fp, "solid mm\n");
    for (int t = 0; t < m->nt; t++) {
        fprintf(fp, "facet normal 0 0 0\nouter loop\n");
        for (int k = 0; k < 3; k++) {
            const double *v = m->v[m->t[t][k]];
            /* the float the binary copy holds, in mm */
            fprintf(fp, "vertex %.9g %.9g %.9g\n", 1e3 * (float)v[0], 1e3 * (float)v[1],
                    1e3 * (float)v[2]);
        }
        fprintf(fp, "endloop\nendfacet\n");
    }
    fprintf(fp, "endsolid mm\n");
    fclose(fp);
}

static void copies(void)
{
    static struct blade b;
    static struct section s[4];
    struct stl_mesh m, c[4];
    struct err e;
    blade_add(&b, 0.3, 0.1, 15, "2412");
    blade_add(&b, 0.6, 0.08, 5, "2412");
    loft_blade(b.st, b.n, NP, SUB, &m, &e);
    const char *bin = tmp_path(0, "stl"), *asc = tmp_path(1, "stl"), *sol = tmp_path(2, "stl"),
               *mm = tmp_path(3, "stl");
    CHECK(stl_write(bin, &m, 0, "two-station blade", &e) == 0 &&
              stl_write(asc, &m, 1, "two-station blade", &e) == 0 &&
              stl_write(sol, &m, 0, "solid blade: a binary header starting with solid", &e) == 0,
          "binary, ASCII and 'solid'-header copies written");
    write_mm_ascii(mm, &m);
    const char *path[4] = {bin, asc, sol, mm};
    const double scale[4] = {1, 1, 1, 1e-3};
    int ok = 1;
    for (int i = 0; i < 4; i++) {
        ok &= stl_read(path[i], scale[i], &c[i], &e) == 0;
        ok &= ok && section_cut(&c[i], 0.45, 0, &s[i], &e) == 0;
    }
    CHECK(ok, "each copy read and cut at r = 0.45 m");
    if (ok) {
        CHECK(memcmp(&s[0], &s[1], sizeof s[0]) == 0, "ASCII copy: the identical section");
        CHECK(memcmp(&s[0], &s[2], sizeof s[0]) == 0,
              "binary with a 'solid' header: the identical section");
        CHECK(same_section(&s[0], &s[3], 1e-6), "mm copy, scale 0.001: the same section to 1e-6");
    }
    for (int i = 0; i < 4; i++) {
        stl_free(&c[i]);
        remove(path[i]);
    }
    stl_free(&m);
}

/* --- a triangle removed: the open chain is joined, with a warning --- */

static void hole(void)
{
    static struct blade b;
    static struct section whole, holed;
    struct stl_mesh m;
    struct err e;
    blade_add(&b, 0.3, 0.1, 15, "4412");
    blade_add(&b, 0.6, 0.1, 5, "4412");
    loft_blade(b.st, b.n, NP, SUB, &m, &e);
    section_cut(&m, 0.45, 0, &whole, &e);
    /* remove a side triangle on the upper surface, mid-chord */
    int victim = 2 * 50;
    memmove(m.t[victim], m.t[victim + 1], (size_t)(m.nt - victim - 1) * sizeof *m.t);
    m.nt--;
    printf("# a warning is expected on stderr:\n");
    fflush(stdout);
    CHECK(section_cut(&m, 0.45, 0, &holed, &e) == 0, "a cut through a hole works (with a warning)");
    CHECK_NEAR(holed.chord_m, whole.chord_m, 1e-9, "the hole leaves the chord");
    CHECK_NEAR(holed.twist_deg, whole.twist_deg, 1e-9, "the hole leaves the twist");
    CHECK_NEAR(holed.area_m2, whole.area_m2, 1e-4 * whole.area_m2, "the hole bridged straight");
    stl_free(&m);
}

/* --- quad1: the case-study blade, from its table through an STL file --- */

static int read_quad1(struct blade *b)
{
    struct err e;
    struct rec_reader *r = rec_open_path("data/blades/quad1.blade", "blade/1", 0, &e);
    if (!r) {
        printf("# %s\n", e.msg);
        return -1;
    }
    int h[5];
    rec_bind(r, "r_m", "m", REC_FLOAT64, REC_REQUIRED, &h[0], &e);
    rec_bind(r, "chord_m", "m", REC_FLOAT64, REC_REQUIRED, &h[1], &e);
    rec_bind(r, "twist_deg", "deg", REC_FLOAT64, REC_REQUIRED, &h[2], &e);
    rec_bind(r, "airfoil", "", REC_STRING, REC_REQUIRED, &h[3], &e);
    while (rec_next(r, &e) > 0 && b->n < MAXST)
        blade_add(b, rec_num(r, h[0]), rec_num(r, h[1]), rec_num(r, h[2]), rec_str(r, h[3]));
    rec_close(r);
    return 0;
}

static void quad1_slices(const char *what, const struct stl_mesh *m, const struct blade *b)
{
    double dc = 0, dt = 0, dtc = 0;
    int ok = 1, cuts = 0;
    for (int k = 0; k + 1 < b->n; k++)
        for (int j = 1; j <= 3; j++, cuts++)
            ok &= slice_check(m, b, b->r[k] + 0.25 * j * (b->r[k + 1] - b->r[k]), 5e-3, 0.3, &dc,
                              &dt, &dtc);
    char msg[200];
    snprintf(msg, sizeof msg,
             "%s: %d cuts between the rows: chord within %.2g rel. (0.5 %%), "
             "twist within %.3f deg (0.3)",
             what, cuts, dc, dt);
    CHECK(ok, msg);
    snprintf(msg, sizeof msg, "%s: t/c within %.2g of 0.12 (3 %%)", what, dtc);
    CHECK(dtc < 0.03, msg);
}

static void quad1(void)
{
    static struct blade b;
    struct stl_mesh m, f;
    struct err e;
    if (read_quad1(&b) || b.n < 2) {
        CHECK(0, "data/blades/quad1.blade read");
        return;
    }
    CHECK(b.n >= 15 && b.r[0] == 0.25 && b.r[b.n - 1] == 1.92, "quad1: hub to tip, ~20 rows");
    loft_blade(b.st, b.n, NP, SUB, &m, &e);
    const char *path = tmp_path(0, "stl");
    CHECK(stl_write(path, &m, 0, "quad1", &e) == 0 && stl_read(path, 1, &f, &e) == 0,
          "quad1 through a binary STL");
    remove(path);
    quad1_slices("quad1 (lofted here)", &f, &b);
    stl_free(&f);
    stl_free(&m);
    /* the file `make` generates with bemt-genblade, when it is there */
    if (stl_read("data/blades/quad1.stl", 1, &f, &e) == 0) {
        quad1_slices("data/blades/quad1.stl", &f, &b);
        stl_free(&f);
    } else {
        printf("# data/blades/quad1.stl not built: %s\n", e.msg);
    }
}

int main(void)
{
    measure_outlines();
    round_trip();
    copies();
    hole();
    quad1();
    return check_done();
}
