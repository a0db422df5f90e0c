/* roots: Brent's method on a bracket, the one root finder bemt's solvers share. */
#ifndef BEMT_ROOTS_H
#define BEMT_ROOTS_H

/* The root of f in [lo, hi] (f(lo) and f(hi) of opposite signs or zero),
 * to |hi - lo| < epsabs + epsrel |root|, in at most max_iter steps; the last
 * estimate if an iteration fails.  GSL's error handler is the caller's. */
double root_brent(double (*f)(double, void *), void *ctx, double lo, double hi, double epsabs,
                  double epsrel, int max_iter);

#endif
