/* hanson: tonal noise of every rotor on a noise sphere moving with the
 * vehicle, by Hanson's frequency-domain formulation at angle of attack;
 * reads loads/1, writes sphere/1.  main reads the loads a waypoint at a
 * time (loads.c), takes its observers (observers.c), computes their
 * amplitudes (waypoint.c) and writes its rows (output.c). */
#include "bessel.h"
#include "err.h"
#include "loads.h"
#include "num.h"
#include "observers.h"
#include "opt.h"
#include "output.h"
#include "progress.h"
#include "rec.h"
#include "waypoint.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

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
    1,
    "kernel terms",
    HANSON_WORK_LIMIT,
};

struct options {
    int m[HANSON_MAX_M];
    int nm, per_rotor, parts;
    double radius, grid_deg;
    const char *observers;     /* --observers FILE, or NULL for the sphere */
    const char *shape_spec[2]; /* --thickness-shape, --loading-shape */
};

/* -H LIST: harmonics 1..HANSON_MAX_M, none twice (it would write every
 * direction twice). */
static void parse_harmonics(const struct opt_state *st, const char *arg, struct options *op)
{
    long long m[HANSON_MAX_M];
    op->nm = num_parse_int_list(arg, m, HANSON_MAX_M);
    if (op->nm <= 0) opt_usage_error(st, "-H: '%s' is not a list of harmonics (1-10, 1,3,5)", arg);
    for (int i = 0; i < op->nm; i++)
        if (m[i] < 1 || m[i] > HANSON_MAX_M)
            opt_usage_error(st, "-H: harmonic %lld is not in 1..%d", m[i], HANSON_MAX_M);
    for (int i = 0; i < op->nm; i++)
        for (int j = 0; j < i; j++)
            if (m[i] == m[j]) opt_usage_error(st, "-H: harmonic %lld is listed twice", m[i]);
    for (int i = 0; i < op->nm; i++)
        op->m[i] = (int)m[i];
}

static void parse_options(int argc, char **argv, struct opt_state *st, struct options *op)
{
    *op = (struct options){.grid_deg = 5};
    opt_init(st, &prog, argc, argv);
    const char *arg;
    int c;
    while ((c = opt_next(st, &arg)) != -1) {
        switch (c) {
        case 'H': parse_harmonics(st, arg, op); break;
        case OPT_RADIUS: op->radius = opt_double(st, "--radius", arg, 1e-3, 1e6); break;
        case OPT_GRID:
            op->grid_deg = opt_double(st, "--grid", arg, 0.1, 90);
            /* the grid must close: the poles and 360 degrees of longitude */
            if (fabs(180 / op->grid_deg - round(180 / op->grid_deg)) > 1e-9)
                opt_usage_error(st, "--grid %s: the step must divide 180 degrees", arg);
            break;
        case OPT_PER_ROTOR: op->per_rotor = 1; break;
        case OPT_OBSERVERS: op->observers = arg; break;
        case OPT_PARTS: op->parts = 1; break;
        case OPT_TSHAPE: op->shape_spec[0] = arg; break;
        case OPT_LSHAPE: op->shape_spec[1] = arg; break;
        }
    }
    if (!op->nm) {
        op->nm = 10;
        for (int i = 0; i < 10; i++)
            op->m[i] = i + 1;
    }
    if (argc - optind > 1) opt_usage_error(st, "at most one loads stream");
}

/* What every waypoint is done with. */
struct run {
    const struct opt_state *st;
    const struct options *op;
    const struct observers *fixed; /* --observers; n = 0 for the sphere */
    struct output *out;
    struct progress *pg;
};

/* Refuses (exit 1) a waypoint whose work is above the limit, before any of
 * it is done (the sphere's grid is not made yet). */
