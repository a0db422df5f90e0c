/* beam: one geometric Gaussian beam from its launch to its end, and its
 * contributions to the receivers it passes (docs/physics.md §5.3, 5.5-5.7).
 *
 * The central ray and its two tube vectors are traced with fixed steps; the
 * chord of each step is tested against the scene, a step that meets a
 * surface is cut there, and the beam is reflected specularly (up to
 * max_refl times) with the material's plane-wave reflection coefficient at
 * each channel's frequency.  A receiver is evaluated where it lies in the
 * beam's transverse plane (the plane of the tube vectors through the central
 * ray): the Gaussian window W = exp(-(a^2 + b^2)/2) of its tube coordinates
 * (a, b), the tube amplitude from the wave-action invariant, the travel time
 * with the wavefront-curvature term, the KMAH phase, the reflections and
 * the ISO 9613-1 absorption.  Receivers lying on or near a surface also see
 * the beam's straight continuation past each hit and the reflected beam's
 * straight backward continuation (image beams, docs/physics.md §5.7). */
#ifndef BEAMTRACE_BEAM_H
#define BEAMTRACE_BEAM_H

#include "profile.h"
#include "ray.h"
#include "rxindex.h"
#include "scene.h"

#include <complex.h>

#define BEAM_MAX_CH 256

/* What every beam of a waypoint shares (read only while tracing). */
struct beam_env {
    const struct scene *scene;
    const struct profile *atm;
    int nch;                      /* channels: harmonic x source */
    const double *omega;          /* [nch] angular frequency traced [rad/s] */
    const struct absorption *abs; /* [nch] */
    const struct rxindex *ix;     /* the receivers */
    double domain[6];             /* beams leave this box */
    double roi[6];                /* beams outside it moving away end */
    double max_path_m;            /* and beams longer than this */
    int max_refl, incoherent;
    double step_m;   /* ray step (arc length) */
    double floor_Pa; /* beams whose every channel is weaker end */
};

/* A beam's start: the launch ray (tube vectors scaled by the launch spacing)
 * and its rms phasor per channel at the launch point. */
struct beam_start {
    struct ray r;
    const double complex *a0;
};

/* Contributions of beams to receivers, in the order they were found: each
 * entry a receiver index and nch values (phasors, or energies p^2 in the real
 * part when incoherent). */
struct contrib {
    int n, cap, nch;
    int *rx;
    double complex *v;
};

struct beam_stats {
    long steps, reflections, evaluations, escapes;
};

void contrib_init(struct contrib *c, int nch);
void contrib_free(struct contrib *c);

/* Traces one beam, appending its contributions to out (out is not cleared). */
void beam_trace(const struct beam_env *env, const struct beam_start *b, struct contrib *out,
                struct beam_stats *st);

#endif
