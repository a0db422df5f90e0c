/* scene: the geometry beamtrace traces through (scene/1 key files,
 * schemas/scene-1.schema): terrain as a plane or an ESRI ASCII grid,
 * buildings as boxes, extruded polygons and triangle meshes (STL, OBJ), a
 * material per surface, the receiver grids on the surfaces, and the domain
 * box.  Earth frame: x along the track, y left, z up, metres.
 *
 * The geometry is built once (Embree BVH) and queried from many threads:
 * scene_intersect is thread-safe and deterministic. */
#ifndef BEAMTRACE_SCENE_H
#define BEAMTRACE_SCENE_H

#include "err.h"
#include "frame.h"

#include <complex.h>

/* What a surface or a receiver is. */
enum surface_kind { SURF_GROUND, SURF_ROOF, SURF_FACADE, SURF_FREE };

/* The name used in ground/1's `surface` column: ground, roof, facade, free. */
const char *surface_name(enum surface_kind k);

/* Locally reacting materials (docs/physics.md §5.6). */
enum material_model { MAT_RIGID, MAT_DELANY_BAZLEY, MAT_MIKI };

struct material {
    enum material_model model;
    double sigma_Pasm2; /* flow resistivity (not used when rigid) */
};

/* The normalised surface impedance Z / (rho c) at f (time convention
 * e^(-i omega t), so Re Z > 0 and Im Z > 0 for a porous ground); INFINITY
 * for rigid.  Delany-Bazley and Miki in their published forms. */
double complex material_impedance(const struct material *mat, double f_Hz);

/* The plane-wave reflection coefficient of a locally reacting surface:
 * (Z cos t - 1) / (Z cos t + 1), t the angle of incidence from the normal;
 * 1 for rigid. */
double complex material_reflection(const struct material *mat, double f_Hz, double cos_inc);

struct scene;

/* The limits of a scene (beamtrace(1), Limits): every coordinate within
 * +-SCENE_COORD_MAX_M, terrain heights within +-SCENE_Z_MAX_M (as
 * ground_z_m), a terrain grid's cells no smaller than SCENE_CELL_MIN_M; and
 * no part of it (the terrain grid, a building, the receiver region) farther
 * than SCENE_FAR_M outside domain_m, or, without domain_m, a scene no wider
 * than SCENE_FAR_M along any axis. */
#define SCENE_COORD_MAX_M 1e6
#define SCENE_Z_MAX_M 1e4
#define SCENE_CELL_MIN_M 0.01
#define SCENE_FAR_M 1e5
/* At most this many receivers from a scene's grids (ground, roofs and
 * facades, counted before they are made): 250 times the benchmarks' 40 401,
 * about 0.5 GB of receivers and their fields. */
#define SCENE_MAX_RX 1e7

/* Reads a scene file (errors name the file, the line and the key); the
 * meshes and the grid it names are read relative to it.  NULL with e set on
 * any error. */
struct scene *scene_load(const char *path, struct err *e);

/* scene_load, refusing a terrain grid of more than max_cells cells before it
 * is read: then NULL, *cells its cell count and e what it is ("FILE:LINE:
 * NCOLS x NROWS terrain cells"); *cells is 0 after any other error. */
struct scene *scene_load_limited(const char *path, double max_cells, double *cells, struct err *e);

/* An empty scene: free space, no surfaces, no receivers, an unbounded domain. */
struct scene *scene_free_space(void);

void scene_free(struct scene *s);

struct scene_hit {
    double t; /* distance along dir (dir is a unit vector) */
    vec3 p;   /* the point */
    vec3 n;   /* unit outward normal of the surface (towards the air) */
    enum surface_kind kind;
    const struct material *mat;
};

/* The first surface the segment org + t dir, 0 < t <= tmax, meets (dir a
 * unit vector); 1 and *hit filled if there is one, else 0.  Surfaces are
 * one-sided towards the air only in the sense that n points to the air; a
 * segment that starts on a surface (t < 1e-9 m) does not meet it again. */
int scene_intersect(const struct scene *s, vec3 org, vec3 dir, double tmax, struct scene_hit *hit);

/* The terrain height under (x, y): the plane's height, or the grid's
 * surface, linear on the two triangles of each cell (the very triangles
 * scene_intersect meets), the nearest edge value outside the grid;
 * -INFINITY in free space. */
double scene_ground_z(const struct scene *s, double x, double y);

/* The box beams are kept in: x0 x1 y0 y1 z0 z1 (the domain_m key; else the
 * bounds of the geometry and receivers with a margin; +-INFINITY in free
 * space). */
void scene_domain(const struct scene *s, double box[6]);

struct receiver {
    vec3 p; /* position (receiver_height_m above its surface) */
    vec3 n; /* unit normal of the surface it sits on (0 for free) */
    enum surface_kind kind;
    const struct material *mat; /* the surface's material (NULL for free) */
    long line;                  /* where it comes from: its row of the --receivers
                                 * file, or the scene file's receiver_region_m (on a
                                 * facade: its building's) line */
};

/* The receivers of the scene's grids (receiver_spacing_m over
 * receiver_region_m on the receiver_surfaces), in a fixed order; *n = 0 if
 * the scene has none.  The array is owned by the scene. */
const struct receiver *scene_receivers(const struct scene *s, int *n);

/* Reads a table of x_m, y_m, z_m points (--receivers FILE, through lib/rec);
 * each is placed on the surface it lies on within 1e-6 m (kind, normal and
 * material from it), else free; a point outside the scene's domain (where no
 * beam goes) is an error.  Returns the count, or -1 with e set (errors name
 * the file, line and column); *out is malloc'ed. */
int scene_read_receivers(const struct scene *s, const char *path, struct receiver **out,
                         struct err *e);

/* Counts, for messages and tests. */
int scene_triangles(const struct scene *s);
int scene_buildings(const struct scene *s);

#endif
