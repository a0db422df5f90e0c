/* scene_check: the limits of a scene (scene.h; beamtrace(1), Limits),
 * checked once its buildings, receiver grid and domain are read and before
 * anything is built from them.  A coordinate a million metres out is well
 * formed and absurd: it makes the default domain, and with it every beam's
 * path, that wide.  So every part of the scene lies within
 * +-SCENE_COORD_MAX_M, none farther than SCENE_FAR_M outside domain_m, and
 * without domain_m the scene spans at most SCENE_FAR_M along each axis.  And
 * no building is given twice: its walls would carry every facade receiver
 * twice. */
#include "scene_int.h"

#include "kv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A part of the scene: its box (a part without heights has z0 = z1 = nan)
 * and where the scene file gives it. */
struct part {
    double lo[3], hi[3];
    const char *key;
    long line;
};

static const char *building_key(enum building_type t)
{
    return t == BLD_BOX ? "box_m" : t == BLD_POLYGON ? "polygon_m" : "mesh";
}

/* The terrain grid, the buildings and the receiver region; their count. */
static int list_parts(const struct scene *s, const struct kv *kv, struct part *p)
{
    int n = 0;
    if (s->dem.z) {
        const struct dem *g = &s->dem;
        p[n] = (struct part){{g->x0, g->y0, NAN},
                             {g->x0 + (g->nx - 1) * g->d, g->y0 + (g->ny - 1) * g->d, NAN},
                             "ground_dem",
                             kv_line(kv, "ground_dem", 0)};
        n++;
    }
    for (int b = 0; b < s->nbld; b++) {
        const struct building *bd = &s->bld[b];
        p[n] = (struct part){{bd->lo[0], bd->lo[1], bd->lo[2]},
                             {bd->hi[0], bd->hi[1], bd->hi[2]},
                             building_key(bd->type),
                             bd->line};
        n++;
    }
    if (s->grid.nx) {
        const double *r = s->grid.region;
        p[n] =
            (struct part){{r[0], r[2], NAN}, {r[1], r[3], NAN}, "receiver_region_m", s->grid.line};
        n++;
    }
    return n;
}

static int part_error(const struct scene *s, const struct part *p, struct err *e, const char *msg)
{
    return err_set(e, "%s:%ld: %s: %s", s->path, p->line, p->key, msg);
}

/* Every part within +-SCENE_COORD_MAX_M (the keys' own ranges hold the
 * values given; this holds what is made of them: meshes, roofs on terrain). */
static int check_coords(const struct scene *s, const struct part *p, int n, struct err *e)
{
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            if (fabs(p[i].lo[k]) > SCENE_COORD_MAX_M || fabs(p[i].hi[k]) > SCENE_COORD_MAX_M) {
                char msg[300];
                snprintf(msg, sizeof msg, "%c runs from %g to %g m, beyond +-%g m", "xyz"[k],
                         p[i].lo[k], p[i].hi[k], SCENE_COORD_MAX_M);
                return part_error(s, &p[i], e, msg);
            }
    return 0;
}

/* With domain_m: no part farther than SCENE_FAR_M outside the domain. */
static int check_near_domain(const struct scene *s, const struct part *p, int n, struct err *e)
{
    const double *D = s->domain;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            double out = fmax(D[2 * k] - p[i].lo[k], p[i].hi[k] - D[2 * k + 1]);
            if (out > SCENE_FAR_M) { /* false for a part without heights */
                char msg[400];
                snprintf(msg, sizeof msg,
                         "%c runs from %g to %g m, %.3g m outside the domain (domain_m on line "
                         "%ld: %c from %g to %g m); no part of a scene lies more than %g m "
                         "outside it",
                         "xyz"[k], p[i].lo[k], p[i].hi[k], out, s->domain_line, "xyz"[k], D[2 * k],
                         D[2 * k + 1], SCENE_FAR_M);
                return part_error(s, &p[i], e, msg);
            }
        }
    return 0;
}

/* Without domain_m: along each axis the parts span at most SCENE_FAR_M; the
 * part named is the one without which the span shrinks most. */
