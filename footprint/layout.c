/* layout: lattice detection and nearest-neighbour rasters.  See layout.h. */
#include "layout.h"

#include "polygon.h"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A lattice must fill a quarter of its nodes: a sparse lattice (roofs on a
 * 1 m grid among ground receivers every 5 m) would give the sparse
 * receivers cells smaller than the area they stand for. */
static const double MIN_FILL = 0.25;
/* Largest raster of a scattered layout (cells), and the cells per spacing. */
static const double MAX_CELLS = 4e6, CELLS_PER_SPACING = 3;

static void *zalloc(size_t n)
{
    void *p = err_xrealloc(NULL, n ? n : 1);
    memset(p, 0, n ? n : 1);
    return p;
}

static int cmp_double(const void *a, const void *b)
{
    double p = *(const double *)a, q = *(const double *)b;
    return (p > q) - (p < q);
}

/* The lattice of the sorted values v[0..n): first value, step and node
 * count.  Returns 0 if every value is first + k step for a whole k, -1
 * otherwise.  One distinct value gives step 0 and one node. */
static int axis_lattice(const double *v, int n, double *lo, double *step, int *count)
{
    double span = v[n - 1] - v[0], tol = 1e-9 * fmax(1, fmax(fabs(v[0]), fabs(v[n - 1])));
    *lo = v[0];
    *step = 0;
    *count = 1;
    if (span <= tol) return 0;
    double gap = INFINITY;
    for (int i = 1; i < n; i++)
        if (v[i] - v[i - 1] > tol && v[i] - v[i - 1] < gap) gap = v[i] - v[i - 1];
    for (int i = 1; i < n; i++) {
        double k = (v[i] - v[0]) / gap;
        if (fabs(k - nearbyint(k)) > 1e-6) return -1;
    }
    double nodes = nearbyint(span / gap) + 1;
    if (nodes > 1e8) return -1;
    *step = gap;
    *count = (int)nodes;
    return 0;
}

/* Drawing order: roofs over the rest, then the higher, then the first. */
static int drawn_over(const struct rxset *rx, int a, int b)
{
    int ra = rx->surf[a] == SURF_ROOF, rb = rx->surf[b] == SURF_ROOF;
    if (ra != rb) return ra > rb;
    if (rx->z[a] != rx->z[b]) return rx->z[a] > rx->z[b];
    return a < b;
}

static int try_lattice(const struct rxset *rx, const int *idx, int n, struct layout *L)
{
    double *v = err_xrealloc(NULL, (size_t)n * sizeof *v);
    double x0, y0, dx, dy;
    int nx, ny, ok;
    for (int k = 0; k < n; k++)
        v[k] = rx->x[idx[k]];
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    ok = axis_lattice(v, n, &x0, &dx, &nx) == 0;
    for (int k = 0; ok && k < n; k++)
        v[k] = rx->y[idx[k]];
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    ok = ok && axis_lattice(v, n, &y0, &dy, &ny) == 0;
    free(v);
    if (!ok) return -1;
    if (dx == 0) dx = dy > 0 ? dy : 1;
    if (dy == 0) dy = dx;
    if ((double)nx * ny * MIN_FILL > n) return -1;
    L->lattice = 1;
    L->nx = nx, L->ny = ny;
    L->x0 = x0, L->y0 = y0, L->dx = dx, L->dy = dy;
    L->cell = err_xrealloc(NULL, (size_t)nx * ny * sizeof *L->cell);
    memset(L->cell, 0xff, (size_t)nx * ny * sizeof *L->cell);
    for (int k = 0; k < n; k++) {
        int i = idx[k];
        long ci = lround((rx->x[i] - x0) / dx), cj = lround((rx->y[i] - y0) / dy);
        int *c = &L->cell[(size_t)cj * nx + ci];
        if (*c < 0 || drawn_over(rx, i, *c)) *c = i;
    }
    for (size_t c = 0; c < (size_t)nx * ny; c++)
        if (L->cell[c] >= 0) L->area[L->cell[c]] = dx * dy;
    return 0;
}

