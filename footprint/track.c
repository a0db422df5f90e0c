/* track: waypoint positions.  See track.h. */
#include "track.h"

#include "rec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int track_find(const struct track *t, long long wp)
{
    for (int i = 0; i < t->n; i++)
        if (t->wp[i] == wp) return i;
    return -1;
}

static void add(struct track *t, long long wp, const double v[4], long line)
{
    size_t n = (size_t)t->n + 1;
    t->wp = err_xrealloc(t->wp, n * sizeof *t->wp);
    t->t = err_xrealloc(t->t, n * sizeof *t->t);
    t->x = err_xrealloc(t->x, n * sizeof *t->x);
    t->y = err_xrealloc(t->y, n * sizeof *t->y);
    t->z = err_xrealloc(t->z, n * sizeof *t->z);
    t->line = err_xrealloc(t->line, n * sizeof *t->line);
    t->wp[t->n] = wp;
    t->t[t->n] = v[0], t->x[t->n] = v[1], t->y[t->n] = v[2], t->z[t->n] = v[3];
    t->line[t->n++] = line;
}

int track_load(const char *path, struct track *t, struct err *e)
{
    memset(t, 0, sizeof *t);
    struct rec_reader *r = rec_open_path(path, NULL, REC_CHECK_DECLARED, e);
    if (!r) return -1;
    size_t fl = strlen(rec_filename(r)) + 1;
    t->file = memcpy(err_xrealloc(NULL, fl), rec_filename(r), fl);
    static const char *const names[5] = {"wp", "t_s", "x_m", "y_m", "z_m"};
    int h[5], st = 0, last = -1;
    int rc = rec_bind_as(r, "waypoints/1", names, 5, REC_REQUIRED, h, e);
    while (!rc && (st = rec_next(r, e)) > 0) {
        long long wp = rec_int(r, h[0]);
        double v[4];
        for (int k = 0; k < 4; k++)
            v[k] = rec_num(r, h[k + 1]);
        if (last >= 0 && t->wp[last] == wp) continue;
        int i = track_find(t, wp);
        if (i >= 0) {
            if (t->t[i] != v[0] || t->x[i] != v[1] || t->y[i] != v[2] || t->z[i] != v[3])
                rc = err_set(e,
                             "%s:%ld: waypoint %lld is at another time or place than on line "
                             "%ld",
                             t->file, rec_line(r), wp, t->line[i]);
            last = i;
            continue;
        }
        if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2]) || !isfinite(v[3]))
            rc = err_set(e, "%s:%ld: waypoint %lld: t_s and the position must be finite", t->file,
                         rec_line(r), wp);
        add(t, wp, v, rec_line(r));
        last = t->n - 1;
    }
    if (!rc && st < 0) rc = -1;
    if (!rc && t->n == 0) rc = err_set(e, "%s: no waypoints in the track", t->file);
    rec_close(r);
    /* in time order, for the line (insertion: tracks are short and mostly sorted) */
    for (int i = 1; !rc && i < t->n; i++)
        for (int j = i; j > 0 && t->t[j] < t->t[j - 1]; j--) {
            long long w = t->wp[j];
            t->wp[j] = t->wp[j - 1], t->wp[j - 1] = w;
            long l = t->line[j];
            t->line[j] = t->line[j - 1], t->line[j - 1] = l;
            double *col[4] = {t->t, t->x, t->y, t->z};
            for (int k = 0; k < 4; k++) {
                double v = col[k][j];
                col[k][j] = col[k][j - 1], col[k][j - 1] = v;
            }
        }
    if (rc) track_free(t);
    return rc;
}

void track_free(struct track *t)
{
    free(t->file);
    free(t->wp);
    free(t->t);
    free(t->x);
    free(t->y);
    free(t->z);
    free(t->line);
    memset(t, 0, sizeof *t);
}
