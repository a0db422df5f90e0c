/* fuzz_stl: a fuzz target for STL meshes (lib/stl.c), binary or ASCII.  The
 * input is the file.  A mesh that reads must read back as the same
 * triangles, corner for corner, from what stl_write writes, in both forms
 * (stl.h: "both forms read back to the same mesh").  The vertex arrays may
 * differ: those of degenerate triangles stay in the first, unused. */
#include "fuzz.h"
#include "stl.h"

#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void round_trip(const struct stl_mesh *m, int ascii)
{
    struct err e;
    struct stl_mesh back;
    const char *path = fuzz_file(ascii ? "back.ascii.stl" : "back.stl", "", 0);
    if (stl_write(path, m, ascii, "fuzz", &e) != 0) {
        fuzz_finding("stl_write (%s) failed: %s", ascii ? "ASCII" : "binary", e.msg);
        return;
    }
    if (stl_read(path, 1, &back, &e) != 0) {
        fuzz_finding("the %s mesh stl_write wrote does not read back: %s",
                     ascii ? "ASCII" : "binary", e.msg);
        return;
    }
    int same = back.nt == m->nt;
    for (int t = 0; same && t < m->nt; t++)
        for (int c = 0; c < 3; c++)
            same = same && memcmp(back.v[back.t[t][c]], m->v[m->t[t][c]], sizeof *m->v) == 0;
    if (!same)
        fuzz_finding("the %s mesh stl_write wrote reads back as other triangles (%d, not %d)",
                     ascii ? "ASCII" : "binary", back.nt, m->nt);
    stl_free(&back);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct stl_mesh m;
    struct err e;
    if (stl_read(fuzz_file("fuzz.stl", data, size), 1, &m, &e) != 0) return 0;
    double lo[3], hi[3];
    stl_bounds(&m, lo, hi);
    (void)stl_signed_volume(&m);
    round_trip(&m, 0);
    round_trip(&m, 1);
    stl_free(&m);
    return 0;
}
