/* scene: the scene's lifetime and its queries. */
#include "scene_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A segment starting within this distance of a surface does not meet it. */
static const double SELF_HIT_M = 1e-9;

struct scene *scene_new(void)
{
    struct scene *s = err_xrealloc(NULL, sizeof *s);
    memset(s, 0, sizeof *s);
    s->mat = err_xrealloc(NULL, sizeof *s->mat);
    s->mat[0] = (struct material){MAT_RIGID, 0};
    s->nmat = 1;
    for (int j = 0; j < 3; j++) {
        s->domain[2 * j] = -INFINITY;
        s->domain[2 * j + 1] = INFINITY;
    }
    return s;
}

struct scene *scene_free_space(void)
{
    return scene_new();
}

void scene_free(struct scene *s)
{
    if (!s) return;
    rtc_release(s);
    for (int b = 0; b < s->nbld; b++)
        free(s->bld[b].foot);
    free(s->bld);
    tris_free(&s->tr);
    free(s->dem.z);
    free(s->dem_xs);
    free(s->dem_ys);
    free(s->rx);
    free(s->mat);
    free(s->path);
    free(s);
}

int scene_intersect(const struct scene *s, vec3 org, vec3 dir, double tmax, struct scene_hit *hit)
{
    double t_tri = INFINITY, t_gnd = INFINITY;
    int k = rtc_first(s, org, dir, SELF_HIT_M, tmax, &t_tri);
    if (s->dem.z && (k < 0 || s->tr.bld[k] >= 0) && isfinite(tmax)) {
        /* Embree's float traversal can slip through an edge of the terrain
         * (docs/physics.md §5.8): a segment that ends below it without a terrain
         * hit is tested cell by cell in double. */
        vec3 end = v3_add(org, v3_scale(dir, fmin(tmax, t_tri)));
        if (end.z < dem_z(&s->dem, end.x, end.y) - SELF_HIT_M &&
            org.z >= dem_z(&s->dem, org.x, org.y) - SELF_HIT_M) {
            double tg;
            int kg = dem_first(s, org, dir, SELF_HIT_M, fmin(tmax, t_tri), &tg);
            if (kg >= 0 && (k < 0 || tg < t_tri)) {
                k = kg;
                t_tri = tg;
            }
        }
    }
    if (s->has_ground && !s->dem.z && dir.z != 0) {
        double t = (s->ground_z - org.z) / dir.z;
        if (t > SELF_HIT_M && t <= tmax) t_gnd = t;
    }
    if (k < 0 && !(t_gnd < INFINITY)) return 0;
    if (t_gnd <= t_tri) { /* the plane, exactly on it */
        hit->t = t_gnd;
        hit->p = v3_add(org, v3_scale(dir, t_gnd));
        hit->p.z = s->ground_z;
        hit->n = v3(0, 0, 1);
        hit->kind = SURF_GROUND;
        hit->mat = &s->mat[0];
        return 1;
    }
    hit->t = t_tri;
    hit->p = v3_add(org, v3_scale(dir, t_tri));
    hit->n = tris_normal(&s->tr, k);
    hit->kind = (enum surface_kind)s->tr.kind[k];
    hit->mat = &s->mat[s->tr.mat[k]];
    return 1;
}

double scene_ground_z(const struct scene *s, double x, double y)
{
    if (s->dem.z) return dem_z(&s->dem, x, y);
    return s->has_ground ? s->ground_z : -INFINITY;
}

void scene_domain(const struct scene *s, double box[6])
{
    memcpy(box, s->domain, sizeof s->domain);
}

const struct receiver *scene_receivers(const struct scene *s, int *n)
{
    *n = s->nrx;
    return s->rx;
}

int scene_triangles(const struct scene *s)
{
    return s->tr.nt;
}

int scene_buildings(const struct scene *s)
{
    return s->nbld;
}
