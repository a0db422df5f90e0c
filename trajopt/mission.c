#include "mission.h"

#include "kv.h"

#include <math.h>
#include <string.h>

/* An optional number in [lo, hi] (default dflt). */
static int number(const struct kv *kv, const char *key, double lo, double hi, double dflt,
                  double *out, struct err *e)
{
    if (!kv_lines(kv, key)) {
        *out = dflt;
        return 0;
    }
    double v = kv_num(kv, key, 0, 0);
    if (!(v >= lo && v <= hi))
        return kv_error(kv, key, e, "%g is not in [%g, %g]", v, lo, hi);
    *out = v;
    return 0;
}

int mission_load(const char *path, struct mission *m, struct err *e)
{
    memset(m, 0, sizeof *m);
    struct kv *kv = kv_load(path, "mission/1", e);
    if (!kv)
        return -1;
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
    double q_deg, pitch_deg;
    if (number(kv, "altitude_m", -500, 11000, 0, &m->altitude_m, e) ||
        number(kv, "cruise_speed_mps", 1, 150, 0, &m->cruise_speed_mps, e) ||
        number(kv, "x_end_m", -1e6, 1e6, 0, &m->x_end_m, e) ||
        number(kv, "x_start_m", -1e6, 1e6, 0, &m->x_start_m, e) ||
        number(kv, "u_max_mps", 1, 150, 40, &m->u_max_mps, e) ||
        number(kv, "q_max_degps", 0.01, 360, 10, &q_deg, e) ||
        number(kv, "pitch_max_deg", 0.01, 89, 15, &pitch_deg, e) ||
        number(kv, "ct_rate_max_ps", 1e-9, 1, 5e-4, &m->ct_rate_max_ps, e) ||
        number(kv, "t_max_s", 0.1, 1e5, 120, &m->t_max_s, e) ||
        number(kv, "energy_weight_pJ", 0, 1, 0, &m->energy_weight_pJ, e) ||
        number(kv, "rate_weight", 0, 1e12, 1, &m->rate_weight, e) ||
        number(kv, "dt_s", 1e-4, 1e4, 0.5, &m->dt_s, e) ||
        number(kv, "temperature_offset_K", -100, 100, 0, &m->temperature_offset_K, e))
        goto out;
    m->q_max_radps = q_deg * M_PI / 180;
    m->pitch_max_rad = pitch_deg * M_PI / 180;
    m->nodes = 100;
    if (kv_lines(kv, "nodes")) {
        long long n = kv_int(kv, "nodes", 0, 0);
        if (n < 2 || n > 20000) {
            kv_error(kv, "nodes", e, "%lld is not in [2, 20000]", n);
            goto out;
        }
        m->nodes = (int)n;
    }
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
