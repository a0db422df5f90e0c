/* beamtrace: the noise sphere of every waypoint carried to the receivers by
 * 3-D Gaussian beam tracing through a stratified, moving atmosphere over
 * terrain and buildings; reads sphere/1, writes ground/1 (docs/physics.md §5). */
#include "atmos.h"
#include "err.h"
#include "field.h"
#include "launch.h"
#include "num.h"
#include "opt.h"
#include "profile.h"
#include "progress.h"
#include "rec.h"
#include "scene.h"
#include "spacing.h"
#include "spherein.h"
#include "wpgroup.h"
#include "sphere_rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OPT_TEMP = 256,
    OPT_HUMIDITY,
    OPT_RECEIVERS,
    OPT_DTHETA,
    OPT_REFL,
    OPT_INCOH,
    OPT_STEP,
    OPT_FLOOR
};

static const struct opt_spec specs[] = {
    {"scene", 's', "FILE",
     "the scene: terrain, buildings, materials, receiver grids (default: free space)"},
    {"atmosphere", 'a', "FILE",
     "a profile of z_m, T_K, wind_x_mps, wind_y_mps, rh_pct (default: uniform still air)"},
    {"temperature", OPT_TEMP, "C",
     "uniform air at this temperature in Celsius (default: ISA at the source)"},
    {"humidity", OPT_HUMIDITY, "PCT", "relative humidity of uniform air (default 70)"},
    {"receivers", OPT_RECEIVERS, "FILE",
     "receivers from a table of x_m, y_m, z_m instead of the scene's grids"},
    {"dtheta", OPT_DTHETA, "DEG",
     "launch spacing of the beams (default: chosen per waypoint, 2 in straight-ray air)"},
    {"reflections", OPT_REFL, "N", "reflections a beam may make (default 3)"},
    {"incoherent", OPT_INCOH, NULL, "add the beams' energies instead of their phasors"},
    {"step", OPT_STEP, "M", "ray step in metres (default 40 in uniform air, 20 in a profile)"},
    {"floor", OPT_FLOOR, "DB", "beams weaker than this level are dropped (default -20 dB)"},
    {0, 0, 0, 0},
};

/* The default --max-work, in ray steps a waypoint (field_estimate; a
 * terrain cell counts as one): 14 times the largest run of tests/ (1.4e6,
 * the automatic spacing at 2 km in tests/beamtrace/conv.sh), 22 times the
 * largest of bench/ (9e5), 130 times a waypoint of the case study (1.5e5);
 * beamtrace(1), Limits. */
#define WORK_LIMIT 2e7

static const struct opt_prog prog = {
    "beamtrace",
    "[options] [SPHERE]",
    "Gaussian beam tracing of noise spheres to receivers; sphere/1 in, ground/1 out.",
    specs,
    1,
    "ray steps",
    WORK_LIMIT,
};

struct options {
    const char *scene, *atmosphere, *receivers;
    double T_C, rh_pct, dtheta_deg, step_m, floor_dB;
    int have_T, reflections, incoherent;
};

/* The columns of ground/1 it writes. */
enum { O_WP, O_T, O_M, O_F, O_RX, O_RY, O_RZ, O_SURFACE, O_SPL, O_PRE, O_PIM, NOUT };
static const char *const out_names[NOUT] = {
    "wp", "t_s", "m", "f_Hz", "rx_m", "ry_m", "rz_m", "surface", "spl_dB", "p_re_Pa", "p_im_Pa"};

static const char *fname;

/* The bar of -v on a terminal: the beams of a waypoint done. */
struct waypoint_progress {
    struct progress pg;
    char label[40];
};

static void show_progress(void *ctx, long done, long total)
{
    struct waypoint_progress *p = ctx;
    progress_bar(&p->pg, p->label, done, total, "beams");
}

