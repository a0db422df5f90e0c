/* beam: tracing one Gaussian beam and evaluating it at the receivers (see
 * beam.h). */
#include "beam.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Windows are dropped beyond a^2 + b^2 = CUT2 (4 widths: the lattice sum of
 * the rest is e^-8 = 3e-4 of the whole, 0.003 dB). */
#define CUT2 16.0
/* Beams whose reflection product falls below this are dropped (docs/physics.md §5.6). */
#define R_KILL 1e-5
/* How far a receiver may lie on the wrong side of a surface and still count
 * as on it [m]. */
#define SIDE_TOL 1e-6
/* Surfaces whose normal has a larger z component are found by the downward
 * search of mirror_below. */
#define UP_FACING 0.5

struct bstate {
    struct ray r;
    struct medium m;
    double tau, path;          /* travel time [s] and arc length [m] since launch */
    vec3 vg;                   /* group velocity */
    double J, num;             /* det[vg, dx1, dx2]; rho c^2 (1 - v.s) */
    vec3 inv[3];               /* rows of [vg dx1 dx2]^-1 */
    int nc;                    /* caustics passed (KMAH index) */
    double reach;              /* the window's reach (4 widths) [m] */
    double reach_rate;         /* how fast it grows [m/s] */
    double atten[BEAM_MAX_CH]; /* absorption so far [dB] */
};

struct tracer {
    const struct beam_env *env;
    const double complex *a0;
    double complex R[BEAM_MAX_CH]; /* product of the reflection coefficients */
    double F0;                     /* num / |J| at launch */
    /* the last reflection: its plane, the sound speed there, the product of
     * the coefficients before it, the surface's normalised impedance per
     * channel */
    int have_last, last_rigid;
    vec3 last_p, last_n;
    double last_c;
    double complex Rb[BEAM_MAX_CH], Zl[BEAM_MAX_CH];
    struct contrib *out;
    struct beam_stats *st;
};

void contrib_init(struct contrib *c, int nch)
{
    memset(c, 0, sizeof *c);
    c->nch = nch;
}

void contrib_free(struct contrib *c)
{
    free(c->rx);
    free(c->v);
    memset(c, 0, sizeof *c);
}

static double complex *contrib_add(struct contrib *c, int rx)
{
    if (c->n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 256;
        c->rx = err_xrealloc(c->rx, (size_t)c->cap * sizeof *c->rx);
        c->v = err_xrealloc(c->v, (size_t)c->cap * c->nch * sizeof *c->v);
    }
    c->rx[c->n] = rx;
    return &c->v[(size_t)c->n++ * c->nch];
}

/* The derived quantities of a state whose ray and medium are set. */
static void finish(struct bstate *s)
{
    s->vg = ray_velocity(&s->m, s->r.s);
    vec3 c0 = s->vg, c1 = s->r.dx[0], c2 = s->r.dx[1];
    vec3 r0 = v3_cross(c1, c2), r1 = v3_cross(c2, c0), r2 = v3_cross(c0, c1);
    s->J = v3_dot(c0, r0);
    double k = s->J != 0 ? 1 / s->J : 0;
    s->inv[0] = v3_scale(r0, k), s->inv[1] = v3_scale(r1, k), s->inv[2] = v3_scale(r2, k);
    vec3 v = v3(s->m.vx, s->m.vy, 0);
    s->num = s->m.rho * s->m.c * s->m.c * (1 - v3_dot(v, s->r.s));
    s->reach = 4 * sqrt(v3_dot(c1, c1) + v3_dot(c2, c2));
    /* d(dx)/dtau = (c/|s|)(ds - n (n.ds)) + (terms of the gradients) */
    double sn = ray_norm(s->r.s), g = 0;
    vec3 n = v3_scale(s->r.s, 1 / sn);
    for (int j = 0; j < 2; j++) {
        vec3 ds = s->r.ds[j];
        vec3 w = v3_scale(v3_sub(ds, v3_scale(n, v3_dot(n, ds))), s->m.c / sn);
        g += v3_dot(w, w);
    }
    s->reach_rate = 4 * sqrt(g);
}

static double lerp(double a, double b, double f)
{
    return a + f * (b - a);
}

static vec3 vlerp(vec3 a, vec3 b, double f)
{
    return v3(lerp(a.x, b.x, f), lerp(a.y, b.y, f), lerp(a.z, b.z, f));
}

