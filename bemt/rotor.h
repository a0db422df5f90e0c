/* rotor: a rotor's aerodynamics in one air: the XFOIL jobs its blade's
 * airfoils need, their polars gathered per airfoil, extended and tabulated,
 * and the stations disk_solve takes (docs/physics.md §3.4-3.5). */
#ifndef BEMT_ROTOR_H
#define BEMT_ROTOR_H

#include "airtab.h"
#include "blade.h"
#include "disk.h"
#include "err.h"
#include "polar.h"
#include "xfoil.h"

/* One XFOIL job per airfoil of b and Reynolds number of a grid four a
 * decade, from 5e4 over what its stations see at Omega omega in air (rho,
 * mu, c_mps) up to 45 m/s of flight speed; Karman-Tsien at the Mach number
 * of the 0.75 R chord where it passes 0.3 (at most 0.7).  Shape k's jobs
 * are (*jobs)[first[k] .. first[k + 1]) (first: b->nshape + 1 entries); they
 * point into b.  Returns their number; free *jobs. */
int rotor_xfoil_jobs(const struct blade *b, double omega, double rho, double mu, double c_mps,
                     struct xfoil_job **jobs, int *first);

/* sets[k] (b->nshape of them, zeroed): the polars of shape k's jobs that
 * did not fail, named after the shape; the polars move from the jobs. */
void rotor_sets_from_jobs(const struct blade *b, struct xfoil_job *jobs, const int *first,
                          struct polar_set *sets);

/* For a shape without polars: the shape with polars whose station lies
 * nearest shape k's first station (the root's first on a tie), or -1. */
int rotor_nearest_shape(const struct blade *b, const struct polar_set *sets, int k);

/* The polars of every shape of b by XFOIL (xfoil_run with xo, from its
 * cache where it can), at the Reynolds numbers of rotor_xfoil_jobs.  A polar
 * XFOIL cannot compute is an error (each failure said first, "prog: why"),
 * unless allow_substitute: then its Re takes its neighbours' polars and a
 * shape without any those of the shape at the nearest station
 * (rotor_nearest_shape), with warnings.  Warns how many runs XFOIL made;
 * -v says the failures and the retries.  Returns b->nshape sets (free each
 * with polar_set_free, then the array), or NULL with e set. */
struct polar_set *rotor_polars_xfoil(const struct blade *b, const struct xfoil_opts *xo,
                                     int allow_substitute, double omega, double rho, double mu,
                                     double c_mps, struct err *e);

/* The polars, airfoil tables and stations of a blade. */
struct rotor_aero {
    int nshape;
    struct polar_set *sets;
    struct airtab tabs[BLADE_MAX_SHAPES];
    struct station stations[BLADE_MAX_STATIONS];
};

/* Takes sets (b->nshape of them, allocated): extends every polar for the
 * aspect ratio R_m / c(0.75 R) (polar_extend), tabulates them (airtab) and
 * makes b's stations.  Errors name the airfoil and Re. */
int rotor_aero_make(struct rotor_aero *ra, const struct blade *b, struct polar_set *sets,
                    double R_m, struct err *e);
void rotor_aero_free(struct rotor_aero *ra);

#endif
