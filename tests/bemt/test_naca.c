/* NACA 4-digit coordinates: parse, closure, order, thickness, camber. */
#include "check.h"
#include "naca.h"

#include <math.h>
#include <stdio.h>

static double signed_area(const double *x, const double *y, int n)
{
    double a = 0;
    for (int i = 0; i + 1 < n; i++)
        a += x[i] * y[i + 1] - x[i + 1] * y[i];
    return 0.5 * a;
}

int main(void)
{
    struct err e;
    double m, p, t;
    CHECK(naca4_parse("NACA 4412", &m, &p, &t, &e) == 0 && m == 0.04 && p == 0.4 && t == 0.12,
          "NACA 4412: m 0.04, p 0.4, t 0.12");
    CHECK(naca4_parse("0012", &m, &p, &t, &e) == 0 && m == 0 && t == 0.12, "0012 parses");
    CHECK(naca4_parse("naca23012", &m, &p, &t, &e) < 0, "a 5-digit designation is refused");
    CHECK(naca4_parse("NACA 4400", &m, &p, &t, &e) < 0, "zero thickness is refused");
    CHECK(naca4_parse("NACA 4012", &m, &p, &t, &e) < 0, "camber without position is refused");
    enum { N = 201 };
    double x[N], y[N];
    CHECK(naca4_coords("0012", 200, x, y, &e) < 0, "an even point count is refused");
    CHECK(naca4_coords("0012", N, x, y, &e) == 0, "0012 coordinates");
    CHECK(x[0] == 1 && y[0] == 0 && x[N - 1] == 1 && y[N - 1] == 0, "TE closed at (1, 0)");
    CHECK(x[N / 2] == 0 && y[N / 2] == 0, "LE at (0, 0) in the middle");
    double tmax = 0, xt = 0, sym = 0;
    for (int i = 0; i < N / 2; i++) {
        double th = y[i] - y[N - 1 - i];
        if (th > tmax) tmax = th, xt = x[i];
        sym = fmax(sym, fabs(y[i] + y[N - 1 - i]));
    }
    char what[96];
    snprintf(what, sizeof what, "0012: largest thickness %.5f (0.12, closed-TE form) at x %.3f",
             tmax, xt);
    CHECK(fabs(tmax - 0.12) < 2e-4 && fabs(xt - 0.30) < 0.02, what);
    CHECK(sym < 1e-15, "0012 is symmetric");
    CHECK(signed_area(x, y, N) > 0, "counter-clockwise (XFOIL order)");
    /* closed-TE form: area = 10 t (0.2969 2/3 - 0.126/2 - 0.3516/3 + 0.2843/4 -
     * 0.1036/5) = 0.68085 t; the 201-point polygon is 1e-5 short */
    CHECK_NEAR(signed_area(x, y, N), 0.68085 * 0.12, 3e-5, "0012 area 0.68085 t");
    CHECK(naca4_coords("4412", N, x, y, &e) == 0, "4412 coordinates");
    /* camber at x = p = 0.4 is m = 0.04: find the upper point nearest 0.4 */
    int iu = 0;
    for (int i = 0; i < N / 2; i++)
        if (fabs(x[i] - 0.4) < fabs(x[iu] - 0.4)) iu = i;
    double yc = 0.5 * (y[iu] + y[N - 1 - iu]);
    snprintf(what, sizeof what, "4412: camber %.4f at x = 0.4 (0.04)", yc);
    CHECK(fabs(yc - 0.04) < 1e-3, what);
    return check_done();
}
