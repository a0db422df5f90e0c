#include "mission.h"

#include "kv.h"

#include <math.h>
#include <string.h>

/* An optional number (default dflt); its range is the schema's, checked by
 * kv_load. */
static double number(const struct kv *kv, const char *key, double dflt)
{
    return kv_lines(kv, key) ? kv_num(kv, key, 0, 0) : dflt;
}

int mission_load(const char *path, struct mission *m, struct err *e)
{
    memset(m, 0, sizeof *m);
    struct kv *kv = kv_load(path, "mission/1", e);
    if (!kv) return -1;
    int rc = -1;
    const char *man = kv_str(kv, "manoeuvre", 0, 0);
    if (strcmp(man, "approach") == 0)
        m->manoeuvre = MISSION_APPROACH;
    else if (strcmp(man, "departure") == 0)
        m->manoeuvre = MISSION_DEPARTURE;
    else {
        kv_error(kv, "manoeuvre", e, "'%s' is not approach or departure", man);
        goto out;
    }
    m->altitude_m = number(kv, "altitude_m", 0);
    m->cruise_speed_mps = number(kv, "cruise_speed_mps", 0);
    m->x_end_m = number(kv, "x_end_m", 0);
    m->x_start_m = number(kv, "x_start_m", 0);
    m->u_max_mps = number(kv, "u_max_mps", 40);
    m->q_max_radps = number(kv, "q_max_degps", 10) * M_PI / 180;
    m->pitch_max_deg = number(kv, "pitch_max_deg", 15);
    m->pitch_max_rad = m->pitch_max_deg * M_PI / 180;
    m->ct_rate_max_ps = number(kv, "ct_rate_max_ps", 5e-4);
    m->t_max_s = number(kv, "t_max_s", 120);
    m->energy_weight_pJ = number(kv, "energy_weight_pJ", 0);
    m->rate_weight = number(kv, "rate_weight", 1);
    m->dt_s = number(kv, "dt_s", 0.5);
    m->temperature_offset_K = number(kv, "temperature_offset_K", 0);
    m->nodes = kv_lines(kv, "nodes") ? (int)kv_int(kv, "nodes", 0, 0) : 100;
    if (m->cruise_speed_mps > m->u_max_mps) {
        kv_error(kv, "cruise_speed_mps", e, "%g m/s is beyond the velocity bound u_max_mps = %g",
                 m->cruise_speed_mps, m->u_max_mps);
        goto out;
    }
    const char *cost = kv_lines(kv, "cost") ? kv_str(kv, "cost", 0, 0) : "time";
    if (strcmp(cost, "time") == 0)
        m->cost = COST_TIME;
    else if (strcmp(cost, "energy") == 0)
        m->cost = COST_ENERGY;
    else if (strcmp(cost, "mix") == 0)
        m->cost = COST_MIX;
    else {
        kv_error(kv, "cost", e, "'%s' is not time, energy or mix", cost);
        goto out;
    }
    if (m->cost == COST_MIX && !kv_lines(kv, "energy_weight_pJ")) {
        kv_error(kv, "cost", e, "cost = mix needs energy_weight_pJ");
        goto out;
    }
    rc = 0;
out:
    kv_free(kv);
    return rc;
}
