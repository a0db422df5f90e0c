/* sphgrid: the grid of directions of a sphere/1 sphere, from its rows.
 *
 * A sphere of one waypoint, source and harmonic is a regular grid of
 * directions in the heading frame (vtolnoise-records(5), sphere/1):
 * latitudes lat_i = -90 + i 180/(nlat - 1), i = 0 .. nlat - 1, both poles
 * included, and longitudes lon_j = j 360/nlon, j = 0 .. nlon - 1 (given as
 * 0..360 or -180..180), each direction once, in any order.  A pole is one
 * direction: it may be given by a single row, which then stands for every
 * longitude of the pole's grid row.
 *
 * The one reader of that grid for every stage that reads sphere/1 (sphere,
 * beamtrace): it says where each row goes, or why the rows are not a grid;
 * the stage keeps its values and its wording of the message. */
#ifndef VTOL_SPHGRID_H
#define VTOL_SPHGRID_H

#include <stddef.h>

/* No row for a direction (row_of, with partial). */
#define SPHGRID_NONE ((size_t)-1)

/* Why rows are not a grid, with what the message needs. */
enum sphgrid_fault {
    SPHGRID_OK,
    SPHGRID_NO_ROWS,
    SPHGRID_LAT_UNEVEN, /* the n distinct latitudes, lo to hi, are not evenly spaced */
    SPHGRID_LAT_STEP,   /* their step does not divide 180 */
    SPHGRID_LAT_RANGE,  /* they run from lo to hi, not from -90 to 90 */
    SPHGRID_LAT_OFFSET, /* (partial) they are not on a grid of step from -90 */
    SPHGRID_LON_UNEVEN, /* the n distinct longitudes (of the rows off the poles) are not evenly
                           spaced */
    SPHGRID_LON_STEP,   /* their step does not divide 360 */
    SPHGRID_LON_RANGE,  /* the n of them from lo do not run from 0 to 360 - step */
    SPHGRID_OFF_GRID,   /* row is off the grid (a pole row at a longitude between the grid's) */
    SPHGRID_TWICE,      /* row gives the direction that row first gave */
    SPHGRID_MISSING,    /* no row gives the direction (lat_deg, lon_deg) */
};

struct sphgrid_error {
    enum sphgrid_fault fault;
    size_t n;                /* distinct values (LAT_UNEVEN, LON_UNEVEN, LON_RANGE) */
    double lo, hi, step;     /* their range and step */
    size_t row, first;       /* OFF_GRID, TWICE: the row; TWICE: the row before it */
    double lat_deg, lon_deg; /* MISSING: the direction */
};

struct sphgrid {
    int nlat, nlon;
};

double sphgrid_lat_deg(int nlat, int i);
double sphgrid_lon_deg(int nlon, int j);

/* The grid of the n directions (lat_deg[k], lon_deg[k]) (lat in -90..90,
 * lon finite) into g, and *row_of (allocated, nlat x nlon, row by row: index
 * i nlon + j) the row that gives each direction; a pole given by one row is
 * that row at each of its longitudes.  With partial (an imported
 * hemisphere), the latitudes need only be regular steps from -90 and
 * directions no row gives are SPHGRID_NONE.  Returns 0, or -1 with f set
 * (and *row_of NULL). */
int sphgrid_build(const double *lat_deg, const double *lon_deg, size_t n, int partial,
                  struct sphgrid *g, size_t **row_of, struct sphgrid_error *f);

#endif
