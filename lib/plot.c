/* plot: figures on cairo, PNG or SVG.  See plot.h. */
#include "plot.h"

#include "afile.h"

#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- figures ---- */

enum { FORMAT_PNG, FORMAT_SVG };

struct plot {
    struct afile out; /* a temporary renamed over the path by plot_close */
    int format;
    double width, height;
    cairo_surface_t *surface;
    cairo_t *cr;
};

static cairo_status_t write_fp(void *closure, const unsigned char *data, unsigned int length)
{
    return fwrite(data, 1, length, closure) == length ? CAIRO_STATUS_SUCCESS
                                                      : CAIRO_STATUS_WRITE_ERROR;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n > m && strcasecmp(s + n - m, suffix) == 0;
}

struct plot *plot_open(const char *path, double width, double height, struct err *e)
{
    int format;
    if (ends_with(path, ".png"))
        format = FORMAT_PNG;
    else if (ends_with(path, ".svg"))
        format = FORMAT_SVG;
    else {
        err_set(e, "%s: a figure is written as .png or .svg", path);
        return NULL;
    }
    if (!(width >= 16 && height >= 16 && width <= 20000 && height <= 20000)) {
        err_set(e, "%s: figure size %gx%g outside 16..20000", path, width, height);
        return NULL;
    }
    struct plot *p = err_xrealloc(NULL, sizeof *p);
    if (afile_open(&p->out, path, e)) {
        free(p);
        return NULL;
    }
    p->format = format;
    p->width = width;
    p->height = height;
    if (format == FORMAT_PNG)
        p->surface =
            cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(width), (int)ceil(height));
    else
        p->surface = cairo_svg_surface_create_for_stream(write_fp, p->out.fp, width, height);
    p->cr = cairo_create(p->surface);
    cairo_set_source_rgb(p->cr, 1, 1, 1);
    cairo_paint(p->cr);
    cairo_select_font_face(p->cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    if (cairo_status(p->cr) != CAIRO_STATUS_SUCCESS) {
        err_set(e, "%s: cairo: %s", path, cairo_status_to_string(cairo_status(p->cr)));
        plot_discard(p);
        return NULL;
    }
    return p;
}

static void plot_free(struct plot *p)
{
    cairo_destroy(p->cr);
    cairo_surface_destroy(p->surface);
    free(p);
}

void plot_discard(struct plot *p)
{
    if (!p) return;
    cairo_surface_finish(p->surface);
    afile_discard(&p->out);
    plot_free(p);
}

int plot_close(struct plot *p, struct err *e)
{
    cairo_status_t st = cairo_status(p->cr);
    if (st == CAIRO_STATUS_SUCCESS && p->format == FORMAT_PNG) {
        cairo_surface_flush(p->surface);
        st = cairo_surface_write_to_png_stream(p->surface, write_fp, p->out.fp);
    }
    cairo_surface_finish(p->surface);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(p->surface);
    int rc;
    if (st == CAIRO_STATUS_WRITE_ERROR && ferror(p->out.fp))
        rc = afile_close(&p->out, e); /* fails, with the reason (a full disk) */
    else if (st != CAIRO_STATUS_SUCCESS) {
        rc = err_set(e, "%s: cairo: %s", p->out.path, cairo_status_to_string(st));
        afile_discard(&p->out);
    } else
        rc = afile_close(&p->out, e);
    plot_free(p);
    return rc;
}

void plot_release(void)
{
    cairo_debug_reset_static_data();
    FcFini();
}

cairo_t *plot_cairo(struct plot *p)
{
    return p->cr;
}

/* ---- axes, text, frames ---- */

void plot_axes_equal(struct plot_axes *a)
{
    double sx = a->width / (a->x1 - a->x0), sy = a->height / (a->y1 - a->y0);
    if (sx > sy) {
        double w = sy * (a->x1 - a->x0);
        a->left += (a->width - w) / 2;
        a->width = w;
    } else {
        double h = sx * (a->y1 - a->y0);
        a->top += (a->height - h) / 2;
        a->height = h;
    }
}

void plot_axes_page(const struct plot_axes *a, double x, double y, double *px, double *py)
{
    *px = a->left + (x - a->x0) / (a->x1 - a->x0) * a->width;
    *py = a->top + (a->y1 - y) / (a->y1 - a->y0) * a->height;
}

