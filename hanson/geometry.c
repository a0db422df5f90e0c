#include "geometry.h"

#include <math.h>

vec3 hub_in_heading(double pitch, double hx, double hy, double hz)
{
    /* body axes in H: x_b = (cos th, 0, sin th), y_b = (0, -1, 0),
     * z_b = (sin th, 0, -cos th) (docs/physics.md §1.1) */
    double c = cos(pitch), s = sin(pitch);
    return v3(hx * c + hz * s, -hy, hx * s - hz * c);
}

int observe(const struct flight_state *fs, vec3 hub, int spin, vec3 mic, struct hanson_observer *o,
            double *cos_alpha)
{
    double M = fs->V_mps / fs->c0_mps;
    if (!(M < 1) || !(M >= 0)) return -1;
    vec3 x = fs->V_mps > 1e-9 ? v3(cos(fs->gamma_rad), 0, sin(fs->gamma_rad)) : v3(1, 0, 0);
    vec3 a, e1, e2;
    frame_rotor_basis(fs->pitch_rad, spin, &a, &e1, &e2);
    vec3 S = v3_sub(mic, hub);
    double Sn = v3_norm(S);
    if (!(Sn > 0)) return -1;
    double cv = v3_dot(S, x) / Sn, sv2 = fmax(0, 1 - cv * cv);
    double re = Sn / (sqrt(1 - M * M * sv2) - M * cv);
    vec3 r = v3_scale(v3_add(S, v3_scale(x, M * re)), 1 / re);
    o->r_e_m = re;
    o->cos_theta = v3_dot(r, x);
    o->cos_theta_a = v3_dot(r, a);
    o->phi_a_rad = atan2(v3_dot(r, e2), v3_dot(r, e1));
    *cos_alpha = v3_dot(x, a);
    return 0;
}
