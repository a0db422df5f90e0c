/* recplot: `rec plot`, line plots of the columns of a record stream or table
 * on lib/plot (cairo), as PNG or SVG.  One panel per -y option, stacked with
 * a shared x axis; several columns in a panel and the groups of --by are
 * lines of their own, with a legend.  See rec(1). */
#ifndef VTOL_RECPLOT_H
#define VTOL_RECPLOT_H

#include "opt.h"

#define RECPLOT_MAX_PANELS 16

struct recplot_opts {
    const char *x;                     /* -x: the column along x */
    const char *y[RECPLOT_MAX_PANELS]; /* -y: a comma-separated list a panel */
    int npanels;
    const char *ylabel[RECPLOT_MAX_PANELS]; /* --ylabel: the first nylabels panels' titles */
    int nylabels;
    const char *by;       /* --by: split every line by this column's values, or NULL */
    const char *title;    /* --title, or NULL */
    const char *xlabel;   /* --xlabel, or NULL for the default */
    const char *out;      /* -o: the figure, *.png or *.svg */
    double width, height; /* --size; 0 for the default */
    int markers;          /* --markers */
};

/* Reads the stream `file` ("-" for the standard input) whole, then draws the
 * figure.  Usage errors (a size too small for the panels) exit 2 through st;
 * data errors exit 1 naming the file, the line and the column.  No figure
 * file is left behind on an error. */
void recplot_run(const struct recplot_opts *o, const char *file, const struct opt_state *st);

#endif
