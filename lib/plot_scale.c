/* plot_scale: the colour maps, the ranges of values they span, and the
 * axes' ticks and tick labels, without cairo.  See plot.h. */
#include "plot.h"

#include "num.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const struct plot_rgb plot_nodata = {0.5, 0.5, 0.5};

/* ---- colour maps ---- */

/* The sequential map: 33 knots at t = k/32, sampled (linearly between the two
 * neighbouring entries) from the published 256-entry viridis table (van der
 * Walt, Smith and Firing, matplotlib, CC0), joined by Catmull-Rom cubics.  The
 * fit is within 0.0021 (half a step of 8-bit colour) of every published entry. */
static const double viridis_knots[33][3] = {
    {0.267004, 0.004874, 0.329415}, {0.276987, 0.050151, 0.375542}, {0.282302, 0.094624, 0.417024},
    {0.282902, 0.135449, 0.453035}, {0.278919, 0.174879, 0.482972}, {0.270788, 0.213324, 0.506643},
    {0.259266, 0.250672, 0.524378}, {0.245374, 0.286704, 0.536971}, {0.230223, 0.321297, 0.545488},
    {0.214836, 0.354470, 0.551027}, {0.199995, 0.386377, 0.554533}, {0.186132, 0.417256, 0.556682},
    {0.173302, 0.447386, 0.557850}, {0.161265, 0.477036, 0.558125}, {0.149668, 0.506440, 0.557329},
    {0.138415, 0.535767, 0.555090}, {0.128148, 0.565107, 0.550893}, {0.120875, 0.594465, 0.544158},
    {0.120325, 0.623765, 0.534308}, {0.130961, 0.652859, 0.520817}, {0.155378, 0.681539, 0.503240},
    {0.192974, 0.709556, 0.481231}, {0.241467, 0.736626, 0.454543}, {0.298636, 0.762445, 0.423019},
    {0.362859, 0.786695, 0.386589}, {0.432985, 0.809056, 0.345271}, {0.508094, 0.829231, 0.299221},
    {0.587266, 0.846982, 0.248871}, {0.669358, 0.862217, 0.195444}, {0.752867, 0.875089, 0.142650},
    {0.835913, 0.886110, 0.102462}, {0.916550, 0.896130, 0.100822}, {0.993248, 0.906157, 0.143936},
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
    if (k >= K - 1) k = K - 2;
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
    if (isnan(t)) return plot_nodata;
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
    if (!(raw > 0) || !isfinite(raw)) return 1;
    double mag = pow(10, floor(log10(raw)));
    static const double mult[] = {1, 2, 5, 10};
    for (int i = 0; i < 4; i++)
        if (mult[i] * mag >= raw * (1 - 1e-9)) return mult[i] * mag;
    return 10 * mag;
}

static int finite_extent(const double *v, size_t n, double *lo, double *hi)
{
    int any = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i])) continue;
        if (!any || v[i] < *lo) *lo = v[i];
        if (!any || v[i] > *hi) *hi = v[i];
        any = 1;
    }
    return any;
}

int plot_range_auto(const double *v, size_t n, double span_max, struct plot_range *r)
{
    double lo = 0, hi = 0;
    if (!finite_extent(v, n, &lo, &hi)) return -1;
    if (span_max > 0 && hi - lo > span_max) lo = hi - span_max;
    if (hi - lo <= 0) {
        r->lo = lo - 1;
        r->hi = hi + 1;
        return 0;
    }
    double step = nice_step((hi - lo) / 6);
    r->lo = floor(lo / step + 1e-9) * step;
    r->hi = ceil(hi / step - 1e-9) * step;
    if (!(r->hi > r->lo)) r->hi = r->lo + step;
    return 0;
}

int plot_range_symmetric(const double *v, size_t n, struct plot_range *r)
{
    double lo = 0, hi = 0;
    if (!finite_extent(v, n, &lo, &hi)) return -1;
    double a = fmax(fabs(lo), fabs(hi));
    if (a == 0) a = 1;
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
    if (!(step > 0) || !(hi >= lo) || !isfinite(lo) || !isfinite(hi)) return;
    double k0 = ceil(lo / step - 1e-9);
    for (double k = k0; t->n < PLOT_MAX_TICKS; k++) {
        double v = k * step;
        if (v > hi + 1e-9 * step) break;
        t->v[t->n++] = fabs(v) < 1e-12 * step ? 0 : v;
    }
}

void plot_ticks_nice(double lo, double hi, int target, struct plot_ticks *t)
{
    if (target < 1) target = 1;
    plot_ticks_step(lo, hi, nice_step((hi - lo) / target), t);
}

void plot_tick_label(double v, double step, char *buf, size_t size)
{
    int d = 0;
    while (d < 6 &&
           fabs(step * pow(10, d) - nearbyint(step * pow(10, d))) > 1e-6 * step * pow(10, d))
        d++;
    double shown = nearbyint(v * pow(10, d)) / pow(10, d);
    if (shown == 0) shown = 0; /* no "-0" */
    snprintf(buf, size, "%.*f", d, shown);
}
