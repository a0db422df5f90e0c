/* naca: coordinates of NACA 4-digit airfoils (Abbott & von Doenhoff), for the
 * blade generator and for XFOIL when a blade table names a NACA section. */
#ifndef BEMT_NACA_H
#define BEMT_NACA_H

#include "err.h"

/* Parses "4412", "NACA 4412", "naca0012" into camber m (fraction of chord),
 * its position p (fraction) and thickness t (fraction).  Returns 0, or -1
 * with e set if it is not a 4-digit designation (or t = 0). */
int naca4_parse(const char *designation, double *m, double *p, double *t, struct err *e);

/* n points (n odd, >= 21) of the closed-trailing-edge section on the unit
 * chord, in XFOIL order: trailing edge, upper surface, leading edge (0, 0),
 * lower surface, trailing edge again (point 0 and point n-1 both (1, 0)),
 * counter-clockwise, cosine clustering at both edges.  Upper surface is the
 * suction (cambered) side, +y. */
int naca4_coords(const char *designation, int n, double *x, double *y, struct err *e);

#endif