/* Points in square buckets of side b, for neighbour searches. */
struct buckets {
    double x0, y0, b;
    int nx, ny;
    int *start, *item; /* items of bucket k: item[start[k] .. start[k + 1]) */
};

static void buckets_build(struct buckets *B, const struct rxset *rx, const int *idx, int n,
                          double x0, double y0, double x1, double y1, double b)
{
    /* at most 2^22 buckets: larger ones keep every search correct */
    b = fmax(b, fmax(sqrt((x1 - x0) * (y1 - y0) / 4194304.0), fmax(x1 - x0, y1 - y0) / 4096));
    B->x0 = x0, B->y0 = y0, B->b = b;
    B->nx = (int)floor((x1 - x0) / b) + 1;
    B->ny = (int)floor((y1 - y0) / b) + 1;
    size_t nb = (size_t)B->nx * B->ny;
    B->start = zalloc((nb + 1) * sizeof *B->start);
    B->item = err_xrealloc(NULL, (size_t)(n ? n : 1) * sizeof *B->item);
    int *key = err_xrealloc(NULL, (size_t)(n ? n : 1) * sizeof *key);
    for (int k = 0; k < n; k++) {
        int bi = (int)fmin(B->nx - 1, fmax(0, floor((rx->x[idx[k]] - x0) / b)));
        int bj = (int)fmin(B->ny - 1, fmax(0, floor((rx->y[idx[k]] - y0) / b)));
        key[k] = bj * B->nx + bi;
        B->start[key[k] + 1]++;
    }
    for (size_t k = 0; k < nb; k++)
        B->start[k + 1] += B->start[k];
    int *fill = err_xrealloc(NULL, nb * sizeof *fill);
    memcpy(fill, B->start, nb * sizeof *fill);
    for (int k = 0; k < n; k++)
        B->item[fill[key[k]]++] = idx[k];
    free(fill);
    free(key);
}

static void buckets_free(struct buckets *B)
{
    free(B->start);
    free(B->item);
}

/* The search of ring k of buckets around bucket (ci, cj): the buckets whose
 * Chebyshev distance to it is k.  fn(ctx, point) is called for each point. */
static void ring(const struct buckets *B, int ci, int cj, int k, void (*fn)(void *, int), void *ctx)
{
    for (int j = cj - k; j <= cj + k; j++) {
        if (j < 0 || j >= B->ny) continue;
        int step = (j == cj - k || j == cj + k) ? 1 : 2 * k;
        for (int i = ci - k; i <= ci + k; i += step > 0 ? step : 1) {
            if (i < 0 || i >= B->nx) continue;
            int q = j * B->nx + i;
            for (int s = B->start[q]; s < B->start[q + 1]; s++)
                fn(ctx, B->item[s]);
        }
    }
}

static void bucket_of(const struct buckets *B, double x, double y, int *ci, int *cj)
{
    *ci = (int)fmin(B->nx - 1, fmax(0, floor((x - B->x0) / B->b)));
    *cj = (int)fmin(B->ny - 1, fmax(0, floor((y - B->y0) / B->b)));
}

/* The K nearest distances (> 0: shared positions count once) to a point. */
#define KNN 6
struct knn {
    const struct rxset *rx;
    double x, y, d[KNN];
    int n;
};

static void knn_add(void *ctx, int p)
{
    struct knn *s = ctx;
    double d = hypot(s->rx->x[p] - s->x, s->rx->y[p] - s->y);
    if (!(d > 0) || (s->n == KNN && d >= s->d[KNN - 1])) return;
    int k = s->n < KNN ? s->n++ : KNN - 1;
    while (k > 0 && s->d[k - 1] > d) {
        s->d[k] = s->d[k - 1];
        k--;
    }
    s->d[k] = d;
}

static void knn_search(const struct buckets *B, struct knn *s)
{
    int ci, cj, kmax = B->nx > B->ny ? B->nx : B->ny;
    bucket_of(B, s->x, s->y, &ci, &cj);
    for (int k = 0; k <= kmax; k++) {
        if (s->n == KNN && s->d[KNN - 1] < (k - 1) * B->b) break;
        ring(B, ci, cj, k, knn_add, s);
    }
}

