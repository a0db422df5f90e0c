/* The scene: free space, the ground plane, its intersections and receiver
 * grid, the domain, and the key file's errors. */
#include "check.h"
#include "scene_int.h"
#include "scenecase.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void free_space(void)
{
    struct scene *s = scene_free_space();
    struct scene_hit h;
    CHECK(!scene_intersect(s, v3(0, 0, 10), v3(0, 0, -1), INFINITY, &h),
          "free space: a ray meets nothing");
    int n = -1;
    CHECK(scene_receivers(s, &n) == NULL && n == 0, "free space: no receivers");
    double box[6];
    scene_domain(s, box);
    CHECK(isinf(box[0]) && box[0] < 0 && isinf(box[5]) && box[5] > 0,
          "free space: unbounded domain");
    CHECK(scene_triangles(s) == 0 && scene_buildings(s) == 0,
          "free space: no triangles, no buildings");
    CHECK(isinf(scene_ground_z(s, 0, 0)), "free space: no ground (-inf)");
    scene_free(s);
}

static void plane(void)
{
    struct err e;
    const char *p =
        put("plane.scene", "name = flat\nground_z_m = 2.5\nground_material = db 200000\n"
                           "receiver_spacing_m = 5\nreceiver_region_m = -10 10 0 20\n"
                           "receiver_height_m = 1.5\n");
    struct scene *s = scene_load(p, &e);
    CHECK(s != NULL, "a plane scene loads");
    if (!s) {
        printf("# %s\n", e.msg);
        return;
    }
    struct scene_hit h;
    vec3 d = v3_unit(v3(3, -4, -12)); /* |(3, -4, -12)| = 13 */
    CHECK(scene_intersect(s, v3(1, 2, 2.5 + 12), d, INFINITY, &h), "a ray down meets the plane");
    CHECK_NEAR(h.t, 13, 1e-12, "at the distance of the 3-4-12 triangle");
    CHECK(h.p.z == 2.5 && h.p.x == 1 + 3 && fabs(h.p.y - (2 - 4)) < 1e-14, "at the point, z exact");
    CHECK(h.n.x == 0 && h.n.y == 0 && h.n.z == 1 && h.kind == SURF_GROUND, "normal up, ground");
    CHECK(h.mat && h.mat->model == MAT_DELANY_BAZLEY && h.mat->sigma_Pasm2 == 200000,
          "with the ground's material");
    CHECK(!scene_intersect(s, v3(1, 2, 14.5), d, 12.9, &h), "tmax short of the plane: no hit");
    CHECK(scene_intersect(s, v3(1, 2, 14.5), d, 13, &h), "tmax on the plane: a hit (t <= tmax)");
    CHECK(!scene_intersect(s, v3(1, 2, 14.5), v3(0, 0, 1), INFINITY, &h), "a ray up: no hit");
    CHECK(!scene_intersect(s, v3(1, 2, 14.5), v3(1, 0, 0), INFINITY, &h), "a level ray: no hit");
    /* a reflected ray starting on the plane does not meet it again */
    CHECK(!scene_intersect(s, v3(4, -2, 2.5), v3_unit(v3(3, -4, 12)), INFINITY, &h),
          "a ray leaving the plane does not meet it again");
    CHECK(scene_intersect(s, v3(4, -2, 2.5 + 2e-9), v3(0, 0, -1), 1, &h) &&
              fabs(h.t - 2e-9) < 1e-15,
          "but a ray 2e-9 m above it does");

    int n;
    const struct receiver *rx = scene_receivers(s, &n);
    CHECK(n == 5 * 5, "receivers: 5 x 5 over 20 m x 20 m at 5 m");
    int grid = n == 25;
    for (int j = 0; j < 5 && grid; j++)
        for (int i = 0; i < 5; i++) {
            const struct receiver *r = &rx[5 * j + i];
            grid &= r->p.x == -10 + 5 * i && r->p.y == 5 * j && r->p.z == 2.5 + 1.5 &&
                    r->kind == SURF_GROUND && r->n.z == 1 && r->mat == h.mat;
        }
    CHECK(grid, "row by row (x fastest), 1.5 m above the ground, ground kind and material");
    double box[6];
    scene_domain(s, box);
    /* receivers span x -10..10, y 0..20 (w = 20), z 2.5..4: margin max(50, 2) = 50 */
    CHECK(box[0] == -60 && box[1] == 60 && box[2] == -50 && box[3] == 70 && box[4] == 2.5 - 50 &&
              box[5] == 4 + 50,
          "the default domain: receivers and ground with a 50 m margin");
    scene_free(s);

    p = put("box.scene", "domain_m = -100 100 -50 50 -1 300\n");
    s = scene_load(p, &e);
    CHECK(s && (scene_domain(s, box), box[0] == -100 && box[3] == 50 && box[5] == 300),
          "domain_m is taken as given");
    if (s) {
        CHECK(scene_receivers(s, &n) == NULL && n == 0, "no grid keys: no receivers");
        CHECK(scene_intersect(s, v3(0, 0, 1), v3(0, 0, -1), 2, &h) && h.t == 1,
              "the ground plane defaults to z = 0");
        CHECK(h.mat->model == MAT_RIGID, "the ground defaults to rigid");
    }
    scene_free(s);
}

