/* bemt: the blade loads of every rotor at every waypoint by blade element
 * momentum theory; reads waypoints/1, writes loads/1 (or totals/1). */
#include "airtab.h"
#include "atmos.h"
#include "blade.h"
#include "disk.h"
#include "err.h"
#include "kv.h"
#include "map.h"
#include "opt.h"
#include "polar.h"
#include "rec.h"
#include "rotor.h"
#include "rows.h"
#include "vehicle.h"
#include "xfoil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { OPT_STEADY = 256, OPT_TOTALS, OPT_TRIM, OPT_NO_TRIM, OPT_AZ, OPT_POLARS, OPT_CACHE,
       OPT_XFOIL, OPT_MAP, OPT_MAP_U, OPT_MAP_W, OPT_MAP_CT, OPT_XFOIL_TIMEOUT,
       OPT_ALLOW_SUBSTITUTE };

static const struct opt_spec specs[] = {
    {"harmonics", 'K', "K", "load harmonics k = 1..K in inclined flow (default: all that the "
                            "azimuths resolve, azimuths/2 - 1)"},
    {"steady", OPT_STEADY, NULL, "the seed's uniform inflow: edgewise flow ignored, k = 0 only"},
    {"totals", OPT_TOTALS, NULL, "one row per waypoint and rotor with the totals (totals/1)"},
    {"trim", OPT_TRIM, NULL, "trim the collective to the requested ct (the default)"},
    {"no-trim", OPT_NO_TRIM, NULL, "keep the incoming collective: thrust as it comes"},
    {"map", OPT_MAP, NULL, "the rotor map (rotormap/1) for trajopt: VEHICLE MISSION, no waypoints"},
    {"map-u", OPT_MAP_U, "LO:HI:N", "--map: edgewise speeds u in m/s (default every 3 m/s to "
                                    "1.1 u_max)"},
    {"map-w", OPT_MAP_W, "LO:HI:N", "--map: speeds w along body z in m/s (default every 2 m/s "
                                    "to +-(1.1 u_max sin pitch_max + 2))"},
    {"map-ct", OPT_MAP_CT, "LO:HI:N", "--map: thrust coefficients (default every 0.001 to "
                                      "ct_max)"},
    {"stations", 'n', "N", "blade stations, equal strips from hub to tip (default 40)"},
    {"azimuths", OPT_AZ, "N", "azimuths around the disk in inclined flow (default 36)"},
    {"polars", OPT_POLARS, "PATH", "a polar/1 table for every section, or a folder of <airfoil>.csv: no XFOIL"},
    {"cache", OPT_CACHE, "DIR", "XFOIL polar cache (default ~/.cache/vtolnoise/polars)"},
    {"jobs", 'j', "N", "XFOIL processes at once (default: the cores)"},
    {"xfoil", OPT_XFOIL, "EXE", "the XFOIL program (default xfoil)"},
    {"xfoil-timeout", OPT_XFOIL_TIMEOUT, "S", "CPU seconds an XFOIL run may use (default 10; "
                                              "one asleep is killed after 20 times that)"},
    {"allow-substitute", OPT_ALLOW_SUBSTITUTE, NULL, "a polar XFOIL cannot compute takes its "
                                                     "neighbours' (a warning), not an error"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "bemt", "[options] VEHICLE [WAYPOINTS]\n       bemt --map [options] VEHICLE MISSION",
    "Blade loads of every rotor at every waypoint by BEMT; waypoints/1 in, loads/1 out.", specs, 1, NULL, 0,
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
        if (polar_read(path, &sets[0], &e))
            err_die(EXIT_DATA, "%s", e.msg);
        for (int k = 1; k < b->nshape; k++) {
            memcpy(sets[k].name, sets[0].name, sizeof sets[k].name);
            polar_set_copy(&sets[k], &sets[0]);
        }
        return sets;
    }
    for (int k = 0; k < b->nshape; k++) {
        char file[1200];
        snprintf(file, sizeof file, "%s/%s.csv", path, b->shape[k].name);
        if (polar_read(file, &sets[k], &e))
            err_die(EXIT_DATA, "--polars: %s", e.msg);
    }
    return sets;
}

