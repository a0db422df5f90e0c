/* section: blade sections cut from a mesh, and their geometry
 * (docs/physics.md §3.2-3.3).
 *
 * Blade frame: the rotation axis is +z and the thrust acts towards +z; the
 * blade spans along +y from the axis; it moves towards +x (so its leading
 * edge faces +x).  A section at radius r is the cut of the mesh by the
 * cylinder x^2 + y^2 = r^2 (the cut BEMT's annuli see), unwrapped to
 * (tangential t = r atan2(x, y), axial z). */
#ifndef BEMT_SECTION_H
#define BEMT_SECTION_H

#include "err.h"
#include "stl.h"

#define SECTION_MAX_POINTS 1480 /* XFOIL's buffer */

struct section {
    double r_m;       /* radius of the cut */
    double chord_m;   /* |LE - TE| */
    double twist_deg; /* chord-line angle from the disk plane, + when the LE is ahead and
                         towards the thrust side: atan2(dz, dt) of LE - TE */
    double tc;        /* largest thickness / chord */
    double area_m2;   /* area of the section's outline */
    int n;            /* points of the normalised outline */
    double x[SECTION_MAX_POINTS], y[SECTION_MAX_POINTS];
    /* normalised: LE at (0, 0), TE at (1, 0), thrust (suction) side +y;
     * XFOIL order TE -> upper -> LE -> lower -> TE (TE repeated),
     * counter-clockwise, resampled to npts points with cosine clustering */
};

/* Cuts the mesh at radius r0 and measures the section (section_measure).
 * Vertices with x^2 + y^2 >= r0^2 count as outside (no tolerance), the
 * segments of the crossed triangles are chained by their mesh edges, and
 * the loop of largest area is kept.  Within 1e-6 r0 of the mesh's smallest
 * or largest vertex radius the cut is taken 1e-6 inside: a root or tip face
 * lying on the cylinder would otherwise give an outline of rounding
 * errors.  Fails, naming r0, if the cut misses the blade or gives no
 * closed loop; warns with err_warn() and joins nearest ends on the open
 * chains of a mesh with holes or non-manifold edges.  npts: points of the
 * normalised outline (odd, 21 .. SECTION_MAX_POINTS; 0 for 201). */
int section_cut(const struct stl_mesh *m, double r0, int npts, struct section *s, struct err *e);

/* Measures a closed outline given in the blade frame's unwrapped
 * coordinates (t, z) [m] (p[0..n-1], the first point not repeated, either
 * sense): TE = the point of smallest t, or the midpoint of a blunt base
 * (the edges at the most downstream point steeper than 45 degrees to the
 * chord); LE = the point farthest from the TE, refined between the
 * vertices by a quadratic fit of the squared distance over the five points
 * around it.  Fills every field but r_m (0).  npts as for section_cut. */
int section_measure(const double (*p)[2], int n, int npts, struct section *s, struct err *e);

/* The radial extent of the mesh: smallest and largest sqrt(x^2 + y^2). */
void section_extent(const struct stl_mesh *m, double *r_min, double *r_max);

#endif
