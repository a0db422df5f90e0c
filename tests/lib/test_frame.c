/* test_frame: the signs of docs/physics.md §1 (frames and signs), and the
 * round trips between frames.
 *
 * Tolerance: the functions are a few sines, cosines and products of unit-size
 * numbers, so results are exact to a few ulps (~1e-16); TOL = 1e-12 leaves
 * four orders of headroom and still catches any sign or axis slip (those are
 * errors of order 1). */
#include "check.h"
#include "frame.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define TOL 1e-12
#define PI 3.14159265358979323846

/* Checks that got equals want component by component within TOL. */
static void check_vec(vec3 got, vec3 want, const char *what)
{
    char d[200];
    const double off = v3_norm(v3_sub(got, want));
    snprintf(d, sizeof d, "got (%.6g, %.6g, %.6g), want (%.6g, %.6g, %.6g)", got.x, got.y, got.z,
             want.x, want.y, want.z);
    check_report(off <= TOL, __FILE__, __LINE__, what, off <= TOL ? NULL : d);
}

static double deg(double a_deg)
{
    return frame_deg2rad(a_deg);
}

static void test_vec(void)
{
    vec3 a = v3(1, 2, 3), b = v3(-2, 0.5, 4);
    check_vec(v3_add(a, b), v3(-1, 2.5, 7), "v3_add");
    check_vec(v3_sub(a, b), v3(3, 1.5, -1), "v3_sub");
    check_vec(v3_scale(a, -2), v3(-2, -4, -6), "v3_scale");
    CHECK_NEAR(v3_dot(a, b), 11.0, TOL, "v3_dot");
    check_vec(v3_cross(v3(1, 0, 0), v3(0, 1, 0)), v3(0, 0, 1), "v3_cross x y = z");
    check_vec(v3_cross(a, b), v3(6.5, -10, 4.5), "v3_cross general");
    CHECK_NEAR(v3_norm(v3(3, 4, 12)), 13.0, TOL, "v3_norm");
    check_vec(v3_unit(v3(0, 3, 4)), v3(0, 0.6, 0.8), "v3_unit");
    check_vec(v3_unit(v3(0, 0, 0)), v3(0, 0, 0), "v3_unit of zero is zero");
    CHECK_NEAR(frame_deg2rad(180.0), PI, TOL, "deg2rad 180");
    CHECK_NEAR(frame_rad2deg(PI / 2), 90.0, TOL, "rad2deg pi/2");
    CHECK_NEAR(frame_rad2deg(frame_deg2rad(-37.5)), -37.5, TOL, "deg round trip");
}

