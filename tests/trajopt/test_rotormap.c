/* Unit tests of trajopt/rotormap (the C2 tensor-product cubic B-spline of a
 * rotor map) and trajopt/mapfile (its reader): the grid values and a cubic
 * reproduced exactly (not-a-knot ends), a smooth function to O(h^4),
 * gradient and Hessian against central differences of the value, smoothness
 * through u = 0 and across knots and the grid's edges, and a map read from a
 * file in scrambled order equal to the one fitted in memory. */
#include "check.h"
#include "mapfile.h"
#include "rotormap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef double (*fn3)(const double x[3]);

/* Fits f on the grid ax (mirrored in u if mirror) as field 0, with 2 f as
 * field 1 (the fields must not mix). */
static int fit(struct rotormap *m, const struct rotormap_axis ax[3], int mirror, fn3 f)
{
    size_t n = (size_t)ax[0].n * ax[1].n * ax[2].n;
    double *v = malloc(sizeof(double) * 2 * n);
    for (int i = 0; i < ax[0].n; i++)
        for (int j = 0; j < ax[1].n; j++)
            for (int k = 0; k < ax[2].n; k++) {
                double x[3] = {ax[0].lo + i * ax[0].h, ax[1].lo + j * ax[1].h,
                               ax[2].lo + k * ax[2].h};
                size_t c = ((size_t)i * ax[1].n + j) * ax[2].n + k;
                v[c] = f(x);
                v[n + c] = 2 * f(x);
            }
    struct err e;
    int rc = rotormap_fit(m, ax, mirror, 2, v, &e);
    if (rc) printf("# %s\n", e.msg);
    free(v);
    return rc;
}

static double value(const struct rotormap *m, int f, double u, double w, double ct)
{
    double x[3] = {u, w, ct}, v;
    rotormap_eval(m, f, x, &v, NULL, NULL);
    return v;
}

/* A pseudo-random number in [0, 1) from an index (no state). */
static double hash01(unsigned k)
{
    k = (k ^ 61u) ^ (k >> 16);
    k *= 9u;
    k ^= k >> 4;
    k *= 0x27d4eb2du;
    k ^= k >> 15;
    return (k & 0xffffff) / 16777216.0;
}

/* Rough data: the grid values must be met whatever they are. */
static double rough(const double x[3])
{
    unsigned k = (unsigned)(1000 * x[0] + 37 * x[1] * 100 + 7919 * x[2] * 1000 + 100000);
    return 1000 * hash01(k) - 300;
}

/* Even in u, quadratic in u, cubic in w and ct, with cross terms: in the
 * space an even not-a-knot cubic spline reproduces. */
static double poly(const double x[3])
{
    double u = x[0], w = x[1], c = x[2];
    return (2 + 0.5 * u * u) * (1 - 0.2 * w + 0.05 * w * w + 0.01 * w * w * w) *
               (3 + c - 2 * c * c + 0.5 * c * c * c) +
           0.3 * u * u * w * c * c - 4 * w * w * w * c * c * c;
}

static void poly_grad_hess(const double x[3], double g[3], double H[3][3])
{
    double u = x[0], w = x[1], c = x[2];
    double A = 2 + 0.5 * u * u, Au = u, Auu = 1;
    double B = 1 - 0.2 * w + 0.05 * w * w + 0.01 * w * w * w, Bw = -0.2 + 0.1 * w + 0.03 * w * w,
           Bww = 0.1 + 0.06 * w;
    double C = 3 + c - 2 * c * c + 0.5 * c * c * c, Cc = 1 - 4 * c + 1.5 * c * c, Ccc = -4 + 3 * c;
    g[0] = Au * B * C + 0.6 * u * w * c * c;
    g[1] = A * Bw * C + 0.3 * u * u * c * c - 12 * w * w * c * c * c;
    g[2] = A * B * Cc + 0.6 * u * u * w * c - 12 * w * w * w * c * c;
    H[0][0] = Auu * B * C + 0.6 * w * c * c;
    H[1][1] = A * Bww * C - 24 * w * c * c * c;
    H[2][2] = A * B * Ccc + 0.6 * u * u * w - 24 * w * w * w * c;
    H[0][1] = H[1][0] = Au * Bw * C + 0.6 * u * c * c;
    H[0][2] = H[2][0] = Au * B * Cc + 1.2 * u * w * c;
    H[1][2] = H[2][1] = A * Bw * Cc + 0.6 * u * u * c - 36 * w * w * c * c;
}

