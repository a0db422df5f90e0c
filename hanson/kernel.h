/* kernel: Hanson's frequency-domain tonal noise of one rotor at one
 * observer, thickness and loading at angle of attack, noncompact chordwise
 * sources, the sum over load harmonics (docs/physics.md §4.3-4.4, 4.6). */
#ifndef HANSON_KERNEL_H
#define HANSON_KERNEL_H

#include <complex.h>

struct hanson_shape;

/* Chordwise noncompactness of a parabolic thickness 1 - 4x^2 and of a
 * uniform loading (x = chordwise position / chord, centred at mid-chord),
 * closed forms with series below |k| = 0.1. */
double hanson_psi_V(double k);
double hanson_psi_L(double k);

struct hanson_station {
    double z, dz; /* r/R and dr/R of the strip */
    double BD;    /* chord / (2 R) */
    double tb;    /* thickness / chord */
    /* per blade and metre, harmonics k = 0..K of F(psi) = sum F_k e^(-i k psi) */
    const double complex *fx, *fphi;
};

struct hanson_rotor {
    int B; /* blades */
    double R_m, omega_radps;
    double c0_mps, rho0_kgpm3;
    double M;         /* flight Mach number V / c0 */
    double cos_alpha; /* Hanson's alpha: x.a, flight direction against the axis */
    int K;            /* load harmonics supplied (k = 0..K) */
    int conj_loads;   /* 1 for spin -1: loads/1 harmonics use the right-handed psi,
                         Hanson's azimuth turns with the blade (docs/physics.md §4.1) */
    int n;
    const struct hanson_station *st;
    /* chordwise shapes (shape.h); NULL: parabolic thickness, uniform loading */
    const struct hanson_shape *thickness, *loading;
};

struct hanson_observer {
    double r_e_m;       /* retarded distance from the hub */
    double cos_theta;   /* retarded ray against the flight direction */
    double cos_theta_a; /* retarded ray against the thrust axis (theta') */
    double phi_a_rad;   /* signed azimuth about the axis from psi = 0 towards the rotation */
};

/* The complex amplitudes of harmonic m of the loading (CL) and thickness
 * (CV) pressure; p_rms = sqrt(2) |CL + CV|. */
void hanson_harmonic(const struct hanson_rotor *r, const struct hanson_observer *o, int m,
                     double complex *CL, double complex *CV);

/* The Bessel orders of harmonic m reach m B + K, below this. */
#define HANSON_MAX_ORDER 4096

/* The same for the nm harmonics m[0..nm-1] at once (they share the
 * stations' geometry): CL[i], CV[i].  NAN where m B + K >= HANSON_MAX_ORDER. */
void hanson_harmonics(const struct hanson_rotor *r, const struct hanson_observer *o, int nm,
                      const int *m, double complex *CL, double complex *CV);

/* The work of hanson_harmonics at one observer for a rotor of B blades, K
 * load harmonics and n stations, in kernel terms (hanson(1), --max-work):
 * per station and harmonic m, its 2K + 1 load-harmonic terms, an eighth of
 * the m B + K orders of its Bessel recurrence and 16 for the rest.  The
 * weights are those of the measured costs: one core, 684 directions of 4
 * rotors of 40 stations, m = 1..10, 91..100, 191..200 at K = 2 and 17, took
 * 7.3 to 8.1 ns a term. */
double hanson_work(int B, int K, int n, int nm, const int *m);

#endif
