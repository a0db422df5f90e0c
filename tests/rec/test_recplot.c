/* test_recplot: `rec plot` (rec/recplot.c on lib/plot) run on real trajopt
 * output and on small tables, its PNG read back through cairo pixel by pixel:
 * the page size, one frame per -y panel (found as rows of frame pixels), the
 * lines in the colours of Okabe and Ito's palette (their published hex values,
 * written here again), a point where the axes put it, a NaN breaking a line,
 * markers, and a quantity shared by every --by group drawn once.
 *
 * Runs $BUILD/bin/rec and $BUILD/bin/trajopt (BUILD defaults to "build")
 * from the repository root, as tests/run does.
 *
 * Tolerances: a pixel "in" a colour is within 0.15 per channel of it (a line
 * 1.7 px wide covers few pixels whole; 0.15 is 85 % coverage on white and
 * still 0.19 from the nearest other colour of the palette); a marker's or a
 * legend sample's inside is the colour to 2/255 (8-bit rounding); positions
 * to 3 px (the line's half width, antialiasing and the frame's pixel). */
#include "check.h"
#include "pngread.h"

#include <cairo.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[] = "/tmp/test_recplot.XXXXXX";
static const char *build = "build";

/* Okabe and Ito, "Color Universal Design" (2008): blue, vermillion, bluish
 * green, reddish purple, the first four colours rec plot gives lines. */
static const struct plot_rgb blue = {0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0},
                             vermillion = {0xD5 / 255.0, 0x5E / 255.0, 0x00 / 255.0},
                             green = {0x00 / 255.0, 0x9E / 255.0, 0x73 / 255.0},
                             purple = {0xCC / 255.0, 0x79 / 255.0, 0xA7 / 255.0};

/* A frame found in the picture: its pixel rows and columns. */
struct box {
    int top, bottom, left, right;
};

