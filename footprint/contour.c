/* contour: marching squares with oriented segments.  See contour.h.
 *
 * Each cell is walked counter-clockwise (bottom, right, top, left edge).  An
 * edge where the walk leaves the region {v >= level} is an exit, one where
 * it enters an entry; each segment runs from an exit to an entry, so that
 * the region lies on its left.  A crossing is named by its edge, and an
 * edge is shared by two cells, the exit of one and the entry of the other:
 * linking the segments by edge gives the polylines. */
#include "contour.h"

#include "err.h"
#include "polygon.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct ctx {
    const struct contour_grid *g;
    double level;
    int pad;    /* 1: a border of no data around the raster (rings) */
    int NX, NY; /* nodes, the border included */
    long nh;    /* horizontal edges */
};

struct seg {
    long from, to;
};

struct segs {
    long n, cap;
    struct seg *s;
};

static double node(const struct ctx *c, int I, int J)
{
    int i = I - c->pad, j = J - c->pad;
    if (i < 0 || j < 0 || i >= c->g->nx || j >= c->g->ny) return NAN;
    return c->g->v[(size_t)j * c->g->nx + i];
}

static long hedge(const struct ctx *c, int I, int J)
{
    return (long)J * (c->NX - 1) + I;
}

static long vedge(const struct ctx *c, int I, int J)
{
    return c->nh + (long)J * c->NX + I;
}

/* The crossing on edge id, in data coordinates. */
static void edge_point(const struct ctx *c, long id, double *x, double *y)
{
    int I, J, horizontal = id < c->nh;
    if (horizontal) {
        I = (int)(id % (c->NX - 1)), J = (int)(id / (c->NX - 1));
    } else {
        I = (int)((id - c->nh) % c->NX), J = (int)((id - c->nh) / c->NX);
    }
    double vp = node(c, I, J), vq = horizontal ? node(c, I + 1, J) : node(c, I, J + 1), t = 0.5;
    if (isfinite(vp) && isfinite(vq)) {
        t = (c->level - vp) / (vq - vp);
        /* off the nodes, so that distinct rings never share a point */
        t = t < 1e-6 ? 1e-6 : t > 1 - 1e-6 ? 1 - 1e-6 : t;
    }
    double gi = I - c->pad + (horizontal ? t : 0), gj = J - c->pad + (horizontal ? 0 : t);
    *x = c->g->x0 + gi * c->g->dx;
    *y = c->g->y0 + gj * c->g->dy;
}

static void push(struct segs *S, long from, long to)
{
    if (S->n == S->cap) {
        S->cap = S->cap ? 2 * S->cap : 256;
        S->s = err_xrealloc(S->s, (size_t)S->cap * sizeof *S->s);
    }
    S->s[S->n++] = (struct seg){from, to};
}

/* The segments of cell (I, J) (lower left node). */
static void cell_segments(const struct ctx *c, int I, int J, struct segs *S)
{
    double v[4] = {node(c, I, J), node(c, I + 1, J), node(c, I + 1, J + 1), node(c, I, J + 1)};
    if (!c->pad && (isnan(v[0]) || isnan(v[1]) || isnan(v[2]) || isnan(v[3]))) return;
    int in[4], k, n = 0;
    for (k = 0; k < 4; k++)
        in[k] = v[k] >= c->level;
    if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3]) return;
    const long edge[4] = {hedge(c, I, J), vedge(c, I + 1, J), hedge(c, I, J + 1), vedge(c, I, J)};
    long id[4];
    int exit[4];
    for (k = 0; k < 4; k++)
        if (in[k] != in[(k + 1) % 4]) {
            id[n] = edge[k];
            exit[n++] = in[k];
        }
    if (n == 2) {
        push(S, exit[0] ? id[0] : id[1], exit[0] ? id[1] : id[0]);
        return;
    }
    /* a saddle: exits and entries alternate around the cell */
    int joined = isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) && isfinite(v[3]) &&
                 (v[0] + v[1] + v[2] + v[3]) / 4 >= c->level;
    for (k = 0; k < 4; k++)
        if (exit[k]) push(S, id[k], id[joined ? (k + 1) % 4 : (k + 3) % 4]);
}

static int by_from(const void *a, const void *b)
{
    const struct seg *p = a, *q = b;
    return (p->from > q->from) - (p->from < q->from);
}

