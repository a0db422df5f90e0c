/* test_metric: the flight metrics of docs/physics.md §6 against closed forms.
 *
 * Tolerances: sums of a few hundred doubles and one log10 are exact to about
 * 1e-13 dB; 1e-9 dB leaves room and still fails any wrong weight (a missing
 * half step at the ends is 0.15 dB here).  The Gaussian pulse is integrated
 * by the midpoint cells (the trapezoidal rule), which converges faster than
 * any power for it: 1e-9 dB. */
#include "check.h"
#include "metric.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void test_durations(void)
{
    double t[4] = {0, 1, 3, 6}, dt[4];
    metric_durations(t, 4, dt);
    CHECK(dt[0] == 0.5 && dt[1] == 1.5 && dt[2] == 2.5 && dt[3] == 1.5,
          "midpoint cells: half steps at the ends, (t[i+1] - t[i-1]) / 2 inside");
    double one[1] = {7}, d1[1];
    metric_durations(one, 1, d1);
    CHECK(d1[0] == 0, "one waypoint lasts 0 s");
}

/* A constant level L over T seconds: SEL = L + 10 lg T, LAeq = L. */
static void test_constant(void)
{
    enum { N = 35 };
    double t[N], dt[N], E[N], EA[N], L = 63.7;
    for (int i = 0; i < N; i++) {
        t[i] = 0.5 * i;
        E[i] = EA[i] = pow(10, L / 10);
    }
    metric_durations(t, N, dt);
    double T = t[N - 1] - t[0];
    double sel = metric_value(MET_SEL, E, EA, dt, N, T);
    CHECK_NEAR(sel, L + 10 * log10(T), 1e-9, "SEL of a constant L over 17 s = L + 10 lg 17");
    CHECK_NEAR(metric_value(MET_LAEQ, E, EA, dt, N, T), L, 1e-9, "LAeq over the flight = L");
    CHECK_NEAR(metric_value(MET_LAEQ, E, EA, dt, N, 3600), L + 10 * log10(T / 3600), 1e-9,
               "LAeq over an hour = L + 10 lg(17 / 3600)");
    /* uneven spacing: the cells still add up to T */
    srand(3);
    double u = 0;
    for (int i = 0; i < N; i++) {
        t[i] = u;
        u += 0.1 + (double)rand() / RAND_MAX;
    }
    metric_durations(t, N, dt);
    T = t[N - 1] - t[0];
    CHECK_NEAR(metric_value(MET_SEL, E, EA, dt, N, T), L + 10 * log10(T), 1e-9,
               "SEL of a constant L, uneven waypoints: L + 10 lg T");
}

static void test_pulse(void)
{
    enum { N = 129 }; /* t in [-8 sigma, 8 sigma]: the tails beyond are 1e-15 */
    double sigma = 2.5, L0 = 80, t[N], dt[N], E[N];
    for (int i = 0; i < N; i++) {
        t[i] = -8 * sigma + i * sigma / 8;
        E[i] = pow(10, L0 / 10) * exp(-t[i] * t[i] / (2 * sigma * sigma));
    }
    metric_durations(t, N, dt);
    CHECK_NEAR(metric_sel_dB(E, dt, N), L0 + 10 * log10(sigma * sqrt(2 * M_PI)), 1e-9,
               "SEL of a Gaussian pulse = L0 + 10 lg(sigma sqrt(2 pi))");
    CHECK_NEAR(metric_max_dB(E, N), L0, 1e-12, "its Lmax is the peak, L0");
}

static void test_max(void)
{
    double E[4] = {pow(10, 6.1), pow(10, 7.3), pow(10, 5), 0}, EA[4] = {1, 100, 10, 0};
    double dt[4] = {1, 1, 1, 1};
    CHECK_NEAR(metric_value(MET_LMAX, E, EA, dt, 4, 4), 73, 1e-12, "Lmax = the largest L_n");
    CHECK_NEAR(metric_value(MET_LAMAX, E, EA, dt, 4, 4), 20, 1e-12,
               "LAmax = the largest A-weighted L_A,n");
    double silent[2] = {0, 0};
    CHECK(isinf(metric_max_dB(silent, 2)) && metric_max_dB(silent, 2) < 0, "no sound at all: -inf");
    double withnan[3] = {1, NAN, 1e9};
    CHECK(isnan(metric_max_dB(withnan, 3)), "a nan level makes Lmax nan (not ignored)");
    CHECK(isnan(metric_sel_dB(withnan, dt, 3)), "a nan level makes SEL nan");
}

static void test_names(void)
{
    CHECK(metric_parse("lamax") == MET_LAMAX && metric_parse("sel_dBA") == MET_SEL,
          "metrics by name or column name");
    CHECK(metric_parse("lden") == -1, "an unknown metric is -1");
    int flight = 0;
    for (int m = 0; m < MET_COUNT; m++)
        flight += metric_info[m].flight;
    CHECK(flight == 4, "four flight metrics, two at one waypoint");
}

int main(void)
{
    test_durations();
    test_constant();
    test_pulse();
    test_max();
    test_names();
    return check_done();
}
