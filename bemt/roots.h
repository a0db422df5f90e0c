/* roots: Brent's method on a bracket, the one root finder bemt's solvers share. */
#ifndef BEMT_ROOTS_H
#define BEMT_ROOTS_H

/* The root of f in [lo, hi] (f(lo) and f(hi) of opposite signs or zero),
 * to |hi - lo| < epsabs + epsrel |root|, in at most max_iter steps; the last
 * estimate if an iteration fails.  The first call turns GSL's error
 * handler off for the whole process (once, so that threads never race on
 * it): a failed GSL step is a value here, never an abort.  Safe to call from
 * several threads at once. */
double root_brent(double (*f)(double, void *), void *ctx, double lo, double hi, double epsabs,
                  double epsrel, int max_iter);

#endif
