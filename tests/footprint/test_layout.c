/* test_layout: lattice detection and the nearest-neighbour raster.
 *
 * A lattice's cells are its nodes, exactly.  A scattered layout is a raster
 * of cells a third of the receivers' spacing: a receiver's area is then its
 * Voronoi cell's to about a cell's width along its border.  Checked: every
 * cell against a search of all receivers (brute force), and for a jittered
 * square lattice of 10 m the mean area of the interior receivers, 100 m2
 * (the lattice's) within 2 %. */
#include "check.h"
#include "layout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_lattice(void)
{
    struct rxset rx;
    memset(&rx, 0, sizeof rx);
    /* 30 x 20 nodes, 5 x 4 m, with a hole of 6 x 5 nodes (a building) */
    for (int j = 0; j < 20; j++)
        for (int i = 0; i < 30; i++)
            if (!(i >= 10 && i < 16 && j >= 5 && j < 10))
                rxset_add(&rx, -100 + 5.0 * i, 40 + 4.0 * j, 0, SURF_GROUND, 0);
    /* a roof receiver on a node that has a ground receiver too */
    int roof = rxset_add(&rx, -100 + 5.0 * 3, 40 + 4.0 * 2, 25, SURF_ROOF, 0);
    int under = rxset_find(&rx, -85, 48, 0);
    unsigned char *use = malloc((size_t)rx.n);
    memset(use, 1, (size_t)rx.n);
    struct layout_opts o = {0, NULL};
    struct layout L;
    struct err e;
    CHECK(layout_build(&rx, use, &o, &L, &e) == 0, "a grid with a hole");
    CHECK(L.lattice && L.nx == 30 && L.ny == 20, "... is a 30 x 20 lattice");
    CHECK(L.dx == 5 && L.dy == 4 && L.x0 == -100 && L.y0 == 40, "... of 5 x 4 m from (-100, 40)");
    int ok = 1, empty = 0;
    for (int c = 0; c < L.nx * L.ny; c++) {
        int i = L.cell[c];
        if (i < 0) {
            empty++;
            continue;
        }
        ok &= rx.x[i] == L.x0 + (c % L.nx) * L.dx && rx.y[i] == L.y0 + (c / L.nx) * L.dy;
    }
    CHECK(ok && empty == 30, "each receiver on its node, the 30 of the hole empty");
    CHECK(L.area[0] == 20 && L.area[roof] == 20 && L.area[under] == 0,
          "a node's area is dx dy; the roof receiver is drawn over the ground one");
    layout_free(&L);
    /* a lattice must fill a quarter of its nodes */
    struct rxset sparse;
    memset(&sparse, 0, sizeof sparse);
    for (int k = 0; k < 20; k++)
        rxset_add(&sparse, 3.0 * k, 3.0 * k, 0, SURF_GROUND, 0);
    CHECK(layout_build(&sparse, use, &o, &L, &e) == 0 && !L.lattice,
          "a diagonal line of receivers is laid out as scattered");
    layout_free(&L);
    rxset_free(&sparse);
    rxset_free(&rx);
    free(use);
}