/* A full cubic in u (no mirror). */
static double cubic_u(const double x[3])
{
    return poly(x) + 0.7 * x[0] * x[0] * x[0] * x[1] - x[0] * x[2];
}

/* Smooth, not a polynomial, even in u. */
static double smooth(const double x[3])
{
    return exp(0.3 * x[1]) * cos(0.4 * x[0]) / (1 + x[2]);
}

static const struct rotormap_axis grid[3] = {{9, 0, 0.5}, {7, -2, 2.0 / 3}, {6, 0.1, 0.2}};

static void test_grid_values(void)
{
    struct rotormap m;
    CHECK(fit(&m, grid, 1, rough) == 0, "rough data fit (9 x 7 x 6, u mirrored)");
    double worst = 0;
    for (int i = 0; i < grid[0].n; i++)
        for (int j = 0; j < grid[1].n; j++)
            for (int k = 0; k < grid[2].n; k++) {
                double x[3] = {i * grid[0].h, grid[1].lo + j * grid[1].h,
                               grid[2].lo + k * grid[2].h};
                worst = fmax(worst, fabs(value(&m, 0, x[0], x[1], x[2]) - rough(x)));
                worst = fmax(worst, fabs(value(&m, 1, x[0], x[1], x[2]) - 2 * rough(x)));
            }
    char what[160];
    snprintf(what, sizeof what, "the grid values are met at every node: %.2g of O(1000)", worst);
    CHECK(worst < 1e-9, what);
    rotormap_free(&m);
}

static void test_polynomial(void)
{
    struct rotormap m, c;
    CHECK(fit(&m, grid, 1, poly) == 0 && fit(&c, grid, 0, cubic_u) == 0, "polynomials fit");
    double wv = 0, wg = 0, wh = 0, wc = 0;
    for (int s = 0; s < 400; s++) {
        /* inside and up to 1.5 steps beyond the grid on every side */
        double x[3] = {-5 + 10 * hash01(3 * s), -3.5 + 7 * hash01(3 * s + 1),
                       -0.2 + 1.6 * hash01(3 * s + 2)};
        double v, g[3], H[3][3], pg[3], pH[3][3];
        rotormap_eval(&m, 0, x, &v, g, H);
        poly_grad_hess(x, pg, pH);
        double scale = 1 + fabs(poly(x));
        wv = fmax(wv, fabs(v - poly(x)) / scale);
        for (int a = 0; a < 3; a++) {
            wg = fmax(wg, fabs(g[a] - pg[a]) / scale);
            for (int b = 0; b < 3; b++)
                wh = fmax(wh, fabs(H[a][b] - pH[a][b]) / scale);
        }
        double y[3] = {0.25 + 4 * hash01(7 * s), x[1], x[2]}; /* u >= 0 for the unmirrored */
        wc = fmax(wc, fabs(value(&c, 0, y[0], y[1], y[2]) - cubic_u(y)) / (1 + fabs(cubic_u(y))));
    }
    char what[200];
    snprintf(what, sizeof what,
             "an even quadratic in u, cubic in w and ct is reproduced exactly, inside and "
             "beyond the grid: value %.2g, gradient %.2g, Hessian %.2g (relative)",
             wv, wg, wh);
    CHECK(wv < 1e-12 && wg < 1e-11 && wh < 1e-10, what);
    snprintf(what, sizeof what, "unmirrored: a cubic in u is reproduced exactly (%.2g)", wc);
    CHECK(wc < 1e-12, what);
    rotormap_free(&m);
    rotormap_free(&c);
}

