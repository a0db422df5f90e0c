/* polar: polar/1 tables, their Viterna-Corrigan extension to +-180 deg and
 * their interpolation in (log Re, alpha) (docs/physics.md §3.4-3.5). */
#include "polar.h"

#include "afile.h"
#include "rec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180)
#define POLAR_MIN_POINTS 5
#define CL_ADJ 0.7    /* AirfoilPrep's lift factor beyond 90 deg (asymmetry) */
#define CD_FLOOR 1e-4 /* docs/physics.md §3.5: the extension may give CD < 0 near +-180 */
#define EXT_STEP_DEG                                                                               \
    1 /* spacing of the extension's points: linear interpolation of                                \
         the sin^2 shapes is then good to ~1e-4 */

void polar_free(struct polar *p)
{
    free(p->alpha_rad);
    free(p->cl);
    free(p->cd);
    p->alpha_rad = p->cl = p->cd = NULL;
    p->n = 0;
}

void polar_set_free(struct polar_set *s)
{
    for (int i = 0; i < s->n; i++)
        polar_free(&s->p[i]);
    free(s->p);
    s->p = NULL;
    s->n = 0;
}

void polar_alloc(struct polar *p, int n)
{
    p->n = n;
    p->alpha_rad = err_xrealloc(NULL, (size_t)(n > 0 ? n : 1) * sizeof(double));
    p->cl = err_xrealloc(NULL, (size_t)(n > 0 ? n : 1) * sizeof(double));
    p->cd = err_xrealloc(NULL, (size_t)(n > 0 ? n : 1) * sizeof(double));
}

void polar_set_copy(struct polar_set *dst, const struct polar_set *src)
{
    dst->n = src->n;
    dst->p = err_xrealloc(NULL, (size_t)(src->n ? src->n : 1) * sizeof *dst->p);
    memset(dst->p, 0, (size_t)(src->n ? src->n : 1) * sizeof *dst->p);
    for (int q = 0; q < src->n; q++) {
        const struct polar *from = &src->p[q];
        struct polar *to = &dst->p[q];
        polar_alloc(to, from->n);
        to->re = from->re, to->mach = from->mach;
        memcpy(to->alpha_rad, from->alpha_rad, sizeof(double) * from->n);
        memcpy(to->cl, from->cl, sizeof(double) * from->n);
        memcpy(to->cd, from->cd, sizeof(double) * from->n);
    }
}

/* The columns of polar/1 that bemt reads and writes, in the cache's order. */
enum { P_RE, P_ALPHA, P_CL, P_CD, P_MACH, NPOLAR_COLS };
static const char *const polar_cols[NPOLAR_COLS] = {
    [P_RE] = "re", [P_ALPHA] = "alpha_deg", [P_CL] = "cl", [P_CD] = "cd", [P_MACH] = "mach"};

/* ---- reading ---- */

struct row {
    double re, alpha_deg, cl, cd, mach;
    long line;
};

static int cmp_row(const void *a, const void *b)
{
    const struct row *x = a, *y = b;
    if (x->re != y->re) return x->re < y->re ? -1 : 1;
    if (x->alpha_deg != y->alpha_deg) return x->alpha_deg < y->alpha_deg ? -1 : 1;
    return x->line < y->line ? -1 : x->line > y->line;
}

/* Reads every row; the file is small (a few Re x a few dozen alphas).  The
 * values are in the schema's ranges (lib/rec checks them: re > 0, |alpha|
 * <= 180, cd >= 0, mach in [0, 1)). */
static int read_rows(const char *path, struct row **rows, int *nrows, struct err *e)
{
    struct rec_reader *r = rec_open_path(path, "polar/1", 0, e);
    if (!r) return -1;
    /* the columns of polar/1 (mach optional), units and types from the schema */
    int h[NPOLAR_COLS];
    if (rec_bind_fields(r, polar_cols, P_MACH, REC_REQUIRED, h, e) ||
        rec_bind_field(r, polar_cols[P_MACH], 0, &h[P_MACH], e)) {
        rec_close(r);
        return -1;
    }
    int n = 0, cap = 0, st;
    struct row *w = NULL;
    while ((st = rec_next(r, e)) == 1) {
        if (n == cap) w = err_xrealloc(w, (size_t)(cap = cap ? 2 * cap : 64) * sizeof *w);
        w[n] = (struct row){rec_num(r, h[P_RE]),
                            rec_num(r, h[P_ALPHA]),
                            rec_num(r, h[P_CL]),
                            rec_num(r, h[P_CD]),
                            h[P_MACH] >= 0 ? rec_num(r, h[P_MACH]) : 0,
                            rec_line(r)};
        n++;
    }
    rec_close(r);
    if (st < 0) {
        free(w);
        return -1;
    }
    *rows = w;
    *nrows = n;
    return 0;
}

