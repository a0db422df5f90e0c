/* scene_dem: terrain from an ESRI ASCII grid (ncols, nrows, xllcorner or
 * xllcenter, yllcorner or yllcenter, cellsize, NODATA_value; rows north to
 * south).  The values are heights at the cell centres; the terrain is the
 * surface through them, linear on the two triangles of each cell. */
#include "scene_int.h"

#include "num.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

char *scene_read_text(const char *path, struct err *e)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        err_set(e, "%s: %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0, got;
    char *b = err_xrealloc(NULL, cap + 1);
    while ((got = fread(b + n, 1, cap - n, fp)) > 0)
        if ((n += got) == cap) b = err_xrealloc(b, (cap *= 2) + 1);
    int bad = ferror(fp) ? errno : 0;
    fclose(fp);
    if (bad) {
        free(b);
        err_set(e, "%s: %s", path, strerror(bad));
        return NULL;
    }
    b[n] = '\0';
    if (strlen(b) != n) {
        free(b);
        err_set(e, "%s: not a text file (a NUL byte)", path);
        return NULL;
    }
    return b;
}

/* White-space separated words with their line. */
struct words {
    const char *p;
    long line;
    const char *w; /* the current word, wn bytes */
    size_t wn;
};

static int next_word(struct words *ws)
{
    for (; *ws->p && isspace((unsigned char)*ws->p); ws->p++)
        if (*ws->p == '\n') ws->line++;
    if (!*ws->p) return 0;
    ws->w = ws->p;
    while (*ws->p && !isspace((unsigned char)*ws->p))
        ws->p++;
    ws->wn = (size_t)(ws->p - ws->w);
    return 1;
}

static int word_num(const char *path, const struct words *ws, const char *what, double *out,
                    struct err *e)
{
    if (num_parse_double(ws->w, ws->wn, out) != NUM_OK || !isfinite(*out))
        return err_set(e, "%s:%ld: %s: not a number: '%.*s'", path, ws->line, what,
                       (int)(ws->wn > 40 ? 40 : ws->wn), ws->w);
    return 0;
}

enum { H_NCOLS, H_NROWS, H_XLL, H_YLL, H_CELL, H_NODATA, H_N };

/* The header: key value lines until the first number; line[] gets the line
 * of each key. */