/* What XFOIL did: the retries (-v), and a polar it could not compute is an
 * error, for the results must not depend on which runs failed
 * (--allow-substitute accepts that). */
static void check_xfoil(const struct xfoil_job *jobs, int nj, int allow_substitute, int verbose,
                        int *nfailed, int *nretried)
{
    *nfailed = *nretried = 0;
    for (int q = 0; q < nj; q++) {
        *nretried += jobs[q].retried;
        *nfailed += jobs[q].failed;
        if (jobs[q].retried && !jobs[q].failed && verbose > 0)
            err_warn("xfoil: %s at Re %g, Mach %g: %s; the retry with relaxed settings "
                     "succeeded", jobs[q].name, jobs[q].re, jobs[q].mach, jobs[q].first_why);
    }
    if (*nfailed && !allow_substitute) {
        for (int q = 0; q < nj; q++)
            if (jobs[q].failed)
                err_print("%s", jobs[q].why);
        err_die(EXIT_DATA, "XFOIL could not compute %d of %d polars (each retried once); "
                "--allow-substitute takes the neighbours' instead", *nfailed, nj);
    }
}

/* --allow-substitute: a shape XFOIL failed at every Re takes the polars of
 * the shape at the nearest station. */
static void substitute_shapes(const struct blade *b, struct polar_set *sets,
                              const struct xfoil_job *jobs, const int *first)
{
    for (int k = 0; k < b->nshape; k++) {
        if (sets[k].n)
            continue;
        int pick = rotor_nearest_shape(b, sets, k);
        if (pick < 0)
            err_die(EXIT_DATA, "XFOIL: no polar for any airfoil of the blade: %s",
                    jobs[first[k]].why);
        err_warn("%s: no XFOIL polar; using those of %s", b->shape[k].name, b->shape[pick].name);
        free(sets[k].p);
        polar_set_copy(&sets[k], &sets[pick]);
    }
}

/* The polars of every shape by XFOIL (cached), at the Reynolds numbers
 * the blade sees in the given air. */
