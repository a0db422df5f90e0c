/* check.h: the unit-test helpers.  Each test program prints one line per
 * check, "ok - what" or "not ok - what (file:line: detail)", and ends with
 * "N passed, N failed"; check_done() returns its exit status.  tests/run adds
 * the counts of all programs. */
#ifndef VTOL_CHECK_H
#define VTOL_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed, check_failed;

static inline int check_report(int ok, const char *file, int line, const char *what,
                               const char *detail)
{
    if (ok) {
        check_passed++;
        printf("ok - %s\n", what);
    } else {
        check_failed++;
        printf("not ok - %s (%s:%d%s%s)\n", what, file, line, detail ? ": " : "",
               detail ? detail : "");
    }
    return ok;
}

/* CHECK(cond, what): a boolean check. */
#define CHECK(cond, what) check_report(!!(cond), __FILE__, __LINE__, (what), #cond)

/* CHECK_NEAR(got, want, tol, what): |got - want| <= tol (both finite). */
#define CHECK_NEAR(got, want, tol, what)                                                           \
    do {                                                                                           \
        double g_ = (got), w_ = (want), t_ = (tol);                                                \
        char d_[160];                                                                              \
        snprintf(d_, sizeof d_, "got %.17g, want %.17g, tol %.3g, off by %.3g", g_, w_, t_,        \
                 fabs(g_ - w_));                                                                   \
        check_report(fabs(g_ - w_) <= t_, __FILE__, __LINE__, (what), d_);                         \
    } while (0)

/* CHECK_STR(got, want, what): equal strings. */
#define CHECK_STR(got, want, what)                                                                 \
    do {                                                                                           \
        const char *g_ = (got), *w_ = (want);                                                      \
        char d_[400];                                                                              \
        snprintf(d_, sizeof d_, "got '%.180s', want '%.180s'", g_ ? g_ : "(null)", w_);            \
        check_report(g_ &&strcmp(g_, w_) == 0, __FILE__, __LINE__, (what), d_);                    \
    } while (0)

static inline int check_done(void)
{
    printf("%d passed, %d failed\n", check_passed, check_failed);
    return check_failed || !check_passed ? 1 : 0;
}

#endif
