/* flight: the quadrotor's optimal-control problem (seed Section II.A and
 * III.B; docs/physics.md §2) stated for colloc.
 *
 * States are the model's (model.h); controls are the two thrust-coefficient
 * rates and, as algebraic controls, the two groups' induced velocities w_in,
 * tied to the thrust coefficients by Glauert's equation as an equality path
 * constraint (docs/physics.md §2.6).  The power is then explicit and the
 * power-available path constraint and the energy cost have exact second
 * derivatives.
 *
 * With a rotor map (rotormap.h) the rotors' power and collective come from
 * the map's C2 interpolant of (u, w, C_T) instead of the momentum model:
 * the power-available constraint, the energy cost, the trim checks and the
 * written power and collective.  Glauert's w_in stays a control (it is
 * still written) but the power no longer depends on it. */
#ifndef TRAJOPT_FLIGHT_H
#define TRAJOPT_FLIGHT_H

#include "colloc.h"
#include "mission.h"
#include "model.h"
#include "rotor.h"
#include "rotormap.h"
#include "vehicle.h"

enum { F_DCTF, F_DCTR, F_WIF, F_WIR, FU };      /* controls */
enum { G_GLAUERT_F, G_GLAUERT_R, G_POWER, FG }; /* path constraints */
#define FZ (NX + FU)
/* The rotor groups (0 front, 1 rear): the state of a group's thrust
 * coefficient, and the entry of z = (x, c) that is its induced velocity. */
static const int group_ct[2] = {X_CTF, X_CTR}, group_wi[2] = {NX + F_WIF, NX + F_WIR};

struct flight {
    /* not NULL: Ipopt's derivative checker runs at the first solve's start,
     * reporting into this file (flight_solve fails if it flags an entry) */
    const char *derivative_test_file;
    /* > 0: a refinement of the mesh whose colloc_work is above this is
     * refused (flight_solve fails, naming --max-work) */
    double max_work;
    struct model m;
    struct rotor_params rp;
    double vt_mps; /* tip speed Omega R */
    double kP_W;   /* rho pi Omega^3 R^5: power per unit C_P of one rotor */
    double power_available_W, ct_max;
    double w_energy; /* weight of the energy in the cost [1/J] */
    double rate_weight;
    double c_mps, T_K; /* speed of sound and temperature at the altitude */
    struct mission mis;
    double start[NX], end[NX]; /* the two trims */
    double x_lo[NX], x_hi[NX], u_lo[FU], u_hi[FU];
    double x0_lo[NX], x0_hi[NX], xf_lo[NX], xf_hi[NX];
    double g_lo[FG], g_hi[FG], g_scale[FG];
    double x_scale[NX], u_scale[FU];
    int steady[NX];
    double hover_power_W, cruise_power_W;
    const struct rotormap *map; /* NULL: the momentum model's power */
    /* structural nonzeros of the model, the path constraints and the costs */
    unsigned char jac_pat[NX * FZ], gjac_pat[FG * FZ], hess_pat[FZ * FZ];
};

/* Sets up the problem for a vehicle and mission: atmosphere at the altitude,
 * the trims at both ends (hover and cruise), bounds, scales and cost.  Fails
 * with a clear message if a trim is infeasible: thrust beyond C_T,max, or
 * power beyond the power available (the mission's cruise speed too high).
 * map: the rotor map of one rotor (fields MAP_POWER in W, MAP_COLLECTIVE in
 * deg, at the mission's air: mapfile.h), kept by pointer; NULL: the
 * momentum model. */
int flight_setup(struct flight *fl, const struct vehicle *v, const struct mission *mis,
                 const struct rotormap *map, struct err *e);

/* The colloc problem of fl (callbacks with ctx = fl). */
void flight_ocp(struct flight *fl, struct ocp *o);

/* An initial guess on c: a blend of the two trims over t_f. */
void flight_guess(const struct flight *fl, const struct ocp *o, struct colloc *c);

/* Total shaft power [W] at a point z = (x, u) of the problem. */
double flight_power(const struct flight *fl, const double *z);

/* One rotor's shaft power [W] and collective pitch at 0.75 R [rad] at
 * thrust coefficient ct, body velocities u, w and induced velocity w_in
 * [m/s]: from the map if there is one, else from the momentum model in air
 * of density rho [kg/m^3]. */
void flight_rotor(const struct flight *fl, double rho, double ct, double u, double w, double w_in,
                  double *power_W, double *collective_rad);

/* The point of the solution in c furthest outside the map's grid, in grid
 * steps (0: inside, or no map); *t_s its time, x its (u, w, C_T). */
double flight_map_excursion(const struct flight *fl, const struct colloc *c, double *t_s,
                            double x[RMAP_DIM]);

/* Sets up o from fl, solves on N intervals from flight_guess, checks the
 * solution by forward integration and doubles the mesh (at most maxref
 * times, each within fl->max_work) while the largest error exceeds tol state
 * scales.  verbose >= 0: a summary line per solve on stderr; > 0: Ipopt's
 * iterations; > 1: its log.  On success c holds the solution (colloc_free
 * it). */
int flight_solve(struct flight *fl, struct ocp *o, struct colloc *c, int N, double tol, int maxref,
                 int verbose, struct err *e);

#endif
