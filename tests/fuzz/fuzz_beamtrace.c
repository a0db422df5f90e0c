/* fuzz_beamtrace: a fuzz target for beamtrace's record loop: beamtrace's
 * main, in a child process, on a sphere/1 stream.  The first byte picks the
 * options (bits 0-1: free field, the small town of tests/data (grid, boxes,
 * polygon, mesh), the town with three receivers of its own, or
 * tests/data/fp.scene with those receivers; bit 2: --incoherent; bit 3:
 * the atmosphere profile tests/data/atmosphere.csv; bit 4: one reflection;
 * bit 5: the rest is rows only, under the names row of sphere/1's required
 * columns), the rest is the stream.  Beams are launched 10 degrees apart. */
#include "fuzz.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int beamtrace_main(int argc, char **argv);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char town[4400], fp[4400], atmosphere[4400], receivers[4400];
    if (!town[0]) {
        fuzz_fixture("tests/data/scene_town.asc", "scene_town.asc", NULL);
        fuzz_fixture("tests/data/scene_tower.obj", "scene_tower.obj", NULL);
        snprintf(town, sizeof town, "--scene=%s",
                 fuzz_fixture("tests/data/scene_town.scene", "scene_town.scene", NULL));
        snprintf(fp, sizeof fp, "--scene=%s",
                 fuzz_fixture("tests/data/fp.scene", "fp.scene", NULL));
        snprintf(atmosphere, sizeof atmosphere, "--atmosphere=%s",
                 fuzz_fixture("tests/data/atmosphere.csv", "atmosphere.csv", NULL));
        static const char rx[] = "x_m,y_m,z_m\n-186,0,100\n0,50,30\n60,-80,1.5\n";
        snprintf(receivers, sizeof receivers, "--receivers=%s",
                 fuzz_file("rx.csv", rx, sizeof rx - 1));
    }
    if (size < 1) return 0;
    char *argv[16];
    int argc = 0;
    argv[argc++] = "beamtrace";
    argv[argc++] = "-q";
    argv[argc++] = "--dtheta=10";
    switch (data[0] & 3) {
    case 0: argv[argc++] = receivers; break;
    case 1: argv[argc++] = town; break;
    case 2: argv[argc++] = town, argv[argc++] = receivers; break;
    case 3: argv[argc++] = fp, argv[argc++] = receivers; break;
    }
    if (data[0] & 4) argv[argc++] = "--incoherent";
    if (data[0] & 8) argv[argc++] = atmosphere;
    if (data[0] & 16) argv[argc++] = "--reflections=1";
    argv[argc] = NULL;
    if (data[0] & 32) {
        size_t n;
        const uint8_t *in = fuzz_join(fuzz_names_row("sphere/1"), data + 1, size - 1, &n);
        fuzz_stage(beamtrace_main, argc, argv, in, n);
    } else {
        fuzz_stage(beamtrace_main, argc, argv, data + 1, size - 1);
    }
    return 0;
}
