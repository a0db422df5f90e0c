/* scene_rx: receivers.  The grid of a scene file (receiver_spacing_m over
 * receiver_region_m): each grid point gets one receiver, on the topmost
 * surface there, the terrain or a roof (so no ground receiver lies inside or
 * under a building), receiver_height_m above it (vertically); facade
 * receivers sit on the walls of boxes and polygons in a grid of the same
 * spacing, receiver_height_m in front of them.  Explicit receivers
 * (--receivers FILE) are placed on the surface they lie on. */
#include "scene_int.h"

#include "kv.h"
#include "rec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A point this close to a surface is on it. */
static const double ON_SURFACE_M = 1e-6;

static void add_rx(struct scene *s, int *cap, vec3 p, vec3 n, enum surface_kind kind,
                   const struct material *mat, long line)
{
    if (s->nrx == *cap) {
        *cap = *cap ? 2 * *cap : 1024;
        s->rx = err_xrealloc(s->rx, (size_t)*cap * sizeof *s->rx);
    }
    s->rx[s->nrx++] = (struct receiver){p, n, kind, mat, line};
}

int scene_in_domain(const struct scene *s, vec3 p)
{
    const double *D = s->domain;
    return p.x >= D[0] && p.x <= D[1] && p.y >= D[2] && p.y <= D[3] && p.z >= D[4] && p.z <= D[5];
}

void scene_domain_text(const struct scene *s, char *buf, size_t size)
{
    const double *D = s->domain;
    if (s->domain_line)
        snprintf(buf, size, "the domain (domain_m on %s:%ld: x %g to %g, y %g to %g, z %g to %g m)",
                 s->path, s->domain_line, D[0], D[1], D[2], D[3], D[4], D[5]);
    else
        snprintf(buf, size,
                 "the scene's domain (x %g to %g, y %g to %g, z %g to %g m: the "
                 "default, its geometry and receiver grid with a margin; domain_m in "
                 "%s sets it)",
                 D[0], D[1], D[2], D[3], D[4], D[5], s->path ? s->path : "the scene");
}

static int kv_err(const struct kv *kv, const char *key, struct err *e, const char *msg)
{
    return err_set(e, "%s:%ld: %s: %s", kv_file(kv), kv_line(kv, key, 0), key, msg);
}

int rx_read_grid(struct scene *s, const struct kv *kv, struct err *e)
{
    struct rx_grid *g = &s->grid;
    int has_sp = kv_lines(kv, "receiver_spacing_m") > 0;
    static const char *needs[] = {"receiver_height_m", "receiver_surfaces", "receiver_region_m"};
    if (!has_sp) {
        for (int k = 0; k < 3; k++)
            if (kv_lines(kv, needs[k])) return kv_err(kv, needs[k], e, "needs receiver_spacing_m");
        return 0;
    }
    if (!kv_lines(kv, "receiver_region_m"))
        return kv_err(kv, "receiver_spacing_m", e, "needs receiver_region_m");
    g->line = kv_line(kv, "receiver_region_m", 0);
    g->spacing = kv_num(kv, "receiver_spacing_m", 0, 0);
    if (!(g->spacing > 0) || !isfinite(g->spacing))
        return kv_err(kv, "receiver_spacing_m", e, "must be positive");
    for (int j = 0; j < 4; j++)
        if (!isfinite(g->region[j] = kv_num(kv, "receiver_region_m", 0, j)))
            return kv_err(kv, "receiver_region_m", e, "must be finite");
    if (!(g->region[0] <= g->region[1]) || !(g->region[2] <= g->region[3]))
        return kv_err(kv, "receiver_region_m", e, "wants x0 x1 y0 y1 with x0 <= x1 and y0 <= y1");
    g->height = kv_lines(kv, "receiver_height_m") ? kv_num(kv, "receiver_height_m", 0, 0) : 0;
    if (!(g->height >= 0) || !isfinite(g->height))
        return kv_err(kv, "receiver_height_m", e, "must be 0 or more");
    g->on = ON_GROUND | ON_ROOF;
    if (kv_lines(kv, "receiver_surfaces")) {
        g->on = 0;
        for (int i = 0; i < kv_count(kv, "receiver_surfaces", 0); i++) {
            const char *w = kv_str(kv, "receiver_surfaces", 0, i);
            if (strcmp(w, "ground") == 0)
                g->on |= ON_GROUND;
            else if (strcmp(w, "roof") == 0)
                g->on |= ON_ROOF;
            else if (strcmp(w, "facade") == 0)
                g->on |= ON_FACADE;
            else {
                char msg[160];
                snprintf(msg, sizeof msg, "unknown surface '%.60s' (ground, roof, facade)", w);
                return kv_err(kv, "receiver_surfaces", e, msg);
            }
        }
    }
    /* the 1e-9 keeps a region that is a whole number of spacings whole */
    double nx = floor((g->region[1] - g->region[0]) / g->spacing + 1e-9) + 1;
    double ny = floor((g->region[3] - g->region[2]) / g->spacing + 1e-9) + 1;
    if (nx * ny > SCENE_MAX_RX) {
        char msg[200];
        snprintf(msg, sizeof msg,
                 "%.0f x %.0f grid points over receiver_region_m, more than %g (a larger "
                 "spacing, a smaller region, or --receivers)",
                 nx, ny, SCENE_MAX_RX);
        return kv_err(kv, "receiver_spacing_m", e, msg);
    }
    g->nx = (int)nx;
    g->ny = (int)ny;
    return 0;
}

