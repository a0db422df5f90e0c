/* The scene's geometry: Embree's intersections against a brute-force double
 * ray-triangle test on random rays (identical hits), from 1 and 2 threads;
 * terrain heights against the grid's values; footprints (ear clipping
 * against the shoelace area, self-intersections); meshes (closed, wound
 * outwards); normals facing the air. */
#include "check.h"
#include "scene_int.h"
#include "shapes.h"
#include "scenecase.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static vec3 rnd_dir(unsigned long long *st)
{
    double z = 2 * rnd(st) - 1, a = 2 * M_PI * rnd(st), r = sqrt(1 - z * z);
    return v3(r * cos(a), r * sin(a), z);
}

/* The first surface by testing every triangle and the plane in double. */
static int brute(const struct scene *s, vec3 o, vec3 d, double tmax, double *t, int *k)
{
    *t = INFINITY;
    *k = -1;
    for (int i = 0; i < s->tr.nt; i++) {
        double ti;
        if (tris_ray(&s->tr, i, o, d, 0, &ti) && ti > 1e-9 && ti <= tmax && ti < *t) {
            *t = ti;
            *k = i;
        }
    }
    if (s->has_ground && !s->dem.z && d.z != 0) {
        double tg = (s->ground_z - o.z) / d.z;
        if (tg > 1e-9 && tg <= tmax && tg <= *t) {
            *t = tg;
            *k = -2;
        }
    }
    return *k != -1;
}

struct cmp {
    int rays, hits, same_hit, same_t, self_starts;
    double worst_dt;
};

/* Random rays: from the air inside the domain, and from random points on
 * random triangles into the air (reflections start so). */
static void compare(const struct scene *s, int n, unsigned long long seed, struct cmp *c)
{
    memset(c, 0, sizeof *c);
    double box[6];
    scene_domain(s, box);
    for (int r = 0; r < n; r++) {
        unsigned long long st = seed + 7919ull * (unsigned long long)r;
        rnd(&st);
        vec3 o, d = rnd_dir(&st);
        double tmax = rnd(&st) < 0.3 ? INFINITY : 400 * rnd(&st);
        if (r % 3 == 2 && s->tr.nt) { /* a start on a surface */
            int k = (int)(rnd(&st) * s->tr.nt);
            double u = rnd(&st), v = rnd(&st);
            if (u + v > 1) u = 1 - u, v = 1 - v;
            const double *a = s->tr.v[s->tr.t[k][0]], *b = s->tr.v[s->tr.t[k][1]],
                         *cc = s->tr.v[s->tr.t[k][2]];
            o = v3(a[0] + u * (b[0] - a[0]) + v * (cc[0] - a[0]),
                   a[1] + u * (b[1] - a[1]) + v * (cc[1] - a[1]),
                   a[2] + u * (b[2] - a[2]) + v * (cc[2] - a[2]));
            vec3 nn = tris_normal(&s->tr, k);
            if (v3_dot(d, nn) < 0) d = v3_sub(d, v3_scale(nn, 2 * v3_dot(d, nn)));
            c->self_starts++;
        } else {
            o = v3(box[0] + (box[1] - box[0]) * rnd(&st), box[2] + (box[3] - box[2]) * rnd(&st),
                   scene_ground_z(s, 0, 0) + 60 * rnd(&st));
            o.z = fmax(o.z, scene_ground_z(s, o.x, o.y) + 0.01);
            int in = 0;
            for (int b = 0; b < s->nbld && !in; b++)
                in = scene_inside_building(s, b, o);
            if (in) continue;
        }
        struct scene_hit h;
        double tb;
        int kb;
        int eh = scene_intersect(s, o, d, tmax, &h), bh = brute(s, o, d, tmax, &tb, &kb);
        c->rays++;
        c->hits += bh;
        if (eh != bh) {
            if (c->rays - c->same_hit < 4)
                printf("#   ray %d: Embree %d (t %.17g), brute %d (t %.17g)\n", r, eh, eh ? h.t : 0,
                       bh, tb);
            continue;
        }
        c->same_hit++;
        if (!eh) {
            c->same_t++;
            continue;
        }
        double dt = fabs(h.t - tb);
        c->worst_dt = fmax(c->worst_dt, dt);
        vec3 nb = kb >= 0 ? tris_normal(&s->tr, kb) : v3(0, 0, 1);
        /* the same surface: the same distance, and the same plane (a tie at a
         * shared edge may pick the other triangle, of the same plane) */
        if (dt <= 1e-9 * (1 + tb) && (v3_norm(v3_sub(h.n, nb)) < 1e-12 || dt == 0))
            c->same_t++;
        else if (c->rays - c->same_t < 4)
            printf("#   ray %d: t %.17g vs %.17g, n (%g %g %g) vs (%g %g %g)\n", r, h.t, tb, h.n.x,
                   h.n.y, h.n.z, nb.x, nb.y, nb.z);
    }
}