static void test_body_axes(void)
{
    vec3 xb, yb, zb;
    const double th = deg(15.0);

    /* docs/physics.md §1.1 at heading 0. */
    frame_body_axes(th, 0.0, &xb, &yb, &zb);
    check_vec(xb, v3(cos(th), 0, sin(th)), "heading 0: x_b = (cos th, 0, sin th)");
    check_vec(yb, v3(0, -1, 0), "heading 0: y_b = (0, -1, 0) (right)");
    check_vec(zb, v3(sin(th), 0, -cos(th)), "heading 0: z_b = (sin th, 0, -cos th)");
    CHECK(xb.z > 0.0, "nose up: x_b climbs");

    /* Level, at headings 90, 180, -90: the nose follows the heading, y_b stays
     * to the right of it, z_b down. */
    frame_body_axes(0.0, deg(90.0), &xb, &yb, &zb);
    check_vec(xb, v3(0, 1, 0), "heading 90: x_b along +y of earth");
    check_vec(yb, v3(1, 0, 0), "heading 90: y_b (right) along +x of earth");
    check_vec(zb, v3(0, 0, -1), "heading 90: z_b down");
    frame_body_axes(0.0, deg(180.0), &xb, &yb, &zb);
    check_vec(xb, v3(-1, 0, 0), "heading 180: x_b along -x");
    check_vec(yb, v3(0, 1, 0), "heading 180: y_b along +y");
    frame_body_axes(0.0, deg(-90.0), &xb, &yb, NULL);
    check_vec(xb, v3(0, -1, 0), "heading -90: x_b along -y");
    check_vec(yb, v3(-1, 0, 0), "heading -90: y_b along -x");

    /* Pitched and turned: heading 90, pitch 15: x_b = (0, cos th, sin th). */
    frame_body_axes(th, deg(90.0), &xb, &yb, &zb);
    check_vec(xb, v3(0, cos(th), sin(th)), "heading 90 pitch 15: x_b");
    check_vec(zb, v3(0, sin(th), -cos(th)), "heading 90 pitch 15: z_b");

    /* Orthonormal and right-handed over a grid of attitudes. */
    for (int ip = -90; ip <= 90; ip += 15)
        for (int ih = -180; ih <= 180; ih += 30) {
            frame_body_axes(deg(ip), deg(ih), &xb, &yb, &zb);
            char what[120];
            snprintf(what, sizeof what, "axes pitch %d heading %d: orthonormal", ip, ih);
            CHECK(fabs(v3_dot(xb, xb) - 1) < TOL && fabs(v3_dot(yb, yb) - 1) < TOL &&
                      fabs(v3_dot(zb, zb) - 1) < TOL && fabs(v3_dot(xb, yb)) < TOL &&
                      fabs(v3_dot(yb, zb)) < TOL && fabs(v3_dot(zb, xb)) < TOL,
                  what);
            snprintf(what, sizeof what, "axes pitch %d heading %d: x_b x y_b = z_b", ip, ih);
            check_vec(v3_cross(xb, yb), zb, what);
        }
}

static void test_transforms(void)
{
    const vec3 v = v3(1.5, -0.25, 2.0);

    /* Unit body vectors map onto the axes. */
    {
        vec3 xb, yb, zb;
        const double th = deg(-12.0), hd = deg(33.0);
        frame_body_axes(th, hd, &xb, &yb, &zb);
        check_vec(frame_body_to_earth(v3(1, 0, 0), th, hd), xb, "body->earth (1,0,0) = x_b");
        check_vec(frame_body_to_earth(v3(0, 1, 0), th, hd), yb, "body->earth (0,1,0) = y_b");
        check_vec(frame_body_to_earth(v3(0, 0, 1), th, hd), zb, "body->earth (0,0,1) = z_b");
    }
    /* Body "down" at zero pitch is earth down; body "right" at heading 0 is -y. */
    check_vec(frame_body_to_earth(v3(0, 0, 1), 0, 0), v3(0, 0, -1), "body down = earth down");
    check_vec(frame_earth_to_body(v3(0, 1, 0), 0, 0), v3(0, -1, 0), "earth left = body -y");
    /* Thrust along -z_b: at pitch +15 it leans aft in earth components. */
    {
        vec3 t = frame_body_to_earth(v3(0, 0, -1), deg(15), 0);
        CHECK(t.x < 0 && t.z > 0, "body -z at pitch 15: up and aft in earth");
    }

    for (int ip = -90; ip <= 90; ip += 30)
        for (int ih = -180; ih <= 180; ih += 45) {
            const double th = deg(ip), hd = deg(ih);
            check_vec(frame_earth_to_body(frame_body_to_earth(v, th, hd), th, hd), v,
                      "body -> earth -> body");
            check_vec(frame_body_to_earth(frame_earth_to_body(v, th, hd), th, hd), v,
                      "earth -> body -> earth");
            check_vec(frame_earth_to_heading(frame_heading_to_earth(v, hd), hd), v,
                      "heading -> earth -> heading");
            check_vec(frame_heading_to_earth(frame_earth_to_heading(v, hd), hd), v,
                      "earth -> heading -> earth");
        }

    /* Heading frame: x along the heading, y left, z up. */
    check_vec(frame_heading_to_earth(v3(1, 0, 0), deg(90)), v3(0, 1, 0),
              "heading 90: H x along earth +y");
    check_vec(frame_heading_to_earth(v3(0, 1, 0), deg(90)), v3(-1, 0, 0),
              "heading 90: H y (left) along earth -x");
    check_vec(frame_heading_to_earth(v3(0, 0, 1), deg(70)), v3(0, 0, 1), "H z is earth z");
    /* With pitch 0 the body axes in H are those at heading 0. */
    {
        vec3 xb;
        frame_body_axes(deg(10), deg(50), &xb, NULL, NULL);
        check_vec(frame_earth_to_heading(xb, deg(50)), v3(cos(deg(10)), 0, sin(deg(10))),
                  "x_b in H = (cos th, 0, sin th) at any heading");
    }
}

