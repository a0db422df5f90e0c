/* outline: building outlines from a scene file.  See outline.h. */
#include "outline.h"

#include "kv.h"
#include "polygon.h"
#include "shapes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Appends shape sh as an outline. */
static void add_outline(struct scene_outlines *s, const struct shape *sh)
{
    s->b = err_xrealloc(s->b, (size_t)(s->n + 1) * sizeof *s->b);
    struct outline *o = &s->b[s->n++];
    o->n = sh->n;
    o->x = err_xrealloc(NULL, (size_t)sh->n * sizeof *o->x);
    o->y = err_xrealloc(NULL, (size_t)sh->n * sizeof *o->y);
    for (int k = 0; k < sh->n; k++) {
        o->x[k] = sh->xy[k][0];
        o->y[k] = sh->xy[k][1];
    }
    o->height_m = sh->height_m;
    o->line = sh->line;
}

int outline_load(const char *path, struct scene_outlines *s, struct err *e)
{
    memset(s, 0, sizeof *s);
    struct kv *kv = kv_load(path, "scene/1", e);
    if (!kv) return -1;
    int rc = 0;
    struct shape sh;
    for (int n = 0; !rc && n < kv_lines(kv, "box_m"); n++)
        if (!(rc = shape_read_box(kv, n, &sh, e))) {
            add_outline(s, &sh);
            shape_free(&sh);
        }
    for (int n = 0; !rc && n < kv_lines(kv, "polygon_m"); n++)
        if (!(rc = shape_read_polygon(kv, n, &sh, e))) {
            add_outline(s, &sh);
            shape_free(&sh);
        }
    s->nmesh = kv_lines(kv, "mesh");
    s->mesh_line = kv_line(kv, "mesh", 0);
    kv_free(kv);
    if (rc) outline_free(s);
    return rc;
}

int outline_contains(const struct outline *o, double x, double y)
{
    return polygon_contains(o->x, o->y, o->n, x, y);
}

void outline_centroid(const struct outline *o, double *x, double *y)
{
    double a = 0, cx = 0, cy = 0, mx = 0, my = 0;
    for (int i = 0, j = o->n - 1; i < o->n; j = i++) {
        double c = o->x[j] * o->y[i] - o->x[i] * o->y[j];
        a += c;
        cx += (o->x[j] + o->x[i]) * c;
        cy += (o->y[j] + o->y[i]) * c;
        mx += o->x[i];
        my += o->y[i];
    }
    if (fabs(a) > 0) {
        *x = cx / (3 * a);
        *y = cy / (3 * a);
    } else {
        *x = mx / o->n;
        *y = my / o->n;
    }
}

void outline_free(struct scene_outlines *s)
{
    for (int i = 0; i < s->n; i++) {
        free(s->b[i].x);
        free(s->b[i].y);
    }
    free(s->b);
    memset(s, 0, sizeof *s);
}
