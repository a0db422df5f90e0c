/* section: blade sections cut from a mesh by a cylinder, and their geometry
 * (docs/physics.md §3.2-3.3). */
#include "section.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A crossed triangle's piece of the cut: from one crossed mesh edge to the
 * other, oriented by the triangle's winding.  Edges are keyed by their
 * vertex pair (lower index in the high half), so that neighbouring
 * triangles name a shared edge alike. */
struct seg {
    uint64_t from, to;
};

/* How far inside the root and tip a cut at their radius is taken: a few
 * float roundings of a vertex's radius. */
#define EDGE_SHIFT 1e-6

/* An outline in unwrapped coordinates (t, z). */
struct chain {
    double (*p)[2];
    int n;
};

static uint64_t edge_key(int a, int b)
{
    return a < b ? (uint64_t)a << 32 | (uint32_t)b : (uint64_t)b << 32 | (uint32_t)a;
}

/* s >= 0 is '+' (symbolic perturbation): no vertex lies on the cut, so a
 * crossed triangle has exactly two crossed edges. */
static int outside(const double v[3], double r0)
{
    return v[0] * v[0] + v[1] * v[1] >= r0 * r0;
}

static int collect_segments(const struct stl_mesh *m, double r0, struct seg **out)
{
    struct seg *sg = NULL;
    int n = 0, cap = 0;
    for (int t = 0; t < m->nt; t++) {
        const int *c = m->t[t];
        int sign[3], enter = -1, leave = -1;
        for (int k = 0; k < 3; k++)
            sign[k] = outside(m->v[c[k]], r0);
        if (sign[0] == sign[1] && sign[1] == sign[2]) continue;
        for (int k = 0; k < 3; k++) {
            if (!sign[k] && sign[(k + 1) % 3]) enter = k;
            if (sign[k] && !sign[(k + 1) % 3]) leave = k;
        }
        if (n == cap) sg = err_xrealloc(sg, (size_t)(cap = cap ? 2 * cap : 256) * sizeof *sg);
        sg[n].from = edge_key(c[enter], c[(enter + 1) % 3]);
        sg[n].to = edge_key(c[leave], c[(leave + 1) % 3]);
        n++;
    }
    *out = sg;
    return n;
}

/* The point of edge `key` on the cylinder: the root in [0, 1] of
 * |A + u (B - A)|_xy = r0, A inside and B outside, so exactly one root. */
static void cut_point(const struct stl_mesh *m, uint64_t key, double r0, double p[3])
{
    const double *a = m->v[key >> 32], *b = m->v[key & 0xffffffffu];
    if (outside(a, r0)) {
        const double *tmp = a;
        a = b;
        b = tmp;
    }
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double qa = d[0] * d[0] + d[1] * d[1], qh = a[0] * d[0] + a[1] * d[1];
    double qc = a[0] * a[0] + a[1] * a[1] - r0 * r0; /* < 0 */
    double root = sqrt(fmax(qh * qh - qa * qc, 0));
    /* the form without cancellation */
    double u = qh > 0 ? -qc / (qh + root) : (root - qh) / qa;
    u = fmin(fmax(u, 0), 1);
    for (int j = 0; j < 3; j++)
        p[j] = a[j] + u * d[j];
}

static int cmp_from(const void *pa, const void *pb)
{
    const struct seg *a = pa, *b = pb;
    return a->from < b->from ? -1 : a->from > b->from;
}

/* The first unclaimed segment of the sorted array starting at `key`. */
static int find_from(const struct seg *sg, int n, uint64_t key, const char *claimed)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (sg[mid].from < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    for (; lo < n && sg[lo].from == key; lo++)
        if (!claimed[lo]) return lo;
    return -1;
}

static void chain_add(struct chain *c, int *cap, const double p[2])
{
    if (c->n > 0 && c->p[c->n - 1][0] == p[0] && c->p[c->n - 1][1] == p[1])
        return; /* a cut through a '+' vertex gives the same point twice */
    if (c->n == *cap)
        c->p = err_xrealloc(c->p, (size_t)(*cap = *cap ? 2 * *cap : 64) * sizeof *c->p);
    c->p[c->n][0] = p[0];
    c->p[c->n][1] = p[1];
    c->n++;
}

/* Unwraps an edge's cut point to (r0 * azimuth, z), the azimuth kept
 * continuous with the previous point of the chain. */
