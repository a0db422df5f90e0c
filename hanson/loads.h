/* loads: bemt's loads/1 rows gathered into waypoints of rotor blocks, each
 * row checked where it is read: every value finite and in its physical
 * range, and the constants of a waypoint and of a rotor the same on every
 * row that repeats them. */
#ifndef HANSON_LOADS_H
#define HANSON_LOADS_H

#include "err.h"
#include "rec.h"

#include <complex.h>

#define MAX_ROTORS 16
#define MAX_STATIONS 400
#define MAX_K 32

struct rotor_block {
    char name[64];
    long line; /* first row, for messages */
    int B, spin, n, K;
    double R, omega, hx, hy, hz;
    double r[MAX_STATIONS], dr[MAX_STATIONS], chord[MAX_STATIONS], tc[MAX_STATIONS];
    double complex fx[MAX_STATIONS][MAX_K + 1], fphi[MAX_STATIONS][MAX_K + 1];
    int have[MAX_STATIONS][MAX_K + 1];
};

struct waypoint {
    long long wp;
    long line; /* first row, for messages */
    double t, x, y, z, heading, pitch, gamma, V, rho, c;
    int nrot;
    struct rotor_block rot[MAX_ROTORS];
};

/* The loads/1 columns hanson reads, bound in h (loads_bind). */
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
    C_RHO,
    C_C,
    C_ROTOR,
    C_BLADES,
    C_R,
    C_HX,
    C_HY,
    C_HZ,
    C_SPIN,
    C_OMEGA,
    C_STATION,
    C_RS,
    C_DR,
    C_CHORD,
    C_TC,
    C_K,
    C_FXR,
    C_FXI,
    C_FPR,
    C_FPI,
    NCOL
};

/* Binds every column hanson reads (all required) into h[0..NCOL). */
int loads_bind(struct rec_reader *r, int *h, struct err *e);

/* Adds the reader's current row to w: a new waypoint when w->nrot is 0
 * (its columns taken from this row), a new rotor block at the rotor's first
 * row.  Errors name the file, the line and the column: a value outside its
 * range (loads.c, the tables), a waypoint or rotor constant that differs
 * from its first row (whose value and line the message gives), a station
 * out of order or repeated harmonic.  w is then not to be used. */
int loads_add_row(struct waypoint *w, const struct rec_reader *r, const int *h, struct err *e);

/* What every waypoint of a stream shares with its first: its rotors (by
 * name), and each rotor's number of stations and of load harmonics. */
struct loads_shape {
    long long wp;
    long line;
    int nrot;
    char name[MAX_ROTORS][64];
    int n[MAX_ROTORS], K[MAX_ROTORS];
};
void loads_shape_of(const struct waypoint *w, struct loads_shape *s);
/* 0 if w has the shape s (the first waypoint's); else -1 with e naming the
 * file, w's line and what differs: a waypoint that lacks a rotor, a station
 * or a harmonic is refused, not taken for whole. */
int loads_same_shape(const struct waypoint *w, const struct loads_shape *s, const char *file,
                     struct err *e);

#endif
