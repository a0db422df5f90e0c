/* output: hanson's sphere/1 rows, from the amplitudes of a waypoint: one
 * source a rotor (--per-rotor, with its complex amplitude) or all rotors
 * added as energies (source all); the levels of the parts with --parts. */
#ifndef HANSON_OUTPUT_H
#define HANSON_OUTPUT_H

#include "err.h"
#include "loads.h"
#include "observers.h"
#include "rec.h"
#include "waypoint.h"

/* The sphere/1 columns hanson writes. */
enum {
    O_WP,
    O_T,
    O_X,
    O_Y,
    O_Z,
    O_HEAD,
    O_PITCH,
    O_GAMMA,
    O_V,
    O_RADIUS,
    O_SOURCE,
    O_M,
    O_F,
    O_LAT,
    O_LON,
    O_PRMS,
    O_SPL,
    O_PRE,  /* --per-rotor */
    O_PIM,  /* --per-rotor */
    O_SPLV, /* --parts */
    O_SPLL, /* --parts */
    NOUT
};

struct output {
    struct rec_writer *w;
    int per_rotor, parts;
    int col[NOUT]; /* the writer's column, -1 for one not written */
};

/* Declares the columns on w (sphere/1): those of the options; then the
 * stage adds its history and begins.  -1 with e set (a program error). */
int output_cols(struct output *o, struct rec_writer *w, int per_rotor, int parts, struct err *e);

/* Writes the rows of a waypoint: for each harmonic plan->m[mi] and
 * observer of ob, a row per rotor or one for all.  -1 with e set (a write
 * error). */
int output_waypoint(struct output *o, const struct waypoint *wp, const struct observers *ob,
                    const struct hanson_plan *plan, const struct hanson_amps *a, struct err *e);

#endif
