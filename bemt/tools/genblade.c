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
#include "../bladetab.h"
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
    0,
    NULL,
    0,
};

/* The rows of the table, each with its section's coordinates. */
struct table {
    struct loft_station *st;
    double *coords; /* 2 * npts per row: x then y */
    int n;
};

/* Row k of the table as a lofting station, its outline at xy (2 npts). */
static int station(const char *file, const struct bladetab_row *w, int npts, double *xy,
                   struct loft_station *st, struct err *e)
{
    double cm, cp, ct;
    struct err why;
    if (naca4_parse(w->airfoil, &cm, &cp, &ct, &why))
        return err_set(e, "%s:%ld: airfoil: %s (only NACA 4-digit sections are generated)", file,
                       w->line, why.msg);
    if (fabs(w->tc - ct) > 1e-6)
        return err_set(e, "%s:%ld: tc %g does not match airfoil '%s' (thickness %g)", file, w->line,
                       w->tc, w->airfoil, ct);
    if (!(w->r_m > 0)) return err_set(e, "%s:%ld: r_m and chord_m must be positive", file, w->line);
    if (naca4_coords(w->airfoil, npts, xy, xy + npts, e))
        return err_prefix(e, "%s:%ld", file, w->line);
    *st = (struct loft_station){w->r_m, w->chord_m, w->twist_deg * M_PI / 180, xy, xy + npts};
    return 0;
}

static int read_table(const char *path, int npts, struct table *tb, struct err *e)
{
    memset(tb, 0, sizeof *tb);
    struct bladetab_row *rows;
    int n;
    if (bladetab_read(path, &rows, &n, e)) return -1;
    tb->st = err_xrealloc(NULL, (size_t)n * sizeof *tb->st);
    tb->coords = err_xrealloc(NULL, (size_t)n * 2 * npts * sizeof *tb->coords);
    int st = 0;
    for (int k = 0; k < n && st == 0; k++)
        st = station(path, &rows[k], npts, tb->coords + (size_t)k * 2 * npts, &tb->st[k], e);
    tb->n = st ? 0 : n;
    free(rows);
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
