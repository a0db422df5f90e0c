/* streams: bemt's streams: waypoints/1 in, its columns bound by name; loads/1
 * or totals/1 out, the waypoint's columns copied and bemt's added. */
#ifndef BEMT_STREAMS_H
#define BEMT_STREAMS_H

#include "blade.h"
#include "rec.h"
#include "rows.h"

/* The waypoints/1 columns bemt reads (units and types from the schema). */
enum {
    C_WP,
    C_T,
    C_V,
    C_ALPHA,
    C_RHO,
    C_C,
    C_ROTOR,
    C_BLADES,
    C_R,
    C_SPIN,
    C_OMEGA,
    C_CT,
    C_COLL,
    NCOL
};
/* The columns of loads/1 and of totals/1 that bemt adds (their count). */
enum { STREAMS_NLOAD = 16 };

/* The streams of a waypoints run, their columns bound. */
struct streams {
    struct rec_reader *r;
    struct rec_writer *w;
    int in[NCOL];
    int out[STREAMS_NLOAD]; /* the columns L_* or T_* (NTOTAL < NLOAD) */
};

/* Opens in (a path, "-" for standard input) as waypoints/1 and standard
 * output as totals/1 (totals) or loads/1, its history with command; an error
 * ends the program (exit 1). */
void streams_open(struct streams *io, int totals, int header_mode, const char *command,
                  const char *in);
/* A totals/1 row: the waypoint row's columns and the rotor's totals. */
void streams_write_totals(struct rec_writer *w, const int *oc, const struct rec_row *row,
                          const struct blade *b, const struct rotor_row *j, double R);
/* The loads/1 rows of a rotor: one per station and harmonic (k = 0 only if
 * steady), the section's means on k = 0. */
void streams_write_loads(struct rec_writer *w, const int *oc, const struct rec_row *row,
                         const struct blade *b, const struct rotor_row *j, int steady);

#endif