/* A city: boxes on a grid, a concave polygon, a mesh, on a plane or a grid. */
static struct scene *city(int dem, int nb, struct err *e)
{
    char *text = malloc(1 << 20), *p = text;
    p += sprintf(p, "name = \"test city\"\n");
    if (dem) {
        char *g = malloc(1 << 16), *q = g;
        q += sprintf(
            q,
            "ncols 9\nnrows 7\nxllcorner -240\nyllcorner -180\ncellsize 60\nNODATA_value -9999\n");
        for (int r = 0; r < 7; r++) {
            for (int c = 0; c < 9; c++)
                q += sprintf(q, " %.3f", 3 * sin(0.7 * c) + 2 * cos(1.1 * r) + 0.25 * c);
            q += sprintf(q, "\n");
        }
        put("city.asc", g);
        free(g);
        p += sprintf(p, "ground_dem = city.asc\n");
    } else {
        p += sprintf(p, "ground_z_m = 1.5\n");
    }
    unsigned long long st = 12345;
    for (int b = 0; b < nb; b++) {
        double x = -200 + 400 * rnd(&st), y = -150 + 300 * rnd(&st), w = 5 + 15 * rnd(&st),
               l = 5 + 25 * rnd(&st), h = 12 + 30 * rnd(&st);
        p += sprintf(p, "box_m = %.3f %.3f %.3f %.3f %.3f\n", x, y, x + w, y + l, h);
    }
    /* an L and a star: concave */
    p += sprintf(p, "polygon_m = 25  -30 -30  10 -30  10 -20  -20 -20  -20 10  -30 10\n");
    p += sprintf(p, "polygon_m = 18");
    for (int k = 0; k < 10; k++) {
        double a = 2 * M_PI * k / 10, r = k % 2 ? 8 : 20;
        p += sprintf(p, "  %.6f %.6f", 60 + r * cos(a), 60 + r * sin(a));
    }
    p += sprintf(p, "\nmesh = tower.obj 1 db 500000\n");
    sprintf(p, "receiver_spacing_m = 20\nreceiver_region_m = -200 200 -150 150\n");
    /* a tower: an octagonal prism with a pyramid roof, wound inwards on purpose */
    char *o = malloc(1 << 14), *q = o;
    double z0 = dem ? -10 : 0;
    for (int k = 0; k < 8; k++) {
        double a = 2 * M_PI * k / 8;
        q += sprintf(q, "v %.9f %.9f %g\nv %.9f %.9f 40\n", -100 + 7 * cos(a), 100 + 7 * sin(a), z0,
                     -100 + 7 * cos(a), 100 + 7 * sin(a));
    }
    q += sprintf(q, "v -100 100 52\nv -100 100 %g\n", z0);
    for (int k = 0; k < 8; k++) {
        int a = 2 * k + 1, b = 2 * ((k + 1) % 8) + 1;           /* 1-based: bottom a, top a+1 */
        q += sprintf(q, "f %d %d %d %d\n", a, a + 1, b + 1, b); /* inwards */
        q += sprintf(q, "f %d %d 17\n", b + 1, a + 1);
        q += sprintf(q, "f %d/1 %d/1 -1\n", a, b);
    }
    put("tower.obj", o);
    free(o);
    const char *path = put("city.scene", text);
    free(text);
    return scene_load(path, e);
}

