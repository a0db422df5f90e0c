/* test_plot: colour maps against the published viridis table and CIELAB,
 * ticks and ranges against hand-worked cases, and figures read back from the
 * PNG they were written to (pixel by pixel).
 *
 * Tolerances: the viridis fit must be within 0.003 of published entries that
 * are not its knots (the fit's error, 0.0021, plus rounding); pixels are 8-bit,
 * so a drawn colour must be within 1/255 (plus rounding, 1.5/255) of the colour
 * asked for. */
#include "check.h"
#include "pngread.h"
#include "plot.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Published viridis entries (index of 256, r, g, b) halfway between knots. */
static const double viridis_check[][4] = {
    {4, 0.272594, 0.025563, 0.353093},   {20, 0.283197, 0.115680, 0.436115},
    {36, 0.275191, 0.194905, 0.496005},  {52, 0.252194, 0.269783, 0.531579},
    {68, 0.221989, 0.339161, 0.548752},  {84, 0.192357, 0.403199, 0.555836},
    {100, 0.166617, 0.463708, 0.558119}, {116, 0.143343, 0.522773, 0.556295},
    {132, 0.123463, 0.581687, 0.547445}, {148, 0.124780, 0.640461, 0.527068},
    {164, 0.175707, 0.697900, 0.491033}, {180, 0.274149, 0.751988, 0.436601},
    {196, 0.404001, 0.800275, 0.362552}, {212, 0.555484, 0.840254, 0.269281},
    {228, 0.720391, 0.870350, 0.162603}, {244, 0.886271, 0.892374, 0.095374},
};

/* sRGB to CIELAB (D65), written from the definitions (the inverse direction
 * of what plot.c does). */
static void rgb_to_lab(struct plot_rgb c, double lab[3])
{
    double v[3] = {c.r, c.g, c.b}, lin[3];
    for (int i = 0; i < 3; i++)
        lin[i] = v[i] <= 0.04045 ? v[i] / 12.92 : pow((v[i] + 0.055) / 1.055, 2.4);
    double X = 0.4124564 * lin[0] + 0.3575761 * lin[1] + 0.1804375 * lin[2];
    double Y = 0.2126729 * lin[0] + 0.7151522 * lin[1] + 0.0721750 * lin[2];
    double Z = 0.0193339 * lin[0] + 0.1191920 * lin[1] + 0.9503041 * lin[2];
    double w[3] = {X / 0.95047, Y, Z / 1.08883}, f[3];
    for (int i = 0; i < 3; i++)
        f[i] = w[i] > 216.0 / 24389 ? cbrt(w[i]) : (24389.0 / 27 * w[i] + 16) / 116;
    lab[0] = 116 * f[1] - 16;
    lab[1] = 500 * (f[0] - f[1]);
    lab[2] = 200 * (f[1] - f[2]);
}

static void test_sequential(void)
{
    double worst = 0;
    for (size_t i = 0; i < sizeof viridis_check / sizeof viridis_check[0]; i++) {
        struct plot_rgb c = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, viridis_check[i][0] / 255);
        worst = fmax(worst,
                     fmax(fabs(c.r - viridis_check[i][1]),
                          fmax(fabs(c.g - viridis_check[i][2]), fabs(c.b - viridis_check[i][3]))));
    }
    CHECK_NEAR(worst, 0, 0.003, "viridis fit within 0.003 of 16 published entries off its knots");
    struct plot_rgb c0 = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 0),
                    c1 = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 1);
    CHECK(fabs(c0.r - 0.267004) < 1e-9 && fabs(c0.b - 0.329415) < 1e-9,
          "t = 0 is viridis' first entry");
    CHECK(fabs(c1.r - 0.993248) < 1e-9 && fabs(c1.g - 0.906157) < 1e-9,
          "t = 1 is viridis' last entry");
    struct plot_rgb below = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, -3),
                    above = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 7);
    CHECK(below.r == c0.r && above.g == c1.g, "t outside [0, 1] is clamped");
    struct plot_rgb nd = plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, NAN);
    CHECK(nd.r == plot_nodata.r && nd.g == plot_nodata.g && nd.b == plot_nodata.b,
          "NaN is the no-data colour");

    /* perceptual order: viridis was designed with lightness J' linear in
     * CAM02-UCS; in CIELAB its L* is linear in t to about 1.3 units.  Check
     * that L* rises strictly and stays within 2 units of the straight line
     * between its ends (65 samples). */
    int rising = 1;
    double prevL = -1, worstL = 0, lab0[3], lab1[3];
    rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 0), lab0);
    rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 1), lab1);
    for (int k = 0; k <= 64; k++) {
        double lab[3];
        rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, k / 64.0), lab);
        if (!(lab[0] > prevL)) rising = 0;
        prevL = lab[0];
        worstL = fmax(worstL, fabs(lab[0] - (lab0[0] + (lab1[0] - lab0[0]) * k / 64.0)));
    }
    CHECK(rising, "the sequential map's CIELAB lightness rises strictly (65 samples)");
    char what[120];
    snprintf(what, sizeof what, "its lightness is linear in t within 2 L* (off by %.2f at most)",
             worstL);
    CHECK(worstL < 2, what);
    double l0[3], l1[3];
    rgb_to_lab(c0, l0);
    rgb_to_lab(c1, l1);
    CHECK(l1[0] - l0[0] > 60, "it spans more than 60 units of lightness");
}

