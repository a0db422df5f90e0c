/* ray: rays of the moving-medium Hamiltonian and their dynamic ray tracing
 * in a stratified atmosphere (docs/physics.md §5.1-5.2).
 *
 *   H(x, s) = c(z) |s| + v(z).s - 1 = 0,   s the slowness, tau the travel time
 *   dx/dtau = c n + v,   ds/dtau = -|s| grad c - (grad v)^T s
 *
 * and the linearised system for the two tube vectors (dx_k, ds_k) = d(x, s) /
 * d(gamma_k), integrated together by the classical fourth-order Runge-Kutta
 * method with the step the caller gives (fixed steps: the result is a pure
 * function of the launch state). */
#ifndef BEAMTRACE_RAY_H
#define BEAMTRACE_RAY_H

#include "frame.h"
#include "profile.h"

struct ray {
    vec3 x, s;         /* position [m], slowness [s/m] */
    vec3 dx[2], ds[2]; /* tube vectors: d x / d gamma_k, d s / d gamma_k */
};

/* |a| as the square root of a.a: the lengths and slownesses here are far
 * from overflow, and hypot is slow on the hot path. */
static inline double ray_norm(vec3 a)
{
    return sqrt(v3_dot(a, a));
}

/* The group velocity c n + v at slowness s in medium m. */
vec3 ray_velocity(const struct medium *m, vec3 s);

/* One RK4 step of dtau seconds (negative steps go backwards).  With
 * straight != 0 the medium is frozen at m0 (no gradients): the straight
 * continuation of a beam past a surface (docs/physics.md §5.7). */
void ray_step(const struct profile *p, struct ray *r, double dtau);
void ray_step_straight(const struct medium *m0, struct ray *r, double dtau);

/* The ray-tube Jacobian det[V_g, dx_1, dx_2] (docs/physics.md §5.2). */
double ray_jacobian(const struct medium *m, const struct ray *r);

/* The slowness of the wave whose RAY (group velocity) runs along the unit
 * vector d, in medium m (docs/physics.md §5.4): c n = lambda d - v with
 * lambda = d.v + sqrt(c^2 - |v|^2 + (d.v)^2), s = n / (c + v.n). */
vec3 ray_slowness_for_direction(const struct medium *m, vec3 d);

/* Specular reflection of the slowness on a surface of unit normal N
 * (towards the air) in medium m (docs/physics.md §5.6): the tangential slowness
 * is kept and the normal one is the other root of H = 0, the one whose group
 * velocity leaves the surface. */
vec3 ray_reflect_slowness(const struct medium *m, vec3 s, vec3 N);

#endif
