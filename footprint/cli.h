/* cli: footprint's option arguments (lists of levels, windows; sizes are lib/opt's). */
#ifndef FOOTPRINT_CLI_H
#define FOOTPRINT_CLI_H

/* "50,55,60": up to max finite numbers.  Returns the count, or -1. */
int cli_levels(const char *s, double *out, int max);

/* "X0:X1:Y0:Y1" with X0 < X1 and Y0 < Y1.  Returns 0 or -1. */
int cli_window(const char *s, double v[4]);

#endif
