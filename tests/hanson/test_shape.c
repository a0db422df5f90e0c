/* Chordwise shapes (hanson/shape.c) against closed forms and a separate
 * quadrature, and the kernel with tabulated shapes against its analytic
 * defaults. */
#include "bessel.h"
#include "check.h"
#include "kernel.h"
#include "shape.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static double cdiff(double complex a, double complex b)
{
    return cabs(a - b);
}

/* The exact piecewise-linear transform and the tables of the named shapes
 * against the closed forms of docs/physics.md §4.4; 801 edge-clustered points give an
 * O(h^2) error below 1e-6, the table's linear interpolation (dk = 0.01)
 * below dk^2/8 max|Psi''| < 1e-5. */
static void test_named(void)
{
    struct err e;
    struct hanson_shape V, L;
    CHECK(shape_build(&V, "parabolic", 'V', 60, &e) == 0, "parabolic thickness builds");
    CHECK(shape_build(&L, "uniform", 'L', 60, &e) == 0, "uniform loading builds");
    double wv = 0, wl = 0, wi = 0;
    for (double k = -55; k <= 55; k += 0.137) {
        wv = fmax(wv, cdiff(shape_psi(&V, k), hanson_psi_V(k)));
        wl = fmax(wl, cdiff(shape_psi(&L, k), hanson_psi_L(k)));
        wi = fmax(wi, fabs(cimag(shape_psi(&V, k))) + fabs(cimag(shape_psi(&L, k))));
    }
    CHECK(wv < 1e-5, "tabulated parabolic thickness = Psi_V within 1e-5, |k| <= 55");
    CHECK(wl < 1e-5, "tabulated uniform loading = Psi_L within 1e-5, |k| <= 55");
    CHECK(wi < 1e-12, "symmetric shapes have real transforms");
    CHECK(isnan(creal(shape_psi(&V, 70))), "beyond the table: NaN, not a guess");
    shape_free(&V), shape_free(&L);

    /* NACA 4-digit thickness: area / (t c) = 10 (0.2969 2/3 - 0.126/2 -
     * 0.3516/3 + 0.2843/4 - 0.1036/5) over the maximum thickness (1.0002 at
     * xi = 0.3, computed here by a fine search) */
    double mx = 0;
    for (int i = 0; i <= 100000; i++) {
        double xi = i / 100000.0;
        double t = 10 * (0.2969 * sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi +
                         0.2843 * xi * xi * xi - 0.1036 * xi * xi * xi * xi);
        mx = fmax(mx, t);
    }
    double area = 10 * (0.2969 * 2 / 3 - 0.126 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5) / mx;
    CHECK(shape_build(&V, "naca", 'V', 10, &e) == 0, "naca thickness builds");
    CHECK_NEAR(creal(shape_psi(&V, 0)), area, 2e-5, "NACA Psi_V(0) = area / (t c) = 0.6807");
    CHECK(cimag(shape_psi(&V, 3)) < 0,
          "NACA thickness, thicker forward: Im Psi(k > 0) < 0 (weight at x < 0)");
    shape_free(&V);
}

/* The flat plate's closed form J0(k/2) - i J1(k/2) against Simpson's rule in
 * the angle u (xi = (1 - cos u)/2 removes the leading-edge singularity:
 * f dxi = (1 + cos u)/pi du, x = -cos(u)/2), 4000 intervals. */
static void test_flatplate(void)
{
    double worst = 0;
    for (double k = -40; k <= 40; k += 0.731) {
        int n = 4000;
        double complex sum = 0;
        for (int i = 0; i <= n; i++) {
            double u = M_PI * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            sum += w * (1 + cos(u)) / M_PI * cexp(I * k * (-cos(u) / 2));
        }
        sum *= M_PI / n / 3;
        worst = fmax(worst, cdiff(sum, shape_flatplate_psi(k)));
    }
    CHECK(worst < 1e-10, "flat-plate loading: J0(k/2) - i J1(k/2) = quadrature within 1e-10");
    CHECK_NEAR(creal(shape_flatplate_psi(0)), 1, 1e-15, "flat plate: Psi(0) = 1");
    CHECK(cimag(shape_flatplate_psi(2)) < 0, "flat plate, loaded forward: Im Psi(k > 0) < 0");
}

