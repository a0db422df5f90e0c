/* footprint: noise maps and metrics of a flight from the levels at the
 * receivers (ground/1): Lmax, LAmax, SEL, LAeq per receiver (footprint/1),
 * maps (PNG, SVG), ESRI grids, GeoJSON contours and a summary (fpsummary/1);
 * `footprint diff A B` the same of B - A. */
#include "afile.h"
#include "cli.h"
#include "err.h"
#include "gridout.h"
#include "layout.h"
#include "num.h"
#include "opt.h"
#include "outline.h"
#include "plot.h"
#include "rec.h"
#include "render.h"
#include "run.h"
#include "summary.h"
#include "track.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum {
    OPT_WP = 256,
    OPT_PERIOD,
    OPT_SURFACE,
    OPT_ALLOW_NAN,
    OPT_TRACK,
    OPT_PNG,
    OPT_SVG,
    OPT_SIZE,
    OPT_RANGE,
    OPT_CONTOURS,
    OPT_TITLE,
    OPT_EXTENT,
    OPT_ASC,
    OPT_GEOJSON,
    OPT_SUMMARY,
    OPT_TABLE,
    OPT_AREAS,
    OPT_REGION,
    OPT_CELL_RADIUS
};

static const struct opt_spec specs[] = {
    {"metric", 'm', "LIST",
     "metrics: lmax, lamax, sel, laeq (a flight), spl, spla (--wp); the first is mapped"},
    {"wp", OPT_WP, "N", "levels at waypoint N only (an instantaneous map)"},
    {"harmonics", 'H', "LIST", "harmonics m to take (default all; needed with --wp if several)"},
    {"period", OPT_PERIOD, "S", "LAeq period in seconds (default the flight's duration)"},
    {"surface", OPT_SURFACE, "LIST", "receivers on these surfaces only: ground,roof,facade,free"},
    {"allow-nan", OPT_ALLOW_NAN, NULL, "nan levels make nan metrics (no data) instead of an error"},
    {"scene", 's', "FILE", "scene/1 file: building outlines and heights on the map"},
    {"track", OPT_TRACK, "FILE", "waypoints/1 or sphere/1 stream: the flight track and source"},
    {"png", OPT_PNG, "FILE", "the map as PNG"},
    {"svg", OPT_SVG, "FILE", "the map as SVG"},
    {"size", OPT_SIZE, "W[xH]", "figure size in pixels (default 1000, height from the map)"},
    {"range", OPT_RANGE, "LO:HI", "colour range in dB (default from the values)"},
    {"contours", OPT_CONTOURS, "LIST",
     "contour levels in dB: lines on the map, polygons in --geojson"},
    {"title", OPT_TITLE, "TEXT", "the map's title (default: what it shows)"},
    {"extent", OPT_EXTENT, "X0:X1:Y0:Y1", "the map's window in metres (default the receivers')"},
    {"asc", OPT_ASC, "FILE", "ESRI ASCII grid of the mapped metric"},
    {"geojson", OPT_GEOJSON, "FILE",
     "GeoJSON polygons of the mapped metric above each --contours level"},
    {"summary", OPT_SUMMARY, NULL, "write the summary (fpsummary/1) instead of the table"},
    {"table", OPT_TABLE, "FILE", "write the footprint/1 table to FILE, not standard output"},
    {"areas", OPT_AREAS, "LIST", "summary: thresholds of the areas in dB (default the contours)"},
    {"region", OPT_REGION, "NAME:X0:X1:Y0:Y1", "summary: a named box (repeatable)"},
    {"cell-radius", OPT_CELL_RADIUS, "M",
     "scattered receivers: farthest map cell from its receiver"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "footprint",
    "[options] [GROUND]",
    "Noise maps and metrics (Lmax, LAmax, SEL, LAeq) of a flight from ground/1 levels;\n"
    "footprint/1 out.  `footprint diff A B` maps B - A.",
    specs,
    1,
    NULL,
    0,
};
static const struct opt_prog prog_diff = {
    "footprint",
    "diff [options] A B",
    "Differences B - A of two runs (ground/1 streams or footprint/1 tables), matched by\n"
    "receiver position; footprint/1 out.",
    specs,
    1,
    NULL,
    0,
};

#define MAX_REGIONS 64
#define MAX_H 200

struct options {
    struct run_opts run;
    long long harmonics[MAX_H];
    const char *scene, *track, *png, *svg, *asc, *geojson, *table, *title;
    int width, height, has_range, has_extent, summary, diff;
    struct plot_range range;
    double extent[4], cell_radius;
    double contours[SUMMARY_MAX_LEVELS], areas[SUMMARY_MAX_LEVELS];
    int ncontours, nareas;
    struct region regions[MAX_REGIONS];
    int nregions;
};

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n > k && strcasecmp(s + n - k, suffix) == 0;
}

