/* progress: what -v shows of long work on standard error.
 *
 * A stage says what it has done and what is left: on a terminal, a bar that
 * redraws itself in place (and is erased when the work is done); anywhere, the
 * lines the stage prints through err_info(), to which progress_left() adds an
 * estimate of the time left.  Nothing here writes to standard output. */
#ifndef VTOL_PROGRESS_H
#define VTOL_PROGRESS_H

#include <stddef.h>

struct progress {
    int bar;        /* draw the bar: verbose, and standard error is a terminal */
    double t0_s;    /* progress_clock() at progress_init() */
    double drawn_s; /* when the bar was last drawn */
};

/* Seconds on a monotonic clock. */
double progress_clock(void);

/* Starts the clock; the bar is on when err_is_verbose() and stderr is a tty. */
void progress_init(struct progress *p);

/* Draws "prog: LABEL [####    ] done/total UNIT" over the current line, at
 * most ten times a second, and erases it when done == total.  Does nothing
 * unless p->bar.  Not thread-safe: call it from one thread at a time. */
void progress_bar(struct progress *p, const char *label, long done, long total, const char *unit);

/* Writes into buf the time left after elapsed_s seconds for the fraction
 * done (0 < done <= 1) of the work, at the rate so far: "about 12 s left",
 * "about 3 min 10 s left", "done"; "time left unknown" when done is not in
 * (0, 1].  Returns buf. */
char *progress_left(double elapsed_s, double done, char *buf, size_t size);

/* The number of lines of an input that is a regular file (path, or "-" for
 * standard input when it is one), so that a stage reading it line by line
 * knows the share it has done; -1 for a pipe or a terminal, whose length is
 * not known in advance.  Reads with pread: the file offset does not move. */
long progress_input_lines(const char *path);

#endif
