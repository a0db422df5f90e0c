/* setup: the flight problem set up from a vehicle and a mission (the
 * vehicle's constants, the hover and cruise trims, the bounds and the
 * scales); flight_setup of flight.h. */
#include "flight.h"

#include "atmos.h"
#include "mapfile.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define ALTITUDE_BAND_M 0.01

static int trim_power(const struct flight *fl, const double x[NX], double wi[2], double *P,
                      struct err *e)
{
    double z[FZ] = {0};
    memcpy(z, x, sizeof(double) * NX);
    for (int k = 0; k < 2; k++) {
        if (rotor_inflow(&fl->rp, x[group_ct[k]], x[X_U], x[X_W], &wi[k], e)) return -1;
        z[group_wi[k]] = wi[k];
    }
    *P = flight_power(fl, z);
    return 0;
}

/* The rigid-body model and the rotors' parameters of vehicle v in the air a. */
static int set_vehicle(struct flight *fl, const struct vehicle *v, const struct atmos_state *a,
                       struct err *e)
{
    struct model *m = &fl->m;
    m->mass_kg = v->mass_kg;
    m->g_mps2 = 9.80665;
    m->Iyy_kgm2 = v->Iyy_kgm2;
    m->rho_kgpm3 = a->rho_kgpm3;
    m->drag_area_m2 = v->drag_area_m2;
    m->kT_N = a->rho_kgpm3 * M_PI * v->omega_radps * v->omega_radps * pow(v->R_m, 4);
    m->n_front = v->n_front;
    m->n_rear = v->n_rear;
    m->x_front_m = v->x_front_m;
    m->x_rear_m = v->x_rear_m;
    m->v_smooth_mps = 1e-3;
    fl->rp = (struct rotor_params){.R_m = v->R_m,
                                   .omega_radps = v->omega_radps,
                                   .rho_kgpm3 = a->rho_kgpm3,
                                   .solidity = v->solidity,
                                   .cd0 = v->cd0,
                                   .k_induced = v->k_induced,
                                   .lift_slope_prad = v->lift_slope_prad,
                                   .twist_rad = v->twist_rad};
    if (rotor_params_check(&fl->rp, e)) return -1;
    fl->vt_mps = v->omega_radps * v->R_m;
    fl->kP_W = m->kT_N * fl->vt_mps;
    fl->power_available_W = v->power_available_W;
    fl->ct_max = v->ct_max;
    return 0;
}

/* The hover and cruise trims (with their induced velocities and power),
 * refused beyond C_T,max, the power available or the pitch limit. */
static int set_trims(struct flight *fl, const struct mission *mis, double hover[NX],
                     double cruise[NX], double wi_h[2], struct err *e)
{
    double wi_c[2];
    if (model_trim(&fl->m, 0, mis->altitude_m, hover, e) ||
        model_trim(&fl->m, mis->cruise_speed_mps, mis->altitude_m, cruise, e))
        return -1;
    if (trim_power(fl, hover, wi_h, &fl->hover_power_W, e) ||
        trim_power(fl, cruise, wi_c, &fl->cruise_power_W, e))
        return -1;
    const char *what[2] = {"hover", "cruise"};
    const double *tr[2] = {hover, cruise};
    double pw[2] = {fl->hover_power_W, fl->cruise_power_W};
    for (int k = 0; k < 2; k++) {
        double ct = fmax(tr[k][X_CTF], tr[k][X_CTR]);
        if (ct > fl->ct_max)
            return err_set(e,
                           "%s trim at %g m/s needs C_T = %.5g, beyond ct_max = %g of the "
                           "vehicle",
                           what[k], k ? mis->cruise_speed_mps : 0.0, ct, fl->ct_max);
        if (pw[k] > fl->power_available_W)
            return err_set(e,
                           "%s trim at %g m/s needs %.4g kW, beyond the power available "
                           "(%.4g kW): the mission cannot be flown",
                           what[k], k ? mis->cruise_speed_mps : 0.0, pw[k] / 1e3,
                           fl->power_available_W / 1e3);
        if (fabs(tr[k][X_TH]) > mis->pitch_max_rad)
            return err_set(e, "%s trim pitch %.3g deg is beyond pitch_max_deg", what[k],
                           tr[k][X_TH] * 180 / M_PI);
    }
    int app = mis->manoeuvre == MISSION_APPROACH;
    memcpy(fl->start, app ? cruise : hover, sizeof(double) * NX);
    memcpy(fl->end, app ? hover : cruise, sizeof(double) * NX);
    if (app)
        fl->end[X_XE] = mis->x_end_m;
    else
        fl->start[X_XE] = mis->x_start_m;
    return 0;
}

/* The bounds along the path and at both ends, the steady end and the path
 * constraints' bounds. */
