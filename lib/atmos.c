/* atmos: ISA, air properties and ISO 9613-1 absorption.  See atmos.h. */
#include "atmos.h"

#include <math.h>

/* ISA constants (ISO 2533:1975, ICAO Doc 7488). */
static const double ISA_T0_K = 288.15;       /* sea-level temperature */
static const double ISA_P0_PA = 101325.0;    /* sea-level pressure */
static const double ISA_G0_MPS2 = 9.80665;   /* standard gravity */
static const double ISA_R_JPKGK = 287.05287; /* specific gas constant of dry air */
static const double ISA_LAPSE_KPM = 0.0065;  /* troposphere lapse rate, -dT/dh */
static const double ISA_H_TROPO_M = 11000.0; /* tropopause */

/* ISO 9613-1 reference values. */
static const double ISO_T0_K = 293.15;    /* reference air temperature (20 C) */
static const double ISO_T01_K = 273.16;   /* triple-point isotherm */
static const double ISO_PR_KPA = 101.325; /* reference ambient pressure */

/* Standard ISA temperature at geopotential height h_m (no range check):
 * T = T0 - L h below the tropopause, T0 - L * 11000 above (ISO 2533). */
static double isa_T_std(double h_m)
{
    if (h_m < ISA_H_TROPO_M) return ISA_T0_K - ISA_LAPSE_KPM * h_m;
    return ISA_T0_K - ISA_LAPSE_KPM * ISA_H_TROPO_M;
}

/* Standard ISA pressure at geopotential height h_m (no range check).
 * Troposphere: hydrostatic equation with a linear lapse rate,
 *   p = p0 (T/T0)^(g0/(R L)).
 * Isothermal layer: p = p11 exp(-g0 (h - 11000)/(R T11)), with p11 from the
 * tropospheric law itself, so that p is continuous at 11 km. */
static double isa_p_std(double h_m)
{
    const double expo = ISA_G0_MPS2 / (ISA_R_JPKGK * ISA_LAPSE_KPM);
    if (h_m < ISA_H_TROPO_M) return ISA_P0_PA * pow(isa_T_std(h_m) / ISA_T0_K, expo);
    const double T11_K = isa_T_std(ISA_H_TROPO_M);
    const double p11_Pa = ISA_P0_PA * pow(T11_K / ISA_T0_K, expo);
    return p11_Pa * exp(-ISA_G0_MPS2 * (h_m - ISA_H_TROPO_M) / (ISA_R_JPKGK * T11_K));
}

int atmos_isa(double h_m, double dT_K, struct atmos_state *out, struct err *e)
{
    if (!isfinite(h_m)) return err_set(e, "atmos_isa: height is not finite (%g m)", h_m);
    if (!isfinite(dT_K))
        return err_set(e, "atmos_isa: temperature offset is not finite (%g K)", dT_K);
    if (h_m < ATMOS_ISA_H_MIN_M || h_m > ATMOS_ISA_H_MAX_M)
        return err_set(e, "atmos_isa: height %g m outside [%g, %g] m", h_m, ATMOS_ISA_H_MIN_M,
                       ATMOS_ISA_H_MAX_M);
    const double T_K = isa_T_std(h_m) + dT_K;
    if (!(T_K > 0.0))
        return err_set(e, "atmos_isa: temperature offset %g K gives %g K at %g m", dT_K, T_K, h_m);
    const double p_Pa = isa_p_std(h_m);
    out->T_K = T_K;
    out->p_Pa = p_Pa;
    out->rho_kgpm3 = p_Pa / (ISA_R_JPKGK * T_K); /* ideal gas, p = rho R T */
    out->c_mps = atmos_sound_speed(T_K);
    return 0;
}

double atmos_isa_offset_for_ground(double T_ground_K, double h_ground_m)
{
    if (!isfinite(T_ground_K) || !isfinite(h_ground_m) || h_ground_m < ATMOS_ISA_H_MIN_M ||
        h_ground_m > ATMOS_ISA_H_MAX_M)
        return (double)NAN;
    /* T(h) = T_isa(h) + dT, solved for dT at h_ground. */
    return T_ground_K - isa_T_std(h_ground_m);
}

