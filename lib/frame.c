/* frame: the frames and signs of docs/physics.md §1.  See frame.h. */
#include "frame.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

double frame_deg2rad(double deg)
{
    return deg * (PI / 180.0);
}

double frame_rad2deg(double rad)
{
    return rad * (180.0 / PI);
}

/* Rotation by angle psi about +z (counter-clockwise seen from above):
 * R_z(psi) v = (c v.x - s v.y, s v.x + c v.y, v.z). */
static vec3 rot_z(vec3 v, double psi)
{
    const double c = cos(psi), s = sin(psi);
    return v3(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
}

void frame_body_axes(double pitch, double heading, vec3 *xb, vec3 *yb, vec3 *zb)
{
    const double ct = cos(pitch), st = sin(pitch);
    /* docs/physics.md §1.1: the body axes at heading 0, then
     * rotated by the heading about +z. */
    if (xb) *xb = rot_z(v3(ct, 0.0, st), heading);
    if (yb) *yb = rot_z(v3(0.0, -1.0, 0.0), heading);
    if (zb) *zb = rot_z(v3(st, 0.0, -ct), heading);
}

vec3 frame_body_to_earth(vec3 v_b, double pitch, double heading)
{
    vec3 xb, yb, zb;
    frame_body_axes(pitch, heading, &xb, &yb, &zb);
    /* v_e = [x_b y_b z_b] v_b (columns are the body axes in E). */
    return v3_add(v3_add(v3_scale(xb, v_b.x), v3_scale(yb, v_b.y)), v3_scale(zb, v_b.z));
}

vec3 frame_earth_to_body(vec3 v_e, double pitch, double heading)
{
    vec3 xb, yb, zb;
    frame_body_axes(pitch, heading, &xb, &yb, &zb);
    /* v_b = [x_b y_b z_b]^T v_e (the matrix is orthogonal). */
    return v3(v3_dot(v_e, xb), v3_dot(v_e, yb), v3_dot(v_e, zb));
}

vec3 frame_heading_to_earth(vec3 v_h, double heading)
{
    return rot_z(v_h, heading);
}

vec3 frame_earth_to_heading(vec3 v_e, double heading)
{
    return rot_z(v_e, -heading);
}

vec3 frame_sphere_dir(double lat, double lon)
{
    /* docs/physics.md §1.5: d = (cos lat cos lon, cos lat sin lon, sin lat) in H. */
    const double cl = cos(lat);
    return v3(cl * cos(lon), cl * sin(lon), sin(lat));
}

void frame_dir_latlon(vec3 d, double *lat, double *lon)
{
    /* Inverse of frame_sphere_dir; atan2 for both angles keeps full accuracy
     * near the poles and the equator (asin(d.z) would lose it at the poles). */
    const double rho = hypot(d.x, d.y);
    double la = atan2(d.z, rho);
    double lo = rho > 0.0 ? atan2(d.y, d.x) : 0.0;
    if (lo <= -PI) /* atan2 gives -pi for d.y = -0, d.x < 0: map to +pi */
        lo = PI;
    if (lat) *lat = la;
    if (lon) *lon = lo;
}

vec3 frame_thrust_axis(double pitch)
{
    /* docs/physics.md §1.3: a = -z_b = (-sin th, 0, cos th) in H. */
    return v3(-sin(pitch), 0.0, cos(pitch));
}

void frame_rotor_basis(double pitch, int spin, vec3 *a_hat, vec3 *e1, vec3 *e2)
{
    const double s = spin < 0 ? -1.0 : 1.0;
    const vec3 a = frame_thrust_axis(pitch);
    const vec3 left = v3(0.0, 1.0, 0.0);
    /* docs/physics.md §4.1: e1 = left, e2 = s (a x e1) = s (-cos th, 0, -sin th). */
    if (a_hat) *a_hat = a;
    if (e1) *e1 = left;
    if (e2) *e2 = v3_scale(v3_cross(a, left), s);
}

vec3 frame_blade_dir(double pitch, double psi)
{
    const vec3 a = frame_thrust_axis(pitch);
    const vec3 left = v3(0.0, 1.0, 0.0);
    /* Rodrigues' rotation of e1 by psi about a (a . e1 = 0):
     * R e1 = cos psi e1 + sin psi (a x e1). */
    return v3_add(v3_scale(left, cos(psi)), v3_scale(v3_cross(a, left), sin(psi)));
}
