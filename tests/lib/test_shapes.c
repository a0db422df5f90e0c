/* Unit tests of lib/shapes: boxes and polygons of a scene file, the checks
 * of a simple polygon, the roof's triangles and the area against closed
 * forms. */
#include "check.h"
#include "kv.h"
#include "shapes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/test_shapes.XXXXXX";

/* A scene of one line; the kv, or NULL. */
static struct kv *scene(const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/s.scene", dir);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    struct err e;
    return kv_load(path, "scene/1", &e);
}

/* 1 if line 0 of key in text is refused with a message ending in want (after
 * "FILE:1: key: "). */
static int refused(const char *key, const char *text, const char *want)
{
    struct kv *kv = scene(text);
    struct shape s;
    struct err e;
    int rc = !kv                         ? 0
             : strcmp(key, "box_m") == 0 ? shape_read_box(kv, 0, &s, &e)
                                         : shape_read_polygon(kv, 0, &s, &e);
    char msg[700];
    snprintf(msg, sizeof msg, "%s/s.scene:1: %s: %s", dir, key, want);
    int ok = rc == -1 && strcmp(e.msg, msg) == 0;
    if (!ok && rc == -1) fprintf(stderr, "# got '%s'\n", e.msg);
    kv_free(kv);
    return ok;
}

static void test_box(void)
{
    struct kv *kv = scene("box_m = 0 1 10 21 30\n");
    struct shape s;
    struct err e;
    CHECK(kv && shape_read_box(kv, 0, &s, &e) == 0, "a box reads");
    if (!kv) return;
    CHECK(s.n == 4 && s.xy[0][0] == 0 && s.xy[0][1] == 1 && s.xy[2][0] == 10 && s.xy[2][1] == 21,
          "its corners from (x0, y0) to (x1, y1)");
    CHECK(shape_area((const double(*)[2])s.xy, s.n) == 200, "counter-clockwise: area +10 x 20");
    CHECK(s.height_m == 30 && s.line == 1, "its height and line");
    shape_free(&s);
    kv_free(kv);
    CHECK(refused("box_m", "box_m = 20 -20 10 10 30\n",
                  "wants x0 y0 x1 y1 height with x0 < x1 and y0 < y1"),
          "a box inside out");
    CHECK(refused("box_m", "box_m = 0 0 10 10 -3\n", "the height -3 must be positive"),
          "a box of negative height");
    CHECK(refused("box_m", "box_m = 0 0 10 10 0\n", "the height 0 must be positive"),
          "a box of no height");
}

static void test_polygon(void)
{
    /* clockwise, closed: turned counter-clockwise, the repeated corner dropped */
    struct kv *kv = scene("polygon_m = 12  0 0  0 10  10 10  10 0  0 0\n");
    struct shape s;
    struct err e;
    CHECK(kv && shape_read_polygon(kv, 0, &s, &e) == 0, "a clockwise closed ring reads");
    if (!kv) return;
    CHECK(s.n == 4 && s.height_m == 12, "four corners, height 12");
    CHECK(shape_area((const double(*)[2])s.xy, s.n) == 100, "turned counter-clockwise");
    shape_free(&s);
    kv_free(kv);
    kv = scene("polygon_m = 10  0 0  10 0  10 10  0 10\n");
    CHECK(kv && shape_read_polygon(kv, 0, &s, &e) == 0 && s.n == 4, "a square reads as it is");
    CHECK(kv && s.xy[1][0] == 10 && s.xy[1][1] == 0, "its corners counter-clockwise as given");
    shape_free(&s);
    kv_free(kv);
    CHECK(refused("polygon_m", "polygon_m = 10 0 0 10 0 10\n",
                  "wants a height, then x y of 3 corners or more (an odd count of values, not 6)"),
          "an even count of values");
    CHECK(refused("polygon_m", "polygon_m = 10  0 0  10 10  10 0  0 10\n",
                  "self-intersecting footprint: edge 1-2 meets edge 3-4"),
          "a bow tie");
    CHECK(refused("polygon_m", "polygon_m = 10  0 0  10 0  5 0  5 5\n",
                  "the footprint folds back on itself at corner 2 (10, 0)"),
          "an edge that folds back");
    CHECK(refused("polygon_m", "polygon_m = 10  0 0  10 0  10 10  10 0\n",
                  "corners 2 and 4 are the same point (10, 0)"),
          "a repeated corner");
    CHECK(refused("polygon_m", "polygon_m = -1  0 0  10 0  10 10\n",
                  "the height -1 must be positive"),
          "a polygon of negative height");
}

/* An L of 6 corners: 4 triangles of the L's area (3 x 1 + 1 x 1 = 4). */
static void test_roof(void)
{
    double p[6][2] = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};
    char why[256];
    int n = 6, tri[6][3];
    CHECK(shape_check(p, &n, why, sizeof why) == 0 && n == 6, "an L is simple");
    int nt = shape_triangulate((const double(*)[2])p, n, tri);
    double a = 0;
    for (int k = 0; k < nt; k++) {
        const double q[3][2] = {{p[tri[k][0]][0], p[tri[k][0]][1]},
                                {p[tri[k][1]][0], p[tri[k][1]][1]},
                                {p[tri[k][2]][0], p[tri[k][2]][1]}};
        a += shape_area(q, 3);
    }
    CHECK(nt == 4, "n - 2 triangles");
    CHECK_NEAR(a, 4, 1e-12, "the triangles cover the L's area, each counter-clockwise");
    double line[3][2] = {{0, 0}, {1, 1}, {2, 2}};
    n = 3;
    CHECK(shape_check(line, &n, why, sizeof why) < 0, "three corners in a line are refused");
}

int main(void)
{
    if (!mkdtemp(dir)) return 1;
    test_box();
    test_polygon();
    test_roof();
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    CHECK(system(cmd) == 0, "clean up");
    return check_done();
}