double atmos_sound_speed(double T_K)
{
    if (!isfinite(T_K) || !(T_K > 0.0)) return (double)NAN;
    /* Ideal gas, c = sqrt(gamma R T), gamma = 1.4, R = 287.05 J/(kg K)
     * (docs/physics.md §1.7). */
    return sqrt(1.4 * 287.05 * T_K);
}

double atmos_viscosity(double T_K)
{
    if (!isfinite(T_K) || !(T_K > 0.0)) return (double)NAN;
    /* Sutherland's law, mu = C1 T^(3/2) / (T + S), C1 = 1.458e-6 kg/(m s K^0.5),
     * S = 110.4 K (as in the US Standard Atmosphere 1976). */
    return 1.458e-6 * T_K * sqrt(T_K) / (T_K + 110.4);
}

double atmos_humidity_molar(double T_K, double p_Pa, double rh_pct)
{
    if (!isfinite(T_K) || !isfinite(p_Pa) || !isfinite(rh_pct) || !(T_K > 0.0) || !(p_Pa > 0.0) ||
        rh_pct < 0.0)
        return (double)NAN;
    const double pa_kPa = p_Pa / 1000.0;
    /* ISO 9613-1 Annex B, Eqs. B.1-B.3: p_sat/p_r = 10^C,
     * C = -6.8346 (T01/T)^1.261 + 4.6151, h = h_r (p_sat/p_r)(p_r/p_a) [%]. */
    const double C = -6.8346 * pow(ISO_T01_K / T_K, 1.261) + 4.6151;
    return rh_pct * pow(10.0, C) * (ISO_PR_KPA / pa_kPa);
}

double atmos_absorption_dBpm(double f_Hz, double T_K, double p_Pa, double rh_pct)
{
    if (!isfinite(f_Hz) || f_Hz < 0.0) return (double)NAN;
    const double h_pct = atmos_humidity_molar(T_K, p_Pa, rh_pct);
    if (isnan(h_pct)) return (double)NAN;
    const double pa_pr = (p_Pa / 1000.0) / ISO_PR_KPA; /* p_a/p_r, both in kPa */
    const double T_T0 = T_K / ISO_T0_K;
    /* ISO 9613-1 Eq. 3: oxygen relaxation frequency [Hz],
     * f_rO = (p_a/p_r)(24 + 4.04e4 h (0.02 + h)/(0.391 + h)). */
    const double frO_Hz = pa_pr * (24.0 + 4.04e4 * h_pct * (0.02 + h_pct) / (0.391 + h_pct));
    /* ISO 9613-1 Eq. 4: nitrogen relaxation frequency [Hz],
     * f_rN = (p_a/p_r)(T/T0)^(-1/2)(9 + 280 h exp(-4.170[(T/T0)^(-1/3) - 1])). */
    const double frN_Hz =
        pa_pr / sqrt(T_T0) * (9.0 + 280.0 * h_pct * exp(-4.170 * (pow(T_T0, -1.0 / 3.0) - 1.0)));
    const double f2 = f_Hz * f_Hz;
    /* ISO 9613-1 Eq. 5: alpha [dB/m] = 8.686 f^2 {1.84e-11 (p_a/p_r)^-1 (T/T0)^(1/2)
     *   + (T/T0)^(-5/2) [0.01275 e^(-2239.1/T)/(f_rO + f^2/f_rO)
     *                  + 0.1068 e^(-3352.0/T)/(f_rN + f^2/f_rN)]}. */
    const double classical = 1.84e-11 / pa_pr * sqrt(T_T0);
    const double oxygen = 0.01275 * exp(-2239.1 / T_K) / (frO_Hz + f2 / frO_Hz);
    const double nitrogen = 0.1068 * exp(-3352.0 / T_K) / (frN_Hz + f2 / frN_Hz);
    return 8.686 * f2 * (classical + pow(T_T0, -2.5) * (oxygen + nitrogen));
}
