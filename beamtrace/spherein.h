/* spherein: beamtrace's input, a sphere/1 stream's rows gathered by
 * waypoint and by source and harmonic (a channel), each channel's rows made
 * its sphere.  A bad row ends the program (exit 1) with the file and line. */
#ifndef BEAMTRACE_SPHEREIN_H
#define BEAMTRACE_SPHEREIN_H

#include "launch.h"
#include "rec.h"

#include <complex.h>

/* The sphere/1 columns beamtrace reads, in the order of spherein_names. */
enum {
    C_WP,
    C_T,
    C_X,
    C_Y,
    C_Z,
    C_HEAD,
    C_PITCH,
    C_GAMMA,
    C_V,
    C_RAD,
    C_SRC,
    C_M,
    C_F,
    C_LAT,
    C_LON,
    C_PRMS,
    C_PRE,
    C_PIM,
    NCOL
};
/* Their names (units and types from the schema); the phasor is optional. */
extern const char *const spherein_names[NCOL];

/* The rows of one source and harmonic at the current waypoint. */
struct chan {
    char source[64];
    long long m;
    double f_Hz, Rs;
    int has_phase;
    long line;
    int n, cap;
    double *lat, *lon;
    double complex *p;
    struct sphere_grid g;
};

/* The columns that say where the source is and how it flies: one value a
 * waypoint, on every row of it (lib/wpgroup checks them), spherein_names[C_T..C_V]. */
enum { NSRC = C_V - C_T + 1 };

struct waypoint {
    const char *file; /* the stream's name, for messages */
    long long wp;
    long line;
    double t, x, y, z, heading, pitch, gamma, V;
    int nch, cap;
    struct chan *ch;
};

/* Adds the reader's current row (columns h, by spherein_names) to w. */
void spherein_add_row(struct waypoint *w, struct rec_reader *r, const int *h);
/* Channel c's rows as its sphere c->g, or a data error naming its first row. */
void spherein_grid(const struct waypoint *w, struct chan *c);
/* Frees w's channels' rows and spheres; w holds no channel after. */
void spherein_clear(struct waypoint *w);

#endif
