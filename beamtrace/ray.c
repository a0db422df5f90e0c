/* ray: the ray and dynamic ray equations (see ray.h). */
#include "ray.h"

#include <math.h>

vec3 ray_velocity(const struct medium *m, vec3 s)
{
    double k = m->c / ray_norm(s);
    return v3(k * s.x + m->vx, k * s.y + m->vy, k * s.z);
}

/* The right-hand side of the ray and dynamic ray equations in a stratified
 * medium: only d/dz of c and v are nonzero, so (docs/physics.md §5.2)
 *   (H_sx dx)_i = (n_i c' + v_i') dx_z,      H_ss ds = (c/|s|)(ds - n (n.ds)),
 *   (H_xx dx)_z = (|s| c'' + s.v'') dx_z,    (H_xs ds)_z = c' n.ds + v'.ds. */
static void deriv(const struct medium *m, const struct ray *r, struct ray *d)
{
    double sn = ray_norm(r->s);
    vec3 n = v3_scale(r->s, 1 / sn);
    vec3 v1 = v3(m->vx1, m->vy1, 0);
    d->x = v3(m->c * n.x + m->vx, m->c * n.y + m->vy, m->c * n.z);
    d->s = v3(0, 0, -sn * m->c1 - (r->s.x * m->vx1 + r->s.y * m->vy1));
    vec3 hsx = v3(n.x * m->c1 + m->vx1, n.y * m->c1 + m->vy1, n.z * m->c1);
    double hxx = sn * m->c2 + r->s.x * m->vx2 + r->s.y * m->vy2;
    double k = m->c / sn;
    for (int j = 0; j < 2; j++) {
        vec3 dx = r->dx[j], ds = r->ds[j];
        double nds = v3_dot(n, ds);
        d->dx[j] = v3_add(v3_scale(hsx, dx.z), v3_scale(v3_sub(ds, v3_scale(n, nds)), k));
        d->ds[j] = v3(0, 0, -hxx * dx.z - (m->c1 * nds + v3_dot(v1, ds)));
    }
}

/* y + h k, component by component (struct ray is 18 doubles). */
static struct ray axpy(const struct ray *y, double h, const struct ray *k)
{
    struct ray o;
    const double *a = (const double *)y, *b = (const double *)k;
    double *c = (double *)&o;
    for (int i = 0; i < 18; i++)
        c[i] = a[i] + h * b[i];
    return o;
}

static void rk4(const struct profile *p, const struct medium *frozen, struct ray *r, double h)
{
    struct medium m;
    struct ray k[4], y;
    for (int stage = 0; stage < 4; stage++) {
        static const double at[4] = {0, 0.5, 0.5, 1};
        y = stage ? axpy(r, at[stage] * h, &k[stage - 1]) : *r;
        if (frozen)
            m = *frozen;
        else
            profile_at(p, y.x.z, &m);
        deriv(&m, &y, &k[stage]);
    }
    double *o = (double *)r;
    const double *k0 = (const double *)&k[0], *k1 = (const double *)&k[1];
    const double *k2 = (const double *)&k[2], *k3 = (const double *)&k[3];
    for (int i = 0; i < 18; i++)
        o[i] += h / 6 * (k0[i] + 2 * k1[i] + 2 * k2[i] + k3[i]);
}

void ray_step(const struct profile *p, struct ray *r, double dtau)
{
    rk4(p, NULL, r, dtau);
}

void ray_step_straight(const struct medium *m0, struct ray *r, double dtau)
{
    struct medium m = *m0;
    m.c1 = m.c2 = m.vx1 = m.vx2 = m.vy1 = m.vy2 = 0;
    rk4(NULL, &m, r, dtau);
}

double ray_jacobian(const struct medium *m, const struct ray *r)
{
    return v3_dot(ray_velocity(m, r->s), v3_cross(r->dx[0], r->dx[1]));
}

vec3 ray_slowness_for_direction(const struct medium *m, vec3 d)
{
    vec3 v = v3(m->vx, m->vy, 0);
    double dv = v3_dot(d, v);
    double lambda = dv + sqrt(m->c * m->c - v3_dot(v, v) + dv * dv);
    vec3 n = v3_unit(v3_sub(v3_scale(d, lambda), v));
    return v3_scale(n, 1 / (m->c + v3_dot(v, n)));
}

vec3 ray_reflect_slowness(const struct medium *m, vec3 s, vec3 N)
{
    /* s' = s_t + sigma N with c |s'| = q - sigma v_N, q = 1 - v.s_t: a
     * quadratic (c^2 - v_N^2) sigma^2 + 2 q v_N sigma + c^2 |s_t|^2 - q^2 = 0
     * whose roots are the incoming sigma_in = s.N and, by Vieta, the
     * reflected one. */
    vec3 v = v3(m->vx, m->vy, 0);
    double sin_ = v3_dot(s, N), vN = v3_dot(v, N);
    vec3 st = v3_sub(s, v3_scale(N, sin_));
    double q = 1 - v3_dot(v, st), c2 = m->c * m->c;
    double prod = (c2 * v3_dot(st, st) - q * q) / (c2 - vN * vN);
    double sout = sin_ != 0 ? prod / sin_ : 0;
    return v3_add(st, v3_scale(N, sout));
}
