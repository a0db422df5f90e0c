/* field: all beams of a waypoint, in parallel, summed deterministically (see
 * field.h). */
#include "field.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Beams a block, blocks a round: a block is the unit of work of a thread and
 * of the ordered reduction; a round bounds the memory the contributions
 * take. */
#define BLOCK 16
#define ROUND 64

/* The launch ray of direction r (unit, earth frame) and its tube: the
 * wavefront of a point source at pos after tau0 seconds in the medium m0
 * there (docs/physics.md §5.4: r is the ray direction, s from it; the tube vectors
 * by central differences of that map). */
static struct ray launch_ray(const struct medium *m0, vec3 pos, const struct launch_dir *L,
                             double tau0)
{
    struct ray r;
    vec3 s = ray_slowness_for_direction(m0, L->r);
    r.s = s;
    r.x = v3_add(pos, v3_scale(ray_velocity(m0, s), tau0));
    const double h = 1e-4;
    for (int k = 0; k < 2; k++) {
        vec3 up = v3_unit(v3_add(L->r, v3_scale(L->dr[k], h)));
        vec3 dn = v3_unit(v3_sub(L->r, v3_scale(L->dr[k], h)));
        vec3 su = ray_slowness_for_direction(m0, up), sd = ray_slowness_for_direction(m0, dn);
        vec3 xu = v3_scale(ray_velocity(m0, su), tau0), xd = v3_scale(ray_velocity(m0, sd), tau0);
        r.dx[k] = v3_scale(v3_sub(xu, xd), 1 / (2 * h));
        r.ds[k] = v3_scale(v3_sub(su, sd), 1 / (2 * h));
    }
    return r;
}

/* The region beams are kept in: the receivers' box, or the domain where it
 * is bounded. */
static void region(const double rxbox[6], const double dom[6], double roi[6])
{
    for (int k = 0; k < 6; k++)
        roi[k] = isfinite(dom[k]) ? dom[k] : rxbox[k];
}

/* The boxes of env (the domain, grown to hold the source and its launch
 * sphere; the region of interest), the longest path and the step, for the
 * receivers' box rxbox. */
static void bounds(const struct scene *sc, const struct profile *atm, const double rxbox[6],
                   const struct field_source *src, const struct field_opts *o, struct beam_env *env)
{
    double sp[3] = {src->pos.x, src->pos.y, src->pos.z};
    if (sc) {
        scene_domain(sc, env->domain);
        for (int k = 0; k < 3; k++) {
            double x = sp[k], m = 2 * o->launch_m + 1;
            env->domain[2 * k] = fmin(env->domain[2 * k], x - m);
            env->domain[2 * k + 1] = fmax(env->domain[2 * k + 1], x + m);
        }
    } else {
        for (int k = 0; k < 6; k++)
            env->domain[k] = k % 2 ? INFINITY : -INFINITY;
    }
    region(rxbox, env->domain, env->roi);
    double diag = 0;
    for (int k = 0; k < 3; k++) {
        double lo = fmin(env->roi[2 * k], sp[k]), hi = fmax(env->roi[2 * k + 1], sp[k]);
        diag += (hi - lo) * (hi - lo);
    }
    env->max_path_m = 3 * sqrt(diag) + 100;
    env->step_m = o->step_m > 0 ? o->step_m : profile_is_homogeneous(atm) ? 40 : 20;
}

/* The straight distance a beam from p along the unit vector d runs before
 * it leaves the box b (p inside it).  A hard face (the domain's) ends it
 * where it crosses; a soft one (the receivers' box, where the domain is
 * unbounded) once it is past by its window's reach R0 + kr t and moving away
 * faster than the reach grows (beam.c, leaving). */
static double exit_distance(const double b[6], const int soft[6], const double p[3], vec3 d,
                            double R0, double kr)
{
    const double dc[3] = {d.x, d.y, d.z};
    double t = INFINITY;
    for (int k = 0; k < 3; k++) {
        if (dc[k] == 0) continue;
        int f = 2 * k + (dc[k] > 0);
        double gap = fabs(b[f] - p[k]), u = fabs(dc[k]);
        if (!soft[f])
            t = fmin(t, gap / u);
        else if (u > kr)
            t = fmin(t, (gap + R0) / (u - kr));
    }
    return t;
}

