/* fuzz_dem: a fuzz target for the terrain grid (ESRI ASCII grid,
 * beamtrace/scene_dem.c).  The input is the file.  A grid that reads is
 * sampled at its corners, its centre and outside it; at a node its surface
 * is the node's height. */
#include "fuzz.h"
#include "scene_int.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct dem g;
    struct err e;
    if (dem_read(fuzz_file("fuzz.asc", data, size), &g, &e) != 0) return 0;
    if (g.nx < 2 || g.ny < 2 || !(g.d > 0) || !g.z)
        fuzz_finding("dem_read accepted a %d x %d grid of cell %g", g.nx, g.ny, g.d);
    const double wx = (g.nx - 1) * g.d, wy = (g.ny - 1) * g.d;
    const double at[][2] = {{0, 0},           {wx, 0},    {0, wy},          {wx, wy},
                            {wx / 2, wy / 2}, {-wx, -wy}, {2 * wx, 2 * wy}, {wx / 3, 2 * wy / 3}};
    for (size_t k = 0; k < sizeof at / sizeof at[0]; k++)
        (void)dem_z(&g, g.x0 + at[k][0], g.y0 + at[k][1]);
    /* the corner nodes, where no interpolation happens (to the rounding of
     * the node's position, on a grid not too far from its origin) */
    double zmax = 0;
    for (size_t k = 0; k < (size_t)g.nx * (size_t)g.ny; k++)
        zmax = fmax(zmax, fabs(g.z[k]));
    const int ci[4] = {0, g.nx - 1, 0, g.nx - 1}, cj[4] = {0, 0, g.ny - 1, g.ny - 1};
    for (int k = 0; k < 4 && fabs(g.x0) < 1e6 * g.d && fabs(g.y0) < 1e6 * g.d && zmax < 1e300;
         k++) {
        double z = g.z[(size_t)cj[k] * (size_t)g.nx + (size_t)ci[k]];
        double s = dem_z(&g, g.x0 + ci[k] * g.d, g.y0 + cj[k] * g.d);
        if (!(fabs(s - z) <= 1e-6 * (1 + zmax)))
            fuzz_finding("dem_z at node (%d, %d) is %.17g, the node holds %.17g", ci[k], cj[k], s,
                         z);
    }
    free(g.z);
    return 0;
}
