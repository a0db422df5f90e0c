/* self: the self-noise of an airfoil section in 1/3-octave bands, by the
 * semi-empirical model of Brooks, Pope and Marcolini (NASA RP-1218, 1989):
 * turbulent-boundary-layer trailing-edge noise on the pressure and suction
 * sides, separation and stall, laminar-boundary-layer vortex shedding,
 * trailing-edge bluntness, and the tip vortex.  Equation numbers are the
 * report's.  Angles of attack alpha* are the report's effective incidence,
 * in degrees, as every correlation takes them; levels are dB re 20 uPa per
 * 1/3-octave band (a band level, not a spectral density); log is log10;
 * docs/physics.md §7. */
#ifndef BPM_SELF_H
#define BPM_SELF_H

/* The boundary layer at the trailing edge (Eqs. 2-16, fits to the NACA 0012),
 * in metres: thickness delta and displacement thickness delta*. */
struct bpm_bl {
    double delta0, dstar0;   /* at zero incidence */
    double delta_p, dstar_p; /* pressure side */
    double delta_s, dstar_s; /* suction side */
};

/* The boundary layer of a chord c [m] at Reynolds number re (U c / nu) and
 * alpha* [deg] (|alpha*| taken; above 25 deg the 25 deg values), tripped
 * (heavy trip, as for a full-scale rotor) or untripped. */
void bpm_boundary_layer(double c, double re, double alpha_deg, int tripped, struct bpm_bl *bl);

/* The spectral shapes and amplitudes of TBL-TE and separation (Eqs. 35-50). */
double bpm_st1(double mach);                             /* Eq. 31 */
double bpm_st2(double mach, double alpha_deg);           /* Eq. 34 */
double bpm_k1(double re);                                /* Eq. 47 */
double bpm_dk1(double alpha_deg, double re_dstar_p);     /* Eq. 48 */
double bpm_k2(double re, double mach, double alpha_deg); /* Eqs. 49, 50 */
double bpm_a(double st_ratio, double re);                /* Eqs. 35-40, A(St/St_peak) */
double bpm_b(double st_ratio, double re);                /* Eqs. 41-46, B(St/St_peak) */

/* Directivity of a source fixed in a stream of Mach number mach (RP-1218
 * App. B): theta from the chord's downstream direction, phi from the span
 * towards the suction side, radians; the high-frequency (Eq. B1) and
 * low-frequency (Eq. B2) forms. */
double bpm_dh(double theta, double phi, double mach);
double bpm_dl(double theta, double phi, double mach);

/* One section in a stream: chord c, span L and distance r_e [m], speed
 * u [m/s], Mach number mach, kinematic viscosity nu [m^2/s], alpha* [deg],
 * its boundary layer (tripped or not), the directivities dh and dl, and for
 * bluntness the trailing-edge thickness h [m] (0: none) and solid angle
 * psi [deg]; for the tip vortex the tip's alpha'_tip [deg] and shape
 * (rounded or flat). */
struct bpm_section {
    double c, L, r_e, u, mach, nu, alpha_deg;
    int tripped;
    double dh, dl;
    double h, psi_deg;
    double alpha_tip_deg;
    int rounded_tip;
};

/* The levels of the mechanisms at frequency f [Hz]: -inf where one is off
 * (the pressure and suction sides in deep stall, vortex shedding on a
 * tripped boundary layer, bluntness without h). */
struct bpm_levels {
    double tbl_p, tbl_s, sep; /* Eqs. 25-27 and 24: TBL-TE and separation */
    double lbl;               /* Eq. 53 */
    double blunt;             /* Eq. 70 */
    double tip;               /* Eq. 61 */
};
void bpm_section_levels(const struct bpm_section *s, double f, struct bpm_levels *out);

/* The energy sum of levels in dB (-inf terms add nothing). */
double bpm_dbsum(const double *l, int n);

#endif
