/* hanson: tonal noise of every rotor on a noise sphere moving with the
 * vehicle, by Hanson's frequency-domain formulation at angle of attack;
 * reads loads/1, writes sphere/1. */
#include "err.h"
#include "frame.h"
#include "geometry.h"
#include "bessel.h"
#include "kernel.h"
#include "loads.h"
#include "num.h"
#include "observers.h"
#include "opt.h"
#include "progress.h"
#include "rec.h"
#include "shape.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OPT_RADIUS = 256,
    OPT_GRID,
    OPT_PER_ROTOR,
    OPT_OBSERVERS,
    OPT_PARTS,
    OPT_TSHAPE,
    OPT_LSHAPE
};

static const struct opt_spec specs[] = {
    {"harmonics", 'H', "LIST", "harmonics m of the blade-passing frequency (default 1-10)"},
    {"radius", OPT_RADIUS, "M", "sphere radius in metres (default 24 R of the largest rotor)"},
    {"grid", OPT_GRID, "DEG", "latitude and longitude step of the sphere (default 5)"},
    {"per-rotor", OPT_PER_ROTOR, NULL,
     "one source per rotor, with its complex amplitude, instead of all"},
    {"observers", OPT_OBSERVERS, "FILE",
     "observers at x_m, y_m, z_m (heading frame, from the centre of "
     "gravity, moving with the vehicle) instead of the sphere"},
    {"parts", OPT_PARTS, NULL,
     "add the thickness and loading levels (spl_thickness_dB, spl_loading_dB)"},
    {"thickness-shape", OPT_TSHAPE, "SHAPE",
     "chordwise thickness: parabolic (default), naca, or a "
     "table FILE of x_c, f"},
    {"loading-shape", OPT_LSHAPE, "SHAPE",
     "chordwise loading: uniform (default), flatplate, or a "
     "table FILE of x_c, f"},
    {0, 0, 0, 0},
};

/* Bounded work: a waypoint estimated above this many kernel terms
 * (hanson_work: directions x harmonics x rotor stations, weighted by the
 * load harmonics and the Bessel orders) is refused before it starts.  The
 * largest run of tests/ and bench/, bench/hanson.sh (2664 directions, m =
 * 1..10, 4 rotors of 40 stations, K = 17), is 2.4e8 terms, 1.5 s on one
 * core; the limit, 20 times that, allows about 30 s a waypoint on one core
 * (a 1 degree sphere at m = 1..10 is above it, at m = 1..3 below). */
#define HANSON_WORK_LIMIT 5e9

static const struct opt_prog prog = {
    "hanson",
    "[options] [LOADS]",
    "Tonal rotor noise on a noise sphere by Hanson's formulation; loads/1 in, sphere/1 out.",
    specs,
    1, "kernel terms", HANSON_WORK_LIMIT,
};

#define MAX_M 200
static const char *out_cols[] = {"wp",
                                 "t_s",
                                 "x_m",
                                 "y_m",
                                 "z_m",
                                 "heading_deg",
                                 "pitch_deg",
                                 "gamma_deg",
                                 "V_mps",
                                 "radius_m",
                                 "source",
                                 "m",
                                 "f_Hz",
                                 "lat_deg",
                                 "lon_deg",
                                 "p_rms_Pa",
                                 "spl_dB",
                                 "p_re_Pa",
                                 "p_im_Pa",
                                 "spl_thickness_dB",
                                 "spl_loading_dB"};
enum { OC_PRE = 17, OC_PIM, OC_SPLV, OC_SPLL, NOUT };

struct options {
    long long m[MAX_M];
    int nm, per_rotor, parts;
    double radius, grid_deg;
    struct observers fixed;    /* --observers; n = 0 for the sphere */
    const char *shape_spec[2]; /* --thickness-shape, --loading-shape */
};

static const char *fname;

/* The level of an rms pressure; -inf for 0 (on the axis of a steady rotor),
 * as sphere/1 says. */
static double spl(double prms)
{
    return prms > 0 ? 20 * log10(prms / 20e-6) : -INFINITY;
}

