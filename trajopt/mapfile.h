/* mapfile: reads a rotormap/1 stream (bemt --map; vtolnoise-records(5)) into
 * the interpolant of rotormap.h, checking it against the vehicle and the
 * air trajopt flies in. */
#ifndef TRAJOPT_MAPFILE_H
#define TRAJOPT_MAPFILE_H

#include "err.h"
#include "rotormap.h"

enum { MAP_POWER, MAP_COLLECTIVE, MAP_NF }; /* the fields fitted: W, deg */

/* What every row must match: the vehicle's rotor and trajopt's air at the
 * mission's altitude (relative 1e-6). */
struct mapfile_expect {
    int blades;
    double R_m, omega_radps, rho_kgpm3;
    double altitude_m, temperature_offset_K; /* for the messages */
};

/* Loads path ("-" is stdin): the schema, every row's rotor and air against
 * *x, u_mps >= 0, then a complete evenly spaced grid of (u_mps, w_mps, ct),
 * every combination exactly once, at least 4 values on each axis, u from 0
 * or half a step; fits power_W and collective_deg (fields MAP_POWER,
 * MAP_COLLECTIVE) with u mirrored.  Errors name the file and line. */
int mapfile_load(const char *path, const struct mapfile_expect *x, struct rotormap *m,
                 struct err *e);

#endif
