/* bemt: the blade loads of every rotor at every waypoint by blade element
 * momentum theory; reads waypoints/1, writes loads/1 (or totals/1). */
#include "atmos.h"
#include "blade.h"
#include "disk.h"
#include "err.h"
#include "map.h"
#include "mapfile.h"
#include "opt.h"
#include "polar.h"
#include "rec.h"
#include "rotor.h"
#include "rows.h"
#include "streams.h"
#include "vehicle.h"
#include "xfoil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum {
    OPT_STEADY = 256,
    OPT_TOTALS,
    OPT_TRIM,
    OPT_NO_TRIM,
    OPT_AZ,
    OPT_POLARS,
    OPT_CACHE,
    OPT_XFOIL,
    OPT_MAP,
    OPT_MAP_U,
    OPT_MAP_W,
    OPT_MAP_CT,
    OPT_XFOIL_TIMEOUT,
    OPT_ALLOW_SUBSTITUTE
};

static const struct opt_spec specs[] = {
    {"harmonics", 'K', "K",
     "load harmonics k = 1..K in inclined flow (default: all that the "
     "azimuths resolve, azimuths/2 - 1)"},
    {"steady", OPT_STEADY, NULL, "the seed's uniform inflow: edgewise flow ignored, k = 0 only"},
    {"totals", OPT_TOTALS, NULL, "one row per waypoint and rotor with the totals (totals/1)"},
    {"trim", OPT_TRIM, NULL, "trim the collective to the requested ct (the default)"},
    {"no-trim", OPT_NO_TRIM, NULL, "keep the incoming collective: thrust as it comes"},
    {"map", OPT_MAP, NULL, "the rotor map (rotormap/1) for trajopt: VEHICLE MISSION, no waypoints"},
    {"map-u", OPT_MAP_U, "LO:HI:N",
     "--map: edgewise speeds u in m/s (default every 3 m/s to "
     "1.1 u_max)"},
    {"map-w", OPT_MAP_W, "LO:HI:N",
     "--map: speeds w along body z in m/s (default every 2 m/s "
     "to +-(1.1 u_max sin pitch_max + 2))"},
    {"map-ct", OPT_MAP_CT, "LO:HI:N",
     "--map: thrust coefficients (default every 0.001 to "
     "ct_max)"},
    {"stations", 'n', "N", "blade stations, equal strips from hub to tip (default 40)"},
    {"azimuths", OPT_AZ, "N", "azimuths around the disk in inclined flow (default 36)"},
    {"polars", OPT_POLARS, "PATH",
     "a polar/1 table for every section, or a folder of <airfoil>.csv: no XFOIL"},
    {"cache", OPT_CACHE, "DIR", "XFOIL polar cache (default ~/.cache/vtolnoise/polars)"},
    {"jobs", 'j', "N", "XFOIL processes at once (default: the cores)"},
    {"xfoil", OPT_XFOIL, "EXE", "the XFOIL program (default xfoil)"},
    {"xfoil-timeout", OPT_XFOIL_TIMEOUT, "S",
     "CPU seconds an XFOIL run may use (default 10; "
     "one asleep is killed after 20 times that)"},
    {"allow-substitute", OPT_ALLOW_SUBSTITUTE, NULL,
     "a polar XFOIL cannot compute takes its "
     "neighbours' (a warning), not an error"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "bemt",
    "[options] VEHICLE [WAYPOINTS]\n       bemt --map [options] VEHICLE MISSION",
    "Blade loads of every rotor at every waypoint by BEMT; waypoints/1 in, loads/1 out.",
    specs,
    1,
    NULL,
    0,
};

struct options {
    int K, steady, totals, trim, nst, npsi, jobs, map, allow_substitute;
    double xfoil_timeout_s;
    const char *polars, *cache, *xfoil;
    struct map_grid grid;
    int grid_set[3]; /* u, w, ct given on the command line */
};

static double viscosity_at(double c_mps)
{
    return atmos_viscosity(c_mps * c_mps / (1.4 * 287.05));
}

/* ---- the polars ---- */

/* --polars PATH: one polar/1 table for every airfoil, or a folder of
 * <airfoil>.csv. */
static struct polar_set *polars_from_path(const struct blade *b, const char *path)
{
    struct err e;
    struct polar_set *sets = err_xrealloc(NULL, sizeof *sets * (size_t)b->nshape);
    memset(sets, 0, sizeof *sets * (size_t)b->nshape);
    struct stat sb;
    if (stat(path, &sb) == 0 && !S_ISDIR(sb.st_mode)) {
        /* one table for every section: read once */
        if (polar_read(path, &sets[0], &e)) err_die(EXIT_DATA, "%s", e.msg);
        for (int k = 1; k < b->nshape; k++) {
            memcpy(sets[k].name, sets[0].name, sizeof sets[k].name);
            polar_set_copy(&sets[k], &sets[0]);
        }
        return sets;
    }
    for (int k = 0; k < b->nshape; k++) {
        char file[1200];
        snprintf(file, sizeof file, "%s/%s.csv", path, b->shape[k].name);
        if (polar_read(file, &sets[k], &e)) err_die(EXIT_DATA, "--polars: %s", e.msg);
    }
    return sets;
}

/* The rotor's polars (from --polars, else XFOIL), extended and tabulated,
 * and its stations, in the air and at the Omega given. */
static void rotor_setup(struct rotor_aero *ra, const struct blade *b, const struct options *op,
                        const struct vehicle *v, double omega, double rho, double mu, double cs)
{
    struct err e;
    struct polar_set *sets;
    if (op->polars) {
        sets = polars_from_path(b, op->polars);
    } else {
        struct xfoil_opts xo = {.exe = op->xfoil,
                                .cache_dir = op->cache,
                                .jobs = op->jobs,
                                .timeout_s = op->xfoil_timeout_s,
                                .keep_going = 1};
        if (!(sets = rotor_polars_xfoil(b, &xo, op->allow_substitute, omega, rho, mu, cs, &e)))
            err_die(EXIT_DATA, "%s", e.msg);
    }
    if (rotor_aero_make(ra, b, sets, v->R_m, &e)) err_die(EXIT_DATA, "%s", e.msg);
}

static int find_rotor(const struct vehicle *v, const char *name)
{
    for (int i = 0; i < v->nrotors; i++)
        if (strcmp(v->rotor[i].name, name) == 0) return i;
    return -1;
}

#define BATCH 256

/* Rows read ahead, to be solved together: their input and their solution. */
struct batch {
    int n;
    struct {
        struct rec_row *row; /* the fields, for the output */
        long line;
        long long wp;
        const char *rotor; /* the vehicle's name of it */
    } in[BATCH];
    struct rotor_row rr[BATCH];
};

/* What the summary says: the largest trim and mismatch, reverse flow. */
struct report {
    double worst_mismatch, worst_dtheta;
    long worst_line;
    int rows, reverse, unsolved;
};

/* A waypoints run: its inputs, its streams, the rotor once set up. */
struct run {
    const struct options *op;
    const struct opt_state *st;
    const struct vehicle *v;
    const struct blade *b;
    const char *vfile;
    struct streams io;
    struct rotor_aero ra;
    struct disk d;
    int have_setup;
    struct report rep;
};

/* The current row of the reader into slot i of the batch, checked against
 * the vehicle; 0, or -1 with e set. */
static int read_row(struct run *run, struct batch *bt, int i, struct err *e)
{
    const struct rec_reader *r = run->io.r;
    const struct vehicle *v = run->v;
    const int *h = run->io.in;
    long line = rec_line(r);
    const char *name = rec_str(r, h[C_ROTOR]);
    int ri = find_rotor(v, name);
    if (ri < 0)
        return err_set(e, "%s:%ld: rotor '%s' is not in %s", rec_filename(r), line, name,
                       run->vfile);
    double R = rec_num(r, h[C_R]), omega = rec_num(r, h[C_OMEGA]);
    double rho = rec_num(r, h[C_RHO]), cs = rec_num(r, h[C_C]), V = rec_num(r, h[C_V]);
    if (fabs(R - v->R_m) > 1e-9 * v->R_m || rec_int(r, h[C_BLADES]) != v->blades)
        return err_set(e,
                       "%s:%ld: rotor '%s' has R = %g m and %lld blades here, %g m and %d in "
                       "the vehicle file",
                       rec_filename(r), line, name, R, rec_int(r, h[C_BLADES]), v->R_m, v->blades);
    /* every column in the schema's range (lib/rec checks them as it reads:
     * V in [0, c), a collective of 1e300 deg refused), the tip subsonic here */
    if (!(omega * v->R_m < cs))
        return err_set(e,
                       "%s:%ld: rotor '%s': column omega_radps = %g rad/s: the tip speed "
                       "omega R must be below c_mps = %g m/s",
                       rec_filename(r), line, name, omega, cs);
    if (!(bt->in[i].row = rec_row_save(r, bt->in[i].row))) err_die(EXIT_DATA, "out of memory");
    bt->in[i].line = line;
    bt->in[i].wp = rec_int(r, h[C_WP]);
    bt->in[i].rotor = v->rotor[ri].name;
    const struct options *op = run->op;
    struct rotor_row *j = &bt->rr[i];
    j->collective0_rad = rec_num(r, h[C_COLL]) * M_PI / 180 - run->b->twist75_rad;
    j->f = (struct disk_flow){omega,
                              rho,
                              viscosity_at(cs),
                              cs,
                              V,
                              rec_num(r, h[C_ALPHA]) * M_PI / 180,
                              (int)rec_int(r, h[C_SPIN]),
                              j->collective0_rad,
                              op->npsi,
                              op->steady,
                              op->totals ? 0 : op->K};
    j->T_req_N = rec_num(r, h[C_CT]) * rho * M_PI * omega * omega * pow(v->R_m, 4);
    return 0;
}

/* Up to BATCH rows into bt, each checked; the rotor's polars at the first
 * row of the stream, from its air and Omega (the Reynolds numbers).
 * Returns rec_next's last status: 1 (the batch is full), 0 (the stream
 * ended), or -1 with e set (a bad row). */
static int read_batch(struct run *run, struct batch *bt, struct err *e)
{
    int status = 1;
    for (bt->n = 0; bt->n < BATCH && (status = rec_next(run->io.r, e)) > 0; bt->n++) {
        if (read_row(run, bt, bt->n, e)) return -1;
        const struct disk_flow *f = &bt->rr[bt->n].f;
        if (!run->have_setup) {
            rotor_setup(&run->ra, run->b, run->op, run->v, f->omega_radps, f->rho_kgpm3, f->mu_Pas,
                        f->c_mps);
            run->have_setup = 1;
            if (rec_w_begin(run->io.w, e)) err_die(EXIT_DATA, "%s", e->msg);
        }
    }
    return status;
}

/* A solved batch: its first failure, in the order of the rows, stops bemt. */
static void check_batch(const struct run *run, const struct batch *bt)
{
    for (int i = 0; i < bt->n; i++)
        if (bt->rr[i].failed)
            err_die(EXIT_DATA, "%s:%ld: wp %lld, rotor '%s': %s", rec_filename(run->io.r),
                    bt->in[i].line, bt->in[i].wp, bt->in[i].rotor, bt->rr[i].why);
}

/* A solved and checked batch: each row counted in the report, said with
 * -v, and written. */
static void write_batch(struct run *run, const struct batch *bt)
{
    const struct options *op = run->op;
    const struct blade *b = run->b;
    struct report *rep = &run->rep;
    for (int i = 0; i < bt->n; i++) {
        const struct rotor_row *j = &bt->rr[i];
        if (fabs(j->mismatch) > fabs(rep->worst_mismatch))
            rep->worst_mismatch = j->mismatch, rep->worst_line = bt->in[i].line;
        double dth = j->f.collective_rad - j->collective0_rad;
        rep->worst_dtheta = fabs(dth) > fabs(rep->worst_dtheta) ? dth : rep->worst_dtheta;
        rep->reverse += j->L.reverse, rep->unsolved += j->L.unsolved, rep->rows++;
        if (run->st->verbosity > 0 && op->trim)
            err_info("wp %lld %s: thrust %.1f N as asked; collective %.3f deg (trajopt's "
                     "%.3f deg), power %.2f kW",
                     bt->in[i].wp, bt->in[i].rotor, j->L.thrust_N,
                     (j->f.collective_rad + b->twist75_rad) * 180 / M_PI,
                     (j->collective0_rad + b->twist75_rad) * 180 / M_PI, j->L.power_W / 1e3);
        else if (run->st->verbosity > 0)
            err_info("wp %lld %s: thrust %.1f N, asked %.1f N (%+.2f %%), power %.2f kW",
                     bt->in[i].wp, bt->in[i].rotor, j->L.thrust_N, j->T_req_N, 100 * j->mismatch,
                     j->L.power_W / 1e3);
        if (op->totals)
            streams_write_totals(run->io.w, run->io.out, bt->in[i].row, b, j, run->v->R_m);
        else
            streams_write_loads(run->io.w, run->io.out, bt->in[i].row, b, j, op->steady);
    }
}

/* rows_solve's meanwhile: the batch before, written while this one is solved. */
struct pending {
    struct run *run;
    const struct batch *bt;
};

static void write_pending(void *ctx)
{
    const struct pending *p = ctx;
    if (p->bt) write_batch(p->run, p->bt);
}

static void print_summary(const struct report *rep, const struct options *op)
{
    if (op->trim)
        err_print("%d rotor rows trimmed to trajopt's ct; the collective moved by up to %+.3f deg "
                  "from trajopt's estimate",
                  rep->rows, rep->worst_dtheta * 180 / M_PI);
    else
        err_print("%d rotor rows at trajopt's collective (--no-trim); BEMT's thrust against "
                  "trajopt's ct: largest mismatch %+.2f %% (line %ld)",
                  rep->rows, 100 * rep->worst_mismatch, rep->worst_line);
    if (rep->reverse || rep->unsolved)
        err_warn("%d element evaluations in reverse flow and %d without a BEMT root were set "
                 "to zero load",
                 rep->reverse, rep->unsolved);
}

static struct batch *batch_new(int nst, int K)
{
    struct batch *bt = err_xrealloc(NULL, sizeof *bt);
    memset(bt, 0, sizeof *bt);
    for (int i = 0; i < BATCH; i++)
        if (disk_loads_alloc(&bt->rr[i].L, nst, K)) err_die(EXIT_DATA, "out of memory");
    return bt;
}

static void batch_free(struct batch *bt)
{
    for (int i = 0; bt && i < BATCH; i++) {
        disk_loads_free(&bt->rr[i].L);
        rec_row_free(bt->in[i].row);
    }
    free(bt);
}

/* Batches of rows in turn: each read, then solved while the one before it
 * is written (the output in the rows' order, whatever the threads). */
static void run_waypoints(const struct options *op, const struct opt_state *st,
                          const struct vehicle *v, const struct blade *b, const char *vfile,
                          const char *in)
{
    struct err e;
    struct run run = {.op = op, .st = st, .v = v, .b = b, .vfile = vfile};
    streams_open(&run.io, op->totals, st->header_mode, st->command, in);
    run.d = (struct disk){v->blades, v->R_m, v->hub_radius_m, b->n, run.ra.stations, 1, 1};
    struct batch *bt[2] = {NULL, NULL}; /* the second only for a stream of more rows */
    struct pending done = {&run, NULL};
    for (int cur = 0, status = 1; status > 0; cur = !cur) {
        if (!bt[cur]) bt[cur] = batch_new(b->n, op->totals ? 0 : op->K);
        if ((status = read_batch(&run, bt[cur], &e)) < 0) {
            write_pending(&done); /* what was solved before the bad row */
            err_die(EXIT_DATA, "%s", e.msg);
        }
        rows_solve(bt[cur]->rr, bt[cur]->n, &run.d, op->trim, write_pending, &done);
        check_batch(&run, bt[cur]);
        done.bt = bt[cur];
    }
    write_pending(&done);
    if (!run.have_setup) err_die(EXIT_DATA, "%s: no waypoints", rec_filename(run.io.r));
    if (rec_w_end(run.io.w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    if (st->verbosity >= 0) print_summary(&run.rep, op);
    batch_free(bt[0]);
    batch_free(bt[1]);
    rotor_aero_free(&run.ra);
    rec_close(run.io.r);
}

/* ---- the rotor map ---- */

/* Points whose trim ended on a jump of BEMT's thrust with the collective
 * (another branch of the inflow's solution, in axial descent or climb)
 * keep the nearer side: said, not hidden. */
static void warn_off_thrust(const struct map_grid *g, const struct map_point *pts, double kT)
{
    double worst;
    size_t iworst, np = (size_t)g->u.n * g->w.n * g->ct.n;
    int off = (int)map_off_thrust(g, pts, kT, &worst, &iworst);
    if (!off) return;
    int iu = (int)(iworst / ((size_t)g->w.n * g->ct.n)), iw = (int)(iworst / g->ct.n % g->w.n);
    int ic = (int)(iworst % g->ct.n);
    err_warn("--map: %d of %zu points end off their thrust, where BEMT's thrust jumps with the "
             "collective (another branch of the inflow); the worst %.3g %% at u = %g m/s, "
             "w = %g m/s, ct %g (%.6g N for %.6g N): they keep the nearer side",
             off, np, 100 * worst, map_value(&g->u, iu), map_value(&g->w, iw),
             map_value(&g->ct, ic), pts[iworst].thrust_N, kT * map_value(&g->ct, ic));
}

/* The rotor map over the grid (the mission's default where not given), in
 * the mission's air at the vehicle's Omega. */
static void run_map(struct options *op, const struct opt_state *st, const struct vehicle *v,
                    const struct blade *b, const char *mission)
{
    struct err e;
    struct atmos_state air;
    if (mapfile_mission(mission, v->ct_max, op->grid_set, &op->grid, &air, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    const struct map_grid *g = &op->grid;
    if (g->u.lo < 0)
        err_die(EXIT_DATA, "--map-u: the edgewise speed u is >= 0 (the map is even in u)");
    double mu = viscosity_at(air.c_mps), omega = v->omega_radps;
    struct rotor_aero ra;
    rotor_setup(&ra, b, op, v, omega, air.rho_kgpm3, mu, air.c_mps);
    struct disk d = {v->blades, v->R_m, v->hub_radius_m, b->n, ra.stations, 1, 1};
    struct disk_flow f = {omega, air.rho_kgpm3, mu, air.c_mps, 0, 0, 1, 0, op->npsi, op->steady, 0};
    struct map_rotor mr = {v->blades,
                           v->R_m,
                           omega,
                           b->twist75_rad,
                           air.rho_kgpm3,
                           air.c_mps,
                           air.rho_kgpm3 * M_PI * omega * omega * pow(v->R_m, 4)};
    struct map_point *pts = err_xrealloc(NULL, sizeof *pts * (size_t)g->u.n * g->w.n * g->ct.n);
    if (st->verbosity > 0)
        err_info("map: %d x %d x %d points: u %g..%g m/s, w %g..%g m/s, ct %g..%g; rho %.6g "
                 "kg/m3, c %.6g m/s, Omega %g rad/s",
                 g->u.n, g->w.n, g->ct.n, g->u.lo, g->u.hi, g->w.lo, g->w.hi, g->ct.lo, g->ct.hi,
                 air.rho_kgpm3, air.c_mps, omega);
    if (map_compute(&d, &f, mr.kT_N, g, pts, &e)) err_die(EXIT_DATA, "--map: %s", e.msg);
    if (st->verbosity >= 0) warn_off_thrust(g, pts, mr.kT_N);
    struct rec_writer *w = rec_writer_new(stdout, "standard output", "rotormap/1", st->header_mode);
    if (mapfile_write(w, st->command, g, pts, &mr, &e) || rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    free(pts);
    rotor_aero_free(&ra);
}

static const char *const map_axis_opt[3] = {"--map-u", "--map-w", "--map-ct"};

int main(int argc, char **argv)
{
    struct opt_state st;
    struct options op = {.K = -1, .nst = 40, .npsi = 36, .trim = 1, .xfoil_timeout_s = 10};
    opt_init(&st, &prog, argc, argv);
    const char *arg;
    int c, gi;
    struct err e;
    while ((c = opt_next(&st, &arg)) != -1) {
        switch (c) {
        case 'K': op.K = (int)opt_int(&st, "--harmonics", arg, 0, 32); break;
        case OPT_STEADY: op.steady = 1; break;
        case OPT_TOTALS: op.totals = 1; break;
        case OPT_TRIM: op.trim = 1; break;
        case OPT_NO_TRIM: op.trim = 0; break;
        case OPT_MAP: op.map = 1; break;
        case OPT_MAP_U:
        case OPT_MAP_W:
        case OPT_MAP_CT:
            gi = c - OPT_MAP_U;
            if (map_axis_parse(arg, gi == 0 ? &op.grid.u : gi == 1 ? &op.grid.w : &op.grid.ct, &e))
                opt_usage_error(&st, "%s: %s", map_axis_opt[gi], e.msg);
            op.grid_set[gi] = 1;
            break;
        case 'n': op.nst = (int)opt_int(&st, "--stations", arg, 2, BLADE_MAX_STATIONS); break;
        case OPT_AZ: op.npsi = (int)opt_int(&st, "--azimuths", arg, 4, 720); break;
        case OPT_POLARS: op.polars = arg; break;
        case OPT_CACHE: op.cache = arg; break;
        case 'j': op.jobs = (int)opt_int(&st, "--jobs", arg, 1, 256); break;
        case OPT_XFOIL: op.xfoil = arg; break;
        case OPT_XFOIL_TIMEOUT:
            op.xfoil_timeout_s = opt_double(&st, "--xfoil-timeout", arg, 0.01, 1e5);
            break;
        case OPT_ALLOW_SUBSTITUTE: op.allow_substitute = 1; break;
        }
    }
    if (op.map && argc - optind != 2)
        opt_usage_error(&st, "--map needs a vehicle file and a mission file");
    if (argc - optind < 1 || argc - optind > 2)
        opt_usage_error(&st, "need a vehicle file and at most one waypoints stream");
    if (op.map && op.totals) opt_usage_error(&st, "--map writes rotormap/1: no --totals");
    if (op.K >= 0 && 2 * op.K >= op.npsi)
        opt_usage_error(&st, "%d harmonics need more than %d azimuths", op.K, 2 * op.K);
    if (op.K < 0) /* every harmonic the azimuths resolve */
        op.K = op.npsi / 2 - 1 > 32 ? 32 : op.npsi / 2 - 1;
    if (op.steady) op.K = 0;
    struct vehicle v;
    if (vehicle_load(argv[optind], &v, &e)) err_die(EXIT_DATA, "%s", e.msg);
    if (!v.blade_file[0])
        err_die(EXIT_DATA, "%s: no blade_file: bemt needs the blade's geometry", argv[optind]);
    struct blade b;
    if (blade_load(v.blade_file, v.blade_scale, v.R_m, v.hub_radius_m, op.nst, &b, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (op.map)
        run_map(&op, &st, &v, &b, argv[optind + 1]);
    else
        run_waypoints(&op, &st, &v, &b, argv[optind], optind + 1 < argc ? argv[optind + 1] : "-");
    blade_free(&b);
    opt_finish();
    opt_free(&st);
    return 0;
}
