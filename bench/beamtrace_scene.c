/* beamtrace_scene: the scene's intersection queries, Embree against the
 * brute-force double test, on a generated city.
 *
 *   beamtrace_scene DIR NBOX [DEM]
 *
 * writes DIR/city.scene (NBOX boxes of 10 triangles each on a 1 km x 1 km
 * square, on a plane, or on a 41 x 41 terrain grid if DEM is given), loads
 * it, and times scene_intersect on segments like a tracer's steps (random
 * starts between the ground and 60 m, random directions, 100 m long) on one
 * thread and on all, and the brute force on one (up to 4000 segments or
 * about 1 s); checks that every answer agrees (the brute force's, and all
 * threads' to the bit).  Prints one line of key=value; exit 1 on a
 * disagreement. */
#include "scene_int.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double rnd(unsigned long long *st)
{
    *st ^= *st >> 12;
    *st ^= *st << 25;
    *st ^= *st >> 27;
    return (double)((*st * 2685821657736338717ull) >> 11) / 9007199254740992.0;
}

struct seg {
    vec3 o, d;
};

static int brute(const struct scene *s, struct seg q, double tmax, double *t)
{
    int k = -1;
    *t = INFINITY;
    for (int i = 0; i < s->tr.nt; i++) {
        double ti;
        if (tris_ray(&s->tr, i, q.o, q.d, 0, &ti) && ti > 1e-9 && ti <= tmax && ti < *t)
            *t = ti, k = i;
    }
    if (!s->dem.z && q.d.z != 0) {
        double tg = (s->ground_z - q.o.z) / q.d.z;
        if (tg > 1e-9 && tg <= tmax && tg <= *t) *t = tg, k = -2;
    }
    return k != -1;
}

static const char *write_city(const char *dir, int nbox, int dem)
{
    static char path[600];
    char gp[600];
    snprintf(gp, sizeof gp, "%s/city.asc", dir);
    if (dem) {
        FILE *g = fopen(gp, "w");
        if (!g) return NULL;
        fprintf(g, "ncols 41\nnrows 41\nxllcenter -500\nyllcenter -500\ncellsize 25\n");
        for (int r = 0; r < 41; r++)
            for (int c = 0; c < 41; c++)
                fprintf(g, "%.3f%c", 4 * sin(0.3 * c) * cos(0.2 * r) + 0.02 * c * 25,
                        c == 40 ? '\n' : ' ');
        fclose(g);
    }
    snprintf(path, sizeof path, "%s/city.scene", dir);
    FILE *fp = fopen(path, "w");
    if (!fp) return NULL;
    fprintf(fp, "%s\n", dem ? "ground_dem = city.asc" : "ground_z_m = 0");
    /* boxes in the cells of a square grid, each inside its cell */
    int side = (int)ceil(sqrt(nbox));
    double cell = 1000.0 / side;
    unsigned long long st = 2024;
    for (int b = 0; b < nbox; b++) {
        double x = -500 + cell * (b % side), y = -500 + cell * (b / side);
        double w = cell * (0.3 + 0.6 * rnd(&st)), l = cell * (0.3 + 0.6 * rnd(&st));
        fprintf(fp, "box_m = %.4f %.4f %.4f %.4f %.3f\n", x + 0.05 * cell, y + 0.05 * cell,
                x + 0.05 * cell + w, y + 0.05 * cell + l, 6 + 40 * rnd(&st));
    }
    fclose(fp);
    return path;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: beamtrace_scene DIR NBOX [DEM]\n");
        return 2;
    }
    int nbox = atoi(argv[2]), dem = argc > 3;
    const char *path = write_city(argv[1], nbox, dem);
    struct err e;
    double t_start = now();
    struct scene *s = path ? scene_load(path, &e) : NULL;
    double t_load = now() - t_start;
    if (!s) {
        fprintf(stderr, "beamtrace_scene: %s\n", path ? e.msg : "cannot write the city");
        return 1;
    }
    enum { NQ = 200000, NB = 4000 };
    struct seg *q = malloc(NQ * sizeof *q);
    unsigned long long st = 77;
    for (int i = 0; i < NQ; i++) {
        double x, y, z;
        int in;
        do { /* a start in the air, outside every building */
            x = -520 + 1040 * rnd(&st), y = -520 + 1040 * rnd(&st);
            z = scene_ground_z(s, x, y) + 0.5 + 60 * rnd(&st);
            in = 0;
            for (int b = 0; b < s->nbld && !in; b++)
                in = scene_inside_building(s, b, v3(x, y, z));
        } while (in);
        double cz = 2 * rnd(&st) - 1, a = 2 * M_PI * rnd(&st), r = sqrt(1 - cz * cz);
        q[i] = (struct seg){v3(x, y, z), v3(r * cos(a), r * sin(a), cz)};
    }
    const double L = 100;
    struct scene_hit *h1 = malloc(NQ * sizeof *h1);
    int *k1 = malloc(NQ * sizeof *k1), hits = 0;
    memset(h1, 0, NQ * sizeof *h1);
    for (int i = 0; i < NQ; i++) /* the answers, for the checks (and a warm cache) */
        hits += k1[i] = scene_intersect(s, q[i].o, q[i].d, L, &h1[i]);
    int nth = omp_get_max_threads(), diff = 0, n1 = 0, n2 = 0;
    double t0 = now();
    for (int i = 0; i < NQ; i++) {
        struct scene_hit h;
        n1 += scene_intersect(s, q[i].o, q[i].d, L, &h);
    }
    double t_one = now() - t0;
    t0 = now();
#pragma omp parallel for schedule(static) reduction(+ : n2)
    for (int i = 0; i < NQ; i++) {
        struct scene_hit h;
        n2 += scene_intersect(s, q[i].o, q[i].d, L, &h);
    }
    double t_all = now() - t0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : diff)
    for (int i = 0; i < NQ; i++) {
        struct scene_hit h;
        memset(&h, 0, sizeof h); /* the padding too, for memcmp */
        int k = scene_intersect(s, q[i].o, q[i].d, L, &h);
        diff += k != k1[i] || (k && memcmp(&h, &h1[i], sizeof h) != 0);
    }
    diff += n1 != hits || n2 != hits;
    int wrong = 0, nb = 0;
    t0 = now();
    for (int i = 0; i < NB && (i < 200 || now() - t0 < 1); i++, nb++) { /* at most about 1 s */
        double tb;
        int kb = brute(s, q[i], L, &tb);
        wrong += kb != k1[i] || (kb && fabs(tb - h1[i].t) > 1e-9 * (1 + tb));
    }
    double t_brute = now() - t0;
    printf("triangles=%d buildings=%d load_s=%.4f queries=%d hit_fraction=%.3f embree_qps=%.0f "
           "threads=%d embree_all_qps=%.0f thread_diff=%d brute_queries=%d brute_qps=%.0f "
           "brute_disagree=%d\n",
           scene_triangles(s), scene_buildings(s), t_load, NQ, (double)hits / NQ, NQ / t_one, nth,
           NQ / t_all, diff, nb, nb / t_brute, wrong);
    free(q), free(h1), free(k1);
    scene_free(s);
    return diff || wrong;
}