static void unwrap(const struct stl_mesh *m, uint64_t key, double r0, const struct chain *c,
                   double q[2])
{
    double p[3];
    cut_point(m, key, r0, p);
    double az = atan2(p[0], p[1]);
    if (c->n > 0) {
        double prev = c->p[c->n - 1][0] / r0;
        az += 2 * M_PI * round((prev - az) / (2 * M_PI));
    }
    q[0] = r0 * az;
    q[1] = p[2];
}

/* Follows successors from segment i; returns the chain of cut points. */
static struct chain walk(const struct stl_mesh *m, double r0, const struct seg *sg, const int *succ,
                         char *done, int i)
{
    struct chain c = {NULL, 0};
    int cap = 0;
    double q[2];
    unwrap(m, sg[i].from, r0, &c, q);
    chain_add(&c, &cap, q);
    for (; i >= 0 && !done[i]; i = succ[i]) {
        done[i] = 1;
        unwrap(m, sg[i].to, r0, &c, q);
        chain_add(&c, &cap, q);
    }
    return c;
}

/* Chains the segments through their edge keys: closed loops come out with
 * their first point repeated at the end, open chains without. */
static int chain_segments(const struct stl_mesh *m, double r0, struct seg *sg, int n,
                          struct chain **out, int *nopen)
{
    qsort(sg, (size_t)n, sizeof *sg, cmp_from);
    int *succ = err_xrealloc(NULL, (size_t)n * sizeof *succ);
    char *flags = err_xrealloc(NULL, 3 * (size_t)n);
    memset(flags, 0, 3 * (size_t)n);
    char *claimed = flags, *has_pred = flags + n, *done = flags + 2 * n;
    for (int i = 0; i < n; i++) {
        succ[i] = find_from(sg, n, sg[i].to, claimed);
        if (succ[i] >= 0) claimed[succ[i]] = has_pred[succ[i]] = 1;
    }
    struct chain *ch = NULL;
    int nc = 0;
    *nopen = 0;
    for (int pass = 0; pass < 2; pass++) /* open chains first, from their heads */
        for (int i = 0; i < n; i++)
            if (!done[i] && (pass == 1 || !has_pred[i])) {
                ch = err_xrealloc(ch, (size_t)(nc + 1) * sizeof *ch);
                ch[nc++] = walk(m, r0, sg, succ, done, i);
                *nopen += pass == 0;
            }
    free(succ);
    free(flags);
    *out = ch;
    return nc;
}

static double dist2(const double a[2], const double b[2])
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

/* Appends chain b (reversed if rev) to a. */
static void append(struct chain *a, const struct chain *b, int rev)
{
    int cap = a->n;
    for (int k = 0; k < b->n; k++)
        chain_add(a, &cap, b->p[rev ? b->n - 1 - k : k]);
}

/* Open chains (holes, a non-manifold or inconsistently wound mesh) joined
 * end to nearest end, until each closes on itself: a gap bridged by a
 * straight line, which is what a missing triangle leaves out anyway. */
static void join_open(struct chain *ch, int nopen)
{
    for (int i = 0; i < nopen; i++) {
        if (!ch[i].p) continue;
        for (;;) {
            const double *end = ch[i].p[ch[i].n - 1];
            double best = dist2(end, ch[i].p[0]);
            int bj = i, brev = 0;
            for (int j = i + 1; j < nopen; j++) {
                if (!ch[j].p) continue;
                for (int rev = 0; rev < 2; rev++) {
                    double d = dist2(end, ch[j].p[rev ? ch[j].n - 1 : 0]);
                    if (d < best) best = d, bj = j, brev = rev;
                }
            }
            if (bj == i) break;
            append(&ch[i], &ch[bj], brev);
            free(ch[bj].p);
            ch[bj].p = NULL;
        }
        int cap = ch[i].n;
        double first[2] = {ch[i].p[0][0], ch[i].p[0][1]};
        chain_add(&ch[i], &cap, first);
    }
}

/* Signed area of a closed chain (first point repeated at the end). */
static double chain_area(const struct chain *c)
{
    double a = 0;
    for (int k = 0; k + 1 < c->n; k++)
        a += c->p[k][0] * c->p[k + 1][1] - c->p[k + 1][0] * c->p[k][1];
    return 0.5 * a;
}