struct run {
    const struct opt_state *st;
    const struct options *op;
    const struct scene *sc;
    const struct profile *atm; /* NULL: uniform air from the source's height */
    const struct receiver *rx;
    const char *rxfile; /* where the receivers come from */
    int nrx;
    vec3 *rp;
    double rxbox[6]; /* the receivers' bounds: x0 x1 y0 y1 z0 z1 */
    struct rec_writer *w;
    int oc[NOUT];
};

/* The source must lie near where it is heard: within SCENE_FAR_M of the
 * scene's domain (of the receivers where the domain is unbounded); and no
 * receiver inside the sphere the beams start on, where none reaches. */
static void check_source(const struct run *run, const struct waypoint *w, double launch_m)
{
    static const char *col[3] = {"x_m", "y_m", "z_m"};
    double box[6];
    memcpy(box, run->rxbox, sizeof box);
    if (run->sc) {
        double d[6];
        scene_domain(run->sc, d);
        for (int k = 0; k < 6; k++)
            if (isfinite(d[k])) box[k] = d[k];
    }
    const double p[3] = {w->x, w->y, w->z};
    for (int k = 0; k < 3; k++) {
        double out = fmax(box[2 * k] - p[k], p[k] - box[2 * k + 1]);
        if (out > SCENE_FAR_M)
            err_die(EXIT_DATA,
                    "%s:%ld: waypoint %lld: column %s = %g m: the source lies %.3g m "
                    "outside %s (%c from %g to %g m); at most %g m",
                    fname, w->line, w->wp, col[k], p[k], out,
                    run->sc ? "the scene's domain" : "the receivers' box", "xyz"[k], box[2 * k],
                    box[2 * k + 1], SCENE_FAR_M);
    }
    vec3 src = v3(w->x, w->y, w->z);
    for (int i = 0; i < run->nrx; i++) {
        vec3 d = v3_sub(run->rp[i], src);
        if (v3_dot(d, d) <= launch_m * launch_m)
            err_die(EXIT_DATA,
                    "%s:%ld: the receiver (%g, %g, %g) is %.3g m from the source of "
                    "waypoint %lld (%s:%ld), inside the sphere of %g m the beams "
                    "start on: no beam reaches it",
                    run->rxfile, run->rx[i].line, run->rp[i].x, run->rp[i].y, run->rp[i].z,
                    v3_norm(d), w->wp, fname, w->line, launch_m);
    }
}

/* The air of a waypoint: the profile, which must hold the source, or
 * uniform air from the source's height (*uni, to free); and the source
 * above the ground. */
static const struct profile *waypoint_air(const struct run *run, const struct waypoint *w,
                                          struct profile **uni)
{
    const struct options *op = run->op;
    const struct profile *atm = run->atm;
    *uni = NULL;
    if (!atm) {
        struct atmos_state a;
        struct err e;
        if (atmos_isa(w->z, 0, &a, &e))
            err_die(EXIT_DATA, "%s:%ld: waypoint %lld: %s", fname, w->line, w->wp, e.msg);
        atm = *uni = profile_uniform(op->have_T ? op->T_C + 273.15 : a.T_K, a.p_Pa, op->rh_pct);
    } else {
        double z0, z1;
        profile_range(atm, &z0, &z1);
        if (!(w->z >= z0 && w->z <= z1))
            err_die(EXIT_DATA,
                    "%s:%ld: waypoint %lld: the source at z = %g m is outside the "
                    "atmosphere profile (%g to %g m)",
                    fname, w->line, w->wp, w->z, z0, z1);
    }
    if (run->sc && w->z < scene_ground_z(run->sc, w->x, w->y))
        err_die(EXIT_DATA, "%s:%ld: waypoint %lld: the source at z = %g m is below the ground",
                fname, w->line, w->wp, w->z);
    return atm;
}

/* The waypoint's source for the field: its spheres (all of one radius) and
 * frequencies into grid and f (w->nch each). */
