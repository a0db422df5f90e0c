/* Unit tests of bpm/bands: 1/3-octave bands, a band spectrum moved by a
 * Doppler factor (energy kept, the share by frequency overlap in closed
 * form), and the Doppler factor of a rotating source (its time weights
 * 1/(N D) sum to one revolution). */
#include "bands.h"
#include "check.h"

#include <math.h>

static void test_bands(void)
{
    CHECK_NEAR(bands_centre(30), 1000, 1e-9, "band 30 is 1000 Hz");
    CHECK_NEAR(bands_centre(41), 12589.254117941673, 1e-6,
               "exact centres, not nominal (12589, not 12500)");
    double lo, hi, lo2, hi2;
    bands_edges(20, &lo, &hi);
    bands_edges(21, &lo2, &hi2);
    CHECK(fabs(hi / lo2 - 1) < 1e-14, "adjacent bands share an edge");
    CHECK_NEAR((hi - lo) / bands_centre(20), 0.230768, 1e-6, "bandwidth 0.2308 f");
}

static void test_shift(void)
{
    double src[5] = {1, 2, 3, 4, 5}, out[5] = {0};
    double lost = bands_shift(src, 20, 5, 1, out, 20, 5);
    int same = 1;
    for (int i = 0; i < 5; i++)
        same = same && fabs(out[i] - src[i]) < 1e-12;
    CHECK(same && fabs(lost) < 1e-12, "D = 1: the spectrum as it was");
    double up[7] = {0};
    lost = bands_shift(src, 20, 5, pow(10, 0.1), up, 19, 7);
    CHECK(fabs(up[2] - 1) < 1e-12 && fabs(up[6] - 5) < 1e-12 && fabs(up[1]) < 1e-12 &&
              fabs(lost) < 1e-12,
          "D = 10^0.1 moves every band up by one");
    double half[3] = {0}, one[1] = {1};
    lost = bands_shift(one, 30, 1, pow(10, 0.05), half, 29, 3);
    double want = (pow(10, 0.05) - 1) / (pow(10, 0.1) - 1);
    CHECK(fabs(half[1] - want) < 1e-12 && fabs(half[2] - (1 - want)) < 1e-12 && fabs(lost) < 1e-12,
          "half a band up: shared by the frequencies each band gets (0.4713 and 0.5287)");
    double spread[40] = {0}, sum = 0;
    double s[10] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    lost = bands_shift(s, 20, 10, 1.37, spread, 10, 40);
    for (int i = 0; i < 40; i++)
        sum += spread[i];
    CHECK(fabs(sum - 10) < 1e-12 && fabs(lost) < 1e-12,
          "any D: the energy kept where the output covers it");
    double edge[3] = {0};
    lost = bands_shift(s, 20, 10, 1.37, edge, 22, 3);
    CHECK(fabs(edge[0] + edge[1] + edge[2] + lost - 10) < 1e-12,
          "... and what falls outside is returned");
}

/* A source on a circle of radius r in the plane z = 0 turning at omega,
 * heard far away in that plane along +x (hover): 1/D = 1 - M sin(psi) with
 * M = omega r / c0, so the weights (1/N)(1/D) sum to 1 for any N >= 2. */
static void test_doppler(void)
{
    double c0 = 340, omega = 70, rad = 1.5, x[3] = {1, 0, 0}, r[3] = {1, 0, 0};
    double sum = 0, dmin = 1e9, dmax = 0, mr = omega * rad / c0;
    int n = 12;
    for (int k = 0; k < n; k++) {
        double psi = 2 * M_PI * k / n;
        double v[3] = {-omega * rad * sin(psi), omega * rad * cos(psi), 0};
        double d = bands_doppler(r, v, x, 0, c0);
        sum += 1 / (n * d);
        dmin = fmin(dmin, d), dmax = fmax(dmax, d);
    }
    CHECK_NEAR(sum, 1, 1e-12, "the time weights of a revolution sum to 1 (12 azimuths)");
    CHECK(dmin >= 1 / (1 + mr) - 1e-12 && dmax <= 1 / (1 - mr) + 1e-12, "D within 1/(1 +- M_r)");
    double v0[3] = {0, 0, 0};
    CHECK_NEAR(bands_doppler(r, v0, x, 0.1, c0), 0.9, 1e-12,
               "an observer receding from a still source: 1 - M");
    double vs[3] = {34, 0, 0};
    CHECK_NEAR(bands_doppler(r, vs, x, 0.1, c0), 1, 1e-12,
               "source and observer moving together: no shift");
}

int main(void)
{
    test_bands();
    test_shift();
    test_doppler();
    return check_done();
}
