/* shapes: the buildings of a scene/1 key file that are a plan shape raised
 * to a height, boxes (box_m) and extruded polygons (polygon_m), read and
 * checked in one place for every program that reads scenes: beamtrace
 * builds their walls and roofs, footprint draws their outlines, and neither
 * takes a shape the other refuses.  See vtolnoise-records(5), scene/1.
 *
 * A shape is checked as a shape: finite values, a box's x0 < x1 and
 * y0 < y1, a polygon's corners a simple polygon (no repeated corners, no
 * edges that cross, touch or fold back, some area) whose roof can be
 * triangulated, and a positive height.  What depends on the rest of the
 * scene (the terrain under it, the domain, the other buildings) is the
 * reader's to check. */
#ifndef VTOL_SHAPES_H
#define VTOL_SHAPES_H

#include "err.h"

#include <stddef.h>

struct kv;

struct shape {
    int n;           /* corners, counter-clockwise */
    double (*xy)[2]; /* corner k at (xy[k][0], xy[k][1]); malloc'ed */
    double height_m; /* of the roof above the lowest ground under it */
    long line;       /* of the key in the scene file */
};

/* Line n of box_m (x0 y0 x1 y1 height): its four corners from (x0, y0)
 * counter-clockwise.  0, or -1 with e set ("file:line: box_m: ..."). */
int shape_read_box(const struct kv *kv, int n, struct shape *s, struct err *e);

/* Line n of polygon_m (height, then x y of each corner), its corners turned
 * counter-clockwise (a last corner repeating the first is dropped).  0, or
 * -1 with e set ("file:line: polygon_m: ..."). */
int shape_read_polygon(const struct kv *kv, int n, struct shape *s, struct err *e);

void shape_free(struct shape *s);

/* Orders the corners p[0..*n) counter-clockwise (and drops a last corner
 * that repeats the first, *n then one less); -1 with why set if they are
 * fewer than 3, repeated, of zero area, or their edges cross, touch or fold
 * back. */
int shape_check(double (*p)[2], int *n, char *why, size_t whysz);

/* Ear clipping of a simple counter-clockwise polygon into at most n - 2
 * triangles (corner indices, counter-clockwise; straight corners are left
 * out); the count, or -1 if no ear is found. */
int shape_triangulate(const double (*p)[2], int n, int (*tri)[3]);

/* The signed area (shoelace about the first corner): > 0 counter-clockwise. */
double shape_area(const double (*p)[2], int n);

#endif