void field_estimate(const struct scene *sc, const struct profile *atm, const double rxbox[6],
                    const struct field_source *src, const struct field_opts *o,
                    struct field_work *w)
{
    struct beam_env env;
    bounds(sc, atm, rxbox, src, o, &env);
    /* the box the beams cross: the region of interest and the source; over
     * the ground unfolded below its floor, so that a beam reflected there
     * runs on straight (its image) */
    double b[6], p[3] = {src->pos.x, src->pos.y, src->pos.z};
    int soft[6];
    for (int k = 0; k < 3; k++) {
        b[2 * k] = fmin(env.roi[2 * k], p[k]);
        b[2 * k + 1] = fmax(env.roi[2 * k + 1], p[k]);
        soft[2 * k] = !isfinite(env.domain[2 * k]);
        soft[2 * k + 1] = !isfinite(env.domain[2 * k + 1]);
    }
    if (sc && o->max_refl > 0 && isfinite(scene_ground_z(sc, p[0], p[1]))) b[4] -= b[5] - b[4];
    /* the window reaches 4 widths, sqrt 2 dtheta per metre of path (beam.c) */
    double kr = 4 * M_SQRT2 * o->dtheta, R0 = kr * o->launch_m;
    /* the mean over a fixed fan of directions (the launch set at 6 deg) */
    struct launch_dir *L;
    int n = launch_grid(6 * M_PI / 180, 0, &L);
    double sum = 0;
    for (int i = 0; i < n; i++)
        sum += fmin(exit_distance(b, soft, p, L[i].r, R0, kr), env.max_path_m);
    free(L);
    w->beams = launch_count(o->dtheta);
    w->path_m = sum / n;
    w->step_m = env.step_m;
    w->steps = w->beams * (1 + w->path_m / w->step_m);
}

/* What the beams of a waypoint start from: the source, its launch set
 * L[0..nb), the medium there, the launch time and Mach number, and the
 * channels' angular frequencies. */
struct launch_set {
    const struct field_source *src;
    const struct launch_dir *L;
    int nb;
    const struct medium *m0;
    double tau0, M;
    const double *omega;
};

/* The beams of block q into its contributions cb and counts sb. */
static void trace_block(const struct beam_env *env, const struct launch_set *ls, int q,
                        struct contrib *cb_out, struct beam_stats *sb_out)
{
    const struct field_source *src = ls->src;
    int nch = src->nch;
    /* the block's buffer and counts on this thread's stack while it works:
     * neighbouring blocks share cache lines */
    double complex a0[BEAM_MAX_CH];
    struct contrib cb = *cb_out;
    struct beam_stats sb = {0, 0, 0, 0};
    cb.n = 0;
    int b0 = q * BLOCK, b1 = b0 + BLOCK < ls->nb ? b0 + BLOCK : ls->nb;
    for (int bi = b0; bi < b1; bi++) {
        struct beam_start b;
        b.r = launch_ray(ls->m0, src->pos, &ls->L[bi], ls->tau0);
        double R0 = v3_norm(v3_sub(b.r.x, src->pos)), r_e;
        vec3 d;
        launch_visual(ls->L[bi].r, src->heading, src->gamma, ls->M, src->Rs, &d, &r_e);
        /* the sphere's level is heard at r_e: carried back to R0 by
         * spherical spreading and the phase of the path between */
        for (int k = 0; k < nch; k++)
            a0[k] = sphere_grid_at(src->grid[k], d) * (r_e / R0) *
                    cexp(-I * ls->omega[k] / ls->m0->c * (r_e - R0));
        b.a0 = a0;
        beam_trace(env, &b, &cb, &sb);
    }
    *cb_out = cb;
    *sb_out = sb;
}

/* A block's contributions added into the receivers, in order. */
static void add_block(const struct contrib *c, const struct beam_stats *b, int nch,
                      double complex *out, struct field_stats *st)
{
    for (int j = 0; j < c->n; j++) {
        double complex *acc = &out[(size_t)c->rx[j] * nch];
        const double complex *v = &c->v[(size_t)j * nch];
        for (int k = 0; k < nch; k++)
            acc[k] += v[k];
    }
    st->b.steps += b->steps;
    st->b.reflections += b->reflections;
    st->b.evaluations += b->evaluations;
    st->b.escapes += b->escapes;
}

