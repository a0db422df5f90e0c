/* xfoil_files: the files of bemt's XFOIL driver: the cache of polars (a
 * file a job, named by a key of what makes its polar) and XFOIL's polar file
 * read into a polar.  See xfoil_int.h. */
#include "xfoil_int.h"

#include "num.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define DEG (M_PI / 180)
#define MIN_POINTS 5
/* Part of the cache key: change it whenever the script or the parsing
 * changes what a polar holds. */
#define SCRIPT_VERSION                                                                             \
    "vtolnoise xfoil script 1: PLOP G F, LOAD, PANE, OPER, VISC, MACH, "                           \
    "VPAR N, ITER, PACC, ASEQ 0..max, INIT, ASEQ -step..min"

/* ---- cache key: 64-bit FNV-1a ---- */

static uint64_t fnv_bytes(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 0x100000001b3ULL;
    return h;
}

/* the exact bits, byte by byte from the low end, whatever the host order */
static uint64_t fnv_u64(uint64_t h, uint64_t u)
{
    for (int k = 0; k < 8; k++)
        h = (h ^ ((u >> (8 * k)) & 0xff)) * 0x100000001b3ULL;
    return h;
}

static uint64_t fnv_double(uint64_t h, double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return fnv_u64(h, u);
}

static uint64_t job_key(const struct settings *st, const struct xfoil_job *j)
{
    uint64_t h = fnv_bytes(0xcbf29ce484222325ULL, SCRIPT_VERSION, sizeof SCRIPT_VERSION);
    h = fnv_u64(h, (uint64_t)j->n);
    for (int i = 0; i < j->n; i++)
        h = fnv_double(fnv_double(h, j->x[i]), j->y[i]);
    double v[] = {j->re, j->mach, st->ncrit, st->iter, st->amin, st->amax, st->astep};
    for (size_t k = 0; k < sizeof v / sizeof *v; k++)
        h = fnv_double(h, v[k]);
    return h;
}

void xfoil_sanitize(const char *name, char *out, size_t size)
{
    size_t n = 0;
    for (const char *p = name ? name : ""; *p && n + 1 < size; p++)
        out[n++] = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                           (*p >= '0' && *p <= '9') || *p == '-' || *p == '_' || *p == '.'
                       ? *p
                       : '_';
    out[n] = 0;
    if (n == 0) snprintf(out, size, "airfoil");
}

void xfoil_cache_path(const struct settings *st, const struct xfoil_job *j, char *out, size_t size)
{
    char san[41];
    xfoil_sanitize(j->name, san, sizeof san);
    snprintf(out, size, "%s/%s.re%.6g.%016llx.ecsv", st->cache, san, j->re,
             (unsigned long long)job_key(st, j));
}

/* 1 with j->polar filled if the cache holds this job's polar */
int xfoil_cache_read(const char *path, struct xfoil_job *j)
{
    if (access(path, R_OK) != 0) return 0;
    struct polar_set s;
    struct err e;
    if (polar_read(path, &s, &e) != 0) {
        err_warn("%s (ignored: XFOIL runs again)", e.msg);
        return 0;
    }
    if (s.n != 1 || s.p[0].re != j->re || s.p[0].mach != j->mach) {
        err_warn("%s: not the polar of %s at Re %g (ignored: XFOIL runs again)", path, j->name,
                 j->re);
        polar_set_free(&s);
        return 0;
    }
    j->polar = s.p[0];
    free(s.p);
    return 1;
}

int xfoil_sweep_points(const struct settings *st)
{
    return (int)lround(st->amax / st->astep) + 1 +
           (int)lround((-st->amin - st->astep) / st->astep) + 1;
}

/* ---- reading XFOIL's polar file ---- */

static int cmp_point(const void *a, const void *b)
{
    const struct xfoil_point *x = a, *y = b;
    return (x->alpha_deg > y->alpha_deg) - (x->alpha_deg < y->alpha_deg);
}

/* Rows after the "------" line: alpha CL CD CDp CM ... */
int xfoil_parse_pol(const char *path, struct xfoil_point **pts, int *npts, struct err *e)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return err_set(e, "XFOIL wrote no polar file");
    char line[512];
    int table = 0, n = 0, cap = 0, rc = 0;
    struct xfoil_point *p = NULL;
    while (rc == 0 && fgets(line, sizeof line, fp)) {
        char *s = line + strspn(line, " \t");
        if (!table) {
            table = strncmp(s, "------", 6) == 0;
            continue;
        }
        char copy[80];
        snprintf(copy, sizeof copy, "%.*s", (int)strcspn(s, "\r\n"), s);
        if (!*copy) continue;
        double v[3];
        int k = 0;
        for (char *save, *tok = strtok_r(s, " \t\r\n", &save); tok && k < 3;
             tok = strtok_r(NULL, " \t\r\n", &save), k++)
            if (num_parse_double(tok, strlen(tok), &v[k]) != NUM_OK) break;
        if (k < 3)
            rc = err_set(e, "unreadable polar row '%s'", copy);
        else if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2]))
            rc = err_set(e, "NaN in XFOIL's polar (alpha %g: CL %g, CD %g; bad geometry?)", v[0],
                         v[1], v[2]);
        else {
            if (n == cap) p = err_xrealloc(p, (size_t)(cap = cap ? 2 * cap : 64) * sizeof *p);
            p[n++] = (struct xfoil_point){v[0], v[1], v[2]};
        }
    }
    fclose(fp);
    if (rc == 0 && !table) rc = err_set(e, "XFOIL's polar file has no table");
    if (rc) {
        free(p);
        return -1;
    }
    *pts = p;
    *npts = n;
    return 0;
}

/* Sorted, duplicates dropped, then: enough points, CL rising through the
 * linear range around 0 (a bad contour converges to nonsense there). */
int xfoil_make_polar(const struct settings *st, struct xfoil_point *p, int n, struct xfoil_job *j,
                     struct err *e)
{
    qsort(p, (size_t)n, sizeof *p, cmp_point);
    int m = 0;
    for (int i = 0; i < n; i++) {
        double k = p[i].alpha_deg / st->astep; /* the retry's half steps are dropped */
        if (fabs(k - round(k)) > 1e-3) continue;
        if (m == 0 || p[i].alpha_deg != p[m - 1].alpha_deg) p[m++] = p[i];
    }
    int want = xfoil_sweep_points(st);
    if (m < MIN_POINTS)
        return err_set(e, "only %d of %d points converged (at least %d needed)", m, want,
                       MIN_POINTS);
    double lin = fmax(5, st->astep) + 1e-9;
    int in_range = 0;
    for (int i = 0; i < m; i++) {
        if (fabs(p[i].alpha_deg) > lin) continue;
        if (in_range++ && !(p[i].cl > p[i - 1].cl))
            return err_set(e, "CL falls from %g to %g between %g and %g deg", p[i - 1].cl, p[i].cl,
                           p[i - 1].alpha_deg, p[i].alpha_deg);
    }
    if (in_range < 2)
        return err_set(e, "%d converged points within +-%g deg (2 needed)", in_range, lin);
    polar_alloc(&j->polar, m);
    j->polar.re = j->re;
    j->polar.mach = j->mach;
    for (int i = 0; i < m; i++) {
        j->polar.alpha_rad[i] = p[i].alpha_deg * DEG;
        j->polar.cl[i] = p[i].cl;
        j->polar.cd[i] = p[i].cd;
    }
    j->failed_points = want - m;
    return 0;
}