static void parse_metrics(const struct opt_state *st, const char *arg, struct run_opts *o)
{
    o->nm = 0;
    o->explicit_metrics = 1;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", arg);
    for (char *save = NULL, *w = strtok_r(buf, ",", &save); w; w = strtok_r(NULL, ",", &save)) {
        int m = metric_parse(w);
        if (m < 0)
            opt_usage_error(st,
                            "--metric: unknown metric '%s' (lmax, lamax, sel, laeq, spl, "
                            "spla)",
                            w);
        for (int k = 0; k < o->nm; k++)
            if (o->met[k] == m) opt_usage_error(st, "--metric: %s is asked twice", w);
        o->met[o->nm++] = m;
    }
    if (!o->nm) opt_usage_error(st, "--metric: no metric in '%s'", arg);
}

static unsigned parse_surfaces(const struct opt_state *st, const char *arg)
{
    unsigned s = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", arg);
    for (char *save = NULL, *w = strtok_r(buf, ",", &save); w; w = strtok_r(NULL, ",", &save)) {
        int k = surface_parse(w);
        if (k < 0)
            opt_usage_error(st, "--surface: unknown surface '%s' (ground, roof, facade, free)", w);
        else
            s |= 1u << k;
    }
    if (!s) opt_usage_error(st, "--surface: no surface in '%s'", arg);
    return s;
}

static void check_options(const struct opt_state *st, struct options *op);

static void parse_options(struct opt_state *st, struct options *op)
{
    const char *arg;
    struct err e;
    int c;
    while ((c = opt_next(st, &arg)) != -1) {
        switch (c) {
        case 'm': parse_metrics(st, arg, &op->run); break;
        case OPT_WP:
            op->run.g.one_wp = 1;
            op->run.g.wp = opt_int(st, "--wp", arg, -(1LL << 62), 1LL << 62);
            break;
        case 'H': {
            int n = num_parse_int_list(arg, op->harmonics, MAX_H);
            if (n <= 0)
                opt_usage_error(st, "-H: '%s' is not a list of harmonics (1-10, 1,3,5)", arg);
            op->run.g.harmonics = op->harmonics;
            op->run.g.nharmonics = n;
            break;
        }
        case OPT_PERIOD: op->run.period_s = opt_double(st, "--period", arg, 1e-9, 1e12); break;
        case OPT_SURFACE: op->run.g.surfaces = parse_surfaces(st, arg); break;
        case OPT_ALLOW_NAN: op->run.g.allow_nan = 1; break;
        case 's': op->scene = arg; break;
        case OPT_TRACK: op->track = arg; break;
        case OPT_PNG: op->png = arg; break;
        case OPT_SVG: op->svg = arg; break;
        case OPT_SIZE: {
            double w, h;
            if (opt_parse_size(arg, 100, 20000, OPT_SIZE_WHOLE | OPT_SIZE_W_ALONE, &w, &h))
                opt_usage_error(st, "--size: '%s' is not W or WxH in pixels (100 to 20000)", arg);
            op->width = (int)w, op->height = (int)h;
            break;
        }
        case OPT_RANGE:
            if (plot_range_parse(arg, &op->range, &e)) opt_usage_error(st, "--range: %s", e.msg);
            op->has_range = 1;
            break;
        case OPT_CONTOURS:
        case OPT_AREAS: {
            double *v = c == OPT_AREAS ? op->areas : op->contours;
            int n = cli_levels(arg, v, SUMMARY_MAX_LEVELS);
            if (n < 0)
                opt_usage_error(st, "%s: '%s' is not a list of up to %d levels (50,55,60)",
                                c == OPT_AREAS ? "--areas" : "--contours", arg, SUMMARY_MAX_LEVELS);
            *(c == OPT_AREAS ? &op->nareas : &op->ncontours) = n;
            break;
        }
        case OPT_TITLE: op->title = arg; break;
        case OPT_EXTENT:
            if (cli_window(arg, op->extent))
                opt_usage_error(st, "--extent: '%s' is not X0:X1:Y0:Y1 with X0 < X1, Y0 < Y1", arg);
            op->has_extent = 1;
            break;
        case OPT_ASC: op->asc = arg; break;
        case OPT_GEOJSON: op->geojson = arg; break;
        case OPT_SUMMARY: op->summary = 1; break;
        case OPT_TABLE: op->table = arg; break;
        case OPT_REGION:
            if (op->nregions == MAX_REGIONS)
                opt_usage_error(st, "--region: at most %d regions", MAX_REGIONS);
            if (region_parse(arg, &op->regions[op->nregions], &e))
                opt_usage_error(st, "--region: %s", e.msg);
            for (int k = 0; k < op->nregions; k++)
                if (strcmp(op->regions[k].name, op->regions[op->nregions].name) == 0)
                    opt_usage_error(st, "--region: two regions named '%s'", op->regions[k].name);
            op->nregions++;
            break;
        case OPT_CELL_RADIUS:
            op->cell_radius = opt_double(st, "--cell-radius", arg, 1e-6, 1e7);
            break;
        }
    }
    check_options(st, op);
}