static void test_scattered(void)
{
    struct rxset rx;
    memset(&rx, 0, sizeof rx);
    srand(7);
    for (int j = 0; j < 20; j++)
        for (int i = 0; i < 20; i++) {
            double jx = 2.0 * rand() / RAND_MAX - 1, jy = 2.0 * rand() / RAND_MAX - 1;
            rxset_add(&rx, 10.0 * i + jx, 10.0 * j + jy, 0, SURF_GROUND, 0);
        }
    unsigned char *use = malloc((size_t)rx.n);
    memset(use, 1, (size_t)rx.n);
    struct layout_opts o = {0, NULL};
    struct layout L;
    struct err e;
    CHECK(layout_build(&rx, use, &o, &L, &e) == 0 && !L.lattice,
          "a jittered lattice is laid out as scattered");
    int wrong = 0;
    for (int c = 0; c < L.nx * L.ny; c++) {
        double x = L.x0 + (c % L.nx) * L.dx, y = L.y0 + (c / L.nx) * L.dy, best = INFINITY;
        int who = -1;
        for (int i = 0; i < rx.n; i++)
            if (hypot(rx.x[i] - x, rx.y[i] - y) < best)
                best = hypot(rx.x[i] - x, rx.y[i] - y), who = i;
        wrong += L.cell[c] >= 0 && L.cell[c] != who;
    }
    CHECK(wrong == 0, "every cell goes to the receiver nearest to it (a search of all)");
    double sum = 0;
    int n = 0, own = 1;
    for (int i = 0; i < rx.n; i++) {
        long ci = lround((rx.x[i] - L.x0) / L.dx), cj = lround((rx.y[i] - L.y0) / L.dy);
        own &= L.cell[cj * L.nx + ci] == i;
        if (rx.x[i] < 25 || rx.x[i] > 165 || rx.y[i] < 25 || rx.y[i] > 165) continue;
        sum += L.area[i];
        n++;
    }
    CHECK(own, "the cell under each receiver is its own");
    char what[160];
    snprintf(what, sizeof what, "interior Voronoi areas: mean %.2f m2 (100)", sum / n);
    CHECK(fabs(sum / n - 100) < 2, what);
    layout_free(&L);
    /* a given radius bounds every cell */
    o.radius = 2;
    CHECK(layout_build(&rx, use, &o, &L, &e) == 0, "--cell-radius 2");
    double most = 0;
    for (int i = 0; i < rx.n; i++)
        most = fmax(most, L.area[i]);
    double r = 2 + L.dx / sqrt(2);
    CHECK(most <= M_PI * r * r, "... no cell is larger than the disc of 2 m (and a raster cell)");
    layout_free(&L);
    rxset_free(&rx);
    free(use);
}

static void test_roofs(void)
{
    /* ground receivers around a 20 x 20 m building, roof receivers on it,
     * none on a lattice */
    struct rxset rx;
    memset(&rx, 0, sizeof rx);
    srand(11);
    for (int k = 0; k < 600; k++) {
        double x = 100.0 * rand() / RAND_MAX, y = 100.0 * rand() / RAND_MAX;
        int on = x > 40 && x < 60 && y > 40 && y < 60;
        rxset_add(&rx, x, y, on ? 30 : 0, on ? SURF_ROOF : SURF_GROUND, 0);
    }
    double bx[4] = {40, 60, 60, 40}, by[4] = {40, 40, 60, 60};
    struct outline b = {4, bx, by, 30, 1};
    struct scene_outlines scene = {1, &b, 0, 0};
    unsigned char *use = malloc((size_t)rx.n);
    memset(use, 1, (size_t)rx.n);
    struct layout_opts o = {0, &scene};
    struct layout L;
    struct err e;
    CHECK(layout_build(&rx, use, &o, &L, &e) == 0, "scattered receivers on the ground and a roof");
    int right = 1;
    double roof_area = 0;
    for (int c = 0; c < L.nx * L.ny; c++) {
        int i = L.cell[c];
        double x = L.x0 + (c % L.nx) * L.dx, y = L.y0 + (c / L.nx) * L.dy;
        int in = x > 40 && x < 60 && y > 40 && y < 60;
        if (i >= 0) right &= in == (rx.surf[i] == SURF_ROOF);
    }
    for (int i = 0; i < rx.n; i++)
        roof_area += rx.surf[i] == SURF_ROOF ? L.area[i] : 0;
    CHECK(right, "with the outline, roof receivers get the cells on the roof and no others");
    CHECK_NEAR(roof_area, 400, 400 * 0.05, "... the roof's 400 m2 to a cell along its edge");
    layout_free(&L);
    rxset_free(&rx);
    free(use);
}

int main(void)
{
    test_lattice();
    test_scattered();
    test_roofs();
    return check_done();
}
