/* rotor: the momentum/blade-element relations of one rotor (docs/physics.md §2.2,
 * seed Eqs. 9, 11-14 with the corrections listed there).
 *
 * Axes are the body axes of docs/physics.md §2.1: u is the body-x (in-plane, nose)
 * velocity component and w the body-z component, positive DOWN.  The thrust
 * acts along a = -z_b (up), so the free stream crosses the disk along +a
 * (upwards) at speed w, and the through-flow in the wake direction (down
 * through the disk) is w_in - w.  Hence w < 0 is climb or a nose-down,
 * propulsive disk (level cruise), w > 0 descent or a nose-up disk.
 *
 * Non-dimensional:  mu = u/(Omega R),  lambda_i = w_in/(Omega R),
 *                   lambda_w = w/(Omega R),  lambda = lambda_i - lambda_w.
 * SI units and radians throughout.  All functions are pure: no printing, no
 * exit, no global state. */
#ifndef VTOL_ROTOR_H
#define VTOL_ROTOR_H

#include "err.h"

struct rotor_params {
    double R_m;             /* rotor radius [m], > 0 */
    double omega_radps;     /* rotational speed Omega [rad/s], > 0 */
    double rho_kgpm3;       /* air density [kg/m^3], > 0 */
    double solidity;        /* sigma = B c / (pi R) [-], > 0 */
    double cd0;             /* profile drag coefficient C_d0 [-], >= 0 */
    double k_induced;       /* induced-power factor kappa (seed K_in) [-], > 0 */
    double lift_slope_prad; /* lift-curve slope a = C_l,alpha [1/rad], > 0 */
    double twist_rad; /* total linear twist theta_tw per unit r/R [rad] (negative = washout) */
};

/* Checks that every field of *p is finite and in the range noted above.
 * Returns 0, or -1 with a message in *e naming the first bad field.
 * rotor_inflow checks only the fields it uses (R_m, omega_radps); call this
 * once when a vehicle is loaded. */
int rotor_params_check(const struct rotor_params *p, struct err *e);

/* Induced velocity from Glauert's formula (docs/physics.md §2.2, seed Eq. 11 with
 * the sign of w corrected to the body axes):
 *
 *     C_T = 2 lambda_i sqrt( mu^2 + (lambda_i - lambda_w)^2 ).
 *
 * Writes the root w_in = Omega R lambda_i >= 0 [m/s] into *w_in_mps for the
 * thrust coefficient ct >= 0 at body velocities u_mps, w_mps (either sign).
 * Hover: w_in = Omega R sqrt(C_T/2) = sqrt(T/(2 rho A)); forward flight
 * (mu >> lambda_i): lambda_i -> C_T/(2 mu).
 *
 * Root choice.  g(l) = 2 l sqrt(mu^2 + (l - lambda_w)^2) is increasing on
 * l >= 0, so the root is unique, unless lambda_w > 2 sqrt(2) |mu| (descent at
 * w > 2.83 |u|): then g has a local maximum and minimum at
 * l = (3 lambda_w -+ sqrt(lambda_w^2 - 8 mu^2))/4 and can take the value C_T
 * up to three times.  The function always returns the LARGEST root.  That is
 * the branch continuous with hover (the "helicopter" or normal working state,
 * through-flow w_in - w > 0 except just before its fold): new roots can only
 * appear below it, at the local maximum.  At u = 0 that branch exists for
 * every w, w_in = (w + sqrt(w^2 + 2 (Omega R)^2 C_T))/2, continuous and
 * increasing in w.  At u != 0 it ends at a fold (it merges with the middle
 * root at the local minimum) near w ~ v_h^2/|u|, v_h = Omega R sqrt(C_T/2);
 * beyond the fold the only root is the windmill-brake one (w_in < w) and
 * w_in drops there: a jump that no choice of Glauert root avoids (e.g.
 * C_T = 0.0038375, Omega R = 150 m/s, v_h = 6.57 m/s, u = 3 m/s: fold at
 * w = 14.715 m/s, w_in drops from 14.07 to 3.82 m/s).
 * Where several roots exist: g's local extrema grow with w and coincide
 * (at 3 sqrt(3) mu^2) when lambda_w = 2 sqrt(2) |mu|, so several roots need
 * |u| < (2/(3 sqrt(3)))^(1/2) v_h = 0.620 v_h (at larger |u| the root is
 * unique and continuous in w), and w between the birth of the windmill pair
 * (just under 2 v_h for small u, 1.755 v_h at |u| = 0.620 v_h) and the fold.
 * That is the top of the vortex-ring range (0 < w < 2 v_h; at u = 0 the root
 * is unique throughout it) and the windmill-brake range, where momentum theory
 * is not valid anyway.  Level flight with |pitch| <= 15 deg has
 * |w| <= 0.27 |u| < 2.83 |u|: always one root.
 * ct = 0 gives w_in = 0 (at u = 0, 0 < w the largest root of C_T -> 0+ tends
 * to w instead: a documented discontinuity at exactly zero thrust).
 *
 * Solved by a bracketed Newton iteration with bisection safeguard to a few
 * ulps of lambda_i.  Returns 0, or -1 with a message in *e (*w_in_mps set to
 * NaN) if ct < 0, an input is not finite, R_m <= 0 or omega_radps <= 0. */