/* The nearest receiver to a cell centre, roofs only or none (want 1, 0), or
 * any (want -1); ties go to the receiver drawn over the other. */
struct nearest {
    const struct rxset *rx;
    double x, y, d;
    int want, who;
};

static void nearest_add(void *ctx, int p)
{
    struct nearest *s = ctx;
    if (s->want >= 0 && (s->rx->surf[p] == SURF_ROOF) != s->want) return;
    double d = hypot(s->rx->x[p] - s->x, s->rx->y[p] - s->y);
    if (d < s->d || (d == s->d && (s->who < 0 || drawn_over(s->rx, p, s->who)))) {
        s->d = d;
        s->who = p;
    }
}

static void nearest_search(const struct buckets *B, struct nearest *s, double reach)
{
    int ci, cj, kmax = B->nx > B->ny ? B->nx : B->ny;
    bucket_of(B, s->x, s->y, &ci, &cj);
    for (int k = 0; k <= kmax && (k - 1) * B->b <= reach; k++) {
        if (s->who >= 0 && s->d < (k - 1) * B->b) break;
        ring(B, ci, cj, k, nearest_add, s);
    }
}

/* Marks the raster cells whose centres lie inside a building outline. */
static unsigned char *building_mask(const struct layout *L, const struct scene_outlines *s)
{
    unsigned char *in = zalloc((size_t)L->nx * L->ny);
    for (int b = 0; b < s->n; b++) {
        const struct outline *o = &s->b[b];
        double box[4];
        polygon_bounds(o->x, o->y, o->n, box);
        int i0 = (int)fmax(0, ceil((box[0] - L->x0) / L->dx)),
            i1 = (int)fmin(L->nx - 1, floor((box[1] - L->x0) / L->dx));
        int j0 = (int)fmax(0, ceil((box[2] - L->y0) / L->dy)),
            j1 = (int)fmin(L->ny - 1, floor((box[3] - L->y0) / L->dy));
        for (int j = j0; j <= j1; j++)
            for (int i = i0; i <= i1; i++)
                if (outline_contains(o, L->x0 + i * L->dx, L->y0 + j * L->dy))
                    in[(size_t)j * L->nx + i] = 1;
    }
    return in;
}

static double median(double *v, int n)
{
    gsl_sort(v, 1, (size_t)n);
    return gsl_stats_median_from_sorted_data(v, 1, (size_t)n);
}

/* Each receiver's reach: the distance to its 6th nearest neighbour (to its
 * farthest if it has fewer), so that the cells follow the local density and
 * a lone receiver far from the others does not spread over the map; the
 * median nearest-neighbour distance sets the raster's cell. */
static void reaches(const struct rxset *rx, const int *idx, int n, const double box[4],
                    const struct layout_opts *o, double *reach, struct layout *L)
{
    double w = box[1] - box[0], h = box[3] - box[2];
    struct buckets B;
    buckets_build(&B, rx, idx, n, box[0], box[2], box[1], box[3],
                  fmax(sqrt(w * h / n), fmax(fmax(w, h) / n, 1e-6)));
    double *first = err_xrealloc(NULL, (size_t)n * sizeof *first), *all = reach + rx->n;
    int m = 0;
    for (int k = 0; k < n; k++) {
        struct knn s = {rx, rx->x[idx[k]], rx->y[idx[k]], {0}, 0};
        knn_search(&B, &s);
        reach[idx[k]] = o->radius > 0 ? o->radius : s.n ? s.d[s.n - 1] : 1;
        if (s.n) first[m++] = s.d[0];
        all[k] = reach[idx[k]];
    }
    buckets_free(&B);
    L->spacing = m ? median(first, m) : 1;
    L->radius = median(all, n);
    free(first);
}

