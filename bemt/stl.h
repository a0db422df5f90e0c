/* stl: STL triangle meshes, ASCII or binary (PHYSICS.md §3.1). */
#ifndef BEMT_STL_H
#define BEMT_STL_H

#include "err.h"

struct stl_mesh {
    int nv, nt;
    double (*v)[3]; /* welded vertices, in metres (scaled) */
    int (*t)[3];    /* triangles: vertex indices, winding as in the file */
};

/* Reads an STL file: binary iff its size is 84 + 50 N (N at byte 80), else
 * ASCII (several solids, exponents, CRLF).  Vertices are multiplied by
 * scale (metres per file unit), welded by exact float bits (-0 = +0);
 * degenerate triangles are dropped.  Errors (unreadable, truncated, a bad
 * token, no triangles) name the file and the line (ASCII) or triangle
 * (binary).  Warns when the extent exceeds 10 m after scaling. */
int stl_read(const char *path, double scale, struct stl_mesh *m, struct err *e);

/* Writes the mesh (binary, or ASCII if ascii != 0) with 'header' as the
 * binary header / solid name. */
int stl_write(const char *path, const struct stl_mesh *m, int ascii, const char *header,
              struct err *e);

void stl_free(struct stl_mesh *m);

#endif
