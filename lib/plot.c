/* plot: figures on cairo, PNG or SVG.  See plot.h. */
#include "plot.h"

#include "afile.h"
#include "num.h"

#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

const struct plot_rgb plot_nodata = {0.5, 0.5, 0.5};

/* ---- colour maps ---- */

/* The sequential map: 33 knots at t = k/32, sampled (linearly between the two
 * neighbouring entries) from the published 256-entry viridis table (van der
 * Walt, Smith and Firing, matplotlib, CC0), joined by Catmull-Rom cubics.  The
 * fit is within 0.0021 (half a step of 8-bit colour) of every published entry. */
static const double viridis_knots[33][3] = {
    {0.267004, 0.004874, 0.329415}, {0.276987, 0.050151, 0.375542},
    {0.282302, 0.094624, 0.417024}, {0.282902, 0.135449, 0.453035},
    {0.278919, 0.174879, 0.482972}, {0.270788, 0.213324, 0.506643},
    {0.259266, 0.250672, 0.524378}, {0.245374, 0.286704, 0.536971},
    {0.230223, 0.321297, 0.545488}, {0.214836, 0.354470, 0.551027},
    {0.199995, 0.386377, 0.554533}, {0.186132, 0.417256, 0.556682},
    {0.173302, 0.447386, 0.557850}, {0.161265, 0.477036, 0.558125},
    {0.149668, 0.506440, 0.557329}, {0.138415, 0.535767, 0.555090},
    {0.128148, 0.565107, 0.550893}, {0.120875, 0.594465, 0.544158},
    {0.120325, 0.623765, 0.534308}, {0.130961, 0.652859, 0.520817},
    {0.155378, 0.681539, 0.503240}, {0.192974, 0.709556, 0.481231},
    {0.241467, 0.736626, 0.454543}, {0.298636, 0.762445, 0.423019},
    {0.362859, 0.786695, 0.386589}, {0.432985, 0.809056, 0.345271},
    {0.508094, 0.829231, 0.299221}, {0.587266, 0.846982, 0.248871},
    {0.669358, 0.862217, 0.195444}, {0.752867, 0.875089, 0.142650},
    {0.835913, 0.886110, 0.102462}, {0.916550, 0.896130, 0.100822},
    {0.993248, 0.906157, 0.143936},
};

static double clamp01(double x)
{
    return x < 0 ? 0 : x > 1 ? 1 : x;
}

static struct plot_rgb sequential(double t)
{
    const int K = 33;
    double s = t * (K - 1);
    int k = (int)s;
    if (k >= K - 1)
        k = K - 2;
    double u = s - k, c[3];
    /* Catmull-Rom: Hermite cubics with central-difference tangents
     * (one-sided at the ends). */
    double h00 = (2 * u - 3) * u * u + 1, h10 = ((u - 2) * u + 1) * u, h01 = (3 - 2 * u) * u * u,
           h11 = (u - 1) * u * u;
    for (int ch = 0; ch < 3; ch++) {
        double p1 = viridis_knots[k][ch], p2 = viridis_knots[k + 1][ch];
        double m1 = k > 0 ? (p2 - viridis_knots[k - 1][ch]) / 2 : p2 - p1;
        double m2 = k + 2 < K ? (viridis_knots[k + 2][ch] - p1) / 2 : p2 - p1;
        c[ch] = clamp01(h00 * p1 + h10 * m1 + h01 * p2 + h11 * m2);
    }
    return (struct plot_rgb){c[0], c[1], c[2]};
}

/* CIELAB (D65) to sRGB: the CIE inverse of f, the XYZ-to-linear-sRGB matrix
 * of IEC 61966-2-1 and its transfer function. */
static double lab_finv(double t)
{
    const double d = 6.0 / 29.0;
    return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29.0);
}

