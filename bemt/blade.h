/* blade: the stations bemt solves at, from an STL blade (sliced) or a
 * blade/1 table (interpolated), with the distinct airfoil outlines they use. */
#ifndef BEMT_BLADE_H
#define BEMT_BLADE_H

#include "err.h"
#include "section.h"

#define BLADE_MAX_STATIONS 400
#define BLADE_MAX_SHAPES 64

struct blade_shape {
    char name[128]; /* NACA designation, file name, or "section at r = ..." */
    int n;
    double x[SECTION_MAX_POINTS], y[SECTION_MAX_POINTS]; /* normalised, XFOIL order */
};

struct blade_station {
    double r_m, dr_m, chord_m, twist_rad, tc;
    int shape; /* index into shapes */
};

struct blade {
    int n;
    struct blade_station st[BLADE_MAX_STATIONS];
    int nshape;
    struct blade_shape *shape; /* nshape of them */
    double twist75_rad, chord75_m;
};

/* n stations at the midpoints of equal strips from r_hub to R.  path: an
 * STL file (by its extension .stl; scaled by scale metres per unit) cut by
 * cylinders at the stations, sections whose outlines agree within 2e-3 of
 * the chord sharing one shape; or a blade/1 table interpolated linearly in
 * r (its rows must cover [r_hub, R]), each station taking the airfoil of
 * the row at or below it.  Errors name the file (and line). */
int blade_load(const char *path, double scale, double R_m, double r_hub_m, int n, struct blade *b,
               struct err *e);

void blade_free(struct blade *b);

#endif