static void intersections(int dem)
{
    struct err e;
    struct scene *s = city(dem, 120, &e);
    CHECK(s != NULL, dem ? "a city on a terrain grid loads" : "a city on a plane loads");
    if (!s) {
        printf("# %s\n", e.msg);
        return;
    }
    printf("# %d triangles, %d buildings\n", scene_triangles(s), scene_buildings(s));
    struct cmp c;
    compare(s, 6000, dem ? 99 : 7, &c);
    printf("# %d rays (%d from surfaces), %d hits; worst |dt| %.3g m\n", c.rays, c.self_starts,
           c.hits, c.worst_dt);
    CHECK(c.same_hit == c.rays && c.rays > 5000,
          "Embree and brute force agree on hit or miss on every ray");
    CHECK(c.same_t == c.rays, "and on the distance (to 1e-9 relative) and the surface hit");
    /* the same from two threads, ray by ray */
    int n = 4000, diff = 0;
    struct scene_hit *h1 = calloc((size_t)n, sizeof *h1), *h2 = calloc((size_t)n, sizeof *h2);
    int *k1 = calloc((size_t)n, sizeof *k1), *k2 = calloc((size_t)n, sizeof *k2);
    for (int pass = 0; pass < 2; pass++) {
        struct scene_hit *h = pass ? h2 : h1;
        int *k = pass ? k2 : k1;
#pragma omp parallel for num_threads(pass ? 2 : 1) schedule(dynamic, 7)
        for (int r = 0; r < n; r++) {
            unsigned long long st = 4242 + 31ull * (unsigned long long)r;
            rnd(&st);
            vec3 o = v3(-220 + 440 * rnd(&st), -170 + 340 * rnd(&st), 20 + 80 * rnd(&st));
            memset(&h[r], 0, sizeof h[r]);
            k[r] = scene_intersect(s, o, rnd_dir(&st), INFINITY, &h[r]);
        }
    }
    for (int r = 0; r < n; r++)
        diff += k1[r] != k2[r] || memcmp(&h1[r], &h2[r], sizeof h1[r]) != 0;
    CHECK(diff == 0, "1 and 2 threads: bit-identical hits");
    free(h1), free(h2), free(k1), free(k2);

    /* normals face the air: just along the normal is outside every
     * building, just against it inside the triangle's own (walls and roofs
     * of every building; the terrain has air above) */
    int bad_out = 0, bad_in = 0, tested = 0;
    for (int k = 0; k < s->tr.nt; k++) {
        int b = s->tr.bld[k];
        vec3 nn = tris_normal(&s->tr, k);
        const double *a = s->tr.v[s->tr.t[k][0]], *bb = s->tr.v[s->tr.t[k][1]],
                     *cc = s->tr.v[s->tr.t[k][2]];
        vec3 m =
            v3((a[0] + bb[0] + cc[0]) / 3, (a[1] + bb[1] + cc[1]) / 3, (a[2] + bb[2] + cc[2]) / 3);
        if (b < 0) {
            bad_out += nn.z <= 0;
            continue;
        }
        if (m.z < scene_ground_z(s, m.x, m.y) + 0.1) continue; /* a buried part of a wall */
        tested++;
        vec3 out = v3_add(m, v3_scale(nn, 1e-3)), in = v3_sub(m, v3_scale(nn, 1e-3));
        bad_out += scene_inside_building(s, b, out); /* (buildings may overlap) */
        bad_in += !scene_inside_building(s, b, in);
    }
    printf("# %d building triangles tested\n", tested);
    CHECK(bad_out == 0,
          "every normal points to the air (terrain up; 1 mm out of a building is outside it)");
    CHECK(bad_in == 0, "1 mm against a building's normal is inside it");
    scene_free(s);
}

