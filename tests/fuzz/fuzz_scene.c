/* fuzz_scene: a fuzz target for the scene file (scene/1,
 * beamtrace/scene_load.c and the terrain, buildings, meshes and receivers it
 * builds).  The input is the file; beside it are the grid and the meshes it
 * may name: scene_town.asc, scene_tower.obj and tet.stl.  A scene that
 * loads is queried: its terrain height, a few segments, its receivers. */
#include "fuzz.h"
#include "scene.h"

#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A binary STL tetrahedron, 10 m on a side, its corner at (100, 100, 0). */
static void write_tet(void)
{
    static const float c[4][3] = {{100, 100, 0}, {110, 100, 0}, {100, 110, 0}, {100, 100, 10}};
    static const int t[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    unsigned char b[84 + 4 * 50] = "fuzz tetrahedron";
    b[80] = 4;
    for (int k = 0; k < 4; k++) {
        unsigned char *r = b + 84 + 50 * k;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                union {
                    float f;
                    uint32_t u;
                } x = {c[t[k][i]][j]};
                for (int q = 0; q < 4; q++)
                    r[12 + 12 * i + 4 * j + q] = (unsigned char)(x.u >> (8 * q));
            }
    }
    fuzz_file("tet.stl", b, sizeof b);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready;
    if (!ready) {
        fuzz_fixture("tests/data/scene_town.asc", "scene_town.asc", NULL);
        fuzz_fixture("tests/data/scene_tower.obj", "scene_tower.obj", NULL);
        write_tet();
        ready = 1;
    }
    struct err e;
    struct scene *s = scene_load(fuzz_file("fuzz.scene", data, size), &e);
    if (!s) return 0;
    double box[6];
    scene_domain(s, box);
    (void)scene_ground_z(s, 0, 0);
    (void)scene_ground_z(s, 1e4, -1e4);
    const vec3 org[3] = {{0, 0, 1000}, {-500, 10, 50}, {60, 30, 200}};
    const vec3 dir[3] = {{0, 0, -1}, {1, 0, 0}, {0.6, 0, -0.8}};
    for (int k = 0; k < 3; k++) {
        struct scene_hit hit;
        if (scene_intersect(s, org[k], dir[k], 1e4, &hit) &&
            (!isfinite(hit.t) || hit.t <= 0 || hit.t > 1e4))
            fuzz_finding("scene_intersect: a hit at t = %g on a segment of (0, 1e4]", hit.t);
    }
    int n;
    (void)scene_receivers(s, &n);
    (void)scene_triangles(s);
    (void)scene_buildings(s);
    scene_free(s);
    return 0;
}
