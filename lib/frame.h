/* frame: 3-vectors and the frames and signs of docs/physics.md §1.
 *
 *   E  earth:   x along the track, y left, z up.
 *   b  body:    x nose, y right, z down; pitch theta > 0 nose up.
 *   H  heading: origin at the CG, x along the heading, y left, z up, not pitched.
 *
 * heading psi turns counter-clockwise about +z (0 along +x of E, pi/2 along
 * +y).  Angles are in radians.  Everything here is a pure function. */
#ifndef VTOL_FRAME_H
#define VTOL_FRAME_H

#include <math.h>

typedef struct {
    double x, y, z;
} vec3;

/* The vector (x, y, z). */
static inline vec3 v3(double x, double y, double z)
{
    vec3 v = {x, y, z};
    return v;
}

/* a + b. */
static inline vec3 v3_add(vec3 a, vec3 b)
{
    return v3(a.x + b.x, a.y + b.y, a.z + b.z);
}

/* a - b. */
static inline vec3 v3_sub(vec3 a, vec3 b)
{
    return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}

/* s a. */
static inline vec3 v3_scale(vec3 a, double s)
{
    return v3(s * a.x, s * a.y, s * a.z);
}

/* a . b. */
static inline double v3_dot(vec3 a, vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* a x b (right-handed). */
static inline vec3 v3_cross(vec3 a, vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* |a|, without overflow for large components. */
static inline double v3_norm(vec3 a)
{
    return hypot(hypot(a.x, a.y), a.z);
}

/* a / |a|; the zero vector is returned as it is (test v3_norm first if a zero
 * vector is an error for the caller). */
static inline vec3 v3_unit(vec3 a)
{
    double n = v3_norm(a);
    return n > 0.0 ? v3_scale(a, 1.0 / n) : a;
}

/* Degrees to radians and back. */
double frame_deg2rad(double deg);
double frame_rad2deg(double rad);

/* The body axes in earth components for pitch (rad, + nose up) and heading
 * (rad, counter-clockwise about +z from +x).  At heading 0:
 *   x_b = (cos th, 0, sin th), y_b = (0, -1, 0), z_b = (sin th, 0, -cos th);
 * the heading rotates all three about +z.  The triad is orthonormal and
 * right-handed (x_b x y_b = z_b).  Any output pointer may be NULL. */
void frame_body_axes(double pitch, double heading, vec3 *xb, vec3 *yb, vec3 *zb);

/* Body components v_b -> earth components (v_b.x x_b + v_b.y y_b + v_b.z z_b). */
vec3 frame_body_to_earth(vec3 v_b, double pitch, double heading);

/* Earth components v_e -> body components (v_e . x_b, v_e . y_b, v_e . z_b);
 * the inverse of frame_body_to_earth. */
vec3 frame_earth_to_body(vec3 v_e, double pitch, double heading);

/* Heading-frame components -> earth components: rotation by +heading about +z. */
vec3 frame_heading_to_earth(vec3 v_h, double heading);

/* Earth components -> heading-frame components: rotation by -heading about +z;
 * the inverse of frame_heading_to_earth. */
vec3 frame_earth_to_heading(vec3 v_e, double heading);

/* The unit noise-sphere direction in H at latitude lat and longitude lon (rad):
 * d = (cos lat cos lon, cos lat sin lon, sin lat).  lon 0 is the nose, lon pi/2
 * the left side, lat -pi/2 straight down. */
vec3 frame_sphere_dir(double lat, double lon);

/* The latitude and longitude (rad) of a direction d in H (d need not be unit):
 * lat = atan2(d.z, |(d.x, d.y)|) in [-pi/2, pi/2], lon = atan2(d.y, d.x) in
 * (-pi, pi].  On the poles (d.x = d.y = 0) lon is 0; the zero vector gives
 * lat = lon = 0. */
void frame_dir_latlon(vec3 d, double *lat, double *lon);

/* The thrust axis a = -z_b in H components for pitch (rad):
 * a = (-sin th, 0, cos th).  Nose up tilts the thrust aft. */
vec3 frame_thrust_axis(double pitch);

/* The rotor azimuth basis in H (docs/physics.md §1.3 and §4.1) for pitch (rad)
 * and spin (+1 counter-clockwise seen from above, -1 clockwise; any negative
 * value counts as -1, anything else as +1):
 *   a_hat = thrust axis (-sin th, 0, cos th),  e1 = left (0, 1, 0),
 *   e2 = spin (a_hat x e1) = spin (-cos th, 0, -sin th),
 * so that the blade turns from e1 towards e2 (for spin +1, e2 = -x_b, aft).
 * Any output pointer may be NULL. */
void frame_rotor_basis(double pitch, int spin, vec3 *a_hat, vec3 *e1, vec3 *e2);

/* The unit vector in the disk plane (H components) at blade azimuth psi (rad),
 * measured right-handed about the thrust axis from the left direction e1,
 * whatever the spin: cos psi e1 + sin psi (a_hat x e1).  psi = 0 left,
 * pi/2 aft (-x_b), pi right, 3 pi/2 forward (+x_b). */
vec3 frame_blade_dir(double pitch, double psi);

#endif
