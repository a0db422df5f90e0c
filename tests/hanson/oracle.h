/* oracle: a time-domain reference for hanson's kernel, written from the
 * Ffowcs Williams-Hawkings equation for point sources (Farassat's
 * formulation 1A), not from Hanson's formulas.
 *
 * The air is at rest; the hub flies at V along xhat and sits at the origin
 * at t = 0.  Blade j turns about the thrust axis: its azimuth (right-handed
 * about the axis from e1, docs/physics.md §1.3) is psi_j(tau) = spin Omega tau +
 * 2 pi j / B, so it turns right-handed for spin +1 and left-handed for -1.
 * A blade station is a set of point sources on the helix the section
 * traces through the air (angle zeta = atan(V xhat.a / (Omega r)) with the
 * rotation plane, centred at mid-chord): one at mid-chord (compact) or the
 * Gauss-Legendre nodes of the chord.  Each carries its share of the load
 * (loads/1: fx along the axis and fphi against the rotation, on the blade,
 * per metre; F(psi) = F_0 + 2 Re sum_k F_k e^(-i k psi) at the blade's
 * azimuth) and of the volume of a parabolic section 1 - 4x^2.
 *
 * Used by tests/hanson/test_oracle.c only (which includes oracle.c). */
#ifndef HANSON_ORACLE_H
#define HANSON_ORACLE_H

#include <complex.h>

#include "frame.h"

struct oracle_station {
    double r_m, dr_m, chord_m, tc;
    const double complex *fx, *fphi; /* N/m per blade, harmonics k = 0..K */
};

struct oracle_rotor {
    int B, spin, K, n;
    double omega_radps, c0_mps, rho0_kgpm3, V_mps;
    vec3 xhat, axis, e1; /* flight direction, thrust axis, psi = 0 (unit, axis . e1 = 0) */
    const struct oracle_station *st;
    /* the chordwise loading at xi = distance from the leading edge / chord,
     * integrating to 1 over [0, 1]; NULL: uniform */
    double (*load_shape)(double xi);
};

/* The two-sided complex amplitudes C_m, m = 1..mmax, of the loading (CL)
 * and thickness (CV) pressure at an observer that moves with the hub at
 * offset S from it: p(t) = sum over m = -inf..inf of C_m e^(-i m B Omega t),
 * so that p_rms = sqrt(2) |C_m| (the kernel's convention).  nchord = 1 is
 * the compact blade, else that many chordwise points (at most 64); nt source
 * times per revolution.  Returns -1 if V >= c0, a source approaches the
 * observer at the speed of sound, nchord is out of range or memory runs
 * out. */
int oracle_harmonics(const struct oracle_rotor *r, int nchord, vec3 S, int nt, int mmax,
                     double complex *CL, double complex *CV);

/* The loading and thickness pressure of all blades at the fixed field point
 * x (still air) and time t, each source's emission time by Newton's method
 * on |x - y(tau)| = c (t - tau).  Returns -1 if Newton fails. */
int oracle_pressure(const struct oracle_rotor *r, int nchord, vec3 x, double t, double *pL,
                    double *pT);

/* The retarded potentials whose derivatives the pressure is:
 * phiL = sum F_i / (4 pi r |1 - M_r|) (F_i the force on the air), phiT =
 * sum V_i / (4 pi r |1 - M_r|), so that p_L = -div phiL and p_T = rho0
 * d^2 phiT / dt^2 at fixed x.  For the tests of the formulas. */
int oracle_potentials(const struct oracle_rotor *r, int nchord, vec3 x, double t, vec3 *phiL,
                      double *phiT);

#endif