static int run(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int run(const char *fmt, ...)
{
    char cmd[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int load(const char *name, struct image *im)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return image_load(path, im);
}

static void unload(struct image *im)
{
    image_free(im);
}

static struct plot_rgb pixel(const struct image *im, int i, int j)
{
    return image_rgb(im, i, j);
}

static double off(struct plot_rgb a, struct plot_rgb b)
{
    return fmax(fabs(a.r - b.r), fmax(fabs(a.g - b.g), fabs(a.b - b.b)));
}

/* A frame pixel: dark and neutral (the frame is black, 1 px wide, and may
 * fall across two pixel rows at half strength). */
static int dark(struct plot_rgb c)
{
    return c.r < 0.6 && fabs(c.r - c.g) < 0.08 && fabs(c.g - c.b) < 0.08;
}

/* The frames of the panels, top to bottom: runs of rows in which 40 % of the
 * pixels are frame pixels give their tops and bottoms; in the first panel's
 * rows, columns mostly of frame pixels give the left and right. */
static int find_frames(const struct image *im, struct box *b, int max)
{
    int rows[64], nrows = 0, prev = -2;
    for (int j = 0; j < im->h; j++) {
        int n = 0;
        for (int i = 0; i < im->w; i++)
            n += dark(pixel(im, i, j));
        if (n >= 0.4 * im->w) {
            if (j != prev + 1 && nrows < 64) rows[nrows++] = j;
            prev = j;
        }
    }
    int nb = 0;
    for (int k = 0; k + 1 < nrows && nb < max; k += 2)
        b[nb++] = (struct box){rows[k], rows[k + 1], -1, -1};
    if (nrows % 2 || nb == 0) return -1;
    for (int i = 0; i < im->w; i++) {
        int n = 0;
        for (int j = b[0].top; j <= b[0].bottom; j++)
            n += dark(pixel(im, i, j));
        if (n >= 0.6 * (b[0].bottom - b[0].top)) {
            if (b[0].left < 0)
                b[0].left = i;
            else if (i > b[0].left + 2 && b[0].right < 0)
                b[0].right = i;
        }
    }
    for (int k = 1; k < nb; k++)
        b[k].left = b[0].left, b[k].right = b[0].right;
    return b[0].right > 0 ? nb : -1;
}

/* Pixels within 0.15 of c in the rectangle [i0, i1) x [j0, j1). */
static int count(const struct image *im, struct plot_rgb c, int i0, int i1, int j0, int j1)
{
    int n = 0;
    for (int j = j0 < 0 ? 0 : j0; j < j1 && j < im->h; j++)
        for (int i = i0 < 0 ? 0 : i0; i < i1 && i < im->w; i++)
            n += off(pixel(im, i, j), c) <= 0.15;
    return n;
}

/* The closest pixel to c in the rectangle: how far it is. */
static double closest(const struct image *im, struct plot_rgb c, int i0, int i1, int j0, int j1)
{
    double best = 1;
    for (int j = j0 < 0 ? 0 : j0; j < j1 && j < im->h; j++)
        for (int i = i0 < 0 ? 0 : i0; i < i1 && i < im->w; i++)
            best = fmin(best, off(pixel(im, i, j), c));
    return best;
}

/* Pixels of any colour of a line (not white, grey or black) in a rectangle. */
static int coloured(const struct image *im, int i0, int i1, int j0, int j1)
{
    int n = 0;
    for (int j = j0; j < j1; j++)
        for (int i = i0; i < i1; i++) {
            struct plot_rgb c = pixel(im, i, j);
            n += fmax(c.r, fmax(c.g, c.b)) - fmin(c.r, fmin(c.g, c.b)) > 0.2;
        }
    return n;
}

/* The interior of frame b, 3 px in from it. */
#define INSIDE(b) (b).left + 3, (b).right - 2, (b).top + 3, (b).bottom - 2

static void test_trajectory(void)
{
    if (run("%s/bin/trajopt -q data/vehicles/quad1.vehicle -m data/missions/approach.mission > "
            "%s/wp.ecsv",
            build, dir) != 0) {
        CHECK(0, "trajopt writes the approach's waypoints");
        return;
    }
    CHECK(run("%s/bin/rec plot -x t_s -y V_mps -y ct --by rotor --markers --size 640x480 -o "
              "%s/two.png %s/wp.ecsv",
              build, dir, dir) == 0,
          "rec plot: speed and thrust coefficients by rotor from trajopt's waypoints");
    struct image im = {0};
    if (!CHECK(load("two.png", &im) == 0, "cairo reads the PNG back")) return;
    CHECK(im.w == 640 && im.h == 480, "the page is --size 640x480");
    struct box b[8];
    int nb = find_frames(&im, b, 8);
    CHECK(nb == 2, "two -y give two panels, one above the other");
    if (nb != 2) {
        unload(&im);
        return;
    }
    int w = b[0].right - b[0].left;
    CHECK(b[0].left == b[1].left && b[0].right == b[1].right && b[0].bottom < b[1].top,
          "the panels share the x axis");
    /* the speed is a quantity of the vehicle: the same for every rotor, so
     * one line in the first colour, not four */
    CHECK(count(&im, blue, INSIDE(b[0])) > w / 2, "panel 1 holds the speed's line (blue)");
    CHECK(count(&im, vermillion, INSIDE(b[0])) == 0 && count(&im, purple, INSIDE(b[0])) == 0,
          "the speed, the same for every rotor, is drawn once");
    CHECK(closest(&im, vermillion, b[0].right + 1, im.w, b[0].top, b[0].bottom) > 0.3,
          "and the speed's panel has no legend");
    /* ct: the front rotors share one value, the rear ones another; the
     * right-hand rotors are drawn last, over the left-hand ones */
    CHECK(count(&im, vermillion, INSIDE(b[1])) > w / 2, "panel 2: front_right's line (vermillion)");
    CHECK(count(&im, purple, INSIDE(b[1])) > w / 2, "panel 2: rear_right's line (reddish purple)");
    const struct plot_rgb four[4] = {blue, vermillion, green, purple};
    double worst = 0;
    for (int k = 0; k < 4; k++)
        worst = fmax(worst, closest(&im, four[k], b[1].right + 1, im.w, b[1].top, b[1].bottom));
    CHECK(worst <= 2 / 255.0,
          "the legend shows the four rotors in the palette's first four colours");

    /* V(t = 0) = 36 m/s (the mission's start); V runs from 0 to 36 m/s, whose
     * range, widened to multiples of 5 m/s (a nice step of about 36/8), is
     * [0, 40]: the line starts 4/40 of the panel's height below its top */
    double y36 = b[0].top + (b[0].bottom - b[0].top) * (40 - 36) / 40.0;
    int hit = count(&im, blue, b[0].left + 2, b[0].left + 6, (int)y36 - 3, (int)y36 + 4);
    int near = count(&im, blue, b[0].left + 2, b[0].left + 6, b[0].top + 3, b[0].bottom - 2);
    CHECK(hit > 0 && hit == near, "the speed line starts at 36 m/s on a 0 to 40 m/s axis (3 px)");
    unload(&im);

    CHECK(run("%s/bin/rec plot -x t_s -y V_mps -y pitch_deg -y ct_front,ct_rear -o %s/three.png "
              "%s/wp.ecsv 2>/dev/null",
              build, dir, dir) == 1,
          "a waypoints stream has no ct_front (states/1 has): exit 1");
    CHECK(run("%s/bin/trajopt -q --states data/vehicles/quad1.vehicle -m "
              "data/missions/approach.mission > %s/st.ecsv",
              build, dir) == 0 &&
              run("%s/bin/rec plot -x t_s -y V_mps -y pitch_deg -y ct_front,ct_rear -o "
                  "%s/three.png %s/st.ecsv",
                  build, dir, dir) == 0 &&
              load("three.png", &im) == 0,
          "rec plot of trajopt --states, three panels");
    if (im.s) {
        nb = find_frames(&im, b, 8);
        CHECK(nb == 3, "three -y give three panels");
        CHECK(im.w == 800 && im.h == 100 + 180 * 3,
              "the default page: 800 wide, 100 + 180 a panel");
        if (nb == 3) {
            w = b[2].right - b[2].left;
            CHECK(count(&im, blue, INSIDE(b[2])) > w / 2 &&
                      count(&im, vermillion, INSIDE(b[2])) > w / 2,
                  "ct_front and ct_rear: two lines in two colours in the third panel");
            CHECK(closest(&im, blue, b[2].right + 1, im.w, b[2].top, b[2].bottom) < 0.15 &&
                      closest(&im, blue, b[0].right + 1, im.w, b[0].top, b[0].bottom) > 0.3,
                  "a legend beside the panel of two lines only");
        }
        unload(&im);
    }
}

static void write_table(const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
}

/* x from 0 to 4 and y from 1 to 5 give the axes [0, 4] x [1, 5] (nice steps
 * of 0.5 divide both ends): data (x, y) is at the page point
 * (left + x/4 w, bottom - (y - 1)/4 h). */
static void test_table(void)
{
    write_table("gap.csv", "x,y\n0,1\n1,2\n2,nan\n3,4\n4,5\n");
    struct image im = {0};
    struct box b[4];
    CHECK(run("%s/bin/rec plot -x x -y y --size 400x300 -o %s/gap.png %s/gap.csv", build, dir,
              dir) == 0 &&
              load("gap.png", &im) == 0 && find_frames(&im, b, 4) == 1,
          "rec plot of a plain CSV table, one panel");
    if (im.s && b[0].right > 0) {
        double w = b[0].right - b[0].left;
        int at = (int)(b[0].left + 0.5 * w), before = (int)(b[0].left + 0.125 * w),
            after = (int)(b[0].left + 0.875 * w);
        CHECK(coloured(&im, at - 2, at + 3, b[0].top + 3, b[0].bottom - 2) == 0,
              "NaN at x = 2 breaks the line: nothing drawn from x = 1.5 to 2.5");
        CHECK(count(&im, blue, before - 1, before + 2, b[0].top + 3, b[0].bottom - 2) > 0 &&
                  count(&im, blue, after - 1, after + 2, b[0].top + 3, b[0].bottom - 2) > 0,
              "the line is drawn on both sides of the gap");
        /* at x = 3.5 the line is at y = 4.5: 1/8 of the height below the top */
        double y = b[0].top + (b[0].bottom - b[0].top) / 8.0;
        CHECK(count(&im, blue, after - 1, after + 2, (int)y - 3, (int)y + 4) ==
                  count(&im, blue, after - 1, after + 2, b[0].top + 3, b[0].bottom - 2),
              "(3.5, 4.5) is where the axes put it (3 px)");
        unload(&im);
    }

    /* every other point NaN: no two neighbours, no line at all */
    write_table("dots.csv", "x,y\n0,1\n1,nan\n2,3\n3,nan\n4,5\n");
    CHECK(run("%s/bin/rec plot -x x -y y --size 400x300 -o %s/dots.png %s/dots.csv", build, dir,
              dir) == 0 &&
              load("dots.png", &im) == 0 && find_frames(&im, b, 4) == 1,
          "rec plot of isolated points");
    if (im.s && b[0].right > 0) {
        CHECK(coloured(&im, INSIDE(b[0])) == 0, "isolated points without --markers draw nothing");
        unload(&im);
    }
    CHECK(run("%s/bin/rec plot --markers -x x -y y --size 400x300 -o %s/dots.png %s/dots.csv",
              build, dir, dir) == 0 &&
              load("dots.png", &im) == 0 && find_frames(&im, b, 4) == 1,
          "rec plot --markers of isolated points");
    if (im.s && b[0].right > 0) {
        int cx = (b[0].left + b[0].right) / 2, cy = (b[0].top + b[0].bottom) / 2;
        CHECK(closest(&im, blue, cx - 1, cx + 2, cy - 1, cy + 2) <= 2 / 255.0,
              "--markers: a dot of the line's colour at (2, 3), the panel's centre");
        int all = coloured(&im, b[0].left - 5, b[0].right + 6, b[0].top - 5, b[0].bottom + 6),
            there = coloured(&im, cx - 8, cx + 9, cy - 8, cy + 9);
        CHECK(there > 0 && all > 0 && there < all, "and dots elsewhere (at the panel's corners)");
        unload(&im);
    }
}

int main(void)
{
    if (getenv("BUILD") && *getenv("BUILD")) build = getenv("BUILD");
    if (!mkdtemp(dir)) return 1;
    test_trajectory();
    test_table();
    run("rm -rf %s", dir);
    return check_done();
}
