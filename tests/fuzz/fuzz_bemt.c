/* fuzz_bemt: a fuzz target for bemt's record loop: bemt's main, in a child
 * process, on a waypoints/1 stream.  The first byte picks the options (bits
 * 0-1: loads, --totals, --steady or --no-trim; bit 2: 4 stations and
 * azimuths, or 6 stations, 8 azimuths and 2 harmonics; bit 3: the rest is
 * rows only, under the names row of waypoints/1's required columns), the
 * rest is the stream.  The vehicle is tests/data/test.vehicle with the blade table
 * tests/data/blade.csv, the polars tests/data/naca4412.csv: no XFOIL. */
#include "fuzz.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int bemt_main(int argc, char **argv);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char vehicle[4400], polars[4400];
    if (!vehicle[0]) {
        fuzz_fixture("tests/data/blade.csv", "blade.csv", NULL);
        snprintf(polars, sizeof polars, "%s",
                 fuzz_fixture("tests/data/naca4412.csv", "naca4412.csv", NULL));
        snprintf(
            vehicle, sizeof vehicle, "%s",
            fuzz_fixture("tests/data/test.vehicle", "fuzz.vehicle", "blade_file = blade.csv\n"));
    }
    if (size < 1) return 0;
    static const char *mode[] = {NULL, "--totals", "--steady", "--no-trim"};
    char *argv[16];
    int argc = 0;
    argv[argc++] = "bemt";
    argv[argc++] = "-q";
    argv[argc++] = "--polars";
    argv[argc++] = polars;
    if (mode[data[0] & 3]) argv[argc++] = (char *)mode[data[0] & 3];
    if (data[0] & 4) {
        argv[argc++] = "-n6";
        argv[argc++] = "--azimuths=8";
        argv[argc++] = "-K2";
    } else {
        argv[argc++] = "-n4";
        argv[argc++] = "--azimuths=4";
    }
    argv[argc++] = vehicle;
    argv[argc++] = "-";
    argv[argc] = NULL;
    if (data[0] & 8) {
        size_t n;
        const uint8_t *in = fuzz_join(fuzz_names_row("waypoints/1"), data + 1, size - 1, &n);
        fuzz_stage(bemt_main, argc, argv, in, n);
    } else {
        fuzz_stage(bemt_main, argc, argv, data + 1, size - 1);
    }
    return 0;
}
