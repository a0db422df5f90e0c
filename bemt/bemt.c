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

/* Reynolds numbers on a grid of 4 a decade, from 5e4 up, covering what the
 * stations of one shape see at speeds up to V_max. */
#define RE_PER_DECADE 4
#define V_MAX_MPS 45.0

static void re_range(const struct blade *b, int shape, double omega, double rho, double mu,
                     double *lo, double *hi)
{
    *lo = INFINITY, *hi = 0;
    for (int i = 0; i < b->n; i++) {
        const struct blade_station *s = &b->st[i];
        if (s->shape != shape)
            continue;
        double vr = omega * s->r_m, c = s->chord_m;
        *lo = fmin(*lo, rho * fmax(vr - V_MAX_MPS, 0.3 * vr) * c / mu);
        *hi = fmax(*hi, rho * hypot(vr + V_MAX_MPS, V_MAX_MPS) * c / mu);
    }
    *lo = fmax(*lo, 5e4);
    *hi = fmax(*hi, *lo);
}

/* dst gets its own copy of src's polars (the name stays dst's). */
static void copy_set(struct polar_set *dst, const struct polar_set *src)
{
    dst->n = src->n;
    dst->p = calloc(src->n ? src->n : 1, sizeof *dst->p);
    if (!dst->p)
        err_die(EXIT_DATA, "out of memory");
    for (int q = 0; q < src->n; q++) {
        const struct polar *from = &src->p[q];
        struct polar *to = &dst->p[q];
        polar_alloc(to, from->n);
        to->re = from->re, to->mach = from->mach;
        memcpy(to->alpha_rad, from->alpha_rad, sizeof(double) * from->n);
        memcpy(to->cl, from->cl, sizeof(double) * from->n);
        memcpy(to->cd, from->cd, sizeof(double) * from->n);
    }
}

