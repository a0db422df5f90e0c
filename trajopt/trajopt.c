/* trajopt: the minimum-time (or minimum-energy) approach or departure of the
 * quadrotor by Hermite-Simpson collocation on Ipopt, written as waypoints/1
 * (or states/1 with --states). */
#include "atmos.h"
#include "colloc.h"
#include "err.h"
#include "flight.h"
#include "mapfile.h"
#include "mission.h"
#include "num.h"
#include "opt.h"
#include "rec.h"
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OPT_DT = 256,
    OPT_AT,
    OPT_NODES,
    OPT_STATES,
    OPT_N,
    OPT_TOL,
    OPT_MAXREF,
    OPT_MAP,
    OPT_DERIV
};

static const struct opt_spec specs[] = {
    {"mission", 'm', "FILE", "the mission file (mission/1); required"},
    {"dt", OPT_DT, "S", "waypoint spacing in seconds (default: the mission's dt_s, 0.5)"},
    {"at", OPT_AT, "T1,T2,...", "waypoints at these times instead [s]"},
    {"nodes", OPT_NODES, NULL, "waypoints at the collocation nodes instead"},
    {"states", OPT_STATES, NULL, "write the state history (states/1) instead of waypoints"},
    {"intervals", 'N', "N", "collocation intervals (default: the mission's nodes, 100)"},
    {"check-tol", OPT_TOL, "X",
     "largest forward-integration error allowed, in state scales (default 5e-3)"},
    {"refine", OPT_MAXREF, "K", "mesh doublings allowed when the check fails (default 2)"},
    {"check-derivatives", OPT_DERIV, "FILE",
     "run Ipopt's derivative checker first, its report into FILE; fail if it flags an entry"},
    {"rotor-map", OPT_MAP, "FILE",
     "rotor power and collective from this rotormap/1 stream (default: the vehicle's rotor_map, "
     "else the momentum model)"},
    {0, 0, 0, 0},
};

/* Bounded work: a solve on a mesh whose KKT matrix (colloc_work) would hold
 * more nonzeros than this is refused before Ipopt starts, and so is a
 * refinement that would.  The largest run of tests/ and bench/ is N = 400
 * (bench/trajopt.sh; the missions' N = 100 after two doublings): 1.2e5
 * nonzeros, 2 s on one core.  The time grows faster than the size (MUMPS's
 * fill and more iterations: 2.0 s, 14 s, 45 s at N = 400, 800, 1600), so
 * the limit, 4 times that size (N = 1620 of the seed's problem), is about 20
 * times its time; a mission of 5000 nodes (1.5e6) is refused. */
#define TRAJOPT_WORK_LIMIT 5e5

static const struct opt_prog prog = {
    "trajopt",
    "[options] VEHICLE -m MISSION",
    "Optimal approach or departure of the quadrotor; writes waypoints/1.",
    specs,
    1,
    COLLOC_WORK_UNIT,
    TRAJOPT_WORK_LIMIT,
};

#define MAX_AT 10000

struct options {
    const char *mission, *map, *derivative_test;
    double dt;
    double at[MAX_AT];
    int nat, nodes, states, N, maxref;
    double tol;
};

static double deg(double rad)
{
    return rad * 180 / M_PI;
}

/* The state, controls and consistent induced velocities at time t. */
static void sample(const struct flight *fl, const struct ocp *o, const struct colloc *c, double t,
                   double z[FZ])
{
    colloc_eval(o, c, t, z, z + NX);
    /* the algebraic controls from Glauert at the interpolated state */
    struct err e;
    const int ct[2] = {X_CTF, X_CTR}, wi[2] = {NX + F_WIF, NX + F_WIR};
    for (int g = 0; g < 2; g++) {
        double w;
        if (rotor_inflow(&fl->rp, fmax(z[ct[g]], 0), z[X_U], z[X_W], &w, &e) == 0) z[wi[g]] = w;
    }
}