static struct field_source waypoint_source(const struct waypoint *w,
                                           const struct sphere_grid **grid, double *f)
{
    double Rs = w->ch[0].Rs;
    for (int k = 0; k < w->nch; k++) {
        grid[k] = &w->ch[k].g;
        f[k] = w->ch[k].f_Hz;
        if (w->ch[k].Rs != Rs)
            err_die(EXIT_DATA, "%s:%ld: waypoint %lld: spheres of different radii", fname,
                    w->ch[k].line, w->wp);
    }
    struct field_source src = {v3(w->x, w->y, w->z),
                               w->heading * M_PI / 180,
                               w->gamma * M_PI / 180,
                               w->V,
                               Rs,
                               w->nch,
                               grid,
                               f};
    return src;
}

/* The launch spacing of a waypoint [deg]: --dtheta, or the one that
 * converges for its air and highest frequency (beamtrace/spacing.h); says
 * which and why with -v. */
static double launch_spacing(const struct run *run, const struct waypoint *w,
                             const struct profile *atm, const struct field_source *src)
{
    double dtheta_deg = run->op->dtheta_deg;
    if (dtheta_deg > 0) {
        err_info("waypoint %lld: launch spacing %g deg (--dtheta)", w->wp, dtheta_deg);
        return dtheta_deg;
    }
    double f_max = 0;
    for (int k = 0; k < src->nch; k++)
        f_max = fmax(f_max, src->f_Hz[k]);
    struct spacing_estimate est;
    spacing_auto(atm, src->pos, f_max, run->rxbox, &est);
    dtheta_deg = est.dtheta_deg;
    if (est.grad == 0 && profile_is_homogeneous(atm))
        err_info("waypoint %lld: launch spacing %g deg (straight rays: uniform air)", w->wp,
                 dtheta_deg);
    else if (est.grad == 0)
        err_info("waypoint %lld: launch spacing %g deg (straight rays: no sound-speed or "
                 "wind gradient between z = %g and %g m)",
                 w->wp, dtheta_deg, est.z0, est.z1);
    else
        err_info("waypoint %lld: launch spacing %.4g deg (refraction: gradient |dc/dz| + "
                 "|dv/dz| up to %.4g 1/s at z = %.1f m, farthest receiver %.0f m, %g Hz: "
                 "phase spread k kappa L^2 dtheta^2 = %.3f, target %g%s)",
                 w->wp, dtheta_deg, est.grad, est.z_grad, est.range_m, est.f_Hz, est.phi,
                 SPACING_PHI, est.capped ? "; capped at the smallest spacing" : "");
    if (est.capped)
        err_warn("%s:%ld: waypoint %lld: the launch spacing that converges (phase spread "
                 "%.3f at %g deg) is below %g deg: the field may be low; give --dtheta",
                 fname, w->line, w->wp, est.phi, dtheta_deg, SPACING_MIN_DEG);
    return dtheta_deg;
}

/* Bounded work: the estimate of the waypoint's ray steps before the beams
 * are made, against --max-work. */
static void check_work(const struct run *run, const struct waypoint *w, const struct profile *atm,
                       const struct field_source *src, const struct field_opts *fo,
                       double dtheta_deg)
{
    struct field_work wk;
    field_estimate(run->sc, atm, run->rxbox, src, fo, &wk);
    char what[400];
    snprintf(what, sizeof what,
             "%s:%ld: waypoint %lld: %.3g beams at %g deg (%s) x %.3g steps of "
             "%g m (--step) along a mean path of %.3g m",
             fname, w->line, w->wp, wk.beams, dtheta_deg,
             run->op->dtheta_deg > 0 ? "--dtheta" : "the automatic spacing; --dtheta sets it",
             1 + wk.path_m / wk.step_m, wk.step_m, wk.path_m);
    opt_check_work(run->st, wk.steps, what);
    err_info("waypoint %lld: about %.3g ray steps (%.3g beams x %.3g steps)", w->wp, wk.steps,
             wk.beams, 1 + wk.path_m / wk.step_m);
}

