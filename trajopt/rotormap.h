/* rotormap: a C2 interpolant of a rotor map, the trimmed rotor's power and
 * collective tabulated over an evenly spaced grid of (u, w, C_T), for
 * trajopt --rotor-map (docs/physics.md §2.2: the momentum model replaced by the map; the stream is
 * rotormap/1, read by mapfile.h).
 *
 * Method: the tensor-product uniform cubic B-spline interpolant (de Boor,
 * "A Practical Guide to Splines", 2001, ch. IX and XVII).  Along each axis
 * with nodes x_j = lo + j h, j = 0 .. n-1,
 *     s(x) = sum_{j=-1..n} c_j B((x - x_j)/h),
 * B the centred cubic B-spline, with n interpolation conditions
 * s(x_j) = (c_{j-1} + 4 c_j + c_{j+1})/6 = y_j and Boor's not-a-knot end
 * conditions (s''' continuous at x_1 and x_{n-2}, i.e. the fourth difference
 * of c vanishes at both ends), so that a cubic along an axis is reproduced
 * exactly and a smooth function to O(h^4).  The 1-D solves are applied axis
 * by axis (the tensor product).  The spline is C2 everywhere: inside, as a
 * cubic spline; beyond the grid, each axis continues its end cubic piece
 * (the same polynomial, so still C2 across the grid's edge), so that Ipopt
 * keeps exact second derivatives wherever its iterates go.
 *
 * Axis 0 (u) may be mirrored: the data for u >= 0 is extended to the even
 * function of u before the fit, so the spline is even in u and smooth
 * through u = 0 (its u-derivative vanishes there).  Its first node must be
 * u = 0 or u = h/2.
 *
 * All functions are pure: no I/O, no global state. */
#ifndef TRAJOPT_ROTORMAP_H
#define TRAJOPT_ROTORMAP_H

#include "err.h"

enum { RMAP_U, RMAP_W, RMAP_CT, RMAP_DIM };

/* An evenly spaced axis: nodes lo + j h, j = 0 .. n-1. */
struct rotormap_axis {
    int n;
    double lo, h;
};

struct rotormap {
    struct rotormap_axis ax[RMAP_DIM];         /* the spline's axes (u after mirroring) */
    double box_lo[RMAP_DIM], box_hi[RMAP_DIM]; /* the data's extent (u: -max .. max) */
    int nf;                                    /* fields */
    double *coef; /* nf blocks of (n_0 + 2)(n_1 + 2)(n_2 + 2) coefficients */
};

/* Fits nf fields given on the grid data[] (each axis evenly spaced with at
 * least 4 nodes and h > 0): values[((f n_0 + i) n_1 + j) n_2 + k] is field
 * f at (u_i, w_j, ct_k).  mirror_u: extend axis 0 to negative u as an even
 * function (data[RMAP_U].lo must be 0 or h/2, within 1e-6 h).  Returns 0,
 * or -1 with e set (m is then empty).  Free with rotormap_free. */
int rotormap_fit(struct rotormap *m, const struct rotormap_axis data[RMAP_DIM], int mirror_u,
                 int nf, const double *values, struct err *e);

void rotormap_free(struct rotormap *m);

/* Field f at x = (u, w, ct): the value, and where not NULL the gradient
 * g[3] and the Hessian H[3][3] (full, symmetric), in the units of the field
 * per unit of the axes.  Non-finite x gives NaN everywhere. */
void rotormap_eval(const struct rotormap *m, int f, const double x[RMAP_DIM], double *v,
                   double g[RMAP_DIM], double H[RMAP_DIM][RMAP_DIM]);

/* How far x lies outside the data's extent, in grid steps of the axis
 * furthest out (0 inside); *axis is that axis (-1 inside). */
double rotormap_outside(const struct rotormap *m, const double x[RMAP_DIM], int *axis);

#endif
