/* fuzz_hanson: a fuzz target for hanson's record loop: hanson's main, in a
 * child process, on a loads/1 stream.  The first byte picks the options
 * (bits 0-1: harmonics 1, 1-2, 2 or 1,3; bit 2: --per-rotor; bit 3:
 * --parts; bit 4: the observers of tests/data/observers.csv instead of a
 * 45-degree sphere; bit 5: the NACA thickness and flat-plate loading
 * shapes; bit 6: the rest is rows only, under the names row of loads/1's
 * required columns), the rest is the stream. */
#include "fuzz.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int hanson_main(int argc, char **argv);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char observers[4400];
    if (!observers[0])
        snprintf(observers, sizeof observers, "--observers=%s",
                 fuzz_fixture("tests/data/observers.csv", "observers.csv", NULL));
    if (size < 1) return 0;
    static const char *harmonics[] = {"-H1", "-H1-2", "-H2", "-H1,3"};
    char *argv[16];
    int argc = 0;
    argv[argc++] = "hanson";
    argv[argc++] = "-q";
    argv[argc++] = (char *)harmonics[data[0] & 3];
    if (data[0] & 4) argv[argc++] = "--per-rotor";
    if (data[0] & 8) argv[argc++] = "--parts";
    argv[argc++] = data[0] & 16 ? observers : "--grid=45";
    if (data[0] & 32) {
        argv[argc++] = "--thickness-shape=naca";
        argv[argc++] = "--loading-shape=flatplate";
    }
    argv[argc] = NULL;
    if (data[0] & 64) {
        size_t n;
        const uint8_t *in = fuzz_join(fuzz_names_row("loads/1"), data + 1, size - 1, &n);
        fuzz_stage(hanson_main, argc, argv, in, n);
    } else {
        fuzz_stage(hanson_main, argc, argv, data + 1, size - 1);
    }
    return 0;
}
