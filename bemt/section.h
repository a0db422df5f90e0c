/* section: blade sections cut from a mesh, and their geometry
 * (PHYSICS.md §3.2-3.3).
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

/* Cuts the mesh at radius r0 and measures the section.  The loop of
 * largest area is kept.  Fails, naming r0, if the cut misses the blade or
 * gives no closed loop; warns (and joins nearest ends) on open chains of a
 * non-manifold mesh.  npts: points of the normalised outline (odd, 21 ..
 * SECTION_MAX_POINTS; 0 for 201). */
int section_cut(const struct stl_mesh *m, double r0, int npts, struct section *s,
                struct err *e);

/* The radial extent of the mesh: smallest and largest sqrt(x^2 + y^2). */
void section_extent(const struct stl_mesh *m, double *r_min, double *r_max);

#endif
