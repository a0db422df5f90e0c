/* scene_poly: building footprints (boxes and polygons, read and checked by
 * lib/shapes) tested for the points inside them, and their extrusion into
 * walls and a flat roof (the roof by lib/shapes' ear clipping). */
#include "scene_int.h"
#include "shapes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Twice the signed area of the triangle a b c: > 0 counter-clockwise. */
static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* c on the segment a b (given orient(a, b, c) == 0). */
static int on_segment(const double *a, const double *b, const double *c)
{
    return fmin(a[0], b[0]) <= c[0] && c[0] <= fmax(a[0], b[0]) && fmin(a[1], b[1]) <= c[1] &&
           c[1] <= fmax(a[1], b[1]);
}

int poly_contains(const double (*p)[2], int n, double x, double y)
{
    const double q[2] = {x, y};
    int in = 0;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        const double *a = p[j], *b = p[i];
        if (orient(a, b, q) == 0 && on_segment(a, b, q)) return 1;
        if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
            in = !in;
    }
    return in;
}

/* The distance from q to the segment a b. */
static double segment_distance(const double *a, const double *b, const double *q)
{
    double dx = b[0] - a[0], dy = b[1] - a[1], L2 = dx * dx + dy * dy;
    double f = L2 > 0 ? ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / L2 : 0;
    f = fmin(fmax(f, 0), 1);
    return hypot(q[0] - a[0] - f * dx, q[1] - a[1] - f * dy);
}

int poly_inside(const double (*p)[2], int n, double x, double y, double tol)
{
    const double q[2] = {x, y};
    for (int i = 0; i < n; i++)
        if (segment_distance(p[i], p[(i + 1) % n], q) <= tol) return 0;
    return poly_contains(p, n, x, y);
}

void poly_extrude(const struct building *b, int bi, struct tris *tr)
{
    int n = b->nfoot, v0 = tr->nv;
    for (int i = 0; i < n; i++) {
        tris_vertex(tr, b->foot[i][0], b->foot[i][1], b->z_base);
        tris_vertex(tr, b->foot[i][0], b->foot[i][1], b->z_roof);
    }
    for (int i = 0; i < n; i++) { /* counter-clockwise footprint: outward walls */
        int j = (i + 1) % n;
        int A = v0 + 2 * i, B = v0 + 2 * j, C = B + 1, D = A + 1;
        tris_add(tr, A, B, C, SURF_FACADE, b->mat, bi);
        tris_add(tr, A, C, D, SURF_FACADE, b->mat, bi);
    }
    int(*tri)[3] = err_xrealloc(NULL, (size_t)n * sizeof *tri);
    int nt = shape_triangulate((const double(*)[2])b->foot, n, tri);
    for (int k = 0; k < nt; k++)
        tris_add(tr, v0 + 2 * tri[k][0] + 1, v0 + 2 * tri[k][1] + 1, v0 + 2 * tri[k][2] + 1,
                 SURF_ROOF, b->mat, bi);
    free(tri);
}
