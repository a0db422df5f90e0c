/* loads: bemt's loads/1 rows gathered into waypoints of rotor blocks, each
 * row checked where it is read: every value finite and in its physical
 * range, and the constants of a waypoint and of a rotor the same on every
 * row that repeats them; each waypoint has the rotors, stations and load
 * harmonics of the first. */
#ifndef HANSON_LOADS_H
#define HANSON_LOADS_H

#include "err.h"
#include "rec.h"

#include <complex.h>

/* Limits of a waypoint (the arrays grow as its rows come, up to them). */
#define MAX_ROTORS 16
#define MAX_STATIONS 400
#define MAX_K 32

/* One rotor at one waypoint: its constants and its stations.  Station s's
 * load harmonics k = 0..K are fx[s * LOADS_NK + k] (likewise fphi, have). */
#define LOADS_NK (MAX_K + 1)
struct rotor_block {
    char name[64];
    long line; /* first row, for messages */
    int B, spin, n, K;
    double R, omega, hx, hy, hz;
    double *r, *dr, *chord, *tc;
    double complex *fx, *fphi;
    unsigned char *have; /* the rows read */
    int cap;             /* stations allocated */
};

struct waypoint {
    const char *file; /* the stream, for messages */
    long long wp;
    long line; /* first row, for messages */
    double t, x, y, z, heading, pitch, gamma, V, rho, c;
    int nrot, cap;
    struct rotor_block *rot;
};

struct loads_reader;

/* Binds every column hanson reads (all required) of r, a loads/1 stream
 * that stays the caller's; NULL with e set (a missing column, a wrong unit
 * or type). */
struct loads_reader *loads_open(struct rec_reader *r, struct err *e);

/* Reads the next waypoint whole: 1 with *w set (valid until the next call),
 * 0 at the end of the stream, -1 with e set.  Errors name the file, the line
 * and the column: a bad record or a value outside its range (lib/rec, the
 * schema), a waypoint or rotor constant that differs from its first row
 * (whose value and line the message gives), a station out of order or a
 * repeated harmonic, more than MAX_ROTORS rotors, a tip Mach number of 1
 * or more; and a waypoint that lacks a rotor, a station or a harmonic the
 * first waypoint has (refused, not taken for whole).  The rows of the next
 * waypoint are not looked at before this one is returned: its errors come
 * after this one's output. */
int loads_next(struct loads_reader *ld, const struct waypoint **w, struct err *e);

/* After loads_next returned 1: the line of the next waypoint's first row,
 * or 0 if the waypoint was the last. */
long loads_next_line(const struct loads_reader *ld);

void loads_close(struct loads_reader *ld);

#endif