int section_cut(const struct stl_mesh *m, double r0, int npts, struct section *s, struct err *e)
{
    if (npts == 0) npts = 201;
    if (npts < 21 || npts > SECTION_MAX_POINTS || npts % 2 == 0)
        return err_set(e, "section at r = %g m: %d points, need an odd number in 21..%d", r0, npts,
                       SECTION_MAX_POINTS);
    if (!(r0 > 0)) return err_set(e, "section at r = %g m: the radius must be positive", r0);
    double lo, hi;
    section_extent(m, &lo, &hi);
    /* A root or tip face lying on its cylinder (a generated blade's caps)
     * is tangent to a cut at its radius, whose outline is then a matter of
     * rounding: such cuts are taken just inside. */
    double rc = r0 >= hi * (1 - EDGE_SHIFT) && r0 <= hi   ? hi * (1 - EDGE_SHIFT)
                : r0 <= lo * (1 + EDGE_SHIFT) && r0 >= lo ? lo * (1 + EDGE_SHIFT)
                                                          : r0;
    struct seg *sg;
    int nseg = collect_segments(m, rc, &sg);
    if (nseg == 0) {
        free(sg);
        return err_set(e, "section at r = %g m: the cut misses the blade (it spans r = %g .. %g m)",
                       r0, lo, hi);
    }
    struct chain *ch;
    int nopen, nc = chain_segments(m, rc, sg, nseg, &ch, &nopen);
    free(sg);
    if (nopen > 0) {
        err_warn("section at r = %g m: %d open chain%s joined at the nearest ends (the mesh has "
                 "holes or is not manifold)",
                 r0, nopen, nopen > 1 ? "s" : "");
        join_open(ch, nopen);
    }
    int best = -1;
    double best_area = 0;
    for (int i = 0; i < nc; i++)
        if (ch[i].p && fabs(chain_area(&ch[i])) > best_area)
            best_area = fabs(chain_area(&ch[i])), best = i;
    int st;
    if (best < 0 || ch[best].n < 4) {
        st = err_set(e, "section at r = %g m: the cut has no closed outline of positive area", r0);
    } else {
        st = section_measure((const double(*)[2])ch[best].p, ch[best].n - 1, npts, s, e);
        if (st == 0) {
            s->r_m = r0;
        } else {
            err_prefix(e, "section at r = %g m", r0);
        }
    }
    for (int i = 0; i < nc; i++)
        free(ch[i].p);
    free(ch);
    return st;
}

void section_extent(const struct stl_mesh *m, double *r_min, double *r_max)
{
    double lo = HUGE_VAL, hi = 0;
    for (int i = 0; i < m->nv; i++) {
        double r = hypot(m->v[i][0], m->v[i][1]);
        lo = fmin(lo, r);
        hi = fmax(hi, r);
    }
    *r_min = m->nv ? lo : 0;
    *r_max = hi;
}

/* --- the section's geometry (docs/physics.md §3.3) --- */

static int wrap(int j, int n)
{
    return ((j % n) + n) % n;
}

/* Walks from the most downstream point j0 (step dir) over the edges
 * steeper than 45 degrees to the chord direction u: the base of a blunt
 * trailing edge.  A sharp edge has none and gives j0 back. */
static int base_end(const double (*p)[2], int n, int j0, int dir, const double u[2])
{
    int j = j0;
    for (int k = 0; k < n / 4; k++) {
        int nx = wrap(j + dir, n);
        double d0 = p[nx][0] - p[j][0], d1 = p[nx][1] - p[j][1];
        if (fabs(d0 * u[0] + d1 * u[1]) >= fabs(d0 * u[1] - d1 * u[0])) break;
        j = nx;
    }
    return j;
}

/* Least-squares quadratic c0 + c1 s + c2 s^2 through k points (s scaled
 * to [-1, 1] by the caller), by Cramer's rule on the normal equations. */
static void fit_quadratic(const double *s, const double *f, int k, double c[3])
{
    double m[5] = {0}, r[3] = {0}; /* sums of s^0..s^4, of f s^0..s^2 */
    for (int i = 0; i < k; i++) {
        double w = 1;
        for (int j = 0; j < 5; j++, w *= s[i]) {
            m[j] += w;
            if (j < 3) r[j] += w * f[i];
        }
    }
    double a[3][3] = {{m[0], m[1], m[2]}, {m[1], m[2], m[3]}, {m[2], m[3], m[4]}};
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    for (int col = 0; col < 3; col++) {
        double b[3][3];
        memcpy(b, a, sizeof b);
        for (int i = 0; i < 3; i++)
            b[i][col] = r[i];
        c[col] = (b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                  b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                  b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0])) /
                 det;
    }
}

/* The value at u of the parabola through (s[i], f[i]), i = 0, 1, 2. */
static double lagrange3(const double *s, const double *f, double u)
{
    return f[0] * (u - s[1]) * (u - s[2]) / ((s[0] - s[1]) * (s[0] - s[2])) +
           f[1] * (u - s[0]) * (u - s[2]) / ((s[1] - s[0]) * (s[1] - s[2])) +
           f[2] * (u - s[0]) * (u - s[1]) / ((s[2] - s[0]) * (s[2] - s[1]));
}

