/* rows: rotor rows of a waypoint stream, each trimmed to the thrust asked
 * and solved with its harmonics, a batch of them in parallel (OpenMP; the
 * result does not depend on the threads). */
#ifndef BEMT_ROWS_H
#define BEMT_ROWS_H

#include "disk.h"

struct rotor_row {
    struct disk_flow f;     /* the row's air, speed, Omega and spin; its collective
                               (from the 0.75 R twist) once solved */
    double collective0_rad; /* the collective as it came */
    double T_req_N;         /* the thrust asked for */
    struct disk_loads L;    /* allocated by the caller: the loads */
    double mismatch;        /* thrust against T_req_N, before any trim */
    int failed;             /* 1: why says what failed */
    char why[320];
};

/* Solves rows[0..n) on the disk d: with trim, the collective is trimmed to
 * T_req_N on the steady part (K = 0; its last solve is the row's where no
 * harmonics are asked for), then the row is solved with its harmonics;
 * without, solved at its collective.  A failure (no trim, a trim that ends
 * off the thrust, out of memory) is kept in its row, for the caller to
 * report in the order of the rows.  meanwhile (if not NULL) runs on one of
 * the threads, which then joins the others (the caller's serial work, such
 * as writing the batch before; it must not touch rows); it has returned
 * when rows_solve does. */
void rows_solve(struct rotor_row *rows, int n, const struct disk *d, int trim,
                void (*meanwhile)(void *), void *ctx);

#endif