static long find_from(const struct segs *S, long edge)
{
    long lo = 0, hi = S->n - 1;
    while (lo <= hi) {
        long mid = (lo + hi) / 2;
        if (S->s[mid].from == edge) return mid;
        if (S->s[mid].from < edge)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

static int cmp_long(const void *a, const void *b)
{
    long p = *(const long *)a, q = *(const long *)b;
    return (p > q) - (p < q);
}

static void add_point(struct polyline *p, int *cap, double x, double y)
{
    if (p->n == *cap) {
        *cap = *cap ? 2 * *cap : 16;
        p->x = err_xrealloc(p->x, (size_t)*cap * sizeof *p->x);
        p->y = err_xrealloc(p->y, (size_t)*cap * sizeof *p->y);
    }
    p->x[p->n] = x;
    p->y[p->n++] = y;
}

/* Follows the segments from segment k, marking them used. */
static void follow(const struct ctx *c, const struct segs *S, char *used, long k,
                   struct contour_set *out)
{
    out->p = err_xrealloc(out->p, (size_t)(out->n + 1) * sizeof *out->p);
    struct polyline *p = &out->p[out->n++];
    memset(p, 0, sizeof *p);
    int cap = 0;
    double x, y;
    long first = k;
    edge_point(c, S->s[k].from, &x, &y);
    add_point(p, &cap, x, y);
    for (;;) {
        used[k] = 1;
        long next = find_from(S, S->s[k].to);
        if (next == first) {
            p->closed = 1;
            return;
        }
        edge_point(c, S->s[k].to, &x, &y);
        add_point(p, &cap, x, y);
        if (next < 0 || used[next]) return;
        k = next;
    }
}

static void trace(const struct contour_grid *g, double level, int pad, struct contour_set *out)
{
    memset(out, 0, sizeof *out);
    struct ctx c = {g, level, pad, g->nx + 2 * pad, g->ny + 2 * pad, 0};
    c.nh = (long)(c.NX - 1) * c.NY;
    struct segs S = {0, 0, NULL};
    for (int J = 0; J + 1 < c.NY; J++)
        for (int I = 0; I + 1 < c.NX; I++)
            cell_segments(&c, I, J, &S);
    if (!S.n) return;
    qsort(S.s, (size_t)S.n, sizeof *S.s, by_from);
    char *used = err_xrealloc(NULL, (size_t)S.n);
    memset(used, 0, (size_t)S.n);
    /* open lines start where no segment ends */
    long *to = err_xrealloc(NULL, (size_t)S.n * sizeof *to);
    for (long k = 0; k < S.n; k++)
        to[k] = S.s[k].to;
    qsort(to, (size_t)S.n, sizeof *to, cmp_long);
    for (long k = 0; k < S.n; k++)
        if (!bsearch(&S.s[k].from, to, (size_t)S.n, sizeof *to, cmp_long))
            follow(&c, &S, used, k, out);
    for (long k = 0; k < S.n; k++)
        if (!used[k]) follow(&c, &S, used, k, out);
    free(to);
    free(used);
    free(S.s);
}

void contour_lines(const struct contour_grid *g, double level, struct contour_set *out)
{
    trace(g, level, 0, out);
}

void contour_rings(const struct contour_grid *g, double level, struct contour_set *out)
{
    trace(g, level, 1, out);
}

double contour_ring_area(const struct polyline *p)
{
    return polygon_area(p->x, p->y, p->n);
}

int contour_ring_contains(const struct polyline *p, double x, double y)
{
    return polygon_contains(p->x, p->y, p->n, x, y);
}

void contour_owners(const struct contour_set *rings, int *owner)
{
    int n = rings->n;
    double *area = err_xrealloc(NULL, (size_t)(n ? n : 1) * sizeof *area);
    double(*box)[4] = err_xrealloc(NULL, (size_t)(n ? n : 1) * sizeof *box);
    for (int r = 0; r < n; r++) {
        const struct polyline *p = &rings->p[r];
        area[r] = contour_ring_area(p);
        polygon_bounds(p->x, p->y, p->n, box[r]);
        owner[r] = area[r] > 0 ? r : -1;
    }
    for (int h = 0; h < n; h++) {
        if (area[h] > 0) continue;
        double x = rings->p[h].x[0], y = rings->p[h].y[0];
        for (int r = 0; r < n; r++)
            if (area[r] > 0 && x > box[r][0] && x < box[r][1] && y > box[r][2] && y < box[r][3] &&
                (owner[h] < 0 || area[r] < area[owner[h]]) &&
                contour_ring_contains(&rings->p[r], x, y))
                owner[h] = r;
    }
    free(area);
    free(box);
}

void contour_set_free(struct contour_set *s)
{
    for (int i = 0; i < s->n; i++) {
        free(s->p[i].x);
        free(s->p[i].y);
    }
    free(s->p);
    memset(s, 0, sizeof *s);
}