/* The polars of every shape: from --polars, else XFOIL (cached). */
static struct polar_set *make_polars(const struct blade *b, const struct options *op,
                                     double R, double omega, double rho, double mu, double c_mps,
                                     int verbose)
{
    struct err e;
    struct polar_set *sets = calloc(b->nshape, sizeof *sets);
    if (!sets)
        err_die(EXIT_DATA, "out of memory");
    struct stat sb;
    if (op->polars && stat(op->polars, &sb) == 0 && !S_ISDIR(sb.st_mode)) {
        /* one table for every section: read once */
        if (polar_read(op->polars, &sets[0], &e))
            err_die(EXIT_DATA, "%s", e.msg);
        for (int k = 1; k < b->nshape; k++) {
            memcpy(sets[k].name, sets[0].name, sizeof sets[k].name);
            copy_set(&sets[k], &sets[0]);
        }
    } else if (op->polars) {
        for (int k = 0; k < b->nshape; k++) {
            char path[1200];
            snprintf(path, sizeof path, "%s/%s.csv", op->polars, b->shape[k].name);
            if (polar_read(path, &sets[k], &e))
                err_die(EXIT_DATA, "--polars: %s", e.msg);
        }
    } else {
        /* one XFOIL job per shape and Reynolds number of the grid */
        int cap = 0, nj = 0;
        struct xfoil_job *jobs = NULL;
        int *first = calloc(b->nshape + 1, sizeof *first);
        for (int k = 0; k < b->nshape; k++) {
            double lo, hi;
            re_range(b, k, omega, rho, mu, &lo, &hi);
            first[k] = nj;
            int k0 = (int)floor(log10(lo) * RE_PER_DECADE), k1 = (int)ceil(log10(hi) * RE_PER_DECADE);
            for (int q = k0; q <= k1; q++) {
                if (nj == cap)
                    jobs = err_xrealloc(jobs, sizeof *jobs * (cap = cap ? 2 * cap : 16));
                double re = pow(10, (double)q / RE_PER_DECADE);
                /* Karman-Tsien where the section's speed passes Mach 0.3 */
                double W = re * mu / (rho * b->chord75_m), M = W / c_mps;
                memset(&jobs[nj], 0, sizeof jobs[nj]);
                jobs[nj].name = b->shape[k].name;
                jobs[nj].n = b->shape[k].n;
                jobs[nj].x = b->shape[k].x;
                jobs[nj].y = b->shape[k].y;
                jobs[nj].re = re;
                jobs[nj].mach = M > 0.3 ? round(fmin(M, 0.7) * 100) / 100 : 0;
                nj++;
            }
        }
        first[b->nshape] = nj;
        struct xfoil_opts xo = {.exe = op->xfoil, .cache_dir = op->cache, .jobs = op->jobs,
                                .timeout_s = op->xfoil_timeout_s, .keep_going = 1};
        int runs = 0, nfailed = 0, nretried = 0;
        if (xfoil_run(&xo, jobs, nj, &runs, &e))
            err_die(EXIT_DATA, "%s", e.msg);
        for (int q = 0; q < nj; q++) {
            nretried += jobs[q].retried;
            nfailed += jobs[q].failed;
            if (jobs[q].retried && !jobs[q].failed && verbose > 0)
                err_warn("xfoil: %s at Re %g, Mach %g: %s; the retry with relaxed settings "
                         "succeeded", jobs[q].name, jobs[q].re, jobs[q].mach, jobs[q].first_why);
        }
        /* a polar that cannot be computed is an error: the results must not
         * depend on which runs failed (--allow-substitute accepts that) */
        if (nfailed && !op->allow_substitute) {
            for (int q = 0; q < nj; q++)
                if (jobs[q].failed)
                    fprintf(stderr, "%s: %s\n", err_prog(), jobs[q].why);
            err_die(EXIT_DATA, "XFOIL could not compute %d of %d polars (each retried once); "
                    "--allow-substitute takes the neighbours' instead", nfailed, nj);
        }
        for (int k = 0; k < b->nshape; k++) {
            struct polar_set *s = &sets[k];
            snprintf(s->name, sizeof s->name, "%s", b->shape[k].name);
            s->p = calloc(first[k + 1] - first[k] + 1, sizeof *s->p);
            for (int q = first[k]; q < first[k + 1]; q++) {
                if (jobs[q].failed) {
                    if (verbose > 0)
                        err_warn("%s", jobs[q].why);
                    continue;
                }
                s->p[s->n++] = jobs[q].polar;
            }
        }
        if (verbose >= 0 && runs)
            err_warn("XFOIL ran %d times for %d polars (%d airfoils)", runs, nj, b->nshape);
        if (verbose > 0 && runs)
            err_warn("XFOIL: %d of %d runs failed and were retried with relaxed settings, %d of "
                     "those succeeded", nretried, runs - nretried, nretried - nfailed);
        if (nfailed && verbose >= 0)
            err_warn("XFOIL failed for %d of %d polars, each retried once (-v names them); "
                     "--allow-substitute: those Reynolds numbers take their neighbours', a "
                     "shape without any takes the nearest shape's", nfailed, nj);
        /* a shape XFOIL failed at every Re takes the polars of the shape at
         * the nearest station */
        for (int k = 0; k < b->nshape; k++) {
            if (sets[k].n)
                continue;
            double rk = -1, best = INFINITY;
            int pick = -1;
            for (int i = 0; i < b->n; i++)
                if (b->st[i].shape == k && rk < 0)
                    rk = b->st[i].r_m;
            for (int i = 0; i < b->n; i++)
                if (sets[b->st[i].shape].n && fabs(b->st[i].r_m - rk) < best)
                    best = fabs(b->st[i].r_m - rk), pick = b->st[i].shape;
            if (pick < 0)
                err_die(EXIT_DATA, "XFOIL: no polar for any airfoil of the blade: %s",
                        jobs[first[k]].why);
            err_warn("%s: no XFOIL polar; using those of %s", b->shape[k].name,
                     b->shape[pick].name);
            free(sets[k].p);
            copy_set(&sets[k], &sets[pick]);
        }
        free(jobs);
        free(first);
    }
    double ar = R / b->chord75_m;
    for (int k = 0; k < b->nshape; k++)
        for (int q = 0; q < sets[k].n; q++)
            if (polar_extend(&sets[k].p[q], ar, &e))
                err_die(EXIT_DATA, "polar of %s at Re %g: %s", sets[k].name, sets[k].p[q].re,
                        e.msg);
    return sets;
}

/* The waypoints/1 columns bemt reads. */
enum { C_WP, C_T, C_V, C_ALPHA, C_RHO, C_C, C_ROTOR, C_BLADES, C_R, C_SPIN, C_OMEGA, C_CT,
       C_COLL, NCOL };
