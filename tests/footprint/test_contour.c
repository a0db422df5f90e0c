/* test_contour: marching squares against closed forms.
 *
 * A radial field L = 80 - 20 lg r: the region above a level is a disc of
 * known radius R.  Marching squares puts each vertex on a cell edge by
 * linear interpolation and joins them by chords, both second-order in the
 * cell size h: the area error is O(h^2) per unit of perimeter, about 2 pi R
 * h^2 / (12 R) = 0.5 h^2 in all.  Tolerance 1.5 h^2 (three times that), and
 * halving h must cut the error about four times (between 3 and 5). */
#include "check.h"
#include "contour.h"
#include "gridout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static double radial(double x, double y)
{
    double r = hypot(x, y);
    return 80 - 20 * log10(r > 1 ? r : 1);
}

/* An annulus: a Gaussian ridge of radius 30. */
static double ridge(double x, double y)
{
    double r = hypot(x, y) - 30;
    return 50 + 30 * exp(-r * r / (2 * 8 * 8));
}

static double *sample(double (*f)(double, double), int n, double x0, double h)
{
    double *v = malloc(sizeof *v * (size_t)n * n);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            v[(size_t)j * n + i] = f(x0 + i * h, x0 + j * h);
    return v;
}

static double disc_error(double h, int *nrings, double *area_out)
{
    int n = (int)lround(100 / h) + 1;
    double *v = sample(radial, n, -50, h), R = 30.3, L = 80 - 20 * log10(R);
    struct contour_grid g = {n, n, -50, -50, h, h, v};
    struct contour_set rings;
    contour_rings(&g, L, &rings);
    *nrings = rings.n;
    *area_out = rings.n ? contour_ring_area(&rings.p[0]) : 0;
    contour_set_free(&rings);
    free(v);
    return *area_out - M_PI * R * R;
}

static void test_disc(void)
{
    int n1, n2;
    double a1, a2, e1 = disc_error(1, &n1, &a1), e2 = disc_error(0.5, &n2, &a2);
    CHECK(n1 == 1 && a1 > 0, "a disc: one ring, counter-clockwise (positive area)");
    CHECK_NEAR(a1, M_PI * 30.3 * 30.3, 1.5, "disc of R = 30.3 m on a 1 m grid: area pi R^2");
    CHECK_NEAR(a2, M_PI * 30.3 * 30.3, 1.5 * 0.25, "on a 0.5 m grid");
    char what[120];
    snprintf(what, sizeof what, "second order: errors %.3g and %.3g m2, halving h divides by %.2f",
             e1, e2, e1 / e2);
    CHECK(e1 / e2 > 3 && e1 / e2 < 5, what);
}

static void test_annulus(void)
{
    int n = 101;
    double *v = sample(ridge, n, -50, 1), L = 65;
    /* ridge >= 65 where |r - 30| <= 8 sqrt(2 ln 2) */
    double w = 8 * sqrt(2 * log(2)), want = M_PI * ((30 + w) * (30 + w) - (30 - w) * (30 - w));
    struct contour_grid g = {n, n, -50, -50, 1, 1, v};
    struct contour_set rings;
    contour_rings(&g, L, &rings);
    CHECK(rings.n == 2, "an annulus: two rings");
    if (rings.n == 2) {
        int outer = contour_ring_area(&rings.p[0]) > 0 ? 0 : 1;
        CHECK(contour_ring_area(&rings.p[outer]) > 0 && contour_ring_area(&rings.p[1 - outer]) < 0,
              "the outer ring counter-clockwise, the hole clockwise");
        int owner[2];
        contour_owners(&rings, owner);
        CHECK(owner[outer] == outer && owner[1 - outer] == outer,
              "the hole belongs to the outer ring");
        CHECK(rings.p[0].closed && rings.p[1].closed, "rings are closed");
    }
    CHECK_NEAR(contour_region_area(&g, L), want, 0.01 * want, "its area, pi (R2^2 - R1^2), to 1 %");
    contour_set_free(&rings);
    free(v);
}

/* A plateau above the level, cut by no data and the raster's edge: the
 * boundary runs on the cells' borders, so the area is the cell count. */
static void test_plateau(void)
{
    enum { NX = 12, NY = 9 };
    double v[NX * NY];
    int finite = 0;
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++) {
            int hole = i >= 3 && i <= 5 && j >= 2 && j <= 4;
            v[j * NX + i] = hole ? NAN : 60;
            finite += !hole;
        }
    struct contour_grid g = {NX, NY, 0, 0, 2.5, 2.0, v};
    struct contour_set rings;
    contour_rings(&g, 50, &rings);
    CHECK(rings.n == 2, "a plateau with a hole of no data: two rings");
    contour_set_free(&rings);
    CHECK_NEAR(contour_region_area(&g, 50), finite * 2.5 * 2.0, 1e-9,
               "... its area is the count of cells with data (cell borders at no data)");
    struct contour_set lines;
    contour_lines(&g, 50, &lines);
    CHECK(lines.n == 0, "no level line on a plateau (none drawn along no data)");
    contour_set_free(&lines);
}

static void test_saddle(void)
{
    double v[4] = {1, 0, 0, 1}; /* (0,0) and (1,1) high */
    struct contour_grid g = {2, 2, 0, 0, 1, 1, v};
    struct contour_set rings;
    contour_rings(&g, 0.5, &rings);
    CHECK(rings.n == 1, "a saddle whose mean is on the level joins the high corners: one ring");
    contour_set_free(&rings);
    contour_rings(&g, 0.6, &rings);
    CHECK(rings.n == 2, "a saddle whose mean is below the level keeps them apart: two rings");
    contour_set_free(&rings);
}

static void test_lines(void)
{
    enum { N = 11 };
    double v[N * N];
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            v[j * N + i] = 3.0 * i; /* L = 3 x */
    struct contour_grid g = {N, N, 0, 0, 1, 1, v};
    struct contour_set lines;
    contour_lines(&g, 10, &lines);
    CHECK(lines.n == 1 && !lines.p[0].closed && lines.p[0].n == N,
          "a ramp: one open line across the raster, a point a row");
    double worst = 0;
    for (int k = 0; lines.n && k < lines.p[0].n; k++)
        worst = fmax(worst, fabs(lines.p[0].x[k] - 10.0 / 3));
    CHECK_NEAR(worst, 0, 1e-12, "on a linear field the line is exact: x = 10/3");
    if (lines.n)
        CHECK(lines.p[0].y[lines.p[0].n - 1] < lines.p[0].y[0],
              "oriented with the high side on its left (downwards for L rising with x)");
    contour_set_free(&lines);
}

int main(void)
{
    test_disc();
    test_annulus();
    test_plateau();
    test_saddle();
    test_lines();
    return check_done();
}