/* The terrain's unit normal at (x, y): that of the triangle under it. */
static vec3 ground_normal(const struct scene *s, double x, double y)
{
    if (!s->dem.z) return v3(0, 0, 1);
    double zg = scene_ground_z(s, x, y), t;
    /* the terrain triangle straight below, found as the beams find it */
    int k = dem_first(s, v3(x, y, zg + 1), v3(0, 0, -1), 0, 2, &t);
    return k >= 0 ? tris_normal(&s->tr, k) : v3(0, 0, 1);
}

/* The topmost surface at (x, y): 1 and its height, normal, kind and
 * material; 0 where there is none (a steep mesh face). */
static int top_surface(const struct scene *s, double x, double y, double *z, vec3 *n,
                       enum surface_kind *kind, const struct material **mat)
{
    double zg = scene_ground_z(s, x, y);
    *z = zg;
    *n = ground_normal(s, x, y);
    *kind = SURF_GROUND;
    *mat = &s->mat[0];
    for (int b = 0; b < s->nbld; b++) { /* extruded roofs, exactly, edges included */
        const struct building *bd = &s->bld[b];
        if (bd->type == BLD_MESH || !(bd->z_roof > *z) || x < bd->lo[0] || x > bd->hi[0] ||
            y < bd->lo[1] || y > bd->hi[1] ||
            !poly_contains((const double(*)[2])bd->foot, bd->nfoot, x, y))
            continue;
        *z = bd->z_roof;
        *n = v3(0, 0, 1);
        *kind = SURF_ROOF;
        *mat = &s->mat[bd->mat];
    }
    double top = -INFINITY; /* meshes: the first triangle a ray from above meets */
    for (int b = 0; b < s->nbld; b++)
        if (s->bld[b].type == BLD_MESH) top = fmax(top, s->bld[b].hi[2]);
    if (!(top > *z)) return 1;
    double t;
    vec3 o = v3(x, y, top + 1);
    int k = rtc_first(s, o, v3(0, 0, -1), 0, top + 1 - *z, &t);
    if (k < 0 || s->tr.bld[k] < 0 || s->bld[s->tr.bld[k]].type != BLD_MESH || !(o.z - t > *z))
        return 1;
    *z = o.z - t;
    *n = tris_normal(&s->tr, k);
    *kind = (enum surface_kind)s->tr.kind[k];
    *mat = &s->mat[s->tr.mat[k]];
    return *kind != SURF_FACADE;
}

