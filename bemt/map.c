#include "map.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double map_value(const struct map_axis *a, int i)
{
    return a->n > 1 ? a->lo + (a->hi - a->lo) * i / (a->n - 1) : a->lo;
}

void map_default_grid(double u_max_mps, double pitch_max_deg, double ct_max, const int set[3],
                      struct map_grid *g)
{
    /* u every 3 m/s to 10 % past the speed bound; w every 2 m/s to the
     * body-z speed of the pitch limit at that speed (level flight at
     * |alpha_disk| <= pitch_max) and 2 m/s past it; ct every 0.001 from 0
     * to ct_max or just past it.  The spacing keeps the interpolation
     * within 0.3 % and 0.03 deg of direct BEMT along both manoeuvres
     * (tests/case/chain.sh). */
    if (!set[0]) {
        double hi = 3 * ceil(1.1 * u_max_mps / 3);
        g->u = (struct map_axis){0, hi, (int)lround(hi / 3) + 1};
    }
    if (!set[1]) {
        double hi = 2 * ceil((1.1 * u_max_mps * sin(pitch_max_deg * M_PI / 180) + 2) / 2);
        g->w = (struct map_axis){-hi, hi, (int)lround(hi) + 1};
    }
    if (!set[2]) {
        double hi = 1e-3 * ceil(ct_max / 1e-3 - 1e-9);
        g->ct = (struct map_axis){0, hi, (int)lround(hi / 1e-3) + 1};
    }
}

size_t map_off_thrust(const struct map_grid *g, const struct map_point *pts, double kT_N,
                      double *worst, size_t *iworst)
{
    size_t np = (size_t)g->u.n * g->w.n * g->ct.n, off = 0;
    *worst = 0, *iworst = 0;
    for (size_t i = 0; i < np; i++) {
        double want = kT_N * map_value(&g->ct, (int)(i % g->ct.n));
        double miss = fabs(pts[i].thrust_N - want) / fmax(want, 1);
        if (miss > 1e-6) {
            off++;
            if (miss > *worst) *worst = miss, *iworst = i;
        }
    }
    return off;
}

int map_axis_parse(const char *s, struct map_axis *a, struct err *e)
{
    char *end;
    double lo = strtod(s, &end), hi;
    long n;
    if (end == s || *end != ':') return err_set(e, "'%s': expected LO:HI:N", s);
    s = end + 1;
    hi = strtod(s, &end);
    if (end == s || *end != ':') return err_set(e, "'%s': expected LO:HI:N", s);
    s = end + 1;
    n = strtol(s, &end, 10);
    if (end == s || *end) return err_set(e, "'%s': N must be a whole number", s);
    if (!isfinite(lo) || !isfinite(hi) || n < 1 || n > 1000 || (n == 1 && hi != lo) ||
        (n > 1 && !(hi > lo)))
        return err_set(e, "LO:HI:N needs HI > LO and 2 <= N <= 1000 (or N = 1 and HI = LO)");
    *a = (struct map_axis){lo, hi, (int)n};
    return 0;
}

/* One (u, w) line of the map, ct ascending.  Returns the index (in the
 * line) of the first point that failed, or -1; its message goes to why. */
static int map_line(const struct disk *d, struct disk_flow f, double kT_N, const struct map_grid *g,
                    double u, double w, struct disk_loads *L, struct map_point *out, char *why,
                    size_t why_size)
{
    f.V_mps = hypot(u, w);
    f.alpha_disk_rad = f.V_mps > 0 ? atan2(w, u) : 0;
    f.K = 0;
    double start = 0;
    for (int k = 0; k < g->ct.n; k++) {
        double T = kT_N * map_value(&g->ct, k);
        struct err e;
        f.collective_rad = start;
        if (disk_trim(d, &f, T, L, &e)) {
            /* from the blade's own pitch, in case the step from the point
             * below was too large */
            f.collective_rad = 0;
            if (disk_trim(d, &f, T, L, &e)) {
                snprintf(why, why_size, "%.190s", e.msg);
                return k;
            }
        }
        out[k] = (struct map_point){L->thrust_N, L->torque_Nm, L->power_W, f.collective_rad};
        start = f.collective_rad;
    }
    return -1;
}

int map_compute(const struct disk *d, const struct disk_flow *f, double kT_N,
                const struct map_grid *g, struct map_point *out, struct err *e)
{
    int nl = g->u.n * g->w.n, nct = g->ct.n;
    int *bad = malloc(sizeof *bad * nl);
    char(*why)[200] = malloc(sizeof *why * nl);
    if (!bad || !why) {
        free(bad), free(why);
        return err_set(e, "out of memory");
    }
    int nomem = 0;
#pragma omp parallel
    {
        struct disk_loads L;
        int ok = disk_loads_alloc(&L, d->n, 0) == 0;
        if (!ok) {
#pragma omp atomic write
            nomem = 1;
        }
#pragma omp for schedule(dynamic)
        for (int l = 0; l < nl; l++) {
            bad[l] = -1;
            if (!ok) continue;
            int iu = l / g->w.n, iw = l % g->w.n;
            bad[l] = map_line(d, *f, kT_N, g, map_value(&g->u, iu), map_value(&g->w, iw), &L,
                              out + (size_t)l * nct, why[l], sizeof why[l]);
        }
        disk_loads_free(&L);
    }
    int status = 0;
    if (nomem) status = err_set(e, "out of memory");
    for (int l = 0; l < nl && !status; l++)
        if (bad[l] >= 0) {
            double u = map_value(&g->u, l / g->w.n), w = map_value(&g->w, l % g->w.n);
            status = err_set(e,
                             "no trim at u = %g m/s, w = %g m/s (V %.4g m/s, alpha_disk %.4g deg), "
                             "ct = %g: %s",
                             u, w, hypot(u, w), hypot(u, w) > 0 ? atan2(w, u) * 180 / M_PI : 0.0,
                             map_value(&g->ct, bad[l]), why[l]);
        }
    free(bad), free(why);
    return status;
}