/* Rows g[0..n) share one Re and are sorted by alpha. */
static int make_polar(const char *path, const struct row *g, int n, struct polar *p, struct err *e)
{
    if (n < POLAR_MIN_POINTS)
        return err_set(e, "%s:%ld: re %g has %d points, at least %d needed", path, g[0].line,
                       g[0].re, n, POLAR_MIN_POINTS);
    for (int i = 1; i < n; i++) {
        if (g[i].alpha_deg == g[i - 1].alpha_deg)
            return err_set(e, "%s:%ld: alpha_deg %g repeats line %ld at re %g", path, g[i].line,
                           g[i].alpha_deg, g[i - 1].line, g[i].re);
        if (g[i].mach != g[0].mach)
            return err_set(e,
                           "%s:%ld: mach %g differs from %g (line %ld) at re %g: one polar "
                           "per Re",
                           path, g[i].line, g[i].mach, g[0].mach, g[0].line, g[i].re);
    }
    polar_alloc(p, n);
    p->re = g[0].re;
    p->mach = g[0].mach;
    for (int i = 0; i < n; i++) {
        p->alpha_rad[i] = g[i].alpha_deg * DEG;
        p->cl[i] = g[i].cl;
        p->cd[i] = g[i].cd;
    }
    return 0;
}

static void name_from_path(const char *path, char *name, size_t size)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    snprintf(name, size, "%s", b);
    char *dot = strrchr(name, '.');
    if (dot && dot != name) *dot = 0;
}

int polar_read(const char *path, struct polar_set *s, struct err *e)
{
    memset(s, 0, sizeof *s);
    struct row *w;
    int n;
    if (read_rows(path, &w, &n, e)) return -1;
    if (n == 0) {
        free(w);
        return err_set(e, "%s: no polar rows", path);
    }
    qsort(w, (size_t)n, sizeof *w, cmp_row);
    int ngroups = 1;
    for (int i = 1; i < n; i++)
        ngroups += w[i].re != w[i - 1].re;
    s->p = err_xrealloc(NULL, (size_t)ngroups * sizeof *s->p);
    memset(s->p, 0, (size_t)ngroups * sizeof *s->p);
    name_from_path(path, s->name, sizeof s->name);
    for (int i = 0, j; i < n; i = j) {
        for (j = i + 1; j < n && w[j].re == w[i].re; j++)
            ;
        if (make_polar(path, w + i, j - i, &s->p[s->n], e)) {
            free(w);
            polar_set_free(s);
            return -1;
        }
        s->n++;
    }
    free(w);
    return 0;
}

/* ---- writing ---- */

static int write_table(FILE *fp, const char *path, const struct polar_set *s, struct err *e)
{
    struct rec_writer *w = rec_writer_new(fp, path, "polar/1", REC_HEADER_FULL);
    int col[NPOLAR_COLS];
    for (int k = 0; k < NPOLAR_COLS; k++)
        if ((col[k] = rec_w_schema_col(w, polar_cols[k], e)) < 0) {
            rec_w_end(w, NULL);
            return -1;
        }
    char hist[200];
    snprintf(hist, sizeof hist, "airfoil %s", s->name);
    rec_w_history(w, NULL, hist);
    int rc = rec_w_begin(w, e);
    for (int i = 0; i < s->n && rc == 0; i++) {
        const struct polar *p = &s->p[i];
        for (int j = 0; j < p->n && rc == 0; j++) {
            double v[NPOLAR_COLS] = {[P_RE] = p->re,
                                     [P_ALPHA] = p->alpha_rad[j] / DEG,
                                     [P_CL] = p->cl[j],
                                     [P_CD] = p->cd[j],
                                     [P_MACH] = p->mach};
            for (int k = 0; k < NPOLAR_COLS; k++)
                rec_w_num(w, col[k], v[k]);
            rc = rec_w_row(w, e);
        }
    }
    struct err e2;
    if (rec_w_end(w, &e2) && rc == 0) rc = e ? (*e = e2, -1) : -1;
    return rc;
}

/* Written to a temporary file beside path, then renamed (lib/afile): a
 * reader (another bemt sharing the cache) never sees half a table, and a
 * failure leaves none. */
int polar_write(const char *path, const struct polar_set *s, struct err *e)
{
    struct afile out;
    if (afile_open(&out, path, e)) return -1;
    if (write_table(out.fp, path, s, e)) {
        afile_discard(&out);
        return -1;
    }
    return afile_close(&out, e);
}

/* ---- Viterna-Corrigan extension (docs/physics.md §3.5) ---- */

struct viterna {
    double cdmax;              /* CD at 90 deg */
    double a_s, cl_s, cd_s;    /* positive stall: the match point */
    double a_lo, cl_lo, cd_lo; /* the first table point kept (negative stall) */
    double A2, B2;
    double dcl_lo, dcd_lo; /* jump at a_lo when the table reaches below -a_s */
};

