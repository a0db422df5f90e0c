/* combine: sums and differences of noise spheres of the same grid. */
#ifndef SPHERE_COMBINE_H
#define SPHERE_COMBINE_H

#include "grid.h"

/* The sum of the n spheres in[0..n) of one harmonic into out (allocated here,
 * the metadata of in[0], source name): incoherent, p^2 = sum p_i^2 (the
 * A-weighted levels add as energies where every input has one); or coherent,
 * P = sum P_i of the rms phasors, p = |P| (every input must have a phase and
 * the same frequency).  All must have the same grid and radius.  Returns 0,
 * or -1 with e set naming the sphere that does not fit. */
int sum_spheres(struct sph *out, const struct sph *const *in, int n, int coherent, const char *name,
                struct err *e);

/* The difference of the levels v (spl_dB or spla_dBA) of a and b into out: a
 * copy of a with delta = L_a - L_b (nan where both are -inf).  Same grid and
 * radius.  Returns 0, or -1 with e set. */
int diff_spheres(struct sph *out, const struct sph *a, const struct sph *b, enum sph_value v,
                 struct err *e);

/* "grid 5 x 5 deg at radius 46.08 m" into buf. */
void grid_desc(const struct sph *s, char *buf, size_t size);

#endif
