/* metric: the noise metrics of a footprint (docs/physics.md §6) from the energies of
 * a receiver's levels at the waypoints of a flight.
 *
 * An energy is 10^(L/10) of a level L (lib/weight db_to_energy); the
 * harmonics of a waypoint add as energies (incoherently).  E[n] is the
 * unweighted energy of waypoint n, EA[n] the A-weighted one.  NaN energies
 * (levels that are undefined) make every metric of the receiver NaN; zero
 * energies (no sound) give -inf. */
#ifndef FOOTPRINT_METRIC_H
#define FOOTPRINT_METRIC_H

enum metric { MET_LMAX, MET_LAMAX, MET_SEL, MET_LAEQ, MET_SPL, MET_SPLA, MET_COUNT };

struct metric_info {
    const char *name;   /* as given to --metric */
    const char *column; /* footprint/1 column */
    const char *diff;   /* footprint/1 column of a difference B - A */
    const char *symbol; /* for titles: "LAmax" */
    const char *unit;   /* of its levels: "dB" or "dBA" */
    int flight;         /* 1: over every waypoint, 0: at one waypoint */
};

extern const struct metric_info metric_info[MET_COUNT];

/* The metric named name (or its column name), or -1. */
int metric_parse(const char *name);

/* The duration of each of n waypoints at the times t[0..n) (increasing):
 * the midpoint cells dt[i] = (t[i+1] - t[i-1]) / 2, half steps at the two
 * ends, so that they add up to t[n-1] - t[0].  One waypoint gets 0. */
void metric_durations(const double *t, int n, double *dt);

/* 10 lg of the largest of e[0..n): Lmax from E, LAmax from EA. */
double metric_max_dB(const double *e, int n);

/* SEL = 10 lg(sum EA[i] dt[i] / 1 s). */
double metric_sel_dB(const double *EA, const double *dt, int n);

/* LAeq,T = SEL - 10 lg(T / 1 s). */
double metric_laeq_dB(double sel_dB, double T_s);

/* The metric m of one receiver: E, EA over the n waypoints (for the metrics
 * at one waypoint, n = 1), dt their durations, T the LAeq period. */
double metric_value(enum metric m, const double *E, const double *EA, const double *dt, int n,
                    double T_s);

#endif