/* Receivers on the walls of extruded building b: a grid of cells of about
 * the spacing along each wall and up it, at the cell centres, in front of
 * the wall by the receiver height. */
static void facade_rx(struct scene *s, int b, int *cap)
{
    const struct building *bd = &s->bld[b];
    const struct rx_grid *g = &s->grid;
    for (int k = 0; k < bd->nfoot; k++) {
        const double *a = bd->foot[k], *c = bd->foot[(k + 1) % bd->nfoot];
        double dx = c[0] - a[0], dy = c[1] - a[1], L = hypot(dx, dy);
        vec3 n = v3(dy / L, -dx / L, 0); /* counter-clockwise footprint: outwards */
        int nc = (int)fmax(1, round(L / g->spacing));
        for (int i = 0; i < nc; i++) {
            double f = (i + 0.5) / nc, x = a[0] + f * dx, y = a[1] + f * dy;
            if (x < g->region[0] || x > g->region[1] || y < g->region[2] || y > g->region[3])
                continue;
            double zg = fmax(scene_ground_z(s, x, y), bd->z_base), H = bd->z_roof - zg;
            int nr = (int)fmax(1, round(H / g->spacing));
            for (int r = 0; r < nr; r++) {
                vec3 p = v3_add(v3(x, y, zg + (r + 0.5) * H / nr), v3_scale(n, g->height));
                if (p.z <= scene_ground_z(s, p.x, p.y)) continue; /* buried */
                int inside = 0;
                for (int o = 0; o < s->nbld && !inside; o++)
                    inside = o != b && scene_inside_building(s, o, p);
                if (!inside) add_rx(s, cap, p, n, SURF_FACADE, &s->mat[bd->mat], bd->line);
            }
        }
    }
}

/* An upper bound of the facade receivers of extruded building b: cells of
 * the spacing along each wall and up its full height. */
static double facade_count(const struct scene *s, int b)
{
    const struct building *bd = &s->bld[b];
    double sp = s->grid.spacing, n = 0;
    for (int k = 0; k < bd->nfoot; k++) {
        const double *a = bd->foot[k], *c = bd->foot[(k + 1) % bd->nfoot];
        n += fmax(1, round(hypot(c[0] - a[0], c[1] - a[1]) / sp)) *
             fmax(1, round((bd->z_roof - bd->z_base) / sp));
    }
    return n;
}

int rx_build(struct scene *s, struct err *e)
{
    const struct rx_grid *g = &s->grid;
    int cap = 0;
    if (g->on & ON_FACADE) {
        double n = (double)g->nx * g->ny;
        for (int b = 0; b < s->nbld; b++)
            if (s->bld[b].type != BLD_MESH) n += facade_count(s, b);
        if (n > SCENE_MAX_RX)
            return err_set(e,
                           "%s:%ld: receiver_spacing_m: about %.3g receivers on the ground, "
                           "roofs and facades, more than %g (a larger spacing, fewer "
                           "surfaces, or --receivers)",
                           s->path, g->line, n, SCENE_MAX_RX);
    }
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++) {
            double x = g->region[0] + i * g->spacing, y = g->region[2] + j * g->spacing, z;
            vec3 n;
            enum surface_kind kind;
            const struct material *mat;
            if (!top_surface(s, x, y, &z, &n, &kind, &mat)) continue;
            if (!(g->on & (kind == SURF_GROUND ? ON_GROUND : ON_ROOF))) continue;
            vec3 p = v3(x, y, z + g->height);
            int inside = 0; /* raised into an overhang */
            for (int b = 0; b < s->nbld && !inside && g->height > 0; b++)
                inside = scene_inside_building(s, b, p);
            if (!inside) add_rx(s, &cap, p, n, kind, mat, g->line);
        }
    if (g->on & ON_FACADE)
        for (int b = 0; b < s->nbld; b++)
            if (s->bld[b].type != BLD_MESH) facade_rx(s, b, &cap);
    /* a receiver where no beam goes would hear nothing */
    for (int i = 0; i < s->nrx; i++)
        if (!scene_in_domain(s, s->rx[i].p)) {
            char dom[400];
            scene_domain_text(s, dom, sizeof dom);
            vec3 p = s->rx[i].p;
            return err_set(e, "%s:%ld: the receiver (%g, %g, %g) on the %s lies outside %s",
                           s->path, s->rx[i].line, p.x, p.y, p.z, surface_name(s->rx[i].kind), dom);
        }
    return 0;
}

