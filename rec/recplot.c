/* recplot: the plot command of rec.  See recplot.h and rec(1).
 *
 * The stream is read whole first (every column the figure needs, as
 * numbers), so that a bad record or a missing column stops the command before
 * the figure's file is created; then the page is laid out and drawn. */
#include "recplot.h"

#include "err.h"
#include "plot.h"
#include "rec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_GROUPS 32

/* Okabe and Ito's colour-blind-safe qualitative palette ("Color Universal
 * Design", 2008) without its yellow (too light on white) and its black (the
 * frames' colour): blue, vermillion, bluish green, reddish purple, orange, sky
 * blue.  Lines after the sixth of a panel are dashed, after the twelfth
 * dotted. */
static const struct plot_rgb palette[] = {
    {0 / 255.0, 114 / 255.0, 178 / 255.0}, {213 / 255.0, 94 / 255.0, 0 / 255.0},
    {0 / 255.0, 158 / 255.0, 115 / 255.0}, {204 / 255.0, 121 / 255.0, 167 / 255.0},
    {230 / 255.0, 159 / 255.0, 0 / 255.0}, {86 / 255.0, 180 / 255.0, 233 / 255.0},
};
enum { NCOLOURS = sizeof palette / sizeof palette[0], NSTYLES = 3 };

static const struct plot_rgb grid_grey = {0.88, 0.88, 0.88};

/* ---- the data ---- */

struct column {
    char *name;           /* as -x or -y give it */
    const char *unit;     /* as the stream declares it */
    char short_name[128]; /* the name without a suffix that spells its unit */
    int handle;
    double *v; /* one value a record */
};

struct table {
    long n, cap;
    struct column x;
    struct column *y;
    int ny;
    int *group;               /* the --by group of every record, or NULL */
    char *groups[MAX_GROUPS]; /* the --by values, in the order they appear */
    int ngroups;
};

/* Whether the suffix s of a column name spells unit the way the toolchain's
 * names do: "/" as "p", "*" left out, "%" as "pct", "1/s" as "ps" (V_mps m/s,
 * rho_kgpm3 kg/m3, torque_Nm N*m, rh_pct %, ct_rate_front_ps 1/s). */
static int suffix_spells(const char *s, const char *unit)
{
    char want[64];
    size_t n = 0;
    const char *u = strncmp(unit, "1/", 2) == 0 ? unit + 1 : unit;
    for (; *u && n + 4 < sizeof want; u++) {
        if (*u == '/')
            want[n++] = 'p';
        else if (*u == '%')
            n += (size_t)snprintf(want + n, sizeof want - n, "pct");
        else if (*u != '*')
            want[n++] = *u;
    }
    want[n] = '\0';
    return n > 0 && strcmp(s, want) == 0;
}

static void set_short_name(struct column *c)
{
    const char *us = strrchr(c->name, '_');
    size_t len = strlen(c->name);
    if (us && us > c->name && *c->unit && suffix_spells(us + 1, c->unit))
        len = (size_t)(us - c->name);
    snprintf(c->short_name, sizeof c->short_name, "%.*s", (int)len, c->name);
}

/* Binds a column for -x or -y: it must exist and hold numbers. */
static void bind_number(struct rec_reader *r, const char *opt, const char *name, struct column *c)
{
    struct err e;
    int i = rec_find(r, name);
    if (i < 0) err_die(EXIT_DATA, "%s: %s: no column '%s'", rec_filename(r), opt, name);
    const struct rec_col *rc = rec_col(r, i);
    if (rec_bind(r, name, rc->unit, REC_FLOAT64, REC_NAN_OK, &c->handle, &e) < 0)
        err_die(EXIT_DATA, "%s (%s)", e.msg, opt);
    c->unit = rc->unit;
    set_short_name(c);
}

static int group_of(struct table *t, const struct rec_reader *r, const char *by, const char *text)
{
    for (int g = 0; g < t->ngroups; g++)
        if (strcmp(t->groups[g], text) == 0) return g;
    if (t->ngroups == MAX_GROUPS)
        err_die(EXIT_DATA, "%s:%ld: --by %s: more than %d values ('%s' is one more)",
                rec_filename(r), rec_line(r), by, MAX_GROUPS, text);
    t->groups[t->ngroups] = strdup(text);
    return t->ngroups++;
}

