/* bessel: the Bessel functions J_n of the kernel (docs/physics.md §4.6):
 * one order at a time from GSL, the reference, and all the orders of many
 * arguments at once by a downward recurrence, the kernel's fast path. */
#ifndef HANSON_BESSEL_H
#define HANSON_BESSEL_H

/* Turns GSL's error handler off (it aborts on an underflow): once, before
 * any thread calls bessel_j. */
void bessel_init(void);

/* J_n(x) for any integer n (J_-n = (-1)^n J_n) and real x; 0 where it
 * underflows (high order, small argument), NAN where GSL fails. */
double bessel_j(int n, double x);

/* J_0 .. J_nmax (x) into J[0..nmax], any real x (equal to bessel_j to
 * ~1e-14). */
void bessel_j_all(int nmax, double x, double *J);

/* J_lo .. J_nmax of the ns arguments x[0..ns) into J[(n - lo) ns + s]
 * (0 <= lo <= nmax): one recurrence per argument, run side by side. */
void bessel_j_many(int nmax, int lo, int ns, const double *x, double *J);

#endif