static int check_span(const struct scene *s, const struct part *p, int n, struct err *e)
{
    double *pre = err_xrealloc(NULL, 4 * (size_t)(n + 1) * sizeof *pre), *suf = pre + 2 * (n + 1);
    int st = 0;
    for (int k = 0; k < 3 && st == 0; k++) {
        /* pre[2i], pre[2i+1]: the bounds of parts 0..i-1; suf: of parts i..n-1
         * (fmin and fmax pass over the nan of a part without heights) */
        pre[0] = suf[2 * n] = INFINITY;
        pre[1] = suf[2 * n + 1] = -INFINITY;
        for (int i = 0; i < n; i++) {
            pre[2 * i + 2] = fmin(pre[2 * i], p[i].lo[k]);
            pre[2 * i + 3] = fmax(pre[2 * i + 1], p[i].hi[k]);
        }
        for (int i = n - 1; i >= 0; i--) {
            suf[2 * i] = fmin(suf[2 * i + 2], p[i].lo[k]);
            suf[2 * i + 1] = fmax(suf[2 * i + 3], p[i].hi[k]);
        }
        double span = pre[2 * n + 1] - pre[2 * n];
        if (!(span > SCENE_FAR_M)) continue;
        int worst = 0;
        double best = INFINITY; /* the span without the worst part */
        for (int i = 0; i < n; i++) {
            double lo = fmin(pre[2 * i], suf[2 * i + 2]), hi = fmax(pre[2 * i + 1], suf[2 * i + 3]);
            double w = hi > lo ? hi - lo : 0;
            if (w < best) best = w, worst = i;
        }
        char msg[400];
        snprintf(msg, sizeof msg,
                 "%c from %g to %g m: the scene spans %.3g m along %c with it, %.3g m without; "
                 "a scene without domain_m spans at most %g m",
                 "xyz"[k], p[worst].lo[k], p[worst].hi[k], span, "xyz"[k], best, SCENE_FAR_M);
        st = part_error(s, &p[worst], e, msg);
    }
    free(pre);
    return st;
}

/* A building's box and index, to sort the buildings by. */
struct bkey {
    double c[6];
    int b;
};

static int cmp_bkey(const void *x, const void *y)
{
    const struct bkey *p = x, *q = y;
    for (int j = 0; j < 6; j++)
        if (p->c[j] != q->c[j]) return p->c[j] < q->c[j] ? -1 : 1;
    return p->b - q->b;
}

/* The same building twice: the same footprint (counter-clockwise, from any
 * corner) between the same heights, or a mesh of the same triangles. */
static int same_building(const struct scene *s, const struct building *a, const struct building *b)
{
    if ((a->type == BLD_MESH) != (b->type == BLD_MESH)) return 0;
    if (a->type == BLD_MESH) {
        if (a->t1 - a->t0 != b->t1 - b->t0) return 0;
        for (int t = 0; t < a->t1 - a->t0; t++)
            for (int k = 0; k < 3; k++)
                if (memcmp(s->tr.v[s->tr.t[a->t0 + t][k]], s->tr.v[s->tr.t[b->t0 + t][k]],
                           sizeof s->tr.v[0]) != 0)
                    return 0;
        return 1;
    }
    if (a->nfoot != b->nfoot || a->z_base != b->z_base || a->z_roof != b->z_roof) return 0;
    int n = a->nfoot;
    for (int r = 0; r < n; r++) {
        int k = 0;
        while (k < n && a->foot[k][0] == b->foot[(k + r) % n][0] &&
               a->foot[k][1] == b->foot[(k + r) % n][1])
            k++;
        if (k == n) return 1;
    }
    return 0;
}

/* No building twice: buildings sorted by their boxes, alike ones compared. */
static int check_duplicates(const struct scene *s, struct err *e)
{
    struct bkey *k = err_xrealloc(NULL, (size_t)(s->nbld ? s->nbld : 1) * sizeof *k);
    for (int b = 0; b < s->nbld; b++) {
        const struct building *bd = &s->bld[b];
        k[b] = (struct bkey){{bd->lo[0], bd->lo[1], bd->lo[2], bd->hi[0], bd->hi[1], bd->hi[2]}, b};
    }
    qsort(k, (size_t)s->nbld, sizeof *k, cmp_bkey);
    int st = 0;
    for (int i = 0; i < s->nbld && st == 0; i++)
        for (int j = i + 1; j < s->nbld && st == 0 && !memcmp(k[i].c, k[j].c, sizeof k[i].c); j++) {
            const struct building *a = &s->bld[k[i].b], *b = &s->bld[k[j].b];
            if (a->line > b->line) { /* named at the later line */
                const struct building *t = a;
                a = b, b = t;
            }
            if (same_building(s, a, b))
                st = err_set(e,
                             "%s:%ld: %s: the same building as %s on line %ld (given twice, "
                             "its walls would carry every facade receiver twice)",
                             s->path, b->line, building_key(b->type), building_key(a->type),
                             a->line);
        }
    free(k);
    return st;
}

int scene_check(const struct scene *s, const struct kv *kv, struct err *e)
{
    struct part *p = err_xrealloc(NULL, (size_t)(s->nbld + 2) * sizeof *p);
    int n = list_parts(s, kv, p);
    int st = check_coords(s, p, n, e);
    if (st == 0) st = s->domain_line ? check_near_domain(s, p, n, e) : check_span(s, p, n, e);
    free(p);
    if (st == 0) st = check_duplicates(s, e);
    return st;
}
