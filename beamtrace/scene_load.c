/* scene_load: a scene/1 key file into a scene: the terrain (plane or grid),
 * the buildings (boxes, extruded polygons, meshes) and their materials, the
 * domain, the BVH, the receivers.
 *
 * Buildings stand on the terrain: a box's or polygon's height counts from
 * the lowest terrain point under its footprint, where its walls start (so
 * they reach into the ground on every side of a slope); its roof must then
 * clear the highest terrain point under it.  Meshes are placed as their
 * files have them, in the earth frame. */
#include "scene_int.h"

#include "kv.h"
#include "num.h"
#include "shapes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A material from values i0.. of line n of key, appended to s->mat; its
 * index. */
static int add_material(struct scene *s, const struct kv *kv, const char *key, int n, int i0,
                        struct err *e)
{
    int nv = kv_count(kv, key, n) - i0;
    const char *v[8];
    if (nv > 8) nv = 8;
    for (int i = 0; i < nv; i++)
        v[i] = kv_str(kv, key, n, i0 + i);
    struct material m;
    char why[256];
    if (material_parse(v, nv, &m, why, sizeof why)) return kv_error_at(kv, key, n, e, "%s", why);
    s->mat = err_xrealloc(s->mat, (size_t)(s->nmat + 1) * sizeof *s->mat);
    s->mat[s->nmat] = m;
    return s->nmat++;
}

static int read_ground(struct scene *s, const struct kv *kv, double max_cells, double *cells,
                       struct err *e)
{
    s->has_ground = 1;
    if (kv_lines(kv, "ground_material")) { /* s->mat[0] is the terrain's */
        int m = add_material(s, kv, "ground_material", 0, 0, e);
        if (m < 0) return -1;
        s->mat[0] = s->mat[m];
        s->nmat--;
    }
    if (kv_lines(kv, "ground_z_m") && kv_lines(kv, "ground_dem"))
        return kv_error_at(kv, "ground_dem", 0, e,
                           "a grid, and ground_z_m on line %ld: one or the other",
                           kv_line(kv, "ground_z_m", 0));
    if (kv_lines(kv, "ground_dem")) {
        char path[4096];
        struct err ge;
        if (!kv_path(kv, "ground_dem", 0, 0, path, sizeof path))
            return kv_error_at(kv, "ground_dem", 0, e, "the path is too long");
        if (dem_read_limited(path, &s->dem, max_cells, cells, &ge))
            return kv_error_at(kv, "ground_dem", 0, e, "%s", ge.msg);
        return 0;
    }
    s->ground_z = kv_lines(kv, "ground_z_m") ? kv_num(kv, "ground_z_m", 0, 0) : 0;
    if (!isfinite(s->ground_z)) return kv_error_at(kv, "ground_z_m", 0, e, "must be finite");
    return 0;
}

static struct building *new_building(struct scene *s, enum building_type type, long line, int mat)
{
    if (s->nbld == s->cap_bld)
        s->bld = err_xrealloc(s->bld, (size_t)(s->cap_bld = s->cap_bld ? 2 * s->cap_bld : 64) *
                                          sizeof *s->bld);
    struct building *b = &s->bld[s->nbld++];
    memset(b, 0, sizeof *b);
    b->type = type;
    b->line = line;
    b->mat = mat;
    return b;
}

/* Base and roof of an extruded building of height h (> 0) on the terrain. */
static int stand(struct scene *s, struct building *b, double h, const struct kv *kv,
                 const char *key, int n, struct err *e)
{
    double lo = s->ground_z, hi = s->ground_z;
    if (s->dem.z) dem_range_over(&s->dem, (const double(*)[2])b->foot, b->nfoot, &lo, &hi);
    b->z_base = lo;
    b->z_roof = lo + h;
    if (!(b->z_roof > hi))
        return kv_error_at(kv, key, n, e,
                           "a building below the ground: its roof (z = %g m, %g m above the lowest "
                           "ground under it) is under the terrain's highest point there (z = %g m)",
                           b->z_roof, h, hi);
    b->lo[0] = b->lo[1] = INFINITY;
    b->hi[0] = b->hi[1] = -INFINITY;
    for (int k = 0; k < b->nfoot; k++)
        for (int j = 0; j < 2; j++) {
            b->lo[j] = fmin(b->lo[j], b->foot[k][j]);
            b->hi[j] = fmax(b->hi[j], b->foot[k][j]);
        }
    b->lo[2] = b->z_base;
    b->hi[2] = b->z_roof;
    return 0;
}

