/* atmos: the air the stages fly and propagate through.
 *
 * The ISA troposphere and lower stratosphere with a temperature offset, the
 * speed of sound and viscosity of air, and the ISO 9613-1 absorption of sound.
 * SI units throughout (K, Pa, kg/m^3, m/s, Hz); relative humidity in percent.
 * All functions are pure: no printing, no global state. */
#ifndef VTOL_ATMOS_H
#define VTOL_ATMOS_H

#include "err.h"

/* The state of the air at one point. */
struct atmos_state {
    double T_K;       /* temperature [K] */
    double p_Pa;      /* static pressure [Pa] */
    double rho_kgpm3; /* density [kg/m^3] */
    double c_mps;     /* speed of sound [m/s], atmos_sound_speed(T_K) */
};

/* Lowest and highest geopotential heights atmos_isa accepts [m]. */
#define ATMOS_ISA_H_MIN_M (-5000.0)
#define ATMOS_ISA_H_MAX_M 20000.0

/* ISA (ISO 2533 / ICAO) at geopotential height h_m with the temperature offset
 * dT_K ("ISA+dT").  Troposphere (h < 11 km): lapse rate 0.0065 K/m from
 * 288.15 K and 101325 Pa at h = 0; isothermal layer (216.65 K) from 11 to 20 km.
 * The pressure is the standard one at h_m whatever dT_K is; the temperature is
 * T_isa(h_m) + dT_K and the density rho = p/(R T) with R = 287.05287 J/(kg K).
 * Fills *out and returns 0; returns -1 with a message in *e (out untouched) if
 * h_m is outside [ATMOS_ISA_H_MIN_M, ATMOS_ISA_H_MAX_M], an input is not
 * finite, or the offset temperature is not positive. */
int atmos_isa(double h_m, double dT_K, struct atmos_state *out, struct err *e);

/* The ISA offset dT_K that makes the temperature at height h_ground_m equal to
 * T_ground_K: T_ground_K - T_isa(h_ground_m).  NaN if an input is not finite or
 * h_ground_m is outside the range of atmos_isa. */
double atmos_isa_offset_for_ground(double T_ground_K, double h_ground_m);

/* Speed of sound in dry air at temperature T_K [K], in m/s:
 * c = sqrt(1.4 * 287.05 * T) (docs/physics.md §1.7; 344.4 m/s at 22 C).
 * NaN for T_K <= 0 or not finite. */
double atmos_sound_speed(double T_K);

/* Dynamic viscosity of air at temperature T_K [K], in Pa s, by Sutherland's law
 * mu = 1.458e-6 T^1.5 / (T + 110.4) (1.823e-5 at 22 C).  NaN for T_K <= 0 or
 * not finite. */
double atmos_viscosity(double T_K);

/* The molar concentration of water vapour h of ISO 9613-1 (Annex B), in
 * percent, for temperature T_K [K], pressure p_Pa [Pa] and relative humidity
 * rh_pct [%] (with respect to liquid water).  NaN for T_K <= 0, p_Pa <= 0,
 * rh_pct < 0 or a non-finite input. */
double atmos_humidity_molar(double T_K, double p_Pa, double rh_pct);

/* The pure-tone sound absorption coefficient of ISO 9613-1 (Eqs. 3-5), in dB
 * per metre, at frequency f_Hz [Hz], temperature T_K [K], pressure p_Pa [Pa]
 * and relative humidity rh_pct [%].  For bands, call it at the exact midband
 * frequency 1000 * 10^(3n/10).  NaN for f_Hz < 0, T_K <= 0, p_Pa <= 0,
 * rh_pct < 0 or a non-finite input.  The standard states +-10 % accuracy for
 * 0.05 < h < 5 %, 253 K < T < 323 K, p < 200 kPa, 4e-4 < f/p < 10 Hz/Pa. */
double atmos_absorption_dBpm(double f_Hz, double T_K, double p_Pa, double rh_pct);

#endif
