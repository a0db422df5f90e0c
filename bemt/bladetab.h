/* bladetab: a blade/1 table (the stations of a blade from root to tip: r_m,
 * chord_m, twist_deg, tc, airfoil), the one reader of it for bemt's blade
 * and bemt-genblade. */
#ifndef BEMT_BLADETAB_H
#define BEMT_BLADETAB_H

#include "err.h"

#define BLADETAB_MAX_ROWS 1000

struct bladetab_row {
    double r_m, chord_m, twist_deg, tc;
    char airfoil[128];
    long line; /* of the table */
};

/* Reads the table at path into *rows (n of them, malloc'd; free it): the
 * schema's columns and ranges, radii that increase from root to tip, 2 to
 * BLADETAB_MAX_ROWS rows, an airfoil name that fits.  0, or -1 with e set
 * (the file and line named) and *rows NULL. */
int bladetab_read(const char *path, struct bladetab_row **rows, int *n, struct err *e);

#endif
