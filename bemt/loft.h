/* loft: a closed blade mesh from its sections (the blade generator, and the
 * round-trip tests of the slicer).
 *
 * Blade frame as in section.h: rotation axis +z (thrust side), span +y,
 * motion towards +x.  A station's section lies on the cylinder of its
 * radius: its chord line at the twist angle from the disk plane (positive:
 * leading edge ahead and towards +z), the pitch axis (the y axis) through
 * the quarter chord, the leading edge towards +x, the airfoil's +y side
 * towards +z; unwrapped coordinates (t, z) go to x = r sin(t/r),
 * y = r cos(t/r). */
#ifndef BEMT_LOFT_H
#define BEMT_LOFT_H

#include "err.h"
#include "stl.h"

struct loft_station {
    double r_m, chord_m, twist_rad;
    const double *x, *y; /* npts points of the unit-chord section in XFOIL order (TE, upper,
                            LE at index (npts - 1) / 2, lower, TE repeated), as naca4_coords
                            gives them */
};

/* The point of a station's section at chord coordinates (xc, yc), in the
 * unwrapped blade frame (t, z) [m]. */
void loft_place(const struct loft_station *st, double xc, double yc, double tz[2]);

/* Lofts triangles between consecutive stations (radii increasing, each
 * with the same npts, odd, >= 5) and closes root and tip with caps: a
 * closed manifold, wound so that the normals point outwards.  Each
 * interval between stations is cut into sub parts (1 .. 1000) by sections
 * whose chord, twist and coordinates are linear in r: the flat facets
 * between two stations depart from that interpolation by O(dr^2), so
 * finer parts slice back closer to the interpolated table.  m is
 * allocated (stl_free).  Returns 0, or -1 with e set. */
int loft_blade(const struct loft_station *st, int nst, int npts, int sub, struct stl_mesh *m,
               struct err *e);

#endif
