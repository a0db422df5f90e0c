/* layout: where each receiver is drawn on a plan map, and the plan area it
 * stands for.
 *
 * The map is a raster of nx x ny cells, cell (i, j) centred on
 * (x0 + i dx, y0 + j dy), each holding one receiver or none.
 *
 * Receivers on a regular lattice (a grid of steps dx, dy, not necessarily
 * full: a grid with holes where buildings stand) get one cell each, their
 * lattice node.  Other layouts are scattered: each raster cell goes to the
 * receiver nearest to its centre (a raster of the Voronoi cells) if one lies
 * within `radius`.  Either way a receiver's area is the plan area of its
 * cells, so areas add up without overlap.
 *
 * Where two receivers share a plan position, the roof receiver is drawn
 * (over the ground one), then the higher.  With building outlines, the
 * scattered cells inside an outline go to roof receivers and the cells
 * outside to the others, so that roof receivers are drawn on their roofs. */
#ifndef FOOTPRINT_LAYOUT_H
#define FOOTPRINT_LAYOUT_H

#include "err.h"
#include "outline.h"
#include "rxset.h"

struct layout {
    int lattice; /* 1: a regular lattice; 0: scattered */
    int nx, ny;
    double x0, y0, dx, dy;
    int *cell;      /* nx * ny, row j = 0 at the smallest y: receiver or -1 */
    int n;          /* receivers */
    double *area;   /* per receiver: plan area of its cells [m2] */
    double radius;  /* scattered: the largest distance from a cell centre to its receiver */
    double spacing; /* scattered: the median distance between neighbouring receivers */
};

struct layout_opts {
    double radius; /* scattered: 0 for the default, 2 x the median neighbour distance */
    const struct scene_outlines *scene; /* or NULL */
};

/* Lays out the receivers of rx with use[i] != 0 (the others get no cell and
 * area 0).  Returns 0, or -1 with e set (no receiver to map, a raster too
 * large). */
int layout_build(const struct rxset *rx, const unsigned char *use, const struct layout_opts *o,
                 struct layout *L, struct err *e);

/* The raster of the values v (one per receiver): grid[c] = v[cell[c]], NaN in
 * cells without a receiver. */
void layout_grid(const struct layout *L, const double *v, double *grid);

void layout_free(struct layout *L);

#endif
