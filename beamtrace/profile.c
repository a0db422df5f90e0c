/* profile: the stratified atmosphere (see profile.h). */
#include "profile.h"

#include "atmos.h"
#include "err.h"
#include "rec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define R_AIR 287.05287 /* J/(kg K), as lib/atmos */

/* A natural cubic spline through (z[i], y[i]): the second derivatives m[i]. */
struct spline {
    double *y, *m;
};

enum { Q_T, Q_VX, Q_VY, Q_RH, Q_P, NQ };

struct profile {
    int n; /* rows; 0 for uniform air */
    double *z;
    struct spline q[NQ];
    double uni[NQ]; /* the uniform values */
    int still;      /* no wind anywhere */
    int ng;         /* 1 m grid over the table: the largest c and |v| */
    double *cmax_up, *vmax_up, *cmax_dn, *vmax_dn; /* at or above / at or below each node */
};

/* Second derivatives of the natural spline (m[0] = m[n-1] = 0), by the
 * tridiagonal (Thomas) solve; all zero with two points (linear). */
static void spline_fit(const double *z, struct spline *s, int n)
{
    s->m = memset(err_xrealloc(NULL, (size_t)n * sizeof *s->m), 0, (size_t)n * sizeof *s->m);
    if (n < 3) return;
    double *c = memset(err_xrealloc(NULL, (size_t)n * sizeof *c), 0, (size_t)n * sizeof *c);
    double *d = memset(err_xrealloc(NULL, (size_t)n * sizeof *d), 0, (size_t)n * sizeof *d);
    for (int i = 1; i < n - 1; i++) {
        double h0 = z[i] - z[i - 1], h1 = z[i + 1] - z[i];
        double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
        double r = (s->y[i + 1] - s->y[i]) / h1 - (s->y[i] - s->y[i - 1]) / h0;
        double den = b - a * c[i - 1];
        c[i] = cc / den;
        d[i] = (r - a * d[i - 1]) / den;
    }
    for (int i = n - 2; i >= 1; i--)
        s->m[i] = d[i] - c[i] * s->m[i + 1];
    free(c);
    free(d);
}

/* The spline's value and first two derivatives at z (end values, zero
 * derivatives outside the table). */