/* The branch a_s <= a <= 90 deg (Viterna & Corrigan 1982); a is held off 0
 * where the ramps near +-180 deg take CD from it (docs/physics.md §3.5: sin a >= 1e-4). */
static void vc_branch(const struct viterna *v, double a, double *cl, double *cd)
{
    a = fmax(a, 1e-4);
    double s = sin(a), c = cos(a);
    *cl = v->cdmax / 2 * sin(2 * a) + v->A2 * c * c / s;
    *cd = v->cdmax * s * s + v->B2 * c;
}

/* The extension at a outside the kept table [a_lo, a_s]: AirfoilPrep's
 * branches (WISDEM Polar.extrapolate), CD of each branch with the same
 * argument as its CL. */
static void vc_eval(const struct viterna *v, double a, double *cl, double *cd)
{
    if (a > v->a_s) {
        if (a <= M_PI / 2) {
            vc_branch(v, a, cl, cd);
        } else if (a <= M_PI - v->a_s) {
            vc_branch(v, M_PI - a, cl, cd);
            *cl *= -CL_ADJ;
        } else {
            vc_branch(v, M_PI - a, cl, cd);
            *cl = CL_ADJ * v->cl_s * (a - M_PI) / v->a_s;
        }
    } else if (a >= -v->a_s) { /* only when a_lo > -a_s: blend to the table's first point */
        double t = (a + v->a_s) / (v->a_lo + v->a_s);
        *cl = -CL_ADJ * v->cl_s + t * (v->cl_lo + CL_ADJ * v->cl_s);
        *cd = v->cd_s + t * (v->cd_lo - v->cd_s);
    } else if (a >= -M_PI / 2) {
        vc_branch(v, -a, cl, cd);
        *cl *= -CL_ADJ;
        /* a table reaching below -a_s: fade the jump at a_lo out towards -90 deg
         * (WISDEM leaves it; docs/physics.md §3.5) */
        double w = (a + M_PI / 2) / (v->a_lo + M_PI / 2);
        *cl += w * v->dcl_lo;
        *cd += w * v->dcd_lo;
    } else if (a >= -M_PI + v->a_s) {
        vc_branch(v, a + M_PI, cl, cd);
        *cl *= CL_ADJ;
    } else {
        vc_branch(v, a + M_PI, cl, cd);
        *cl = CL_ADJ * v->cl_s * (a + M_PI) / v->a_s;
    }
    *cd = fmax(*cd, CD_FLOOR);
}

/* Match points: the CL maximum if interior, else the last point; the CL
 * minimum (left of it) if interior, else the first point. */
static int find_stall(const struct polar *p, int *lo, int *hi, struct err *e)
{
    int ih = 0;
    for (int i = 1; i < p->n; i++)
        if (p->cl[i] > p->cl[ih]) ih = i;
    int il = 0;
    for (int i = 1; i < ih; i++)
        if (p->cl[i] < p->cl[il]) il = i;
    if (ih == 0 || !(p->alpha_rad[ih] > 0) || !(p->alpha_rad[il] < p->alpha_rad[ih]))
        return err_set(e, "no positive stall to match (largest CL %g at alpha %g deg)", p->cl[ih],
                       p->alpha_rad[ih] / DEG);
    if (p->alpha_rad[ih] >= M_PI / 2 - 1e-6 || p->alpha_rad[il] <= -M_PI / 2 + 1e-6)
        return err_set(e, "the table reaches +-90 deg but not +-180 deg");
    *lo = il;
    *hi = ih;
    return 0;
}

static void setup(struct viterna *v, const struct polar *p, int il, int ih, double ar)
{
    v->cdmax = ar <= 50 ? 1.11 + 0.018 * ar : 2.01;
    for (int i = 0; i < p->n; i++)
        v->cdmax = fmax(v->cdmax, p->cd[i]);
    v->a_s = p->alpha_rad[ih];
    v->cl_s = p->cl[ih];
    v->cd_s = p->cd[ih];
    v->a_lo = p->alpha_rad[il];
    v->cl_lo = p->cl[il];
    v->cd_lo = p->cd[il];
    double s = sin(v->a_s), c = cos(v->a_s);
    v->A2 = (v->cl_s - v->cdmax * s * c) * s / (c * c);
    v->B2 = (v->cd_s - v->cdmax * s * s) / c;
    v->dcl_lo = v->dcd_lo = 0;
    if (v->a_lo < -v->a_s) {
        double cl, cd;
        vc_eval(v, v->a_lo, &cl, &cd);
        v->dcl_lo = v->cl_lo - cl;
        v->dcd_lo = v->cd_lo - cd;
    }
}

