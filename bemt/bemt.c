/* bemt: the blade loads of every rotor at every waypoint by blade element
 * momentum theory; reads waypoints/1, writes loads/1 (or totals/1). */
#include "airtab.h"
#include "atmos.h"
#include "blade.h"
#include "disk.h"
#include "err.h"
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

enum { OPT_STEADY = 256, OPT_TOTALS, OPT_TRIM, OPT_AZ, OPT_POLARS, OPT_CACHE, OPT_XFOIL };

static const struct opt_spec specs[] = {
    {"harmonics", 'K', "K", "load harmonics k = 1..K in inclined flow (default 2)"},
    {"steady", OPT_STEADY, NULL, "the seed's uniform inflow: edgewise flow ignored, k = 0 only"},
    {"totals", OPT_TOTALS, NULL, "one row per waypoint and rotor with the totals (totals/1)"},
    {"trim", OPT_TRIM, NULL, "adjust the collective until BEMT's thrust is the requested ct"},
    {"stations", 'n', "N", "blade stations, equal strips from hub to tip (default 40)"},
    {"azimuths", OPT_AZ, "N", "azimuths around the disk in inclined flow (default 36)"},
    {"polars", OPT_POLARS, "PATH", "a polar/1 table for every section, or a folder of <airfoil>.csv: no XFOIL"},
    {"cache", OPT_CACHE, "DIR", "XFOIL polar cache (default ~/.cache/vtolnoise/polars)"},
    {"jobs", 'j', "N", "XFOIL processes at once (default: the cores)"},
    {"xfoil", OPT_XFOIL, "EXE", "the XFOIL program (default xfoil)"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "bemt", "[options] VEHICLE [WAYPOINTS]",
    "Blade loads of every rotor at every waypoint by BEMT; waypoints/1 in, loads/1 out.", specs, 1,
};

struct options {
    int K, steady, totals, trim, nst, npsi, jobs;
    const char *polars, *cache, *xfoil;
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
                                .timeout_s = 10, .keep_going = 1};
        int runs = 0, nfailed = 0;
        if (xfoil_run(&xo, jobs, nj, &runs, &e))
            err_die(EXIT_DATA, "%s", e.msg);
        for (int k = 0; k < b->nshape; k++) {
            struct polar_set *s = &sets[k];
            snprintf(s->name, sizeof s->name, "%s", b->shape[k].name);
            s->p = calloc(first[k + 1] - first[k] + 1, sizeof *s->p);
            for (int q = first[k]; q < first[k + 1]; q++) {
                if (jobs[q].failed) {
                    nfailed++;
                    if (verbose > 0)
                        err_warn("%s", jobs[q].why);
                    continue;
                }
                s->p[s->n++] = jobs[q].polar;
            }
        }
        if (verbose >= 0 && runs)
            err_warn("XFOIL ran %d times for %d polars (%d airfoils)", runs, nj, b->nshape);
        if (nfailed && verbose >= 0)
            err_warn("XFOIL failed for %d of %d polars (-v names them); those Reynolds numbers "
                     "take their neighbours', a shape without any takes the nearest shape's",
                     nfailed, nj);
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

static void write_row(struct rec_writer *w, struct rec_reader *r, const int *oc,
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
        rec_w_copy_input(w, r);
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
            rec_w_copy_input(w, r);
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

int main(int argc, char **argv)
{
    struct opt_state st;
    struct options op = {.K = 2, .nst = 40, .npsi = 36};
    opt_init(&st, &prog, argc, argv);
    const char *arg;
    int c;
    while ((c = opt_next(&st, &arg)) != -1) {
        switch (c) {
        case 'K': op.K = (int)opt_int(&st, "--harmonics", arg, 0, 32); break;
        case OPT_STEADY: op.steady = 1; break;
        case OPT_TOTALS: op.totals = 1; break;
        case OPT_TRIM: op.trim = 1; break;
        case 'n': op.nst = (int)opt_int(&st, "--stations", arg, 2, BLADE_MAX_STATIONS); break;
        case OPT_AZ: op.npsi = (int)opt_int(&st, "--azimuths", arg, 4, 720); break;
        case OPT_POLARS: op.polars = arg; break;
        case OPT_CACHE: op.cache = arg; break;
        case 'j': op.jobs = (int)opt_int(&st, "--jobs", arg, 1, 256); break;
        case OPT_XFOIL: op.xfoil = arg; break;
        }
    }
    if (argc - optind < 1 || argc - optind > 2)
        opt_usage_error(&st, "need a vehicle file and at most one waypoints stream");
    if (2 * op.K >= op.npsi)
        opt_usage_error(&st, "%d harmonics need more than %d azimuths", op.K, 2 * op.K);
    if (op.steady)
        op.K = 0;
    struct err e;
    static struct vehicle v;
    if (vehicle_load(argv[optind], &v, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (!v.blade_file[0])
        err_die(EXIT_DATA, "%s: no blade_file: bemt needs the blade's geometry", argv[optind]);
    static struct blade b;
    if (blade_load(v.blade_file, v.blade_scale, v.R_m, v.hub_radius_m, op.nst, &b, &e))
        err_die(EXIT_DATA, "%s", e.msg);

    const char *in = optind + 1 < argc ? argv[optind + 1] : "-";
    struct rec_reader *r = rec_open_path(in, "waypoints/1", 0, &e);
    if (!r)
        err_die(EXIT_DATA, "%s", e.msg);
    int h[NCOL];
    for (int k = 0; k < NCOL; k++)
        if (rec_bind(r, incols[k].name, incols[k].unit, incols[k].type, REC_REQUIRED, &h[k], &e))
            err_die(EXIT_DATA, "%s", e.msg);
    struct rec_writer *w =
        rec_writer_new(stdout, "standard output", op.totals ? "totals/1" : "loads/1",
                       st.header_mode);
    rec_w_input_cols(w, r);
    int oc[NLOAD];
    const char **cols = op.totals ? total_cols : load_cols;
    int ncols = op.totals ? NTOTAL : NLOAD;
    for (int k = 0; k < ncols; k++)
        if ((oc[k] = rec_w_schema_col(w, cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, r, st.command);

    struct polar_set *sets = NULL;
    static struct airtab tabs[BLADE_MAX_SHAPES];
    struct station stations[BLADE_MAX_STATIONS];
    struct disk_loads L;
    if (disk_loads_alloc(&L, b.n, op.K))
        err_die(EXIT_DATA, "out of memory");
    struct report rep = {0};
    int status;
    while ((status = rec_next(r, &e)) > 0) {
        long line = rec_line(r);
        const char *name = rec_str(r, h[C_ROTOR]);
        int ri = find_rotor(&v, name);
        if (ri < 0)
            err_die(EXIT_DATA, "%s:%ld: rotor '%s' is not in %s", rec_filename(r), line, name,
                    argv[optind]);
        double R = rec_num(r, h[C_R]), omega = rec_num(r, h[C_OMEGA]), rho = rec_num(r, h[C_RHO]);
        double cs = rec_num(r, h[C_C]), V = rec_num(r, h[C_V]);
        if (fabs(R - v.R_m) > 1e-9 * v.R_m || rec_int(r, h[C_BLADES]) != v.blades)
            err_die(EXIT_DATA, "%s:%ld: rotor '%s' has R = %g m and %lld blades here, %g m and %d in "
                               "the vehicle file",
                    rec_filename(r), line, name, R, rec_int(r, h[C_BLADES]), v.R_m, v.blades);
        if (!(omega > 0) || !(rho > 0) || !(cs > 0) || !isfinite(V) ||
            !isfinite(rec_num(r, h[C_ALPHA])) || !isfinite(rec_num(r, h[C_COLL])) ||
            !(rec_num(r, h[C_CT]) >= 0))
            err_die(EXIT_DATA, "%s:%ld: rotor '%s': omega, rho and c must be positive, ct >= 0, "
                               "and V, alpha_disk and collective numbers",
                    rec_filename(r), line, name);
        double mu = viscosity_at(cs);
        if (!sets) {
            /* the polars, once: the Reynolds numbers from the first waypoint's air and Omega */
            sets = make_polars(&b, &op, v.R_m, omega, rho, mu, cs, st.verbosity);
            for (int k = 0; k < b.nshape; k++)
                if (airtab_make(&sets[k], 0, &tabs[k], &e))
                    err_die(EXIT_DATA, "%s", e.msg);
            for (int s = 0; s < b.n; s++)
                stations[s] = (struct station){b.st[s].r_m, b.st[s].dr_m, b.st[s].chord_m,
                                               b.st[s].twist_rad, b.st[s].tc, airtab_eval,
                                               &tabs[b.st[s].shape]};
            if (rec_w_begin(w, &e))
                err_die(EXIT_DATA, "%s", e.msg);
        }
        struct disk d = {v.blades, v.R_m, v.hub_radius_m, b.n, stations, 1, 1};
        double coll0 = rec_num(r, h[C_COLL]) * M_PI / 180 - b.twist75_rad;
        struct disk_flow f = {omega, rho, mu, cs, V, rec_num(r, h[C_ALPHA]) * M_PI / 180,
                              (int)rec_int(r, h[C_SPIN]), coll0, op.npsi, op.steady, op.K};
        double T_req = rec_num(r, h[C_CT]) * rho * M_PI * omega * omega * pow(v.R_m, 4);
        if (disk_solve(&d, &f, &L, &e))
            err_die(EXIT_DATA, "%s:%ld: rotor '%s': %s", rec_filename(r), line, name, e.msg);
        double mismatch = T_req > 0 ? L.thrust_N / T_req - 1 : 0;
        if (fabs(mismatch) > fabs(rep.worst_mismatch))
            rep.worst_mismatch = mismatch, rep.worst_line = line;
        if (op.trim && disk_trim(&d, &f, T_req, &L, &e))
            err_die(EXIT_DATA, "%s:%ld: rotor '%s': --trim: %s", rec_filename(r), line, name, e.msg);
        rep.worst_dtheta = fmax(rep.worst_dtheta, fabs(f.collective_rad - coll0));
        rep.reverse += L.reverse, rep.unsolved += L.unsolved, rep.rows++;
        if (st.verbosity > 0)
            err_info("wp %lld %s: thrust %.1f N, asked %.1f N (%+.2f %%), power %.2f kW%s",
                     rec_int(r, h[C_WP]), name, L.thrust_N, T_req, 100 * mismatch,
                     L.power_W / 1e3, op.trim ? " (trimmed)" : "");
        write_row(w, r, oc, &b, &L, &op, f.collective_rad, omega, rho, v.R_m, V, &e);
    }
    if (status < 0)
        err_die(EXIT_DATA, "%s", e.msg);
    if (!sets)
        err_die(EXIT_DATA, "%s: no waypoints", rec_filename(r));
    if (rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (st.verbosity >= 0) {
        fprintf(stderr, "bemt: %d rotor rows; BEMT thrust against trajopt's ct: largest "
                        "mismatch %+.2f %% (line %ld) before%s",
                rep.rows, 100 * rep.worst_mismatch, rep.worst_line,
                op.trim ? "" : " (--trim matches them)");
        if (op.trim)
            fprintf(stderr, " trimming; collective moved by up to %.3f deg",
                    rep.worst_dtheta * 180 / M_PI);
        fprintf(stderr, "\n");
        if (rep.reverse || rep.unsolved)
            err_warn("%d element evaluations in reverse flow and %d without a BEMT root were set "
                     "to zero load",
                     rep.reverse, rep.unsolved);
    }
    for (int k = 0; k < b.nshape; k++) {
        airtab_free(&tabs[k]);
        polar_set_free(&sets[k]);
    }
    free(sets);
    disk_loads_free(&L);
    rec_close(r);
    blade_free(&b);
    opt_finish();
    opt_free(&st);
    return 0;
}