static void terrain(void)
{
    struct err e;
    put("t.asc", "ncols 4\nnrows 3\nxllcenter 100\nyllcenter 200\ncellsize 10\n"
                 "1 2 3 4\n5 6 7 8\n9 10 11.5 12\n");
    struct scene *s =
        scene_load(put("t.scene", "ground_dem = t.asc\nground_material = miki 20000\n"), &e);
    CHECK(s != NULL, "a 4 x 3 grid (xllcenter) loads");
    if (!s) {
        printf("# %s\n", e.msg);
        return;
    }
    /* rows run north to south: the last row is at y = 200 */
    const double want[3][4] = {{9, 10, 11.5, 12}, {5, 6, 7, 8}, {1, 2, 3, 4}};
    int nodes = 1;
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 4; i++)
            nodes &= scene_ground_z(s, 100 + 10 * i, 200 + 10 * j) == want[j][i];
    CHECK(nodes, "at the nodes: the grid's values exactly, the last row south");
    /* in a cell, linear on its two triangles (the diagonal from (i, j) to (i+1, j+1)) */
    CHECK_NEAR(scene_ground_z(s, 107, 202), 9 + 0.7 * (10 - 9) + 0.2 * (6 - 10), 1e-12,
               "below the diagonal: the plane of (i,j) (i+1,j) (i+1,j+1)");
    CHECK_NEAR(scene_ground_z(s, 102, 207), 9 + 0.7 * (5 - 9) + 0.2 * (6 - 5), 1e-12,
               "above it: the plane of (i,j) (i+1,j+1) (i,j+1)");
    CHECK(scene_ground_z(s, 50, 190) == 9 && scene_ground_z(s, 500, 500) == 4 &&
              scene_ground_z(s, 115, 100) == 10.75 && scene_ground_z(s, 125, 300) == 3.5,
          "outside: the nearest edge value");
    /* rays hit the surface scene_ground_z describes, inside and outside the grid */
    int agree = 1;
    unsigned long long st = 5;
    for (int r = 0; r < 2000; r++) {
        double x = 60 + 110 * rnd(&st), y = 170 + 80 * rnd(&st);
        vec3 o = v3(x, y, 40);
        struct scene_hit h;
        vec3 d = v3_unit(v3(0.3 * (rnd(&st) - 0.5), 0.3 * (rnd(&st) - 0.5), -1));
        if (!scene_intersect(s, o, d, INFINITY, &h)) {
            agree = 0;
            continue;
        }
        agree &= fabs(h.p.z - scene_ground_z(s, h.p.x, h.p.y)) < 1e-9 && h.kind == SURF_GROUND &&
                 h.n.z > 0 && h.mat->model == MAT_MIKI;
    }
    CHECK(agree, "2000 rays down meet the terrain on scene_ground_z, facing up, with its material");
    scene_free(s);

    /* the terrain's range under a footprint (where buildings stand) against
     * dense sampling: never below the lowest point found, and near it */
    struct dem g = {9, 7, -3, 2, 1.7, NULL};
    g.z = malloc(63 * sizeof *g.z);
    for (int i = 0; i < 63; i++)
        g.z[i] = 3 * sin(1.3 * i) + 0.5 * (i % 9);
    double star[14][2];
    for (int k = 0; k < 14; k++) {
        double a = 2 * M_PI * k / 14, r = k % 2 ? 2.2 : 5.5;
        star[k][0] = 3.9 + r * cos(a), star[k][1] = 6.8 + r * sin(a); /* reaches past the grid */
    }
    double lo, hi, slo = INFINITY, shi = -INFINITY;
    dem_range_over(&g, (const double(*)[2])star, 14, &lo, &hi);
    for (int k = 0; k < 14; k++) /* the edges, finely */
        for (int m = 0; m <= 4000; m++) {
            double f = m / 4000.0, x = star[k][0] + f * (star[(k + 1) % 14][0] - star[k][0]),
                   y = star[k][1] + f * (star[(k + 1) % 14][1] - star[k][1]), z = dem_z(&g, x, y);
            slo = fmin(slo, z), shi = fmax(shi, z);
        }
    for (int m = 0; m < 400000; m++) { /* and the inside */
        double x = -2 + 12 * rnd(&st), y = 1 + 12 * rnd(&st);
        if (!poly_contains((const double(*)[2])star, 14, x, y)) continue;
        double z = dem_z(&g, x, y);
        slo = fmin(slo, z), shi = fmax(shi, z);
    }
    printf("# range %.6f .. %.6f, sampled %.6f .. %.6f\n", lo, hi, slo, shi);
    /* 4000 steps an edge of ~5 m at slopes < 10: 0.013 m between samples */
    CHECK(slo >= lo - 1e-12 && shi <= hi + 1e-12,
          "no sample under the footprint is outside the range found");
    CHECK(slo - lo < 0.02 && hi - shi < 0.02, "and the samples come within 0.02 m of both ends");
    free(g.z);
}

