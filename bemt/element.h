/* element: the blade element momentum residual of one annulus element, in
 * the single-unknown form of Ning (2014) and CCBlade.jl, propeller
 * convention (docs/physics.md §3.6), bracketed and solved by Brent's method. */
#ifndef BEMT_ELEMENT_H
#define BEMT_ELEMENT_H

/* Section aerodynamics: cl, cd at angle of attack alpha [rad], Reynolds
 * number re and Mach number mach. */
typedef void (*airfoil_fn)(const void *ctx, double alpha_rad, double re, double mach, double *cl,
                           double *cd);

struct element {
    double r_m, chord_m, pitch_rad; /* pitch: twist plus collective */
    double r_hub_m, r_tip_m;
    int blades;
    int tip_loss, hub_loss; /* Prandtl factors on (1) or off (0) */
    airfoil_fn airfoil;
    const void *airfoil_ctx;
};

struct flow {
    double Vx_mps; /* axial free stream entering the disk from the thrust side (air moving
                      along -a: + in climb, - when the air comes from below) */
    double Vy_mps; /* tangential speed of the air relative to the blade (Omega r in hover) */
    double rho_kgpm3, mu_Pas, c_mps;
};

struct element_result {
    double phi_rad, alpha_rad; /* inflow angle, angle of attack */
    double W_mps, a, ap;       /* relative speed, axial and tangential induction */
    double cl, cd, re, mach, F;
    double fx_Npm, fphi_Npm; /* per blade and metre of span: along the thrust axis
                                (+ thrust), in plane opposing rotation (+ drag) */
    int found;               /* 0: no root in any quadrant (zero load) */
};

/* Solves one element.  Hover (|Vx| < 1e-4 Vy) uses its own residual, which
 * keeps the swirl.  Vy must be > 0 (reverse flow is the caller's). */
void element_solve(const struct element *el, const struct flow *fl, struct element_result *out);

/* The residual R(phi) itself, for tests. */
double element_residual(const struct element *el, const struct flow *fl, double phi,
                        struct element_result *out);

#endif