static void check_work(const struct run *run, const struct waypoint *wp)
{
    const struct options *op = run->op;
    int nfixed = run->fixed->n, nst = 0;
    int ndir = nfixed ? nfixed : observers_sphere_count(op->grid_deg);
    for (int i = 0; i < wp->nrot; i++)
        nst += wp->rot[i].n;
    char grid[48] = "", what[256];
    if (!nfixed) snprintf(grid, sizeof grid, " (--grid %g)", op->grid_deg);
    snprintf(what, sizeof what,
             "%s:%ld: waypoint %lld: %d %s%s x %d harmonics x %d stations of %d rotors", wp->file,
             wp->line, wp->wp, ndir, nfixed ? "observers" : "directions", grid, op->nm, nst,
             wp->nrot);
    opt_check_work(run->st, hanson_waypoint_work(wp, op->nm, op->m) * ndir, what);
}

/* -v on a terminal: the bar over a waypoint's directions. */
struct bar {
    struct progress *pg;
    char label[64];
};

static void show_bar(void *ctx, long done, long total)
{
    struct bar *b = ctx;
    progress_bar(b->pg, b->label, done, total, "directions");
}

/* Checks, computes and writes one waypoint; returns its number of
 * directions (or observers). */
static int run_waypoint(const struct run *run, const struct waypoint *wp)
{
    const struct options *op = run->op;
    const struct hanson_plan plan = {op->nm, op->m, op->shape_spec[0], op->shape_spec[1]};
    struct err e;
    if (hanson_check(wp, op->nm, op->m, &e)) err_die(EXIT_DATA, "%s", e.msg);
    check_work(run, wp);
    double Rmax = 0;
    for (int i = 0; i < wp->nrot; i++)
        Rmax = fmax(Rmax, wp->rot[i].R);
    struct observers grid;
    const struct observers *ob = observers_of_waypoint(
        run->fixed, op->radius > 0 ? op->radius : 24 * Rmax, op->grid_deg, &grid);
    struct bar bar = {run->pg, ""};
    snprintf(bar.label, sizeof bar.label, "waypoint %lld", wp->wp);
    struct hanson_amps a;
    int st = hanson_waypoint(wp, ob, &plan, run->pg->bar ? show_bar : NULL, &bar, &a, &e);
    if (st == HANSON_ON_HUB)
        err_die(EXIT_DATA,
                "%s: waypoint %lld: an observer on a hub (give a larger --radius, "
                "or move the observer)",
                wp->file, wp->wp);
    if (st || output_waypoint(run->out, wp, ob, &plan, &a, &e)) err_die(EXIT_DATA, "%s", e.msg);
    int ndir = ob->n;
    hanson_amps_free(&a);
    observers_free(&grid);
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
    struct options op;
    parse_options(argc, argv, &st, &op);
    bessel_init();
    struct err e;
    struct observers fixed = {0};
    if (op.observers && observers_read(op.observers, &fixed, &e)) err_die(EXIT_DATA, "%s", e.msg);
    const char *in = optind < argc ? argv[optind] : "-";
    struct rec_reader *r = rec_open_path(in, "loads/1", 0, &e);
    if (!r) err_die(EXIT_DATA, "%s", e.msg);
    struct loads_reader *ld = loads_open(r, &e);
    if (!ld) err_die(EXIT_DATA, "%s", e.msg);
    struct rec_writer *w = rec_writer_new(stdout, "standard output", "sphere/1", st.header_mode);
    struct output out;
    if (output_cols(&out, w, op.per_rotor, op.parts, &e)) err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, r, st.command);
    if (rec_w_begin(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    struct progress pg;
    progress_init(&pg);
    const struct run run = {&st, &op, &fixed, &out, &pg};
    const struct waypoint *wp;
    int status, nwp = 0;
    long lines = err_is_verbose() ? progress_input_lines(in) : -1, line0 = 0;
    double wp_t0 = pg.t0_s;
    while ((status = loads_next(ld, &wp, &e)) > 0) {
        if (!line0) line0 = wp->line;
        int ndir = run_waypoint(&run, wp);
        long next = loads_next_line(ld);
        report_waypoint(wp, ndir, wp_t0, ++nwp, next ? next : lines, line0, lines, &pg);
        wp_t0 = progress_clock();
    }
    if (status < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (!nwp) err_die(EXIT_DATA, "%s: no loads", rec_filename(r));
    if (rec_w_end(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    loads_close(ld);
    rec_close(r);
    observers_free(&fixed);
    opt_finish();
    opt_free(&st);
    return 0;
}
