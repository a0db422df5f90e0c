/* bladetab: a blade/1 table.  See bladetab.h. */
#include "bladetab.h"

#include "rec.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { B_R, B_CHORD, B_TWIST, B_TC, B_AIRFOIL, NB };
static const char *const names[NB] = {[B_R] = "r_m",
                                      [B_CHORD] = "chord_m",
                                      [B_TWIST] = "twist_deg",
                                      [B_TC] = "tc",
                                      [B_AIRFOIL] = "airfoil"};

/* The reader's current row into w (after row n - 1 of rows). */
static int read_row(const struct rec_reader *r, const int *h, const struct bladetab_row *rows,
                    int n, struct bladetab_row *w, struct err *e)
{
    const char *file = rec_filename(r), *foil = rec_str(r, h[B_AIRFOIL]);
    w->line = rec_line(r);
    if (n == BLADETAB_MAX_ROWS)
        return err_set(e, "%s:%ld: more than %d rows", file, w->line, BLADETAB_MAX_ROWS);
    w->r_m = rec_num(r, h[B_R]), w->chord_m = rec_num(r, h[B_CHORD]);
    w->twist_deg = rec_num(r, h[B_TWIST]), w->tc = rec_num(r, h[B_TC]);
    if (strlen(foil) >= sizeof w->airfoil)
        return err_set(e, "%s:%ld: airfoil: a name of %zu characters, %zu at most", file, w->line,
                       strlen(foil), sizeof w->airfoil - 1);
    memcpy(w->airfoil, foil, strlen(foil) + 1);
    if (n > 0 && !(w->r_m > rows[n - 1].r_m))
        return err_set(e, "%s:%ld: r_m %g: radii must increase from root to tip", file, w->line,
                       w->r_m);
    return 0;
}

int bladetab_read(const char *path, struct bladetab_row **rows, int *n, struct err *e)
{
    *rows = NULL, *n = 0;
    struct rec_reader *r = rec_open_path(path, "blade/1", 0, e);
    if (!r) return -1;
    int h[NB], cap = 0;
    int st = rec_bind_fields(r, names, NB, REC_REQUIRED, h, e);
    while (st == 0 && (st = rec_next(r, e)) > 0) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 16;
            *rows = err_xrealloc(*rows, (size_t)cap * sizeof **rows);
        }
        st = read_row(r, h, *rows, *n, &(*rows)[*n], e);
        if (st == 0) (*n)++;
    }
    rec_close(r);
    if (st == 0 && *n < 2) st = err_set(e, "%s: %d rows: a blade needs at least 2", path, *n);
    if (st) {
        free(*rows);
        *rows = NULL, *n = 0;
        return -1;
    }
    return 0;
}