static void set_font(cairo_t *cr, double size, int bold)
{
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

double plot_text_width(struct plot *p, double size, int bold, const char *utf8)
{
    cairo_text_extents_t te;
    set_font(p->cr, size, bold);
    cairo_text_extents(p->cr, utf8, &te);
    return te.x_advance;
}

void plot_text(struct plot *p, double x, double y, double size, double ax, double ay, double angle,
               int bold, const char *utf8)
{
    cairo_t *cr = p->cr;
    cairo_text_extents_t te;
    cairo_font_extents_t fe;
    cairo_save(cr);
    set_font(cr, size, bold);
    cairo_text_extents(cr, utf8, &te);
    cairo_font_extents(cr, &fe);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle);
    cairo_move_to(cr, -ax * te.x_advance, fe.ascent - ay * (fe.ascent + fe.descent));
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_show_text(cr, utf8);
    cairo_restore(cr);
}

void plot_axes_frame(struct plot *p, const struct plot_axes *a, const struct plot_ticks *xt,
                     const struct plot_ticks *yt, const char *xlabel, const char *ylabel,
                     double size)
{
    cairo_t *cr = p->cr;
    double tick = 0.45 * size, gap = 0.25 * size;
    char buf[64];
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(1, size / 12));
    cairo_rectangle(cr, a->left, a->top, a->width, a->height);
    cairo_stroke(cr);
    double widest = 0;
    for (int i = 0; xt && i < xt->n; i++) {
        double px, py;
        plot_axes_page(a, xt->v[i], a->y0, &px, &py);
        cairo_move_to(cr, px, py);
        cairo_line_to(cr, px, py + tick);
        cairo_stroke(cr);
        plot_tick_label(xt->v[i], xt->step, buf, sizeof buf);
        plot_text(p, px, py + tick + gap, size, 0.5, 0, 0, 0, buf);
    }
    for (int i = 0; yt && i < yt->n; i++) {
        double px, py;
        plot_axes_page(a, a->x0, yt->v[i], &px, &py);
        cairo_move_to(cr, px, py);
        cairo_line_to(cr, px - tick, py);
        cairo_stroke(cr);
        plot_tick_label(yt->v[i], yt->step, buf, sizeof buf);
        plot_text(p, px - tick - gap, py, size, 1, 0.5, 0, 0, buf);
        widest = fmax(widest, plot_text_width(p, size, 0, buf));
    }
    cairo_restore(cr);
    if (xlabel)
        plot_text(p, a->left + a->width / 2, a->top + a->height + tick + 2 * gap + 1.2 * size, size,
                  0.5, 0, 0, 0, xlabel);
    if (ylabel)
        plot_text(p, a->left - tick - 2 * gap - widest - 0.3 * size, a->top + a->height / 2, size,
                  0.5, 1, M_PI / 2, 0, ylabel);
}

/* ---- raster, colour bar ---- */

static uint32_t pixel(struct plot_rgb c)
{
    return 0xff000000u | (uint32_t)lround(c.r * 255) << 16 | (uint32_t)lround(c.g * 255) << 8 |
           (uint32_t)lround(c.b * 255);
}

/* Draws the nx x ny image, whose pixel (i, j) is colour(i, j), stretched onto
 * the page parallelogram x = x0 + i sx, y = y0 + j sy (flat, no smoothing),
 * clipped to the rectangle clip. */
static int draw_image(struct plot *p, int nx, int ny, const double *v, enum plot_cmap map,
                      struct plot_range r, double x0, double sx, double y0, double sy,
                      const double clip[4], struct err *e)
{
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, nx, ny);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return err_set(e, "plot: a %d x %d grid is too large for an image", nx, ny);
    }
    cairo_surface_flush(img);
    unsigned char *data = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    for (int j = 0; j < ny; j++) {
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)j * stride);
        for (int i = 0; i < nx; i++)
            row[i] = pixel(plot_cmap_rgb(map, plot_range_t(r, v[(size_t)j * nx + i])));
    }
    cairo_surface_mark_dirty(img);
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, clip[0], clip[1], clip[2], clip[3]);
    cairo_clip(cr);
    cairo_translate(cr, x0, y0);
    cairo_scale(cr, sx, sy);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_rectangle(cr, 0, 0, nx, ny);
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_surface_destroy(img);
    return 0;
}

int plot_raster(struct plot *p, const struct plot_axes *a, const double *v, int nx, int ny,
                double xc0, double dx, double yc0, double dy, enum plot_cmap map,
                struct plot_range r, struct err *e)
{
    if (nx < 1 || ny < 1 || nx > 32767 || ny > 32767)
        return err_set(e, "plot: a %d x %d grid is too large for an image", nx, ny);
    double px0, py0, px1, py1;
    plot_axes_page(a, xc0 - dx / 2, yc0 - dy / 2, &px0, &py0);
    plot_axes_page(a, xc0 + dx / 2, yc0 + dy / 2, &px1, &py1);
    double clip[4] = {a->left, a->top, a->width, a->height};
    return draw_image(p, nx, ny, v, map, r, px0, px1 - px0, py0, py1 - py0, clip, e);
}

