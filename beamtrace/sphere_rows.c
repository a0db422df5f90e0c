/* sphere_rows: a channel's rows as its noise sphere (see sphere_rows.h), on
 * the grid every stage reads sphere/1 with (lib/sphgrid.h). */
#include "sphere_rows.h"

#include "err.h"
#include "sphgrid.h"

#include <math.h>
#include <stdlib.h>

/* What is wrong with the directions, in beamtrace's words. */
static const char *why(const struct sphgrid_error *e)
{
    switch (e->fault) {
    case SPHGRID_NO_ROWS: return "no rows";
    case SPHGRID_LAT_UNEVEN: return "latitudes not evenly spaced";
    case SPHGRID_LAT_STEP:
    case SPHGRID_LAT_RANGE:
    case SPHGRID_LAT_OFFSET: return "latitudes do not cover -90..90";
    case SPHGRID_LON_RANGE:
        if ((double)e->n * e->step > 360 - 1e-6) return "longitudes do not start at 0";
        return "longitudes not evenly spaced over 360 degrees";
    default: return "longitudes not evenly spaced over 360 degrees";
    }
}

int sphere_rows_grid(struct sphere_grid *g, const double *lat_deg, const double *lon_deg,
                     const double complex *p, int n, struct sphere_rows_fault *f)
{
    struct sphgrid sg;
    struct sphgrid_error e;
    size_t *row_of;
    if (sphgrid_build(lat_deg, lon_deg, (size_t)n, 0, &sg, &row_of, &e)) {
        if (e.fault == SPHGRID_TWICE)
            *f = (struct sphere_rows_fault){ROWS_TWICE, NULL, lat_deg[e.row], lon_deg[e.row]};
        else if (e.fault == SPHGRID_MISSING)
            *f = (struct sphere_rows_fault){ROWS_HOLE, NULL, e.lat_deg, e.lon_deg};
        else
            *f = (struct sphere_rows_fault){ROWS_NOT_GRID, why(&e), 0, 0};
        return -1;
    }
    /* the interpolation's four nodes a longitude (launch.c) */
    if (sg.nlon < 4) {
        free(row_of);
        *f = (struct sphere_rows_fault){ROWS_NOT_GRID, "fewer than 4 longitudes", 0, 0};
        return -1;
    }
    size_t nd = (size_t)sg.nlat * (size_t)sg.nlon;
    g->nlat = sg.nlat, g->nlon = sg.nlon;
    g->lat0 = -90 * M_PI / 180, g->dlat = 180.0 / (sg.nlat - 1) * M_PI / 180;
    g->lon0 = 0, g->dlon = 360.0 / sg.nlon * M_PI / 180;
    g->p = err_xrealloc(NULL, nd * sizeof *g->p);
    for (size_t k = 0; k < nd; k++)
        g->p[k] = p[row_of[k]];
    free(row_of);
    return 0;
}
