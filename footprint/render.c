/* render: the map figure.  See render.h. */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct plot_rgb black = {0, 0, 0}, white = {1, 1, 1}, track_red = {0.80, 0.05, 0.10};

/* The data window: the extent asked for, or the raster's cells. */
static void window(const struct render_in *in, double win[4])
{
    const struct contour_grid *g = in->grid;
    if (in->extent) {
        memcpy(win, in->extent, 4 * sizeof *win);
        return;
    }
    win[0] = g->x0 - g->dx / 2, win[1] = g->x0 + (g->nx - 0.5) * g->dx;
    win[2] = g->y0 - g->dy / 2, win[3] = g->y0 + (g->ny - 0.5) * g->dy;
}

/* The axes take what the margins leave, at equal scales; without a height
 * the page is as tall as the map needs (between 0.3 and 2 widths). */
void render_page(const struct render_in *in, struct render_page *pg)
{
    double win[4];
    window(in, win);
    pg->width = in->width > 0 ? in->width : 1000;
    pg->font = fmax(8, pg->width / 70);
    double fs = pg->font, left = 6 * fs, right = 9 * fs, top = 3.2 * fs, bottom = 4 * fs;
    double aw = pg->width - left - right, aspect = (win[3] - win[2]) / (win[1] - win[0]);
    pg->height = in->height > 0
                     ? in->height
                     : ceil(fmin(2 * pg->width, fmax(0.3 * pg->width, top + bottom + aw * aspect)));
    pg->axes = (struct plot_axes){left,   top,    aw,     fmax(16, pg->height - top - bottom),
                                  win[0], win[1], win[2], win[3]};
    plot_axes_equal(&pg->axes);
    const struct plot_axes *a = &pg->axes;
    double bar_h = fmax(a->height, 6 * fs);
    pg->bar[0] = a->left + a->width + 1.5 * fs;
    pg->bar[1] = a->top + (a->height - bar_h) / 2;
    pg->bar[2] = 1.2 * fs;
    pg->bar[3] = bar_h;
}

/* Text on a white box, readable over any colour of the map. */
static void boxed_text(struct plot *p, double px, double py, double size, int bold,
                       const char *text)
{
    double w = plot_text_width(p, size, bold, text);
    cairo_t *cr = plot_cairo(p);
    cairo_save(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, px - w / 2 - 0.2 * size, py - 0.65 * size, w + 0.4 * size, 1.3 * size);
    cairo_fill(cr);
    cairo_restore(cr);
    plot_text(p, px, py, size, 0.5, 0.5, 0, bold, text);
}

static int inside_window(const struct plot_axes *a, double x, double y)
{
    return x >= a->x0 && x <= a->x1 && y >= a->y0 && y <= a->y1;
}

static void draw_buildings(struct plot *p, const struct render_page *pg,
                           const struct scene_outlines *s)
{
    char buf[48];
    for (int b = 0; s && b < s->n; b++) {
        const struct outline *o = &s->b[b];
        plot_line(p, &pg->axes, o->x, o->y, o->n, black, fmax(1, pg->font / 9), 1);
        double cx, cy, px, py;
        outline_centroid(o, &cx, &cy);
        if (!inside_window(&pg->axes, cx, cy)) continue;
        plot_axes_page(&pg->axes, cx, cy, &px, &py);
        snprintf(buf, sizeof buf, "%g m", o->height_m);
        boxed_text(p, px, py, 0.75 * pg->font, 0, buf);
    }
}

/* Level lines; each level is labelled at the middle of its longest line. */
static void draw_contours(struct plot *p, const struct render_page *pg, const struct render_in *in)
{
    for (int l = 0; l < in->nlevels; l++) {
        struct contour_set set;
        contour_lines(in->grid, in->levels[l], &set);
        int longest = -1;
        for (int k = 0; k < set.n; k++) {
            plot_line(p, &pg->axes, set.p[k].x, set.p[k].y, set.p[k].n, black,
                      fmax(0.8, pg->font / 14), set.p[k].closed);
            if (longest < 0 || set.p[k].n > set.p[longest].n) longest = k;
        }
        if (longest >= 0) {
            const struct polyline *q = &set.p[longest];
            double x = q->x[q->n / 2], y = q->y[q->n / 2], px, py;
            if (inside_window(&pg->axes, x, y)) {
                char buf[32];
                snprintf(buf, sizeof buf, "%g", in->levels[l]);
                plot_axes_page(&pg->axes, x, y, &px, &py);
                boxed_text(p, px, py, 0.7 * pg->font, 0, buf);
            }
        }
        contour_set_free(&set);
    }
}

