/* scene_int: the inside of struct scene, shared by the scene_*.c files that
 * build it (key file, terrain grid, footprints, meshes, receivers) and query
 * it (Embree).  Nothing outside beamtrace/scene*.c and its tests uses it. */
#ifndef BEAMTRACE_SCENE_INT_H
#define BEAMTRACE_SCENE_INT_H

#include "scene.h"

#include <embree3/rtcore.h>

/* An ESRI ASCII grid as nodes: z[j * nx + i] at (x0 + i d, y0 + j d), j = 0
 * the southernmost row.  The cells are cut along their (i, j)-(i+1, j+1)
 * diagonal, so the terrain is linear on each triangle. */
struct dem {
    int nx, ny;
    double x0, y0, d;
    double *z;
};

/* What a building was made from. */
enum building_type { BLD_BOX, BLD_POLYGON, BLD_MESH };

struct building {
    enum building_type type;
    long line; /* its line in the scene file */
    int nfoot; /* footprint corners (box, polygon), counter-clockwise */
    double (*foot)[2];
    double z_base, z_roof; /* extruded: the walls span z_base..z_roof */
    double lo[3], hi[3];   /* bounding box */
    int t0, t1;            /* its triangles: t0 <= t < t1 */
    int mat;               /* index into scene.mat */
};

/* A triangle soup with per-triangle attributes, built up while loading. */
struct tris {
    int nv, nt, cap_v, cap_t;
    double (*v)[3];
    int (*t)[3];
    unsigned char *kind; /* enum surface_kind */
    int *mat;            /* index into scene.mat */
    int *bld;            /* building index, -1 for terrain */
};

/* The receiver grid of the key file. */
enum { ON_GROUND = 1, ON_ROOF = 2, ON_FACADE = 4 };
struct rx_grid {
    int nx, ny; /* 0: no grid */
    double spacing, height, region[4];
    unsigned on; /* ON_* */
    long line;   /* receiver_region_m's line */
};

struct scene {
    char *path; /* the scene file, NULL for free space */
    int nmat;
    struct material *mat;       /* [0] the terrain's */
    int has_ground;             /* 0 in free space */
    double ground_z;            /* the plane (when there is no grid) */
    struct dem dem;             /* dem.z == NULL: the plane */
    int dem_t0, dem_mx, dem_my; /* its triangles from dem_t0, on an mx x my node mesh */
    double *dem_xs, *dem_ys;    /* the mesh's node lines (the grid's and the aprons') */
    int nbld, cap_bld;
    struct building *bld;
    struct tris tr; /* everything Embree holds */
    struct rx_grid grid;
    int nrx;
    struct receiver *rx;
    double domain[6];
    long domain_line; /* domain_m's line; 0: the default domain */
    double origin[3]; /* Embree's float vertices are relative to it */
    RTCDevice dev;
    RTCScene rtc;
    struct err rtc_err; /* filled by Embree's error callback */
    int rtc_failed;
};

/* scene.c: an empty scene (free space) to fill. */
struct scene *scene_new(void);

/* material.c: "rigid", "db SIGMA" or "miki SIGMA" from the values v[0..n-1];
 * 0, or -1 with why set (the caller adds file, line and key). */
int material_parse(const char *const *v, int n, struct material *m, char *why, size_t whysz);

/* scene_tris.c: the soup. */
int tris_vertex(struct tris *tr, double x, double y, double z);
void tris_add(struct tris *tr, int a, int b, int c, enum surface_kind kind, int mat, int bld);
void tris_free(struct tris *tr);
/* The unit normal of triangle t from its winding (right hand). */
vec3 tris_normal(const struct tris *tr, int t);
/* How far outside its edges (in barycentric units) a triangle still counts
 * as hit: Embree's float test and the double one disagree there. */
#define TRIS_EDGE_TOL 1e-7
/* Ray-triangle intersection in double (Moller-Trumbore): 1 and *t if the
 * line org + t dir meets triangle k inside its edges widened by tol (in
 * barycentric units), else 0. */