static int read_header(const char *path, struct words *ws, double h[H_N], long line[H_N], int *xc,
                       int *yc, struct err *e)
{
    static const char *keys[] = {"ncols", "nrows", "xll", "yll", "cellsize", "nodata_value"};
    int seen[H_N] = {0};
    for (;;) {
        const char *save = ws->p;
        long save_line = ws->line;
        if (!next_word(ws)) return err_set(e, "%s:%ld: the grid has no values", path, ws->line);
        if (!isalpha((unsigned char)ws->w[0]) ||
            (ws->wn == 3 && strncasecmp(ws->w, "nan", 3) == 0)) {
            ws->p = save; /* the first value */
            ws->line = save_line;
            break;
        }
        int k = -1, centre = 0;
        for (int i = 0; i < H_N && k < 0; i++) {
            size_t kl = strlen(keys[i]);
            if (i == H_XLL || i == H_YLL) {
                if (ws->wn == 9 && strncasecmp(ws->w, keys[i], 3) == 0 &&
                    (strncasecmp(ws->w + 3, "corner", 6) == 0 ||
                     (centre = strncasecmp(ws->w + 3, "center", 6) == 0)))
                    k = i;
            } else if (ws->wn == kl && strncasecmp(ws->w, keys[i], kl) == 0) {
                k = i;
            }
        }
        if (k < 0)
            return err_set(e,
                           "%s:%ld: unknown header key '%.*s' (ncols, nrows, xllcorner or "
                           "xllcenter, yllcorner or yllcenter, cellsize, NODATA_value)",
                           path, ws->line, (int)(ws->wn > 40 ? 40 : ws->wn), ws->w);
        if (seen[k])
            return err_set(e, "%s:%ld: '%.*s' is set twice", path, ws->line, (int)ws->wn, ws->w);
        seen[k] = 1;
        if (k == H_XLL) *xc = centre;
        if (k == H_YLL) *yc = centre;
        char key[16];
        snprintf(key, sizeof key, "%.*s", (int)ws->wn, ws->w);
        line[k] = ws->line;
        if (!next_word(ws) || ws->line != line[k])
            return err_set(e, "%s:%ld: '%s' has no value", path, line[k], key);
        if (word_num(path, ws, key, &h[k], e)) return -1;
    }
    for (int k = 0; k < H_NODATA; k++)
        if (!seen[k])
            return err_set(e, "%s:%ld: the header lacks %s", path, ws->line,
                           k == H_XLL   ? "xllcorner or xllcenter"
                           : k == H_YLL ? "yllcorner or yllcenter"
                                        : keys[k]);
    if (!seen[H_NODATA]) h[H_NODATA] = NAN;
    for (int k = 0; k < 2; k++)
        if (!(h[k] >= 2) || h[k] != floor(h[k]) || h[k] > 1e5)
            return err_set(e, "%s:%ld: %s %g: must be a whole number from 2 to 100000", path,
                           line[k], keys[k], h[k]);
    if (!(h[H_CELL] >= SCENE_CELL_MIN_M))
        return err_set(e, "%s:%ld: cellsize %g m: below %g m (finer is no terrain)", path,
                       line[H_CELL], h[H_CELL], SCENE_CELL_MIN_M);
    if (h[H_NCOLS] * h[H_NROWS] > 5e7)
        return err_set(e, "%s:%ld: %g x %g values: more than 5e7", path, line[H_NCOLS], h[H_NCOLS],
                       h[H_NROWS]);
    /* the nodes, as dem_read places them, inside the limits */
    for (int k = 0; k < 2; k++) {
        int centre = k ? *yc : *xc;
        double lo = h[H_XLL + k] + (centre ? 0 : 0.5 * h[H_CELL]), hi = lo + (h[k] - 1) * h[H_CELL];
        if (!(fabs(lo) <= SCENE_COORD_MAX_M && fabs(hi) <= SCENE_COORD_MAX_M))
            return err_set(e,
                           "%s:%ld: %cll%s %g: the grid's %c runs from %g to %g m, beyond "
                           "+-%g m",
                           path, line[H_XLL + k], "xy"[k], centre ? "center" : "corner",
                           h[H_XLL + k], "xy"[k], lo, hi, SCENE_COORD_MAX_M);
    }
    return 0;
}

int dem_read(const char *path, struct dem *g, struct err *e)
{
    double cells;
    return dem_read_limited(path, g, INFINITY, &cells, e);
}

int dem_read_limited(const char *path, struct dem *g, double max_cells, double *cells,
                     struct err *e)
{
    memset(g, 0, sizeof *g);
    *cells = 0;
    char *text = scene_read_text(path, e);
    if (!text) return -1;
    struct words ws = {text, 1, NULL, 0};
    double h[H_N];
    long line[H_N] = {0};
    int xc = 0, yc = 0;
    if (read_header(path, &ws, h, line, &xc, &yc, e)) {
        free(text);
        return -1;
    }
    if (h[H_NCOLS] * h[H_NROWS] > max_cells) { /* the work limit: before the grid is made */
        *cells = h[H_NCOLS] * h[H_NROWS];
        err_set(e, "%s:%ld: %g x %g terrain cells", path, line[H_NCOLS], h[H_NCOLS], h[H_NROWS]);
        free(text);
        return -1;
    }
    int nx = (int)h[H_NCOLS], ny = (int)h[H_NROWS];
    double d = h[H_CELL];
    g->nx = nx;
    g->ny = ny;
    g->d = d;
    g->x0 = h[H_XLL] + (xc ? 0 : 0.5 * d);
    g->y0 = h[H_YLL] + (yc ? 0 : 0.5 * d);
    g->z = err_xrealloc(NULL, (size_t)nx * (size_t)ny * sizeof *g->z);
    long n = (long)nx * ny, k = 0, last = ws.line;
    int st = 0;
    for (; k < n && st == 0; k++) {
        int row = (int)(k / nx), col = (int)(k % nx); /* row 0: the north */
        if (!next_word(&ws)) {
            st = err_set(e,
                         "%s:%ld: the grid ends after %ld of its %ld values (row %d, column %d "
                         "missing)",
                         path, last, k, n, row + 1, col + 1);
            break;
        }
        last = ws.line;
        double z;
        char what[64];
        snprintf(what, sizeof what, "row %d, column %d", row + 1, col + 1);
        if (word_num(path, &ws, what, &z, e))
            st = -1;
        else if (z == h[H_NODATA])
            st = err_set(e, "%s:%ld: row %d, column %d: NODATA: the terrain must be complete", path,
                         ws.line, row + 1, col + 1);
        else if (!(fabs(z) <= SCENE_Z_MAX_M))
            st = err_set(e, "%s:%ld: row %d, column %d: the height %g m is outside [-%g, %g]", path,
                         ws.line, row + 1, col + 1, z, SCENE_Z_MAX_M, SCENE_Z_MAX_M);
        else
            g->z[(size_t)(ny - 1 - row) * (size_t)nx + (size_t)col] = z;
    }
    if (st == 0 && next_word(&ws))
        st =
            err_set(e, "%s:%ld: more than the %d x %d values of the header", path, ws.line, nx, ny);
    free(text);
    if (st) {
        free(g->z);
        memset(g, 0, sizeof *g);
    }
    return st;
}

