/* Launching from the noise sphere (docs/physics.md §4.2, §5.4): the launch grid,
 * the sphere's interpolation, the retarded geometry of a moving source
 * against the closed form of docs/physics.md §4.2, and the field of a moving source. */
#include "beamcase.h"

#include "atmos.h"

static double complex smooth(vec3 d, void *ctx)
{
    (void)ctx;
    return (1.5 + 0.5 * d.x - 0.3 * d.z + 0.2 * d.x * d.y) * cexp(I * (d.z - 0.5 * d.y));
}

/* A moving source's sphere as hanson writes it: the amplitude times the
 * phase e^(i k r_e) of the retarded distance (docs/physics.md §4.2, 4.3). */
struct moving {
    double k, M, gamma, Rs;
};

static double complex moving_sphere(vec3 d, void *ctx)
{
    const struct moving *mv = ctx;
    double cv = d.x * cos(mv->gamma) + d.z * sin(mv->gamma), sv2 = 1 - cv * cv;
    double re = mv->Rs / (sqrt(1 - mv->M * mv->M * sv2) - mv->M * cv);
    return cabs(smooth(d, NULL)) * cexp(I * mv->k * re);
}

int main(void)
{
    /* the grid: unit directions, about 4 pi / dtheta^2 of them, spacing
     * vectors orthogonal to the direction */
    {
        struct launch_dir *L;
        int n = launch_grid(2 * M_PI / 180, 0.7, &L);
        double area = 0, worst = 0;
        for (int i = 0; i < n; i++) {
            area += v3_norm(v3_cross(L[i].dr[0], L[i].dr[1]));
            worst = fmax(worst, fabs(v3_norm(L[i].r) - 1) + fabs(v3_dot(L[i].r, L[i].dr[0])) +
                                    fabs(v3_dot(L[i].r, L[i].dr[1])));
        }
        CHECK(worst < 1e-12, "launch directions are unit vectors, their spacing vectors tangent");
        CHECK_NEAR(area, 4 * M_PI, 0.01, "the beams' solid angles add up to 4 pi (sr)");
        free(L);
    }
    /* interpolation: exact at the nodes, close between them */
    {
        struct sphere_grid g;
        case_sphere(&g, 5, smooth, NULL);
        double at_node = 0, between = 0;
        for (int i = 1; i < g.nlat - 1; i += 3)
            for (int j = 0; j < g.nlon; j += 5) {
                vec3 d = frame_sphere_dir(g.lat0 + i * g.dlat, g.lon0 + j * g.dlon);
                at_node = fmax(at_node, cabs(sphere_grid_at(&g, d) - smooth(d, NULL)));
                vec3 e =
                    frame_sphere_dir(g.lat0 + (i + 0.37) * g.dlat, g.lon0 + (j + 0.61) * g.dlon);
                between = fmax(between, cabs(sphere_grid_at(&g, e) - smooth(e, NULL)) /
                                            cabs(smooth(e, NULL)));
            }
        CHECK(at_node < 1e-12, "the interpolated sphere passes through its nodes");
        char what[120];
        snprintf(what, sizeof what,
                 "between nodes (5 deg grid) within 1e-3 of a smooth field (%.2g)", between);
        CHECK(between < 1e-3, what);
        vec3 pole = v3(0, 0, -1);
        CHECK(cabs(sphere_grid_at(&g, pole) - smooth(pole, NULL)) < 1e-12,
              "straight down is the pole node");
        free(g.p);
    }
    /* the retarded geometry against docs/physics.md §4.2:
     * cos(theta) = M sin^2(theta_v) + cos(theta_v) sqrt(1 - M^2 sin^2(theta_v)),
     * r_e = S / (sqrt(1 - M^2 sin^2 theta_v) - M cos theta_v) */
    {
        const double M = 0.12, gamma = -0.1, heading = 0.8, Rs = 40;
        double worst = 0;
        for (int k = 0; k < 50; k++) {
            vec3 r = v3_unit(v3(cos(0.7 * k), sin(1.3 * k), cos(0.37 * k + 1)));
            vec3 d;
            double re;
            launch_visual(r, heading, gamma, M, Rs, &d, &re);
            vec3 xh = frame_heading_to_earth(v3(cos(gamma), 0, sin(gamma)), heading);
            double cv = v3_dot(frame_heading_to_earth(d, heading), xh), sv2 = 1 - cv * cv;
            double ct = M * sv2 + cv * sqrt(1 - M * M * sv2);
            double re_x = Rs / (sqrt(1 - M * M * sv2) - M * cv);
            worst = fmax(worst, fabs(v3_dot(r, xh) - ct) + fabs(re - re_x) / Rs);
        }
        CHECK(worst < 1e-12, "visual direction and retarded distance follow docs/physics.md 4.2");
    }
    /* a moving source: the beam along r carries the sphere's level at the
     * visual direction d, heard at r_e (docs/physics.md §1.5) */
    {
        const double T = 293.15, pa = 101325, rh = 70;
        struct profile *air = profile_uniform(T, pa, rh);
        struct case_run c = case_defaults();
        c.V = 40, c.gamma = -0.15, c.heading = 0.3, c.Rs = 30;
        double M = c.V / atmos_sound_speed(T), alpha = atmos_absorption_dBpm(c.f_Hz, T, pa, rh);
        struct moving mv = {2 * M_PI * c.f_Hz / atmos_sound_speed(T), M, c.gamma, c.Rs};
        struct sphere_grid g;
        case_sphere(&g, 5, moving_sphere, &mv);
        vec3 src = v3(0, 0, 200),
             dirs[4] = {v3(0, 0, -1), v3_unit(v3(1, 0.2, -1)), v3_unit(v3(-1, 0.1, -0.5)),
                        v3_unit(v3(0.4, 0.3, -0.2))};
        vec3 p[4];
        for (int k = 0; k < 4; k++)
            p[k] = v3_add(src, v3_scale(dirs[k], 400));
        double complex out[4];
        case_field(NULL, air, &g, src, p, 4, &c, out, NULL);
        double worst = 0;
        for (int k = 0; k < 4; k++) {
            vec3 d;
            double re;
            launch_visual(dirs[k], c.heading, c.gamma, M, c.Rs, &d, &re);
            double want = 20 * log10(cabs(smooth(d, NULL)) * re / 400 / 20e-6) - alpha * 400;
            worst = fmax(worst, fabs(case_spl(out[k], 0) - want));
        }
        char what[160];
        snprintf(what, sizeof what,
                 "moving source (M 0.12): the level at 400 m is the sphere's at the visual "
                 "direction, from r_e, within 0.1 dB (worst %.3f dB)",
                 worst);
        CHECK(worst < 0.1, what);
        free(g.p);
        profile_free(air);
    }
    return check_done();
}