int tris_ray(const struct tris *tr, int k, vec3 org, vec3 dir, double tol, double *t);

/* scene_rtc.c: the Embree BVH over s->tr; 0, or -1 with e set. */
int rtc_build(struct scene *s, struct err *e);
void rtc_release(struct scene *s);
/* The first triangle hit by org + t dir, tmin < t <= tmax (double-precision
 * t); its index, or -1. */
int rtc_first(const struct scene *s, vec3 org, vec3 dir, double tmin, double tmax, double *t);

/* scene_dem.c */
/* A whole text file, NUL-terminated (a NUL inside is an error); NULL with e
 * set. */
char *scene_read_text(const char *path, struct err *e);
/* The grid of an ESRI ASCII file: 0, or -1 with e set (naming the file and
 * line); within the limits of scene.h. */
int dem_read(const char *path, struct dem *g, struct err *e);
/* dem_read, refusing a grid of more than max_cells cells before reading its
 * values: -1, *cells its count and e "FILE:LINE: NCOLS x NROWS terrain
 * cells" (*cells is 0 after any other error). */
int dem_read_limited(const char *path, struct dem *g, double max_cells, double *cells,
                     struct err *e);
double dem_z(const struct dem *g, double x, double y);
/* Adds the grid's triangles (and the aprons out to the domain, at the edge
 * heights) to s->tr, and notes where they are (dem_t0, dem_xs, ...). */
void dem_triangulate(struct scene *s, int mat);
/* The first terrain triangle the segment meets, tmin < t <= tmax, by testing
 * every cell under the segment in double: the check behind Embree when a
 * segment ends below the terrain without a hit.  Its index, or -1. */
int dem_first(const struct scene *s, vec3 org, vec3 dir, double tmin, double tmax, double *t);
/* The lowest and highest terrain over a polygon (its corners, the nodes
 * inside it and the crossings of its edges with the triangle edges). */
void dem_range_over(const struct dem *g, const double (*poly)[2], int n, double *lo, double *hi);

/* scene_poly.c: footprints (checked and ordered counter-clockwise by
 * lib/shapes) and their extrusion. */
/* Closed point-in-polygon (a point on an edge is inside). */
int poly_contains(const double (*p)[2], int n, double x, double y);
/* Strictly inside: inside and farther than tol from every edge. */
int poly_inside(const double (*p)[2], int n, double x, double y, double tol);
/* Adds the walls and the roof of building b (footprint, z_base, z_roof). */
void poly_extrude(const struct building *b, int bi, struct tris *tr);

/* scene_mesh.c: a mesh file (STL or OBJ) scaled into tr as building bi; the
 * mesh must be closed; its winding is turned to face outwards.  0, or -1
 * with e set (naming the file, and line of an OBJ). */
int mesh_load(const char *path, double scale, int bi, int mat, struct tris *tr, struct err *e);

/* scene_rx.c: the receiver grid keys into s->grid; then, once the geometry
 * is built, its receivers (s->rx, s->nrx): 0, or -1 with e set if one lies
 * outside the domain. */
struct kv;
int rx_read_grid(struct scene *s, const struct kv *kv, struct err *e);
int rx_build(struct scene *s, struct err *e);
/* 1 if p lies inside the domain box (its faces included). */
int scene_in_domain(const struct scene *s, vec3 p);
/* "domain_m on line N" or "the default domain ... give domain_m", for
 * messages about a point outside it. */
void scene_domain_text(const struct scene *s, char *buf, size_t size);

/* scene_check.c: the limits of scene.h, once the buildings, the receiver
 * grid and the domain are read (before anything is built): no part of the
 * scene far away, and no building given twice.  0, or -1 with e set
 * (naming the file and the lines). */
int scene_check(const struct scene *s, const struct kv *kv, struct err *e);
/* 1 if p is inside building b (strictly: a point on its surface is not). */
int scene_inside_building(const struct scene *s, int b, vec3 p);

#endif