/* Largest error of the fit of smooth() on n_u x n_w x n_ct nodes over the
 * box u in [0, 4], w in [-2, 2], ct in [0, 1], at fixed off-grid points. */
static double smooth_error(int n)
{
    struct rotormap_axis ax[3] = {
        {n, 0, 4.0 / (n - 1)}, {n, -2, 4.0 / (n - 1)}, {n, 0, 1.0 / (n - 1)}};
    struct rotormap m;
    if (fit(&m, ax, 1, smooth)) return INFINITY;
    double worst = 0;
    for (int s = 0; s < 500; s++) {
        double x[3] = {-4 + 8 * hash01(5 * s), -2 + 4 * hash01(5 * s + 1), hash01(5 * s + 2)};
        worst = fmax(worst, fabs(value(&m, 0, x[0], x[1], x[2]) - smooth(x)));
    }
    rotormap_free(&m);
    return worst;
}

static void test_convergence(void)
{
    double e1 = smooth_error(11), e2 = smooth_error(21), e3 = smooth_error(41);
    char what[200];
    snprintf(what, sizeof what,
             "exp(0.3 w) cos(0.4 u)/(1 + ct): errors %.3g, %.3g, %.3g at h, h/2, h/4: "
             "ratios %.1f, %.1f (O(h^4): 16)",
             e1, e2, e3, e1 / e2, e2 / e3);
    CHECK(e1 / e2 > 13 && e2 / e3 > 13 && e3 < 1e-6, what);
}

static void test_derivatives(void)
{
    struct rotormap m;
    CHECK(fit(&m, grid, 1, rough) == 0, "rough data fit for the derivative check");
    double wg = 0, wh = 0;
    for (int s = 0; s < 300; s++) {
        double x[3] = {-5 + 10 * hash01(11 * s), -3 + 6 * hash01(11 * s + 1),
                       0 + 1.2 * hash01(11 * s + 2)};
        double v, g[3], H[3][3], scale = 1000;
        rotormap_eval(&m, 0, x, &v, g, H);
        for (int a = 0; a < 3; a++) {
            double d = 1e-5 * grid[a].h, xp[3], xm[3], vp, vm, gp[3], gm[3];
            memcpy(xp, x, sizeof xp), memcpy(xm, x, sizeof xm);
            xp[a] += d, xm[a] -= d;
            rotormap_eval(&m, 0, xp, &vp, gp, NULL);
            rotormap_eval(&m, 0, xm, &vm, gm, NULL);
            wg = fmax(wg, fabs((vp - vm) / (2 * d) - g[a]) * grid[a].h / scale);
            for (int b = 0; b < 3; b++)
                wh = fmax(wh, fabs((gp[b] - gm[b]) / (2 * d) - H[b][a]) * grid[a].h * grid[b].h /
                                  scale);
        }
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                wh = fmax(wh, fabs(H[a][b] - H[b][a]));
    }
    char what[200];
    snprintf(what, sizeof what,
             "gradient and Hessian against central differences (steps 1e-5 h), in grid units "
             "of the data's scale: %.2g, %.2g",
             wg, wh);
    CHECK(wg < 1e-7 && wh < 1e-6, what);
    rotormap_free(&m);
}

/* Value, gradient and Hessian on both sides of x + eps e_a, against each
 * other: the largest jump in grid units of the data's scale. */