/* The ground/1 row of harmonic channel c at receiver r. */
static void write_row(struct run *run, const struct waypoint *w, const struct chan *c,
                      const struct receiver *r, double prms, double complex P, int phasor)
{
    const int *oc = run->oc;
    struct err e;
    rec_w_int(run->w, oc[O_WP], w->wp);
    rec_w_num(run->w, oc[O_T], w->t);
    rec_w_int(run->w, oc[O_M], c->m);
    rec_w_num(run->w, oc[O_F], c->f_Hz);
    rec_w_num(run->w, oc[O_RX], r->p.x);
    rec_w_num(run->w, oc[O_RY], r->p.y);
    rec_w_num(run->w, oc[O_RZ], r->p.z);
    rec_w_str(run->w, oc[O_SURFACE], surface_name(r->kind));
    rec_w_num(run->w, oc[O_SPL], prms > 0 ? 20 * log10(prms / 20e-6) : -INFINITY);
    rec_w_num(run->w, oc[O_PRE], phasor ? creal(P) : NAN);
    rec_w_num(run->w, oc[O_PIM], phasor ? cimag(P) : NAN);
    if (rec_w_row(run->w, &e)) err_die(EXIT_DATA, "%s", e.msg);
}

/* One row per harmonic and receiver: the sources of a harmonic added
 * (field_harmonics). */
static void write_rows(struct run *run, const struct waypoint *w, const double complex *out)
{
    long long *m = err_xrealloc(NULL, (size_t)w->nch * sizeof *m);
    int *has_phase = err_xrealloc(NULL, (size_t)w->nch * sizeof *has_phase);
    for (int k = 0; k < w->nch; k++)
        m[k] = w->ch[k].m, has_phase[k] = w->ch[k].has_phase;
    struct field_harmonic *hs;
    int nh = field_harmonics(m, has_phase, w->nch, run->op->incoherent, &hs);
    for (int q = 0; q < nh; q++)
        for (int i = 0; i < run->nrx; i++) {
            double complex P;
            double prms = field_sum(out, w->nch, i, &hs[q], run->op->incoherent, &P);
            write_row(run, w, &w->ch[hs[q].ch[0]], &run->rx[i], prms, P, hs[q].phasors);
        }
    field_harmonics_free(hs, nh);
    free(m);
    free(has_phase);
}

/* A waypoint read whole: its field at the receivers, written. */
static void write_waypoint(struct run *run, struct waypoint *w)
{
    const struct options *op = run->op;
    for (int k = 0; k < w->nch; k++)
        spherein_grid(w, &w->ch[k]);
    struct profile *uni;
    const struct profile *atm = waypoint_air(run, w, &uni);
    const struct sphere_grid **grid = err_xrealloc(NULL, (size_t)w->nch * sizeof *grid);
    double *f = err_xrealloc(NULL, (size_t)w->nch * sizeof *f);
    struct field_source src = waypoint_source(w, grid, f);
    check_source(run, w, fmin(1.0, src.Rs));
    struct waypoint_progress pg;
    progress_init(&pg.pg);
    snprintf(pg.label, sizeof pg.label, "waypoint %lld", w->wp);
    struct medium m0;
    profile_at(atm, w->z, &m0);
    if (!(w->V >= 0 && w->V < m0.c))
        err_die(EXIT_DATA, "%s:%ld: waypoint %lld: V_mps must be in [0, c)", fname, w->line, w->wp);
    double dtheta_deg = launch_spacing(run, w, atm, &src);
    struct field_opts fo = {dtheta_deg * M_PI / 180,
                            fmin(1.0, src.Rs),
                            op->step_m,
                            op->reflections,
                            op->incoherent,
                            20e-6 * pow(10, op->floor_dB / 20),
                            show_progress,
                            &pg};
    check_work(run, w, atm, &src, &fo, dtheta_deg);
    double complex *out = err_xrealloc(NULL, (size_t)run->nrx * w->nch * sizeof *out);
    struct field_stats st;
    struct err e;
    if (field_compute(run->sc, atm, run->rp, run->nrx, &src, &fo, out, &st, &e))
        err_die(EXIT_DATA, "%s:%ld: waypoint %lld: %s", fname, w->line, w->wp, e.msg);
    err_info("waypoint %lld: %ld beams, %ld steps, %ld reflections, %ld escapes; %d of %d "
             "receivers hit, %ld receiver updates; %.3f s",
             w->wp, st.beams, st.b.steps, st.b.reflections, st.b.escapes,
             field_hits(out, run->nrx, w->nch), run->nrx, st.b.evaluations,
             progress_clock() - pg.pg.t0_s);
    write_rows(run, w, out);
    free(out);
    free(grid);
    free(f);
    profile_free(uni);
}