/* The state between s0 and s1 at fraction f (straight-line interpolation of
 * the ray, the tube and the group velocity; exact for straight rays). */
static void between(const struct bstate *s0, const struct bstate *s1, double f, struct bstate *o)
{
    o->r.x = vlerp(s0->r.x, s1->r.x, f);
    o->r.s = vlerp(s0->r.s, s1->r.s, f);
    for (int k = 0; k < 2; k++) {
        o->r.dx[k] = vlerp(s0->r.dx[k], s1->r.dx[k], f);
        o->r.ds[k] = vlerp(s0->r.ds[k], s1->r.ds[k], f);
    }
    vec3 c0 = vlerp(s0->vg, s1->vg, f), c1 = o->r.dx[0], c2 = o->r.dx[1];
    vec3 r0 = v3_cross(c1, c2), r1 = v3_cross(c2, c0), r2 = v3_cross(c0, c1);
    o->J = v3_dot(c0, r0);
    double k = o->J != 0 ? 1 / o->J : 0;
    o->inv[0] = v3_scale(r0, k), o->inv[1] = v3_scale(r1, k), o->inv[2] = v3_scale(r2, k);
}

/* The planes a receiver must lie on the air side of, for the images and
 * continuations: a point and a normal each. */
struct sides {
    int n;
    vec3 p[2], N[2];
};