/* Table files: a uniform shape given by two points equals the uniform
 * loading; bad tables name the file and line. */
static void test_files(void)
{
    char path[512];
    const char *tmp = getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/vtolnoise-shape-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    int fd = mkstemp(path);
    CHECK(fd >= 0, "temporary file");
    if (fd < 0) return;
    FILE *f = fdopen(fd, "w");
    fprintf(f, "x_c,f\n0,2\n1,2\n");
    fclose(f);
    struct err e;
    struct hanson_shape L;
    CHECK(shape_build(&L, path, 'L', 20, &e) == 0, "a table file builds");
    double w = 0;
    for (double k = -19; k <= 19; k += 0.3)
        w = fmax(w, cdiff(shape_psi(&L, k), hanson_psi_L(k)));
    CHECK(w < 1e-5, "a constant table (any scale) = the uniform loading within 1e-5");
    shape_free(&L);
    f = fopen(path, "w");
    fprintf(f, "x_c,f\n0,1\n0.5,1\n0.4,1\n");
    fclose(f);
    int st = shape_build(&L, path, 'L', 20, &e);
    CHECK(st == -1 && strstr(e.msg, ":4: x_c must increase"), "x_c out of order: file:line");
    f = fopen(path, "w");
    fprintf(f, "x_c,g\n0,1\n1,1\n");
    fclose(f);
    st = shape_build(&L, path, 'L', 20, &e);
    CHECK(st == -1 && strstr(e.msg, "f"), "a table without f: an error");
    f = fopen(path, "w");
    fprintf(f, "x_c,f\n0,0\n1,0\n");
    fclose(f);
    st = shape_build(&L, path, 'L', 20, &e);
    CHECK(st == -1 && strstr(e.msg, "zero everywhere"), "an all-zero shape: an error");
    unlink(path);
}

/* The kernel with the tabulated parabolic and uniform shapes equals its
 * analytic path within 1e-4 dB (the tables' 1e-5), on a noncompact blade at
 * incidence with a 1P harmonic. */
static void test_kernel_with_tables(void)
{
    struct err e;
    struct hanson_shape V, L;
    shape_build(&V, "parabolic", 'V', 80, &e);
    shape_build(&L, "uniform", 'L', 80, &e);
    static double complex fx[12][2], fp[12][2];
    struct hanson_station st[12];
    for (int s = 0; s < 12; s++) {
        double z = 0.2 + 0.8 * (s + 0.5) / 12;
        fx[s][0] = 300 * z * z, fp[s][0] = 30 * z;
        fx[s][1] = 60 * z * (0.6 - 0.8 * I), fp[s][1] = 6 * z * (0.3 + 0.4 * I);
        st[s] = (struct hanson_station){z, 0.8 / 12, 0.12 * (1.2 - z), 0.12, fx[s], fp[s]};
    }
    struct hanson_rotor r = {.B = 3,
                             .R_m = 0.75,
                             .omega_radps = 240,
                             .c0_mps = 340,
                             .rho0_kgpm3 = 1.225,
                             .M = 0.12,
                             .cos_alpha = -0.5,
                             .K = 1,
                             .n = 12,
                             .st = st};
    struct hanson_rotor rt = r;
    rt.thickness = &V, rt.loading = &L;
    double worst = 0;
    for (int q = 0; q < 8; q++) {
        struct hanson_observer o = {40, cos(0.3 + 0.35 * q), cos(0.2 + 0.33 * q), -2 + 0.7 * q};
        for (int m = 1; m <= 4; m++) {
            double complex a1, a2, b1, b2;
            hanson_harmonic(&r, &o, m, &a1, &a2);
            hanson_harmonic(&rt, &o, m, &b1, &b2);
            worst = fmax(worst, fabs(20 * log10(cabs(a1 + a2) / cabs(b1 + b2))));
        }
    }
    CHECK(worst < 1e-4, "kernel with tabulated default shapes = analytic within 1e-4 dB");
    shape_free(&V), shape_free(&L);
}

int main(void)
{
    bessel_init();
    test_named();
    test_flatplate();
    test_files();
    test_kernel_with_tables();
    return check_done();
}