static const struct {
    const char *name, *unit;
    enum rec_type type;
} incols[NCOL] = {
    {"wp", "", REC_INT64},          {"t_s", "s", REC_FLOAT64},
    {"V_mps", "m/s", REC_FLOAT64},  {"alpha_disk_deg", "deg", REC_FLOAT64},
    {"rho_kgpm3", "kg/m3", REC_FLOAT64}, {"c_mps", "m/s", REC_FLOAT64},
    {"rotor", "", REC_STRING},      {"blades", "", REC_INT64},
    {"R_m", "m", REC_FLOAT64},      {"spin", "", REC_INT64},
    {"omega_radps", "rad/s", REC_FLOAT64}, {"ct", "", REC_FLOAT64},
    {"collective_deg", "deg", REC_FLOAT64},
};

static const char *load_cols[] = {"station", "r_m", "dr_m", "chord_m", "tc", "twist_deg", "k",
                                  "fx_re_Npm", "fx_im_Npm", "fphi_re_Npm", "fphi_im_Npm",
                                  "aoa_deg", "cl", "cd", "re", "mach"};
static const char *total_cols[] = {"thrust_N", "ct_bemt", "torque_Nm", "power_bemt_W", "cp", "fm",
                                   "collective_bemt_deg"};
#define NLOAD (int)(sizeof load_cols / sizeof *load_cols)
#define NTOTAL (int)(sizeof total_cols / sizeof *total_cols)

static int find_rotor(const struct vehicle *v, const char *name)
{
    for (int i = 0; i < v->nrotors; i++)
        if (strcmp(v->rotor[i].name, name) == 0)
            return i;
    return -1;
}

struct report {
    double worst_mismatch, worst_dtheta;
    long worst_line;
    int rows, reverse, unsolved;
};

static void write_row(struct rec_writer *w, const struct rec_row *row, const int *oc,
                      const struct blade *b, const struct disk_loads *L, const struct options *op,
                      double collective, double omega, double rho, double R, double V,
                      struct err *e)
{
    if (op->totals) {
        double A = M_PI * R * R, vt = omega * R;
        double ctb = L->thrust_N / (rho * A * vt * vt), cp = L->power_W / (rho * A * vt * vt * vt);
        double fm = fabs(V) < 1e-6 && cp > 0 && ctb > 0
                        ? pow(ctb, 1.5) / sqrt(2) / cp
                        : NAN;
        double v[NTOTAL] = {L->thrust_N, ctb, L->torque_Nm, L->power_W, cp, fm,
                            (collective + b->twist75_rad) * 180 / M_PI};
        rec_w_copy_row(w, row);
        for (int k = 0; k < NTOTAL; k++)
            rec_w_num(w, oc[k], v[k]);
        if (rec_w_row(w, e))
            err_die(EXIT_DATA, "%s", e->msg);
        return;
    }
    int K = op->steady ? 0 : L->K;
    for (int s = 0; s < b->n; s++) {
        const struct blade_station *st = &b->st[s];
        for (int k = 0; k <= K; k++) {
            size_t i = (size_t)s * (L->K + 1) + k;
            rec_w_copy_row(w, row);
            rec_w_int(w, oc[0], s);
            rec_w_num(w, oc[1], st->r_m);
            rec_w_num(w, oc[2], st->dr_m);
            rec_w_num(w, oc[3], st->chord_m);
            rec_w_num(w, oc[4], st->tc);
            rec_w_num(w, oc[5], (st->twist_rad + collective) * 180 / M_PI);
            rec_w_int(w, oc[6], k);
            rec_w_num(w, oc[7], L->fx_re[i]);
            rec_w_num(w, oc[8], L->fx_im[i]);
            rec_w_num(w, oc[9], L->fphi_re[i]);
            rec_w_num(w, oc[10], L->fphi_im[i]);
            double k0[5] = {L->aoa_rad[s] * 180 / M_PI, L->cl[s], L->cd[s], L->re[s], L->mach[s]};
            for (int j = 0; j < 5; j++)
                rec_w_num(w, oc[11 + j], k == 0 ? k0[j] : NAN);
            if (rec_w_row(w, e))
                err_die(EXIT_DATA, "%s", e->msg);
        }
    }
}

/* The polars, airfoil tables and stations of the blade in the given air. */
struct rotor_setup {
    struct polar_set *sets;
    struct airtab tabs[BLADE_MAX_SHAPES];
    struct station stations[BLADE_MAX_STATIONS];
};

