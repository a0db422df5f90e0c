/* Unit tests of outline: a scene's boxes and polygons read through
 * lib/shapes, so that footprint refuses what beamtrace refuses, with its
 * message, and outlines a polygon as beamtrace builds it. */
#include "check.h"
#include "outline.h"
#include "polygon.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/test_outline.XXXXXX";

/* Loads a scene of the text given; outline_load's status. */
static int load(const char *text, struct scene_outlines *s, struct err *e, char *path, size_t size)
{
    snprintf(path, size, "%s/s.scene", dir);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return outline_load(path, s, e);
}

int main(void)
{
    if (!mkdtemp(dir)) return 1;
    struct scene_outlines s;
    struct err e;
    char path[512], want[700];
    CHECK(load("box_m = 40 -60 100 -20 30\npolygon_m = 12  0 0  0 10  10 10  10 0  0 0\n", &s, &e,
               path, sizeof path) == 0,
          "a box and a clockwise closed polygon load");
    CHECK(s.n == 2 && s.b[0].n == 4 && s.b[0].height_m == 30 && s.b[0].line == 1, "the box");
    CHECK(
        s.b[1].n == 4 && polygon_area(s.b[1].x, s.b[1].y, 4) == 100 && s.b[1].line == 2,
        "the polygon turned counter-clockwise, its repeated corner dropped (as beamtrace has it)");
    outline_free(&s);
    /* refused, as beamtrace refuses them (until this footprint drew the bow
     * tie and took a box of no height with a message of its own) */
    CHECK(load("polygon_m = 10  0 0  10 10  10 0  0 10\n", &s, &e, path, sizeof path) < 0,
          "a self-intersecting polygon is refused");
    snprintf(want, sizeof want,
             "%s:1: polygon_m: self-intersecting footprint: edge 1-2 meets edge 3-4", path);
    CHECK_STR(e.msg, want, "with beamtrace's message");
    CHECK(load("box_m = 0 0 10 10 5\nbox_m = 0 0 10 10 -3\n", &s, &e, path, sizeof path) < 0,
          "a box of negative height is refused");
    snprintf(want, sizeof want, "%s:2: box_m: the height -3 must be positive", path);
    CHECK_STR(e.msg, want, "with beamtrace's message");
    CHECK(s.n == 0 && s.b == NULL, "and nothing is left loaded");
    CHECK(load("polygon_m = 10  0 0  10 0  10 10  10 0\n", &s, &e, path, sizeof path) < 0,
          "a polygon with a corner twice is refused");
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    CHECK(system(cmd) == 0, "clean up");
    return check_done();
}