static void draw_regions(struct plot *p, const struct render_page *pg, const struct render_in *in)
{
    cairo_t *cr = plot_cairo(p);
    for (int k = 0; k < in->nregions; k++) {
        const struct region *r = &in->regions[k];
        double x[4] = {r->x0, r->x1, r->x1, r->x0}, y[4] = {r->y0, r->y0, r->y1, r->y1};
        double dash[2] = {0.6 * pg->font, 0.4 * pg->font}, px, py;
        cairo_set_dash(cr, dash, 2, 0);
        plot_line(p, &pg->axes, x, y, 4, white, fmax(1.5, pg->font / 7), 1);
        cairo_set_dash(cr, dash, 2, dash[0]);
        plot_line(p, &pg->axes, x, y, 4, black, fmax(1.5, pg->font / 7), 1);
        cairo_set_dash(cr, NULL, 0, 0);
        if (inside_window(&pg->axes, r->x0, r->y1)) {
            plot_axes_page(&pg->axes, r->x0, r->y1, &px, &py);
            plot_text(p, px + 0.3 * pg->font, py + 0.3 * pg->font, 0.8 * pg->font, 0, 0, 0, 1,
                      r->name);
        }
    }
}

static void draw_track(struct plot *p, const struct render_page *pg, const struct render_in *in)
{
    const struct track *t = in->track;
    if (!t) return;
    plot_line(p, &pg->axes, t->x, t->y, t->n, track_red, fmax(1.5, pg->font / 7), 0);
    for (int i = 0; i < t->n; i++)
        if (inside_window(&pg->axes, t->x[i], t->y[i]))
            plot_marker(p, &pg->axes, t->x[i], t->y[i], PLOT_MARK_CIRCLE, 0.35 * pg->font, white,
                        track_red);
    int s = in->source;
    if (s >= 0 && inside_window(&pg->axes, t->x[s], t->y[s])) {
        double px, py;
        char buf[64];
        plot_marker(p, &pg->axes, t->x[s], t->y[s], PLOT_MARK_TRIANGLE_DOWN, 1.1 * pg->font,
                    track_red, black);
        plot_axes_page(&pg->axes, t->x[s], t->y[s], &px, &py);
        snprintf(buf, sizeof buf, "source, z = %.0f m", t->z[s]);
        plot_text(p, px + 0.8 * pg->font, py - 0.6 * pg->font, 0.8 * pg->font, 0, 1, 0, 1, buf);
    }
}

int render_map(const struct render_in *in, struct err *e)
{
    const struct contour_grid *g = in->grid;
    struct render_page pg;
    render_page(in, &pg);
    const struct plot_axes *a = &pg.axes;
    struct plot *p = plot_open(in->path, pg.width, pg.height, e);
    if (!p) return -1;
    if (plot_raster(p, a, g->v, g->nx, g->ny, g->x0, g->dx, g->y0, g->dy, in->map, in->range, e)) {
        plot_discard(p);
        return -1;
    }
    draw_buildings(p, &pg, in->scene);
    draw_contours(p, &pg, in);
    draw_regions(p, &pg, in);
    draw_track(p, &pg, in);
    struct plot_ticks xt, yt;
    plot_ticks_nice(a->x0, a->x1, (int)fmax(2, a->width / (7 * pg.font)), &xt);
    plot_ticks_nice(a->y0, a->y1, (int)fmax(2, a->height / (4 * pg.font)), &yt);
    plot_axes_frame(p, a, &xt, &yt, "x [m]", "y [m]", 0.85 * pg.font);
    plot_colorbar(p, pg.bar[0], pg.bar[1], pg.bar[2], pg.bar[3], in->map, in->range, NULL,
                  in->bar_label, 0.85 * pg.font);
    if (in->title) plot_text(p, pg.width / 2, 0.8 * pg.font, pg.font, 0.5, 0, 0, 1, in->title);
    return plot_close(p, e);
}
