/* waypoint: the tonal noise of one waypoint, every rotor's complex
 * amplitude of every harmonic at every observer, from the kernel in
 * parallel over the observers (docs/physics.md §4).  No input or output:
 * the stage reads the loads and writes the rows. */
#ifndef HANSON_WAYPOINT_H
#define HANSON_WAYPOINT_H

#include "err.h"
#include "loads.h"
#include "observers.h"

#include <complex.h>

#define HANSON_MAX_M 200 /* harmonics asked at once, at most */

/* What every waypoint is asked: the harmonics m[0..nm) of the
 * blade-passing frequency and the chordwise shapes (shape_build's specs;
 * NULL, "parabolic" and "uniform" are the kernel's closed forms). */
struct hanson_plan {
    int nm;
    const int *m;
    const char *thickness, *loading;
};

/* The rms amplitudes of the thickness (PV) and loading (PL) parts, the
 * kernel's times sqrt 2; p_rms = |PV + PL|.  Harmonic mi, observer q and
 * rotor i (as in the waypoint) at [(mi * ndir + q) * nrot + i]. */
struct hanson_amps {
    int nm, ndir, nrot;
    double complex *PV, *PL;
};

/* Called as the observers are done (by one thread at a time): done of
 * total, and done = total at the end. */
typedef void (*hanson_progress_fn)(void *ctx, long done, long total);

/* 0 if the kernel can take the waypoint's loads at the harmonics m[0..nm):
 * every station has its load harmonics 1..K and m B + K stays below 4096;
 * else -1 with e naming the file (and the rotor's line) and what lacks. */
int hanson_check(const struct waypoint *wp, int nm, const int *m, struct err *e);

/* The kernel terms of the waypoint at one observer (hanson_work summed
 * over its rotors), for --max-work. */
double hanson_waypoint_work(const struct waypoint *wp, int nm, const int *m);

/* The amplitudes of a waypoint checked by hanson_check at the observers
 * ob, into a (hanson_amps_free frees them); progress may be NULL.  Returns
 * 0, -1 with e set (a chordwise shape table that cannot be read), or
 * HANSON_ON_HUB if an observer sits on a hub (no amplitudes then). */
enum { HANSON_ON_HUB = -2 };
int hanson_waypoint(const struct waypoint *wp, const struct observers *ob,
                    const struct hanson_plan *plan, hanson_progress_fn progress, void *ctx,
                    struct hanson_amps *a, struct err *e);

void hanson_amps_free(struct hanson_amps *a);

#endif
