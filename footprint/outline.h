/* outline: the plan outlines of a scene's buildings (scene/1 key file) for
 * maps: boxes (box_m) and extruded polygons (polygon_m), with the height of
 * their roofs above the ground.  Mesh buildings (mesh) are counted but have
 * no outline here. */
#ifndef FOOTPRINT_OUTLINE_H
#define FOOTPRINT_OUTLINE_H

#include "err.h"

struct outline {
    int n; /* corners */
    double *x, *y;
    double height_m; /* of the roof above the ground */
    long line;       /* of the scene file */
};

struct scene_outlines {
    int n;
    struct outline *b;
    int nmesh;      /* mesh buildings, not outlined */
    long mesh_line; /* the first of them */
};

/* Reads the scene file path (checked against scene/1), its boxes and
 * polygons checked as beamtrace checks them (lib/shapes.h): a polygon's
 * corners counter-clockwise.  Returns 0, or -1 with e set ("file:line: key:
 * ..."). */
int outline_load(const char *path, struct scene_outlines *s, struct err *e);

/* 1 if (x, y) is inside the outline (even-odd rule). */
int outline_contains(const struct outline *o, double x, double y);

/* The centroid of the outline's area (its mean corner if the area is 0). */
void outline_centroid(const struct outline *o, double *x, double *y);

void outline_free(struct scene_outlines *s);

#endif
