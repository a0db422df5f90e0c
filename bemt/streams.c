/* streams: bemt's streams.  See streams.h. */
#include "streams.h"

#include "err.h"

#include <math.h>

static const char *const in_cols[NCOL] = {
    [C_WP] = "wp",
    [C_T] = "t_s",
    [C_V] = "V_mps",
    [C_ALPHA] = "alpha_disk_deg",
    [C_RHO] = "rho_kgpm3",
    [C_C] = "c_mps",
    [C_ROTOR] = "rotor",
    [C_BLADES] = "blades",
    [C_R] = "R_m",
    [C_SPIN] = "spin",
    [C_OMEGA] = "omega_radps",
    [C_CT] = "ct",
    [C_COLL] = "collective_deg",
};

/* The columns of loads/1 and of totals/1 that bemt adds to the waypoints'. */
enum {
    L_STATION,
    L_R,
    L_DR,
    L_CHORD,
    L_TC,
    L_TWIST,
    L_K,
    L_FX_RE,
    L_FX_IM,
    L_FPHI_RE,
    L_FPHI_IM,
    L_AOA,
    L_CL,
    L_CD,
    L_RE,
    L_MACH,
    NLOAD
};
static const char *const load_cols[NLOAD] = {
    [L_STATION] = "station",
    [L_R] = "r_m",
    [L_DR] = "dr_m",
    [L_CHORD] = "chord_m",
    [L_TC] = "tc",
    [L_TWIST] = "twist_deg",
    [L_K] = "k",
    [L_FX_RE] = "fx_re_Npm",
    [L_FX_IM] = "fx_im_Npm",
    [L_FPHI_RE] = "fphi_re_Npm",
    [L_FPHI_IM] = "fphi_im_Npm",
    [L_AOA] = "aoa_deg",
    [L_CL] = "cl",
    [L_CD] = "cd",
    [L_RE] = "re",
    [L_MACH] = "mach",
};
_Static_assert((int)NLOAD == (int)STREAMS_NLOAD, "streams.h counts the loads/1 columns");
enum { T_THRUST, T_CT, T_TORQUE, T_POWER, T_CP, T_FM, T_COLLECTIVE, NTOTAL };
static const char *const total_cols[NTOTAL] = {
    [T_THRUST] = "thrust_N",
    [T_CT] = "ct_bemt",
    [T_TORQUE] = "torque_Nm",
    [T_POWER] = "power_bemt_W",
    [T_CP] = "cp",
    [T_FM] = "fm",
    [T_COLLECTIVE] = "collective_bemt_deg",
};

void streams_open(struct streams *io, int totals, int header_mode, const char *command,
                  const char *in)
{
    struct err e;
    if (!(io->r = rec_open_path(in, "waypoints/1", 0, &e))) err_die(EXIT_DATA, "%s", e.msg);
    if (rec_bind_fields(io->r, in_cols, NCOL, REC_REQUIRED, io->in, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    io->w = rec_writer_new(stdout, "standard output", totals ? "totals/1" : "loads/1",
                           (enum rec_header)header_mode);
    rec_w_input_cols(io->w, io->r);
    const char *const *cols = totals ? total_cols : load_cols;
    int ncols = totals ? NTOTAL : NLOAD;
    for (int k = 0; k < ncols; k++)
        if ((io->out[k] = rec_w_schema_col(io->w, cols[k], &e)) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(io->w, io->r, command);
}

void streams_write_totals(struct rec_writer *w, const int *oc, const struct rec_row *row,
                          const struct blade *b, const struct rotor_row *j, double R)
{
    struct err e;
    const struct disk_loads *L = &j->L;
    double rho = j->f.rho_kgpm3, omega = j->f.omega_radps;
    double A = M_PI * R * R, vt = omega * R;
    double ctb = L->thrust_N / (rho * A * vt * vt), cp = L->power_W / (rho * A * vt * vt * vt);
    double fm = fabs(j->f.V_mps) < 1e-6 && cp > 0 && ctb > 0 ? pow(ctb, 1.5) / sqrt(2) / cp : NAN;
    double v[NTOTAL] = {[T_THRUST] = L->thrust_N,
                        [T_CT] = ctb,
                        [T_TORQUE] = L->torque_Nm,
                        [T_POWER] = L->power_W,
                        [T_CP] = cp,
                        [T_FM] = fm,
                        [T_COLLECTIVE] = (j->f.collective_rad + b->twist75_rad) * 180 / M_PI};
    rec_w_copy_row(w, row);
    for (int k = 0; k < NTOTAL; k++)
        rec_w_num(w, oc[k], v[k]);
    if (rec_w_row(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
}

/* One loads/1 row per station and harmonic; the section's means on k = 0. */
void streams_write_loads(struct rec_writer *w, const int *oc, const struct rec_row *row,
                         const struct blade *b, const struct rotor_row *j, int steady)
{
    struct err e;
    const struct disk_loads *L = &j->L;
    int K = steady ? 0 : L->K;
    for (int s = 0; s < b->n; s++) {
        const struct blade_station *st = &b->st[s];
        for (int k = 0; k <= K; k++) {
            size_t i = (size_t)s * (L->K + 1) + k;
            rec_w_copy_row(w, row);
            rec_w_int(w, oc[L_STATION], s);
            rec_w_num(w, oc[L_R], st->r_m);
            rec_w_num(w, oc[L_DR], st->dr_m);
            rec_w_num(w, oc[L_CHORD], st->chord_m);
            rec_w_num(w, oc[L_TC], st->tc);
            rec_w_num(w, oc[L_TWIST], (st->twist_rad + j->f.collective_rad) * 180 / M_PI);
            rec_w_int(w, oc[L_K], k);
            rec_w_num(w, oc[L_FX_RE], L->fx_re[i]);
            rec_w_num(w, oc[L_FX_IM], L->fx_im[i]);
            rec_w_num(w, oc[L_FPHI_RE], L->fphi_re[i]);
            rec_w_num(w, oc[L_FPHI_IM], L->fphi_im[i]);
            rec_w_num(w, oc[L_AOA], k == 0 ? L->aoa_rad[s] * 180 / M_PI : NAN);
            rec_w_num(w, oc[L_CL], k == 0 ? L->cl[s] : NAN);
            rec_w_num(w, oc[L_CD], k == 0 ? L->cd[s] : NAN);
            rec_w_num(w, oc[L_RE], k == 0 ? L->re[s] : NAN);
            rec_w_num(w, oc[L_MACH], k == 0 ? L->mach[s] : NAN);
            if (rec_w_row(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
        }
    }
}
