/* spacing: the launch spacing beamtrace chooses by default (docs/physics.md §5.3,
 * §5.9).
 *
 * Every beam extrapolates the wavefront paraxially to the receivers its
 * window covers, and a coherent sum is right when all the beams of a
 * receiver agree on its travel time.  With straight rays they agree whatever
 * the spacing (the beams of a point source share one spherical wavefront, also
 * after reflections on planes), so uniform still air keeps SPACING_MAX_DEG.
 * In a refracting atmosphere the beams' extrapolated phases drift apart
 * across a window and the sum cancels: an omnidirectional source 150 m up,
 * receivers 2 m up at 2 km, g = 0.02 1/s, 100 Hz reads 2.7 dB low at 2 deg
 * (energies, --incoherent, converge at any spacing).  Measured, the error
 * depends on one number, the phase spread
 *
 *     Phi = k kappa L^2 dtheta^2,   k = 2 pi f / c,   kappa = g / c,
 *
 * (f the highest frequency of the waypoint, g the largest effective
 * sound-speed gradient |dc/dz| + |dv/dz| over the heights that matter, L the
 * horizontal range of the farthest receiver): 2.7 dB at Phi = 0.5, 0.4 dB at
 * 0.13, under 0.1 dB at 0.06 (at 100 and 400 Hz, 1, 2 and 4 km, inversion
 * and wind shear alike).  So the default is the spacing of Phi = SPACING_PHI,
 * between SPACING_MIN_DEG and SPACING_MAX_DEG; tests/beamtrace/conv.sh
 * checks it against a launch 4 times finer.  The receivers' own spacing does
 * not enter: a beam's window follows its tube, not the receiver grid. */
#ifndef BEAMTRACE_SPACING_H
#define BEAMTRACE_SPACING_H

#include "frame.h"
#include "profile.h"

/* The bounds of the automatic spacing [deg] and the phase spread it keeps. */
#define SPACING_MAX_DEG 2.0
#define SPACING_MIN_DEG 0.05
#define SPACING_PHI 0.02

/* What the estimate found, for beamtrace -v. */
struct spacing_estimate {
    double dtheta_deg; /* the spacing chosen */
    double grad;       /* the largest |dc/dz| + |dv/dz| over the heights that matter [1/s] */
    double z_grad;     /* the height of that gradient [m] */
    double z0, z1;     /* the heights searched [m] */
    double range_m;    /* horizontal distance from the source to the farthest receiver */
    double f_Hz;       /* the highest frequency */
    double phi;        /* the phase spread k kappa L^2 dtheta^2 at the spacing chosen */
    int capped;        /* 1: the formula asked for less than SPACING_MIN_DEG */
};

/* The spacing for a source at src, the highest frequency f_Hz and receivers
 * inside the box rxbox (x0 x1 y0 y1 z0 z1) in the atmosphere atm: the
 * heights searched run from the lowest of source and receivers to the
 * highest plus a quarter of the range (rays that come back down within the
 * range rise much less). */
void spacing_auto(const struct profile *atm, vec3 src, double f_Hz, const double rxbox[6],
                  struct spacing_estimate *out);

#endif
