/* shape: chordwise source shapes other than the kernel's parabolic
 * thickness and uniform loading (docs/physics.md §4.4), by their transforms
 *
 *   Psi(k) = integral over the chord of f(x) e^(i k x) dx,
 *
 * x = chordwise position / chord from mid-chord, the leading edge at -1/2
 * and the trailing edge at +1/2.  A thickness shape is the section's
 * thickness over its maximum (so Psi(0) = area / (t c): 2/3 parabolic,
 * 0.685 for NACA 4-digit sections), a loading shape integrates to 1.  The
 * transform is tabulated once, for 0 <= k <= kmax (Psi(-k) = conj Psi(k)),
 * and interpolated linearly: within 1e-5 of the exact transform. */
#ifndef HANSON_SHAPE_H
#define HANSON_SHAPE_H

#include "err.h"

#include <complex.h>

struct hanson_shape {
    char name[80];
    double dk;
    int n; /* Psi(i dk), i = 0 .. n - 1 */
    double complex *psi;
};

/* The exact transform of the piecewise-linear f through (x_i, f_i),
 * x increasing from -1/2 to 1/2. */
double complex shape_transform_pl(int np, const double *x, const double *f, double k);

/* The thin-airfoil (flat plate) loading, (2/pi) sqrt((1 - xi)/xi) with xi the
 * distance from the leading edge over the chord: Psi(k) = J0(k/2) - i J1(k/2). */
double complex shape_flatplate_psi(double k);

/* Builds a shape: thickness "parabolic" or "naca", loading "uniform" or
 * "flatplate", or a table file (columns x_c from 0 at the leading edge to 1 at
 * the trailing edge, and f; any positive scale: it is normalised).  kind is
 * 'V' (thickness) or 'L' (loading).  Returns 0, or -1 with e set (the file,
 * line and column of a bad value). */
int shape_build(struct hanson_shape *s, const char *spec, int kind, double kmax, struct err *e);

/* Psi(k) from the table; NAN beyond kmax. */
double complex shape_psi(const struct hanson_shape *s, double k);

void shape_free(struct hanson_shape *s);

#endif
