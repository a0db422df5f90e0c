/* disk: one rotor's blade loads by BEMT at the stations of a blade, around
 * the disk in inclined flow, with azimuthal harmonics and a collective trim
 * (docs/physics.md §3.6-3.7). */
#ifndef BEMT_DISK_H
#define BEMT_DISK_H

#include "element.h"
#include "err.h"

struct station {
    double r_m, dr_m; /* strip midpoint and width */
    double chord_m, twist_rad, tc;
    airfoil_fn airfoil;
    const void *airfoil_ctx;
};

struct disk {
    int blades;
    double R_m, r_hub_m;
    int n; /* stations, root to tip */
    const struct station *st;
    int tip_loss, hub_loss;
};

struct disk_flow {
    double omega_radps, rho_kgpm3, mu_Pas, c_mps;
    double V_mps;          /* hub speed */
    double alpha_disk_rad; /* + when the air meets the underside (the rotor's thrust side
                              faces away from it) */
    int spin;              /* +1 counter-clockwise seen from above */
    double collective_rad; /* added to every station's twist */
    int npsi;              /* azimuths around the disk; 1 is used when the flow is
                              axisymmetric (hover, axial flight) or steady is set */
    int steady;            /* 1: the paper's uniform inflow, edgewise flow ignored */
    int K;                 /* harmonics k = 1..K (K < npsi / 2) */
};

struct disk_loads {
    int n, K, npsi; /* npsi actually used */
    /* per station s and harmonic k (index s * (K + 1) + k): F_k of the load per blade and
     * metre, F(psi) = sum_k F_k e^(-i k psi), F_k = mean_j F(psi_j) e^(+i k psi_j) */
    double *fx_re, *fx_im, *fphi_re, *fphi_im;
    /* per station, means over the azimuths */
    double *aoa_rad, *cl, *cd, *re, *mach;
    double thrust_N, torque_Nm, power_W;
    double *fx_psi; /* optional (NULL, or n * npsi): fx of station s at azimuth j,
                       index s * npsi + j */
    int reverse;    /* element evaluations in reverse flow (load set to zero) */
    int unsolved;   /* elements without a root (load set to zero) */
};

int disk_loads_alloc(struct disk_loads *L, int n, int K);
void disk_loads_free(struct disk_loads *L);

/* Solves every station at every azimuth: the annulus-mean induced velocity
 * and swirl by Glauert's momentum with the edgewise speed (Newton from the
 * inner station; else v bracketed and solved by Brent with the swirl
 * updated), the inflow skewed around the disk (Coleman).  Fails on a bad
 * input (Omega <= 0, nan, K too large for npsi). */
int disk_solve(const struct disk *d, const struct disk_flow *f, struct disk_loads *L,
               struct err *e);

/* Finds the collective (f->collective_rad is the start and the result)
 * that makes the azimuth-mean thrust equal thrust_N to 5e-10 of it (+1e-9
 * N), by safeguarded secant steps within +-25 deg of the start (typically 4
 * to 6 solves); L then holds the loads there.  Fails if no collective in
 * that range gives the thrust (beyond the rotor's capability, or stalled),
 * with the range of thrusts it found.  Thread-safe: no state outside its
 * arguments. */
int disk_trim(const struct disk *d, struct disk_flow *f, double thrust_N, struct disk_loads *L,
              struct err *e);

#endif