static double jump(const struct rotormap *m, const double x[3], int a, double eps)
{
    double xp[3], xm[3], vp, vm, gp[3], gm[3], Hp[3][3], Hm[3][3];
    memcpy(xp, x, sizeof xp), memcpy(xm, x, sizeof xm);
    xp[a] += eps, xm[a] -= eps;
    rotormap_eval(m, 0, xp, &vp, gp, Hp);
    rotormap_eval(m, 0, xm, &vm, gm, Hm);
    double j = fabs(vp - vm);
    for (int b = 0; b < 3; b++) {
        j = fmax(j, fabs(gp[b] - gm[b]) * grid[b].h);
        for (int c = 0; c < 3; c++)
            j = fmax(j, fabs(Hp[b][c] - Hm[b][c]) * grid[b].h * grid[c].h);
    }
    return j / 1000;
}

static void test_continuity(void)
{
    struct rotormap m, half;
    struct rotormap_axis hg[3] = {{8, 0.25, 0.5}, grid[1], grid[2]};
    CHECK(fit(&m, grid, 1, rough) == 0 && fit(&half, hg, 1, rough) == 0,
          "fits with u from 0 and from h/2");
    double eps = 1e-9, wu = 0, wk = 0, wb = 0, g0 = 0, even = 0;
    for (int s = 0; s < 50; s++) {
        double w = -1.9 + 3.8 * hash01(13 * s), c = 0.15 + 0.9 * hash01(13 * s + 1);
        double x[3] = {0, w, c}, v, g[3], gh[3];
        wu = fmax(wu, fmax(jump(&m, x, 0, eps), jump(&half, x, 0, eps)));
        rotormap_eval(&m, 0, x, &v, g, NULL);
        rotormap_eval(&half, 0, x, &v, gh, NULL);
        g0 = fmax(g0, fmax(fabs(g[0]), fabs(gh[0])) * grid[0].h / 1000);
        double u = 4 * hash01(13 * s + 2);
        even = fmax(even, fabs(value(&m, 0, u, w, c) - value(&m, 0, -u, w, c)) / 1000);
        /* interior knots of each axis */
        for (int a = 0; a < 3; a++) {
            double y[3] = {1.3, w, c};
            int j = 1 + s % (grid[a].n - 2);
            y[a] = grid[a].lo + j * grid[a].h;
            wk = fmax(wk, jump(&m, y, a, eps));
            /* the grid's edges, where the end cubics are continued */
            y[a] = grid[a].lo + (s % 2 ? grid[a].n - 1 : 0) * grid[a].h;
            if (a == 0) y[a] = s % 2 ? 4 : -4;
            wb = fmax(wb, jump(&m, y, a, eps));
        }
    }
    char what[240];
    snprintf(what, sizeof what,
             "C2 through u = 0 (u from 0 and from h/2): jumps %.2g, du %.2g there, even in u "
             "to %.2g",
             wu, g0, even);
    CHECK(wu < 1e-6 && g0 < 1e-12 && even < 1e-12, what);
    snprintf(what, sizeof what,
             "C2 across interior knots (%.2g) and the grid's edges (%.2g), steps of 1e-9", wk, wb);
    CHECK(wk < 1e-6 && wb < 1e-6, what);
    rotormap_free(&m);
    rotormap_free(&half);
}

static void test_fit_errors(void)
{
    struct rotormap m;
    struct rotormap_axis off[3] = {{9, 0.1, 0.5}, grid[1], grid[2]};
    struct rotormap_axis few[3] = {grid[0], {3, 0, 1}, grid[2]};
    double v[9 * 7 * 6] = {0};
    struct err e;
    CHECK(rotormap_fit(&m, off, 1, 1, v, &e) < 0 && strstr(e.msg, "cannot be mirrored"),
          "a u axis from neither 0 nor h/2 is refused");
    CHECK(rotormap_fit(&m, few, 0, 1, v, &e) < 0 && strstr(e.msg, "at least 4"),
          "an axis of 3 values is refused");
    CHECK(rotormap_fit(&m, grid, 0, 0, v, &e) < 0, "no fields is refused");
    double x[3] = {NAN, 0, 0.3}, val, g[3];
    fit(&m, grid, 1, poly);
    rotormap_eval(&m, 0, x, &val, g, NULL);
    CHECK(isnan(val) && isnan(g[0]), "a NaN argument gives NaN");
    int axis;
    double y[3] = {4.5, 0, 0.5};
    CHECK(fabs(rotormap_outside(&m, y, &axis) - 1) < 1e-12 && axis == 0,
          "rotormap_outside: u = 4.5 is one step (0.5) beyond the grid's u = 4");
    rotormap_free(&m);
}