/* The options together, and the defaults that follow from them. */
static void check_options(const struct opt_state *st, struct options *op)
{
    struct run_opts *ro = &op->run;
    if (!ro->nm) {
        static const int flight[] = {MET_LAMAX, MET_LMAX, MET_SEL, MET_LAEQ},
                         one[] = {MET_SPL, MET_SPLA};
        ro->nm = ro->g.one_wp ? 2 : 4;
        memcpy(ro->met, ro->g.one_wp ? one : flight, (size_t)ro->nm * sizeof *ro->met);
    }
    for (int k = 0; ro->g.one_wp && k < ro->nm; k++)
        if (metric_info[ro->met[k]].flight)
            opt_usage_error(st,
                            "--metric: %s is a metric of the whole flight; --wp asks for "
                            "levels at one waypoint (spl, spla)",
                            metric_info[ro->met[k]].name);
    if (op->png && !ends_with(op->png, ".png"))
        opt_usage_error(st, "--png: '%s' does not end in .png", op->png);
    if (op->svg && !ends_with(op->svg, ".svg"))
        opt_usage_error(st, "--svg: '%s' does not end in .svg", op->svg);
    if (op->geojson && !op->ncontours)
        opt_usage_error(st, "--geojson: give the levels with --contours");
    if (!op->nareas) {
        memcpy(op->areas, op->contours, sizeof op->areas);
        op->nareas = op->ncontours;
    }
    if (!ro->g.surfaces) ro->g.surfaces = (1u << SURF_COUNT) - 1;
}

/* The footprint/1 table of run to fp; 0, or -1 with e set. */
static int write_table(FILE *fp, const char *name, const struct run *run,
                       const struct opt_state *st, const char *history, struct err *e)
{
    struct rec_writer *w = rec_writer_new(fp, name, "footprint/1", st->header_mode);
    enum { T_X, T_Y, T_Z, T_SURF, NPOS }; /* then the metrics */
    static const char *pos[NPOS] = {"rx_m", "ry_m", "rz_m", "surface"};
    int c[NPOS + MET_COUNT];
    for (int k = 0; k < NPOS + run->nm; k++) {
        const struct metric_info *mi = k >= NPOS ? &metric_info[run->met[k - NPOS]] : NULL;
        if ((c[k] = rec_w_schema_col(w, mi ? (run->diff ? mi->diff : mi->column) : pos[k], e)) < 0)
            return -1;
    }
    rec_w_history(w, run->r, history);
    if (rec_w_begin(w, e)) return -1;
    for (int i = 0; i < run->rx.n; i++) {
        rec_w_num(w, c[T_X], run->rx.x[i]);
        rec_w_num(w, c[T_Y], run->rx.y[i]);
        rec_w_num(w, c[T_Z], run->rx.z[i]);
        rec_w_str(w, c[T_SURF], surface_names[run->rx.surf[i]]);
        for (int k = 0; k < run->nm; k++)
            rec_w_num(w, c[NPOS + k], run->v[k][i]);
        if (rec_w_row(w, e)) return -1;
    }
    return rec_w_end(w, e);
}