/* The leading edge: the point farthest from the TE (XFOIL's definition),
 * between the polygon's vertices.  A least-squares quadratic in arc length
 * through the squared distances of the five points around the farthest
 * vertex places the maximum, within the two edges next to that vertex; the
 * point there is on the parabola through the vertex and its neighbours
 * (the vertex itself when the maximum is at it).
 * *edge: the vertex after which the LE lies (in increasing index). */
static void find_le(const double (*p)[2], int n, const double te[2], double le[2], int *edge)
{
    int jl = 0;
    for (int j = 1; j < n; j++)
        if (dist2(p[j], te) > dist2(p[jl], te)) jl = j;
    double s[5], ft[5], fz[5], fd[5];
    int half = n >= 5 ? 2 : 1, k = 2 * half + 1;
    s[half] = 0;
    for (int i = 1; i <= half; i++) {
        s[half + i] = s[half + i - 1] + sqrt(dist2(p[wrap(jl + i, n)], p[wrap(jl + i - 1, n)]));
        s[half - i] = s[half - i + 1] - sqrt(dist2(p[wrap(jl - i, n)], p[wrap(jl - i + 1, n)]));
    }
    double h = fmax(-s[0], s[k - 1]);
    for (int i = 0; i < k; i++) {
        const double *q = p[wrap(jl + i - half, n)];
        s[i] /= h;
        ft[i] = q[0];
        fz[i] = q[1];
        fd[i] = dist2(q, te);
    }
    double cd[3];
    fit_quadratic(s, fd, k, cd);
    double u = cd[2] < 0 ? -cd[1] / (2 * cd[2]) : 0;
    u = fmin(fmax(u, s[half - 1]), s[half + 1]);
    if (u == 0 || s[half - 1] == 0 || s[half + 1] == 0) {
        le[0] = p[jl][0];
        le[1] = p[jl][1];
    } else {
        le[0] = lagrange3(s + half - 1, ft + half - 1, u);
        le[1] = lagrange3(s + half - 1, fz + half - 1, u);
    }
    *edge = u >= 0 ? jl : wrap(jl - 1, n);
}

/* The trailing edge: the point farthest downstream (smallest t), or the
 * midpoint of a blunt base; *a, *b: the base's ends, backwards and
 * forwards in index (both the TE vertex when sharp). */
static void find_te(const double (*p)[2], int n, double te[2], int *a, int *b)
{
    int j0 = 0, jf = 0;
    for (int j = 1; j < n; j++)
        if (p[j][0] < p[j0][0]) j0 = j;
    for (int j = 1; j < n; j++)
        if (dist2(p[j], p[j0]) > dist2(p[jf], p[j0])) jf = j;
    double len = sqrt(dist2(p[jf], p[j0]));
    double u[2] = {(p[jf][0] - p[j0][0]) / len, (p[jf][1] - p[j0][1]) / len};
    *a = base_end(p, n, j0, -1, u);
    *b = base_end(p, n, j0, +1, u);
    te[0] = 0.5 * (p[*a][0] + p[*b][0]);
    te[1] = 0.5 * (p[*a][1] + p[*b][1]);
}

/* The outline from TE over the upper side to the LE and back along the
 * lower side to the TE, counter-clockwise in (x, y) (dir: the index step
 * that runs counter-clockwise).  Returns the point count, *ile the LE. */
static int order_outline(const double (*q)[2], int n, const double te[2], const double le[2], int a,
                         int b, int edge, int dir, double (*out)[2], int *ile)
{
    int st, cnt;
    if (a == b) { /* sharp: every vertex but the TE itself */
        st = wrap(a + dir, n);
        cnt = n - 1;
    } else {
        st = dir > 0 ? b : a;
        cnt = wrap(a - b, n) + 1;
    }
    struct chain c = {out, 0};
    int cap = n + 3; /* never grows: out has room */
    chain_add(&c, &cap, te);
    *ile = -1;
    for (int k = 0; k < cnt; k++) {
        int j = wrap(st + k * dir, n);
        chain_add(&c, &cap, q[j]);
        if (*ile < 0 && j == (dir > 0 ? edge : wrap(edge + 1, n))) {
            chain_add(&c, &cap, le);
            *ile = c.n - 1;
        }
    }
    chain_add(&c, &cap, te);
    return c.n;
}

