/* map: one rotor's trimmed BEMT totals over a grid of flow and thrust, the
 * rotor map that trajopt flies with (rotormap/1; bemt(1) --map). */
#ifndef BEMT_MAP_H
#define BEMT_MAP_H

#include "disk.h"
#include "err.h"

#include <stddef.h>

struct map_axis {
    double lo, hi;
    int n; /* n evenly spaced values from lo to hi (n >= 2), or lo alone (n = 1) */
};

/* The grid of rotormap/1: u (edgewise speed, >= 0), w (speed along body z,
 * positive when the air meets the underside) and the thrust coefficient. */
struct map_grid {
    struct map_axis u, w, ct;
};

struct map_point {
    double thrust_N, torque_Nm, power_W;
    double collective_rad; /* added to the blade's twist, as disk_flow has it */
};

/* Value i of the axis. */
double map_value(const struct map_axis *a, int i);

/* Parses "LO:HI:N" into *a (N >= 2, HI > LO; or N = 1 and HI = LO).
 * Returns 0, or -1 with a message in *e. */
int map_axis_parse(const char *s, struct map_axis *a, struct err *e);

/* The default grid on each axis not set (set[0..2]: u, w, ct given): u
 * every 3 m/s from 0 to 10 % past u_max_mps; w every 2 m/s over +-(1.1
 * u_max sin pitch_max + 2) m/s; ct every 0.001 from 0 to ct_max. */
void map_default_grid(double u_max_mps, double pitch_max_deg, double ct_max, const int set[3],
                      struct map_grid *g);

/* The points of pts (map_compute's) whose thrust misses kT_N ct by more
 * than 1e-6 of it (or of 1 N): their number; *worst, *iworst: the largest
 * relative miss and its point (0, 0 if none). */
size_t map_off_thrust(const struct map_grid *g, const struct map_point *pts, double kT_N,
                      double *worst, size_t *iworst);

/* Trims the rotor d, in the air and at the rotor speed and spin of f (its
 * V, alpha_disk and K are set here), to the thrust kT_N ct at every grid
 * point of g: V = hypot(u, w), alpha_disk = atan2(w, u).  The (u, w) lines
 * run in parallel (OpenMP), each walked up in ct from the collective of
 * the point below, so the result does not depend on the number of threads.
 * out holds g->u.n * g->w.n * g->ct.n points, ct fastest, then w, then u.
 * Fails at the first point, in that order, that no collective within 25 deg
 * of its start trims, naming it. */
int map_compute(const struct disk *d, const struct disk_flow *f, double kT_N,
                const struct map_grid *g, struct map_point *out, struct err *e);

#endif