/* The cell (i, j) and the position (fu, fv) in it of (x, y), clamped to the
 * grid (outside, the nearest edge value). */
static void locate(const struct dem *g, double x, double y, int *i, int *j, double *fu, double *fv)
{
    double u = fmin(fmax((x - g->x0) / g->d, 0), g->nx - 1);
    double v = fmin(fmax((y - g->y0) / g->d, 0), g->ny - 1);
    *i = (int)fmin(floor(u), g->nx - 2);
    *j = (int)fmin(floor(v), g->ny - 2);
    *fu = u - *i;
    *fv = v - *j;
}

double dem_z(const struct dem *g, double x, double y)
{
    int i, j;
    double fu, fv;
    locate(g, x, y, &i, &j, &fu, &fv);
    const double *z = g->z + (size_t)j * g->nx + i;
    double z00 = z[0], z10 = z[1], z01 = z[g->nx], z11 = z[g->nx + 1];
    if (fu >= fv) return z00 + fu * (z10 - z00) + fv * (z11 - z10);
    return z00 + fv * (z01 - z00) + fu * (z11 - z01);
}

/* The node coordinates of the terrain mesh along one axis, with the grid
 * index each takes its height from: the grid's, and one more at each side
 * of [lo, hi] where it reaches past the grid (the aprons, at the edge
 * heights, as dem_z has them). */
static int axis(double x0, double d, int n, double lo, double hi, double *out, int *src)
{
    int k = 0;
    if (lo < x0) out[k] = lo, src[k++] = 0;
    for (int i = 0; i < n; i++)
        out[k] = x0 + i * d, src[k++] = i;
    if (hi > x0 + (n - 1) * d) out[k] = hi, src[k++] = n - 1;
    return k;
}

void dem_triangulate(struct scene *s, int mat)
{
    const struct dem *g = &s->dem;
    double *xs = err_xrealloc(NULL, (size_t)(g->nx + 2) * sizeof *xs);
    double *ys = err_xrealloc(NULL, (size_t)(g->ny + 2) * sizeof *ys);
    int *is = err_xrealloc(NULL, (size_t)(g->nx + g->ny + 4) * sizeof *is), *js = is + g->nx + 2;
    int mx = axis(g->x0, g->d, g->nx, s->domain[0], s->domain[1], xs, is);
    int my = axis(g->y0, g->d, g->ny, s->domain[2], s->domain[3], ys, js);
    struct tris *tr = &s->tr;
    int v0 = tr->nv;
    s->dem_t0 = tr->nt;
    s->dem_mx = mx;
    s->dem_my = my;
    s->dem_xs = xs;
    s->dem_ys = ys;
    for (int j = 0; j < my; j++)
        for (int i = 0; i < mx; i++)
            tris_vertex(tr, xs[i], ys[j], g->z[(size_t)js[j] * g->nx + is[i]]);
    for (int j = 0; j + 1 < my; j++)
        for (int i = 0; i + 1 < mx; i++) { /* along the (i, j)-(i+1, j+1) diagonal, facing up */
            int a = v0 + j * mx + i, b = a + 1, c = a + mx + 1, d = a + mx;
            tris_add(tr, a, b, c, SURF_GROUND, mat, -1);
            tris_add(tr, a, c, d, SURF_GROUND, mat, -1);
        }
    free(is);
}