static void set_bounds(struct flight *fl, const struct mission *mis)
{
    const double inf = 2e19;
    double um = mis->u_max_mps;
    /* h is held by a narrow band, not fixed: fixed, its defects would
     * make the constraints degenerate at hover (dh/dt has no gradient in the
     * free variables there) */
    double hb = ALTITUDE_BAND_M;
    double lo[NX] = {-um, -um, -mis->q_max_radps, -inf, mis->altitude_m - hb, -mis->pitch_max_rad,
                     0,   0};
    double hi[NX] = {
        um,         um,        mis->q_max_radps, inf, mis->altitude_m + hb, mis->pitch_max_rad,
        fl->ct_max, fl->ct_max};
    memcpy(fl->x_lo, lo, sizeof lo);
    memcpy(fl->x_hi, hi, sizeof hi);
    double vh = fl->vt_mps * sqrt(fl->ct_max / 2);
    double ulo[FU] = {-mis->ct_rate_max_ps, -mis->ct_rate_max_ps, 0, 0};
    double uhi[FU] = {mis->ct_rate_max_ps, mis->ct_rate_max_ps, 4 * vh, 4 * vh};
    memcpy(fl->u_lo, ulo, sizeof ulo);
    memcpy(fl->u_hi, uhi, sizeof uhi);
    /* start: the trim, fixed (approach: x_E free); end: speeds, q, h and
     * (approach) x_E fixed, theta and C_T free but steady (u' = w' = q' = 0) */
    memcpy(fl->x0_lo, fl->start, sizeof fl->start);
    memcpy(fl->x0_hi, fl->start, sizeof fl->start);
    memcpy(fl->xf_lo, lo, sizeof lo);
    memcpy(fl->xf_hi, hi, sizeof hi);
    static const int fixed_end[] = {X_U, X_W, X_Q, X_H};
    for (int i = 0; i < 4; i++)
        fl->xf_lo[fixed_end[i]] = fl->xf_hi[fixed_end[i]] = fl->end[fixed_end[i]];
    if (mis->manoeuvre == MISSION_APPROACH) {
        fl->x0_lo[X_XE] = -inf;
        fl->x0_hi[X_XE] = inf;
        fl->xf_lo[X_XE] = fl->xf_hi[X_XE] = mis->x_end_m;
    }
    memset(fl->steady, 0, sizeof fl->steady);
    fl->steady[X_U] = fl->steady[X_W] = fl->steady[X_Q] = 1;
    fl->g_lo[G_GLAUERT_F] = fl->g_hi[G_GLAUERT_F] = 0;
    fl->g_lo[G_GLAUERT_R] = fl->g_hi[G_GLAUERT_R] = 0;
    fl->g_lo[G_POWER] = -inf;
    fl->g_hi[G_POWER] = 1; /* P / P_available */
}

/* The typical magnitudes the NLP is scaled by (hover's C_T and induced
 * velocity), and the weight of the energy in the cost. */
static void set_scales(struct flight *fl, const struct mission *mis, const double hover[NX],
                       const double wi_h[2])
{
    double ct_h = hover[X_CTF];
    fl->g_scale[G_GLAUERT_F] = fl->g_scale[G_GLAUERT_R] = ct_h;
    fl->g_scale[G_POWER] = 1;
    double V = fmax(mis->cruise_speed_mps, 1);
    double xs[NX] = {
        V,    V,   mis->q_max_radps, V * 10, fmax(fabs(mis->altitude_m), 10), mis->pitch_max_rad,
        ct_h, ct_h};
    memcpy(fl->x_scale, xs, sizeof xs);
    double us[FU] = {mis->ct_rate_max_ps, mis->ct_rate_max_ps, wi_h[0], wi_h[0]};
    memcpy(fl->u_scale, us, sizeof us);
    switch (mis->cost) {
    case COST_TIME: fl->w_energy = 0; break;
    case COST_ENERGY: fl->w_energy = 1 / fl->hover_power_W; break;
    case COST_MIX: fl->w_energy = mis->energy_weight_pJ; break;
    }
}

int flight_setup(struct flight *fl, const struct vehicle *v, const struct mission *mis,
                 const struct rotormap *map, struct err *e)
{
    memset(fl, 0, sizeof *fl);
    fl->mis = *mis;
    fl->map = map;
    struct atmos_state a;
    if (atmos_isa(mis->altitude_m, mis->temperature_offset_K, &a, e)) return -1;
    fl->c_mps = a.c_mps;
    fl->T_K = a.T_K;
    if (set_vehicle(fl, v, &a, e)) return -1;
    fl->rate_weight = mis->rate_weight;
    double hover[NX], cruise[NX], wi_h[2];
    if (set_trims(fl, mis, hover, cruise, wi_h, e)) return -1;
    set_bounds(fl, mis);
    set_scales(fl, mis, hover, wi_h);
    return 0;
}
