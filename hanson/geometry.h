/* geometry: where an observer that moves with the vehicle hears a rotor
 * from, in Hanson's frame (docs/physics.md §4.1-4.2). */
#ifndef HANSON_GEOMETRY_H
#define HANSON_GEOMETRY_H

#include "frame.h"
#include "kernel.h"

struct flight_state {
    double pitch_rad, gamma_rad, V_mps, c0_mps;
};

/* The hub in the heading frame H from its body-frame position (x nose,
 * y right, z down). */
vec3 hub_in_heading(double pitch_rad, double hx, double hy, double hz);

/* The retarded ray from the hub to an observer at mic (H, relative to the
 * centre of gravity, moving with the vehicle): r_e, theta from the flight
 * direction, theta' from the thrust axis and the signed phi' about it
 * (from psi = 0, left, towards the blade's motion); *cos_alpha gets
 * Hanson's alpha (flight direction against the axis).  Returns -1 if the
 * observer sits on the hub or M >= 1. */
int observe(const struct flight_state *fs, vec3 hub, int spin, vec3 mic, struct hanson_observer *o,
            double *cos_alpha);

#endif