/* The states/1 columns, in its order. */
enum {
    S_T,
    S_NODE,
    S_U,
    S_W,
    S_Q,
    S_X,
    S_H,
    S_PITCH,
    S_V,
    S_CTF,
    S_CTR,
    S_DCTF,
    S_DCTR,
    S_WIF,
    S_WIR,
    S_POWER,
    NS
};
static const char *const state_names[NS] = {[S_T] = "t_s",
                                            [S_NODE] = "node",
                                            [S_U] = "u_mps",
                                            [S_W] = "w_mps",
                                            [S_Q] = "q_degps",
                                            [S_X] = "x_m",
                                            [S_H] = "h_m",
                                            [S_PITCH] = "pitch_deg",
                                            [S_V] = "V_mps",
                                            [S_CTF] = "ct_front",
                                            [S_CTR] = "ct_rear",
                                            [S_DCTF] = "ct_rate_front_ps",
                                            [S_DCTR] = "ct_rate_rear_ps",
                                            [S_WIF] = "w_in_front_mps",
                                            [S_WIR] = "w_in_rear_mps",
                                            [S_POWER] = "power_W"};

static int write_states(struct rec_writer *w, const struct flight *fl, const struct ocp *o,
                        const struct colloc *c, const double *ts, const int *node, int n,
                        struct err *e)
{
    int col[NS];
    for (int k = 0; k < NS; k++)
        if ((col[k] = rec_w_schema_col(w, state_names[k], e)) < 0) return -1;
    if (rec_w_begin(w, e)) return -1;
    for (int i = 0; i < n; i++) {
        double z[FZ];
        sample(fl, o, c, ts[i], z);
        double v[NS] = {[S_T] = ts[i],
                        [S_U] = z[X_U],
                        [S_W] = z[X_W],
                        [S_Q] = deg(z[X_Q]),
                        [S_X] = z[X_XE],
                        [S_H] = z[X_H],
                        [S_PITCH] = deg(z[X_TH]),
                        [S_V] = hypot(z[X_U], z[X_W]),
                        [S_CTF] = z[X_CTF],
                        [S_CTR] = z[X_CTR],
                        [S_DCTF] = z[NX + F_DCTF],
                        [S_DCTR] = z[NX + F_DCTR],
                        [S_WIF] = z[NX + F_WIF],
                        [S_WIR] = z[NX + F_WIR],
                        [S_POWER] = flight_power(fl, z)};
        for (int k = 0; k < NS; k++)
            if (k == S_NODE)
                rec_w_int(w, col[k], node[i]);
            else
                rec_w_num(w, col[k], v[k]);
        if (rec_w_row(w, e)) return -1;
    }
    return 0;
}

/* The waypoints/1 columns, in its order. */
enum {
    W_WP,
    W_T,
    W_X,
    W_Y,
    W_Z,
    W_HEADING,
    W_PITCH,
    W_GAMMA,
    W_V,
    W_ALPHA,
    W_RHO,
    W_C,
    W_ROTOR,
    W_BLADES,
    W_R,
    W_HUB_X,
    W_HUB_Y,
    W_HUB_Z,
    W_SPIN,
    W_OMEGA,
    W_CT,
    W_WIN,
    W_COLL,
    W_POWER,
    NW
};
static const char *const wp_names[NW] = {[W_WP] = "wp",
                                         [W_T] = "t_s",
                                         [W_X] = "x_m",
                                         [W_Y] = "y_m",
                                         [W_Z] = "z_m",
                                         [W_HEADING] = "heading_deg",
                                         [W_PITCH] = "pitch_deg",
                                         [W_GAMMA] = "gamma_deg",
                                         [W_V] = "V_mps",
                                         [W_ALPHA] = "alpha_disk_deg",
                                         [W_RHO] = "rho_kgpm3",
                                         [W_C] = "c_mps",
                                         [W_ROTOR] = "rotor",
                                         [W_BLADES] = "blades",
                                         [W_R] = "R_m",
                                         [W_HUB_X] = "hub_x_m",
                                         [W_HUB_Y] = "hub_y_m",
                                         [W_HUB_Z] = "hub_z_m",
                                         [W_SPIN] = "spin",
                                         [W_OMEGA] = "omega_radps",
                                         [W_CT] = "ct",
                                         [W_WIN] = "w_in_mps",
                                         [W_COLL] = "collective_deg",
                                         [W_POWER] = "power_W"};