static void spline_eval(const double *z, const struct spline *s, int n, double x, double *y,
                        double *y1, double *y2)
{
    if (x <= z[0] || x >= z[n - 1]) {
        *y = x <= z[0] ? s->y[0] : s->y[n - 1];
        *y1 = *y2 = 0;
        return;
    }
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (z[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    double h = z[hi] - z[lo], A = (z[hi] - x) / h, B = 1 - A;
    double m0 = s->m[lo], m1 = s->m[hi];
    *y = A * s->y[lo] + B * s->y[hi] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6;
    *y1 = (s->y[hi] - s->y[lo]) / h + (-(3 * A * A - 1) * m0 + (3 * B * B - 1) * m1) * h / 6;
    *y2 = A * m0 + B * m1;
}

struct profile *profile_uniform(double T_K, double p_Pa, double rh_pct)
{
    struct profile *p = memset(err_xrealloc(NULL, sizeof *p), 0, sizeof *p);
    p->uni[Q_T] = T_K, p->uni[Q_P] = p_Pa, p->uni[Q_RH] = rh_pct;
    p->still = 1;
    return p;
}

static void profile_values(const struct profile *p, double z, double v[NQ], double v1[NQ],
                           double v2[NQ])
{
    for (int k = 0; k < NQ; k++) {
        if (p->n)
            spline_eval(p->z, &p->q[k], p->n, z, &v[k], &v1[k], &v2[k]);
        else
            v[k] = p->uni[k], v1[k] = v2[k] = 0;
    }
}

/* Suffix and prefix maxima of c and |v| on a 1 m grid, for
 * profile_may_turn. */
static void turning_tables(struct profile *p)
{
    int n = (int)ceil(p->z[p->n - 1] - p->z[0]) + 1;
    p->ng = n;
    p->cmax_up = err_xrealloc(NULL, 4 * (size_t)n * sizeof(double));
    p->vmax_up = p->cmax_up + n, p->cmax_dn = p->vmax_up + n, p->vmax_dn = p->cmax_dn + n;
    for (int i = 0; i < n; i++) {
        struct medium m;
        profile_at(p, fmin(p->z[0] + i, p->z[p->n - 1]), &m);
        p->cmax_up[i] = p->cmax_dn[i] = m.c;
        p->vmax_up[i] = p->vmax_dn[i] = hypot(m.vx, m.vy);
    }
    for (int i = n - 2; i >= 0; i--) {
        p->cmax_up[i] = fmax(p->cmax_up[i], p->cmax_up[i + 1]);
        p->vmax_up[i] = fmax(p->vmax_up[i], p->vmax_up[i + 1]);
    }
    for (int i = 1; i < n; i++) {
        p->cmax_dn[i] = fmax(p->cmax_dn[i], p->cmax_dn[i - 1]);
        p->vmax_dn[i] = fmax(p->vmax_dn[i], p->vmax_dn[i - 1]);
    }
}

int profile_may_turn(const struct profile *p, double z, double sx, double sy, int dir)
{
    if (!p->n) return 0;
    /* the node at or beyond z in the direction of travel, one more for the
     * spline between nodes */
    double u = z - p->z[0];
    int i = dir > 0 ? (int)floor(u) - 1 : (int)ceil(u) + 1;
    i = i < 0 ? 0 : i >= p->ng ? p->ng - 1 : i;
    double c = dir > 0 ? p->cmax_up[i] : p->cmax_dn[i], v = dir > 0 ? p->vmax_up[i] : p->vmax_dn[i];
    return (c * (1 + 1e-6) + v) * hypot(sx, sy) >= 1;
}

struct profile *profile_read(const char *path, struct err *e)
{
    static const char *names[NQ + 1] = {"T_K", "wind_x_mps", "wind_y_mps", "rh_pct", "p_Pa", "z_m"};
    struct rec_reader *r = rec_open_path(path, "atmosphere/1", 0, e);
    if (!r) return NULL;
    int h[NQ + 1];
    for (int k = 0; k <= NQ; k++)
        if (rec_bind_field(r, names[k], k == Q_P ? 0 : REC_REQUIRED, &h[k], e)) {
            rec_close(r);
            return NULL;
        }
    struct profile *p = memset(err_xrealloc(NULL, sizeof *p), 0, sizeof *p);
    int cap = 0, st, bad = 0;
    while ((st = rec_next(r, e)) > 0) {
        if (p->n == cap) {
            cap = cap ? 2 * cap : 16;
            p->z = err_xrealloc(p->z, cap * sizeof *p->z);
            for (int k = 0; k < NQ; k++)
                p->q[k].y = err_xrealloc(p->q[k].y, cap * sizeof(double));
        }
        int i = p->n;
        long line = rec_line(r);
        p->z[i] = rec_num(r, h[NQ]);
        for (int k = 0; k < NQ; k++)
            p->q[k].y[i] = h[k] >= 0 ? rec_num(r, h[k]) : NAN;
        if (h[Q_P] < 0) {
            struct atmos_state a;
            struct err e2;
            if (atmos_isa(p->z[i], 0, &a, &e2)) {
                err_set(e, "%s:%ld: z_m %g is outside the ISA range (give p_Pa)", path, line,
                        p->z[i]);
                bad = 1;
                break;
            }
            p->q[Q_P].y[i] = a.p_Pa;
        }
        const char *what = NULL;
        if (i > 0 && !(p->z[i] > p->z[i - 1]))
            what = "z_m must increase from row to row";
        else if (!(p->q[Q_T].y[i] > 0) || !isfinite(p->q[Q_T].y[i]))
            what = "T_K must be positive";
        else if (!(p->q[Q_RH].y[i] >= 0 && p->q[Q_RH].y[i] <= 100))
            what = "rh_pct must be in 0..100";
        else if (!(p->q[Q_P].y[i] > 0) || !isfinite(p->q[Q_P].y[i]))
            what = "p_Pa must be positive";
        else if (!isfinite(p->z[i]) || !isfinite(p->q[Q_VX].y[i]) || !isfinite(p->q[Q_VY].y[i]))
            what = "z_m and the wind must be finite";
        else if (hypot(p->q[Q_VX].y[i], p->q[Q_VY].y[i]) >= 0.5 * atmos_sound_speed(p->q[Q_T].y[i]))
            what = "the wind must be below half the speed of sound";
        if (what) {
            err_set(e, "%s:%ld: %s", path, line, what);
            bad = 1;
            break;
        }
        p->n++;
    }
    rec_close(r);
    if (!bad && st >= 0 && p->n < 2) {
        err_set(e, "%s: an atmosphere profile needs at least two rows", path);
        bad = 1;
    }
    if (bad || st < 0) {
        p->n = p->n ? p->n : 1;
        profile_free(p);
        return NULL;
    }
    p->still = 1;
    for (int k = 0; k < NQ; k++)
        spline_fit(p->z, &p->q[k], p->n);
    for (int i = 0; i < p->n; i++)
        if (p->q[Q_VX].y[i] != 0 || p->q[Q_VY].y[i] != 0) p->still = 0;
    turning_tables(p);
    return p;
}

void profile_free(struct profile *p)
{
    if (!p) return;
    free(p->z);
    free(p->cmax_up);
    for (int k = 0; k < NQ; k++) {
        free(p->q[k].y);
        free(p->q[k].m);
    }
    free(p);
}

int profile_is_homogeneous(const struct profile *p)
{
    return p->n == 0;
}

void profile_range(const struct profile *p, double *z0, double *z1)
{
    *z0 = p->n ? p->z[0] : -INFINITY;
    *z1 = p->n ? p->z[p->n - 1] : INFINITY;
}

void profile_at(const struct profile *p, double z, struct medium *m)
{
    double v[NQ], v1[NQ], v2[NQ];
    profile_values(p, z, v, v1, v2);
    /* c = sqrt(gamma R T): c' = c T'/(2T), c'' = c (T''/(2T) - T'^2/(4T^2)) */
    double c = atmos_sound_speed(v[Q_T]), T = v[Q_T];
    m->c = c;
    m->c1 = c * v1[Q_T] / (2 * T);
    m->c2 = c * (v2[Q_T] / (2 * T) - v1[Q_T] * v1[Q_T] / (4 * T * T));
    m->vx = v[Q_VX], m->vx1 = v1[Q_VX], m->vx2 = v2[Q_VX];
    m->vy = v[Q_VY], m->vy1 = v1[Q_VY], m->vy2 = v2[Q_VY];
    m->rho = v[Q_P] / (R_AIR * T);
}

void profile_air(const struct profile *p, double z, double *T_K, double *p_Pa, double *rh_pct)
{
    double v[NQ], v1[NQ], v2[NQ];
    profile_values(p, z, v, v1, v2);
    *T_K = v[Q_T], *p_Pa = v[Q_P], *rh_pct = fmin(fmax(v[Q_RH], 0), 100);
}

/* The table spacing of the absorption against height [m]: the coefficient
 * varies with T and h on the scale of the profile, so 1 m is ample. */
#define ABS_DZ 1.0

int absorption_init(struct absorption *a, const struct profile *p, double f_Hz)
{
    a->f_Hz = f_Hz;
    a->dz = ABS_DZ;
    if (!p->n) {
        a->z0 = 0, a->n = 1;
        a->a_dBpm = err_xrealloc(NULL, sizeof *a->a_dBpm);
        a->a_dBpm[0] = atmos_absorption_dBpm(f_Hz, p->uni[Q_T], p->uni[Q_P], p->uni[Q_RH]);
        return isfinite(a->a_dBpm[0]) ? 0 : -1;
    }
    a->z0 = p->z[0];
    a->n = (int)ceil((p->z[p->n - 1] - p->z[0]) / ABS_DZ) + 1;
    a->a_dBpm = err_xrealloc(NULL, (size_t)a->n * sizeof *a->a_dBpm);
    for (int i = 0; i < a->n; i++) {
        double T, pa, rh;
        profile_air(p, a->z0 + i * ABS_DZ, &T, &pa, &rh);
        a->a_dBpm[i] = atmos_absorption_dBpm(f_Hz, T, pa, rh);
        if (!isfinite(a->a_dBpm[i])) return -1;
    }
    return 0;
}

void absorption_free(struct absorption *a)
{
    free(a->a_dBpm);
    a->a_dBpm = NULL;
}

double absorption_at(const struct absorption *a, double z)
{
    if (a->n == 1) return a->a_dBpm[0];
    double u = (z - a->z0) / a->dz;
    if (u <= 0) return a->a_dBpm[0];
    if (u >= a->n - 1) return a->a_dBpm[a->n - 1];
    int i = (int)u;
    double f = u - i;
    return (1 - f) * a->a_dBpm[i] + f * a->a_dBpm[i + 1];
}