/* A scene file that must fail with a message holding want (and the file name). */
static void bad(const char *what, const char *text, const char *want)
{
    struct err e = {""};
    const char *p = put("bad.scene", text);
    struct scene *s = scene_load(p, &e);
    char label[300];
    snprintf(label, sizeof label, "bad scene: %s", what);
    int ok = !s && strstr(e.msg, p) && strstr(e.msg, want);
    CHECK(ok, label);
    if (!ok)
        printf("#   got '%s', want '%s'\n", e.msg, want);
    else
        printf("# %s\n", e.msg);
    scene_free(s);
}

/* The grid on a box: ground, roof and facade receivers. */
static void receivers(void)
{
    struct err e;
    const char *base =
        "box_m = 0 0 20 10 8\nreceiver_spacing_m = 5\nreceiver_region_m = -10 30 -10 20\n"
        "receiver_height_m = 1.5\nbuilding_material = miki 300000\n";
    char text[600];
    static const char *surf[] = {"ground", "roof", "facade", "ground roof facade"};
    static const int want[] = {48, 15, 24, 63 + 24};
    for (int k = 0; k < 4; k++) {
        snprintf(text, sizeof text, "%sreceiver_surfaces = %s\n", base, surf[k]);
        struct scene *s = scene_load(put("rx.scene", text), &e);
        int n = -1;
        const struct receiver *rx = s ? scene_receivers(s, &n) : NULL;
        char label[200];
        snprintf(label, sizeof label, "receivers on %s: %d", surf[k], want[k]);
        CHECK(n == want[k], label);
        if (!s) printf("# %s\n", e.msg);
        int ok = rx != NULL;
        for (int i = 0; i < n && ok; i++) {
            const struct receiver *r = &rx[i];
            int on_box = r->p.x >= 0 && r->p.x <= 20 && r->p.y >= 0 && r->p.y <= 10;
            if (r->kind == SURF_GROUND)
                ok &= !on_box && r->p.z == 1.5 && r->n.z == 1 && r->mat->model == MAT_RIGID;
            else if (r->kind == SURF_ROOF)
                ok &= on_box && r->p.z == 8 + 1.5 && r->n.z == 1 && r->mat->model == MAT_MIKI;
            else if (r->kind == SURF_FACADE) /* 1.5 m out of a wall, at 2 or 6 m */
                ok &= (r->p.z == 2 || r->p.z == 6) && r->mat->model == MAT_MIKI && r->n.z == 0 &&
                      (fabs(r->p.x + 1.5) < 1e-12 || fabs(r->p.x - 21.5) < 1e-12 ||
                       fabs(r->p.y + 1.5) < 1e-12 || fabs(r->p.y - 11.5) < 1e-12) &&
                      fabs(fabs(r->n.x) + fabs(r->n.y) - 1) < 1e-15;
            else
                ok = 0;
        }
        snprintf(label, sizeof label, "receivers on %s: kinds, heights, normals, materials",
                 surf[k]);
        CHECK(ok, label);
        if (k == 3) {
            /* order: the grid row by row (x fastest), then the facades */
            int order = rx[0].p.x == -10 && rx[0].p.y == -10 && rx[1].p.x == -5 &&
                        rx[9].p.y == -5 && rx[62].p.x == 30 && rx[62].p.y == 20 &&
                        rx[63].kind == SURF_FACADE;
            CHECK(order, "the grid row by row, x fastest, then the facades");
            struct scene_hit h;
            CHECK(scene_intersect(s, v3(5, 5, 20), v3(0, 0, -1), INFINITY, &h) && h.t == 12 &&
                      h.kind == SURF_ROOF && h.n.z == 1,
                  "a box stands on the plane: its roof at 8 m");
            CHECK(scene_intersect(s, v3(-5, 5, 3), v3(1, 0, 0), INFINITY, &h) && h.t == 5 &&
                      h.kind == SURF_FACADE && h.n.x == -1 && h.mat->model == MAT_MIKI,
                  "its west wall faces -x, with the building material");
        }
        scene_free(s);
    }
}