static void test_diverging(void)
{
    int symmetric = 1, monotone = 1;
    double prev = 200;
    for (int k = 0; k <= 32; k++) {
        double a[3], b[3];
        rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_DIVERGING, 0.5 + k / 64.0), a);
        rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_DIVERGING, 0.5 - k / 64.0), b);
        if (fabs(a[0] - b[0]) > 0.5) symmetric = 0;
        if (!(a[0] < prev + 1e-9)) monotone = 0;
        prev = a[0];
    }
    CHECK(symmetric, "diverging map: lightness at 1/2 +- s equal within 0.5 L*");
    CHECK(monotone, "diverging map: lightness falls from the middle to the ends");
    double mid[3], lo[3], hi[3];
    rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_DIVERGING, 0.5), mid);
    rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_DIVERGING, 0), lo);
    rgb_to_lab(plot_cmap_rgb(PLOT_CMAP_DIVERGING, 1), hi);
    CHECK(fabs(mid[1]) < 0.5 && fabs(mid[2]) < 0.5 && mid[0] > 90, "its middle is a light neutral");
    CHECK_NEAR(lo[0], 40, 0.5, "its low end has L* 40 (inside the gamut: no clipping)");
    CHECK_NEAR(hi[0], 40, 0.5, "its high end has L* 40");
    CHECK(lo[2] < -40 && hi[1] > 35, "low end blue (b* < -40), high end red (a* > 35)");
}

static void test_ticks_ranges(void)
{
    struct plot_ticks t;
    plot_ticks_nice(0, 97, 6, &t);
    CHECK(t.n == 5 && t.step == 20 && t.v[0] == 0 && t.v[4] == 80,
          "nice ticks of [0, 97]: 0, 20 .. 80");
    plot_ticks_nice(-3.7, 12.2, 8, &t);
    CHECK(t.n == 8 && t.step == 2 && t.v[0] == -2 && t.v[7] == 12,
          "nice ticks of [-3.7, 12.2]: -2, 0 .. 12");
    plot_ticks_step(-180, 180, 30, &t);
    CHECK(t.n == 13 && t.v[0] == -180 && t.v[6] == 0 && t.v[12] == 180,
          "ticks every 30 of [-180, 180]");
    plot_ticks_nice(0.1, 0.35, 5, &t);
    CHECK(t.step == 0.05 && t.n == 6, "nice ticks of [0.1, 0.35]: step 0.05");
    char buf[32];
    plot_tick_label(2.5, 2.5, buf, sizeof buf);
    CHECK_STR(buf, "2.5", "label of 2.5 with step 2.5");
    plot_tick_label(-1e-17, 0.1, buf, sizeof buf);
    CHECK_STR(buf, "0.0", "no -0 in a label");
    plot_tick_label(60, 20, buf, sizeof buf);
    CHECK_STR(buf, "60", "an integer step has no decimals");
    plot_tick_label(0.15000000000000002, 0.05, buf, sizeof buf);
    CHECK_STR(buf, "0.15", "round-off is not shown");

    struct plot_range r;
    double v[] = {41.3, NAN, 78.9, -INFINITY, 55};
    CHECK(plot_range_auto(v, 5, 0, &r) == 0 && r.lo == 40 && r.hi == 80,
          "automatic range of 41.3 .. 78.9 (NaN, -inf left out): [40, 80]");
    CHECK(plot_range_auto(v, 5, 20, &r) == 0 && r.lo == 55 && r.hi == 80,
          "with at most 20 dB below the maximum: [55, 80]");
    double c[] = {63, 63};
    CHECK(plot_range_auto(c, 2, 0, &r) == 0 && r.lo == 62 && r.hi == 64,
          "a constant field: [v - 1, v + 1]");
    double none[] = {NAN, INFINITY};
    CHECK(plot_range_auto(none, 2, 0, &r) == -1, "no finite value: no range");
    double d[] = {-1.2, 3.7, NAN};
    CHECK(plot_range_symmetric(d, 3, &r) == 0 && r.lo == -4 && r.hi == 4,
          "symmetric range of -1.2, 3.7: [-4, 4]");
    double z[] = {0, 0};
    CHECK(plot_range_symmetric(z, 2, &r) == 0 && r.lo == -1 && r.hi == 1,
          "symmetric range of zeros: [-1, 1]");
    struct err e;
    CHECK(plot_range_parse("-10.5:80", &r, &e) == 0 && r.lo == -10.5 && r.hi == 80,
          "parse -10.5:80");
    CHECK(plot_range_parse("80:40", &r, &e) == -1 && strstr(e.msg, "LO < HI"), "80:40 is refused");
    CHECK(plot_range_parse("40", &r, &e) == -1 && strstr(e.msg, "LO:HI"), "40 is not a range");
    CHECK(plot_range_parse("nan:3", &r, &e) == -1, "nan:3 is refused");
    CHECK(plot_range_parse("1:2x", &r, &e) == -1, "1:2x is refused");
    CHECK_NEAR(plot_range_t((struct plot_range){40, 80}, 50), 0.25, 1e-15,
               "50 is at 1/4 of [40, 80]");
}