/* A rotormap/1 file of poly() as power and 2 poly() - 50 as collective, rows in
 * a scrambled order, read back and compared with the fit in memory. */
static void test_file(void)
{
    /* thrust coefficients up to 0.85: the schema's range of ct is [-1, 1] */
    static const struct rotormap_axis fgrid[3] = {{9, 0, 0.5}, {7, -2, 2.0 / 3}, {6, 0.1, 0.15}};
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char path[512];
    snprintf(path, sizeof path, "%s/trajopt_map_%d.ecsv", dir, (int)getpid());
    FILE *f = fopen(path, "w");
    if (!f) {
        CHECK(0, "a scratch map file is written");
        return;
    }
    fprintf(f, "u_mps,w_mps,ct,V_mps,alpha_disk_deg,rho_kgpm3,c_mps,blades,R_m,omega_radps,"
               "thrust_N,power_W,torque_Nm,cp,collective_deg\n");
    int n = fgrid[0].n * fgrid[1].n * fgrid[2].n;
    for (int s = 0; s < n; s++) {
        int c = (s * 101) % n; /* 101 is prime to 378: a permutation */
        int i = c / (fgrid[1].n * fgrid[2].n), j = c / fgrid[2].n % fgrid[1].n, k = c % fgrid[2].n;
        double x[3] = {i * fgrid[0].h, fgrid[1].lo + j * fgrid[1].h, fgrid[2].lo + k * fgrid[2].h};
        fprintf(f, "%.17g,%.17g,%.17g,0,0,1.2,340,3,1.92,70,0,%.17g,0,0,%.17g\n", x[0], x[1], x[2],
                poly(x), 2 * poly(x) - 50);
    }
    fclose(f);
    struct mapfile_expect want = {.blades = 3, .R_m = 1.92, .omega_radps = 70, .rho_kgpm3 = 1.2};
    struct rotormap m, ref;
    struct err e;
    int rc = mapfile_load(path, &want, &m, &e);
    if (rc) printf("# %s\n", e.msg);
    CHECK(rc == 0, "a plain-CSV rotormap/1 file in scrambled order loads");
    fit(&ref, fgrid, 1, poly);
    double worst = 0;
    for (int s = 0; !rc && s < 100; s++) {
        double x[3] = {-4 + 8 * hash01(17 * s), -2 + 4 * hash01(17 * s + 1),
                       0.1 + 0.75 * hash01(17 * s + 2)};
        worst = fmax(
            worst, fabs(value(&m, MAP_POWER, x[0], x[1], x[2]) - value(&ref, 0, x[0], x[1], x[2])));
        worst = fmax(worst, fabs(value(&m, MAP_COLLECTIVE, x[0], x[1], x[2]) + 50 -
                                 value(&ref, 1, x[0], x[1], x[2])));
    }
    char what[160];
    snprintf(what, sizeof what, "the file's map equals the one fitted in memory (%.2g)", worst);
    CHECK(!rc && worst < 1e-9, what);
    if (!rc) rotormap_free(&m);
    want.rho_kgpm3 = 1.21;
    CHECK(mapfile_load(path, &want, &m, &e) < 0 && strstr(e.msg, ":2: rho_kgpm3 1.2 is not"),
          "a map of other air is refused at its first row (line 2)");
    remove(path);
    rotormap_free(&ref);
}

int main(void)
{
    test_grid_values();
    test_polynomial();
    test_convergence();
    test_derivatives();
    test_continuity();
    test_fit_errors();
    test_file();
    return check_done();
}