/* The cell of the node lines xs[0..n) that holds x (clamped to the mesh). */
static int cell_of(const double *xs, int n, double x)
{
    int lo = 0, hi = n - 1; /* xs[lo] <= x < xs[hi], narrowed */
    if (x <= xs[0]) return 0;
    if (x >= xs[n - 1]) return n - 2;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (xs[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

int dem_first(const struct scene *s, vec3 org, vec3 dir, double tmin, double tmax, double *t)
{
    if (!s->dem.z || !isfinite(tmax)) return -1;
    vec3 end = v3_add(org, v3_scale(dir, tmax));
    int i0 = cell_of(s->dem_xs, s->dem_mx, fmin(org.x, end.x)),
        i1 = cell_of(s->dem_xs, s->dem_mx, fmax(org.x, end.x));
    int j0 = cell_of(s->dem_ys, s->dem_my, fmin(org.y, end.y)),
        j1 = cell_of(s->dem_ys, s->dem_my, fmax(org.y, end.y));
    int best = -1;
    double bt = INFINITY;
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++)
            for (int h = 0; h < 2; h++) {
                int k = s->dem_t0 + 2 * (j * (s->dem_mx - 1) + i) + h;
                double tk;
                if (tris_ray(&s->tr, k, org, dir, TRIS_EDGE_TOL, &tk) && tk > tmin && tk <= tmax &&
                    tk < bt) {
                    bt = tk;
                    best = k;
                }
            }
    if (best >= 0) *t = bt;
    return best;
}

static void range_add(const struct dem *g, double x, double y, double *lo, double *hi)
{
    double z = dem_z(g, x, y);
    *lo = fmin(*lo, z);
    *hi = fmax(*hi, z);
}

/* The crossings of the segment a b with the lines the terrain bends on: u,
 * v and u - v whole numbers, (u, v) the grid coordinates. */
static void range_edge(const struct dem *g, const double *a, const double *b, double *lo,
                       double *hi)
{
    double ua = (a[0] - g->x0) / g->d, va = (a[1] - g->y0) / g->d;
    double du = (b[0] - a[0]) / g->d, dv = (b[1] - a[1]) / g->d;
    double f0[3] = {ua, va, ua - va}, df[3] = {du, dv, du - dv};
    for (int k = 0; k < 3; k++) {
        if (df[k] == 0) continue;
        double f1 = f0[k] + df[k];
        /* only the lines inside the grid bend it (outside, u and v are clamped) */
        double cl = k == 0   ? 0
                    : k == 1 ? 0
                             : -(g->ny - 1),
               ch = k == 0   ? g->nx - 1
                    : k == 1 ? g->ny - 1
                             : g->nx - 1;
        double from = fmax(ceil(fmin(f0[k], f1)), cl), to = fmin(floor(fmax(f0[k], f1)), ch);
        for (double L = from; L <= to; L++) {
            double t = (L - f0[k]) / df[k];
            range_add(g, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), lo, hi);
        }
    }
}

void dem_range_over(const struct dem *g, const double (*poly)[2], int n, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    double bl[2] = {INFINITY, INFINITY}, bh[2] = {-INFINITY, -INFINITY};
    for (int k = 0; k < n; k++) {
        range_add(g, poly[k][0], poly[k][1], lo, hi);
        range_edge(g, poly[k], poly[(k + 1) % n], lo, hi);
        for (int j = 0; j < 2; j++) {
            bl[j] = fmin(bl[j], poly[k][j]);
            bh[j] = fmax(bh[j], poly[k][j]);
        }
    }
    int i0 = (int)fmax(0, ceil((bl[0] - g->x0) / g->d)),
        i1 = (int)fmin(g->nx - 1, floor((bh[0] - g->x0) / g->d));
    int j0 = (int)fmax(0, ceil((bl[1] - g->y0) / g->d)),
        j1 = (int)fmin(g->ny - 1, floor((bh[1] - g->y0) / g->d));
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            double x = g->x0 + i * g->d, y = g->y0 + j * g->d;
            if (poly_contains(poly, n, x, y)) range_add(g, x, y, lo, hi);
        }
}