/* One sphere/1 row at observer q; P (the complex amplitude) only for a single
 * rotor, pv and pl (the parts' rms pressures) only with --parts. */
static void put_row(struct rec_writer *w, const int *oc, const struct waypoint *wp,
                    const struct observers *ob, int q, const char *source, int m, double f,
                    double prms, const double complex *P, const double *pv, const double *pl)
{
    struct err e;
    double v[NOUT] = {0,
                      wp->t,
                      wp->x,
                      wp->y,
                      wp->z,
                      wp->heading,
                      wp->pitch,
                      wp->gamma,
                      wp->V,
                      ob->radius_m[q],
                      0,
                      0,
                      f,
                      ob->lat_deg[q],
                      ob->lon_deg[q],
                      prms,
                      spl(prms),
                      P ? creal(*P) : 0,
                      P ? cimag(*P) : 0,
                      pv ? spl(*pv) : 0,
                      pl ? spl(*pl) : 0};
    for (int c = 0; c < NOUT; c++) {
        if (oc[c] < 0 || (!P && (c == OC_PRE || c == OC_PIM)) || (!pv && c >= OC_SPLV)) continue;
        if (c == 0)
            rec_w_int(w, oc[c], wp->wp);
        else if (c == 10)
            rec_w_str(w, oc[c], source);
        else if (c == 11)
            rec_w_int(w, oc[c], m);
        else
            rec_w_num(w, oc[c], v[c]);
    }
    if (rec_w_row(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
}

/* Refuses (exit 1) a waypoint whose work is above the limit, before any of
 * it is done (the sphere's grid is not made yet). */
static void check_work(const struct opt_state *st, const struct waypoint *wp,
                       const struct options *op, const int *mlist)
{
    int ndir = op->fixed.n ? op->fixed.n : observers_sphere_count(op->grid_deg), nst = 0;
    double est = 0;
    for (int i = 0; i < wp->nrot; i++) {
        const struct rotor_block *b = &wp->rot[i];
        est += hanson_work(b->B, b->K, b->n, op->nm, mlist);
        nst += b->n;
    }
    char grid[48] = "", what[256];
    if (!op->fixed.n) snprintf(grid, sizeof grid, " (--grid %g)", op->grid_deg);
    snprintf(what, sizeof what,
             "%s:%ld: waypoint %lld: %d %s%s x %d harmonics x %d stations of %d rotors", fname,
             wp->line, wp->wp, ndir, op->fixed.n ? "observers" : "directions", grid, op->nm, nst,
             wp->nrot);
    opt_check_work(st, est * ndir, what);
}

/* Writes the sphere (or observers) of one waypoint; returns the number of
 * directions.  pg draws the bar over the directions (-v on a terminal). */
static int write_waypoint(struct rec_writer *w, const int *oc, const struct waypoint *wp,
                          const struct options *op, const struct opt_state *ost,
                          struct progress *pg)
{
    size_t nst = 0;
    for (int i = 0; i < wp->nrot; i++)
        nst += wp->rot[i].n;
    struct hanson_station *stations = err_xrealloc(NULL, sizeof *stations * (nst ? nst : 1));
    const struct hanson_station *st[MAX_ROTORS];
    double Rmax = 0;
    for (int i = 0; i < wp->nrot; i++) {
        const struct rotor_block *b = &wp->rot[i];
        Rmax = fmax(Rmax, b->R);
        for (int mi = 0; mi < op->nm; mi++)
            if (op->m[mi] * b->B + b->K >= 4096)
                err_die(EXIT_DATA,
                        "%s:%ld: rotor '%s': harmonic %lld of %d blades with K = %d: "
                        "m B + K must stay below 4096",
                        fname, b->line, b->name, op->m[mi], b->B, b->K);
        struct hanson_station *sti = stations;
        for (int j = 0; j < i; j++)
            sti += wp->rot[j].n;
        st[i] = sti;
        for (int s = 0; s < b->n; s++) {
            for (int k = 1; k <= b->K; k++)
                if (!b->have[s * LOADS_NK + k])
                    err_die(EXIT_DATA,
                            "%s: waypoint %lld, rotor '%s', station %d lacks harmonic "
                            "%d (K = %d)",
                            fname, wp->wp, b->name, s, k, b->K);
            sti[s] = (struct hanson_station){b->r[s] / b->R,
                                             b->dr[s] / b->R,
                                             b->chord[s] / (2 * b->R),
                                             b->tc[s],
                                             b->fx + s * LOADS_NK,
                                             b->fphi + s * LOADS_NK};
        }
    }
    int mlist[MAX_M];
    for (int mi = 0; mi < op->nm; mi++)
        mlist[mi] = (int)op->m[mi];
    check_work(ost, wp, op, mlist);
    struct observers grid = {0};
    const struct observers *ob = &op->fixed;
    if (!ob->n) {
        observers_sphere(op->radius > 0 ? op->radius : 24 * Rmax, op->grid_deg, &grid);
        ob = &grid;
    }
    struct flight_state fs = {wp->pitch * M_PI / 180, wp->gamma * M_PI / 180, wp->V, wp->c};
    const int nm = op->nm, ndir = ob->n, nr = wp->nrot;
    /* non-default chordwise shapes, tabulated up to the largest |kx| of this
     * waypoint: 2 B_D ((m B + K) / z + m B M_T / (1 - M)) */
    struct hanson_shape shape_tab[2];
    const struct hanson_shape *shapes[2] = {NULL, NULL};
    for (int j = 0; j < 2; j++) {
        const char *spec = op->shape_spec[j];
        if (!spec || !strcmp(spec, j ? "uniform" : "parabolic")) continue;
        double kmax = 1, M = wp->V / wp->c;
        for (int i = 0; i < nr; i++) {
            const struct rotor_block *b = &wp->rot[i];
            double MT = b->omega * b->R / wp->c;
            for (int s = 0; s < b->n; s++)
                for (int mi = 0; mi < nm; mi++) {
                    double mB = (double)mlist[mi] * b->B;
                    kmax = fmax(kmax, b->chord[s] / b->R *
                                          ((mB + b->K) * b->R / b->r[s] + mB * MT / (1 - M)));
                }
        }
        struct err e;
        if (shape_build(&shape_tab[j], spec, j ? 'L' : 'V', 1.05 * kmax, &e))
            err_die(EXIT_DATA, "%s", e.msg);
        shapes[j] = &shape_tab[j];
    }
    /* the thickness and loading amplitudes of every harmonic, direction and
     * rotor, in parallel over the directions, then written in order */
    size_t ncell = (size_t)ndir * nr * nm;
    double complex *PV = err_xrealloc(NULL, sizeof(double complex) * ncell);
    double complex *PL = err_xrealloc(NULL, sizeof(double complex) * ncell);
    vec3 hubs[MAX_ROTORS]; /* in the heading frame: once a waypoint */
    for (int i = 0; i < nr; i++)
        hubs[i] = hub_in_heading(fs.pitch_rad, wp->rot[i].hx, wp->rot[i].hy, wp->rot[i].hz);
    int bad = 0;
    long ndone = 0;
    char label[64];
    snprintf(label, sizeof label, "waypoint %lld", wp->wp);
#pragma omp parallel for schedule(dynamic, 16) reduction(| : bad)
    for (int q = 0; q < ndir; q++) {
        for (int i = 0; i < nr; i++) {
            const struct rotor_block *b = &wp->rot[i];
            struct hanson_observer o;
            double ca;
            if (observe(&fs, hubs[i], b->spin, ob->mic[q], &o, &ca)) {
                bad = 1;
                continue;
            }
            struct hanson_rotor hr = {.B = b->B,
                                      .R_m = b->R,
                                      .omega_radps = b->omega,
                                      .c0_mps = wp->c,
                                      .rho0_kgpm3 = wp->rho,
                                      .M = wp->V / wp->c,
                                      .cos_alpha = ca,
                                      .K = b->K,
                                      .conj_loads = b->spin < 0,
                                      .n = b->n,
                                      .st = st[i],
                                      .thickness = shapes[0],
                                      .loading = shapes[1]};
            double complex CL[MAX_M], CV[MAX_M];
            hanson_harmonics(&hr, &o, nm, mlist, CL, CV);
            for (int mi = 0; mi < nm; mi++) {
                size_t c = ((size_t)mi * ndir + q) * nr + i;
                PV[c] = sqrt(2) * CV[mi], PL[c] = sqrt(2) * CL[mi];
            }
        }
        if (pg->bar) {
            long d;
#pragma omp atomic capture
            d = ++ndone;
#pragma omp critical(hanson_progress)
            progress_bar(pg, label, d, ndir, "directions");
        }
    }
    progress_bar(pg, label, ndir, ndir, "directions");
    if (bad)
        err_die(EXIT_DATA,
                "%s: waypoint %lld: an observer on a hub (give a larger --radius, "
                "or move the observer)",
                fname, wp->wp);
    for (int mi = 0; mi < nm; mi++) {
        int m = mlist[mi];
        for (int q = 0; q < ndir; q++) {
            double sum2 = 0, sumv = 0, suml = 0;
            for (int i = 0; i < nr; i++) {
                const struct rotor_block *b = &wp->rot[i];
                size_t c = ((size_t)mi * ndir + q) * nr + i;
                double complex Pi = PV[c] + PL[c];
                double prms = cabs(Pi), pv = cabs(PV[c]), pl = cabs(PL[c]);
                sum2 += prms * prms, sumv += pv * pv, suml += pl * pl;
                if (op->per_rotor)
                    put_row(w, oc, wp, ob, q, b->name, m, m * b->B * b->omega / (2 * M_PI), prms,
                            &Pi, op->parts ? &pv : NULL, op->parts ? &pl : NULL);
            }
            /* all: incoherent, each part too; the harmonic's frequency of the
             * first rotor (all rotors share Omega and B in the seed's vehicle) */
            double pv = sqrt(sumv), pl = sqrt(suml);
            if (!op->per_rotor)
                put_row(w, oc, wp, ob, q, "all", m,
                        m * wp->rot[0].B * wp->rot[0].omega / (2 * M_PI), sqrt(sum2), NULL,
                        op->parts ? &pv : NULL, op->parts ? &pl : NULL);
        }
    }
    free(PV), free(PL);
    free(stations);
    observers_free(&grid);
    for (int j = 0; j < 2; j++)
        if (shapes[j]) shape_free(&shape_tab[j]);
    return ndir;
}

/* -v: one line per waypoint (on a terminal too, after its bar): its work, the
 * waypoints so far and, when the input is a file, the time left from the
 * share of its lines read.  line is the first line not yet used (the next
 * waypoint's first row, or past the end). */
static void report_waypoint(const struct waypoint *wp, int ndir, double wp_t0, int nwp, long line,
                            long line0, long lines, const struct progress *pg)
{
    if (!err_is_verbose()) return;
    double now = progress_clock(), f = -1;
    if (lines > line0) f = fmin(1, (double)(line - line0) / (double)(lines - line0));
    char left[64], share[32] = "";
    progress_left(now - pg->t0_s, f, left, sizeof left);
    if (f >= 0) snprintf(share, sizeof share, ", %.0f %% of the input", 100 * f);
    err_info("waypoint %lld (t = %g s): %d rotors, %d directions, %.2f s; %d waypoint%s done%s, "
             "%.1f s in all, %s%s",
             wp->wp, wp->t, wp->nrot, ndir, now - wp_t0, nwp, nwp == 1 ? "" : "s", share,
             now - pg->t0_s, left, f < 0 ? " (the input is not a file)" : "");
}

int main(int argc, char **argv)
{
    struct opt_state st;
    static struct options op;
    op.grid_deg = 5;
    opt_init(&st, &prog, argc, argv);
    bessel_init();
    const char *arg, *observers_path = NULL;
    int c;
    while ((c = opt_next(&st, &arg)) != -1) {
        switch (c) {
        case 'H':
            op.nm = num_parse_int_list(arg, op.m, MAX_M);
            if (op.nm <= 0)
                opt_usage_error(&st, "-H: '%s' is not a list of harmonics (1-10, 1,3,5)", arg);
            for (int i = 0; i < op.nm; i++)
                if (op.m[i] < 1 || op.m[i] > MAX_M)
                    opt_usage_error(&st, "-H: harmonic %lld is not in 1..%d", op.m[i], MAX_M);
            /* a harmonic listed twice would write every direction twice */
            for (int i = 0; i < op.nm; i++)
                for (int j = 0; j < i; j++)
                    if (op.m[i] == op.m[j])
                        opt_usage_error(&st, "-H: harmonic %lld is listed twice", op.m[i]);
            break;
        case OPT_RADIUS:
            op.radius = opt_double(&st, "--radius", arg, 1e-3, 1e6);
            break;
        case OPT_GRID:
            op.grid_deg = opt_double(&st, "--grid", arg, 0.1, 90);
            /* the grid must close: the poles and 360 degrees of longitude */
            if (fabs(180 / op.grid_deg - round(180 / op.grid_deg)) > 1e-9)
                opt_usage_error(&st, "--grid %s: the step must divide 180 degrees", arg);
            break;
        case OPT_PER_ROTOR:
            op.per_rotor = 1;
            break;
        case OPT_OBSERVERS:
            observers_path = arg;
            break;
        case OPT_PARTS:
            op.parts = 1;
            break;
        case OPT_TSHAPE:
            op.shape_spec[0] = arg;
            break;
        case OPT_LSHAPE:
            op.shape_spec[1] = arg;
            break;
        }
    }
    if (!op.nm) {
        op.nm = 10;
        for (int i = 0; i < 10; i++)
            op.m[i] = i + 1;
    }
    if (argc - optind > 1) opt_usage_error(&st, "at most one loads stream");
    struct err e;
    if (observers_path && observers_read(observers_path, &op.fixed, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    const char *in = optind < argc ? argv[optind] : "-";
    struct rec_reader *r = rec_open_path(in, "loads/1", 0, &e);
    if (!r) err_die(EXIT_DATA, "%s", e.msg);
    fname = rec_filename(r);
    struct loads_reader *ld = loads_open(r, &e);
    if (!ld) err_die(EXIT_DATA, "%s", e.msg);
    struct rec_writer *w = rec_writer_new(stdout, "standard output", "sphere/1", st.header_mode);
    int oc[NOUT];
    for (int k = 0; k < NOUT; k++) {
        oc[k] = -1;
        if ((k == OC_PRE || k == OC_PIM) && !op.per_rotor) continue;
        if (k >= OC_SPLV && !op.parts) continue;
        if ((oc[k] = rec_w_schema_col(w, out_cols[k], &e)) < 0) err_die(EXIT_DATA, "%s", e.msg);
    }
    rec_w_history(w, r, st.command);
    if (rec_w_begin(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    const struct waypoint *wp;
    int status, nwp = 0;
    struct progress pg;
    progress_init(&pg);
    long lines = err_is_verbose() ? progress_input_lines(in) : -1, line0 = 0;
    double wp_t0 = pg.t0_s;
    while ((status = loads_next(ld, &wp, &e)) > 0) {
        if (!line0) line0 = wp->line;
        int ndir = write_waypoint(w, oc, wp, &op, &st, &pg);
        long next = loads_next_line(ld);
        report_waypoint(wp, ndir, wp_t0, ++nwp, next ? next : lines, line0, lines, &pg);
        wp_t0 = progress_clock();
    }
    if (status < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (!nwp) err_die(EXIT_DATA, "%s: no loads", fname);
    if (rec_w_end(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    loads_close(ld);
    rec_close(r);
    observers_free(&op.fixed);
    opt_finish();
    opt_free(&st);
    return 0;
}
