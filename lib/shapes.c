/* shapes: boxes and extruded polygons of a scene file.  See shapes.h. */
#include "shapes.h"

#include "kv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Twice the signed area of the triangle a b c: > 0 counter-clockwise. */
static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* The shoelace formula about the first corner (map coordinates are large:
 * about the origin the products would cancel). */
double shape_area(const double (*p)[2], int n)
{
    double s = 0;
    for (int i = 1; i + 1 < n; i++)
        s += orient(p[0], p[i], p[i + 1]);
    return s / 2;
}

/* c on the segment a b (given orient(a, b, c) == 0). */
static int on_segment(const double *a, const double *b, const double *c)
{
    return fmin(a[0], b[0]) <= c[0] && c[0] <= fmax(a[0], b[0]) && fmin(a[1], b[1]) <= c[1] &&
           c[1] <= fmax(a[1], b[1]);
}

/* Segments a b and c d share a point. */
static int segments_meet(const double *a, const double *b, const double *c, const double *d)
{
    double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return 1;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

/* No edge folds back along the one before it, and no two edges but
 * neighbours meet. */
static int check_edges(const double (*p)[2], int m, char *why, size_t whysz)
{
    for (int i = 0; i < m; i++) {
        const double *a = p[i], *b = p[(i + 1) % m], *c = p[(i + 2) % m];
        if (orient(a, b, c) == 0 &&
            (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0) {
            snprintf(why, whysz, "the footprint folds back on itself at corner %d (%g, %g)",
                     (i + 1) % m + 1, b[0], b[1]);
            return -1;
        }
        for (int j = i + 2; j < m; j++) {
            if ((j + 1) % m == i) continue; /* the edge before: they share corner i */
            if (segments_meet(a, b, p[j], p[(j + 1) % m])) {
                snprintf(why, whysz, "self-intersecting footprint: edge %d-%d meets edge %d-%d",
                         i + 1, (i + 1) % m + 1, j + 1, (j + 1) % m + 1);
                return -1;
            }
        }
    }
    return 0;
}

int shape_check(double (*p)[2], int *n, char *why, size_t whysz)
{
    if (*n >= 4 && p[*n - 1][0] == p[0][0] && p[*n - 1][1] == p[0][1]) (*n)--; /* a closed ring */
    int m = *n;
    if (m < 3) {
        snprintf(why, whysz, "a footprint needs 3 corners or more, not %d", m);
        return -1;
    }
    for (int i = 0; i < m; i++)
        for (int j = i + 1; j < m; j++)
            if (p[i][0] == p[j][0] && p[i][1] == p[j][1]) {
                snprintf(why, whysz, "corners %d and %d are the same point (%g, %g)", i + 1, j + 1,
                         p[i][0], p[i][1]);
                return -1;
            }
    if (check_edges((const double(*)[2])p, m, why, whysz)) return -1;
    double a = shape_area((const double(*)[2])p, m);
    if (!(fabs(a) > 0)) {
        snprintf(why, whysz, "the footprint has no area");
        return -1;
    }
    if (a < 0) /* counter-clockwise from here on */
        for (int i = 0; i < m / 2; i++) {
            double t[2] = {p[i][0], p[i][1]};
            memcpy(p[i], p[m - 1 - i], sizeof t);
            memcpy(p[m - 1 - i], t, sizeof t);
        }
    return 0;
}

/* q inside the closed triangle a b c (counter-clockwise). */
static int in_triangle(const double *a, const double *b, const double *c, const double *q)
{
    return orient(a, b, q) >= 0 && orient(b, c, q) >= 0 && orient(c, a, q) >= 0;
}

int shape_triangulate(const double (*p)[2], int n, int (*tri)[3])
{
    int *idx = err_xrealloc(NULL, (size_t)n * sizeof *idx), m = 0, nt = 0;
    for (int i = 0; i < n; i++) /* straight corners make no ear: leave them out of the roof */
        if (orient(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) != 0) idx[m++] = i;
    while (m > 3) {
        int found = 0;
        for (int k = 0; k < m && !found; k++) {
            int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
            if (orient(p[a], p[b], p[c]) <= 0) continue; /* reflex */
            int blocked = 0;
            for (int q = 0; q < m && !blocked; q++) {
                int v = idx[q];
                blocked = v != a && v != b && v != c && in_triangle(p[a], p[b], p[c], p[v]);
            }
            if (blocked) continue;
            tri[nt][0] = a, tri[nt][1] = b, tri[nt][2] = c;
            nt++;
            memmove(idx + k, idx + k + 1, (size_t)(m - k - 1) * sizeof *idx);
            m--;
            found = 1;
        }
        if (!found) {
            free(idx);
            return -1;
        }
    }
    if (m == 3) {
        tri[nt][0] = idx[0], tri[nt][1] = idx[1], tri[nt][2] = idx[2];
        nt++;
    }
    free(idx);
    return nt;
}

/* The height of a shape: positive (and finite). */
static int check_height(const struct kv *kv, const char *key, int n, double h, struct err *e)
{
    if (!(h > 0) || !isfinite(h))
        return kv_error_at(kv, key, n, e, "the height %g must be positive", h);
    return 0;
}

int shape_read_box(const struct kv *kv, int n, struct shape *s, struct err *e)
{
    memset(s, 0, sizeof *s);
    double v[5];
    for (int j = 0; j < 5; j++)
        if (!isfinite(v[j] = kv_num(kv, "box_m", n, j)))
            return kv_error_at(kv, "box_m", n, e, "values must be finite");
    if (!(v[0] < v[2]) || !(v[1] < v[3]))
        return kv_error_at(kv, "box_m", n, e, "wants x0 y0 x1 y1 height with x0 < x1 and y0 < y1");
    if (check_height(kv, "box_m", n, v[4], e)) return -1;
    s->n = 4;
    s->xy = err_xrealloc(NULL, 4 * sizeof *s->xy);
    const double c[4][2] = {{v[0], v[1]}, {v[2], v[1]}, {v[2], v[3]}, {v[0], v[3]}};
    memcpy(s->xy, c, sizeof c);
    s->height_m = v[4];
    s->line = kv_line(kv, "box_m", n);
    return 0;
}

/* The corners of line n of polygon_m, checked; 0, or -1 with e set. */
static int polygon_corners(const struct kv *kv, int n, struct shape *s, struct err *e)
{
    for (int k = 0; k < s->n; k++)
        for (int j = 0; j < 2; j++)
            if (!isfinite(s->xy[k][j] = kv_num(kv, "polygon_m", n, 1 + 2 * k + j)))
                return kv_error_at(kv, "polygon_m", n, e, "values must be finite");
    char why[256];
    if (shape_check(s->xy, &s->n, why, sizeof why))
        return kv_error_at(kv, "polygon_m", n, e, "%s", why);
    int(*tri)[3] = err_xrealloc(NULL, (size_t)s->n * sizeof *tri);
    int nt = shape_triangulate((const double(*)[2])s->xy, s->n, tri);
    free(tri);
    if (nt < 1) return kv_error_at(kv, "polygon_m", n, e, "the roof cannot be triangulated");
    return 0;
}

int shape_read_polygon(const struct kv *kv, int n, struct shape *s, struct err *e)
{
    memset(s, 0, sizeof *s);
    int nv = kv_count(kv, "polygon_m", n);
    if (nv < 7 || nv % 2 == 0)
        return kv_error_at(kv, "polygon_m", n, e,
                           "wants a height, then x y of 3 corners or more (an odd count of "
                           "values, not %d)",
                           nv);
    s->n = (nv - 1) / 2;
    s->xy = err_xrealloc(NULL, (size_t)s->n * sizeof *s->xy);
    s->height_m = kv_num(kv, "polygon_m", n, 0);
    s->line = kv_line(kv, "polygon_m", n);
    if (polygon_corners(kv, n, s, e) || check_height(kv, "polygon_m", n, s->height_m, e)) {
        shape_free(s);
        return -1;
    }
    return 0;
}

void shape_free(struct shape *s)
{
    free(s->xy);
    memset(s, 0, sizeof *s);
}
