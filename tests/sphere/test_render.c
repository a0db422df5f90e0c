/* test_render: a sphere's picture, read back from its PNG: not blank (its
 * map holds many colours, all of the colour map), the colour of a known
 * direction is that of its level in the range, the colour bar spans the range
 * asked for (its top and bottom rows are the map's ends), differences use the
 * diverging map about 0, and several panels share one range.  Pixels are 8-bit
 * and the raster cell edges are antialiased, so colours are compared to 2/255
 * at cell centres. */
#include "check.h"
#include "pngread.h"
#include "render.h"
#include "synth.h"

#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

static struct plot_rgb pixel_at(const struct image *img, double x, double y)
{
    return image_rgb(img, (int)lround(x), (int)lround(y));
}

static int near_rgb(struct plot_rgb a, struct plot_rgb b)
{
    double tol = 2.0 / 255;
    return fabs(a.r - b.r) <= tol && fabs(a.g - b.g) <= tol && fabs(a.b - b.b) <= tol;
}

/* The colour map entry closest to c, and how far (max channel). */
static double map_distance(enum plot_cmap map, struct plot_rgb c)
{
    double best = 1;
    for (int k = 0; k <= 512; k++) {
        struct plot_rgb m = plot_cmap_rgb(map, k / 512.0);
        best = fmin(best, fmax(fabs(m.r - c.r), fmax(fabs(m.g - c.g), fabs(m.b - c.b))));
    }
    return best;
}

static void test_map(const char *png)
{
    struct sph s;
    synth(&s, 2, 33.42, 46.08, nose_lobe, NULL); /* 40 .. 80 dB */
    struct sph_state st = {3, 2.5, 0, 0, 200, 0, 14.9, 0.5, 32.5};
    const struct sph *ps[1] = {&s};
    const struct sph_state *pst[1] = {&st};
    struct render_opts o = {png, V_SPL, 1, {50, 80}, 0, 0, 0, NULL};
    struct render_layout lay;
    struct err e;
    CHECK(render_spheres(&o, ps, pst, 1, &lay, &e) == 0, "render one sphere with --range 50:80");
    CHECK(lay.range.lo == 50 && lay.range.hi == 80 && lay.cmap == PLOT_CMAP_SEQUENTIAL,
          "the colour bar has the range asked for, on the sequential map");
    struct image im;
    const struct image *img = &im;
    int loaded = image_load(png, &im) == 0;
    CHECK(loaded, "the PNG reads back");
    if (!loaded) return;
    const struct plot_axes *a = &lay.map[0];
    /* pixel statistics inside the map */
    int n = 0, off_map = 0, distinct = 0;
    static unsigned char seen[1 << 15];
    memset(seen, 0, sizeof seen);
    for (double y = a->top + 2; y < a->top + a->height - 2; y += 3)
        for (double x = a->left + 2; x < a->left + a->width - 2; x += 3) {
            struct plot_rgb c = pixel_at(img, x, y);
            n++;
            if (map_distance(PLOT_CMAP_SEQUENTIAL, c) > 3.0 / 255) off_map++;
            int key = (int)(c.r * 31) << 10 | (int)(c.g * 31) << 5 | (int)(c.b * 31);
            distinct += !seen[key];
            seen[key] = 1;
        }
    char what[160];
    snprintf(what, sizeof what, "the map is not blank: %d of %d samples, %d colours", n - off_map,
             n, distinct);
    CHECK(distinct > 40 && off_map < n / 50, what);
    /* the nose at the equator: 80 dB, the top of the range */
    double px, py;
    plot_axes_page(a, 0, 0, &px, &py);
    CHECK(near_rgb(pixel_at(img, px, py), plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 1)),
          "the nose (80 dB) has the colour of the top of the range");
    plot_axes_page(a, 90, 0, &px, &py);
    CHECK(near_rgb(pixel_at(img, px, py), plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, (60.0 - 50) / 30)),
          "the left side (60 dB) has the colour of 60 in 50..80");
    plot_axes_page(a, 180, 0, &px, &py);
    CHECK(near_rgb(pixel_at(img, px - 2, py), plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 0)),
          "the tail (40 dB, below the range) has the bottom colour");
    /* the colour bar's ends */
    const double *b = lay.bar;
    double ytop = ceil(b[1]) + 1, ybot = floor(b[1] + b[3]) - 2; /* pixel rows inside */
    double ttop = 1 - (ytop + 0.5 - b[1]) / b[3], tbot = 1 - (ybot + 0.5 - b[1]) / b[3];
    CHECK(ttop > 0.99 && tbot < 0.01 &&
              near_rgb(pixel_at(img, b[0] + b[2] / 2, ytop),
                       plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, ttop)) &&
              near_rgb(pixel_at(img, b[0] + b[2] / 2, ybot),
                       plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, tbot)),
          "the colour bar runs from the bottom colour (50 dB) to the top (80 dB)");
    CHECK(near_rgb(pixel_at(img, b[0] + b[2] / 2, b[1] + b[3] / 2),
                   plot_cmap_rgb(PLOT_CMAP_SEQUENTIAL, 0.5)),
          "its middle is 65 dB");
    /* outside the map and bar the page is white */
    CHECK(near_rgb(pixel_at(img, 2, a->top + a->height / 2), (struct plot_rgb){1, 1, 1}),
          "the margin is white");
    image_free(&im);

    /* automatic range: 40..80 rounded to the step */
    o.fixed_range = 0;
    CHECK(render_spheres(&o, ps, pst, 1, &lay, &e) == 0 && lay.range.lo == 40 && lay.range.hi == 80,
          "the automatic range of 40..80 dB is 40..80");
    /* a difference: diverging, symmetric */
    s.delta = malloc(sph_ndir(&s) * sizeof *s.delta);
    for (size_t k = 0; k < sph_ndir(&s); k++)
        s.delta[k] = sph_lat_deg(s.nlat, (int)(k / s.nlon)) * 3 / 90; /* -3 .. 3 dB */
    s.delta[0] = NAN;
    o.value = V_DELTA;
    CHECK(render_spheres(&o, ps, pst, 1, &lay, &e) == 0 && lay.cmap == PLOT_CMAP_DIVERGING &&
              lay.range.lo == -3 && lay.range.hi == 3,
          "a difference of -3..3 dB: diverging map, range -3..3");
    image_load(png, &im);
    plot_axes_page(&lay.map[0], 45, 0, &px, &py);
    CHECK(near_rgb(pixel_at(img, px, py), plot_cmap_rgb(PLOT_CMAP_DIVERGING, 0.5)),
          "0 dB (the equator) is the middle of the diverging map");
    image_free(&im);
    sph_free(&s);
    /* a sphere without the value asked */
    synth(&s, 10, 33.42, 46.08, nose_lobe, NULL);
    o.value = V_SPLA;
    CHECK(render_spheres(&o, ps, pst, 1, &lay, &e) == -1 && strstr(e.msg, "no spla_dBA"),
          "--value spla of a sphere without it is an error");
    sph_free(&s);
}