static void footprints(void)
{
    /* a concave comb, its area by the shoelace formula against the triangles' */
    double p[][2] = {{0, 0},   {50, 0},  {50, 30}, {40, 30}, {40, 10}, {30, 10},
                     {30, 30}, {20, 30}, {20, 10}, {10, 10}, {10, 30}, {0, 30}};
    int n = 12;
    char why[200];
    CHECK(shape_check(p, &n, why, sizeof why) == 0 && n == 12, "a comb is a simple polygon");
    double shoelace = 0;
    for (int i = 0; i < n; i++)
        shoelace += p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1];
    shoelace /= 2;
    int tri[12][3], nt = shape_triangulate((const double(*)[2])p, n, tri);
    double sum = 0;
    int ccw = 1;
    for (int k = 0; k < nt; k++) {
        const double *a = p[tri[k][0]], *b = p[tri[k][1]], *c = p[tri[k][2]];
        double ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
        ccw &= ar > 0;
        sum += ar;
    }
    CHECK(nt == n - 2 && ccw, "ear clipping: n - 2 triangles, all counter-clockwise");
    CHECK_NEAR(sum, shoelace, 1e-9 * shoelace, "the roof's area is the shoelace area (1100 m2)");
    CHECK_NEAR(shoelace, 1100, 1e-12, "which is 50 x 30 less the two 10 x 20 notches");
    /* a star with 40 points, clockwise: turned, then clipped */
    double star[80][2];
    n = 80;
    for (int k = 0; k < n; k++) {
        double a = -2 * M_PI * k / n, r = k % 2 ? 3 + 0.01 * k : 11;
        star[k][0] = 1e5 + r * cos(a); /* far from the origin, as map coordinates are */
        star[k][1] = -4e5 + r * sin(a);
    }
    CHECK(shape_check(star, &n, why, sizeof why) == 0,
          "a clockwise star far from the origin is simple");
    CHECK(shape_area((const double(*)[2])star, n) > 0, "and is turned counter-clockwise");
    int(*st)[3] = malloc(80 * sizeof *st);
    nt = shape_triangulate((const double(*)[2])star, n, st);
    sum = 0;
    for (int k = 0; k < nt; k++) {
        const double *a = star[st[k][0]], *b = star[st[k][1]], *c = star[st[k][2]];
        sum += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    }
    /* its area in closed form: the triangles (centre, corner k, corner k+1) */
    double exact = 0;
    for (int k = 0; k < n; k++) {
        double r0 = k % 2 ? 3 + 0.01 * k : 11, r1 = (k + 1) % 2 ? 3 + 0.01 * ((k + 1) % n) : 11;
        exact += 0.5 * r0 * r1 * sin(2 * M_PI / n);
    }
    CHECK(nt == 78, "the star: 78 triangles");
    /* corners at 4e5 m carry 6e-11 m of rounding: areas to 1e-8 m2 */
    CHECK_NEAR(sum, exact, 1e-8, "the star's roof area is its exact area");
    CHECK_NEAR(shape_area((const double(*)[2])star, n), exact, 1e-8, "and so is its shoelace area");
    free(st);
    double bow[4][2] = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
    n = 4;
    CHECK(shape_check(bow, &n, why, sizeof why) < 0 &&
              strstr(why, "self-intersecting footprint: edge 1-2 meets edge 3-4"),
          "a bow tie is self-intersecting");
    printf("# %s\n", why);
    double touch[5][2] = {{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}};
    n = 5;
    CHECK(shape_check(touch, &n, why, sizeof why) < 0 && strstr(why, "self-intersecting"),
          "a corner touching another edge is refused");
    double ring[5][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}};
    n = 5;
    CHECK(shape_check(ring, &n, why, sizeof why) == 0 && n == 4,
          "a closed ring drops its repeated last corner");
    double fold[4][2] = {{0, 0}, {10, 0}, {5, 0}, {5, 5}};
    n = 4;
    CHECK(shape_check(fold, &n, why, sizeof why) < 0, "an edge folding back is refused");
    double line[3][2] = {{0, 0}, {1, 1}, {2, 2}};
    n = 3;
    CHECK(shape_check(line, &n, why, sizeof why) < 0 && strstr(why, "folds back"),
          "three corners in a line fold back");
    double sq[4][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    CHECK(poly_contains((const double(*)[2])sq, 4, 4, 2) &&
              poly_contains((const double(*)[2])sq, 4, 0, 0) &&
              !poly_contains((const double(*)[2])sq, 4, 4.0000001, 2),
          "contains: edges and corners are inside, just past them is not");
    CHECK(!poly_inside((const double(*)[2])sq, 4, 4, 2, 1e-6) &&
              poly_inside((const double(*)[2])sq, 4, 3.99, 2, 1e-6),
          "strictly inside: not on an edge");
}

