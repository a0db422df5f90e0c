/* ground: a ground/1 stream read into the energies of every receiver at
 * every waypoint, harmonics summed (docs/physics.md §6).
 *
 * Rows may come in any order.  Each (waypoint, harmonic, receiver) must
 * appear once; every waypoint must hold the same harmonics and every
 * receiver a level at each of them.  The A-weighting of a row is taken at
 * its received frequency f_rx_Hz where the stream gives one (and it is not
 * nan), else at the source frequency f_Hz. */
#ifndef FOOTPRINT_GROUND_H
#define FOOTPRINT_GROUND_H

#include "err.h"
#include "rec.h"
#include "rxset.h"

#include <stdint.h>

#define GROUND_MAX_H 64 /* distinct harmonics at a waypoint */

struct ground_opts {
    const long long *harmonics; /* -H: only these harmonics (NULL: all) */
    int nharmonics;
    int one_wp; /* 1: only waypoint wp */
    long long wp;
    unsigned surfaces; /* bit (1 << enum surface) for the surfaces kept */
    int allow_nan;     /* nan levels give nan energies instead of an error */
};

struct ground_wp {
    long long id;
    double t_s;
    long line; /* first row */
    int nh;
    long long m[GROUND_MAX_H];
    double f_Hz[GROUND_MAX_H], a_dB[GROUND_MAX_H];
    long m_line[GROUND_MAX_H];
    double *E, *EA; /* per receiver: unweighted and A-weighted energy */
    uint64_t *seen; /* per receiver: bit h set when harmonic h has a row */
};

struct ground {
    char *file;
    struct rxset rx;
    int nwp;
    struct ground_wp *wp; /* increasing t_s after ground_finish */
    int acap;             /* length of the per-receiver arrays */
    long rows;            /* rows in the stream */
    long wp_rows;         /* rows of the waypoint asked for (--wp), or all rows */
    long nan_rows, nan_line;
    long long id_lo, id_hi; /* waypoint ids seen (all rows) */
};

/* Reads every row of r (a ground/1 stream) into g (zeroed by the caller).
 * Returns 0, or -1 with e set ("file:line: ..."). */
int ground_read(struct rec_reader *r, const struct ground_opts *o, struct ground *g, struct err *e);

/* Checks that the stream was whole (see above), sorts the waypoints by time
 * and checks their times differ.  Returns 0, or -1 with e set. */
int ground_finish(struct ground *g, const struct ground_opts *o, struct err *e);

/* "1-3,5": the harmonics of waypoint w, for titles and messages. */
void ground_harmonics_text(const struct ground_wp *w, char *buf, size_t size);

void ground_free(struct ground *g);

#endif