/* A box or polygon building of shape sh (checked as a shape by lib/shapes),
 * which hands it its corners, stood on the terrain. */
static int add_shape(struct scene *s, struct shape *sh, enum building_type type,
                     const struct kv *kv, const char *key, int n, int mat, struct err *e)
{
    struct building *b = new_building(s, type, sh->line, mat);
    b->nfoot = sh->n;
    b->foot = sh->xy;
    sh->xy = NULL;
    return stand(s, b, sh->height_m, kv, key, n, e);
}

static int read_shapes(struct scene *s, const struct kv *kv, int mat, struct err *e)
{
    struct shape sh;
    for (int n = 0; n < kv_lines(kv, "box_m"); n++)
        if (shape_read_box(kv, n, &sh, e) || add_shape(s, &sh, BLD_BOX, kv, "box_m", n, mat, e))
            return -1;
    for (int n = 0; n < kv_lines(kv, "polygon_m"); n++)
        if (shape_read_polygon(kv, n, &sh, e) ||
            add_shape(s, &sh, BLD_POLYGON, kv, "polygon_m", n, mat, e))
            return -1;
    return 0;
}

/* mesh = FILE [SCALE] [MATERIAL] */
static int read_meshes(struct scene *s, const struct kv *kv, int mat, struct err *e)
{
    for (int n = 0; n < kv_lines(kv, "mesh"); n++) {
        int nv = kv_count(kv, "mesh", n), i = 1, m = mat;
        double scale = 1;
        if (nv > 1) {
            const char *w = kv_str(kv, "mesh", n, 1);
            if (num_parse_double(w, strlen(w), &scale) == NUM_OK) {
                if (!(scale > 0) || !isfinite(scale))
                    return kv_error_at(kv, "mesh", n, e, "the scale %s must be positive", w);
                i = 2;
            }
        }
        if (nv > i && (m = add_material(s, kv, "mesh", n, i, e)) < 0) return -1;
        char path[4096];
        struct err me;
        if (!kv_path(kv, "mesh", n, 0, path, sizeof path))
            return kv_error_at(kv, "mesh", n, e, "the path is too long");
        int bi = s->nbld;
        struct building *b = new_building(s, BLD_MESH, kv_line(kv, "mesh", n), m);
        b->t0 = s->tr.nt;
        int v0 = s->tr.nv;
        if (mesh_load(path, scale, bi, m, &s->tr, &me))
            return kv_error_at(kv, "mesh", n, e, "%s", me.msg);
        b->t1 = s->tr.nt;
        int above = 0;
        for (int j = 0; j < 3; j++) {
            b->lo[j] = INFINITY;
            b->hi[j] = -INFINITY;
        }
        for (int k = v0; k < s->tr.nv; k++) {
            const double *v = s->tr.v[k];
            for (int j = 0; j < 3; j++) {
                b->lo[j] = fmin(b->lo[j], v[j]);
                b->hi[j] = fmax(b->hi[j], v[j]);
            }
            above |= v[2] > scene_ground_z(s, v[0], v[1]);
        }
        if (!above)
            return kv_error_at(kv, "mesh", n, e,
                               "%s: a building below the ground (no vertex is "
                               "above the terrain)",
                               path);
    }
    return 0;
}

/* The default domain: the bounds of the geometry and the receiver grid with
 * a margin of 10 % of the horizontal size (at least 50 m), and above them as
 * high as the scene is wide (so that beams refracted back down stay in);
 * unbounded sideways and upwards if nothing bounds the scene sideways. */