static const struct sides no_sides = {0, {{0, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {0, 0, 0}}};

static struct sides one_side(vec3 p, vec3 N)
{
    struct sides s = no_sides;
    s.n = 1, s.p[0] = p, s.N[0] = N;
    return s;
}

/* The caustics a tube passes between states a and b (a earlier): the
 * negative real eigenvalues of T = Q_b Q_a^-1, Q the 2 x 2 matrix of the
 * tube vectors' components across the ray in one basis.  Over a step
 * without a caustic T stays near the identity; a line caustic turns one
 * eigenvalue negative (det Q changes sign), a point caustic both (det Q
 * keeps its sign: it counts twice, docs/physics.md §5.5). */
static int caustics(const struct bstate *a, const struct bstate *b)
{
    vec3 t = v3_unit(a->r.s);
    vec3 u1 = v3_unit(v3_sub(a->r.dx[0], v3_scale(t, v3_dot(a->r.dx[0], t))));
    vec3 u2 = v3_cross(t, u1);
    double qa[4] = {v3_dot(u1, a->r.dx[0]), v3_dot(u1, a->r.dx[1]), v3_dot(u2, a->r.dx[0]),
                    v3_dot(u2, a->r.dx[1])};
    double qb[4] = {v3_dot(u1, b->r.dx[0]), v3_dot(u1, b->r.dx[1]), v3_dot(u2, b->r.dx[0]),
                    v3_dot(u2, b->r.dx[1])};
    double da = qa[0] * qa[3] - qa[1] * qa[2];
    if (da == 0) return 0;
    /* T = Qb adj(Qa) / det Qa */
    double t00 = (qb[0] * qa[3] - qb[1] * qa[2]) / da, t01 = (-qb[0] * qa[1] + qb[1] * qa[0]) / da;
    double t10 = (qb[2] * qa[3] - qb[3] * qa[2]) / da, t11 = (-qb[2] * qa[1] + qb[3] * qa[0]) / da;
    double tr = t00 + t11, det = t00 * t11 - t01 * t10, disc = tr * tr - 4 * det;
    if (det < 0) return 1;
    return det > 0 && tr < 0 && disc >= 0 ? 2 : 0;
}

struct visit_ctx {
    struct tracer *tr;
    const struct bstate *s0, *s1;
    const struct sides *sd;
};

/* The cosine of the last reflection's angle at a receiver at tube
 * coordinates (a, b) of m (fraction f of the step s0 s1): the receiver's own
 * specular angle, not the beam's, so that the beams of a receiver share one
 * coefficient: from the wave normal at the receiver, s + a ds_1 + b ds_2 (on
 * level ground, from its horizontal slowness by Snell's law at the ground's
 * height: rays curve between the two in a profile). */
static double specular_cos(const struct tracer *tr, const struct bstate *s0,
                           const struct bstate *s1, const struct bstate *m, double f, double a,
                           double b)
{
    const vec3 *ds = m->r.ds;
    vec3 sr = v3_add(m->r.s, v3_add(v3_scale(ds[0], a), v3_scale(ds[1], b)));
    if (fabs(tr->last_n.z) > 1 - 1e-9) { /* level ground: Snell's sin / c */
        double c_here = lerp(s0->m.c, s1->m.c, f), sh = hypot(sr.x, sr.y) / ray_norm(sr);
        double sin_g = fmin(1, tr->last_c / c_here * sh);
        return sqrt(1 - sin_g * sin_g);
    }
    return fmin(1, fabs(v3_dot(v3_unit(sr), tr->last_n)));
}

/* The beam between s0 and s1 at receiver i, if i crosses its transverse
 * plane in this step (docs/physics.md §5.3). */
static void visit(void *vctx, int i)
{
    struct visit_ctx *c = vctx;
    struct tracer *tr = c->tr;
    const struct beam_env *env = tr->env;
    const struct bstate *s0 = c->s0, *s1 = c->s1;
    vec3 xr = env->ix->p[i];
    for (int k = 0; k < c->sd->n; k++)
        if (v3_dot(v3_sub(xr, c->sd->p[k]), c->sd->N[k]) < -SIDE_TOL) return;
    vec3 d0 = v3_sub(xr, s0->r.x), d1 = v3_sub(xr, s1->r.x);
    double t0 = v3_dot(s0->inv[0], d0), t1 = v3_dot(s1->inv[0], d1);
    if (!(t0 > 0 && t1 <= 0) || s0->J == 0 || s1->J == 0) return;
    double a0 = v3_dot(s0->inv[1], d0), b0 = v3_dot(s0->inv[2], d0);
    double a1 = v3_dot(s1->inv[1], d1), b1 = v3_dot(s1->inv[2], d1);
    /* the tube coordinates move monotonically between the ends of a step
     * (the tube grows or shrinks through it), so the crossing's lie beyond
     * the nearer end's (a fifth more for the curvature of the motion) */
    if (fmin(a0 * a0 + b0 * b0, a1 * a1 + b1 * b1) > 1.2 * CUT2) return;
    /* the crossing: linear in t, then two Newton steps on the interpolated
     * state (t is linear along a straight ray up to the tube's growth) */
    double f = t0 / (t0 - t1);
    struct bstate m;
    vec3 d;
    for (int it = 0; it < 3; it++) {
        between(s0, s1, f, &m);
        if (m.J == 0) return;
        d = v3_sub(xr, m.r.x);
        double t = v3_dot(m.inv[0], d);
        if (it == 2 || fabs(t) <= 1e-12 * (t0 - t1)) break;
        f += t / (t0 - t1);
        f = f < 0 ? 0 : f > 1 ? 1 : f;
    }
    double a = v3_dot(m.inv[1], d), b = v3_dot(m.inv[2], d), q = a * a + b * b;
    if (q > CUT2) return;
    double W = exp(-0.5 * q) / (2 * M_PI);
    double amp = sqrt(lerp(s0->num, s1->num, f) / fabs(m.J) / tr->F0);
    const vec3 *dx = m.r.dx, *ds = m.r.ds;
    double tau =
        lerp(s0->tau, s1->tau, f) + 0.5 * (a * a * v3_dot(dx[0], ds[0]) +
                                           a * b * (v3_dot(dx[0], ds[1]) + v3_dot(dx[1], ds[0])) +
                                           b * b * v3_dot(dx[1], ds[1]));
    int nc = s0->nc + caustics(s0, &m);
    /* e^(-i pi nc / 2) */
    static const double complex kmah_of[4] = {1, -I, -1, I};
    double complex kmah = kmah_of[((nc % 4) + 4) % 4];
    double cr = tr->have_last && !tr->last_rigid ? specular_cos(tr, s0, s1, &m, f, a, b) : 1;
    double complex *v = contrib_add(tr->out, i);
    for (int k = 0; k < env->nch; k++) {
        double att = lerp(s0->atten[k], s1->atten[k], f);
        double complex R = tr->R[k];
        if (tr->have_last && !tr->last_rigid)
            R = tr->Rb[k] * (tr->Zl[k] * cr - 1) / (tr->Zl[k] * cr + 1);
        double complex p = tr->a0[k] * R * (amp * exp(-M_LN10 / 20 * att));
        if (env->incoherent) {
            double pa = cabs(p);
            v[k] = pa * pa * W;
        } else {
            double ph = env->omega[k] * tau;
            v[k] = p * W * kmah * (cos(ph) + I * sin(ph));
        }
    }
    tr->st->evaluations++;
}

/* Evaluates the receivers crossing the beam between s0 and s1 (s0 earlier). */
static void evaluate(struct tracer *tr, const struct bstate *s0, const struct bstate *s1,
                     const struct sides *sd)
{
    vec3 chord = v3_sub(s1->r.x, s0->r.x);
    double L = ray_norm(chord);
    if (!(L > 0)) return;
    vec3 u = v3_scale(chord, 1 / L);
    double R = fmax(s0->reach, s1->reach);
    vec3 w0 = v3_unit(v3_cross(s0->r.dx[0], s0->r.dx[1]));
    vec3 w1 = v3_unit(v3_cross(s1->r.dx[0], s1->r.dx[1]));
    double uw0 = v3_dot(u, w0), uw1 = v3_dot(u, w1);
    double tilt0 = sqrt(fmax(0, 1 - uw0 * uw0)), tilt1 = sqrt(fmax(0, 1 - uw1 * uw1));
    double lo = -R * tilt0 - 0.01 * L - 1e-9, hi = L + R * tilt1 + 0.01 * L + 1e-9;
    vec3 bmin = v3(fmin(s0->r.x.x, s1->r.x.x) - R, fmin(s0->r.x.y, s1->r.x.y) - R,
                   fmin(s0->r.x.z, s1->r.x.z) - R);
    vec3 bmax = v3(fmax(s0->r.x.x, s1->r.x.x) + R, fmax(s0->r.x.y, s1->r.x.y) + R,
                   fmax(s0->r.x.z, s1->r.x.z) + R);
    struct visit_ctx c = {tr, s0, s1, sd};
    rxindex_query(tr->env->ix, bmin, bmax, s0->r.x, u, lo, hi, visit, &c);
}

/* 1 when a beam at s moving with velocity vel has left for good: out of the
 * domain (a real beam: continuations run under the surfaces), too long, or
 * outside the region of interest grown by the beam's reach and moving away
 * from it faster than the reach grows, where refraction cannot turn it back
 * (profile_may_turn; a straight continuation never turns).  A real beam in
 * a scene that may still come down can meet a surface far off whose image
 * comes back to the receivers: it ends only at the domain. */
static int leaving(const struct beam_env *env, const struct bstate *s, vec3 vel, int cont)
{
    const double *D = env->domain, *B = env->roi;
    vec3 x = s->r.x;
    if (!cont && (x.x < D[0] || x.x > D[1] || x.y < D[2] || x.y > D[3] || x.z < D[4] || x.z > D[5]))
        return 1;
    if (fabs(s->path) > env->max_path_m) return 1;
    double R = s->reach, g = s->reach_rate;
    int up = vel.z >= 0 && (cont || !profile_may_turn(env->atm, x.z, s->r.s.x, s->r.s.y, +1));
    int down = vel.z <= 0 && (cont || !profile_may_turn(env->atm, x.z, s->r.s.x, s->r.s.y, -1));
    int free_rules = cont || !env->scene || up;
    if (free_rules && ((x.x < B[0] - R && -vel.x >= g) || (x.x > B[1] + R && vel.x >= g) ||
                       (x.y < B[2] - R && -vel.y >= g) || (x.y > B[3] + R && vel.y >= g)))
        return 1;
    if (x.z > B[5] + R && vel.z >= g && up) return 1;
    if ((cont || !env->scene) && x.z < B[4] - R && -vel.z >= g && down) return 1;
    return 0;
}

/* The absorption of every channel over a step of length len at mean height z. */
static void absorb(const struct beam_env *env, struct bstate *s, double z, double len)
{
    for (int k = 0; k < env->nch; k++)
        s->atten[k] += absorption_at(&env->abs[k], z) * len;
}

static void mirror_eval(struct tracer *tr, const struct bstate *s0, const struct bstate *s1,
                        const struct scene_hit *g, const struct sides *extra);

/* The straight continuation of the beam from the surface hit at s (dir +1:
 * the incident beam past the surface; -1: the reflected beam backwards), for
 * the receivers on the air side, until its axis is deeper below the surface
 * than its reach (docs/physics.md §5.7). */
static void continuation(struct tracer *tr, const struct bstate *start, int dir, vec3 p, vec3 N,
                         const struct scene_hit *ground)
{
    struct sides wall = one_side(p, N);
    const struct beam_env *env = tr->env;
    struct bstate *c = err_xrealloc(NULL, 2 * sizeof *c);
    c[0] = *start;
    double a_hit[BEAM_MAX_CH] = {0};
    for (int k = 0; k < env->nch; k++)
        a_hit[k] = absorption_at(&env->abs[k], p.z);
    for (int n = 0;; n++) {
        struct bstate *c0 = &c[n & 1], *c1 = &c[(n + 1) & 1];
        *c1 = *c0;
        double dtau = dir * env->step_m / ray_norm(c0->vg);
        ray_step_straight(&c0->m, &c1->r, dtau);
        double len = ray_norm(v3_sub(c1->r.x, c0->r.x));
        c1->tau += dtau;
        c1->path += dir * len;
        for (int k = 0; k < env->nch; k++)
            c1->atten[k] += dir * a_hit[k] * len;
        finish(c1);
        c1->nc = c0->nc + dir * (dir > 0 ? caustics(c0, c1) : caustics(c1, c0));
        const struct bstate *e0 = dir > 0 ? c0 : c1, *e1 = dir > 0 ? c1 : c0;
        evaluate(tr, e0, e1, &wall);
        if (ground) mirror_eval(tr, e0, e1, ground, &wall);
        double depth = -v3_dot(v3_sub(c1->r.x, p), N);
        if (depth > c1->reach || leaving(env, c1, v3_scale(c1->vg, dir), 1) || n > 100000) break;
    }
    free(c);
}

/* The largest rms pressure any channel of the beam still carries at s. */
static double strength(const struct tracer *tr, const struct bstate *s)
{
    double amp = sqrt(s->num / fabs(s->J) / tr->F0), best = 0;
    for (int k = 0; k < tr->env->nch; k++)
        best = fmax(best, cabs(tr->a0[k] * tr->R[k]) * pow(10, -s->atten[k] / 20));
    return amp * best;
}

/* A reflection on the surface of hit h for the channels: the coefficient
 * product so far kept, the surface's impedance per channel, and the product
 * times the coefficient at the beam's own angle (cos_inc, of its wave
 * normal from the surface normal). */
static void set_last(struct tracer *tr, const struct scene_hit *h, double cos_inc)
{
    const struct beam_env *env = tr->env;
    struct medium m;
    profile_at(env->atm, h->p.z, &m);
    tr->have_last = 1, tr->last_p = h->p, tr->last_n = h->n, tr->last_c = m.c;
    tr->last_rigid = !h->mat || h->mat->model == MAT_RIGID;
    cos_inc = fmin(1, cos_inc);
    for (int k = 0; k < env->nch; k++) {
        tr->Rb[k] = tr->R[k];
        if (tr->last_rigid) continue;
        double complex Z = material_impedance(h->mat, env->omega[k] / (2 * M_PI));
        tr->Zl[k] = Z;
        tr->R[k] *= (Z * cos_inc - 1) / (Z * cos_inc + 1);
    }
}

/* Reflects the state on the surface of normal N (the tube mirrored,
 * docs/physics.md §5.6) and multiplies the channels by the material's
 * coefficients; 0 when the beam is too weak to go on. */
static int reflect(struct tracer *tr, struct bstate *s, const struct scene_hit *h)
{
    const struct beam_env *env = tr->env;
    vec3 N = h->n;
    set_last(tr, h, fabs(v3_dot(v3_unit(s->r.s), N)));
    double best = 0;
    for (int k = 0; k < env->nch; k++)
        best = fmax(best, cabs(tr->R[k]));
    s->r.s = ray_reflect_slowness(&s->m, s->r.s, N);
    for (int k = 0; k < 2; k++) {
        s->r.dx[k] = v3_sub(s->r.dx[k], v3_scale(N, 2 * v3_dot(s->r.dx[k], N)));
        s->r.ds[k] = v3_sub(s->r.ds[k], v3_scale(N, 2 * v3_dot(s->r.ds[k], N)));
    }
    finish(s);
    return best >= R_KILL;
}

/* The state s mirrored in the plane through p of normal N. */
static void mirror(const struct bstate *s, vec3 p, vec3 N, struct bstate *o)
{
    *o = *s;
    o->r.x = v3_sub(s->r.x, v3_scale(N, 2 * v3_dot(v3_sub(s->r.x, p), N)));
    o->r.s = v3_sub(s->r.s, v3_scale(N, 2 * v3_dot(s->r.s, N)));
    for (int k = 0; k < 2; k++) {
        o->r.dx[k] = v3_sub(s->r.dx[k], v3_scale(N, 2 * v3_dot(s->r.dx[k], N)));
        o->r.ds[k] = v3_sub(s->r.ds[k], v3_scale(N, 2 * v3_dot(s->r.ds[k], N)));
    }
    finish(o);
}

/* The image beam in the surface below (docs/physics.md §5.7): the step mirrored
 * in it, for the receivers on its air side.  Before the beam meets the
 * surface this is the image of the incident beam (what the reflected beam's
 * backward continuation gives in uniform air, and the exact image in a
 * stratified one); for a beam passing above a surface without meeting it,
 * or meeting it beyond the end of its path, it is the image no reflection
 * would start, whose window still reaches receivers on the surface seen near
 * grazing from the image source.  Not for the plane the beam last reflected
 * on: the image of the reflected beam is the incident continuation. */
static void mirror_below(struct tracer *tr, const struct bstate *s0, const struct bstate *s1)
{
    const struct beam_env *env = tr->env;
    struct scene_hit h;
    double R = fmax(s0->reach, s1->reach) + fmax(0, s0->r.x.z - s1->r.x.z);
    if (!env->scene || !scene_intersect(env->scene, s0->r.x, v3(0, 0, -1), R, &h)) return;
    if (tr->have_last && v3_dot(h.n, tr->last_n) > 1 - 1e-9 &&
        fabs(v3_dot(v3_sub(h.p, tr->last_p), h.n)) < 1e-6)
        return;
    mirror_eval(tr, s0, s1, &h, &no_sides);
}

/* The step s0 -> s1 (s0 earlier) mirrored in the surface of hit g, with its
 * reflection for this evaluation only, for the receivers on the air side of
 * g and of the planes in extra. */
static void mirror_eval(struct tracer *tr, const struct bstate *s0, const struct bstate *s1,
                        const struct scene_hit *g, const struct sides *extra)
{
    const struct beam_env *env = tr->env;
    struct bstate *m = err_xrealloc(NULL, 2 * sizeof *m);
    mirror(s0, g->p, g->n, &m[0]);
    mirror(s1, g->p, g->n, &m[1]);
    struct sides sd = *extra;
    sd.p[sd.n] = g->p, sd.N[sd.n] = g->n, sd.n++;
    int nch = env->nch, had = tr->have_last, rigid = tr->last_rigid;
    vec3 lp = tr->last_p, ln = tr->last_n;
    double lc = tr->last_c;
    double complex *keep = err_xrealloc(NULL, 3 * (size_t)nch * sizeof *keep);
    memcpy(keep, tr->R, nch * sizeof *keep);
    memcpy(keep + nch, tr->Rb, nch * sizeof *keep);
    memcpy(keep + 2 * nch, tr->Zl, nch * sizeof *keep);
    set_last(tr, g, fabs(v3_dot(v3_unit(s1->r.s), g->n)));
    evaluate(tr, &m[0], &m[1], &sd);
    memcpy(tr->R, keep, nch * sizeof *keep);
    memcpy(tr->Rb, keep + nch, nch * sizeof *keep);
    memcpy(tr->Zl, keep + 2 * nch, nch * sizeof *keep);
    tr->have_last = had, tr->last_rigid = rigid, tr->last_p = lp, tr->last_n = ln, tr->last_c = lc;
    free(keep);
    free(m);
}

/* The first surface the step's chord meets; a chord ending below the terrain
 * inside the domain without a hit has slipped through an edge: asked again
 * from a point moved by a micrometre, then given up (docs/physics.md §5.8).  (A
 * chord leaving the domain leaves the terrain's aprons too.) */
static int step_hit(const struct tracer *tr, const struct bstate *s0, const struct bstate *s1,
                    struct scene_hit *h, int *escaped)
{
    const struct scene *sc = tr->env->scene;
    *escaped = 0;
    vec3 chord = v3_sub(s1->r.x, s0->r.x);
    double L = ray_norm(chord);
    if (!sc || !(L > 0)) return 0;
    vec3 u = v3_scale(chord, 1 / L);
    if (scene_intersect(sc, s0->r.x, u, L, h)) return 1;
    vec3 x = s1->r.x;
    const double *D = tr->env->domain;
    int inside = x.x >= D[0] && x.x <= D[1] && x.y >= D[2] && x.y <= D[3] && x.z >= D[4];
    if (!inside || !(x.z < scene_ground_z(sc, x.x, x.y) - 1e-6)) return 0;
    vec3 o = v3_add(s0->r.x, v3(1e-6, 1e-6, 1e-6));
    if (scene_intersect(sc, o, u, L, h)) return 1;
    *escaped = 1;
    return 0;
}

void beam_trace(const struct beam_env *env, const struct beam_start *b, struct contrib *out,
                struct beam_stats *st)
{
    /* the tracer holds 4 arrays of BEAM_MAX_CH phasors: on the heap */
    struct tracer *tr = memset(err_xrealloc(NULL, sizeof *tr), 0, sizeof *tr);
    tr->env = env, tr->a0 = b->a0, tr->out = out, tr->st = st;
    for (int k = 0; k < env->nch; k++)
        tr->R[k] = 1;
    struct bstate *S = memset(err_xrealloc(NULL, 2 * sizeof *S), 0, 2 * sizeof *S);
    struct bstate *s0 = &S[0], *s1 = &S[1];
    s0->r = b->r;
    profile_at(env->atm, s0->r.x.z, &s0->m);
    finish(s0);
    if (s0->J == 0) {
        free(S);
        free(tr);
        return;
    }
    tr->F0 = s0->num / fabs(s0->J);
    int refl = 0;
    for (long n = 0; n < 1000000; n++) {
        *s1 = *s0;
        double dtau = env->step_m / ray_norm(s0->vg);
        ray_step(env->atm, &s1->r, dtau);
        struct scene_hit h;
        int esc, hit = step_hit(tr, s0, s1, &h, &esc);
        if (esc) {
            st->escapes++;
            break;
        }
        if (hit) {
            /* land on the surface: the step cut at the hit's fraction */
            double frac = h.t / ray_norm(v3_sub(s1->r.x, s0->r.x));
            *s1 = *s0;
            dtau *= frac;
            ray_step(env->atm, &s1->r, dtau);
            s1->r.x = h.p;
        }
        double len = ray_norm(v3_sub(s1->r.x, s0->r.x));
        s1->tau = s0->tau + dtau;
        s1->path = s0->path + len;
        absorb(env, s1, 0.5 * (s0->r.x.z + s1->r.x.z), len);
        profile_at(env->atm, s1->r.x.z, &s1->m);
        finish(s1);
        s1->nc = s0->nc + caustics(s0, s1);
        evaluate(tr, s0, s1, &no_sides);
        if (refl < env->max_refl) mirror_below(tr, s0, s1);
        st->steps++;
        if (hit) {
            /* on a wall, the continuations' images in the ground at its
             * foot too (the ground images of the incident beam past the
             * wall and of the wall's image beam) */
            struct scene_hit g;
            int wall = h.n.z <= UP_FACING;
            int foot = wall &&
                       scene_intersect(env->scene, v3_add(h.p, v3_scale(h.n, 1e-3)), v3(0, 0, -1),
                                       1e5, &g) &&
                       g.n.z > UP_FACING;
            continuation(tr, s1, +1, h.p, h.n, foot && refl < env->max_refl ? &g : NULL);
            if (refl >= env->max_refl || !reflect(tr, s1, &h)) break;
            st->reflections++;
            refl++;
            /* surfaces facing up had their images from mirror_below */
            if (wall) continuation(tr, s1, -1, h.p, h.n, foot && refl < env->max_refl ? &g : NULL);
        } else if (leaving(env, s1, s1->vg, 0)) {
            break;
        }
        if (strength(tr, s1) < env->floor_Pa) break;
        struct bstate *t = s0;
        s0 = s1, s1 = t;
    }
    free(S);
    free(tr);
}