/* The colour of pixel (x, y) of an RGB24 image. */
static struct plot_rgb pixel_at(const struct image *img, int x, int y)
{
    return image_rgb(img, x, y);
}

static int same_colour(struct plot_rgb a, struct plot_rgb b)
{
    double tol = 1.5 / 255;
    return fabs(a.r - b.r) <= tol && fabs(a.g - b.g) <= tol && fabs(a.b - b.b) <= tol;
}

static void test_figure(const char *dir)
{
    char png[512], svg[512], bad[512];
    snprintf(png, sizeof png, "%s/f.png", dir);
    snprintf(svg, sizeof svg, "%s/f.SVG", dir);
    snprintf(bad, sizeof bad, "%s/no/such/f.png", dir);
    struct err e;
    CHECK(plot_open("f.pdf", 100, 100, &e) == NULL && strstr(e.msg, ".png or .svg"),
          "a figure must be .png or .svg");
    CHECK(plot_open(bad, 100, 100, &e) == NULL && strstr(e.msg, "no/such/f.png"),
          "an unwritable path fails at once, naming it");

    /* a 4 x 2 grid of values on a 400 x 200 page: cells 80 x 60 in an axes
     * of [0, 4] x [0, 2] at (40, 20) of size 320 x 120 */
    struct plot *p = plot_open(png, 400, 200, &e);
    CHECK(p != NULL, "plot_open a PNG");
    if (!p) return;
    struct plot_axes a = {40, 20, 320, 120, 0, 4, 0, 2};
    struct plot_range r = {0, 10};
    double v[8] = {0, 2.5, 5, 10, NAN, 7.5, 12, -3};
    CHECK(plot_raster(p, &a, v, 4, 2, 0.5, 1, 0.5, 1, PLOT_CMAP_SEQUENTIAL, r, &e) == 0,
          "plot_raster");
    /* a grid larger than the axes is clipped to it */
    double big[1] = {5};
    plot_raster(p, &a, big, 1, 1, 2, 10, 1, 10, PLOT_CMAP_DIVERGING, r, &e);
    plot_raster(p, &a, v, 4, 2, 0.5, 1, 0.5, 1, PLOT_CMAP_SEQUENTIAL, r, &e);
    plot_colorbar(p, 370, 20, 10, 120, PLOT_CMAP_SEQUENTIAL, r, NULL, "dB", 10);
    double lx[5] = {0, 1.5, 2, 2.5, 4}, ly[5] = {1.5, 1.5, NAN, 1.5, 1.5};
    plot_line(p, &a, lx, ly, 5, (struct plot_rgb){1, 0, 0}, 3, 0);
    plot_text(p, 200, 5, 10, 0.5, 0, 0, 1, "title \xce\xb1 = 5\xc2\xb0");
    CHECK(plot_text_width(p, 10, 0, "abc") > 0, "text has a width");
    CHECK(plot_close(p, &e) == 0, "plot_close writes the PNG");

    struct image im;
    const struct image *img = &im;
    int loaded = image_load(png, &im) == 0;
    CHECK(loaded && im.w == 400 && im.h == 200, "the PNG reads back, 400 x 200");
    if (!loaded) return;
    /* cell (i, j) has its centre at page (80 i + 80, 140 - 60 j - 30) */
    int ok = 1;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 4; i++) {
            int x = 80 * i + 80, y = 110 - 60 * j;
            if (j == 1 && i == 0) continue; /* NaN, checked below */
            if (j == 1) y = 65;             /* the red line crosses the top row at y = 50 */
            struct plot_rgb want =
                plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, plot_range_t(r, v[j * 4 + i]));
            if (!same_colour(pixel_at(img, x, y), want)) ok = 0;
        }
    CHECK(ok, "every cell has the colour of its value, clamped outside the range");
    CHECK(same_colour(pixel_at(img, 80, 65), plot_nodata), "the NaN cell is no-data grey");
    CHECK(same_colour(pixel_at(img, 20, 100), (struct plot_rgb){1, 1, 1}) &&
              same_colour(pixel_at(img, 200, 170), (struct plot_rgb){1, 1, 1}),
          "outside the axes the page stays white (the raster is clipped)");
    CHECK(same_colour(pixel_at(img, 100, 50), (struct plot_rgb){1, 0, 0}) &&
              same_colour(pixel_at(img, 300, 50), (struct plot_rgb){1, 0, 0}) &&
              !same_colour(pixel_at(img, 200, 50), (struct plot_rgb){1, 0, 0}),
          "the line is drawn, and broken where a point is NaN");
    /* colour bar: 120 units tall from y 20 (10) to 140 (0) */
    int bar = 1;
    for (int k = 1; k < 10; k++) {
        double val = k;
        int y = (int)(140 - val * 12);
        if (!same_colour(pixel_at(img, 375, y),
                         plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, (val - 0.5 / 12) / 10)) &&
            !same_colour(pixel_at(img, 375, y),
                         plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, (val + 0.5 / 12) / 10)))
            bar = 0;
    }
    CHECK(bar, "the colour bar shows value v at the height of v in its range");
    int dark = 0;
    for (int y = 0; y < 18; y++)
        for (int x = 150; x < 250; x++) {
            struct plot_rgb c = pixel_at(img, x, y);
            if (c.r + c.g + c.b < 1.5) dark++;
        }
    CHECK(dark > 20, "the title is drawn (dark pixels above the axes)");
    image_free(&im);

    p = plot_open(svg, 300, 150, &e);
    CHECK(p != NULL, "plot_open an SVG (extension in capitals)");
    if (p) {
        plot_raster(p, &a, v, 4, 2, 0.5, 1, 0.5, 1, PLOT_CMAP_DIVERGING, r, &e);
        struct plot_ticks xt;
        plot_ticks_nice(0, 4, 4, &xt);
        plot_axes_frame(p, &a, &xt, NULL, "x", "y", 9);
        CHECK(plot_close(p, &e) == 0, "plot_close writes the SVG");
        FILE *fp = fopen(svg, "r");
        char head[4096] = "";
        size_t n = fp ? fread(head, 1, sizeof head - 1, fp) : 0;
        head[n] = 0;
        if (fp) fclose(fp);
        CHECK(strstr(head, "<svg") != NULL, "the SVG file holds an <svg> element");
    }
    /* a discarded figure leaves the file at its path as it was, or none */
    p = plot_open(png, 100, 100, &e);
    if (p) plot_discard(p);
    loaded = image_load(png, &im) == 0;
    CHECK(loaded && im.w == 400 && im.h == 200, "plot_discard leaves the old file as it was");
    if (loaded) image_free(&im);
    unlink(png);
    p = plot_open(png, 100, 100, &e);
    if (p) plot_discard(p);
    CHECK(access(png, F_OK) != 0, "plot_discard leaves no file");
    unlink(svg);
}

static void test_axes(void)
{
    struct plot_axes a = {0, 0, 400, 100, -180, 180, -90, 90};
    plot_axes_equal(&a);
    CHECK_NEAR(a.width, 200, 1e-12, "equal axes: 360 x 180 in 400 x 100 is 200 x 100");
    CHECK_NEAR(a.left, 100, 1e-12, "and centred");
    double px, py;
    plot_axes_page(&a, 0, 90, &px, &py);
    CHECK(fabs(px - 200) < 1e-12 && fabs(py) < 1e-12, "(0, 90) maps to the top middle");
}

int main(void)
{
    test_sequential();
    test_diverging();
    test_ticks_ranges();
    test_axes();
    char dir[] = "/tmp/vtol-test-plot.XXXXXX";
    if (mkdtemp(dir)) {
        test_figure(dir);
        rmdir(dir);
    } else {
        CHECK(0, "a scratch directory");
    }
    plot_release();
    return check_done();
}
