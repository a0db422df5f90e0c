/* rxindex: the receivers' grid (see rxindex.h). */
#include "rxindex.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* About this many receivers a cell. */
#define PER_CELL 4.0

void rxindex_build(struct rxindex *ix, const vec3 *p, int n)
{
    memset(ix, 0, sizeof *ix);
    ix->p = p;
    ix->n = n;
    double *b = ix->box;
    b[0] = b[2] = b[4] = INFINITY;
    b[1] = b[3] = b[5] = -INFINITY;
    for (int i = 0; i < n; i++) {
        b[0] = fmin(b[0], p[i].x), b[1] = fmax(b[1], p[i].x);
        b[2] = fmin(b[2], p[i].y), b[3] = fmax(b[3], p[i].y);
        b[4] = fmin(b[4], p[i].z), b[5] = fmax(b[5], p[i].z);
    }
    if (n == 0) {
        ix->nx = ix->ny = 0;
        ix->start = memset(err_xrealloc(NULL, sizeof *ix->start), 0, sizeof *ix->start);
        return;
    }
    double wx = b[1] - b[0], wy = b[3] - b[2], w = fmax(fmax(wx, wy), 1e-3);
    /* cells of about PER_CELL receivers over the occupied area (a line of
     * receivers counts as a strip one cell wide) */
    double h = sqrt(fmax(wx, w / 1e3) * fmax(wy, w / 1e3) * PER_CELL / n);
    if (fmax(wx, wy) / h > 4096) h = fmax(wx, wy) / 4096;
    h = fmax(h, 1e-3);
    ix->h = h;
    ix->x0 = b[0], ix->y0 = b[2];
    ix->nx = (int)floor(wx / h) + 1;
    ix->ny = (int)floor(wy / h) + 1;
    size_t nc = (size_t)ix->nx * ix->ny;
    ix->start =
        memset(err_xrealloc(NULL, (nc + 1) * sizeof *ix->start), 0, (nc + 1) * sizeof *ix->start);
    ix->idx = err_xrealloc(NULL, (size_t)n * sizeof *ix->idx);
    ix->zlo = err_xrealloc(NULL, nc * sizeof *ix->zlo);
    ix->zhi = err_xrealloc(NULL, nc * sizeof *ix->zhi);
    int *cell = err_xrealloc(NULL, (size_t)n * sizeof *cell);
    for (size_t c = 0; c < nc; c++)
        ix->zlo[c] = INFINITY, ix->zhi[c] = -INFINITY;
    for (int i = 0; i < n; i++) {
        int cx = (int)floor((p[i].x - ix->x0) / h), cy = (int)floor((p[i].y - ix->y0) / h);
        cx = cx < 0 ? 0 : cx >= ix->nx ? ix->nx - 1 : cx;
        cy = cy < 0 ? 0 : cy >= ix->ny ? ix->ny - 1 : cy;
        cell[i] = cy * ix->nx + cx;
        ix->start[cell[i] + 1]++;
        ix->zlo[cell[i]] = fminf(ix->zlo[cell[i]], (float)p[i].z);
        ix->zhi[cell[i]] = fmaxf(ix->zhi[cell[i]], (float)p[i].z);
    }
    for (size_t c = 0; c < nc; c++)
        ix->start[c + 1] += ix->start[c];
    int *fill = memset(err_xrealloc(NULL, nc * sizeof *fill), 0, nc * sizeof *fill);
    for (int i = 0; i < n; i++)
        ix->idx[ix->start[cell[i]] + fill[cell[i]]++] = i;
    free(fill);
    free(cell);
}

void rxindex_free(struct rxindex *ix)
{
    free(ix->start);
    free(ix->idx);
    free(ix->zlo);
    free(ix->zhi);
    memset(ix, 0, sizeof *ix);
}

void rxindex_query(const struct rxindex *ix, vec3 bmin, vec3 bmax, vec3 o, vec3 u, double lo,
                   double hi, void (*visit)(void *ctx, int i), void *ctx)
{
    if (!ix->n || bmax.x < ix->box[0] || bmin.x > ix->box[1] || bmax.y < ix->box[2] ||
        bmin.y > ix->box[3] || bmax.z < ix->box[4] || bmin.z > ix->box[5])
        return;
    double h = ix->h;
    int cx0 = (int)floor((bmin.x - ix->x0) / h), cx1 = (int)floor((bmax.x - ix->x0) / h);
    int cy0 = (int)floor((bmin.y - ix->y0) / h), cy1 = (int)floor((bmax.y - ix->y0) / h);
    cx0 = cx0 < 0 ? 0 : cx0, cy0 = cy0 < 0 ? 0 : cy0;
    cx1 = cx1 >= ix->nx ? ix->nx - 1 : cx1, cy1 = cy1 >= ix->ny ? ix->ny - 1 : cy1;
    /* a cell's horizontal half extents projected on u */
    double ph = 0.5 * h * (fabs(u.x) + fabs(u.y));
    for (int cy = cy0; cy <= cy1; cy++) {
        for (int cx = cx0; cx <= cx1; cx++) {
            int c = cy * ix->nx + cx;
            if (ix->start[c] == ix->start[c + 1] || ix->zhi[c] < bmin.z || ix->zlo[c] > bmax.z)
                continue;
            double zc = 0.5 * ((double)ix->zlo[c] + ix->zhi[c]);
            double pz = 0.5 * ((double)ix->zhi[c] - ix->zlo[c]) * fabs(u.z);
            vec3 cc = v3(ix->x0 + (cx + 0.5) * h, ix->y0 + (cy + 0.5) * h, zc);
            double sc = v3_dot(v3_sub(cc, o), u);
            if (sc + ph + pz < lo || sc - ph - pz > hi) continue;
            for (int k = ix->start[c]; k < ix->start[c + 1]; k++) {
                int i = ix->idx[k];
                vec3 q = ix->p[i];
                double sq = v3_dot(v3_sub(q, o), u);
                if (sq < lo || sq > hi || q.x < bmin.x || q.x > bmax.x || q.y < bmin.y ||
                    q.y > bmax.y || q.z < bmin.z || q.z > bmax.z)
                    continue;
                visit(ctx, i);
            }
        }
    }
}
