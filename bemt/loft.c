/* loft: a closed blade mesh from its sections. */
#include "loft.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void loft_place(const struct loft_station *st, double xc, double yc, double tz[2])
{
    double c = cos(st->twist_rad), s = sin(st->twist_rad), ahead = 0.25 - xc;
    tz[0] = st->chord_m * (ahead * c - yc * s);
    tz[1] = st->chord_m * (ahead * s + yc * c);
}

static void add_tri(struct stl_mesh *m, int a, int b, int c)
{
    m->t[m->nt][0] = a;
    m->t[m->nt][1] = b;
    m->t[m->nt][2] = c;
    m->nt++;
}

/* A cap over station k (vertices k*n ..): strips between the upper point i
 * and the lower point n - i, from the TE to the LE, so a cambered (not
 * convex) section is covered without overlaps.  flip: the root's winding,
 * opposite to the tip's, so that each cap edge runs against its side
 * triangle. */
static void add_cap(struct stl_mesh *m, int k, int n, int flip)
{
    int half = n / 2, base = k * n;
    for (int i = 0; i < half; i++) {
        int u0 = base + i, u1 = base + i + 1, l0 = base + (n - i) % n, l1 = base + n - i - 1;
        if (i + 1 < half) /* at the LE u1 == l1 */
            flip ? add_tri(m, u1, u0, l1) : add_tri(m, u0, u1, l1);
        if (i > 0) /* at the TE u0 == l0 */
            flip ? add_tri(m, l1, u0, l0) : add_tri(m, u0, l1, l0);
    }
}

static int check_stations(const struct loft_station *st, int nst, int npts, struct err *e)
{
    if (nst < 2) return err_set(e, "loft: %d stations, need at least 2", nst);
    if (npts < 5 || npts % 2 == 0)
        return err_set(e, "loft: %d points a section, need an odd number >= 5", npts);
    for (int k = 0; k < nst; k++) {
        if (!(st[k].r_m > 0) || !(st[k].chord_m > 0) || !isfinite(st[k].twist_rad))
            return err_set(e, "loft: station %d (r = %g m): radius and chord must be positive",
                           k + 1, st[k].r_m);
        if (k > 0 && !(st[k].r_m > st[k - 1].r_m))
            return err_set(e, "loft: station %d (r = %g m): radii must increase", k + 1, st[k].r_m);
        if (st[k].chord_m > 1.5 * st[k].r_m)
            return err_set(e,
                           "loft: station %d (r = %g m): chord %g m does not fit on the "
                           "cylinder",
                           k + 1, st[k].r_m, st[k].chord_m);
    }
    return 0;
}

/* Station K of the refined loft: between table stations k and k + 1,
 * chord, twist and section coordinates linear in r (as BEMT reads the
 * table), exact at the table's own stations. */
static void place_vertices(const struct loft_station *st, int nst, int npts, int sub, int K,
                           double (*v)[3])
{
    int k = K / sub, j = K % sub;
    if (k == nst - 1) k = nst - 2, j = sub;
    double f = (double)j / sub, g = 1 - f;
    const struct loft_station *a = &st[k], *b = &st[k + 1];
    struct loft_station s = {g * a->r_m + f * b->r_m, g * a->chord_m + f * b->chord_m,
                             g * a->twist_rad + f * b->twist_rad, NULL, NULL};
    for (int i = 0; i + 1 < npts; i++) {
        double tz[2];
        loft_place(&s, g * a->x[i] + f * b->x[i], g * a->y[i] + f * b->y[i], tz);
        v[i][0] = s.r_m * sin(tz[0] / s.r_m);
        v[i][1] = s.r_m * cos(tz[0] / s.r_m);
        v[i][2] = tz[1];
    }
}

int loft_blade(const struct loft_station *st, int nst, int npts, int sub, struct stl_mesh *m,
               struct err *e)
{
    memset(m, 0, sizeof *m);
    if (check_stations(st, nst, npts, e)) return -1;
    if (sub < 1 || sub > 1000)
        return err_set(e, "loft: %d parts a table interval, need 1..1000", sub);
    int n = npts - 1, ns = (nst - 1) * sub + 1; /* the repeated TE point is one vertex */
    m->v = err_xrealloc(NULL, (size_t)ns * n * sizeof *m->v);
    m->t = err_xrealloc(NULL, ((size_t)2 * (ns - 1) * n + 2 * (size_t)n) * sizeof *m->t);
    for (int K = 0; K < ns; K++)
        place_vertices(st, nst, npts, sub, K, m->v + (size_t)K * n);
    m->nv = ns * n;
    for (int k = 0; k + 1 < ns; k++)
        for (int i = 0; i < n; i++) {
            int a = k * n + i, b = k * n + (i + 1) % n, c = b + n, d = a + n;
            add_tri(m, a, b, c);
            add_tri(m, a, c, d);
        }
    add_cap(m, 0, n, 1);
    add_cap(m, ns - 1, n, 0);
    /* one orientation throughout; outwards is where the enclosed volume
     * comes out positive */
    if (stl_signed_volume(m) < 0)
        for (int t = 0; t < m->nt; t++) {
            int tmp = m->t[t][1];
            m->t[t][1] = m->t[t][2];
            m->t[t][2] = tmp;
        }
    return 0;
}
