/* test_sum: how the channels (sources x harmonics) of a waypoint add into
 * one level per harmonic and receiver (docs/physics.md §5.3): phasors of the
 * sources of a harmonic add where they have phases (in-phase sources +6 dB,
 * opposed ones cancel), energies where they do not (+3 dB), and mean squares
 * when traced incoherently; harmonics stay apart, in the order of their
 * first channel. */
#include "check.h"
#include "field.h"

#include <complex.h>
#include <stdlib.h>

static void test_groups(void)
{
    const long long m[4] = {1, 2, 1, 1};
    const int phase[4] = {1, 1, 1, 1}, none[4] = {0, 0, 0, 0};
    struct field_harmonic *h;
    int nh = field_harmonics(m, phase, 4, 0, &h);
    CHECK(nh == 2 && h[0].n == 3 && h[0].ch[0] == 0 && h[0].ch[1] == 2 && h[0].ch[2] == 3 &&
              h[1].n == 1 && h[1].ch[0] == 1,
          "harmonics in the order of their first channel, each with its channels");
    CHECK(h[0].phasors && h[1].phasors, "sources with phases add as phasors");
    field_harmonics_free(h, nh);
    nh = field_harmonics(m, none, 4, 0, &h);
    CHECK(nh == 2 && !h[0].phasors && h[1].phasors,
          "without phases several sources add as energies; one source is its own reference");
    field_harmonics_free(h, nh);
    nh = field_harmonics(m, phase, 4, 1, &h);
    CHECK(nh == 2 && !h[0].phasors && !h[1].phasors, "traced incoherently nothing adds as phasors");
    field_harmonics_free(h, nh);
}

static void test_sums(void)
{
    /* two receivers, channels as above: harmonic 1 from sources 0, 2, 3 */
    const long long m[4] = {1, 2, 1, 1};
    const int phase[4] = {1, 1, 1, 1}, none[4] = {0, 0, 0, 0};
    const double complex out[8] = {1, 0.5, I, -1, /* receiver 0 */
                                   2, 0,   2, 2}; /* receiver 1 */
    struct field_harmonic *h;
    int nh = field_harmonics(m, phase, 4, 0, &h);
    double complex P;
    CHECK_NEAR(field_sum(out, 4, 0, &h[0], 0, &P), 1, 1e-15, "1 + i - 1: rms 1");
    CHECK(P == I, "and the phasor i");
    CHECK_NEAR(field_sum(out, 4, 1, &h[0], 0, &P), 6, 1e-15,
               "three in phase: 3 times the rms (+9.5 dB)");
    CHECK_NEAR(field_sum(out, 4, 0, &h[1], 0, &P), 0.5, 1e-15, "a harmonic of one source: its own");
    field_harmonics_free(h, nh);
    nh = field_harmonics(m, none, 4, 0, &h);
    CHECK_NEAR(field_sum(out, 4, 0, &h[0], 0, &P), sqrt(3), 1e-15,
               "energies: 1 + 1 + 1, rms sqrt 3");
    field_harmonics_free(h, nh);
    const double complex ms[8] = {4, 1, 5, 0, 0, 0, 0, 0}; /* mean squares */
    nh = field_harmonics(m, phase, 4, 1, &h);
    CHECK_NEAR(field_sum(ms, 4, 0, &h[0], 1, &P), 3, 1e-15,
               "incoherent: mean squares 4 + 5, rms 3");
    field_harmonics_free(h, nh);
    CHECK(field_hits(ms, 2, 4) == 1 && field_hits(out, 2, 4) == 2, "the receivers a beam reached");
}

int main(void)
{
    test_groups();
    test_sums();
    return check_done();
}