int field_compute(const struct scene *sc, const struct profile *atm, const vec3 *p, int n,
                  const struct field_source *src, const struct field_opts *o, double complex *out,
                  struct field_stats *st, struct err *e)
{
    int nch = src->nch;
    memset(st, 0, sizeof *st);
    memset(out, 0, (size_t)n * nch * sizeof *out);
    if (nch > BEAM_MAX_CH)
        return err_set(e, "more than %d harmonics and sources at a waypoint", BEAM_MAX_CH);
    if (n == 0) return 0;
    struct rxindex ix;
    rxindex_build(&ix, p, n);
    struct beam_env env = {0};
    env.scene = sc;
    env.atm = atm;
    env.nch = nch;
    env.ix = &ix;
    env.max_refl = o->max_refl;
    env.incoherent = o->incoherent;
    env.floor_Pa = o->floor_Pa;
    bounds(sc, atm, ix.box, src, o, &env);
    double *omega = err_xrealloc(NULL, (size_t)nch * sizeof *omega);
    struct absorption *abs =
        memset(err_xrealloc(NULL, (size_t)nch * sizeof *abs), 0, (size_t)nch * sizeof *abs);
    int bad = 0;
    for (int k = 0; k < nch; k++) {
        omega[k] = 2 * M_PI * src->f_Hz[k];
        if (absorption_init(&abs[k], atm, src->f_Hz[k])) bad = 1;
    }
    env.omega = omega;
    env.abs = abs;
    struct medium m0;
    profile_at(atm, src->pos.z, &m0);
    struct launch_dir *L;
    int nb = launch_grid(o->dtheta, src->heading, &L);
    double M = src->V / m0.c, tau0 = o->launch_m / m0.c;
    int nblocks = (nb + BLOCK - 1) / BLOCK;
    struct contrib *buf = err_xrealloc(NULL, ROUND * sizeof *buf);
    struct beam_stats *bst = err_xrealloc(NULL, ROUND * sizeof *bst);
    for (int q = 0; q < ROUND; q++)
        contrib_init(&buf[q], nch);
    struct launch_set ls = {src, L, nb, &m0, tau0, M, omega};
    for (int r0 = 0; !bad && r0 < nblocks; r0 += ROUND) {
        int nr = nblocks - r0 < ROUND ? nblocks - r0 : ROUND;
#pragma omp parallel for schedule(dynamic, 1)
        for (int q = 0; q < nr; q++)
            trace_block(&env, &ls, r0 + q, &buf[q], &bst[q]);
        for (int q = 0; q < nr; q++)
            add_block(&buf[q], &bst[q], nch, out, st);
        long done = (long)(r0 + nr) * BLOCK < nb ? (long)(r0 + nr) * BLOCK : nb;
        if (o->progress) o->progress(o->progress_ctx, done, nb);
    }
    st->beams = nb;
    for (int q = 0; q < ROUND; q++)
        contrib_free(&buf[q]);
    free(buf);
    free(bst);
    free(L);
    for (int k = 0; k < nch; k++)
        absorption_free(&abs[k]);
    free(abs);
    free(omega);
    rxindex_free(&ix);
    if (bad) return err_set(e, "the ISO 9613-1 absorption is undefined for this air");
    return 0;
}

int field_hits(const double complex *out, int n, int nch)
{
    int hit = 0;
    for (int i = 0; i < n; i++) {
        int any = 0;
        for (int k = 0; k < nch; k++)
            any |= out[(size_t)i * nch + k] != 0;
        hit += any;
    }
    return hit;
}

int field_harmonics(const long long *m, const int *has_phase, int nch, int incoherent,
                    struct field_harmonic **h)
{
    struct field_harmonic *hs = err_xrealloc(NULL, (size_t)(nch ? nch : 1) * sizeof *hs);
    char *done = memset(err_xrealloc(NULL, (size_t)nch), 0, (size_t)nch);
    int nh = 0;
    for (int k = 0; k < nch; k++) {
        if (done[k]) continue;
        struct field_harmonic *g = &hs[nh++];
        g->n = 0;
        g->ch = err_xrealloc(NULL, (size_t)(nch - k) * sizeof *g->ch);
        g->phasors = !incoherent;
        for (int j = k; j < nch; j++)
            if (m[j] == m[k]) {
                g->ch[g->n++] = j;
                g->phasors &= has_phase[j] || j == k;
                done[j] = 1;
            }
    }
    free(done);
    *h = hs;
    return nh;
}

void field_harmonics_free(struct field_harmonic *h, int nh)
{
    for (int k = 0; k < nh; k++)
        free(h[k].ch);
    free(h);
}

double field_sum(const double complex *out, int nch, int i, const struct field_harmonic *h,
                 int incoherent, double complex *P)
{
    double complex sum = 0;
    double e2 = 0;
    for (int q = 0; q < h->n; q++) {
        double complex v = out[(size_t)i * nch + h->ch[q]];
        sum += v;
        e2 += incoherent ? creal(v) : creal(v) * creal(v) + cimag(v) * cimag(v);
    }
    *P = sum;
    return h->phasors ? cabs(sum) : sqrt(e2);
}
