/* render: lat/lon maps of spheres.  See render.h. */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* UTF-8 */
#define ALPHA "\xce\xb1"
#define GAMMA "\xce\xb3"
#define DEG "\xc2\xb0"
#define MINUS "\xe2\x88\x92"
#define MICRO "\xc2\xb5"
#define DELTA_UC "\xce\x94"

double render_alpha_disk_deg(const struct sph_state *st)
{
    return st->pitch_deg - st->gamma_deg;
}

static const char *bar_label(enum sph_value v)
{
    return v == V_SPLA    ? "A-weighted level [dB(A) re 20 " MICRO "Pa]"
           : v == V_DELTA ? DELTA_UC "L = L1 " MINUS " L2 [dB]"
                          : "SPL [dB re 20 " MICRO "Pa]";
}

/* The two title lines of a panel. */
static void panel_title(const struct sph *s, const struct sph_state *st, enum sph_value v, char *l1,
                        char *l2, size_t size)
{
    const char *what = v == V_SPLA    ? (s->m ? "A-weighted" : "OASPL(A)")
                       : v == V_DELTA ? "difference"
                                      : (s->m ? "SPL" : "OASPL");
    if (s->m)
        snprintf(l1, size, "waypoint %lld, t = %.4g s: harmonic m = %lld, %.4g Hz, %s", st->wp,
                 st->t_s, s->m, s->f_Hz, what);
    else
        snprintf(l1, size, "waypoint %lld, t = %.4g s: all harmonics, %s", st->wp, st->t_s, what);
    snprintf(l2, size,
             "V = %.4g m/s, " ALPHA "_disk = %.3g" DEG " (pitch %.3g" DEG " " MINUS " " GAMMA
             " %.3g" DEG "), source %s, r = %.4g m",
             st->V_mps, render_alpha_disk_deg(st), st->pitch_deg, st->gamma_deg, s->source,
             s->radius_m);
}

/* One map: the raster (its columns from about lon -180 on, one more than the
 * grid so that both edges are covered), the frame, the side labels, the title. */
static int draw_panel(struct plot *p, const struct plot_axes *a, const struct sph *s,
                      const struct sph_state *st, const double *L, enum plot_cmap cmap,
                      struct plot_range r, enum sph_value v, double fs, struct err *e)
{
    double dlat = 180.0 / (s->nlat - 1), dlon = 360.0 / s->nlon;
    int nc = s->nlon + 1, js = s->nlon / 2;
    double *W = err_xrealloc(NULL, (size_t)s->nlat * nc * sizeof *W);
    for (int i = 0; i < s->nlat; i++)
        for (int c = 0; c < nc; c++)
            W[(size_t)i * nc + c] = L[(size_t)i * s->nlon + (js + c) % s->nlon];
    int rc = plot_raster(p, a, W, nc, s->nlat, js * dlon - 360, dlon, -90, dlat, cmap, r, e);
    free(W);
    if (rc) return -1;
    struct plot_ticks xt, yt;
    plot_ticks_step(-180, 180, a->width > 500 ? 45 : 90, &xt);
    plot_ticks_step(-90, 90, a->height > 250 ? 30 : 45, &yt);
    plot_axes_frame(p, a, &xt, &yt, "longitude [" DEG "]", "latitude [" DEG "]", fs);
    /* the sides, above the frame; the nose marked */
    static const struct {
        double lon;
        const char *name;
    } side[] = {{-180, "tail"}, {-90, "right"}, {0, "nose"}, {90, "left"}, {180, "tail"}};
    for (int q = 0; q < 5; q++) {
        double px, py;
        plot_axes_page(a, side[q].lon, 90, &px, &py);
        plot_text(p, px, py - 0.3 * fs, 0.85 * fs,
                  side[q].lon < -179  ? 0
                  : side[q].lon > 179 ? 1
                                      : 0.5,
                  1, 0, side[q].lon == 0, side[q].name);
    }
    plot_marker(p, a, 0, 90, PLOT_MARK_TRIANGLE_DOWN, 0.8 * fs, (struct plot_rgb){0, 0, 0},
                (struct plot_rgb){0, 0, 0});
    char l1[256], l2[256];
    panel_title(s, st, v, l1, l2, sizeof l1);
    plot_text(p, a->left + a->width / 2, a->top - 3.4 * fs, 1.05 * fs, 0.5, 1, 0, 1, l1);
    plot_text(p, a->left + a->width / 2, a->top - 2.1 * fs, 0.95 * fs, 0.5, 1, 0, 0, l2);
    return 0;
}

