#include "mapfile.h"

#include "mission.h"

#include <math.h>

int mapfile_mission(const char *path, double ct_max, const int set[3], struct map_grid *g,
                    struct atmos_state *air, struct err *e)
{
    struct mission m;
    if (mission_load(path, &m, e)) return -1;
    if (atmos_isa(m.altitude_m, m.temperature_offset_K, air, e))
        return err_prefix(e, "%s: altitude_m", path);
    map_default_grid(m.u_max_mps, m.pitch_max_deg, ct_max, set, g);
    return 0;
}

/* The rotormap/1 columns, in its order. */
enum {
    M_U,
    M_W,
    M_CT,
    M_V,
    M_ALPHA,
    M_RHO,
    M_C,
    M_BLADES,
    M_R,
    M_OMEGA,
    M_THRUST,
    M_POWER,
    M_TORQUE,
    M_CP,
    M_COLLECTIVE,
    NMAP
};
static const char *const map_cols[NMAP] = {
    [M_U] = "u_mps",
    [M_W] = "w_mps",
    [M_CT] = "ct",
    [M_V] = "V_mps",
    [M_ALPHA] = "alpha_disk_deg",
    [M_RHO] = "rho_kgpm3",
    [M_C] = "c_mps",
    [M_BLADES] = "blades",
    [M_R] = "R_m",
    [M_OMEGA] = "omega_radps",
    [M_THRUST] = "thrust_N",
    [M_POWER] = "power_W",
    [M_TORQUE] = "torque_Nm",
    [M_CP] = "cp",
    [M_COLLECTIVE] = "collective_deg",
};

static int write_rows(struct rec_writer *w, const int *oc, const struct map_grid *g,
                      const struct map_point *pts, const struct map_rotor *mr, struct err *e)
{
    double kP = mr->kT_N * mr->omega_radps * mr->R_m;
    for (int iu = 0; iu < g->u.n; iu++)
        for (int iw = 0; iw < g->w.n; iw++)
            for (int ic = 0; ic < g->ct.n; ic++) {
                const struct map_point *p = &pts[((size_t)iu * g->w.n + iw) * g->ct.n + ic];
                double u = map_value(&g->u, iu), wv = map_value(&g->w, iw), V = hypot(u, wv);
                double val[NMAP] = {[M_U] = u,
                                    [M_W] = wv,
                                    [M_CT] = map_value(&g->ct, ic),
                                    [M_V] = V,
                                    [M_ALPHA] = V > 0 ? atan2(wv, u) * 180 / M_PI : 0,
                                    [M_RHO] = mr->rho_kgpm3,
                                    [M_C] = mr->c_mps,
                                    [M_R] = mr->R_m,
                                    [M_OMEGA] = mr->omega_radps,
                                    [M_THRUST] = p->thrust_N,
                                    [M_POWER] = p->power_W,
                                    [M_TORQUE] = p->torque_Nm,
                                    [M_CP] = p->power_W / kP,
                                    [M_COLLECTIVE] =
                                        (p->collective_rad + mr->twist75_rad) * 180 / M_PI};
                for (int k = 0; k < NMAP; k++)
                    if (k != M_BLADES) rec_w_num(w, oc[k], val[k]);
                rec_w_int(w, oc[M_BLADES], mr->blades);
                if (rec_w_row(w, e)) return -1;
            }
    return 0;
}

int mapfile_write(struct rec_writer *w, const char *history, const struct map_grid *g,
                  const struct map_point *pts, const struct map_rotor *mr, struct err *e)
{
    int oc[NMAP];
    for (int k = 0; k < NMAP; k++)
        if ((oc[k] = rec_w_schema_col(w, map_cols[k], e)) < 0) return -1;
    rec_w_history(w, NULL, history);
    if (rec_w_begin(w, e)) return -1;
    return write_rows(w, oc, g, pts, mr, e);
}