static int scattered(const struct rxset *rx, const int *idx, int n, const struct layout_opts *o,
                     struct layout *L, struct err *e)
{
    double box[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (int k = 0; k < n; k++) {
        box[0] = fmin(box[0], rx->x[idx[k]]), box[1] = fmax(box[1], rx->x[idx[k]]);
        box[2] = fmin(box[2], rx->y[idx[k]]), box[3] = fmax(box[3], rx->y[idx[k]]);
    }
    double *reach = err_xrealloc(NULL, ((size_t)rx->n + (size_t)n) * sizeof *reach), r = 0;
    reaches(rx, idx, n, box, o, reach, L);
    for (int k = 0; k < n; k++) /* the raster reaches as far as any cell */
        r = fmax(r, fmin(reach[idx[k]], fmax(box[1] - box[0], box[3] - box[2]) + L->spacing));
    double w = box[1] - box[0] + 2 * r, h = box[3] - box[2] + 2 * r;
    double finest = L->spacing;
    for (int k = 0; k < n; k++)
        finest = fmin(finest, reach[idx[k]]);
    double cell = fmax(finest / CELLS_PER_SPACING, sqrt(w * h / MAX_CELLS));
    L->nx = (int)ceil(w / cell), L->ny = (int)ceil(h / cell);
    if (L->nx < 1 || L->ny < 1 || (double)L->nx * L->ny > 1.01 * MAX_CELLS + 2 * (L->nx + L->ny)) {
        free(reach);
        return err_set(e, "the raster of %d scattered receivers would be %d x %d cells", n, L->nx,
                       L->ny);
    }
    L->dx = L->dy = cell;
    L->x0 = box[0] - r + cell / 2, L->y0 = box[2] - r + cell / 2;
    L->cell = err_xrealloc(NULL, (size_t)L->nx * L->ny * sizeof *L->cell);
    struct buckets B;
    buckets_build(&B, rx, idx, n, box[0] - r, box[2] - r, box[1] + r, box[3] + r, 2 * L->spacing);
    unsigned char *inside = o->scene && o->scene->n ? building_mask(L, o->scene) : NULL;
    const int nx = L->nx;
#pragma omp parallel for schedule(dynamic, 8)
    for (int j = 0; j < L->ny; j++)
        for (int i = 0; i < nx; i++) {
            size_t c = (size_t)j * nx + i;
            struct nearest s = {rx,       L->x0 + i * cell,        L->y0 + j * cell,
                                INFINITY, inside ? inside[c] : -1, -1};
            nearest_search(&B, &s, r);
            L->cell[c] = s.who >= 0 && s.d <= reach[s.who] ? s.who : -1;
        }
    free(inside);
    free(reach);
    buckets_free(&B);
    for (size_t c = 0; c < (size_t)L->nx * L->ny; c++)
        if (L->cell[c] >= 0) L->area[L->cell[c]] += cell * cell;
    return 0;
}

int layout_build(const struct rxset *rx, const unsigned char *use, const struct layout_opts *o,
                 struct layout *L, struct err *e)
{
    memset(L, 0, sizeof *L);
    int *idx = err_xrealloc(NULL, (size_t)(rx->n ? rx->n : 1) * sizeof *idx), n = 0;
    for (int i = 0; i < rx->n; i++)
        if (use[i]) idx[n++] = i;
    if (!n) {
        free(idx);
        return err_set(e, "no receivers to map (facade receivers are not drawn on a plan)");
    }
    L->n = rx->n;
    L->area = zalloc((size_t)rx->n * sizeof *L->area);
    int rc = 0;
    if (try_lattice(rx, idx, n, L) != 0) rc = scattered(rx, idx, n, o, L, e);
    free(idx);
    if (rc) layout_free(L);
    return rc;
}

void layout_grid(const struct layout *L, const double *v, double *grid)
{
    for (size_t c = 0; c < (size_t)L->nx * L->ny; c++)
        grid[c] = L->cell[c] >= 0 ? v[L->cell[c]] : NAN;
}

void layout_free(struct layout *L)
{
    free(L->cell);
    free(L->area);
    memset(L, 0, sizeof *L);
}
