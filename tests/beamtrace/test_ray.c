/* Rays and dynamic ray tracing (docs/physics.md §5.1-5.2): the landing points
 * and travel times of rays in a linear sound-speed gradient against the
 * exact circular arcs, the tube vectors against finite differences of
 * neighbouring rays in a sheared wind, the invariants H = 0 and s.dx = 0,
 * the launch and reflection slownesses, and the profile's splines. */
#include "beamcase.h"
#include "ray.h"

#include "atmos.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static struct profile *write_profile(int n, const double *z, const double *T, const double *wx,
                                     const double *wy)
{
    return case_profile(n, z, T, wx, wy, 50);
}

/* A ray from x0 along the ray direction d, traced until it crosses z = 0
 * (the last step bisected to 1e-10 m): its landing x and travel time. */
static void land(const struct profile *p, vec3 x0, vec3 d, double *x_land, double *tau)
{
    struct medium m;
    profile_at(p, x0.z, &m);
    struct ray r = {0};
    r.x = x0, r.s = ray_slowness_for_direction(&m, d);
    double t = 0, h = 10 / m.c;
    for (int n = 0; n < 100000; n++) {
        struct ray q = r;
        ray_step(p, &q, h);
        if (q.x.z < 0) {
            double lo = 0, hi = h;
            for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
                double mid = 0.5 * (lo + hi);
                q = r;
                ray_step(p, &q, mid);
                if (q.x.z < 0)
                    hi = mid;
                else
                    lo = mid;
            }
            q = r;
            ray_step(p, &q, lo);
            *x_land = hypot(q.x.x, q.x.y);
            *tau = t + lo;
            return;
        }
        r = q;
        t += h;
    }
    *x_land = *tau = NAN;
}