/* Appends points of the extension on (a0, a1], EXT_STEP_DEG apart or closer. */
static int add_segment(const struct viterna *v, double a0, double a1, double *a, double *cl,
                       double *cd, int n)
{
    if (!(a1 > a0)) return n;
    int k = (int)ceil((a1 - a0) / (EXT_STEP_DEG * DEG) - 1e-9);
    for (int j = 1; j <= k; j++, n++) {
        a[n] = j == k ? a1 : a0 + (a1 - a0) * j / k;
        vc_eval(v, a[n], &cl[n], &cd[n]);
    }
    return n;
}

int polar_extend(struct polar *p, double ar, struct err *e)
{
    if (p->n < 2) return err_set(e, "%d polar points, cannot extend", p->n);
    if (p->alpha_rad[0] <= -M_PI + 1e-9 && p->alpha_rad[p->n - 1] >= M_PI - 1e-9)
        return 0; /* already a full table */
    if (!(ar > 0)) return err_set(e, "aspect ratio %g: must be positive", ar);
    int il = 0, ih = 0;
    if (find_stall(p, &il, &ih, e)) return -1;
    struct viterna v;
    setup(&v, p, il, ih, ar);
    int cap = (ih - il + 1) + 2 * (int)(360 / EXT_STEP_DEG) + 16;
    double *a = err_xrealloc(NULL, (size_t)cap * sizeof *a);
    double *cl = err_xrealloc(NULL, (size_t)cap * sizeof *cl);
    double *cd = err_xrealloc(NULL, (size_t)cap * sizeof *cd);
    /* -180 itself, then the segments up to the table, the table, the rest */
    int n = 1;
    a[0] = -M_PI;
    vc_eval(&v, a[0], &cl[0], &cd[0]);
    n = add_segment(&v, -M_PI, -M_PI + v.a_s, a, cl, cd, n);
    n = add_segment(&v, -M_PI + v.a_s, -M_PI / 2, a, cl, cd, n);
    n = add_segment(&v, -M_PI / 2, fmin(-v.a_s, v.a_lo), a, cl, cd, n);
    double below = fmin(-v.a_s, v.a_lo);
    n = add_segment(&v, below, v.a_lo, a, cl, cd, n);
    if (n > 0 && a[n - 1] == v.a_lo) n--; /* the table point itself follows */
    for (int i = il; i <= ih; i++, n++) {
        a[n] = p->alpha_rad[i];
        cl[n] = p->cl[i];
        cd[n] = p->cd[i];
    }
    n = add_segment(&v, v.a_s, M_PI / 2, a, cl, cd, n);
    n = add_segment(&v, M_PI / 2, M_PI - v.a_s, a, cl, cd, n);
    n = add_segment(&v, M_PI - v.a_s, M_PI, a, cl, cd, n);
    polar_free(p);
    p->alpha_rad = a;
    p->cl = cl;
    p->cd = cd;
    p->n = n;
    return 0;
}

/* ---- interpolation ---- */

/* Linear in alpha; held at the end values outside the table. */
static void eval_polar(const struct polar *p, double a, double *cl, double *cd)
{
    const double *x = p->alpha_rad;
    if (a <= x[0] || p->n == 1) {
        *cl = p->cl[0], *cd = p->cd[0];
        return;
    }
    if (a >= x[p->n - 1]) {
        *cl = p->cl[p->n - 1], *cd = p->cd[p->n - 1];
        return;
    }
    int lo = 0, hi = p->n - 1; /* x[lo] < a < x[hi] or a == x[lo] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (x[mid] <= a)
            lo = mid;
        else
            hi = mid;
    }
    double t = (a - x[lo]) / (x[hi] - x[lo]);
    *cl = p->cl[lo] + t * (p->cl[hi] - p->cl[lo]);
    *cd = p->cd[lo] + t * (p->cd[hi] - p->cd[lo]);
}

void polar_eval(const struct polar_set *s, double re, double alpha_rad, double *cl, double *cd)
{
    if (s->n == 0) {
        *cl = *cd = NAN;
        return;
    }
    double a = remainder(alpha_rad, 2 * M_PI); /* into [-pi, pi] */
    const struct polar *p = s->p;
    int n = s->n;
    if (!(re > p[0].re) || n == 1) {
        eval_polar(&p[0], a, cl, cd);
        return;
    }
    if (re >= p[n - 1].re) {
        eval_polar(&p[n - 1], a, cl, cd);
        return;
    }
    int k = 0;
    while (k + 2 < n && p[k + 1].re <= re)
        k++;
    double t = log(re / p[k].re) / log(p[k + 1].re / p[k].re);
    double cl0, cd0, cl1, cd1;
    eval_polar(&p[k], a, &cl0, &cd0);
    eval_polar(&p[k + 1], a, &cl1, &cd1);
    *cl = cl0 + t * (cl1 - cl0);
    *cd = cd0 + t * (cd1 - cd0);
}