static void rotor_setup(struct rotor_setup *rs, const struct blade *b, const struct options *op,
                        const struct vehicle *v, double omega, double rho, double mu, double cs,
                        int verbose)
{
    struct err e;
    rs->sets = make_polars(b, op, v->R_m, omega, rho, mu, cs, verbose);
    for (int k = 0; k < b->nshape; k++)
        if (airtab_make(&rs->sets[k], 0, &rs->tabs[k], &e))
            err_die(EXIT_DATA, "%s", e.msg);
    for (int s = 0; s < b->n; s++)
        rs->stations[s] = (struct station){b->st[s].r_m, b->st[s].dr_m, b->st[s].chord_m,
                                           b->st[s].twist_rad, b->st[s].tc, airtab_eval,
                                           &rs->tabs[b->st[s].shape]};
}

static void rotor_setup_free(struct rotor_setup *rs, const struct blade *b)
{
    for (int k = 0; rs->sets && k < b->nshape; k++) {
        airtab_free(&rs->tabs[k]);
        polar_set_free(&rs->sets[k]);
    }
    free(rs->sets);
}

/* ---- waypoints in, loads or totals out ---- */

/* One rotor row of the waypoints, solved apart from the reader. */
struct job {
    struct rec_row *row;
    long line;
    long long wp;
    const char *rotor; /* the vehicle's name of it */
    struct disk_flow f; /* the row's air, speed, Omega and spin; its collective once solved */
    double coll0, T_req;
    struct disk_loads L;
    double mismatch; /* thrust against T_req, before any trim */
    int failed;
    char why[320];
};

#define BATCH 256

/* Solves (and trims) one job; a failure is kept in the job, for main to
 * report in the order of the rows. */
static void solve_job(struct job *j, const struct disk *d, const struct options *op,
                      struct disk_loads *scratch)
{
    struct err e;
    /* the trim needs the steady part only (K = 0); where no harmonics are
     * written, its last solve is the row's */
    int harmonics = j->f.K > 0;
    if (op->trim) {
        struct disk_flow f0 = j->f;
        f0.K = 0;
        if (disk_trim(d, &f0, j->T_req, harmonics ? scratch : &j->L, &e)) {
            snprintf(j->why, sizeof j->why,
                     "ct %.6g (%.6g N) cannot be trimmed at V %.4g m/s, alpha_disk %.4g deg: %.150s "
                     "(beyond the rotor's capability, or stalled)",
                     j->T_req / (j->f.rho_kgpm3 * M_PI * j->f.omega_radps * j->f.omega_radps *
                                 pow(d->R_m, 4)),
                     j->T_req, j->f.V_mps, j->f.alpha_disk_rad * 180 / M_PI, e.msg);
            j->failed = 1;
            return;
        }
        j->f.collective_rad = f0.collective_rad;
    }
    if ((harmonics || !op->trim) && disk_solve(d, &j->f, &j->L, &e)) {
        snprintf(j->why, sizeof j->why, "%.300s", e.msg);
        j->failed = 1;
        return;
    }
    j->mismatch = j->T_req > 0 ? j->L.thrust_N / j->T_req - 1 : 0;
    if (op->trim && fabs(j->L.thrust_N - j->T_req) > 1e-6 * fmax(j->T_req, 1)) {
        snprintf(j->why, sizeof j->why, "the trim ends at %.6g N, not the %.6g N asked",
                 j->L.thrust_N, j->T_req);
        j->failed = 1;
    }
}

static void solve_batch(struct job *jobs, int n, const struct disk *d, const struct options *op)
{
#pragma omp parallel
    {
        struct disk_loads scratch;
        int ok = disk_loads_alloc(&scratch, d->n, 0) == 0;
#pragma omp for schedule(dynamic)
        for (int i = 0; i < n; i++) {
            if (ok)
                solve_job(&jobs[i], d, op, &scratch);
            else
                jobs[i].failed = 1, snprintf(jobs[i].why, sizeof jobs[i].why, "out of memory");
        }
        disk_loads_free(&scratch);
    }
}