/* Buildings on a sloping grid: z = 0.1 x. */
static void on_terrain(void)
{
    struct err e;
    char g[2000], *q = g;
    q += sprintf(q, "ncols 11\nnrows 3\nxllcorner -5\nyllcorner -15\ncellsize 10\n");
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 11; c++)
            q += sprintf(q, "%g ", 0.1 * 10 * c);
        q += sprintf(q, "\n");
    }
    put("slope.asc", g);
    struct scene *s =
        scene_load(put("slope.scene", "ground_dem = slope.asc\nbox_m = 10 -5 20 5 6\n"
                                      "polygon_m = 3  40 -5  60 -5  50 5\n"
                                      "receiver_spacing_m = 5\nreceiver_region_m = 0 70 0 0\n"),
                   &e);
    CHECK(s != NULL, "buildings on a sloping grid load");
    if (!s) {
        printf("# %s\n", e.msg);
        return;
    }
    struct scene_hit h;
    CHECK(scene_intersect(s, v3(15, 0, 50), v3(0, 0, -1), INFINITY, &h) &&
              fabs(h.p.z - 7) < 1e-12 && h.kind == SURF_ROOF,
          "a box's height counts from the lowest ground under it: 1 + 6 = 7 m");
    CHECK(scene_intersect(s, v3(50, 0, 50), v3(0, 0, -1), INFINITY, &h) && fabs(h.p.z - 7) < 1e-12,
          "a triangle's too: 4 + 3 = 7 m");
    CHECK(scene_intersect(s, v3(5, 0, 3), v3(1, 0, 0), INFINITY, &h) && fabs(h.t - 5) < 1e-12 &&
              h.kind == SURF_FACADE,
          "its walls reach down to the ground on the high side");
    int n;
    const struct receiver *rx = scene_receivers(s, &n);
    int ok = n == 15;
    for (int i = 0; i < n && ok; i++) {
        double x = rx[i].p.x;
        /* at y = 0 the triangle spans 45 <= x <= 55 (its edges count) */
        int roof = (x >= 10 && x <= 20) || (x >= 45 && x <= 55);
        ok &= roof ? rx[i].kind == SURF_ROOF && fabs(rx[i].p.z - 7) < 1e-12
                   : rx[i].kind == SURF_GROUND && fabs(rx[i].p.z - 0.1 * x) < 1e-12 &&
                         fabs(rx[i].n.x + 0.1 / sqrt(1.01)) < 1e-12;
    }
    CHECK(ok, "receivers on the slope and on the two roofs");
    scene_free(s);
    struct scene *b =
        scene_load(put("low.scene", "ground_dem = slope.asc\n\nbox_m = 10 -5 20 5 0.5\n"), &e);
    CHECK(!b && strstr(e.msg, "low.scene:3: box_m: a building below the ground"),
          "a box lower than the slope under it is refused");
    printf("# %s\n", e.msg);
    scene_free(b);
}

