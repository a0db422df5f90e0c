/* rxindex: a uniform grid over the receivers' horizontal extent, so that a
 * beam segment visits only the receivers within its reach, not all of them
 * (docs/physics.md §5.8).  Each cell keeps its receivers (in their index order)
 * and their height range. */
#ifndef BEAMTRACE_RXINDEX_H
#define BEAMTRACE_RXINDEX_H

#include "frame.h"

struct rxindex {
    int nx, ny;
    double x0, y0, h; /* origin and cell size [m] */
    int *start;       /* nx ny + 1 offsets into idx */
    int *idx;         /* receiver indices, cell by cell */
    float *zlo, *zhi; /* height range of each cell */
    double box[6];    /* x0 x1 y0 y1 z0 z1 of all receivers */
    const vec3 *p;    /* the receivers' positions (not owned) */
    int n;
};

/* Builds the index over n positions (n may be 0). */
void rxindex_build(struct rxindex *ix, const vec3 *p, int n);
void rxindex_free(struct rxindex *ix);

/* The receivers that may lie in the slab lo <= (x - o).u <= hi (u a unit
 * vector) within the axis-aligned box bmin..bmax: calls visit(ctx, i) for each
 * in increasing cell order and, inside a cell, increasing index. */
void rxindex_query(const struct rxindex *ix, vec3 bmin, vec3 bmax, vec3 o, vec3 u, double lo,
                   double hi, void (*visit)(void *ctx, int i), void *ctx);

#endif