int scene_inside_building(const struct scene *s, int b, vec3 p)
{
    const struct building *bd = &s->bld[b];
    if (p.x <= bd->lo[0] || p.x >= bd->hi[0] || p.y <= bd->lo[1] || p.y >= bd->hi[1] ||
        p.z <= bd->lo[2] || p.z >= bd->hi[2])
        return 0;
    if (bd->type != BLD_MESH)
        return p.z > bd->z_base && p.z < bd->z_roof &&
               poly_inside((const double(*)[2])bd->foot, bd->nfoot, p.x, p.y, ON_SURFACE_M);
    /* a closed mesh: an odd number of crossings on a ray out of it; the ray
     * leans a little so as not to run along axis-aligned walls and edges */
    vec3 d = v3_unit(v3(0.0123, 0.0321, 1));
    int crossings = 0;
    double t0 = 0, t;
    int k;
    while ((k = rtc_first(s, p, d, t0, INFINITY, &t)) >= 0) {
        crossings += s->tr.bld[k] == b;
        t0 = t;
    }
    return crossings % 2;
}

/* |p - (a + f d)|. */
static double dist_to(vec3 p, vec3 a, vec3 d, double f)
{
    return v3_norm(v3_sub(p, v3_add(a, v3_scale(d, f))));
}

/* The distance from p to triangle k (the closest point by regions, Ericson
 * 2005, 5.1.5). */
static double tri_distance(const struct tris *tr, int k, vec3 p)
{
    vec3 a = v3(tr->v[tr->t[k][0]][0], tr->v[tr->t[k][0]][1], tr->v[tr->t[k][0]][2]);
    vec3 b = v3(tr->v[tr->t[k][1]][0], tr->v[tr->t[k][1]][1], tr->v[tr->t[k][1]][2]);
    vec3 c = v3(tr->v[tr->t[k][2]][0], tr->v[tr->t[k][2]][1], tr->v[tr->t[k][2]][2]);
    vec3 ab = v3_sub(b, a), ac = v3_sub(c, a), ap = v3_sub(p, a), bp = v3_sub(p, b),
         cp = v3_sub(p, c);
    double d1 = v3_dot(ab, ap), d2 = v3_dot(ac, ap), d3 = v3_dot(ab, bp), d4 = v3_dot(ac, bp);
    double d5 = v3_dot(ab, cp), d6 = v3_dot(ac, cp);
    double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
    if (d1 <= 0 && d2 <= 0) return v3_norm(ap);                                  /* corner a */
    if (d3 >= 0 && d4 <= d3) return v3_norm(bp);                                 /* corner b */
    if (d6 >= 0 && d5 <= d6) return v3_norm(cp);                                 /* corner c */
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist_to(p, a, ab, d1 / (d1 - d3)); /* edge ab */
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist_to(p, a, ac, d2 / (d2 - d6)); /* edge ac */
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)                                 /* edge bc */
        return dist_to(p, b, v3_sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    double den = 1 / (va + vb + vc); /* inside: the plane's distance */
    return v3_norm(v3_sub(p, v3_add(a, v3_add(v3_scale(ab, vb * den), v3_scale(ac, vc * den)))));
}

/* Places p: on the nearest surface within ON_SURFACE_M (the terrain first
 * on a tie, then the lower triangle), else free; -1 with why set if it is
 * outside the domain, under the terrain or inside a building. */
