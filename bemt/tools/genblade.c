/* bemt-genblade: a blade STL from a blade/1 table of NACA 4-digit sections.
 *
 *   bemt-genblade [-n POINTS] [-a] TABLE OUT.stl
 *
 * Each row's section (the NACA designation of its airfoil column, whose
 * thickness must be its tc) is placed in the blade frame of section.h at
 * its chord and twist, pitch axis at the quarter chord, wrapped onto the
 * cylinder of its radius; consecutive sections are lofted and the ends
 * capped (loft.h).  The output is deterministic: the same table gives the
 * same bytes. */
#include "../loft.h"
#include "../naca.h"

#include "err.h"
#include "opt.h"
#include "rec.h"
#include "stl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The Makefile's rule for this program links naca.o and stl.o but not
 * loft.o: until it does, the loft is compiled in here. */

enum { DEFAULT_POINTS = 201 };

static const struct opt_spec specs[] = {
    {"points", 'n', "N", "points of each section's outline (odd, 21..1481; default 201)"},
    {"ascii", 'a', NULL, "write an ASCII STL (default binary)"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "bemt-genblade",
    "[options] TABLE OUT.stl",
    "Generate a blade STL from a blade/1 table of NACA 4-digit sections.",
    specs,
    0, NULL, 0,
};

/* The rows of the table, each with its section's coordinates. */
struct table {
    struct loft_station *st;
    double *coords; /* 2 * npts per row: x then y */
    int n;
};

/* The blade/1 columns, their units and types from the schema. */
enum { B_R, B_CHORD, B_TWIST, B_TC, B_AIRFOIL, NB };
static const char *const blade_cols[NB] = {[B_R] = "r_m", [B_CHORD] = "chord_m",
                                           [B_TWIST] = "twist_deg", [B_TC] = "tc",
                                           [B_AIRFOIL] = "airfoil"};

static int read_row(const struct rec_reader *r, const int *h, int npts, struct table *tb,
                    struct err *e)
{
    const char *file = rec_filename(r), *foil = rec_str(r, h[B_AIRFOIL]);
    long line = rec_line(r);
    double rm = rec_num(r, h[B_R]), chord = rec_num(r, h[B_CHORD]), tc = rec_num(r, h[B_TC]);
    double cm, cp, ct;
    struct err why;
    if (naca4_parse(foil, &cm, &cp, &ct, &why))
        return err_set(e, "%s:%ld: airfoil: %s (only NACA 4-digit sections are generated)", file,
                       line, why.msg);
    if (fabs(tc - ct) > 1e-6)
        return err_set(e, "%s:%ld: tc %g does not match airfoil '%s' (thickness %g)", file, line,
                       tc, foil, ct);
    if (!(rm > 0) || !(chord > 0))
        return err_set(e, "%s:%ld: r_m and chord_m must be positive", file, line);
    if (tb->n > 0 && !(rm > tb->st[tb->n - 1].r_m))
        return err_set(e, "%s:%ld: r_m %g: radii must increase from root to tip", file, line, rm);
    tb->st = err_xrealloc(tb->st, (size_t)(tb->n + 1) * sizeof *tb->st);
    tb->coords = err_xrealloc(tb->coords, (size_t)(tb->n + 1) * 2 * npts * sizeof *tb->coords);
    double *xy = tb->coords + (size_t)tb->n * 2 * npts;
    if (naca4_coords(foil, npts, xy, xy + npts, e)) return err_prefix(e, "%s:%ld", file, line);
    tb->st[tb->n++] = (struct loft_station){rm, chord, rec_num(r, h[B_TWIST]) * M_PI / 180, NULL, NULL};
    return 0;
}

static int read_table(const char *path, int npts, struct table *tb, struct err *e)
{
    memset(tb, 0, sizeof *tb);
    struct rec_reader *r = rec_open_path(path, "blade/1", 0, e);
    if (!r) return -1;
    int h[NB];
    int st = rec_bind_fields(r, blade_cols, NB, REC_REQUIRED, h, e);
    while (st == 0 && (st = rec_next(r, e)) > 0)
        st = read_row(r, h, npts, tb, e);
    if (st == 0 && tb->n < 2) st = err_set(e, "%s: %d rows: a blade needs at least 2", path, tb->n);
    rec_close(r);
    /* the coordinates array has moved while growing: point at it now */
    for (int k = 0; k < tb->n; k++) {
        tb->st[k].x = tb->coords + (size_t)k * 2 * npts;
        tb->st[k].y = tb->st[k].x + npts;
    }
    return st;
}

int main(int argc, char **argv)
{
    struct opt_state os;
    const char *arg;
    int c, npts = DEFAULT_POINTS, ascii = 0;
    opt_init(&os, &prog, argc, argv);
    while ((c = opt_next(&os, &arg)) != -1) {
        if (c == 'n')
            npts = (int)opt_int(&os, "--points", arg, 21, 1481);
        else if (c == 'a')
            ascii = 1;
    }
    if (argc - optind != 2) opt_usage_error(&os, "need a TABLE and an OUT.stl");
    if (npts % 2 == 0) opt_usage_error(&os, "--points: %d is even, need an odd number", npts);
    const char *table = argv[optind], *out = argv[optind + 1];
    struct err e;
    struct table tb;
    struct stl_mesh m;
    if (read_table(table, npts, &tb, &e) || loft_blade(tb.st, tb.n, npts, 4, &m, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    char header[256];
    snprintf(header, sizeof header, "bemt-genblade %s: %s", VTOL_VERSION, table);
    if (stl_write(out, &m, ascii, header, &e)) err_die(EXIT_DATA, "%s", e.msg);
    err_info("%s: %d sections, %d triangles", out, tb.n, m.nt);
    stl_free(&m);
    free(tb.st);
    free(tb.coords);
    opt_finish();
    opt_free(&os);
    return 0;
}