/* The rows of waypoint i at the solution's state z (and rates f) in the air a. */
static int write_rows(struct rec_writer *w, const int *col, const struct vehicle *v,
                      const struct flight *fl, int i, double t, const double *z, const double *f,
                      const struct atmos_state *a, struct err *e)
{
    double gamma = model_path_angle(f[X_XE], f[X_H]); /* continuous through hover */
    double th = z[X_TH];
    for (int r = 0; r < v->nrotors; r++) {
        const struct vehicle_rotor *ro = &v->rotor[r];
        double ct = ro->front ? z[X_CTF] : z[X_CTR];
        double wi = ro->front ? z[NX + F_WIF] : z[NX + F_WIR];
        double power_W, coll;
        flight_rotor(fl, a->rho_kgpm3, ct, z[X_U], z[X_W], wi, &power_W, &coll);
        double num[NW] = {[W_T] = t,
                          [W_X] = z[X_XE],
                          [W_Y] = 0,
                          [W_Z] = z[X_H],
                          [W_HEADING] = 0,
                          [W_PITCH] = deg(th),
                          [W_GAMMA] = deg(gamma),
                          [W_V] = hypot(z[X_U], z[X_W]),
                          [W_ALPHA] = deg(th - gamma),
                          [W_RHO] = a->rho_kgpm3,
                          [W_C] = a->c_mps,
                          [W_R] = v->R_m,
                          [W_HUB_X] = ro->hub_x_m,
                          [W_HUB_Y] = ro->hub_y_m,
                          [W_HUB_Z] = ro->hub_z_m,
                          [W_OMEGA] = v->omega_radps,
                          [W_CT] = ct,
                          [W_WIN] = wi,
                          [W_COLL] = deg(coll),
                          [W_POWER] = power_W};
        for (int k = 0; k < NW; k++) {
            switch (k) {
            case W_WP: rec_w_int(w, col[k], i); break;
            case W_ROTOR: rec_w_str(w, col[k], ro->name); break;
            case W_BLADES: rec_w_int(w, col[k], v->blades); break;
            case W_SPIN: rec_w_int(w, col[k], ro->spin); break;
            default: rec_w_num(w, col[k], num[k]);
            }
        }
        if (rec_w_row(w, e)) return -1;
    }
    return 0;
}

static int write_waypoints(struct rec_writer *w, const struct vehicle *v, const struct flight *fl,
                           const struct ocp *o, const struct colloc *c, const double *ts, int n,
                           double dT, struct err *e)
{
    int col[NW];
    for (int k = 0; k < NW; k++)
        if ((col[k] = rec_w_schema_col(w, wp_names[k], e)) < 0) return -1;
    if (rec_w_begin(w, e)) return -1;
    for (int i = 0; i < n; i++) {
        double z[FZ], f[NX];
        sample(fl, o, c, ts[i], z);
        model_f(&fl->m, z, z + NX, f);
        struct atmos_state a;
        if (atmos_isa(z[X_H], dT, &a, e) || write_rows(w, col, v, fl, i, ts[i], z, f, &a, e))
            return -1;
    }
    return 0;
}

/* Refuses (exit 1) a mesh of N intervals whose solve is above the limit,
 * before anything is allocated for it; from: where N comes from (-N or the
 * mission's nodes). */
static void check_work(const struct opt_state *st, struct flight *fl, int N, const char *from)
{
    struct ocp o;
    flight_ocp(fl, &o);
    int n, m, nnz_jac, nnz_hess;
    colloc_sizes(&o, N, &n, &m, &nnz_jac, &nnz_hess);
    char what[512];
    snprintf(what, sizeof what,
             "%.200s %d intervals: %d collocation points x %d variables; Ipopt: %d variables, %d "
             "constraints, %d + %d nonzeros",
             from, N, 2 * N + 1, o.nx + o.nu, n, m, nnz_jac, nnz_hess);
    opt_check_work(st, colloc_work(&o, N), what);
}