int main(void)
{
    /* the profile's spline reproduces a linear c where it is exact */
    {
        struct profile *p = case_linear_c(340, 0.05);
        double worst = 0;
        for (double z = 0; z <= 300; z += 7.3) {
            struct medium m;
            profile_at(p, z, &m);
            worst = fmax(worst, fabs(m.c - (340 + 0.05 * z)));
        }
        CHECK(worst < 1e-3, "the spline of T(z) = (c0 + g z)^2 / (gamma R) gives c within 1 mm/s");
        profile_free(p);
    }
    /* circular arcs: Snell's xi = cos(theta)/c; x = (sin ts - sin tg)/(xi g),
     * tau = (atanh(sin ts) - atanh(sin tg))/g, cos tg = xi c0 */
    {
        static const double gs[2] = {0.05, -0.05}, elev[3] = {-5, -20, -60};
        double wx = 0, wt = 0;
        for (int a = 0; a < 2; a++) {
            double c0 = 340, g = gs[a], hs = 100;
            struct profile *p = case_linear_c(c0, g);
            for (int b = 0; b < 3; b++) {
                double ts = elev[b] * M_PI / 180, xi = cos(ts) / (c0 + g * hs);
                if (xi * c0 >= 1) continue;
                double tg = -acos(xi * c0);
                double xe = (sin(ts) - sin(tg)) / (xi * g);
                double te = (atanh(sin(ts)) - atanh(sin(tg))) / g;
                double xl, tl;
                vec3 d = v3(cos(ts) * cos(0.4), cos(ts) * sin(0.4), sin(ts));
                land(p, v3(0, 0, hs), d, &xl, &tl);
                printf("# g %+.2f 1/s, elevation %g deg: landing %.6f m (exact %.6f), travel time "
                       "%.9f s (exact %.9f)\n",
                       g, elev[b], xl, xe, tl, te);
                wx = fmax(wx, fabs(xl - xe));
                wt = fmax(wt, fabs(tl - te));
            }
            profile_free(p);
        }
        CHECK(wx < 1e-3,
              "linear gradient: ray landing points on the exact circular arcs within 1 mm");
        CHECK(wt < 1e-6, "linear gradient: travel times of the circular arcs within 1 us");
    }
    /* the tube vectors against finite differences of neighbouring rays in a
     * sheared, curved wind and temperature profile */
    {
        static const double z[6] = {0, 50, 120, 250, 400, 700},
                            T[6] = {295, 294, 293.5, 292, 291.5, 290};
        static const double wx[6] = {0, 3, 5, 6, 8, 9}, wy[6] = {0, -1, -2, -2, -1, 1};
        struct profile *p = write_profile(6, z, T, wx, wy);
        vec3 x0 = v3(0, 0, 650);
        struct medium m0;
        profile_at(p, x0.z, &m0);
        const double e0 = -0.3, a0 = 0.5, eps = 1e-6;
        struct ray r[5];
        for (int k = 0; k < 5; k++) {
            double e = e0 + (k == 1   ? eps
                             : k == 2 ? -eps
                                      : 0),
                   az = a0 + (k == 3   ? eps
                              : k == 4 ? -eps
                                       : 0);
            vec3 d = v3(cos(e) * cos(az), cos(e) * sin(az), sin(e));
            memset(&r[k], 0, sizeof r[k]);
            r[k].x = x0, r[k].s = ray_slowness_for_direction(&m0, d);
        }
        for (int j = 0; j < 2; j++) {
            r[0].dx[j] = v3(0, 0, 0);
            r[0].ds[j] = v3_scale(v3_sub(r[1 + 2 * j].s, r[2 + 2 * j].s), 1 / (2 * eps));
        }
        double s_dx0 = 0;
        for (int n = 0; n < 300; n++)
            for (int k = 0; k < 5; k++)
                ray_step(p, &r[k], 0.01);
        double worst = 0, inv = 0;
        for (int j = 0; j < 2; j++) {
            vec3 fd = v3_scale(v3_sub(r[1 + 2 * j].x, r[2 + 2 * j].x), 1 / (2 * eps));
            worst = fmax(worst, v3_norm(v3_sub(fd, r[0].dx[j])) / v3_norm(fd));
            inv = fmax(inv, fabs(v3_dot(r[0].s, r[0].dx[j])) * m0.c / v3_norm(r[0].dx[j]));
        }
        printf("# dynamic ray tracing: relative difference to finite differences %.3g, s.dx %.3g\n",
               worst, inv);
        CHECK(worst < 1e-6,
              "tube vectors = finite differences of neighbouring rays (wind shear, 1e-6)");
        CHECK(inv < 1e-8 + s_dx0, "the tube stays on the wavefront: s.dx = 0 within 1e-8");
        struct medium m;
        profile_at(p, r[0].x.z, &m);
        vec3 v = v3(m.vx, m.vy, 0);
        CHECK_NEAR(m.c * v3_norm(r[0].s) + v3_dot(v, r[0].s), 1, 1e-10,
                   "H = c|s| + v.s = 1 holds along the ray after 3 s");
        /* launch slowness: the ray runs along d; reflection keeps H = 0 */
        vec3 d = v3_unit(v3(0.3, -0.5, -0.8));
        vec3 s = ray_slowness_for_direction(&m, d);
        vec3 vg = ray_velocity(&m, s);
        CHECK(v3_norm(v3_cross(v3_unit(vg), d)) < 1e-12 && v3_dot(vg, d) > 0,
              "the launch slowness makes the group velocity run along the given direction");
        CHECK_NEAR(m.c * v3_norm(s) + v3_dot(v, s), 1, 1e-12, "and lies on H = 0");
        vec3 N = v3_unit(v3(0.6, 0.2, 0.5));
        vec3 sr = ray_reflect_slowness(&m, s, N);
        vec3 t0 = v3_sub(s, v3_scale(N, v3_dot(s, N))), t1 = v3_sub(sr, v3_scale(N, v3_dot(sr, N)));
        CHECK_NEAR(m.c * v3_norm(sr) + v3_dot(v, sr), 1, 1e-12,
                   "reflection in wind: the reflected slowness lies on H = 0");
        CHECK(v3_norm(v3_sub(t0, t1)) < 1e-15 && v3_dot(ray_velocity(&m, sr), N) > 0,
              "and keeps the tangential slowness, leaving the surface");
        vec3 s_still = v3_scale(d, 1 / m.c);
        vec3 sq =
            ray_reflect_slowness(&(struct medium){m.c, 0, 0, 0, 0, 0, 0, 0, 0, m.rho}, s_still, N);
        vec3 mirror = v3_sub(s_still, v3_scale(N, 2 * v3_dot(s_still, N)));
        CHECK(v3_norm(v3_sub(sq, mirror)) < 1e-12 * v3_norm(s_still),
              "still air: the reflection is the mirror image");
        profile_free(p);
    }
    /* absorption table against lib/atmos */
    {
        static const double z[3] = {0, 100, 300}, T[3] = {295, 290, 285};
        struct profile *p = write_profile(3, z, T, NULL, NULL);
        struct absorption a;
        absorption_init(&a, p, 2000);
        double Tz, pz, rh;
        profile_air(p, 150.5, &Tz, &pz, &rh);
        CHECK_NEAR(absorption_at(&a, 150.5), atmos_absorption_dBpm(2000, Tz, pz, rh), 1e-5,
                   "the absorption table follows ISO 9613-1 along the profile (1e-5 dB/m)");
        absorption_free(&a);
        profile_free(p);
    }
    return check_done();
}
