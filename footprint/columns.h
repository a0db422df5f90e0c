/* columns: the columns footprint reads, bound by name with the unit and type
 * of the schema it reads the input as (ground/1, footprint/1, waypoints/1),
 * whatever the input declares: a plain CSV declares nothing, a track may be
 * a sphere/1 stream.  rec_bind_field looks them up in the reader's own
 * schema, which such inputs do not have. */
#ifndef FOOTPRINT_COLUMNS_H
#define FOOTPRINT_COLUMNS_H

#include "err.h"
#include "rec.h"

/* Binds names[0..n) into h[0..n) as rec_bind does (flags, -1 for an absent
 * optional column), each with its unit and type in schema `as`.  0, or -1
 * with e set; a name `as` does not have is an error of the program. */
int columns_bind(struct rec_reader *r, const char *as, const char *const *names, int n,
                 unsigned flags, int *h, struct err *e);

#endif
