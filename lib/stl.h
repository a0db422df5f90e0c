/* stl: STL triangle meshes, ASCII or binary: bemt's blades (docs/physics.md
 * §3.1) and beamtrace's buildings. */
#ifndef VTOL_STL_H
#define VTOL_STL_H

#include "err.h"

struct stl_mesh {
    int nv, nt;
    double (*v)[3]; /* welded vertices, in metres (scaled) */
    int (*t)[3];    /* triangles: vertex indices, winding as in the file */
};

/* Reads an STL file: binary if its size is 84 + 50 N (N at byte 80), even
 * when the header starts with "solid"; else ASCII if it is text (several
 * solids, exponents, CRLF; normals ignored); else a binary file of the
 * wrong size, an error (cut short or corrupt, whether or not the size is
 * 84 + 50 N' for another N').  Coordinates are rounded to
 * float, as binary files hold them, multiplied by scale (metres per file
 * unit) and welded by exact float bits (-0 = +0); degenerate triangles (two
 * corners welded into one vertex) are dropped.  Errors (unreadable,
 * truncated, a bad token, no triangles) name the file and the line (ASCII)
 * or triangle (binary), a wrong size the bytes expected and found; m is
 * then empty. */
int stl_read(const char *path, double scale, struct stl_mesh *m, struct err *e);

/* Writes the mesh (binary, or ASCII if ascii != 0) with 'header' as the
 * binary header (its first 80 bytes, zero-padded) or the solid's name.
 * Coordinates are written as float (ASCII with 9 digits, so both forms
 * read back to the same mesh); facet normals are computed from the
 * winding. */
int stl_write(const char *path, const struct stl_mesh *m, int ascii, const char *header,
              struct err *e);

/* The volume the mesh encloses, positive when its winding faces outwards. */
double stl_signed_volume(const struct stl_mesh *m);

/* The bounding box of the vertices (lo > hi for an empty mesh). */
void stl_bounds(const struct stl_mesh *m, double lo[3], double hi[3]);

void stl_free(struct stl_mesh *m);

#endif