/* The options and the one operand, the vehicle file (returned); usage
 * errors exit 2. */
static const char *parse_options(struct opt_state *st, struct options *op, int argc, char **argv)
{
    opt_init(st, &prog, argc, argv);
    const char *arg;
    int c;
    while ((c = opt_next(st, &arg)) != -1) {
        switch (c) {
        case OPT_DT: op->dt = opt_double(st, "--dt", arg, 1e-4, 1e4); break;
        case OPT_AT: {
            char *copy = strdup(arg), *save = NULL;
            for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                if (op->nat == MAX_AT) opt_usage_error(st, "--at: at most %d times", MAX_AT);
                if (num_parse_double(tok, strlen(tok), &op->at[op->nat]) != NUM_OK ||
                    !isfinite(op->at[op->nat]))
                    opt_usage_error(st, "--at: '%s' is not a time in seconds", tok);
                op->nat++;
            }
            free(copy);
            if (!op->nat) opt_usage_error(st, "--at: no times");
            break;
        }
        case 'm': op->mission = arg; break;
        case OPT_NODES: op->nodes = 1; break;
        case OPT_STATES: op->states = 1; break;
        case 'N': op->N = (int)opt_int(st, "--intervals", arg, 2, 20000); break;
        case OPT_TOL: op->tol = opt_double(st, "--check-tol", arg, 1e-12, 1); break;
        case OPT_MAXREF: op->maxref = (int)opt_int(st, "--refine", arg, 0, 6); break;
        case OPT_MAP: op->map = arg; break;
        case OPT_DERIV: op->derivative_test = arg; break;
        }
    }
    if (argc - optind == 0) opt_usage_error(st, "need a vehicle file");
    if (argc - optind > 1) opt_usage_error(st, "one vehicle file, not %d operands", argc - optind);
    if (!op->mission) opt_usage_error(st, "need a mission file (-m FILE)");
    if ((op->dt > 0) + (op->nat > 0) + op->nodes > 1)
        opt_usage_error(st, "--dt, --at and --nodes exclude each other");
    return argv[optind];
}

/* The rotor map into map: the option, else the vehicle's key; checked
 * against the vehicle and the air at the mission's altitude (exit 1 if it
 * does not fit).  Returns its path, or NULL if there is none. */
static const char *load_map(const struct options *op, const struct vehicle *v,
                            const struct mission *mis, struct rotormap *map)
{
    const char *map_path = op->map ? op->map : *v->rotor_map ? v->rotor_map : NULL;
    if (!map_path) return NULL;
    struct err e;
    struct atmos_state air;
    if (atmos_isa(mis->altitude_m, mis->temperature_offset_K, &air, &e))
        err_die(EXIT_DATA, "%s: %s", op->mission, e.msg);
    struct mapfile_expect x = {.blades = v->blades,
                               .R_m = v->R_m,
                               .omega_radps = v->omega_radps,
                               .rho_kgpm3 = air.rho_kgpm3,
                               .altitude_m = mis->altitude_m,
                               .temperature_offset_K = mis->temperature_offset_K};
    if (mapfile_load(map_path, &x, map, &e)) err_die(EXIT_DATA, "%s", e.msg);
    return map_path;
}

/* The times of the output rows (--at, --nodes, or every dt and t_f) into
 * *ts, the node of each (-1 between nodes) into *node; returns their
 * number. */