void plot_colorbar(struct plot *p, double left, double top, double width, double height,
                   enum plot_cmap map, struct plot_range r, const struct plot_ticks *t,
                   const char *label, double size)
{
    /* one row of the image per page unit of height, value at its centre */
    int n = (int)ceil(height);
    if (n < 2) n = 2;
    double *v = err_xrealloc(NULL, sizeof *v * (size_t)n);
    for (int j = 0; j < n; j++)
        v[j] = r.hi - (j + 0.5) / n * (r.hi - r.lo);
    double clip[4] = {left, top, width, height};
    struct err e;
    draw_image(p, 1, n, v, map, r, left, width, top, height / n, clip, &e);
    free(v);
    struct plot_ticks own;
    if (!t) {
        plot_ticks_nice(r.lo, r.hi, 7, &own);
        t = &own;
    }
    cairo_t *cr = p->cr;
    double tick = 0.45 * size, gap = 0.25 * size, widest = 0;
    char buf[64];
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, fmax(1, size / 12));
    cairo_rectangle(cr, left, top, width, height);
    cairo_stroke(cr);
    for (int i = 0; i < t->n; i++) {
        double y = top + (r.hi - t->v[i]) / (r.hi - r.lo) * height;
        cairo_move_to(cr, left + width, y);
        cairo_line_to(cr, left + width + tick, y);
        cairo_stroke(cr);
        plot_tick_label(t->v[i], t->step, buf, sizeof buf);
        plot_text(p, left + width + tick + gap, y, size, 0, 0.5, 0, 0, buf);
        widest = fmax(widest, plot_text_width(p, size, 0, buf));
    }
    cairo_restore(cr);
    if (label)
        plot_text(p, left + width + tick + 2 * gap + widest + 0.3 * size, top + height / 2, size,
                  0.5, 0, M_PI / 2, 0, label);
}

/* ---- lines and markers ---- */

void plot_line(struct plot *p, const struct plot_axes *a, const double *x, const double *y, int n,
               struct plot_rgb colour, double width, int closed)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_rectangle(cr, a->left, a->top, a->width, a->height);
    cairo_clip(cr);
    cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
    cairo_set_line_width(cr, width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    int pen = 0, unbroken = 1;
    for (int i = 0; i < n; i++) {
        if (isnan(x[i]) || isnan(y[i])) {
            pen = 0;
            unbroken = 0;
            continue;
        }
        double px, py;
        plot_axes_page(a, x[i], y[i], &px, &py);
        if (pen)
            cairo_line_to(cr, px, py);
        else
            cairo_move_to(cr, px, py);
        pen = 1;
    }
    if (closed && unbroken && n > 2) cairo_close_path(cr);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void plot_marker(struct plot *p, const struct plot_axes *a, double x, double y,
                 enum plot_marker kind, double size, struct plot_rgb fill, struct plot_rgb edge)
{
    cairo_t *cr = p->cr;
    double px, py, h = size / 2;
    plot_axes_page(a, x, y, &px, &py);
    cairo_save(cr);
    cairo_set_line_width(cr, fmax(1, size / 8));
    switch (kind) {
    case PLOT_MARK_CIRCLE: cairo_arc(cr, px, py, h, 0, 2 * M_PI); break;
    case PLOT_MARK_SQUARE: cairo_rectangle(cr, px - h, py - h, size, size); break;
    case PLOT_MARK_TRIANGLE_DOWN:
        cairo_move_to(cr, px - h, py - h);
        cairo_line_to(cr, px + h, py - h);
        cairo_line_to(cr, px, py + h);
        cairo_close_path(cr);
        break;
    case PLOT_MARK_CROSS:
        cairo_move_to(cr, px - h, py - h);
        cairo_line_to(cr, px + h, py + h);
        cairo_move_to(cr, px - h, py + h);
        cairo_line_to(cr, px + h, py - h);
        cairo_set_source_rgb(cr, edge.r, edge.g, edge.b);
        cairo_stroke(cr);
        cairo_restore(cr);
        return;
    }
    cairo_set_source_rgb(cr, fill.r, fill.g, fill.b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, edge.r, edge.g, edge.b);
    cairo_stroke(cr);
    cairo_restore(cr);
}