static void default_domain(struct scene *s)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int b = 0; b < s->nbld; b++)
        for (int j = 0; j < 3; j++) {
            lo[j] = fmin(lo[j], s->bld[b].lo[j]);
            hi[j] = fmax(hi[j], s->bld[b].hi[j]);
        }
    const struct dem *g = &s->dem;
    if (g->z) {
        lo[0] = fmin(lo[0], g->x0);
        hi[0] = fmax(hi[0], g->x0 + (g->nx - 1) * g->d);
        lo[1] = fmin(lo[1], g->y0);
        hi[1] = fmax(hi[1], g->y0 + (g->ny - 1) * g->d);
        for (size_t i = 0; i < (size_t)g->nx * g->ny; i++) {
            lo[2] = fmin(lo[2], g->z[i]);
            hi[2] = fmax(hi[2], g->z[i]);
        }
    } else {
        lo[2] = fmin(lo[2], s->ground_z);
        hi[2] = fmax(hi[2], s->ground_z);
    }
    if (s->grid.nx) {
        lo[0] = fmin(lo[0], s->grid.region[0]);
        hi[0] = fmax(hi[0], s->grid.region[1]);
        lo[1] = fmin(lo[1], s->grid.region[2]);
        hi[1] = fmax(hi[1], s->grid.region[3]);
        hi[2] += s->grid.height;
    }
    s->domain[4] = lo[2] - 50;
    if (!(lo[0] <= hi[0])) return; /* the rest stays unbounded */
    double w = fmax(hi[0] - lo[0], hi[1] - lo[1]), m = fmax(50, 0.1 * w);
    s->domain[0] = lo[0] - m;
    s->domain[1] = hi[0] + m;
    s->domain[2] = lo[1] - m;
    s->domain[3] = hi[1] + m;
    s->domain[4] = lo[2] - m;
    s->domain[5] = hi[2] + fmax(m, w);
}

static int read_domain(struct scene *s, const struct kv *kv, struct err *e)
{
    if (!kv_lines(kv, "domain_m")) {
        default_domain(s);
        return 0;
    }
    for (int j = 0; j < 6; j++)
        if (!isfinite(s->domain[j] = kv_num(kv, "domain_m", 0, j)))
            return kv_error_at(kv, "domain_m", 0, e, "values must be finite");
    for (int j = 0; j < 3; j++)
        if (!(s->domain[2 * j] < s->domain[2 * j + 1]))
            return kv_error_at(kv, "domain_m", 0, e, "%c0 %g must be below %c1 %g", "xyz"[j],
                               s -> domain[2 * j], "xyz"[j], s -> domain[2 * j + 1]);
    s->domain_line = kv_line(kv, "domain_m", 0);
    return 0;
}

static int load(struct scene *s, const struct kv *kv, double max_cells, double *cells,
                struct err *e)
{
    if (read_ground(s, kv, max_cells, cells, e)) return -1;
    int bm; /* the buildings' material: rigid unless the key says otherwise */
    if (kv_lines(kv, "building_material")) {
        if ((bm = add_material(s, kv, "building_material", 0, 0, e)) < 0) return -1;
    } else {
        s->mat = err_xrealloc(s->mat, (size_t)(s->nmat + 1) * sizeof *s->mat);
        s->mat[bm = s->nmat++] = (struct material){MAT_RIGID, 0};
    }
    if (read_shapes(s, kv, bm, e) || read_meshes(s, kv, bm, e)) return -1;
    if (rx_read_grid(s, kv, e) || read_domain(s, kv, e) || scene_check(s, kv, e)) return -1;
    for (int b = 0; b < s->nbld; b++)
        if (s->bld[b].type != BLD_MESH) {
            s->bld[b].t0 = s->tr.nt;
            poly_extrude(&s->bld[b], b, &s->tr);
            s->bld[b].t1 = s->tr.nt;
        }
    if (s->dem.z) dem_triangulate(s, 0);
    if (rtc_build(s, e)) return -1;
    return rx_build(s, e);
}

struct scene *scene_load(const char *path, struct err *e)
{
    double cells;
    return scene_load_limited(path, INFINITY, &cells, e);
}

struct scene *scene_load_limited(const char *path, double max_cells, double *cells, struct err *e)
{
    *cells = 0;
    struct kv *kv = kv_load(path, "scene/1", e);
    if (!kv) return NULL;
    struct scene *s = scene_new();
    s->path = err_xrealloc(NULL, strlen(path) + 1);
    strcpy(s->path, path);
    int st = load(s, kv, max_cells, cells, e);
    kv_free(kv);
    if (st) {
        scene_free(s);
        return NULL;
    }
    return s;
}