static void test_sphere(void)
{
    check_vec(frame_sphere_dir(0, 0), v3(1, 0, 0), "lon 0: nose (+x of H)");
    check_vec(frame_sphere_dir(0, deg(90)), v3(0, 1, 0), "lon 90: left (+y of H)");
    check_vec(frame_sphere_dir(0, deg(180)), v3(-1, 0, 0), "lon 180: tail");
    check_vec(frame_sphere_dir(deg(-90), deg(37)), v3(0, 0, -1), "lat -90: straight down");
    check_vec(frame_sphere_dir(deg(90), 0), v3(0, 0, 1), "lat 90: straight up");
    check_vec(frame_sphere_dir(deg(30), deg(-45)),
              v3(cos(deg(30)) * cos(deg(45)), -cos(deg(30)) * sin(deg(45)), 0.5), "lat 30 lon -45");

    /* Round trip over a grid including the poles and lon = +-180. */
    int bad_dir = 0, bad_lat = 0, bad_lon = 0, bad_range = 0;
    for (int ila = -90; ila <= 90; ila += 5)
        for (int ilo = -180; ilo <= 180; ilo += 5) {
            const double la = deg(ila), lo = deg(ilo);
            const vec3 d = frame_sphere_dir(la, lo);
            double la2, lo2;
            frame_dir_latlon(d, &la2, &lo2);
            if (v3_norm(v3_sub(frame_sphere_dir(la2, lo2), d)) > TOL) bad_dir++;
            if (fabs(la2 - la) > TOL) bad_lat++;
            if (!(lo2 > -PI && lo2 <= PI)) bad_range++;
            /* lon is undefined on the poles; elsewhere compare modulo 2 pi. */
            if (abs(ila) != 90) {
                double dlo = remainder(lo2 - lo, 2 * PI);
                if (fabs(dlo) > TOL) bad_lon++;
            }
        }
    CHECK(bad_dir == 0, "latlon round trip: directions");
    CHECK(bad_lat == 0, "latlon round trip: latitudes (poles included)");
    CHECK(bad_lon == 0, "latlon round trip: longitudes (mod 360, off the poles)");
    CHECK(bad_range == 0, "latlon: lon in (-pi, pi]");

    double la, lo;
    frame_dir_latlon(v3(-1, -0.0, 0), &la, &lo);
    CHECK(lo == PI, "latlon: (-1, -0, 0) has lon +pi, not -pi");
    frame_dir_latlon(v3(0, 0, -5), &la, &lo);
    CHECK(la == -PI / 2 && lo == 0.0, "latlon: exact south pole, lon 0");
    frame_dir_latlon(v3(0, 0, 2), &la, &lo);
    CHECK(la == PI / 2 && lo == 0.0, "latlon: exact north pole, lon 0");
    frame_dir_latlon(v3(0, 3, 0), &la, &lo);
    CHECK_NEAR(lo, PI / 2, TOL, "latlon: non-unit vector");
    /* Near the pole atan2 keeps lat accurate where asin(d.z/|d|) would not
     * (it returns pi/2 exactly here); tolerance: an ulp of pi/2 (2.2e-16). */
    frame_dir_latlon(v3(1e-9, 0, 1), &la, &lo);
    CHECK_NEAR(PI / 2 - la, 1e-9, 1e-15, "latlon: 1e-9 from the pole");
}