/* --receivers FILE: points placed on the surfaces they lie on. */
static void points(void)
{
    struct err e;
    struct scene *s =
        scene_load(put("pts.scene", "box_m = 0 0 20 10 8\nground_material = db 100000\n"), &e);
    if (!s) {
        CHECK(0, "the points' scene loads");
        printf("# %s\n", e.msg);
        return;
    }
    struct receiver *rx;
    const char *p =
        put("pts.csv", "x_m,y_m,z_m\n30,5,0\n5,5,8\n0,5,3\n50,50,10\n30,5,5e-7\n20,10,8\n");
    int n = scene_read_receivers(s, p, &rx, &e);
    CHECK(n == 6, "six points read");
    if (n == 6) {
        CHECK(rx[0].kind == SURF_GROUND && rx[0].n.z == 1 && rx[0].mat->model == MAT_DELANY_BAZLEY,
              "on the ground: ground, its normal and material");
        CHECK(rx[1].kind == SURF_ROOF && rx[1].n.z == 1 && rx[1].mat->model == MAT_RIGID,
              "on the roof: roof");
        CHECK(rx[2].kind == SURF_FACADE && rx[2].n.x == -1, "on the west wall: facade, facing -x");
        CHECK(rx[3].kind == SURF_FREE && rx[3].mat == NULL && rx[3].n.z == 0, "in the air: free");
        CHECK(rx[4].kind == SURF_GROUND, "5e-7 m above the ground: on it (within 1e-6 m)");
        CHECK(rx[5].kind == SURF_ROOF || rx[5].kind == SURF_FACADE,
              "on the roof's corner: on the building");
        CHECK(rx[0].p.x == 30 && rx[4].p.z == 5e-7, "positions as given");
        free(rx);
    }
    struct {
        const char *what, *text, *want;
    } bad[] = {
        {"a point inside a building", "x_m,y_m,z_m\n30,5,0\n5,5,3\n",
         ":3: the receiver (5, 5, 3) is inside the building of "},
        {"a point under the ground", "x_m,y_m,z_m\n30,5,-1\n",
         ":2: the receiver (30, 5, -1) is under the ground"},
        {"a point on the ground under a building", "x_m,y_m,z_m\n5,5,0\n",
         ":2: the receiver (5, 5, 0) is inside"},
        {"a point outside the domain", "x_m,y_m,z_m\n30,5,0\n500,5,2\n",
         ":3: the receiver (500, 5, 2) lies outside the scene's domain (x -50 to 70,"},
        {"a table without z_m", "x_m,y_m\n1,2\n", "z_m"},
        {"a value that is no number", "x_m,y_m,z_m\n1,2,high\n", ":2"},
        {"an infinite point", "x_m,y_m,z_m\n1,inf,3\n",
         ":2: column 2 'y_m': outside [-1e6, 1e6]: 'inf'"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        p = put("badpts.csv", bad[k].text);
        rx = (struct receiver *)&e; /* must come back NULL */
        int m = scene_read_receivers(s, p, &rx, &e);
        char label[200];
        snprintf(label, sizeof label, "--receivers: %s", bad[k].what);
        int ok = m == -1 && rx == NULL && strstr(e.msg, p) && strstr(e.msg, bad[k].want);
        CHECK(ok, label);
        printf("# %s\n", e.msg);
    }
    scene_free(s);
    s = scene_free_space();
    n = scene_read_receivers(s, put("pts.csv", "x_m,y_m,z_m\n1,2,3\n1,2,-3\n"), &rx, &e);
    CHECK(n == 2 && rx[0].kind == SURF_FREE && rx[1].kind == SURF_FREE,
          "free space: every point is free");
    if (n > 0) free(rx);
    scene_free(s);
}

/* tests/data/scene_town.scene: a valley grid, boxes, an L block and an OBJ
 * tower; its receivers against what each must be. */
static void town(void)
{
    struct err e;
    struct scene *s = scene_load("tests/data/scene_town.scene", &e);
    CHECK(s != NULL, "tests/data/scene_town.scene loads");
    if (!s) {
        printf("# %s\n", e.msg);
        return;
    }
    CHECK(scene_buildings(s) == 4, "4 buildings: 2 boxes, a polygon, a mesh");
    int n, counts[4] = {0}, bad = 0;
    const struct receiver *rx = scene_receivers(s, &n);
    for (int i = 0; i < n; i++) {
        const struct receiver *r = &rx[i];
        counts[r->kind]++;
        vec3 just_out = v3_add(r->p, v3_scale(r->n, 1e-3));
        for (int b = 0; b < scene_buildings(s); b++)
            bad += scene_inside_building(s, b, just_out);
        double zg = scene_ground_z(s, r->p.x, r->p.y);
        if (r->kind == SURF_GROUND)
            bad += fabs(r->p.z - zg - 1.5) > 1e-12 || r->mat->model != MAT_DELANY_BAZLEY;
        else
            bad += !(r->p.z > zg) || r->mat->model != MAT_RIGID;
        if (r->kind ==
            SURF_ROOF) { /* 1.5 m above the roof of a footprint holding it (edges count) */
            int on = 0;
            for (int b = 0; b < 3; b++)
                on |= poly_contains((const double(*)[2])s->bld[b].foot, s->bld[b].nfoot, r->p.x,
                                    r->p.y) &&
                      r->p.z == s->bld[b].z_roof + 1.5;
            bad += !on;
        }
    }
    printf("# %d receivers: %d ground, %d roof, %d facade\n", n, counts[0], counts[1], counts[2]);
    /* grid points under the extruded buildings, by their footprints */
    int under = 0, grid = 29 * 19;
    for (int j = 0; j < 19; j++)
        for (int i = 0; i < 29; i++)
            for (int b = 0; b < 3; b++)
                under += poly_contains((const double(*)[2])s->bld[b].foot, s->bld[b].nfoot,
                                       -140 + 10 * i, -90 + 10 * j);
    /* the tower's 8 m octagon holds the grid points (60, 30) (its apex: a steep roof,
     * no receiver), none other */
    CHECK(counts[0] == grid - under - 1 && counts[1] == under,
          "one receiver a grid point: ground, or roof");
    CHECK(bad == 0, "each outside every building, at 1.5 m above its surface, with its material");
    CHECK(counts[2] > 0 && counts[3] == 0, "facade receivers too, no free ones");
    struct receiver *p;
    int m = scene_read_receivers(s, "tests/data/scene_points.csv", &p, &e);
    CHECK(m == 3 && p[0].kind == SURF_FREE, "tests/data/scene_points.csv: 3 points in the air");
    if (m > 0) free(p);
    scene_free(s);
}

static void errors(void)
{
    /* {a file the scene names, its text, what is wrong, the scene, the message} */
    static const struct {
        const char *file, *text, *what, *scene, *want;
    } with[] = {
        {NULL, NULL, "an unknown key", "ground_z_m = 0\ngrund_material = rigid\n",
         ":2: unknown key 'grund_material'"},
        {NULL, NULL, "an unknown material", "\nground_material = grass\n",
         ":2: ground_material: unknown material 'grass'"},
        {NULL, NULL, "a bad resistivity", "ground_material = db x\n",
         ":1: ground_material: 'db' takes one flow"},
        {NULL, NULL, "spacing without a region", "receiver_spacing_m = 5\n",
         ":1: receiver_spacing_m: needs receiver_region_m"},
        {NULL, NULL, "a region without a spacing", "receiver_region_m = 0 1 0 1\n",
         ":1: receiver_region_m: needs receiver_spacing_m"},
        {NULL, NULL, "a zero spacing", "receiver_spacing_m = 0\nreceiver_region_m = 0 1 0 1\n",
         ":1: key 'receiver_spacing_m': 0 is outside (0, 1e5]"},
        {NULL, NULL, "a region upside down",
         "receiver_spacing_m = 1\nreceiver_region_m = 0 1 5 1\n",
         ":2: receiver_region_m: wants x0 x1"},
        {NULL, NULL, "a negative height",
         "receiver_spacing_m = 1\nreceiver_region_m = 0 1 0 1\nreceiver_height_m = -1\n",
         ":3: key 'receiver_height_m': -1 is outside [0, 1e4]"},
        {NULL, NULL, "an unknown receiver surface",
         "receiver_spacing_m = 1\nreceiver_region_m = 0 1 0 1\nreceiver_surfaces = ground wall\n",
         ":3: receiver_surfaces: unknown surface 'wall'"},
        {NULL, NULL, "a flat domain", "domain_m = 0 1 0 1 5 5\n",
         ":1: domain_m: z0 5 must be below z1 5"},
        {NULL, NULL, "a domain with 5 values", "domain_m = 0 1 0 1 5\n",
         ":1: key 'domain_m' takes 6 values, not 5"},
        {NULL, NULL, "an infinite ground", "ground_z_m = inf\n",
         ":1: key 'ground_z_m': inf is outside [-1e4, 1e4]"},
        {NULL, NULL, "a box upside down", "box_m = 10 0 0 10 5\n",
         ":1: box_m: wants x0 y0 x1 y1 height"},
        {NULL, NULL, "a box without height", "\nbox_m = 0 0 10 10 0\n",
         ":2: box_m: the height 0 must be positive"},
        {NULL, NULL, "a polygon of 2 corners", "polygon_m = 5 0 0 1 1\n",
         ":1: polygon_m: wants a height, then x y of 3 corners"},
        {NULL, NULL, "a polygon with a lone x", "polygon_m = 5 0 0 1 0 1 1 4\n",
         "odd count of values, not 8"},
        {NULL, NULL, "a self-intersecting polygon",
         "box_m = 0 0 1 1 1\npolygon_m = 5 0 0 10 10 10 0 0 10\n",
         ":2: polygon_m: self-intersecting footprint: edge 1-2 meets edge 3-4"},
        {NULL, NULL, "a polygon with a repeated corner", "polygon_m = 5 0 0 10 0 10 10 10 0 0 10\n",
         "corners 2 and 4 are the same point"},
        {NULL, NULL, "a missing mesh file", "mesh = nothere.obj\n", ":1: mesh: "},
        {NULL, NULL, "a missing mesh file (named)", "mesh = nothere.obj\n",
         "nothere.obj: No such file or directory"},
        {"one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n", "an open mesh", "mesh = one.obj\n",
         "one.obj: an open mesh: the edge"},
        {"tet.obj",
         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\nf 1 2 4\n",
         "a non-manifold mesh", "mesh = tet.obj\n", "a non-manifold mesh"},
        {"tet2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 3 4\n",
         "a mesh wound both ways", "mesh = tet2.obj\n", "wound the same way"},
        {"bad.obj", "# a comment\nv 0 0 0\nv 1 0\n", "an OBJ with a short vertex",
         "mesh = bad.obj\n", "bad.obj:3: 'v' takes x y z"},
        {"bad2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "an OBJ face out of range",
         "mesh = bad2.obj\n", "bad2.obj:4: corner 3 '7': not a vertex index"},
        {"bad3.obj", "v 0 0 0\ncurv 0 1 1 2\n", "an OBJ with free-form geometry",
         "mesh = bad3.obj\n", "bad3.obj:2: 'curv': not an OBJ statement"},
        {NULL, NULL, "a mesh of another format", "mesh = house.ply\n",
         "house.ply: a mesh file is .stl or .obj"},
        {NULL, NULL, "a mesh with a negative scale", "mesh = tet.obj -2\n",
         ":1: mesh: the scale -2 must be positive"},
        {NULL, NULL, "a mesh with a bad material", "mesh = tet.obj 2 wood\n",
         ":1: mesh: unknown material 'wood'"},
        {"deep.obj", "v 0 0 -9\nv 1 0 -9\nv 0 1 -9\nv 0 0 -8\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n",
         "a mesh below the ground", "mesh = deep.obj\n", "a building below the ground"},
        {"hdr.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncelsize 1\n1 2 3\n4 5 6\n",
         "a grid with an unknown header key", "ground_dem = hdr.asc\n",
         "hdr.asc:5: unknown header key 'celsize'"},
        {"hdr2.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2 3\n4 5 6\n",
         "a grid without cellsize", "ground_dem = hdr2.asc\n",
         "hdr2.asc:4: the header lacks cellsize"},
        {"hdr3.asc", "ncols 3.5\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n",
         "a grid with a fractional ncols", "ground_dem = hdr3.asc\n",
         "ncols 3.5: must be a whole number"},
        {"hdr4.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcenter 0\ncellsize -1\n1 2 3\n4 5 6\n",
         "a grid with a negative cellsize", "ground_dem = hdr4.asc\n",
         "hdr4.asc:5: cellsize -1 m: below 0.01 m"},
        {"tiny.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1e-6\n1 2 3\n4 5 6\n",
         "a grid of micrometre cells", "ground_dem = tiny.asc\n",
         "tiny.asc:5: cellsize 1e-06 m: below 0.01 m"},
        {"far.asc", "ncols 3\nnrows 2\nxllcorner 1e300\nyllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n",
         "a grid 1e300 m out", "ground_dem = far.asc\n",
         "far.asc:3: xllcorner 1e+300: the grid's x runs from 1e+300"},
        {"edge.asc",
         "ncols 3\nnrows 2\nxllcorner 0\nyllcenter 999900\ncellsize 200\n1 2 3\n4 5 6\n",
         "a grid reaching past 1e6 m", "ground_dem = edge.asc\n",
         "edge.asc:4: yllcenter 999900: the grid's y runs from 999900 to 1.0001e+06 m, beyond "
         "+-1e+06 m"},
        {"high.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 2e4 6\n",
         "a grid 20 km high", "ground_dem = high.asc\n",
         "high.asc:7: row 2, column 2: the height 20000 m is outside [-10000, 10000]"},
        {NULL, NULL, "a polygon corner a million metres out",
         "box_m = 0 0 10 10 5\npolygon_m = 5 0 20 1000000 20 0 30\n",
         ":2: polygon_m: x from 0 to 1e+06 m: the scene spans 1e+06 m along x with it, 10 m "
         "without"},
        {NULL, NULL, "a receiver region far from the buildings",
         "box_m = 0 0 10 10 5\nbox_m = 20 0 30 10 5\n"
         "receiver_spacing_m = 10\nreceiver_region_m = 500000 500100 0 100\n",
         ":4: receiver_region_m: x from 500000 to 500100 m: the scene spans 5e+05 m along x with "
         "it, 30 m without"},
        {NULL, NULL, "a box far outside domain_m",
         "domain_m = -100 100 -100 100 -10 200\nbox_m = 0 0 10 10 5\n"
         "box_m = 0 200000 10 200010 5\n",
         ":3: box_m: y runs from 200000 to 200010 m, 2e+05 m outside the domain (domain_m on line "
         "1"},
        {NULL, NULL, "a box given twice",
         "box_m = 0 0 10 10 5\nbox_m = 20 0 30 10 5\nbox_m = 0 0 10 10 5\n",
         ":3: box_m: the same building as box_m on line 1 (given twice"},
        {NULL, NULL, "a polygon that is a box given before",
         "box_m = 0 0 10 10 5\npolygon_m = 5  10 10 0 10 0 0 10 0\n",
         ":2: polygon_m: the same building as box_m on line 1"},
        {"tet3.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n",
         "a mesh given twice", "mesh = tet3.obj 2\nbox_m = 20 0 30 10 5\nmesh = tet3.obj 2\n",
         ":3: mesh: the same building as mesh on line 1"},
        {NULL, NULL, "a receiver grid outside domain_m",
         "domain_m = -100 100 -100 100 -10 200\n"
         "receiver_spacing_m = 10\nreceiver_region_m = 0 150 0 50\n",
         ":3: the receiver (110, 0, 0) on the ground lies outside the domain (domain_m on "},
        {NULL, NULL, "roof receivers above domain_m",
         "domain_m = -100 100 -100 100 -10 20\nbox_m = 0 0 10 10 30\n"
         "receiver_spacing_m = 10\nreceiver_region_m = 0 10 0 10\n",
         ":4: the receiver (0, 0, 30) on the roof lies outside the domain"},
        {"nod.asc",
         "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value -9999\n"
         "1 2 3\n4 5 -9999\n",
         "a grid with NODATA", "ground_dem = nod.asc\n", "nod.asc:8: row 2, column 3: NODATA"},
        {"short.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 5\n",
         "a grid short of values", "ground_dem = short.asc\n",
         "short.asc:7: the grid ends after 5 of its 6 values"},
        {"long.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n7\n",
         "a grid with values to spare", "ground_dem = long.asc\n",
         "long.asc:8: more than the 3 x 2 values"},
        {"word.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 five 6\n",
         "a grid with a word for a value", "ground_dem = word.asc\n",
         "word.asc:7: row 2, column 2: not a number: 'five'"},
        {NULL, NULL, "a grid and a plane", "ground_z_m = 1\nground_dem = word.asc\n",
         ":2: ground_dem: a grid, and ground_z_m on line 1"},
        {NULL, NULL, "a missing grid", "ground_dem = none.asc\n", ":1: ground_dem: "},
    };
    for (size_t k = 0; k < sizeof with / sizeof *with; k++) {
        if (with[k].file) put(with[k].file, with[k].text);
        bad(with[k].what, with[k].scene, with[k].want);
    }
    struct err e;
    char missing[600];
    snprintf(missing, sizeof missing, "%s/nowhere.scene", scratch_dir);
    CHECK(!scene_load(missing, &e) && strstr(e.msg, missing), "a missing scene file is named");
}

int main(void)
{
    if (scratch_open("test_scene")) return 1;
    free_space();
    plane();
    receivers();
    on_terrain();
    points();
    town();
    errors();
    if (scratch_close()) return 1;
    return check_done();
}