int rotor_inflow(const struct rotor_params *p, double ct, double u_mps, double w_mps,
                 double *w_in_mps, struct err *e);

/* Derivatives of the Glauert root w_in(C_T, u, w) (rotor_inflow) by the
 * implicit-function theorem applied to the residual
 * F = 2 l s - C_T, s = sqrt(mu^2 + (l - lambda_w)^2), l = lambda_i:
 *     F_l = 2 s + 2 l (l - lambda_w)/s,  F_mu = 2 l mu / s,
 *     F_lw = -2 l (l - lambda_w)/s,      F_CT = -1,
 *     d w_in/d C_T = Omega R / F_l   [m/s],
 *     d w_in/d u   = -F_mu / F_l     [-],
 *     d w_in/d w   = -F_lw / F_l     [-].
 * w_in [m/s] is the root returned by rotor_inflow for the same (ct, u, w).
 * Any output pointer may be NULL.  Returns 0, or -1 with the outputs set to
 * NaN if an input is not finite, R_m or omega_radps <= 0, w_in < 0, or the
 * root is singular (F_l <= 0: at a fold, or ct = 0 with u = w = 0, where
 * d w_in/d C_T is infinite). */
int rotor_inflow_grad(const struct rotor_params *p, double ct, double u, double w, double w_in,
                      double *d_dct, double *d_du, double *d_dw);

/* Power coefficient of one rotor (docs/physics.md §2.2, replacing seed Eqs. 12-13):
 *     C_P = C_T (kappa w_in - w)/(Omega R) + (sigma C_d0/8)(1 + 4.65 mu^2).
 * The -C_T w/(Omega R) term is the propulsive/climb power (-T w = D V in level
 * trim), so no separate D V term is to be added.  Hover:
 * C_P = kappa C_T^1.5/sqrt(2) + sigma C_d0/8.  u, w, w_in in m/s.  NaN if
 * Omega R is not positive (no other checks; NaN inputs give NaN). */
double rotor_power_coefficient(const struct rotor_params *p, double ct, double u, double w,
                               double w_in);

/* Shaft power [W] from the power coefficient: P = rho pi Omega^3 R^5 C_P
 * (seed Eq. 13 per rotor, without its D V term). */
double rotor_power_W(const struct rotor_params *p, double cp);

/* Thrust [N] from the thrust coefficient: T = rho pi Omega^2 R^4 C_T (seed
 * Eq. 9). */
double rotor_thrust_N(const struct rotor_params *p, double ct);

/* Collective pitch at 75 % radius theta_.75 [rad] for constant chord, linear
 * twist and uniform inflow (docs/physics.md §2.2, seed Eq. 14 rewritten from the root
 * pitch theta_0 = theta_.75 - 3/4 theta_tw and with the sign of w corrected):
 *     C_T = (sigma a/2) [ (theta_.75/3)(1 + 1.5 mu^2) - theta_tw mu^2/8 - lambda/2 ],
 *     lambda = (w_in - w)/(Omega R),
 * solved in closed form:
 *     theta_.75 = 3 (2 C_T/(sigma a) + theta_tw mu^2/8 + lambda/2) / (1 + 1.5 mu^2).
 * Hover: theta_.75 = 6 C_T/(sigma a) + 1.5 sqrt(C_T/2).  u, w, w_in in m/s.
 * NaN if Omega R or sigma a is not positive. */
double rotor_collective_rad(const struct rotor_params *p, double ct, double u, double w,
                            double w_in);

#endif