static void test_grid(const char *svg)
{
    struct sph s[3];
    struct sph_state st[3];
    const struct sph *ps[3];
    const struct sph_state *pst[3];
    for (int i = 0; i < 3; i++) {
        synth(&s[i], 10, 33.42 * (i + 1), 46.08, nose_lobe, NULL);
        for (size_t k = 0; k < sph_ndir(&s[i]); k++)
            s[i].p[k] *= pow(10, -i); /* 20 dB lower each */
        st[i] = (struct sph_state){i, i * 1.5, 0, 0, 200, 0, 5, 0, 10};
        ps[i] = &s[i];
        pst[i] = &st[i];
    }
    struct render_opts o = {svg, V_SPL, 0, {0, 1}, 2, 0, 0, "three harmonics"};
    struct render_layout lay;
    struct err e;
    CHECK(render_spheres(&o, ps, pst, 3, &lay, &e) == 0 && lay.n == 3, "three panels in an SVG");
    CHECK(lay.map[1].left > lay.map[0].left && lay.map[2].top > lay.map[0].top,
          "two a row: the second beside the first, the third below");
    CHECK(lay.range.hi == 80 && lay.range.lo == 20, "one range for all: 60 dB down from the top");
    FILE *fp = fopen(svg, "r");
    char head[256] = "";
    size_t got = fp ? fread(head, 1, sizeof head - 1, fp) : 0;
    head[got] = 0;
    if (fp) fclose(fp);
    CHECK(strstr(head, "<svg") != NULL, "the SVG is written");
    o.path = "x.jpg";
    CHECK(render_spheres(&o, ps, pst, 3, &lay, &e) == -1 && strstr(e.msg, ".png or .svg"),
          "a picture is .png or .svg");
    for (int i = 0; i < 3; i++)
        sph_free(&s[i]);
    CHECK_NEAR(render_alpha_disk_deg(&st[1]), 5, 1e-15, "alpha_disk = pitch - gamma");
}

int main(void)
{
    char dir[] = "/tmp/vtol-test-render.XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "a scratch directory");
        return check_done();
    }
    char png[256], svg[256];
    snprintf(png, sizeof png, "%s/s.png", dir);
    snprintf(svg, sizeof svg, "%s/s.svg", dir);
    test_map(png);
    test_grid(svg);
    unlink(png);
    unlink(svg);
    rmdir(dir);
    plot_release();
    return check_done();
}
