#include "roots.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <pthread.h>

static pthread_once_t quiet_once = PTHREAD_ONCE_INIT;

static void gsl_quiet(void)
{
    gsl_set_error_handler_off();
}

double root_brent(double (*f)(double, void *), void *ctx, double lo, double hi, double epsabs,
                  double epsrel, int max_iter)
{
    pthread_once(&quiet_once, gsl_quiet);
    gsl_function fn = {f, ctx};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &fn, lo, hi);
    double root = 0.5 * (lo + hi);
    for (int it = 0; it < max_iter; it++) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
        root = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), epsabs,
                                   epsrel) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return root;
}