static int place(const struct scene *s, vec3 p, struct receiver *r, char *why, size_t whysz)
{
    *r = (struct receiver){p, v3(0, 0, 0), SURF_FREE, NULL, 0};
    if (!scene_in_domain(s, p)) {
        char dom[400];
        scene_domain_text(s, dom, sizeof dom);
        snprintf(why, whysz, "the receiver (%g, %g, %g) lies outside %s: no beam goes there", p.x,
                 p.y, p.z, dom);
        return -1;
    }
    double best = INFINITY;
    if (s->has_ground) {
        double zg = scene_ground_z(s, p.x, p.y);
        vec3 n = ground_normal(s, p.x, p.y);
        double d = fabs(p.z - zg) * n.z; /* the distance to the plane of the triangle */
        if (p.z < zg && d > ON_SURFACE_M) {
            snprintf(why, whysz, "the receiver (%g, %g, %g) is under the ground (z = %g m there)",
                     p.x, p.y, p.z, zg);
            return -1;
        }
        if (d <= ON_SURFACE_M) {
            *r = (struct receiver){p, n, SURF_GROUND, &s->mat[0], 0};
            best = d;
        }
    }
    for (int b = 0; b < s->nbld; b++) {
        const struct building *bd = &s->bld[b];
        if (p.x < bd->lo[0] - ON_SURFACE_M || p.x > bd->hi[0] + ON_SURFACE_M ||
            p.y < bd->lo[1] - ON_SURFACE_M || p.y > bd->hi[1] + ON_SURFACE_M ||
            p.z < bd->lo[2] - ON_SURFACE_M || p.z > bd->hi[2] + ON_SURFACE_M)
            continue;
        for (int k = bd->t0; k < bd->t1; k++) {
            double d = tri_distance(&s->tr, k, p);
            if (d <= ON_SURFACE_M && d < best) {
                best = d;
                *r = (struct receiver){p, tris_normal(&s->tr, k), (enum surface_kind)s->tr.kind[k],
                                       &s->mat[s->tr.mat[k]], 0};
            }
        }
    }
    /* on a surface: just off it into the air must be outside every building
     * (the ground under a building, a wall shared with the next one) */
    vec3 q = r->kind == SURF_FREE ? p : v3_add(p, v3_scale(r->n, 2 * ON_SURFACE_M));
    for (int b = 0; b < s->nbld; b++)
        if (scene_inside_building(s, b, q)) {
            snprintf(why, whysz, "the receiver (%g, %g, %g) is inside the building of %s:%ld", p.x,
                     p.y, p.z, s->path, s->bld[b].line);
            return -1;
        }
    return 0;
}

int scene_read_receivers(const struct scene *s, const char *path, struct receiver **out,
                         struct err *e)
{
    *out = NULL;
    struct rec_reader *r = rec_open_path(path, "points/1", 0, e);
    if (!r) return -1;
    int h[3], n = 0, cap = 0, st;
    static const char *const name[3] = {"x_m", "y_m", "z_m"};
    if (rec_bind_fields(r, name, 3, REC_REQUIRED, h, e)) {
        rec_close(r);
        return -1;
    }
    struct receiver *rx = NULL;
    while ((st = rec_next(r, e)) > 0) {
        vec3 p = v3(rec_num(r, h[0]), rec_num(r, h[1]), rec_num(r, h[2]));
        if (n == cap) rx = err_xrealloc(rx, (size_t)(cap = cap ? 2 * cap : 64) * sizeof *rx);
        char why[800];
        if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z)) {
            st = err_set(e, "%s:%ld: a receiver must be finite", rec_filename(r), rec_line(r));
            break;
        }
        if (place(s, p, &rx[n], why, sizeof why)) {
            st = err_set(e, "%s:%ld: %s", rec_filename(r), rec_line(r), why);
            break;
        }
        rx[n++].line = rec_line(r);
    }
    rec_close(r);
    if (st < 0) {
        free(rx);
        return -1;
    }
    *out = rx;
    return n;
}