static void parse_options(int argc, char **argv, struct opt_state *st, struct options *op)
{
    op->rh_pct = 70, op->dtheta_deg = 0, op->reflections = 3, op->floor_dB = -20;
    opt_init(st, &prog, argc, argv);
    const char *arg;
    int c;
    while ((c = opt_next(st, &arg)) != -1) {
        switch (c) {
        case 's': op->scene = arg; break;
        case 'a': op->atmosphere = arg; break;
        case OPT_TEMP:
            op->T_C = opt_double(st, "--temperature", arg, -100, 100), op->have_T = 1;
            break;
        case OPT_HUMIDITY: op->rh_pct = opt_double(st, "--humidity", arg, 0, 100); break;
        case OPT_RECEIVERS: op->receivers = arg; break;
        case OPT_DTHETA: op->dtheta_deg = opt_double(st, "--dtheta", arg, 0.05, 30); break;
        case OPT_REFL: op->reflections = (int)opt_int(st, "--reflections", arg, 0, 100); break;
        case OPT_INCOH: op->incoherent = 1; break;
        case OPT_STEP: op->step_m = opt_double(st, "--step", arg, 0.01, 1e4); break;
        case OPT_FLOOR: op->floor_dB = opt_double(st, "--floor", arg, -400, 200); break;
        }
    }
    if (op->atmosphere && op->have_T)
        opt_usage_error(st, "--temperature is for uniform air: not with -a");
    err_verbosity(st->verbosity);
}

/* The scene of -s (a bounded load: a terrain grid counts against
 * --max-work), or free space. */
static struct scene *load_scene(const struct opt_state *st, const struct options *op)
{
    struct err e;
    double cells = 0;
    struct scene *sc =
        op->scene ? scene_load_limited(op->scene, st->max_work, &cells, &e) : scene_free_space();
    if (!sc && cells > 0) {
        char what[sizeof e.msg + 40];
        snprintf(what, sizeof what, "%s (a cell counts as a ray step)", e.msg);
        opt_check_work(st, cells, what);
    }
    if (!sc) err_die(EXIT_DATA, "%s", e.msg);
    return sc;
}

/* The receivers of --receivers (*own, to free) or of the scene's grids,
 * their points and their box into run. */
static void set_receivers(struct run *run, const struct opt_state *st, struct scene *sc,
                          struct receiver **own)
{
    const struct options *op = run->op;
    struct err e;
    *own = NULL;
    if (op->receivers) {
        run->nrx = scene_read_receivers(sc, op->receivers, own, &e);
        if (run->nrx < 0) err_die(EXIT_DATA, "%s", e.msg);
        run->rx = *own;
    } else {
        run->rx = scene_receivers(sc, &run->nrx);
    }
    if (!run->nrx && op->receivers)
        err_die(EXIT_DATA, "%s: no receivers: the file has no rows", op->receivers);
    if (!run->nrx)
        opt_usage_error(st, "no receivers: give a scene with receiver grids or --receivers FILE");
    run->rp = err_xrealloc(NULL, (size_t)run->nrx * sizeof *run->rp);
    for (int k = 0; k < 6; k++)
        run->rxbox[k] = k % 2 ? -INFINITY : INFINITY;
    for (int i = 0; i < run->nrx; i++) {
        run->rp[i] = run->rx[i].p;
        const double c[3] = {run->rp[i].x, run->rp[i].y, run->rp[i].z};
        for (int k = 0; k < 3; k++) {
            run->rxbox[2 * k] = fmin(run->rxbox[2 * k], c[k]);
            run->rxbox[2 * k + 1] = fmax(run->rxbox[2 * k + 1], c[k]);
        }
    }
}