static double srgb_gamma(double c)
{
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

static struct plot_rgb lab_to_rgb(double L, double a, double b)
{
    double fy = (L + 16) / 116, fx = fy + a / 500, fz = fy - b / 200;
    double X = 0.95047 * lab_finv(fx), Y = lab_finv(fy), Z = 1.08883 * lab_finv(fz);
    double r = 3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z;
    double g = -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z;
    double bl = 0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z;
    return (struct plot_rgb){clamp01(srgb_gamma(r)), clamp01(srgb_gamma(g)),
                             clamp01(srgb_gamma(bl))};
}

/* The diverging map, in CIELAB: from the middle (L* 95, neutral) the lightness
 * falls and the chroma grows linearly to L* 40, C* 55 at both ends, at the
 * hue 285 deg (blue) below the middle and 40 deg (red) above.  Both ends are
 * inside the sRGB gamut, so the two halves mirror each other in lightness. */
static struct plot_rgb diverging(double t)
{
    const double L_mid = 95, L_end = 40, C_end = 55;
    const double h_lo = 285 * M_PI / 180, h_hi = 40 * M_PI / 180;
    double s = 2 * t - 1, m = fabs(s), h = s < 0 ? h_lo : h_hi;
    double L = L_mid - (L_mid - L_end) * m, C = C_end * m;
    return lab_to_rgb(L, C * cos(h), C * sin(h));
}

struct plot_rgb plot_cmap_rgb(enum plot_cmap map, double t)
{
    if (isnan(t))
        return plot_nodata;
    t = clamp01(t);
    return map == PLOT_CMAP_DIVERGING ? diverging(t) : sequential(t);
}

/* ---- ranges and ticks ---- */

double plot_range_t(struct plot_range r, double v)
{
    return (v - r.lo) / (r.hi - r.lo);
}

int plot_range_parse(const char *s, struct plot_range *r, struct err *e)
{
    const char *colon = strchr(s, ':');
    double lo, hi;
    if (!colon || num_parse_double(s, (size_t)(colon - s), &lo) != NUM_OK ||
        num_parse_double(colon + 1, strlen(colon + 1), &hi) != NUM_OK)
        return err_set(e, "'%s' is not a range LO:HI", s);
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
        return err_set(e, "range '%s': LO and HI must be finite and LO < HI", s);
    r->lo = lo;
    r->hi = hi;
    return 0;
}

/* The nice step (1, 2 or 5 times a power of ten) no smaller than raw. */
static double nice_step(double raw)
{
    if (!(raw > 0) || !isfinite(raw))
        return 1;
    double mag = pow(10, floor(log10(raw)));
    static const double mult[] = {1, 2, 5, 10};
    for (int i = 0; i < 4; i++)
        if (mult[i] * mag >= raw * (1 - 1e-9))
            return mult[i] * mag;
    return 10 * mag;
}

static int finite_extent(const double *v, size_t n, double *lo, double *hi)
{
    int any = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i]))
            continue;
        if (!any || v[i] < *lo)
            *lo = v[i];
        if (!any || v[i] > *hi)
            *hi = v[i];
        any = 1;
    }
    return any;
}

int plot_range_auto(const double *v, size_t n, double span_max, struct plot_range *r)
{
    double lo = 0, hi = 0;
    if (!finite_extent(v, n, &lo, &hi))
        return -1;
    if (span_max > 0 && hi - lo > span_max)
        lo = hi - span_max;
    if (hi - lo <= 0) {
        r->lo = lo - 1;
        r->hi = hi + 1;
        return 0;
    }
    double step = nice_step((hi - lo) / 6);
    r->lo = floor(lo / step + 1e-9) * step;
    r->hi = ceil(hi / step - 1e-9) * step;
    if (!(r->hi > r->lo))
        r->hi = r->lo + step;
    return 0;
}

int plot_range_symmetric(const double *v, size_t n, struct plot_range *r)
{
    double lo = 0, hi = 0;
    if (!finite_extent(v, n, &lo, &hi))
        return -1;
    double a = fmax(fabs(lo), fabs(hi));
    if (a == 0)
        a = 1;
    double step = nice_step(a / 5);
    a = ceil(a / step - 1e-9) * step;
    r->lo = -a;
    r->hi = a;
    return 0;
}

void plot_ticks_step(double lo, double hi, double step, struct plot_ticks *t)
{
    t->n = 0;
    t->step = step;
    if (!(step > 0) || !(hi >= lo) || !isfinite(lo) || !isfinite(hi))
        return;
    double k0 = ceil(lo / step - 1e-9);
    for (double k = k0; t->n < PLOT_MAX_TICKS; k++) {
        double v = k * step;
        if (v > hi + 1e-9 * step)
            break;
        t->v[t->n++] = fabs(v) < 1e-12 * step ? 0 : v;
    }
}

void plot_ticks_nice(double lo, double hi, int target, struct plot_ticks *t)
{
    if (target < 1)
        target = 1;
    plot_ticks_step(lo, hi, nice_step((hi - lo) / target), t);
}

void plot_tick_label(double v, double step, char *buf, size_t size)
{
    int d = 0;
    while (d < 6 && fabs(step * pow(10, d) - nearbyint(step * pow(10, d))) > 1e-6 * step * pow(10, d))
        d++;
    double shown = nearbyint(v * pow(10, d)) / pow(10, d);
    if (shown == 0)
        shown = 0; /* no "-0" */
    snprintf(buf, size, "%.*f", d, shown);
}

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
        p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(width),
                                                (int)ceil(height));
    else
        p->surface = cairo_svg_surface_create_for_stream(write_fp, p->out.fp, width, height);
    p->cr = cairo_create(p->surface);
    cairo_set_source_rgb(p->cr, 1, 1, 1);
    cairo_paint(p->cr);
    cairo_select_font_face(p->cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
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
    if (!p)
        return;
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
    if (st == CAIRO_STATUS_SUCCESS)
        st = cairo_surface_status(p->surface);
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

void plot_text(struct plot *p, double x, double y, double size, double ax, double ay,
               double angle, int bold, const char *utf8)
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
        plot_text(p, a->left + a->width / 2, a->top + a->height + tick + 2 * gap + 1.2 * size,
                  size, 0.5, 0, 0, 0, xlabel);
    if (ylabel)
        plot_text(p, a->left - tick - 2 * gap - widest - 0.3 * size, a->top + a->height / 2,
                  size, 0.5, 1, M_PI / 2, 0, ylabel);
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
    if (n < 2)
        n = 2;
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
    if (closed && unbroken && n > 2)
        cairo_close_path(cr);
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