/* m + 1 points of the polyline q[0..nq) at arc lengths clustered like
 * cosines towards both ends. */
static void resample(const double (*q)[2], int nq, int m, double *x, double *y)
{
    double total = 0;
    for (int i = 0; i + 1 < nq; i++)
        total += sqrt(dist2(q[i], q[i + 1]));
    int seg = 0;
    double s0 = 0; /* arc length at q[seg] */
    for (int i = 0; i <= m; i++) {
        double s = 0.5 * total * (1 - cos(M_PI * i / m));
        double len = sqrt(dist2(q[seg], q[seg + 1]));
        while (seg + 2 < nq && s > s0 + len) {
            s0 += len;
            seg++;
            len = sqrt(dist2(q[seg], q[seg + 1]));
        }
        double f = len > 0 ? fmin(fmax((s - s0) / len, 0), 1) : 0;
        x[i] = q[seg][0] + f * (q[seg + 1][0] - q[seg][0]);
        y[i] = q[seg][1] + f * (q[seg + 1][1] - q[seg][1]);
    }
}

/* Largest upper-minus-lower distance across the chord line, the lower side
 * interpolated at each upper point's x. */
static double thickness(const double (*q)[2], int nq, int ile)
{
    double tmax = 0;
    for (int i = 1; i < ile; i++)
        for (int j = ile; j + 1 < nq; j++) {
            double x0 = q[j][0], x1 = q[j + 1][0], x = q[i][0];
            if ((x - x0) * (x - x1) > 0 || x0 == x1) continue;
            double yl = q[j][1] + (x - x0) / (x1 - x0) * (q[j + 1][1] - q[j][1]);
            tmax = fmax(tmax, q[i][1] - yl);
            break;
        }
    return tmax;
}

int section_measure(const double (*p)[2], int n, int npts, struct section *s, struct err *e)
{
    if (npts == 0) npts = 201;
    if (npts < 21 || npts > SECTION_MAX_POINTS || npts % 2 == 0)
        return err_set(e, "%d points, need an odd number in 21..%d", npts, SECTION_MAX_POINTS);
    if (n < 3) return err_set(e, "an outline of %d points", n);
    double te[2], le[2];
    int a, b, edge;
    find_te(p, n, te, &a, &b);
    find_le(p, n, te, le, &edge);
    double dt = le[0] - te[0], dz = le[1] - te[1], c = hypot(dt, dz);
    if (!(c > 0) || !(dt > 0))
        return err_set(e, "no chord: the leading edge is not ahead of the trailing edge");
    /* chord onto +x (LE -> TE), the thrust side (+z) onto +y */
    double ct = dt / c, sz = dz / c;
    double(*q)[2] = err_xrealloc(NULL, (size_t)(n + 3) * sizeof *q);
    double(*o)[2] = err_xrealloc(NULL, (size_t)(n + 3) * sizeof *o);
    for (int j = 0; j < n; j++) {
        double u = p[j][0] - le[0], w = p[j][1] - le[1];
        q[j][0] = -(u * ct + w * sz) / c;
        q[j][1] = (-u * sz + w * ct) / c;
    }
    double area = 0, qte[2] = {1, 0}, qle[2] = {0, 0};
    for (int j = 0; j < n; j++)
        area += p[j][0] * p[wrap(j + 1, n)][1] - p[wrap(j + 1, n)][0] * p[j][1];
    /* the map to (x, y) is a reflection: clockwise in (t, z) is
     * counter-clockwise in (x, y) */
    int ile, no = order_outline((const double(*)[2])q, n, qte, qle, a, b, edge, area < 0 ? 1 : -1,
                                o, &ile);
    int st = 0;
    if (ile <= 0 || ile >= no - 1) {
        st = err_set(e, "the leading edge is not between the trailing-edge ends");
    } else {
        int m = (npts - 1) / 2;
        resample((const double(*)[2])o, ile + 1, m, s->x, s->y);
        resample((const double(*)[2])(o + ile), no - ile, m, s->x + m, s->y + m);
        s->x[0] = s->x[npts - 1] = 1;
        s->y[0] = s->y[npts - 1] = 0;
        s->x[m] = s->y[m] = 0;
        s->n = npts;
        s->r_m = 0;
        s->chord_m = c;
        s->twist_deg = atan2(dz, dt) * 180 / M_PI;
        s->tc = thickness((const double(*)[2])o, no, ile);
        s->area_m2 = 0.5 * fabs(area);
    }
    free(q);
    free(o);
    return st;
}
