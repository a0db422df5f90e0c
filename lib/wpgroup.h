/* wpgroup: the rows of a record stream grouped into waypoints.
 *
 * Streams that carry the waypoint block (loads/1, sphere/1) give each row
 * the index wp of its waypoint and the waypoint's own columns (time,
 * position, attitude, speed), repeated on every row of it; the rows of one
 * waypoint come together.  A wpgroup reads such a stream row by row, says
 * where each waypoint begins and ends, and checks that every row of a
 * waypoint repeats the waypoint columns of its first row exactly: a value
 * that differs is an error naming the file, the line, the column, both
 * values and the line of the waypoint's first row,
 *
 *   FILE:LINE: waypoint WP: column NAME = HERE here, FIRST on the first row
 *   of the waypoint (line L)[: WHY]
 *
 * A waypoint ends where a row has another wp (or at the end of the
 * stream); that row begins the next waypoint, which must not have come
 * before (the rows of a waypoint come together; the indices may increase or
 * not):
 *
 *   FILE:LINE: waypoint WP again, after waypoint PREV: the rows of a
 *   waypoint come together (its first rows at line L)
 *
 * Use (a stage binds the waypoint columns here, then its others):
 *
 *     static const char *const cols[] = {"t_s", "x_m", "y_m", "z_m"};
 *     struct wpgroup g;
 *     if (wpgroup_bind(&g, r, cols, 4, NULL, &e)) ...error...
 *     ...rec_bind_field the other columns...
 *     int st;
 *     while ((st = wpgroup_next(&g, &e)) > 0) {
 *         if (st == WPGROUP_END) {         the waypoint g.wp is complete:
 *             ...compute and write it...   g.wp, g.line, g.v still its own
 *             continue;
 *         }
 *         if (st == WPGROUP_BEGIN)         a new waypoint g.wp, its columns
 *             ...start it from g.v...      g.v[k] (cols[k]) from this row
 *         ...the reader's current row is a row of g.wp: read the rest...
 *     }
 *     if (st < 0) ...error e (a bad record, a waypoint column that differs,
 *                     a waypoint that comes again)...
 *     if (g.nwp == 0) ...the stream has no rows...
 *     wpgroup_free(&g);
 *
 * At WPGROUP_END the reader's current row is already the next waypoint's
 * first row (read and checked field by field by lib/rec, not yet by the
 * stage): the stage finishes the complete waypoint before it looks at that
 * row, whose own errors therefore come after the previous waypoint's
 * output, and the next call returns WPGROUP_BEGIN for it. */
#ifndef VTOL_WPGROUP_H
#define VTOL_WPGROUP_H

#include "err.h"
#include "rec.h"

enum { WPGROUP_MAX_COLS = 16 };

/* wpgroup_next: what the current row is */
enum { WPGROUP_BEGIN = 1, WPGROUP_ROW, WPGROUP_END };

struct wpgroup {
    /* the current waypoint (at WPGROUP_END: the one that is complete) */
    long long wp;               /* its index, column wp */
    long line;                  /* the line of its first row */
    double v[WPGROUP_MAX_COLS]; /* its waypoint columns, cols[k], from its first row */
    long nwp;                   /* waypoints begun so far */
    long next_line;             /* at WPGROUP_END: the next waypoint's first line, 0 at the end */
    /* private */
    struct rec_reader *r;
    const char *const *cols;
    const char *why;
    int n, h_wp, h[WPGROUP_MAX_COLS], state;
    struct {
        long long wp;
        long line;
    } * seen; /* the waypoints begun, in order */
    long cap;
    long long wp_max;
};

/* Binds column wp (int64) and the float64 waypoint columns cols[0..n) of
 * r's schema (rec_bind_field, all required, in that order: wp first) and
 * starts before the first row (wpgroup_free it after the stream, also
 * after an error).  why, if not NULL, is added to the message
 * of a column that differs.  cols (n <= WPGROUP_MAX_COLS) and why must
 * outlive g.  Returns 0, or -1 with e set (a missing column, a column the
 * schema lacks). */
int wpgroup_bind(struct wpgroup *g, struct rec_reader *r, const char *const *cols, int n,
                 const char *why, struct err *e);

/* Reads on (rec_next): WPGROUP_BEGIN for the first row of a waypoint,
 * WPGROUP_ROW for a later row of it (its waypoint columns checked),
 * WPGROUP_END once a waypoint is complete (before the next one's
 * WPGROUP_BEGIN, and once at the end of the stream if it had rows), 0 at the
 * end (and on every call after it), or -1 with e set (a bad record, a
 * waypoint column that differs, a waypoint that comes again: g is then only
 * to be freed). */
int wpgroup_next(struct wpgroup *g, struct err *e);

/* Frees what g keeps of the waypoints (not the reader). */
void wpgroup_free(struct wpgroup *g);

#endif
