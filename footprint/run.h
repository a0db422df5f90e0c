/* run: the metrics of one run per receiver, from a ground/1 stream (computed)
 * or a footprint/1 table (read), and the differences of two runs. */
#ifndef FOOTPRINT_RUN_H
#define FOOTPRINT_RUN_H

#include "err.h"
#include "ground.h"
#include "metric.h"
#include "rec.h"
#include "rxset.h"

struct run_opts {
    int met[MET_COUNT], nm; /* the metrics asked for, in order */
    int explicit_metrics;   /* given with --metric (a table must hold them) */
    struct ground_opts g;
    double period_s; /* LAeq period; 0: the flight's duration */
};

struct run {
    char *file;
    struct rec_reader *r; /* kept open: its history goes on into the output */
    struct rxset rx;
    int nm;
    int met[MET_COUNT];
    double *v[MET_COUNT];                /* per receiver */
    double *a[MET_COUNT], *b[MET_COUNT]; /* differences: the two runs' values */
    int diff;
    char what[512]; /* what the values are, for titles */
    int has_wp;     /* the levels are of one waypoint: */
    long long wp;
    double wp_t_s;
    int nwp; /* the waypoints of a ground/1 stream (0 for a table) */
    long long *wp_ids;
    double *wp_times;
};

/* Reads path into run (a ground/1 stream or a footprint/1 table).  Returns
 * 0, or -1 with e set. */
int run_read(const char *path, const struct run_opts *o, struct run *run, struct err *e);

/* D = B - A for the receivers of A also in B (by position), for the metrics
 * both hold; *only_a, *only_b count the receivers without a match.  Returns
 * 0, or -1 with e set (no receiver or no metric in common). */
int run_diff(const struct run *A, const struct run *B, struct run *D, long *only_a, long *only_b,
             struct err *e);

void run_free(struct run *run);

#endif
