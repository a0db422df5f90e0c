/* map: the default grid against quad1's (bemt(1): 16 x 15 x 22 points for
 * u_max 40 m/s, pitch_max 15 deg, ct_max 0.021), the axes given left alone,
 * and the points that end off their thrust counted with the worst. */
#include "check.h"
#include "map.h"

#include <math.h>
#include <stdlib.h>

static void test_default_grid(void)
{
    struct map_grid g = {0};
    const int none[3] = {0, 0, 0};
    map_default_grid(40, 15, 0.021, none, &g);
    CHECK(g.u.lo == 0 && g.u.hi == 45 && g.u.n == 16, "default u: 0 to 45 m/s every 3 m/s");
    CHECK(g.w.lo == -14 && g.w.hi == 14 && g.w.n == 15,
          "default w: +-14 m/s every 2 m/s (1.1 x 40 sin 15 deg + 2 = 13.4, rounded up to even)");
    CHECK(fabs(g.ct.hi - 0.021) < 1e-12 && g.ct.lo == 0 && g.ct.n == 22,
          "default ct: 0 to 0.021 every 0.001");
    CHECK_NEAR(map_value(&g.ct, 21), 0.021, 1e-12, "default ct: the last value is ct_max");
    map_default_grid(40, 15, 0.0205, none, &g);
    CHECK(fabs(g.ct.hi - 0.021) < 1e-12 && g.ct.n == 22, "default ct: just past ct_max");
    struct map_grid h = {{1, 2, 2}, {-1, 1, 3}, {0, 0.01, 5}};
    const int u_set[3] = {1, 0, 1};
    map_default_grid(10, 30, 0.02, u_set, &h);
    CHECK(h.u.lo == 1 && h.u.hi == 2 && h.u.n == 2 && h.ct.hi == 0.01 && h.ct.n == 5,
          "the axes given are kept");
    /* w: 1.1 x 10 sin 30 deg + 2 = 7.5: to 8, every 2 m/s */
    CHECK(h.w.lo == -8 && h.w.hi == 8 && h.w.n == 9, "the others take the default");
}

static void test_off_thrust(void)
{
    struct map_grid g = {{0, 6, 3}, {-2, 2, 3}, {0, 0.02, 5}};
    size_t np = 3 * 3 * 5;
    struct map_point *p = calloc(np, sizeof *p);
    double kT = 1e5;
    for (size_t i = 0; i < np; i++)
        p[i].thrust_N = kT * map_value(&g.ct, (int)(i % 5));
    double worst;
    size_t iw;
    CHECK(map_off_thrust(&g, p, kT, &worst, &iw) == 0 && worst == 0 && iw == 0,
          "off thrust: none on a map that meets every thrust");
    p[7].thrust_N *= 1 + 1e-7; /* within 1e-6: on */
    p[13].thrust_N *= 1.002;
    p[31].thrust_N *= 0.99;
    p[40].thrust_N = 0.5; /* ct = 0: off by 0.5 N of the 1 N floor */
    size_t off = map_off_thrust(&g, p, kT, &worst, &iw);
    CHECK(off == 3, "off thrust: three points off by more than 1e-6");
    CHECK(iw == 40 && fabs(worst - 0.5) < 1e-12,
          "off thrust: the worst, relative to 1 N at ct = 0");
    free(p);
}

int main(void)
{
    test_default_grid();
    test_off_thrust();
    return check_done();
}