static void meshes(void)
{
    struct err e;
    /* the unit cube, wound outwards, in ASCII STL, as 12 triangles */
    static const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    char stl[8192], *p = stl;
    p += sprintf(p, "solid cube\n");
    for (int f = 0; f < 6; f++)
        for (int h = 0; h < 2; h++) {
            int c[3] = {q[f][0], q[f][1 + h], q[f][2 + h]};
            p += sprintf(p, "facet normal 0 0 0\nouter loop\n");
            for (int k = 0; k < 3; k++)
                p += sprintf(p, "vertex %d %d %d\n", 10 + 4 * (c[k] & 1), 20 + 4 * (c[k] >> 1 & 1),
                             8 * (c[k] >> 2 & 1));
            p += sprintf(p, "endloop\nendfacet\n");
        }
    sprintf(p, "endsolid cube\n");
    put("cube.stl", stl);
    struct scene *s = scene_load(put("m.scene", "mesh = cube.stl 0.5\n"), &e);
    CHECK(s && scene_triangles(s) == 12 && scene_buildings(s) == 1,
          "an STL cube, scaled by 0.5: 12 triangles");
    if (s) {
        struct scene_hit h;
        CHECK(scene_intersect(s, v3(6, 11, 10), v3(0, 0, -1), INFINITY, &h) && h.t == 6 &&
                  h.kind == SURF_ROOF && h.n.z == 1,
              "its top at z = 4 is a roof, facing up");
        CHECK(scene_intersect(s, v3(0, 11, 2), v3(1, 0, 0), INFINITY, &h) && h.t == 5 &&
                  h.kind == SURF_FACADE && h.n.x == -1,
              "its side at x = 5 is a facade facing -x");
        CHECK(h.mat->model == MAT_RIGID, "buildings default to rigid");
        CHECK(scene_inside_building(s, 0, v3(6, 11, 2)) &&
                  !scene_inside_building(s, 0, v3(8, 11, 2)),
              "inside: by the parity of crossings");
    }
    scene_free(s);
}

int main(void)
{
    if (scratch_open("test_scene_geom")) return 1;
    intersections(0);
    intersections(1);
    terrain();
    footprints();
    meshes();
    if (scratch_close()) return 1;
    return check_done();
}
