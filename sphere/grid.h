/* grid: a noise sphere in memory, its lat/lon grid and the geometry on it.
 *
 * A sphere holds one waypoint's one source and one harmonic on a regular grid
 * of directions in the heading frame: latitudes lat_i = -90 + i 180/(nlat - 1)
 * (i = 0 .. nlat - 1, both poles included) and longitudes lon_j = j 360/nlon
 * (j = 0 .. nlon - 1), direction d = (cos lat cos lon, cos lat sin lon, sin lat).
 * Values are stored row by row, index i nlon + j.
 *
 * Each grid direction stands for the cell around it, lat_i +- dlat/2 (clipped
 * to the poles) by lon_j +- dlon/2, whose solid angle is
 * dlon (sin lat_hi - sin lat_lo); the nlon directions of a pole share its
 * polar cap.  The cells tile the sphere: their solid angles add up to 4 pi. */
#ifndef SPHERE_GRID_H
#define SPHERE_GRID_H

#include "err.h"

#include <stddef.h>

#define SPH_NAME_MAX 64

struct sph {
    char source[SPH_NAME_MAX];
    long long m;
    double f_Hz, radius_m;
    int nlat, nlon;
    double *p;   /* rms pressure [Pa] */
    double *pre; /* the rms phasor, or NULL where the stream has none */
    double *pim;
    double *spla;  /* A-weighted level [dB], or NULL */
    double *delta; /* level difference [dB], or NULL */
    const char *file;
    long line; /* the sphere's first row in file, for messages */
};

/* The flight state a sphere belongs to. */
struct sph_state {
    long long wp;
    double t_s, x_m, y_m, z_m, heading_deg, pitch_deg, gamma_deg, V_mps;
};

/* The spheres of one waypoint, in the order they were read. */
struct sph_set {
    struct sph_state st;
    const char *file;
    long line;
    int n, cap;
    struct sph *s;
};

/* Allocates the value arrays of s for an nlat x nlon grid: p always (zeroed),
 * the phasor, spla and delta where the flags say. */
void sph_alloc(struct sph *s, int nlat, int nlon, int phasor, int spla, int delta);
void sph_free(struct sph *s);
/* A deep copy of src's values (and metadata). */
void sph_copy(struct sph *dst, const struct sph *src);

size_t sph_ndir(const struct sph *s);
double sph_lat_deg(int nlat, int i);
double sph_lon_deg(int nlon, int j);

/* The solid angle of the cell of latitude row i of an nlat x nlon grid [sr]. */
double sph_cell_sr(int nlat, int nlon, int i);

/* Same grid (shape) and radius (to 1e-9 relative). */
int sph_same_grid(const struct sph *a, const struct sph *b);

/* Sound pressure level of direction k [dB re 20 uPa]. */
double sph_spl(const struct sph *s, size_t k);

/* The mean square pressure of s at the direction (lat_deg, lon_deg), by
 * bilinear interpolation of p^2 between the four grid directions around it
 * (longitude wraps round; the pole rows are grid rows like any other). */
double sph_sample_p2(const struct sph *s, double lat_deg, double lon_deg);

/* The same for an array of nlat x nlon values v (dB levels are interpolated
 * as energies when energy is set, linearly otherwise). */
double sph_sample(const double *v, int nlat, int nlon, double lat_deg, double lon_deg, int energy);

/* Which level of a sphere a statistic or a picture is of. */
enum sph_value { V_SPL, V_SPLA, V_DELTA };

/* The column name of a value ("spl_dB", ...). */
const char *sph_value_name(enum sph_value v);

/* The levels [dB] of s for value v into L[0..ndir): 0, or -1 with e set when
 * s does not carry it (no spla_dBA or delta_dB column). */
int sph_levels(const struct sph *s, enum sph_value v, double *L, struct err *e);

/* The grid check: rows of one sphere, in any order, into a sphere.
 *
 * One row of a sphere, before the grid is built. */
struct row {
    double lat, lon, p, pre, pim, spla, delta;
    long line;
};

/* Builds s (source, m, f, radius already set; file and line for messages)
 * from n rows on the grid of lib/sphgrid.h: the latitudes must be a regular
 * grid from -90 to 90 and the longitudes one from 0 to 360 - step (given as
 * -180..180 or 0..360), each direction once; a pole given by a single row is
 * spread over its longitudes.
 * With fill_dB finite, directions no row gives get that level (an imported
 * hemisphere) and the latitudes need only be regular.  phasor, spla, delta say
 * which optional values the rows carry.  Returns 0, or -1 with e set (and
 * nothing of s allocated). */
int grid_build(struct sph *s, struct row *rows, size_t n, int phasor, int spla, int delta,
               double fill_dB, struct err *e);

/* Set management */
void set_init(struct sph_set *set);
struct sph *set_add(struct sph_set *set);
void set_clear(struct sph_set *set);
void set_free(struct sph_set *set);

#endif
