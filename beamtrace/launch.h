/* launch: where the beams start (docs/physics.md §5.4).
 *
 * The launch set is a grid of rings over the sphere of directions, in a
 * frame whose pole lies horizontal (the vehicle's left-right axis), so that
 * straight down, which dominates a footprint, sits on the grid's equator
 * where it is most regular.  Ring i is at latitude gamma_1 = -90 deg +
 * (i + 1/2) dtheta (dtheta adjusted to divide 180 deg); it holds n_i =
 * round(360 deg cos gamma_1 / dtheta) beams evenly spaced in longitude
 * gamma_2.  Each ring is a uniform lattice in gamma_2 and the rings a uniform
 * lattice in gamma_1, so that the Gaussian windows of the beams, scaled by
 * each beam's own spacings, sum to 2 pi everywhere (docs/physics.md §5.3).
 *
 * The noise sphere holds what microphones moving with the vehicle hear at the
 * visual direction d; a beam launched along the retarded direction r carries
 * the level at d = (r - M x) / |r - M x| (x the flight direction, M = V/c),
 * heard at the retarded distance r_e = R_s / |r - M x| (docs/physics.md
 * §1.5, §4.2). */
#ifndef BEAMTRACE_LAUNCH_H
#define BEAMTRACE_LAUNCH_H

#include "frame.h"

#include <complex.h>

/* One launch direction: the unit ray direction r in the earth frame and its
 * derivatives by the two launch parameters, already multiplied by the
 * parameter spacings (so that a tube vector is R dr_k at radius R). */
struct launch_dir {
    vec3 r, dr[2];
};

/* The launch set for spacing dtheta (rad), for a vehicle heading (rad).
 * Returns the count; *out is malloc'ed, in a fixed order (ring by ring). */
int launch_grid(double dtheta, double heading, struct launch_dir **out);

/* The count launch_grid gives for spacing dtheta (rad), without making the
 * grid (what the work estimate needs before the launch). */
double launch_count(double dtheta);

/* A noise sphere of one source and harmonic on its latitude-longitude grid:
 * nlat latitudes lat0 + i dlat, nlon longitudes lon0 + j dlon with
 * nlon dlon = 2 pi (radians), the rms phasor at each (row-major by latitude). */
struct sphere_grid {
    int nlat, nlon;
    double lat0, dlat, lon0, dlon;
    double complex *p;
};

/* The phasor at the direction d (heading frame, unit), interpolated by
 * Catmull-Rom splines in latitude and longitude (periodic in longitude,
 * continued across a pole when the grid reaches it and nlon is even, else
 * held at the last latitude). */
double complex sphere_grid_at(const struct sphere_grid *g, vec3 d);

/* The flight's effect on a launch direction r (earth frame): the visual
 * direction d in the heading frame and the retarded distance r_e of the
 * sphere microphone at radius Rs, for Mach number M along the flight
 * direction (heading, flight-path angle gamma, radians). */
void launch_visual(vec3 r, double heading, double gamma, double M, double Rs, vec3 *d, double *r_e);

#endif