static void test_rotor(void)
{
    const double th = deg(15.0);
    vec3 xb, a, e1, e2;
    frame_body_axes(th, 0.0, &xb, NULL, NULL); /* at heading 0, E = H */

    a = frame_thrust_axis(th);
    check_vec(a, v3(-sin(th), 0, cos(th)), "thrust axis (-sin th, 0, cos th)");
    CHECK(a.x < 0.0, "thrust axis at pitch +15: tilts aft (x < 0)");
    {
        vec3 zb;
        frame_body_axes(th, 0.0, NULL, NULL, &zb);
        check_vec(a, v3_scale(zb, -1), "thrust axis = -z_b");
    }
    check_vec(frame_thrust_axis(0), v3(0, 0, 1), "thrust axis level: up");

    frame_rotor_basis(th, +1, &a, &e1, &e2);
    check_vec(e1, v3(0, 1, 0), "spin +1: e1 left");
    check_vec(e2, v3_scale(xb, -1), "spin +1: e2 = -x_b (aft)");
    check_vec(e2, v3(-cos(th), 0, -sin(th)), "spin +1: e2 = (-cos th, 0, -sin th)");
    check_vec(v3_cross(e1, e2), a, "spin +1: e1 x e2 = a (right-handed about thrust)");
    frame_rotor_basis(th, -1, &a, &e1, &e2);
    check_vec(e1, v3(0, 1, 0), "spin -1: e1 left");
    check_vec(e2, xb, "spin -1: e2 = +x_b (forward)");
    check_vec(v3_cross(e1, e2), v3_scale(a, -1), "spin -1: e1 x e2 = -a");
    CHECK(fabs(v3_dot(a, e2)) < TOL && fabs(v3_dot(a, e1)) < TOL, "basis: e1, e2 in the disk");

    /* Blade azimuth: right-handed about the thrust axis from the left, for
     * both spins (frame_blade_dir takes no spin). */
    check_vec(frame_blade_dir(th, 0), v3(0, 1, 0), "psi 0: left");
    check_vec(frame_blade_dir(th, deg(90)), v3_scale(xb, -1), "psi 90: aft (-x_b)");
    check_vec(frame_blade_dir(th, deg(180)), v3(0, -1, 0), "psi 180: right");
    check_vec(frame_blade_dir(th, deg(270)), xb, "psi 270: forward (+x_b)");
    {
        /* Increasing psi turns counter-clockwise seen from above (about +a):
         * (d(psi) x d(psi + dpsi)) . a > 0. */
        const vec3 b0 = frame_blade_dir(th, deg(10)), b1 = frame_blade_dir(th, deg(11));
        CHECK(v3_dot(v3_cross(b0, b1), frame_thrust_axis(th)) > 0, "psi increases about +a");
        CHECK_NEAR(v3_norm(frame_blade_dir(th, deg(123))), 1.0, TOL, "blade dir is unit");
        CHECK_NEAR(v3_dot(frame_blade_dir(th, deg(123)), frame_thrust_axis(th)), 0.0, TOL,
                   "blade dir in the disk plane");
    }
    /* For spin +1 the blade moves towards e2: blade dir at psi is
     * cos psi e1 + sin psi e2, for spin -1 the blade moves towards e2 = -(a x e1)
     * i.e. towards decreasing psi. */
    frame_rotor_basis(th, +1, &a, &e1, &e2);
    check_vec(frame_blade_dir(th, deg(40)),
              v3_add(v3_scale(e1, cos(deg(40))), v3_scale(e2, sin(deg(40)))),
              "spin +1: blade dir = cos psi e1 + sin psi e2");
    frame_rotor_basis(th, -1, &a, &e1, &e2);
    check_vec(frame_blade_dir(th, deg(-40)),
              v3_add(v3_scale(e1, cos(deg(40))), v3_scale(e2, sin(deg(40)))),
              "spin -1: e2 side is psi < 0");
}

int main(void)
{
    test_vec();
    test_body_axes();
    test_transforms();
    test_sphere();
    test_rotor();
    return check_done();
}