static void run_waypoints(const struct options *op, const struct opt_state *st,
                          const struct vehicle *v, const struct blade *b, const char *vfile,
                          const char *in)
{
    struct err e;
    struct rec_reader *r = rec_open_path(in, "waypoints/1", 0, &e);
    if (!r)
        err_die(EXIT_DATA, "%s", e.msg);
    int h[NCOL];
    for (int k = 0; k < NCOL; k++)
        if (rec_bind(r, incols[k].name, incols[k].unit, incols[k].type, REC_REQUIRED, &h[k], &e))
            err_die(EXIT_DATA, "%s", e.msg);
    struct rec_writer *w =
        rec_writer_new(stdout, "standard output", op->totals ? "totals/1" : "loads/1",
                       st->header_mode);
    rec_w_input_cols(w, r);
    int oc[NLOAD];
    const char **cols = op->totals ? total_cols : load_cols;
    int ncols = op->totals ? NTOTAL : NLOAD;
    for (int k = 0; k < ncols; k++)
        if ((oc[k] = rec_w_schema_col(w, cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, r, st->command);

    static struct rotor_setup rs;
    static struct job jobs[BATCH];
    int K = op->totals ? 0 : op->K; /* the totals need no harmonics */
    for (int i = 0; i < BATCH; i++)
        if (disk_loads_alloc(&jobs[i].L, b->n, K))
            err_die(EXIT_DATA, "out of memory");
    struct disk d = {v->blades, v->R_m, v->hub_radius_m, b->n, rs.stations, 1, 1};
    struct report rep = {0};
    int status = 1, have_setup = 0;
    while (status > 0) {
        /* read a batch, checking every row */
        int n = 0;
        while (n < BATCH && (status = rec_next(r, &e)) > 0) {
            long line = rec_line(r);
            const char *name = rec_str(r, h[C_ROTOR]);
            int ri = find_rotor(v, name);
            if (ri < 0)
                err_die(EXIT_DATA, "%s:%ld: rotor '%s' is not in %s", rec_filename(r), line, name,
                        vfile);
            double R = rec_num(r, h[C_R]), omega = rec_num(r, h[C_OMEGA]);
            double rho = rec_num(r, h[C_RHO]), cs = rec_num(r, h[C_C]), V = rec_num(r, h[C_V]);
            if (fabs(R - v->R_m) > 1e-9 * v->R_m || rec_int(r, h[C_BLADES]) != v->blades)
                err_die(EXIT_DATA,
                        "%s:%ld: rotor '%s' has R = %g m and %lld blades here, %g m and %d in "
                        "the vehicle file",
                        rec_filename(r), line, name, R, rec_int(r, h[C_BLADES]), v->R_m, v->blades);
            /* every column in the schema's range (lib/rec checks them as it
             * reads: V in [0, c), a collective of 1e300 deg refused), the tip
             * subsonic here */
            if (!(omega * v->R_m < cs))
                err_die(EXIT_DATA,
                        "%s:%ld: rotor '%s': column omega_radps = %g rad/s: the tip speed "
                        "omega R must be below c_mps = %g m/s",
                        rec_filename(r), line, name, omega, cs);
            double mu = viscosity_at(cs);
            if (!have_setup) {
                /* the polars, once: the Reynolds numbers from the first waypoint's air and
                 * Omega */
                rotor_setup(&rs, b, op, v, omega, rho, mu, cs, st->verbosity);
                have_setup = 1;
                if (rec_w_begin(w, &e))
                    err_die(EXIT_DATA, "%s", e.msg);
            }
            struct job *j = &jobs[n++];
            if (!(j->row = rec_row_save(r, j->row)))
                err_die(EXIT_DATA, "out of memory");
            j->line = line;
            j->wp = rec_int(r, h[C_WP]);
            j->rotor = v->rotor[ri].name;
            j->coll0 = rec_num(r, h[C_COLL]) * M_PI / 180 - b->twist75_rad;
            j->f = (struct disk_flow){omega, rho, mu, cs, V, rec_num(r, h[C_ALPHA]) * M_PI / 180,
                                      (int)rec_int(r, h[C_SPIN]), j->coll0, op->npsi, op->steady,
                                      K};
            j->T_req = rec_num(r, h[C_CT]) * rho * M_PI * omega * omega * pow(v->R_m, 4);
            j->failed = 0;
        }
        if (status < 0)
            err_die(EXIT_DATA, "%s", e.msg);
        solve_batch(jobs, n, &d, op);
        for (int i = 0; i < n; i++)
            if (jobs[i].failed)
                err_die(EXIT_DATA, "%s:%ld: wp %lld, rotor '%s': %s", rec_filename(r),
                        jobs[i].line, jobs[i].wp, jobs[i].rotor, jobs[i].why);
        for (int i = 0; i < n; i++) {
            struct job *j = &jobs[i];
            if (fabs(j->mismatch) > fabs(rep.worst_mismatch))
                rep.worst_mismatch = j->mismatch, rep.worst_line = j->line;
            double dth = j->f.collective_rad - j->coll0;
            rep.worst_dtheta = fabs(dth) > fabs(rep.worst_dtheta) ? dth : rep.worst_dtheta;
            rep.reverse += j->L.reverse, rep.unsolved += j->L.unsolved, rep.rows++;
            if (st->verbosity > 0 && op->trim)
                err_info("wp %lld %s: thrust %.1f N as asked; collective %.3f deg (trajopt's "
                         "%.3f deg), power %.2f kW",
                         j->wp, j->rotor, j->L.thrust_N,
                         (j->f.collective_rad + b->twist75_rad) * 180 / M_PI,
                         (j->coll0 + b->twist75_rad) * 180 / M_PI, j->L.power_W / 1e3);
            else if (st->verbosity > 0)
                err_info("wp %lld %s: thrust %.1f N, asked %.1f N (%+.2f %%), power %.2f kW",
                         j->wp, j->rotor, j->L.thrust_N, j->T_req, 100 * j->mismatch,
                         j->L.power_W / 1e3);
            write_row(w, j->row, oc, b, &j->L, op, j->f.collective_rad, j->f.omega_radps,
                      j->f.rho_kgpm3, v->R_m, j->f.V_mps, &e);
        }
    }
    if (!have_setup)
        err_die(EXIT_DATA, "%s: no waypoints", rec_filename(r));
    if (rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (st->verbosity >= 0) {
        if (op->trim)
            fprintf(stderr,
                    "bemt: %d rotor rows trimmed to trajopt's ct; the collective moved by up to "
                    "%+.3f deg from trajopt's estimate\n",
                    rep.rows, rep.worst_dtheta * 180 / M_PI);
        else
            fprintf(stderr,
                    "bemt: %d rotor rows at trajopt's collective (--no-trim); BEMT's thrust "
                    "against trajopt's ct: largest mismatch %+.2f %% (line %ld)\n",
                    rep.rows, 100 * rep.worst_mismatch, rep.worst_line);
        if (rep.reverse || rep.unsolved)
            err_warn("%d element evaluations in reverse flow and %d without a BEMT root were set "
                     "to zero load",
                     rep.reverse, rep.unsolved);
    }
    for (int i = 0; i < BATCH; i++) {
        disk_loads_free(&jobs[i].L);
        rec_row_free(jobs[i].row);
    }
    rotor_setup_free(&rs, b);
    rec_close(r);
}

/* ---- the rotor map ---- */

static const char *map_cols[] = {"u_mps",     "w_mps",       "ct",        "V_mps",
                                 "alpha_disk_deg", "rho_kgpm3", "c_mps",  "blades",
                                 "R_m",       "omega_radps", "thrust_N",  "power_W",
                                 "torque_Nm", "cp",          "collective_deg"};
#define NMAP (int)(sizeof map_cols / sizeof *map_cols)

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
    /* Default grid: u every 3 m/s to 10 % past the speed bound; w every 2
     * m/s to the body-z speed of the pitch limit at that speed (level flight
     * at |alpha_disk| <= pitch_max) and 2 m/s past it; ct every 0.001 from 0
     * to ct_max or just past it.  The spacing keeps the interpolation within
     * 0.3 % and 0.03 deg of direct BEMT along both manoeuvres
     * (tests/case/chain.sh). */
    if (!op->grid_set[0]) {
        double hi = 3 * ceil(1.1 * umax / 3);
        op->grid.u = (struct map_axis){0, hi, (int)lround(hi / 3) + 1};
    }
    if (!op->grid_set[1]) {
        double hi = 2 * ceil((1.1 * umax * sin(pmax * M_PI / 180) + 2) / 2);
        op->grid.w = (struct map_axis){-hi, hi, (int)lround(hi) + 1};
    }
    if (!op->grid_set[2]) {
        double hi = 1e-3 * ceil(v->ct_max / 1e-3 - 1e-9);
        op->grid.ct = (struct map_axis){0, hi, (int)lround(hi / 1e-3) + 1};
    }
    kv_free(kv);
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
    static struct rotor_setup rs;
    rotor_setup(&rs, b, op, v, omega, air.rho_kgpm3, mu, air.c_mps, st->verbosity);
    struct disk d = {v->blades, v->R_m, v->hub_radius_m, b->n, rs.stations, 1, 1};
    struct disk_flow f = {omega, air.rho_kgpm3, mu, air.c_mps, 0, 0, 1, 0, op->npsi, op->steady, 0};
    double kT = air.rho_kgpm3 * M_PI * omega * omega * pow(v->R_m, 4);
    size_t np = (size_t)g->u.n * g->w.n * g->ct.n;
    struct map_point *pts = malloc(sizeof *pts * np);
    if (!pts)
        err_die(EXIT_DATA, "out of memory");
    if (st->verbosity > 0)
        err_info("map: %d x %d x %d points: u %g..%g m/s, w %g..%g m/s, ct %g..%g; rho %.6g "
                 "kg/m3, c %.6g m/s, Omega %g rad/s",
                 g->u.n, g->w.n, g->ct.n, g->u.lo, g->u.hi, g->w.lo, g->w.hi, g->ct.lo, g->ct.hi,
                 air.rho_kgpm3, air.c_mps, omega);
    if (map_compute(&d, &f, kT, g, pts, &e))
        err_die(EXIT_DATA, "--map: %s", e.msg);
    /* Points whose trim ended on a jump of BEMT's thrust with the collective
     * (another branch of the inflow's solution, in axial descent or climb)
     * keep the nearer side: said, not hidden. */
    int off = 0;
    double worst = 0;
    size_t iworst = 0;
    for (size_t i = 0; i < np; i++) {
        double want = kT * map_value(&g->ct, (int)(i % g->ct.n));
        double miss = fabs(pts[i].thrust_N - want) / fmax(want, 1);
        if (miss > 1e-6) {
            off++;
            if (miss > worst)
                worst = miss, iworst = i;
        }
    }
    if (off && st->verbosity >= 0) {
        int iu = (int)(iworst / ((size_t)g->w.n * g->ct.n)), iw = (int)(iworst / g->ct.n % g->w.n);
        int ic = (int)(iworst % g->ct.n);
        err_warn("--map: %d of %zu points end off their thrust, where BEMT's thrust jumps with the "
                 "collective (another branch of the inflow); the worst %.3g %% at u = %g m/s, "
                 "w = %g m/s, ct %g (%.6g N for %.6g N): they keep the nearer side",
                 off, np, 100 * worst, map_value(&g->u, iu), map_value(&g->w, iw),
                 map_value(&g->ct, ic), pts[iworst].thrust_N, kT * map_value(&g->ct, ic));
    }

    struct rec_writer *w = rec_writer_new(stdout, "standard output", "rotormap/1",
                                          st->header_mode);
    int oc[NMAP];
    for (int k = 0; k < NMAP; k++)
        if ((oc[k] = rec_w_schema_col(w, map_cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, NULL, st->command);
    if (rec_w_begin(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    double kP = kT * omega * v->R_m;
    for (int iu = 0; iu < g->u.n; iu++)
        for (int iw = 0; iw < g->w.n; iw++)
            for (int ic = 0; ic < g->ct.n; ic++) {
                const struct map_point *p = &pts[((size_t)iu * g->w.n + iw) * g->ct.n + ic];
                double u = map_value(&g->u, iu), wv = map_value(&g->w, iw);
                double V = hypot(u, wv);
                double val[NMAP] = {u,
                                    wv,
                                    map_value(&g->ct, ic),
                                    V,
                                    V > 0 ? atan2(wv, u) * 180 / M_PI : 0,
                                    air.rho_kgpm3,
                                    air.c_mps,
                                    0,
                                    v->R_m,
                                    omega,
                                    p->thrust_N,
                                    p->power_W,
                                    p->torque_Nm,
                                    p->power_W / kP,
                                    (p->collective_rad + b->twist75_rad) * 180 / M_PI};
                for (int k = 0; k < NMAP; k++)
                    if (k == 7)
                        rec_w_int(w, oc[k], v->blades);
                    else
                        rec_w_num(w, oc[k], val[k]);
                if (rec_w_row(w, &e))
                    err_die(EXIT_DATA, "%s", e.msg);
            }
    if (rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    free(pts);
    rotor_setup_free(&rs, b);
}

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
                opt_usage_error(&st, "--%s: %s", specs[6 + gi].lng, e.msg);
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
    static struct vehicle v;
    if (vehicle_load(argv[optind], &v, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (!v.blade_file[0])
        err_die(EXIT_DATA, "%s: no blade_file: bemt needs the blade's geometry", argv[optind]);
    static struct blade b;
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
