/* mapfile: the files of bemt --map: the mission's air and bounds (which set
 * the default grid) read, the rotormap/1 stream written (trajopt's
 * mapfile.c reads it; vtolnoise-records(5)). */
#ifndef BEMT_MAPFILE_H
#define BEMT_MAPFILE_H

#include "atmos.h"
#include "err.h"
#include "map.h"
#include "rec.h"

/* The air of the mission file at path (ISA at its altitude_m with its
 * temperature_offset_K, as trajopt flies it) into *air, and map_default_grid
 * from its u_max_mps (40 if absent), pitch_max_deg (15) and ct_max on the
 * axes of g not set.  Returns 0, or -1 with e set. */
int mapfile_mission(const char *path, double ct_max, const int set[3], struct map_grid *g,
                    struct atmos_state *air, struct err *e);

/* The map's rotor: what rotormap/1 repeats on every row. */
struct map_rotor {
    int blades;
    double R_m, omega_radps, twist75_rad; /* collective_deg is from the 0.75 R twist */
    double rho_kgpm3, c_mps;
    double kT_N; /* rho pi Omega^2 R^4: thrust = kT_N ct */
};

/* Writes pts (map_compute's over g) to w, a rotormap/1 writer with no
 * columns yet: the columns, the history line, the rows (u slowest, ct
 * fastest).  Returns 0, or -1 with e set; rec_w_end is the caller's. */
int mapfile_write(struct rec_writer *w, const char *history, const struct map_grid *g,
                  const struct map_point *pts, const struct map_rotor *mr, struct err *e);

#endif