static int sample_times(const struct options *op, const struct mission *mis,
                        const struct colloc *col, double **ts, int **node)
{
    int n = 0;
    if (op->nat) {
        for (int i = 0; i < op->nat; i++)
            if (op->at[i] < 0 || op->at[i] > col->tf * (1 + 1e-12))
                err_die(EXIT_DATA, "--at: %g s is outside the manoeuvre [0, %.6g s]", op->at[i],
                        col->tf);
        *ts = err_xrealloc(NULL, sizeof(double) * op->nat);
        memcpy(*ts, op->at, sizeof(double) * op->nat);
        n = op->nat;
    } else if (op->nodes) {
        n = col->N + 1;
        *ts = err_xrealloc(NULL, sizeof(double) * n);
        for (int k = 0; k < n; k++)
            (*ts)[k] = col->tau[k] * col->tf;
    } else {
        double dt = op->dt > 0 ? op->dt : mis->dt_s;
        long m = (long)floor(col->tf / dt * (1 + 1e-12)) + 2;
        if (m > 10000000) err_die(EXIT_DATA, "--dt %g s gives more than 1e7 waypoints", dt);
        *ts = err_xrealloc(NULL, sizeof(double) * m);
        for (long k = 0; k * dt < col->tf - 1e-9 * dt; k++)
            (*ts)[n++] = k * dt;
        (*ts)[n++] = col->tf; /* the end of the manoeuvre is always a waypoint */
    }
    *node = err_xrealloc(NULL, sizeof(int) * n);
    for (int i = 0; i < n; i++) {
        (*node)[i] = -1;
        if (op->nodes)
            (*node)[i] = i;
        else
            for (int k = 0; k <= col->N; k++)
                if (fabs((*ts)[i] - col->tau[k] * col->tf) < 1e-9) (*node)[i] = k;
    }
    return n;
}

int main(int argc, char **argv)
{
    struct opt_state st;
    struct options op = {.dt = -1, .tol = 5e-3, .maxref = 2};
    const char *vehicle_path = parse_options(&st, &op, argc, argv);
    struct err e;
    struct vehicle v;
    struct mission mis;
    if (vehicle_load(vehicle_path, &v, &e) || mission_load(op.mission, &mis, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    struct rotormap map = {0};
    const char *map_path = load_map(&op, &v, &mis, &map);
    struct flight fl;
    if (flight_setup(&fl, &v, &mis, map_path ? &map : NULL, &e))
        err_die(EXIT_DATA, "%s: %s", op.mission, e.msg);
    fl.derivative_test_file = op.derivative_test;
    struct ocp o;
    int N = op.N > 0 ? op.N : mis.nodes;
    char from[300];
    snprintf(from, sizeof from, op.N > 0 ? "-N" : "%s: nodes =", op.mission);
    check_work(&st, &fl, N, from);
    fl.max_work = st.max_work;
    struct colloc col;
    if (flight_solve(&fl, &o, &col, N, op.tol, op.maxref, st.verbosity, &e))
        err_die(EXIT_DATA, "%s: %s", op.mission, e.msg);
    double t_out, x_out[RMAP_DIM];
    if (map_path && flight_map_excursion(&fl, &col, &t_out, x_out) > 1e-9)
        err_warn("%s: the solution leaves the map's grid (u %g .. %g m/s, w %g .. %g m/s, "
                 "ct %g .. %g) at t = %.4g s: (u, w, ct) = (%.4g, %.4g, %.4g); the map's end "
                 "cubics are extrapolated there",
                 map_path, map.box_lo[0], map.box_hi[0], map.box_lo[1], map.box_hi[1],
                 map.box_lo[2], map.box_hi[2], t_out, x_out[0], x_out[1], x_out[2]);
    double *ts;
    int *node;
    int n = sample_times(&op, &mis, &col, &ts, &node);
    struct rec_writer *w = rec_writer_new(stdout, "standard output",
                                          op.states ? "states/1" : "waypoints/1", st.header_mode);
    rec_w_history(w, NULL, st.command);
    int rc = op.states ? write_states(w, &fl, &o, &col, ts, node, n, &e)
                       : write_waypoints(w, &v, &fl, &o, &col, ts, n, mis.temperature_offset_K, &e);
    if (rc || rec_w_end(w, &e)) err_die(EXIT_DATA, "%s", e.msg);
    free(ts);
    free(node);
    colloc_free(&col);
    rotormap_free(&map);
    opt_finish();
    opt_free(&st);
    return 0;
}