static struct polar_set *polars_from_xfoil(const struct blade *b, const struct options *op,
                                           double omega, double rho, double mu, double c_mps,
                                           int verbose)
{
    struct err e;
    struct xfoil_job *jobs;
    int *first = err_xrealloc(NULL, sizeof *first * (size_t)(b->nshape + 1));
    int nj = rotor_xfoil_jobs(b, omega, rho, mu, c_mps, &jobs, first);
    struct xfoil_opts xo = {.exe = op->xfoil, .cache_dir = op->cache, .jobs = op->jobs,
                            .timeout_s = op->xfoil_timeout_s, .keep_going = 1};
    int runs = 0, nfailed, nretried;
    if (xfoil_run(&xo, jobs, nj, &runs, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    check_xfoil(jobs, nj, op->allow_substitute, verbose, &nfailed, &nretried);
    for (int q = 0; q < nj; q++)
        if (jobs[q].failed && verbose > 0)
            err_warn("%s", jobs[q].why);
    struct polar_set *sets = err_xrealloc(NULL, sizeof *sets * (size_t)b->nshape);
    memset(sets, 0, sizeof *sets * (size_t)b->nshape);
    rotor_sets_from_jobs(b, jobs, first, sets);
    if (verbose >= 0 && runs)
        err_warn("XFOIL ran %d times for %d polars (%d airfoils)", runs, nj, b->nshape);
    if (verbose > 0 && runs)
        err_warn("XFOIL: %d of %d runs failed and were retried with relaxed settings, %d of "
                 "those succeeded", nretried, runs - nretried, nretried - nfailed);
    if (nfailed && verbose >= 0)
        err_warn("XFOIL failed for %d of %d polars, each retried once (-v names them); "
                 "--allow-substitute: those Reynolds numbers take their neighbours', a "
                 "shape without any takes the nearest shape's", nfailed, nj);
    substitute_shapes(b, sets, jobs, first);
    free(jobs);
    free(first);
    return sets;
}

/* The rotor's polars (from --polars, else XFOIL), extended and tabulated,
 * and its stations, in the air and at the Omega given. */
static void rotor_setup(struct rotor_aero *ra, const struct blade *b, const struct options *op,
                        const struct vehicle *v, double omega, double rho, double mu, double cs,
                        int verbose)
{
    struct err e;
    struct polar_set *sets = op->polars ? polars_from_path(b, op->polars)
                                        : polars_from_xfoil(b, op, omega, rho, mu, cs, verbose);
    if (rotor_aero_make(ra, b, sets, v->R_m, &e))
        err_die(EXIT_DATA, "%s", e.msg);
}

/* ---- waypoints in, loads or totals out ---- */

/* The waypoints/1 columns bemt reads (units and types from the schema). */
enum { C_WP, C_T, C_V, C_ALPHA, C_RHO, C_C, C_ROTOR, C_BLADES, C_R, C_SPIN, C_OMEGA, C_CT,
       C_COLL, NCOL };
static const char *const in_cols[NCOL] = {
    [C_WP] = "wp",         [C_T] = "t_s",           [C_V] = "V_mps",
    [C_ALPHA] = "alpha_disk_deg", [C_RHO] = "rho_kgpm3", [C_C] = "c_mps",
    [C_ROTOR] = "rotor",   [C_BLADES] = "blades",   [C_R] = "R_m",
    [C_SPIN] = "spin",     [C_OMEGA] = "omega_radps", [C_CT] = "ct",
    [C_COLL] = "collective_deg",
};

/* The columns of loads/1 and of totals/1 that bemt adds to the waypoints'. */
enum { L_STATION, L_R, L_DR, L_CHORD, L_TC, L_TWIST, L_K, L_FX_RE, L_FX_IM, L_FPHI_RE,
       L_FPHI_IM, L_AOA, L_CL, L_CD, L_RE, L_MACH, NLOAD };
static const char *const load_cols[NLOAD] = {
    [L_STATION] = "station",     [L_R] = "r_m",           [L_DR] = "dr_m",
    [L_CHORD] = "chord_m",       [L_TC] = "tc",           [L_TWIST] = "twist_deg",
    [L_K] = "k",                 [L_FX_RE] = "fx_re_Npm", [L_FX_IM] = "fx_im_Npm",
    [L_FPHI_RE] = "fphi_re_Npm", [L_FPHI_IM] = "fphi_im_Npm", [L_AOA] = "aoa_deg",
    [L_CL] = "cl",               [L_CD] = "cd",           [L_RE] = "re",
    [L_MACH] = "mach",
};
enum { T_THRUST, T_CT, T_TORQUE, T_POWER, T_CP, T_FM, T_COLLECTIVE, NTOTAL };
static const char *const total_cols[NTOTAL] = {
    [T_THRUST] = "thrust_N", [T_CT] = "ct_bemt", [T_TORQUE] = "torque_Nm",
    [T_POWER] = "power_bemt_W", [T_CP] = "cp", [T_FM] = "fm",
    [T_COLLECTIVE] = "collective_bemt_deg",
};

/* The streams of a waypoints run, their columns bound. */
struct streams {
    struct rec_reader *r;
    struct rec_writer *w;
    int in[NCOL];
    int out[NLOAD]; /* the columns L_* or T_* (NTOTAL < NLOAD) */
};

static void open_streams(struct streams *io, const struct options *op, const struct opt_state *st,
                         const char *in)
{
    struct err e;
    if (!(io->r = rec_open_path(in, "waypoints/1", 0, &e)))
        err_die(EXIT_DATA, "%s", e.msg);
    if (rec_bind_fields(io->r, in_cols, NCOL, REC_REQUIRED, io->in, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    io->w = rec_writer_new(stdout, "standard output", op->totals ? "totals/1" : "loads/1",
                           st->header_mode);
    rec_w_input_cols(io->w, io->r);
    const char *const *cols = op->totals ? total_cols : load_cols;
    int ncols = op->totals ? NTOTAL : NLOAD;
    for (int k = 0; k < ncols; k++)
        if ((io->out[k] = rec_w_schema_col(io->w, cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(io->w, io->r, st->command);
}

static void write_totals(struct rec_writer *w, const int *oc, const struct rec_row *row,
                         const struct blade *b, const struct rotor_row *j, double R)
{
    struct err e;
    const struct disk_loads *L = &j->L;
    double rho = j->f.rho_kgpm3, omega = j->f.omega_radps;
    double A = M_PI * R * R, vt = omega * R;
    double ctb = L->thrust_N / (rho * A * vt * vt), cp = L->power_W / (rho * A * vt * vt * vt);
    double fm = fabs(j->f.V_mps) < 1e-6 && cp > 0 && ctb > 0 ? pow(ctb, 1.5) / sqrt(2) / cp : NAN;
    double v[NTOTAL] = {[T_THRUST] = L->thrust_N, [T_CT] = ctb, [T_TORQUE] = L->torque_Nm,
                        [T_POWER] = L->power_W, [T_CP] = cp, [T_FM] = fm,
                        [T_COLLECTIVE] = (j->f.collective_rad + b->twist75_rad) * 180 / M_PI};
    rec_w_copy_row(w, row);
    for (int k = 0; k < NTOTAL; k++)
        rec_w_num(w, oc[k], v[k]);
    if (rec_w_row(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
}

/* One loads/1 row per station and harmonic; the section's means on k = 0. */
static void write_loads(struct rec_writer *w, const int *oc, const struct rec_row *row,
                        const struct blade *b, const struct rotor_row *j, int steady)
{
    struct err e;
    const struct disk_loads *L = &j->L;
    int K = steady ? 0 : L->K;
    for (int s = 0; s < b->n; s++) {
        const struct blade_station *st = &b->st[s];
        for (int k = 0; k <= K; k++) {
            size_t i = (size_t)s * (L->K + 1) + k;
            rec_w_copy_row(w, row);
            rec_w_int(w, oc[L_STATION], s);
            rec_w_num(w, oc[L_R], st->r_m);
            rec_w_num(w, oc[L_DR], st->dr_m);
            rec_w_num(w, oc[L_CHORD], st->chord_m);
            rec_w_num(w, oc[L_TC], st->tc);
            rec_w_num(w, oc[L_TWIST], (st->twist_rad + j->f.collective_rad) * 180 / M_PI);
            rec_w_int(w, oc[L_K], k);
            rec_w_num(w, oc[L_FX_RE], L->fx_re[i]);
            rec_w_num(w, oc[L_FX_IM], L->fx_im[i]);
            rec_w_num(w, oc[L_FPHI_RE], L->fphi_re[i]);
            rec_w_num(w, oc[L_FPHI_IM], L->fphi_im[i]);
            rec_w_num(w, oc[L_AOA], k == 0 ? L->aoa_rad[s] * 180 / M_PI : NAN);
            rec_w_num(w, oc[L_CL], k == 0 ? L->cl[s] : NAN);
            rec_w_num(w, oc[L_CD], k == 0 ? L->cd[s] : NAN);
            rec_w_num(w, oc[L_RE], k == 0 ? L->re[s] : NAN);
            rec_w_num(w, oc[L_MACH], k == 0 ? L->mach[s] : NAN);
            if (rec_w_row(w, &e))
                err_die(EXIT_DATA, "%s", e.msg);
        }
    }
}

static int find_rotor(const struct vehicle *v, const char *name)
{
    for (int i = 0; i < v->nrotors; i++)
        if (strcmp(v->rotor[i].name, name) == 0)
            return i;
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
        const char *rotor;   /* the vehicle's name of it */
    } in[BATCH];
    struct rotor_row rr[BATCH];
};

/* The current row of io->r into slot i of the batch, checked against the
 * vehicle; *mu its air's viscosity. */
static void read_row(const struct streams *io, const struct vehicle *v, const struct blade *b,
                     const char *vfile, const struct options *op, struct batch *bt, int i,
                     double *mu)
{
    const struct rec_reader *r = io->r;
    const int *h = io->in;
    long line = rec_line(r);
    const char *name = rec_str(r, h[C_ROTOR]);
    int ri = find_rotor(v, name);
    if (ri < 0)
        err_die(EXIT_DATA, "%s:%ld: rotor '%s' is not in %s", rec_filename(r), line, name, vfile);
    double R = rec_num(r, h[C_R]), omega = rec_num(r, h[C_OMEGA]);
    double rho = rec_num(r, h[C_RHO]), cs = rec_num(r, h[C_C]), V = rec_num(r, h[C_V]);
    if (fabs(R - v->R_m) > 1e-9 * v->R_m || rec_int(r, h[C_BLADES]) != v->blades)
        err_die(EXIT_DATA,
                "%s:%ld: rotor '%s' has R = %g m and %lld blades here, %g m and %d in "
                "the vehicle file",
                rec_filename(r), line, name, R, rec_int(r, h[C_BLADES]), v->R_m, v->blades);
    /* every column in the schema's range (lib/rec checks them as it reads:
     * V in [0, c), a collective of 1e300 deg refused), the tip subsonic here */
    if (!(omega * v->R_m < cs))
        err_die(EXIT_DATA,
                "%s:%ld: rotor '%s': column omega_radps = %g rad/s: the tip speed "
                "omega R must be below c_mps = %g m/s",
                rec_filename(r), line, name, omega, cs);
    *mu = viscosity_at(cs);
    if (!(bt->in[i].row = rec_row_save(r, bt->in[i].row)))
        err_die(EXIT_DATA, "out of memory");
    bt->in[i].line = line;
    bt->in[i].wp = rec_int(r, h[C_WP]);
    bt->in[i].rotor = v->rotor[ri].name;
    struct rotor_row *j = &bt->rr[i];
    j->collective0_rad = rec_num(r, h[C_COLL]) * M_PI / 180 - b->twist75_rad;
    j->f = (struct disk_flow){omega, rho, *mu, cs, V, rec_num(r, h[C_ALPHA]) * M_PI / 180,
                              (int)rec_int(r, h[C_SPIN]), j->collective0_rad, op->npsi,
                              op->steady, op->totals ? 0 : op->K};
    j->T_req_N = rec_num(r, h[C_CT]) * rho * M_PI * omega * omega * pow(v->R_m, 4);
}

/* What the summary says: the largest trim and mismatch, reverse flow. */
struct report {
    double worst_mismatch, worst_dtheta;
    long worst_line;
    int rows, reverse, unsolved;
};

/* A solved batch: the first failure stops bemt; else each row is counted
 * in the report, said with -v, and written. */
static void write_batch(const struct streams *io, const struct batch *bt, const struct blade *b,
                        const struct options *op, int verbosity, double R, struct report *rep)
{
    for (int i = 0; i < bt->n; i++)
        if (bt->rr[i].failed)
            err_die(EXIT_DATA, "%s:%ld: wp %lld, rotor '%s': %s", rec_filename(io->r),
                    bt->in[i].line, bt->in[i].wp, bt->in[i].rotor, bt->rr[i].why);
    for (int i = 0; i < bt->n; i++) {
        const struct rotor_row *j = &bt->rr[i];
        if (fabs(j->mismatch) > fabs(rep->worst_mismatch))
            rep->worst_mismatch = j->mismatch, rep->worst_line = bt->in[i].line;
        double dth = j->f.collective_rad - j->collective0_rad;
        rep->worst_dtheta = fabs(dth) > fabs(rep->worst_dtheta) ? dth : rep->worst_dtheta;
        rep->reverse += j->L.reverse, rep->unsolved += j->L.unsolved, rep->rows++;
        if (verbosity > 0 && op->trim)
            err_info("wp %lld %s: thrust %.1f N as asked; collective %.3f deg (trajopt's "
                     "%.3f deg), power %.2f kW",
                     bt->in[i].wp, bt->in[i].rotor, j->L.thrust_N,
                     (j->f.collective_rad + b->twist75_rad) * 180 / M_PI,
                     (j->collective0_rad + b->twist75_rad) * 180 / M_PI, j->L.power_W / 1e3);
        else if (verbosity > 0)
            err_info("wp %lld %s: thrust %.1f N, asked %.1f N (%+.2f %%), power %.2f kW",
                     bt->in[i].wp, bt->in[i].rotor, j->L.thrust_N, j->T_req_N,
                     100 * j->mismatch, j->L.power_W / 1e3);
        if (op->totals)
            write_totals(io->w, io->out, bt->in[i].row, b, j, R);
        else
            write_loads(io->w, io->out, bt->in[i].row, b, j, op->steady);
    }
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

static void run_waypoints(const struct options *op, const struct opt_state *st,
                          const struct vehicle *v, const struct blade *b, const char *vfile,
                          const char *in)
{
    struct err e;
    struct streams io;
    open_streams(&io, op, st, in);
    struct batch *bt = err_xrealloc(NULL, sizeof *bt);
    memset(bt, 0, sizeof *bt);
    for (int i = 0; i < BATCH; i++)
        if (disk_loads_alloc(&bt->rr[i].L, b->n, op->totals ? 0 : op->K))
            err_die(EXIT_DATA, "out of memory");
    struct rotor_aero ra = {0};
    struct disk d = {v->blades, v->R_m, v->hub_radius_m, b->n, ra.stations, 1, 1};
    struct report rep = {0};
    int status = 1, have_setup = 0;
    while (status > 0) {
        /* read a batch, checking every row; the polars once, from the first
         * waypoint's air and Omega (the Reynolds numbers) */
        for (bt->n = 0; bt->n < BATCH && (status = rec_next(io.r, &e)) > 0; bt->n++) {
            double mu;
            read_row(&io, v, b, vfile, op, bt, bt->n, &mu);
            const struct disk_flow *f = &bt->rr[bt->n].f;
            if (!have_setup) {
                rotor_setup(&ra, b, op, v, f->omega_radps, f->rho_kgpm3, mu, f->c_mps,
                            st->verbosity);
                have_setup = 1;
                if (rec_w_begin(io.w, &e))
                    err_die(EXIT_DATA, "%s", e.msg);
            }
        }
        if (status < 0)
            err_die(EXIT_DATA, "%s", e.msg);
        rows_solve(bt->rr, bt->n, &d, op->trim);
        write_batch(&io, bt, b, op, st->verbosity, v->R_m, &rep);
    }
    if (!have_setup)
        err_die(EXIT_DATA, "%s: no waypoints", rec_filename(io.r));
    if (rec_w_end(io.w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (st->verbosity >= 0)
        print_summary(&rep, op);
    for (int i = 0; i < BATCH; i++) {
        disk_loads_free(&bt->rr[i].L);
        rec_row_free(bt->in[i].row);
    }
    free(bt);
    rotor_aero_free(&ra);
    rec_close(io.r);
}

/* ---- the rotor map ---- */

/* The rotormap/1 columns, in its order. */
enum { M_U, M_W, M_CT, M_V, M_ALPHA, M_RHO, M_C, M_BLADES, M_R, M_OMEGA, M_THRUST, M_POWER,
       M_TORQUE, M_CP, M_COLLECTIVE, NMAP };
static const char *const map_cols[NMAP] = {
    [M_U] = "u_mps",          [M_W] = "w_mps",           [M_CT] = "ct",
    [M_V] = "V_mps",          [M_ALPHA] = "alpha_disk_deg", [M_RHO] = "rho_kgpm3",
    [M_C] = "c_mps",          [M_BLADES] = "blades",     [M_R] = "R_m",
    [M_OMEGA] = "omega_radps", [M_THRUST] = "thrust_N",  [M_POWER] = "power_W",
    [M_TORQUE] = "torque_Nm", [M_CP] = "cp",             [M_COLLECTIVE] = "collective_deg",
};

/* The mission's air (ISA at its altitude with its offset, as trajopt flies
 * it) and its bounds, which set the default grid. */
static void mission_air(const char *path, const struct vehicle *v, struct options *op,
                        struct atmos_state *air)
{
    struct err e;
    struct kv *kv = kv_load(path, "mission/1", &e);
    if (!kv)
        err_die(EXIT_DATA, "%s", e.msg);
    double h = kv_num(kv, "altitude_m", 0, 0);
    double dT = kv_lines(kv, "temperature_offset_K") ? kv_num(kv, "temperature_offset_K", 0, 0) : 0;
    double umax = kv_lines(kv, "u_max_mps") ? kv_num(kv, "u_max_mps", 0, 0) : 40;
    double pmax = kv_lines(kv, "pitch_max_deg") ? kv_num(kv, "pitch_max_deg", 0, 0) : 15;
    if (atmos_isa(h, dT, air, &e))
        err_die(EXIT_DATA, "%s:%ld: altitude_m: %s", path, kv_line(kv, "altitude_m", 0), e.msg);
    if (!(umax > 0) || !(pmax > 0) || !(pmax < 90))
        err_die(EXIT_DATA, "%s: u_max_mps and pitch_max_deg must be positive (and the pitch "
                           "below 90 deg) for the map's default grid",
                path);
    map_default_grid(umax, pmax, v->ct_max, op->grid_set, &op->grid);
    kv_free(kv);
}

/* Points whose trim ended on a jump of BEMT's thrust with the collective
 * (another branch of the inflow's solution, in axial descent or climb)
 * keep the nearer side: said, not hidden. */
static void warn_off_thrust(const struct map_grid *g, const struct map_point *pts, double kT)
{
    double worst;
    size_t iworst, np = (size_t)g->u.n * g->w.n * g->ct.n;
    int off = (int)map_off_thrust(g, pts, kT, &worst, &iworst);
    if (!off)
        return;
    int iu = (int)(iworst / ((size_t)g->w.n * g->ct.n)), iw = (int)(iworst / g->ct.n % g->w.n);
    int ic = (int)(iworst % g->ct.n);
    err_warn("--map: %d of %zu points end off their thrust, where BEMT's thrust jumps with the "
             "collective (another branch of the inflow); the worst %.3g %% at u = %g m/s, "
             "w = %g m/s, ct %g (%.6g N for %.6g N): they keep the nearer side",
             off, np, 100 * worst, map_value(&g->u, iu), map_value(&g->w, iw),
             map_value(&g->ct, ic), pts[iworst].thrust_N, kT * map_value(&g->ct, ic));
}

static void write_map(const struct opt_state *st, const struct map_grid *g,
                      const struct map_point *pts, const struct vehicle *v, const struct blade *b,
                      const struct atmos_state *air, double kT)
{
    struct err e;
    struct rec_writer *w = rec_writer_new(stdout, "standard output", "rotormap/1",
                                          st->header_mode);
    int oc[NMAP];
    for (int k = 0; k < NMAP; k++)
        if ((oc[k] = rec_w_schema_col(w, map_cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, NULL, st->command);
    if (rec_w_begin(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    double omega = v->omega_radps, kP = kT * omega * v->R_m;
    for (int iu = 0; iu < g->u.n; iu++)
        for (int iw = 0; iw < g->w.n; iw++)
            for (int ic = 0; ic < g->ct.n; ic++) {
                const struct map_point *p = &pts[((size_t)iu * g->w.n + iw) * g->ct.n + ic];
                double u = map_value(&g->u, iu), wv = map_value(&g->w, iw), V = hypot(u, wv);
                double val[NMAP] = {
                    [M_U] = u, [M_W] = wv, [M_CT] = map_value(&g->ct, ic), [M_V] = V,
                    [M_ALPHA] = V > 0 ? atan2(wv, u) * 180 / M_PI : 0,
                    [M_RHO] = air->rho_kgpm3, [M_C] = air->c_mps, [M_R] = v->R_m,
                    [M_OMEGA] = omega, [M_THRUST] = p->thrust_N, [M_POWER] = p->power_W,
                    [M_TORQUE] = p->torque_Nm, [M_CP] = p->power_W / kP,
                    [M_COLLECTIVE] = (p->collective_rad + b->twist75_rad) * 180 / M_PI};
                for (int k = 0; k < NMAP; k++)
                    if (k != M_BLADES)
                        rec_w_num(w, oc[k], val[k]);
                rec_w_int(w, oc[M_BLADES], v->blades);
                if (rec_w_row(w, &e))
                    err_die(EXIT_DATA, "%s", e.msg);
            }
    if (rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
}

static void run_map(struct options *op, const struct opt_state *st, const struct vehicle *v,
                    const struct blade *b, const char *mission)
{
    struct err e;
    struct atmos_state air;
    mission_air(mission, v, op, &air);
    const struct map_grid *g = &op->grid;
    if (g->u.lo < 0)
        err_die(EXIT_DATA, "--map-u: the edgewise speed u is >= 0 (the map is even in u)");
    double mu = viscosity_at(air.c_mps), omega = v->omega_radps;
    struct rotor_aero ra;
    rotor_setup(&ra, b, op, v, omega, air.rho_kgpm3, mu, air.c_mps, st->verbosity);
    struct disk d = {v->blades, v->R_m, v->hub_radius_m, b->n, ra.stations, 1, 1};
    struct disk_flow f = {omega, air.rho_kgpm3, mu, air.c_mps, 0, 0, 1, 0, op->npsi, op->steady, 0};
    double kT = air.rho_kgpm3 * M_PI * omega * omega * pow(v->R_m, 4);
    size_t np = (size_t)g->u.n * g->w.n * g->ct.n;
    struct map_point *pts = err_xrealloc(NULL, sizeof *pts * np);
    if (st->verbosity > 0)
        err_info("map: %d x %d x %d points: u %g..%g m/s, w %g..%g m/s, ct %g..%g; rho %.6g "
                 "kg/m3, c %.6g m/s, Omega %g rad/s",
                 g->u.n, g->w.n, g->ct.n, g->u.lo, g->u.hi, g->w.lo, g->w.hi, g->ct.lo, g->ct.hi,
                 air.rho_kgpm3, air.c_mps, omega);
    if (map_compute(&d, &f, kT, g, pts, &e))
        err_die(EXIT_DATA, "--map: %s", e.msg);
    if (st->verbosity >= 0)
        warn_off_thrust(g, pts, kT);
    write_map(st, g, pts, v, b, &air, kT);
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
    if (op.map && op.totals)
        opt_usage_error(&st, "--map writes rotormap/1: no --totals");
    if (op.K >= 0 && 2 * op.K >= op.npsi)
        opt_usage_error(&st, "%d harmonics need more than %d azimuths", op.K, 2 * op.K);
    if (op.K < 0) /* every harmonic the azimuths resolve */
        op.K = op.npsi / 2 - 1 > 32 ? 32 : op.npsi / 2 - 1;
    if (op.steady)
        op.K = 0;
    struct vehicle v;
    if (vehicle_load(argv[optind], &v, &e))
        err_die(EXIT_DATA, "%s", e.msg);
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