static void write_summary(const struct run *run, const struct layout *L, const struct options *op,
                          const struct opt_state *st, const char *history)
{
    struct err e;
    struct rec_writer *w =
        rec_writer_new(stdout, "standard output", "fpsummary/1", st->header_mode);
    if (summary_columns(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, run->r, history);
    if (rec_w_begin(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    struct summary_in in = {run->rx.n,
                            run->rx.x,
                            run->rx.y,
                            run->rx.z,
                            L->area,
                            run->v[0],
                            run->diff ? run->a[0] : NULL,
                            run->diff ? run->b[0] : NULL,
                            op->areas,
                            op->nareas};
    const struct metric_info *mi = &metric_info[run->met[0]];
    if (summary_write(w, &in, op->regions, op->nregions, run->diff ? mi->diff : mi->column, &e) ||
        rec_w_end(w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
}

/* The map of the first metric: figures, grids, contours. */
static void draw(const struct run *run, const struct layout *L, const struct options *op,
                 const struct scene_outlines *scene, const struct track *trk)
{
    struct err e;
    double *grid = err_xrealloc(NULL, (size_t)L->nx * L->ny * sizeof *grid);
    layout_grid(L, run->v[0], grid);
    struct contour_grid g = {L->nx, L->ny, L->x0, L->y0, L->dx, L->dy, grid};
    const struct metric_info *mi = &metric_info[run->met[0]];
    if (op->asc && asc_write(op->asc, &g, &e)) err_die(EXIT_DATA, "%s", e.msg);
    if (op->geojson && geojson_write(op->geojson, &g, op->contours, op->ncontours,
                                     run->diff ? mi->diff : mi->column, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    if (op->png || op->svg) {
        struct plot_range r = op->range;
        size_t nc = (size_t)L->nx * L->ny;
        if (!op->has_range &&
            (run->diff ? plot_range_symmetric(grid, nc, &r) : plot_range_auto(grid, nc, 40, &r)))
            err_die(EXIT_DATA, "%s: no finite value to map", run->file);
        char title[600], bar[64];
        snprintf(title, sizeof title, "%s%s %s", run->diff ? "\u0394" : "", mi->symbol, run->what);
        snprintf(bar, sizeof bar, "%s%s [%s]", run->diff ? "\u0394" : "", mi->symbol,
                 run->diff ? "dB" : mi->unit);
        int source = trk && run->has_wp ? track_find(trk, run->wp) : -1;
        struct render_in in = {NULL,
                               op->width,
                               op->height,
                               &g,
                               run->diff ? PLOT_CMAP_DIVERGING : PLOT_CMAP_SEQUENTIAL,
                               r,
                               op->title ? op->title : title,
                               bar,
                               op->has_extent ? op->extent : NULL,
                               scene,
                               trk,
                               source,
                               op->contours,
                               op->ncontours,
                               op->regions,
                               op->nregions};
        for (int k = 0; k < 2; k++)
            if ((in.path = k ? op->svg : op->png) && render_map(&in, &e))
                err_die(EXIT_DATA, "%s", e.msg);
        plot_release();
    }
    free(grid);
}

/* The track must be of the same flight: its waypoints at the ground's times,
 * and the one mapped in it. */
static void check_track(const struct track *t, const struct run *run)
{
    for (int k = 0; k < run->nwp; k++) {
        int i = track_find(t, run->wp_ids[k]);
        double want = run->wp_times[k];
        if (i >= 0 && fabs(t->t[i] - want) > 1e-6 * fmax(1, fabs(want)))
            err_die(EXIT_DATA,
                    "%s:%ld: waypoint %lld is at t = %g s, but at %g s in %s: another "
                    "flight?",
                    t->file, t->line[i], run->wp_ids[k], t->t[i], want, run->file);
    }
    if (run->has_wp && track_find(t, run->wp) < 0)
        err_die(EXIT_DATA, "%s: no waypoint %lld, the one mapped from %s", t->file, run->wp,
                run->file);
}

/* The history line of `footprint diff`, with its word diff. */
static char *diff_history(const char *command)
{
    const char *p = strstr(command, ": footprint");
    size_t n = strlen(command) + 8;
    char *s = err_xrealloc(NULL, n);
    if (!p) {
        snprintf(s, n, "%s", command);
        return s;
    }
    size_t head = (size_t)(p - command) + strlen(": footprint");
    snprintf(s, n, "%.*s diff%s", (int)head, command, command + head);
    return s;
}

/* The run of the ground stream (or table) operand, or with diff the
 * difference B - A of the two (runs[0] A, runs[1] B). */
static void read_runs(const struct opt_state *st, const struct options *op, int diff,
                      struct run runs[2], struct run *out)
{
    struct err e;
    for (int k = 0; k < (diff ? 2 : 1); k++) {
        const char *path = optind + k < st->argc ? st->argv[optind + k] : "-";
        if (run_read(path, &op->run, &runs[k], &e)) err_die(EXIT_DATA, "%s", e.msg);
        err_info("%s: %d receivers, %s", runs[k].file, runs[k].rx.n, runs[k].what);
    }
    if (diff) {
        long only_a, only_b;
        if (run_diff(&runs[0], &runs[1], out, &only_a, &only_b, &e))
            err_die(EXIT_DATA, "%s", e.msg);
        if (only_a || only_b)
            err_warn("%ld receivers of %s are not in %s and %ld of %s not in %s: left out", only_a,
                     runs[0].file, runs[1].file, only_b, runs[1].file, runs[0].file);
        out->r = runs[0].r; /* A's history goes on */
    } else {
        *out = runs[0];
    }
}

/* The map's layout of the receivers off the facades into L, and its
 * figures and grids. */
static void map(const struct run *out, const struct options *op, const struct scene_outlines *scene,
                const struct track *trk, struct layout *L)
{
    struct err e;
    unsigned char *use = err_xrealloc(NULL, (size_t)out->rx.n + 1);
    for (int i = 0; i < out->rx.n; i++)
        use[i] = out->rx.surf[i] != SURF_FACADE;
    struct layout_opts lo = {op->cell_radius, scene};
    if (layout_build(&out->rx, use, &lo, L, &e)) err_die(EXIT_DATA, "%s: %s", out->file, e.msg);
    free(use);
    if (L->lattice)
        err_info("a regular grid of %d x %d nodes, %g x %g m", L->nx, L->ny, L->dx, L->dy);
    else
        err_info("scattered receivers (median spacing %g m): a raster of %d x %d cells of "
                 "%g m, cells within %g m of their receiver",
                 L->spacing, L->nx, L->ny, L->dx, L->radius);
    draw(out, L, op, scene, trk);
}

/* The table (to --table FILE or standard output) and the summary. */
static void write_outputs(const struct run *out, const struct layout *L, const struct options *op,
                          const struct opt_state *st, const char *hist)
{
    struct err e;
    if (op->table && strcmp(op->table, "-") != 0) {
        /* a temporary renamed over the file when whole: a full disk or an
         * error leaves no truncated table (and an old one as it was) */
        struct afile tab;
        if (afile_open(&tab, op->table, &e)) err_die(EXIT_DATA, "%s", e.msg);
        if (write_table(tab.fp, op->table, out, st, hist, &e)) {
            afile_discard(&tab);
            err_die(EXIT_DATA, "%s", e.msg);
        }
        if (afile_close(&tab, &e)) err_die(EXIT_DATA, "%s", e.msg);
    }
    if (op->summary)
        write_summary(out, L, op, st, hist);
    else if (!op->table || strcmp(op->table, "-") == 0)
        if (write_table(stdout, "standard output", out, st, hist, &e))
            err_die(EXIT_DATA, "%s", e.msg);
}

int main(int argc, char **argv)
{
    struct opt_state st;
    static struct options op;
    int diff = argc > 1 && strcmp(argv[1], "diff") == 0;
    opt_init(&st, diff ? &prog_diff : &prog, argc - diff, argv + diff);
    parse_options(&st, &op);
    int nin = argc - diff - optind;
    if (diff ? nin != 2 : nin > 1)
        opt_usage_error(&st, diff ? "diff takes two runs, A and B" : "at most one ground stream");
    if (op.summary && op.table && strcmp(op.table, "-") == 0)
        opt_usage_error(&st, "--summary and --table - both want standard output");
    char *history = diff ? diff_history(st.command) : NULL;
    struct run runs[2], out;
    read_runs(&st, &op, diff, runs, &out);
    struct err e;
    struct scene_outlines scene = {0, NULL, 0, 0};
    struct track trk;
    if (op.scene) {
        if (outline_load(op.scene, &scene, &e)) err_die(EXIT_DATA, "%s", e.msg);
        if (scene.nmesh)
            err_warn("%s:%ld: %d mesh buildings are not outlined on the map (boxes and polygons "
                     "are)",
                     op.scene, scene.mesh_line, scene.nmesh);
    }
    if (op.track) {
        if (track_load(op.track, &trk, &e)) err_die(EXIT_DATA, "%s", e.msg);
        check_track(&trk, &out);
    }
    struct layout L;
    memset(&L, 0, sizeof L);
    if (op.png || op.svg || op.asc || op.geojson || op.summary)
        map(&out, &op, op.scene ? &scene : NULL, op.track ? &trk : NULL, &L);
    write_outputs(&out, &L, &op, &st, history ? history : st.command);
    layout_free(&L);
    outline_free(&scene);
    if (op.track) track_free(&trk);
    if (diff) {
        out.r = NULL;
        run_free(&out);
        run_free(&runs[1]);
    }
    run_free(&runs[0]);
    free(history);
    opt_finish();
    opt_free(&st);
    return 0;
}