/* The sphere/1 stream, its columns bound into h; ground/1 on standard
 * output, begun. */
static struct rec_reader *open_streams(struct run *run, const struct opt_state *st, const char *in,
                                       struct wpgroup *g, int *h)
{
    struct err e;
    struct rec_reader *r = rec_open_path(in, "sphere/1", 0, &e);
    if (!r) err_die(EXIT_DATA, "%s", e.msg);
    fname = rec_filename(r);
    if (wpgroup_bind(g, r, spherein_names + C_T, NSRC, "one source position and flight a waypoint",
                     &e) ||
        rec_bind_fields(r, spherein_names, C_PRE, REC_REQUIRED, h, &e) ||
        rec_bind_fields(r, spherein_names + C_PRE, NCOL - C_PRE, 0, h + C_PRE, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    run->w = rec_writer_new(stdout, "standard output", "ground/1", st->header_mode);
    for (int k = 0; k < NOUT; k++)
        if ((run->oc[k] = rec_w_schema_col(run->w, out_names[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(run->w, r, st->command);
    if (rec_w_begin(run->w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    return r;
}

/* Reads the sphere/1 stream waypoint by waypoint and writes each one's
 * ground/1 rows. */
static void run_waypoints(struct run *run, struct rec_reader *r, struct wpgroup *g, const int *h)
{
    struct err e;
    static struct waypoint wp;
    int status;
    while ((status = wpgroup_next(g, &e)) > 0) {
        if (status == WPGROUP_END) {
            write_waypoint(run, &wp);
            spherein_clear(&wp);
            continue;
        }
        if (status == WPGROUP_BEGIN) {
            wp.wp = g->wp, wp.line = g->line, wp.file = fname;
            wp.t = g->v[C_T - C_T], wp.x = g->v[C_X - C_T], wp.y = g->v[C_Y - C_T];
            wp.z = g->v[C_Z - C_T], wp.heading = g->v[C_HEAD - C_T];
            wp.pitch = g->v[C_PITCH - C_T], wp.gamma = g->v[C_GAMMA - C_T];
            wp.V = g->v[C_V - C_T];
            if (!isfinite(wp.x + wp.y + wp.z + wp.heading + wp.gamma + wp.V + wp.t))
                err_die(EXIT_DATA,
                        "%s:%ld: waypoint %lld: the position, heading, flight path "
                        "and speed must be finite",
                        fname, wp.line, wp.wp);
        }
        spherein_add_row(&wp, r, h);
    }
    if (status < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (!g->nwp) err_die(EXIT_DATA, "%s: no sphere", fname);
    free(wp.ch);
}

int main(int argc, char **argv)
{
    struct opt_state st;
    static struct options op;
    parse_options(argc, argv, &st, &op);
    if (argc - optind > 1) opt_usage_error(&st, "at most one sphere stream");
    struct err e;
    struct scene *sc = load_scene(&st, &op);
    struct profile *atm = NULL;
    if (op.atmosphere && !(atm = profile_read(op.atmosphere, &e))) err_die(EXIT_DATA, "%s", e.msg);
    struct run run = {&st,  &op,  op.scene ? sc : NULL,
                      atm,  NULL, op.receivers ? op.receivers : op.scene,
                      0,    NULL, {0},
                      NULL, {0}};
    struct receiver *own;
    set_receivers(&run, &st, sc, &own);
    int h[NCOL];
    struct wpgroup g;
    struct rec_reader *r = open_streams(&run, &st, optind < argc ? argv[optind] : "-", &g, h);
    run_waypoints(&run, r, &g, h);
    wpgroup_free(&g);
    if (rec_w_end(run.w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    rec_close(r);
    free(run.rp);
    free(own);
    profile_free(atm);
    scene_free(sc);
    opt_finish();
    opt_free(&st);
    return 0;
}
