/* Unit tests of bladetab: the one reader of blade/1 tables, for bemt's blade
 * and bemt-genblade: the rows as written, and each refusal with its line. */
#include "bladetab.h"
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char path[] = "/tmp/test_bladetab.XXXXXX";

/* Reads text as a blade table; its return, rows in *rows. */
static int read_text(const char *text, struct bladetab_row **rows, int *n, struct err *e)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return bladetab_read(path, rows, n, e);
}

int main(void)
{
    int fd = mkstemp(path);
    if (fd < 0) return 1;
    close(fd);
    struct bladetab_row *rows;
    int n;
    struct err e;
    CHECK(read_text("r_m,chord_m,twist_deg,tc,airfoil\n0.2,0.1,20,0.15,4415\n1.9,0.06,-10,0.12,"
                    "foil.dat\n",
                    &rows, &n, &e) == 0 &&
              n == 2 && rows[0].r_m == 0.2 && rows[1].chord_m == 0.06 && rows[1].twist_deg == -10 &&
              rows[0].tc == 0.15 && strcmp(rows[1].airfoil, "foil.dat") == 0 && rows[1].line == 3,
          "two rows as written, with their lines");
    free(rows);
    CHECK(read_text("r_m,chord_m,twist_deg,tc,airfoil\n0.5,0.1,20,0.15,4415\n0.4,0.1,0,0.15,4415\n",
                    &rows, &n, &e) < 0 &&
              strstr(e.msg, ":3: r_m 0.4: radii must increase") && !rows && n == 0,
          "radii that do not increase: the line named, nothing returned");
    CHECK(read_text("r_m,chord_m,twist_deg,tc,airfoil\n0.5,0.1,20,0.15,4415\n", &rows, &n, &e) <
                  0 &&
              strstr(e.msg, "1 rows: a blade needs at least 2"),
          "one row is not a blade");
    CHECK(read_text("r_m,chord_m,twist_deg,tc,airfoil\n0.5,0,20,0.15,4415\n1,0.1,0,0.15,4415\n",
                    &rows, &n, &e) < 0 &&
              strstr(e.msg, ":2: column 2 'chord_m': outside (0, 100]"),
          "the schema's ranges");
    char big[400];
    snprintf(big, sizeof big, "r_m,chord_m,twist_deg,tc,airfoil\n0.5,0.1,20,0.15,%0200d\n", 7);
    CHECK(read_text(big, &rows, &n, &e) < 0 &&
              strstr(e.msg, ":2: airfoil: a name of 200 characters"),
          "an airfoil name too long for the shape table");
    CHECK(read_text("r_m,chord_m,tc,airfoil\n0.5,0.1,0.15,4415\n", &rows, &n, &e) < 0 &&
              strstr(e.msg, "twist_deg"),
          "a missing column");
    unlink(path);
    return check_done();
}
