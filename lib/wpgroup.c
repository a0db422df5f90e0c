/* wpgroup: a waypoint's rows, from its first to the row of the next one. */
#include "wpgroup.h"

#include "num.h"

#include <stdio.h>
#include <stdlib.h>

enum { READING, PENDING, DONE }; /* PENDING: the current row begins the next waypoint */

int wpgroup_bind(struct wpgroup *g, struct rec_reader *r, const char *const *cols, int n,
                 const char *why, struct err *e)
{
    *g = (struct wpgroup){.r = r, .cols = cols, .why = why, .n = n, .state = READING};
    if (n < 0 || n > WPGROUP_MAX_COLS)
        return err_set(e, "%s: %d waypoint columns, at most %d", rec_filename(r), n,
                       WPGROUP_MAX_COLS);
    if (rec_bind_field(r, "wp", REC_REQUIRED, &g->h_wp, e)) return -1;
    return rec_bind_fields(r, cols, n, REC_REQUIRED, g->h, e);
}

/* The waypoint of the current row has not come before: a waypoint's rows
 * come together (vtolnoise-records(5)).  The waypoints begun so far are
 * kept with their first lines; an index above all of them (the usual
 * order) is new at once. */
static int check_new(struct wpgroup *g, struct err *e)
{
    long long id = rec_int(g->r, g->h_wp);
    if (g->nwp && id <= g->wp_max)
        for (long i = 0; i < g->nwp; i++)
            if (g->seen[i].wp == id)
                return err_set(e,
                               "%s:%ld: waypoint %lld again, after waypoint %lld: the rows of "
                               "a waypoint come together (its first rows at line %ld)",
                               rec_filename(g->r), rec_line(g->r), id, g->wp, g->seen[i].line);
    if (g->nwp == g->cap) {
        g->cap = g->cap ? 2 * g->cap : 64;
        g->seen = err_xrealloc(g->seen, sizeof *g->seen * (size_t)g->cap);
    }
    g->seen[g->nwp].wp = id, g->seen[g->nwp].line = rec_line(g->r);
    if (!g->nwp || id > g->wp_max) g->wp_max = id;
    return 0;
}

static int begin(struct wpgroup *g)
{
    g->wp = rec_int(g->r, g->h_wp);
    g->line = rec_line(g->r);
    for (int k = 0; k < g->n; k++)
        g->v[k] = rec_num(g->r, g->h[k]);
    g->nwp++;
    g->next_line = 0;
    return WPGROUP_BEGIN;
}

/* A later row of the waypoint: its columns as on the first row. */
static int same(const struct wpgroup *g, struct err *e)
{
    for (int k = 0; k < g->n; k++) {
        double v = rec_num(g->r, g->h[k]);
        if (v == g->v[k]) continue;
        char here[NUM_BUFSIZE], first[NUM_BUFSIZE];
        num_format_double(v, here);
        num_format_double(g->v[k], first);
        return err_set(e,
                       "%s:%ld: waypoint %lld: column %s = %s here, %s on the first row of the "
                       "waypoint (line %ld)%s%s",
                       rec_filename(g->r), rec_line(g->r), g->wp, g->cols[k], here, first, g->line,
                       g->why ? ": " : "", g->why ? g->why : "");
    }
    return WPGROUP_ROW;
}

int wpgroup_next(struct wpgroup *g, struct err *e)
{
    if (g->state == DONE) return 0;
    if (g->state == PENDING) {
        g->state = READING;
        return check_new(g, e) ? -1 : begin(g);
    }
    int st = rec_next(g->r, e);
    if (st < 0) return -1;
    if (st == 0) {
        g->state = DONE;
        g->next_line = 0;
        return g->nwp ? WPGROUP_END : 0;
    }
    if (!g->nwp) return check_new(g, e) ? -1 : begin(g);
    if (rec_int(g->r, g->h_wp) != g->wp) {
        g->state = PENDING;
        g->next_line = rec_line(g->r);
        return WPGROUP_END;
    }
    return same(g, e);
}

void wpgroup_free(struct wpgroup *g)
{
    free(g->seen);
    g->seen = NULL;
    g->cap = 0;
}
