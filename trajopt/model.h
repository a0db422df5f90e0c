/* model: the longitudinal point-mass + pitch model of the quadrotor
 * (seed paper Eqs. 1-10 in body axes; docs/physics.md §2.1), its derivatives and
 * its trim (seed Eq. 26; docs/physics.md §2.3).
 *
 * States x = (u, w, q, x_E, h, theta, C_T,front, C_T,rear) [m/s, m/s, rad/s,
 * m, m, rad, -, -]; controls (dC_T,front/dt, dC_T,rear/dt) [1/s].  Each group's
 * rotors share one thrust coefficient. */
#ifndef TRAJOPT_MODEL_H
#define TRAJOPT_MODEL_H

#include "err.h"

enum { X_U, X_W, X_Q, X_XE, X_H, X_TH, X_CTF, X_CTR, NX };
enum { U_DCTF, U_DCTR, NU };
#define NZ (NX + NU) /* a point's variables: states then controls */

struct model {
    double mass_kg, g_mps2, Iyy_kgm2;
    double rho_kgpm3, drag_area_m2;
    double kT_N;         /* thrust per unit C_T of one rotor: rho pi Omega^2 R^4 */
    int n_front, n_rear; /* rotors in each group */
    double x_front_m, x_rear_m;
    double v_smooth_mps; /* V = sqrt(u^2 + w^2 + v_smooth^2): smooth at hover */
};

/* dx/dt = f(x, u). */
void model_f(const struct model *p, const double x[NX], const double u[NU], double f[NX]);

/* J[i][j] = d f_i / d z_j, z = (x, u). */
void model_jacobian(const struct model *p, const double x[NX], const double u[NU],
                    double J[NX][NZ]);

/* H[j][k] = sum_i lambda_i d^2 f_i / (d z_j d z_k), full symmetric matrix. */
void model_hessian(const struct model *p, const double x[NX], const double u[NU],
                   const double lambda[NX], double H[NZ][NZ]);

/* The level, unaccelerated flight at speed V (seed Eq. 26): theta = atan(-D/W),
 * the two groups' thrusts from the force and moment balance.  Fills the state
 * (x_E = 0, h = altitude) with zero rates; fails if a thrust would be negative. */
int model_trim(const struct model *p, double V_mps, double altitude_m, double x[NX], struct err *e);

/* Below this speed the flight-path angle blends into level forward flight. */
#define MODEL_GAMMA_HOLD_MPS 0.1

/* The flight-path angle gamma [rad] from the earth-frame rates xdot = V cos
 * gamma and hdot = V sin gamma [m/s], continuous through hover: at hover
 * the direction of a vanishing velocity is round-off (the states settle on
 * u = w = 0 from either side, and atan2 flips between 0 and 180 deg), so
 * below V_h = MODEL_GAMMA_HOLD_MPS the direction is blended smoothly into
 * level forward flight, the path the (level) missions hold:
 *     gamma = atan2(hdot, xdot + V_h b(V)),  b = (1 - (V/V_h)^2)^2 for V < V_h, else 0,
 * so gamma = atan2(hdot, xdot) exactly at V >= V_h, gamma = 0 at V = 0, and
 * gamma is C1 in (xdot, hdot) along forward flight (xdot > -V_h b).
 * alpha_disk = theta - gamma is then theta at hover (docs/physics.md §2.1). */
double model_path_angle(double xdot_mps, double hdot_mps);

#endif
