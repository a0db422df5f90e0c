/* field: the sound field of one waypoint at every receiver, summed over all
 * beams of the launch set (docs/physics.md §5.3-5.4, 5.8).
 *
 * The beams are traced in parallel (OpenMP) in fixed blocks of launch
 * indices; each block collects its contributions in order, and the blocks are
 * added into the receivers in block order, so that the result does not depend
 * on the number of threads, bit for bit. */
#ifndef BEAMTRACE_FIELD_H
#define BEAMTRACE_FIELD_H

#include "beam.h"
#include "launch.h"

/* The source of one waypoint: the emission point, the flight, and one noise
 * sphere and frequency per channel. */
struct field_source {
    vec3 pos;              /* emission point (the centre of gravity), earth frame */
    double heading, gamma; /* rad */
    double V;              /* flight speed [m/s] */
    double Rs;             /* sphere radius [m] */
    int nch;
    const struct sphere_grid *const *grid; /* [nch] */
    const double *f_Hz;                    /* [nch] */
};

struct field_opts {
    double dtheta;   /* launch spacing [rad] */
    double launch_m; /* launch radius [m] (the sphere is scaled to it) */
    double step_m;   /* ray step [m]; 0: 40 in uniform air, 20 in a profile */
    int max_refl, incoherent;
    double floor_Pa;
    /* called after each round of blocks with the beams done so far */
    void (*progress)(void *ctx, long done, long total);
    void *progress_ctx;
};

struct field_stats {
    long beams;
    struct beam_stats b;
};

/* The work of a waypoint, estimated before it is traced (beamtrace's
 * --max-work): its beams, and the steps of one, from the mean straight
 * distance a beam runs before it leaves the region the beams are kept in
 * (the domain, or the receivers' box where it is unbounded, and the source;
 * beams over the ground go on after a reflection, so its height counts
 * twice), over the fan of launch directions. */
struct field_work {
    double beams;  /* the launch set's beams at o->dtheta */
    double path_m; /* the mean path of a beam [m] */
    double step_m; /* the ray step [m] */
    double steps;  /* beams x (1 + path_m / step_m): the ray steps */
};

/* The work of field_compute at receivers inside the box rxbox (x0 x1 y0 y1
 * z0 z1) for the same arguments. */
void field_estimate(const struct scene *sc, const struct profile *atm, const double rxbox[6],
                    const struct field_source *src, const struct field_opts *o,
                    struct field_work *w);

/* The field at the n receivers p (the scene may be NULL: free space):
 * out[i * nch + k] is the rms phasor of channel k at receiver i (coherent), or
 * its mean square in the real part (incoherent).  0, or -1 with e set. */
int field_compute(const struct scene *sc, const struct profile *atm, const vec3 *p, int n,
                  const struct field_source *src, const struct field_opts *o, double complex *out,
                  struct field_stats *st, struct err *e);

/* The receivers of out (field_compute's: n receivers, nch channels) that any
 * beam reached. */
int field_hits(const double complex *out, int n, int nch);

/* The channels of one harmonic: how the sources of a harmonic add at a
 * receiver (docs/physics.md §5.3). */
struct field_harmonic {
    int n;       /* its channels */
    int *ch;     /* their indices, in order */
    int phasors; /* they add as phasors (else as energies) */
};

/* The harmonics of nch channels of harmonics m[k], in the order of their
 * first channel, into *h (allocated; field_harmonics_free): their count.
 * Traced coherently, the channels of a harmonic add as phasors where every
 * channel after its first has a phase (has_phase[k]; a harmonic of one
 * channel is its own reference), else as energies. */
int field_harmonics(const long long *m, const int *has_phase, int nch, int incoherent,
                    struct field_harmonic **h);
void field_harmonics_free(struct field_harmonic *h, int nh);

/* The rms pressure of harmonic h at receiver i of out (nch channels a
 * receiver; incoherent: out holds mean squares): the modulus of the sum *P of
 * its phasors, or the root of the sum of its energies (*P then the sum of
 * out, meaningless). */
double field_sum(const double complex *out, int nch, int i, const struct field_harmonic *h,
                 int incoherent, double complex *P);

#endif
