/* Caustics (docs/physics.md §5.5): one beam focused in uniform air, read on its
 * axis before and after the focus.  Past a line focus the phase falls
 * behind by pi/2, past a point focus by pi (e^(-i omega t): the Gouy phase
 * of a focused wave); the amplitude follows the tube's area, 1/|J|^(1/2). */
#include "beamcase.h"

#include "atmos.h"
#include "beam.h"

/* The on-axis phasor of a beam launched at the origin along +x with tube
 * vectors w e_y, w e_z converging to foci at Fy and Fz (0: no focus), at
 * receivers x[0..n). */
static void focused(const double *x, int n, double Fy, double Fz, double f_Hz, double complex *out)
{
    struct profile *air = profile_uniform(293.15, 101325, 0);
    struct medium m;
    profile_at(air, 0, &m);
    vec3 p[8];
    for (int i = 0; i < n; i++)
        p[i] = v3(x[i], 0, 0);
    struct rxindex ix;
    rxindex_build(&ix, p, n);
    double omega = 2 * M_PI * f_Hz;
    struct absorption abs;
    absorption_init(&abs, air, f_Hz);
    abs.a_dBpm[0] = 0; /* the amplitude of the tube alone */
    struct beam_env env = {0};
    env.atm = air, env.nch = 1, env.omega = &omega, env.abs = &abs, env.ix = &ix;
    for (int k = 0; k < 6; k++)
        env.domain[k] = env.roi[k] = k % 2 ? INFINITY : -INFINITY;
    env.roi[0] = 0, env.roi[1] = 200, env.roi[2] = env.roi[4] = -1, env.roi[3] = env.roi[5] = 1;
    env.max_path_m = 1000, env.step_m = 7, env.floor_Pa = 0;
    const double w = 0.5;
    double complex a0 = 1;
    struct beam_start b = {
        {v3(0, 0, 0),
         v3(1 / m.c, 0, 0),
         {v3(0, w, 0), v3(0, 0, w)},
         {v3(0, Fy ? -w / (m.c * Fy) : 0, 0), v3(0, 0, Fz ? -w / (m.c * Fz) : 0)}},
        &a0};
    struct contrib c;
    contrib_init(&c, 1);
    struct beam_stats st = {0, 0, 0, 0};
    beam_trace(&env, &b, &c, &st);
    for (int i = 0; i < n; i++)
        out[i] = 0;
    for (int j = 0; j < c.n; j++)
        out[c.rx[j]] += c.v[j];
    contrib_free(&c);
    absorption_free(&abs);
    rxindex_free(&ix);
    profile_free(air);
}

int main(void)
{
    const double f = 100, c0 = atmos_sound_speed(293.15), k = 2 * M_PI * f / c0;
    static const double x[2] = {30, 130};
    double complex line[2], point[2];
    focused(x, 2, 80, 0, f, line);
    focused(x, 2, 80, 80, f, point);
    /* on the axis the window is 1 and the tube's transverse size goes as
     * |1 - x/F| (and 1 without focus) */
    double dphi_line = carg(line[1] / line[0] * cexp(-I * k * (x[1] - x[0])));
    double dphi_point = carg(point[1] / point[0] * cexp(-I * k * (x[1] - x[0])));
    CHECK_NEAR(dphi_line, -M_PI / 2, 1e-6, "past a line focus the phase is pi/2 behind (rad)");
    CHECK_NEAR(fabs(dphi_point), M_PI, 1e-6, "past a point focus the phase is pi behind (rad)");
    double ratio_line = cabs(line[1] / line[0]),
           want_line = sqrt(fabs(1 - x[0] / 80) / fabs(1 - x[1] / 80));
    double ratio_point = cabs(point[1] / point[0]),
           want_point = fabs(1 - x[0] / 80) / fabs(1 - x[1] / 80);
    CHECK_NEAR(ratio_line, want_line, 1e-9,
               "the amplitude follows the line-focused tube, |J|^(-1/2)");
    CHECK_NEAR(ratio_point, want_point, 1e-9, "and the point-focused one");
    return check_done();
}