/* The levels of every panel, one after the other (malloc'd), and one range
 * for all in *r; NULL with e set. */
static double *panel_levels(const struct render_opts *o, const struct sph *const *s, int n,
                            struct plot_range *r, struct err *e)
{
    size_t total = 0;
    for (int i = 0; i < n; i++)
        total += sph_ndir(s[i]);
    double *L = err_xrealloc(NULL, total * sizeof *L);
    size_t off = 0;
    for (int i = 0; i < n; i++) {
        if (sph_levels(s[i], o->value, L + off, e)) {
            free(L);
            return NULL;
        }
        off += sph_ndir(s[i]);
    }
    *r = o->range;
    if (!o->fixed_range) {
        int rc = o->value == V_DELTA ? plot_range_symmetric(L, total, r)
                                     : plot_range_auto(L, total, 60, r);
        if (o->value == V_DELTA && r->hi > 20) /* nulls differ by hundreds of dB */
            *r = (struct plot_range){-20, 20};
        if (rc) {
            free(L);
            err_set(e, "%s: no finite level to draw", o->path);
            return NULL;
        }
    }
    return L;
}

int render_spheres(const struct render_opts *o, const struct sph *const *s,
                   const struct sph_state *const *st, int n, struct render_layout *lay,
                   struct err *e)
{
    if (n < 1 || n > RENDER_MAX_PANELS)
        return err_set(e, "%s: %d spheres to draw; a figure holds 1 to %d", o->path, n,
                       RENDER_MAX_PANELS);
    struct plot_range r;
    double *L = panel_levels(o, s, n, &r, e);
    if (!L) return -1;
    enum plot_cmap cmap = o->value == V_DELTA ? PLOT_CMAP_DIVERGING : PLOT_CMAP_SEQUENTIAL;
    int cols = o->cols > 0 ? o->cols : (int)ceil(sqrt((double)n));
    if (cols > n) cols = n;
    int rows = (n + cols - 1) / cols;
    /* panel: a 2:1 map with room for its title above and labels left/below */
    double fs = n == 1 ? 13 : 11;
    double mw = n == 1 ? 720 : 480, mh = mw / 2;
    double pad_l = 4.8 * fs, pad_t = 5.2 * fs, pad_b = 3.8 * fs, pad_r = 1.5 * fs;
    double pw = pad_l + mw + pad_r, ph = pad_t + mh + pad_b;
    double head = o->title ? 2.4 * fs : 0.5 * fs, bar_w = 9 * fs;
    double W = o->width > 0 ? o->width : cols * pw + bar_w;
    double H = o->height > 0 ? o->height : head + rows * ph;
    struct plot *p = plot_open(o->path, W, H, e);
    if (!p) {
        free(L);
        return -1;
    }
    /* fit the panels into the page as given */
    double sx = (W - bar_w) / (cols * pw), sy = (H - head) / (rows * ph);
    double sc = fmin(sx, sy);
    lay->n = n;
    size_t off = 0;
    for (int i = 0; i < n; i++) {
        int c = i % cols, rw = i / cols;
        struct plot_axes a = {c * pw * sc + pad_l * sc,
                              head + rw * ph * sc + pad_t * sc,
                              mw * sc,
                              mh * sc,
                              -180,
                              180,
                              -90,
                              90};
        plot_axes_equal(&a);
        lay->map[i] = a;
        if (draw_panel(p, &a, s[i], st[i], L + off, cmap, r, o->value, fs * sc, e)) {
            plot_discard(p);
            free(L);
            return -1;
        }
        off += sph_ndir(s[i]);
    }
    double bx = cols * pw * sc + 1.2 * fs, by = head + pad_t * sc,
           bh = rows * ph * sc - pad_t * sc - pad_b * sc, bw = 1.6 * fs;
    plot_colorbar(p, bx, by, bw, bh, cmap, r, NULL, bar_label(o->value), fs * fmin(1, sc * 1.2));
    lay->bar[0] = bx, lay->bar[1] = by, lay->bar[2] = bw, lay->bar[3] = bh;
    lay->range = r;
    lay->cmap = cmap;
    if (o->title) plot_text(p, W / 2, 0.6 * fs, 1.25 * fs, 0.5, 0, 0, 1, o->title);
    free(L);
    return plot_close(p, e);
}
