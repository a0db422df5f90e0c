/* mission: the mission file (schema mission/1), for trajopt (the manoeuvre)
 * and bemt --map (its air and bounds). */
#ifndef VTOL_MISSION_H
#define VTOL_MISSION_H

#include "err.h"

enum manoeuvre { MISSION_APPROACH, MISSION_DEPARTURE };
enum cost_kind { COST_TIME, COST_ENERGY, COST_MIX };

struct mission {
    enum manoeuvre manoeuvre;
    double altitude_m, cruise_speed_mps;
    double x_end_m, x_start_m;
    double u_max_mps, q_max_radps, pitch_max_rad, ct_rate_max_ps, t_max_s;
    double pitch_max_deg; /* pitch_max_rad as the file gives it */
    enum cost_kind cost;
    double energy_weight_pJ, rate_weight;
    int nodes;
    double dt_s, temperature_offset_K;
};

/* Loads and checks a mission file; defaults for the optional keys as in
 * mission/1.  Errors name the file and line. */
int mission_load(const char *path, struct mission *m, struct err *e);

#endif
