/* test_render: the map figure read back from its PNG (cairo's PNG reader),
 * pixel by pixel: the page size, a map of the values' colours (and no data
 * in grey), the colour bar running through the map from top to bottom.
 *
 * Tolerance: 8-bit pixels, so a colour is within 1/255 of the one asked for
 * plus rounding: 2/255 per channel. */
#include "check.h"
#include "pngread.h"
#include "plot.h"
#include "render.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/test_render.XXXXXX";

static struct plot_rgb pixel(const struct image *im, double x, double y)
{
    return image_rgb(im, (int)floor(x), (int)floor(y));
}

static double off(struct plot_rgb a, struct plot_rgb b)
{
    return fmax(fabs(a.r - b.r), fmax(fabs(a.g - b.g), fabs(a.b - b.b)));
}

int main(void)
{
    if (!mkdtemp(dir)) return 1;
    /* a ramp L = 40 + x / 10 on 60 x 30 nodes of 10 m, and a block of no data */
    enum { NX = 60, NY = 30 };
    static double v[NX * NY];
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++)
            v[j * NX + i] = (i >= 5 && i < 10 && j >= 5 && j < 10) ? NAN : 40 + i;
    struct contour_grid g = {NX, NY, 0, 0, 10, 10, v};
    char png[64], svg[64];
    snprintf(png, sizeof png, "%s/map.png", dir);
    snprintf(svg, sizeof svg, "%s/map.svg", dir);
    struct plot_range r = {40, 100};
    double levels[1] = {70};
    struct render_in in = {
        png,    800, 500,  &g, PLOT_CMAP_SEQUENTIAL, r, "a ramp", "L [dB]", NULL, NULL, NULL, -1,
        levels, 1,   NULL, 0};
    struct err e;
    CHECK(render_map(&in, &e) == 0, "a map to PNG");
    struct image im;
    CHECK(image_load(png, &im) == 0, "cairo reads the PNG back");
    CHECK(im.w == 800 && im.h == 500, "800 x 500 pixels as asked");
    struct render_page pg;
    render_page(&in, &pg);
    const struct plot_axes *a = &pg.axes;
    CHECK_NEAR(a->width / a->height, 2.0, 0.01,
               "equal scales: the 600 x 300 m map is twice as wide as tall");
    /* non-blank: the map area is coloured, many colours */
    int white = 0, total = 0, distinct = 0;
    double last = -1;
    for (double y = a->top + 3; y < a->top + a->height - 3; y += 7)
        for (double x = a->left + 3; x < a->left + a->width - 3; x += 3) {
            struct plot_rgb c = pixel(&im, x, y);
            white += c.r > 0.99 && c.g > 0.99 && c.b > 0.99;
            total++;
            if (fabs(c.g - last) > 1e-9) distinct++, last = c.g;
        }
    CHECK(white < total / 100, "the map is not blank: under 1 % white pixels");
    CHECK(distinct > 50, "the map holds the ramp's many colours");
    /* cell centres in the colour of their value */
    double worst = 0;
    for (int i = 12; i < NX; i += 7) {
        double px, py;
        plot_axes_page(a, i * 10.0 + 2, 200 + 2, &px, &py); /* off the 70 dB contour */
        if (i == 30) continue;
        worst = fmax(worst, off(pixel(&im, px, py),
                                plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, plot_range_t(r, 40 + i))));
    }
    CHECK_NEAR(worst, 0, 2.0 / 255, "cells drawn in the colour of their level");
    double px, py;
    plot_axes_page(a, 70, 70, &px, &py);
    CHECK_NEAR(off(pixel(&im, px, py), plot_nodata), 0, 2.0 / 255, "no data is grey, not a level");
    /* the colour bar: the map from r.hi at the top to r.lo at the bottom */
    worst = 0;
    for (double f = 0.05; f < 0.96; f += 0.07) {
        double x = pg.bar[0] + pg.bar[2] / 2, y = pg.bar[1] + f * pg.bar[3];
        worst = fmax(worst, off(pixel(&im, x, y), plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 1 - f)));
    }
    CHECK_NEAR(worst, 0, 2.0 / 255, "the colour bar runs through the map, high at the top");
    CHECK(off(pixel(&im, 1, 1), (struct plot_rgb){1, 1, 1}) == 0, "the page is white outside");
    image_free(&im);
    /* the height from the map's aspect */
    in.height = 0;
    render_page(&in, &pg);
    CHECK(render_map(&in, &e) == 0 && image_load(png, &im) == 0 && im.w == 800 &&
              im.h == (int)pg.height && pg.height < 500,
          "without a height the page is as tall as the map needs");
    image_free(&im);
    in.path = svg;
    CHECK(render_map(&in, &e) == 0, "a map to SVG");
    FILE *fp = fopen(svg, "r");
    char head[256] = "";
    if (fp) {
        size_t n = fread(head, 1, sizeof head - 1, fp);
        head[n] = '\0';
        fclose(fp);
    }
    CHECK(strstr(head, "<svg") != NULL, "... an SVG document");
    in.path = "/nonexistent-dir/map.png";
    CHECK(render_map(&in, &e) < 0 && strstr(e.msg, "/nonexistent-dir/map.png"),
          "a path that cannot be written is an error naming it");
    unlink(png);
    unlink(svg);
    rmdir(dir);
    plot_release();
    return check_done();
}
