/* summary: statistics of one metric over a map and named regions (the
 * fpsummary/1 stream, see schemas/fpsummary-1.schema).
 *
 * The receivers taken are those drawn on the map (area > 0), each weighted
 * by the plan area of its cells; a region holds the receivers whose
 * position lies in its box (edges included).  Receivers whose value is nan
 * (no data) count in `receivers` and `area` only. */
#ifndef FOOTPRINT_SUMMARY_H
#define FOOTPRINT_SUMMARY_H

#include "err.h"
#include "rec.h"

#define SUMMARY_MAX_LEVELS 64

struct region {
    char name[48];
    double x0, x1, y0, y1;
};

/* Parses NAME:X0:X1:Y0:Y1 (a name of letters, digits, '_', '-' and '.',
 * not "all"; X0 < X1, Y0 < Y1).  Returns 0, or -1 with e set. */
int region_parse(const char *s, struct region *r, struct err *e);

struct summary_in {
    int n;
    const double *x, *y, *z, *area;
    const double *v;          /* the metric, or the difference B - A */
    const double *a, *b;      /* differences: the levels of A and B; NULL otherwise */
    const double *thresholds; /* area_ge levels */
    int nthresholds;
};

struct region_stats {
    int receivers;
    double area;
    double max, min;    /* nan if no value */
    int imax, imin;     /* receivers, or -1 */
    double energy_mean; /* levels: 10 lg of the area-weighted mean of 10^(v/10) */
    double mean;        /* differences: the area-weighted mean of the finite v */
    double energy_mean_a, energy_mean_b;
    double area_ge[SUMMARY_MAX_LEVELS];
};

/* The statistics of the region r (NULL: the whole map). */
void summary_region(const struct summary_in *in, const struct region *r, struct region_stats *s);

/* Writes the fpsummary/1 rows of the whole map, then of each region, for the
 * metric named column, to w (begun).  Returns 0, or -1 with e set. */
int summary_write(struct rec_writer *w, const struct summary_in *in, const struct region *reg,
                  int nreg, const char *column, struct err *e);

/* Declares the fpsummary/1 columns of w.  Returns 0, or -1 with e set. */
int summary_columns(struct rec_writer *w, struct err *e);

#endif