static void grow(struct table *t)
{
    t->cap = t->cap ? 2 * t->cap : 1024;
    size_t n = (size_t)t->cap * sizeof(double);
    t->x.v = err_xrealloc(t->x.v, n);
    for (int j = 0; j < t->ny; j++)
        t->y[j].v = err_xrealloc(t->y[j].v, n);
    if (t->group) t->group = err_xrealloc(t->group, (size_t)t->cap * sizeof *t->group);
}

/* Reads every record into t; the -y columns t->y[].name are named already. */
static void read_table(struct rec_reader *r, const struct recplot_opts *o, struct table *t)
{
    struct err e;
    bind_number(r, "-x", t->x.name, &t->x);
    for (int j = 0; j < t->ny; j++)
        bind_number(r, "-y", t->y[j].name, &t->y[j]);
    int by = -1;
    if (o->by && (by = rec_find(r, o->by)) < 0)
        err_die(EXIT_DATA, "%s: --by: no column '%s'", rec_filename(r), o->by);
    if (o->by) t->group = err_xrealloc(NULL, sizeof *t->group);
    int st;
    while ((st = rec_next(r, &e)) > 0) {
        if (t->n == t->cap) grow(t);
        t->x.v[t->n] = rec_num(r, t->x.handle);
        for (int j = 0; j < t->ny; j++)
            t->y[j].v[t->n] = rec_num(r, t->y[j].handle);
        if (by >= 0) t->group[t->n] = group_of(t, r, o->by, rec_text(r, by, NULL));
        t->n++;
    }
    if (st < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (t->n == 0) err_die(EXIT_DATA, "%s: no records to plot", rec_filename(r));
}

/* ---- lines and panels ---- */

struct line {
    double *x, *y; /* the points, in the order of the records; NaN breaks the line */
    int n;
    char label[256];
};

struct panel {
    struct line *lines;
    int nlines;
    char ylabel[512];
    struct plot_axes a;
    struct plot_ticks yt;
};

static int same(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

/* Whether every --by group holds the same points (x, v) in the same order:
 * a quantity of the whole vehicle in a stream of one record per rotor. */
static int same_in_every_group(const struct table *t, const double *v)
{
    for (int g = 1; g < t->ngroups; g++) {
        long i = 0, k = 0;
        for (;;) {
            while (i < t->n && t->group[i] != 0)
                i++;
            while (k < t->n && t->group[k] != g)
                k++;
            if (i == t->n || k == t->n) {
                if (i != t->n || k != t->n) return 0;
                break;
            }
            if (!same(t->x.v[i], t->x.v[k]) || !same(v[i], v[k])) return 0;
            i++, k++;
        }
    }
    return t->ngroups > 1;
}

/* The points of column c in group g (-1: every record); infinities are drawn
 * as gaps, like NaN. */
static void add_line(struct panel *pn, const struct table *t, const struct column *c, int g,
                     const char *label)
{
    pn->lines = err_xrealloc(pn->lines, (size_t)(pn->nlines + 1) * sizeof *pn->lines);
    struct line *l = &pn->lines[pn->nlines++];
    l->x = err_xrealloc(NULL, (size_t)t->n * sizeof *l->x);
    l->y = err_xrealloc(NULL, (size_t)t->n * sizeof *l->y);
    l->n = 0;
    for (long i = 0; i < t->n; i++)
        if (g < 0 || t->group[i] == g) {
            l->x[l->n] = isfinite(t->x.v[i]) ? t->x.v[i] : NAN;
            l->y[l->n] = isfinite(c->v[i]) ? c->v[i] : NAN;
            l->n++;
        }
    snprintf(l->label, sizeof l->label, "%s", label);
}

/* "name (unit)", or the name alone when there is no unit. */
static void name_with_unit(char *buf, size_t size, const char *name, const char *unit)
{
    if (*unit)
        snprintf(buf, size, "%s (%s)", name, unit);
    else
        snprintf(buf, size, "%s", name);
}

/* The panel's lines: a line per column, split by the --by groups unless the
 * column is the same in every group; its default y label: "V (m/s)", or
 * "pitch, alpha_disk (deg)" for columns of one unit. */
static void build_panel(struct panel *pn, const struct table *t, const int *cols, int ncols,
                        const char *by)
{
    int one_unit = 1;
    for (int k = 1; k < ncols; k++)
        one_unit &= strcmp(t->y[cols[k]].unit, t->y[cols[0]].unit) == 0;
    size_t len = 0;
    for (int k = 0; k < ncols; k++) {
        const struct column *c = &t->y[cols[k]];
        char part[300];
        if (one_unit && k < ncols - 1)
            snprintf(part, sizeof part, "%s", c->short_name);
        else
            name_with_unit(part, sizeof part, c->short_name, c->unit);
        len += (size_t)snprintf(pn->ylabel + len, sizeof pn->ylabel - len, "%s%s", k ? ", " : "",
                                part);
        if (len >= sizeof pn->ylabel) len = sizeof pn->ylabel - 1;
    }
    for (int k = 0; k < ncols; k++) {
        const struct column *c = &t->y[cols[k]];
        if (!t->group || same_in_every_group(t, c->v)) {
            add_line(pn, t, c, t->group ? 0 : -1, c->short_name);
            continue;
        }
        for (int g = 0; g < t->ngroups; g++) {
            char label[256];
            if (ncols > 1)
                snprintf(label, sizeof label, "%s, %s=%s", c->short_name, by, t->groups[g]);
            else
                snprintf(label, sizeof label, "%s=%s", by, t->groups[g]);
            add_line(pn, t, c, g, label);
        }
    }
}

/* Nice ticks in [lo, hi], about target of them, at least 1e-6 apart: tick
 * labels have at most six decimals (plot_tick_label), and closer ticks would
 * repeat a label. */
static void ticks(double lo, double hi, int target, struct plot_ticks *t)
{
    plot_ticks_nice(lo, hi, target, t);
    if (t->step < 1e-6) plot_ticks_step(lo, hi, 1e-6, t);
}

/* [lo, hi] widened to multiples of the tick step for about eight ticks
 * (plot_range_auto's six leave a 0 to 15.5 s flight on 0 to 20): 0, or -1 if
 * lo and hi are not finite. */
static int nice_range(double lo, double hi, struct plot_range *r)
{
    double ext[2] = {lo, hi};
    if (plot_range_auto(ext, 2, 0, r) < 0) return -1;
    if (hi > lo) {
        struct plot_ticks t;
        ticks(lo, hi, 8, &t);
        r->lo = floor(lo / t.step + 1e-9) * t.step;
        r->hi = ceil(hi / t.step - 1e-9) * t.step;
    }
    return 0;
}

/* The nice range of the finite values of the lines' x (which 0) or y (1):
 * 0, or -1 if none is finite. */
static int lines_range(const struct panel *pn, int np, int which, struct plot_range *r)
{
    double ext[2] = {INFINITY, -INFINITY};
    for (int k = 0; k < np; k++)
        for (int i = 0; i < pn[k].nlines; i++) {
            const struct line *l = &pn[k].lines[i];
            const double *v = which ? l->y : l->x;
            for (int j = 0; j < l->n; j++)
                if (!isnan(v[j])) {
                    ext[0] = fmin(ext[0], v[j]);
                    ext[1] = fmax(ext[1], v[j]);
                }
        }
    return nice_range(ext[0], ext[1], r);
}

/* ---- the page ---- */

struct page {
    double width, height, font, top, bottom, gap, panel_h;
};

static void page_frame(const struct recplot_opts *o, struct page *pg)
{
    pg->width = o->width > 0 ? o->width : 800;
    pg->height = o->height > 0 ? o->height : 100 + 180 * o->npanels;
    pg->font = fmin(40, fmax(8, pg->width / 62));
    pg->top = (o->title ? 2.6 : 1.0) * pg->font;
    pg->bottom = 4.0 * pg->font;
    pg->gap = 1.2 * pg->font;
    pg->panel_h = (pg->height - pg->top - pg->bottom - (o->npanels - 1) * pg->gap) / o->npanels;
}

static void set_style(cairo_t *cr, int line, double lw)
{
    double dashed[] = {4 * lw, 2.5 * lw}, dotted[] = {lw, 2 * lw};
    switch (line / NCOLOURS % NSTYLES) {
    case 1: cairo_set_dash(cr, dashed, 2, 0); break;
    case 2: cairo_set_dash(cr, dotted, 2, 0); break;
    default: cairo_set_dash(cr, NULL, 0, 0); break;
    }
}

/* Light grey lines at the ticks, under the data. */
static void draw_grid(struct plot *p, const struct plot_axes *a, const struct plot_ticks *xt,
                      const struct plot_ticks *yt, double lw)
{
    cairo_t *cr = plot_cairo(p);
    cairo_save(cr);
    cairo_set_source_rgb(cr, grid_grey.r, grid_grey.g, grid_grey.b);
    cairo_set_line_width(cr, lw);
    for (int i = 0; i < xt->n; i++) {
        double px, py;
        plot_axes_page(a, xt->v[i], a->y0, &px, &py);
        cairo_move_to(cr, px, a->top);
        cairo_line_to(cr, px, a->top + a->height);
    }
    for (int i = 0; i < yt->n; i++) {
        double px, py;
        plot_axes_page(a, a->x0, yt->v[i], &px, &py);
        cairo_move_to(cr, a->left, py);
        cairo_line_to(cr, a->left + a->width, py);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* The x tick marks of a panel above the bottom one, without labels (the axis
 * is shared). */
static void draw_xticks(struct plot *p, const struct plot_axes *a, const struct plot_ticks *xt,
                        double size)
{
    cairo_t *cr = plot_cairo(p);
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(1, size / 12));
    for (int i = 0; i < xt->n; i++) {
        double px, py;
        plot_axes_page(a, xt->v[i], a->y0, &px, &py);
        cairo_move_to(cr, px, py);
        cairo_line_to(cr, px, py + 0.45 * size);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

static void draw_lines(struct plot *p, const struct panel *pn, double lw, double mark, int markers)
{
    for (int i = 0; i < pn->nlines; i++) {
        const struct line *l = &pn->lines[i];
        struct plot_rgb c = palette[i % NCOLOURS];
        set_style(plot_cairo(p), i, lw);
        plot_line(p, &pn->a, l->x, l->y, l->n, c, lw, 0);
        for (int j = 0; markers && j < l->n; j++)
            if (!isnan(l->x[j]) && !isnan(l->y[j]))
                plot_marker(p, &pn->a, l->x[j], l->y[j], PLOT_MARK_CIRCLE, mark, c, c);
    }
    set_style(plot_cairo(p), 0, lw);
}

/* The legend right of the panel: a sample of each line and its label, one a
 * row from the panel's top, smaller if the rows would not fit. */
static void draw_legend(struct plot *p, const struct panel *pn, const struct page *pg, double lw,
                        double mark, int markers)
{
    double f = pg->font, size = fmin(0.85 * f, pn->a.height / (1.3 * pn->nlines));
    double x0 = pn->a.left + pn->a.width + f, x1 = x0 + 2.2 * f;
    /* page units as data: the identity axes */
    struct plot_axes page = {0, 0, pg->width, pg->height, 0, pg->width, pg->height, 0};
    for (int i = 0; i < pn->nlines; i++) {
        double y = pn->a.top + (i + 0.5) * 1.3 * size, xs[2] = {x0, x1}, ys[2] = {y, y};
        struct plot_rgb c = palette[i % NCOLOURS];
        set_style(plot_cairo(p), i, lw);
        plot_line(p, &page, xs, ys, 2, c, lw, 0);
        if (markers) plot_marker(p, &page, (x0 + x1) / 2, y, PLOT_MARK_CIRCLE, mark, c, c);
        plot_text(p, x1 + 0.4 * f, y, size, 0, 0.5, 0, 0, pn->lines[i].label);
    }
    set_style(plot_cairo(p), 0, lw);
}

/* Lays the panels out on the open page and draws them. */
static void draw_figure(struct plot *p, const struct recplot_opts *o, struct panel *pn,
                        const struct page *pg, struct plot_range xr, const char *xlabel)
{
    int np = o->npanels;
    double f = pg->font, size = 0.9 * f, lw = fmax(1.5, f / 6), mark = 0.5 * f;
    double widest = 0, legend = 0;
    char buf[64];
    for (int k = 0; k < np; k++) {
        ticks(pn[k].a.y0, pn[k].a.y1, (int)fmax(2, pg->panel_h / (2.5 * size)), &pn[k].yt);
        for (int i = 0; i < pn[k].yt.n; i++) {
            plot_tick_label(pn[k].yt.v[i], pn[k].yt.step, buf, sizeof buf);
            widest = fmax(widest, plot_text_width(p, size, 0, buf));
        }
        for (int i = 0; pn[k].nlines > 1 && i < pn[k].nlines; i++)
            legend = fmax(legend, 2.6 * f + plot_text_width(p, 0.85 * f, 0, pn[k].lines[i].label));
    }
    /* tick, gaps, labels and the y title turned upright (plot_axes_frame) */
    double left = 0.45 * size + 0.5 * size + widest + 0.3 * size + 1.3 * size + 0.5 * f;
    double right = legend > 0 ? f + legend + 0.6 * f : 1.5 * f;
    double width = pg->width - left - right;
    if (width < 6 * f) {
        plot_discard(p);
        err_die(EXIT_DATA,
                "%s: the legend leaves no room for the plot; make the figure wider with --size",
                o->out);
    }
    struct plot_ticks xt;
    ticks(xr.lo, xr.hi, (int)fmax(2, width / (7 * f)), &xt);
    if (o->title) plot_text(p, pg->width / 2, 0.7 * f, 1.15 * f, 0.5, 0, 0, 1, o->title);
    for (int k = 0; k < np; k++) {
        struct panel *q = &pn[k];
        q->a.left = left;
        q->a.top = pg->top + k * (pg->panel_h + pg->gap);
        q->a.width = width;
        q->a.height = pg->panel_h;
        q->a.x0 = xr.lo;
        q->a.x1 = xr.hi;
        int last = k == np - 1;
        draw_grid(p, &q->a, &xt, &q->yt, fmax(1, f / 14));
        draw_lines(p, q, lw, mark, o->markers);
        plot_axes_frame(p, &q->a, last ? &xt : NULL, &q->yt, last ? xlabel : NULL, q->ylabel, size);
        if (!last) draw_xticks(p, &q->a, &xt, size);
        if (q->nlines > 1) draw_legend(p, q, pg, lw, mark, o->markers);
    }
}

/* ---- the command ---- */

/* With -v: the axes' titles and ranges, and each panel's lines. */
static void report(const struct recplot_opts *o, const struct panel *pn, struct plot_range xr,
                   const char *xlabel)
{
    if (!err_is_verbose()) return;
    err_info("x: '%s' on [%.10g, %.10g]", xlabel, xr.lo, xr.hi);
    for (int k = 0; k < o->npanels; k++) {
        char lines[1024];
        size_t len = 0;
        for (int i = 0; i < pn[k].nlines && len < sizeof lines; i++)
            len += (size_t)snprintf(lines + len, sizeof lines - len, "%s%s", i ? "; " : "",
                                    pn[k].lines[i].label);
        err_info("panel %d: '%s' on [%.10g, %.10g], %d line%s: %s", k + 1, pn[k].ylabel, pn[k].a.y0,
                 pn[k].a.y1, pn[k].nlines, pn[k].nlines > 1 ? "s" : "", lines);
    }
}

/* The -y lists: the distinct columns in t->y, and each panel's indexes into
 * them in cols[k][0..ncols[k]). */
static void parse_panels(const struct recplot_opts *o, const struct opt_state *st, struct table *t,
                         int **cols, int *ncols)
{
    for (int k = 0; k < o->npanels; k++) {
        const char *s = o->y[k];
        cols[k] = NULL;
        ncols[k] = 0;
        for (;;) {
            const char *end = strchr(s, ',');
            size_t len = end ? (size_t)(end - s) : strlen(s);
            if (len == 0) opt_usage_error(st, "-y: '%s' has an empty column name", o->y[k]);
            int j = 0;
            while (j < t->ny &&
                   !(strlen(t->y[j].name) == len && strncmp(t->y[j].name, s, len) == 0))
                j++;
            if (j == t->ny) {
                t->y = err_xrealloc(t->y, (size_t)(t->ny + 1) * sizeof *t->y);
                t->y[t->ny++] = (struct column){.name = strndup(s, len)};
            }
            cols[k] = err_xrealloc(cols[k], (size_t)(ncols[k] + 1) * sizeof **cols);
            cols[k][ncols[k]++] = j;
            if (!end) break;
            s = end + 1;
        }
    }
}

void recplot_run(const struct recplot_opts *o, const char *file, const struct opt_state *st)
{
    struct page pg;
    page_frame(o, &pg);
    if (pg.panel_h < 3 * pg.font || pg.width < 24 * pg.font)
        opt_usage_error(st, "--size %gx%g is too small for %d panel%s", pg.width, pg.height,
                        o->npanels, o->npanels > 1 ? "s" : "");
    struct table t = {0};
    int *cols[RECPLOT_MAX_PANELS], ncols[RECPLOT_MAX_PANELS];
    parse_panels(o, st, &t, cols, ncols);
    t.x.name = strdup(o->x);
    struct err e;
    struct rec_reader *r = rec_open_path(file ? file : "-", NULL, REC_CHECK_DECLARED, &e);
    if (!r) err_die(EXIT_DATA, "%s", e.msg);
    read_table(r, o, &t);

    struct panel pn[RECPLOT_MAX_PANELS];
    memset(pn, 0, sizeof pn);
    for (int k = 0; k < o->npanels; k++) {
        build_panel(&pn[k], &t, cols[k], ncols[k], o->by);
        if (k < o->nylabels) snprintf(pn[k].ylabel, sizeof pn[k].ylabel, "%s", o->ylabel[k]);
        struct plot_range yr;
        if (lines_range(&pn[k], 1, 1, &yr) < 0)
            err_die(EXIT_DATA, "%s: -y %s: no finite value to plot", rec_filename(r), o->y[k]);
        pn[k].a.y0 = yr.lo;
        pn[k].a.y1 = yr.hi;
    }
    struct plot_range xr;
    if (lines_range(pn, o->npanels, 0, &xr) < 0)
        err_die(EXIT_DATA, "%s: -x %s: no finite value to plot", rec_filename(r), o->x);
    char xlabel[300];
    if (o->xlabel)
        snprintf(xlabel, sizeof xlabel, "%s", o->xlabel);
    else
        name_with_unit(xlabel, sizeof xlabel, t.x.short_name, t.x.unit);
    report(o, pn, xr, xlabel);

    struct plot *p = plot_open(o->out, pg.width, pg.height, &e);
    if (!p) err_die(EXIT_DATA, "%s", e.msg);
    draw_figure(p, o, pn, &pg, xr, xlabel);
    if (plot_close(p, &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    plot_release();

    for (int k = 0; k < o->npanels; k++) {
        for (int i = 0; i < pn[k].nlines; i++) {
            free(pn[k].lines[i].x);
            free(pn[k].lines[i].y);
        }
        free(pn[k].lines);
        free(cols[k]);
    }
    for (int j = 0; j < t.ny; j++) {
        free(t.y[j].name);
        free(t.y[j].v);
    }
    for (int g = 0; g < t.ngroups; g++)
        free(t.groups[g]);
    free(t.x.name);
    free(t.y);
    free(t.x.v);
    free(t.group);
    rec_close(r);
}
