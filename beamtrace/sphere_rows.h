/* sphere_rows: the rows of sphere/1 of one source and harmonic at a waypoint
 * (a channel) as the noise sphere the beams start from. */
#ifndef BEAMTRACE_SPHERE_ROWS_H
#define BEAMTRACE_SPHERE_ROWS_H

#include "launch.h"

#include <complex.h>

/* Why a channel's rows are not a sphere. */
struct sphere_rows_fault {
    enum { ROWS_NOT_GRID, ROWS_TWICE, ROWS_HOLE } kind;
    const char *why;         /* ROWS_NOT_GRID: what is wrong with the directions */
    double lat_deg, lon_deg; /* ROWS_TWICE: the row's direction; ROWS_HOLE: the one missing */
};

/* The sphere g of the n rows (lat_deg[k], lon_deg[k]) and their rms phasors
 * p[k], in any order, on the grid of sphere/1 (lib/sphgrid.h): latitudes
 * from -90 to 90 and longitudes from 0 by steps that divide 180 and 360,
 * each direction once (a pole, one direction, may be one row), and at least
 * 4 longitudes (g->p allocated).  Returns 0, or -1 with f set (and nothing
 * allocated). */
int sphere_rows_grid(struct sphere_grid *g, const double *lat_deg, const double *lon_deg,
                     const double complex *p, int n, struct sphere_rows_fault *f);

#endif
