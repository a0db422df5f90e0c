/* ground: ground/1 into waypoint energies.  See ground.h. */
#include "ground.h"

#include "rec.h"
#include "weight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { C_WP, C_T, C_M, C_F, C_X, C_Y, C_Z, C_SURF, C_SPL, C_FRX, NCOL };
static const char *const names[NCOL] = {"wp",   "t_s",  "m",       "f_Hz",   "rx_m",
                                        "ry_m", "rz_m", "surface", "spl_dB", "f_rx_Hz"};

struct reading {
    struct rec_reader *r;
    const char *file;
    int h[NCOL];
    int colno[NCOL]; /* 1-based column numbers, for messages */
};

/* Makes every waypoint's per-receiver arrays hold g->rx.cap receivers. */
static void grow_arrays(struct ground *g, struct ground_wp *w, int from)
{
    size_t n = (size_t)g->acap, k = (size_t)from;
    if (!w->E) { /* calloc: fresh zero pages, no memset of a waypoint's arrays */
        w->E = calloc(n, sizeof *w->E);
        w->EA = calloc(n, sizeof *w->EA);
        w->seen = calloc(n, sizeof *w->seen);
        if (!w->E || !w->EA || !w->seen) err_die(EXIT_DATA, "out of memory");
        return;
    }
    w->E = err_xrealloc(w->E, n * sizeof *w->E);
    w->EA = err_xrealloc(w->EA, n * sizeof *w->EA);
    w->seen = err_xrealloc(w->seen, n * sizeof *w->seen);
    memset(w->E + k, 0, (n - k) * sizeof *w->E);
    memset(w->EA + k, 0, (n - k) * sizeof *w->EA);
    memset(w->seen + k, 0, (n - k) * sizeof *w->seen);
}

static int waypoint_slot(struct ground *g, const struct reading *rd, long long id, double t,
                         struct err *e)
{
    long line = rec_line(rd->r);
    for (int i = 0; i < g->nwp; i++) {
        if (g->wp[i].id != id) continue;
        if (g->wp[i].t_s != t)
            return err_set(e,
                           "%s:%ld: column %d 't_s': waypoint %lld is at t = %.17g s here but "
                           "at %.17g s on line %ld",
                           rd->file, line, rd->colno[C_T], id, t, g->wp[i].t_s, g->wp[i].line);
        return i;
    }
    if (!isfinite(t))
        return err_set(e, "%s:%ld: column %d 't_s': the time must be finite", rd->file, line,
                       rd->colno[C_T]);
    g->wp = err_xrealloc(g->wp, (size_t)(g->nwp + 1) * sizeof *g->wp);
    struct ground_wp *w = &g->wp[g->nwp];
    memset(w, 0, sizeof *w);
    w->id = id;
    w->t_s = t;
    w->line = line;
    if (g->acap) grow_arrays(g, w, 0);
    return g->nwp++;
}

static int harmonic_slot(struct ground_wp *w, const struct reading *rd, long long m, double f,
                         struct err *e)
{
    long line = rec_line(rd->r);
    for (int i = 0; i < w->nh; i++) {
        if (w->m[i] != m) continue;
        if (!(fabs(f - w->f_Hz[i]) <= 1e-9 * w->f_Hz[i]))
            return err_set(e,
                           "%s:%ld: column %d 'f_Hz': harmonic %lld of waypoint %lld is at "
                           "%.17g Hz here but at %.17g Hz on line %ld (are two runs mixed?)",
                           rd->file, line, rd->colno[C_F], m, w->id, f, w->f_Hz[i], w->m_line[i]);
        return i;
    }
    if (!(f > 0) || !isfinite(f))
        return err_set(e, "%s:%ld: column %d 'f_Hz': the frequency %g must be positive", rd->file,
                       line, rd->colno[C_F], f);
    if (w->nh == GROUND_MAX_H)
        return err_set(e,
                       "%s:%ld: waypoint %lld holds more than %d harmonics (choose some with "
                       "-H)",
                       rd->file, line, w->id, GROUND_MAX_H);
    w->m[w->nh] = m;
    w->f_Hz[w->nh] = f;
    w->a_dB[w->nh] = weight_a_dB(f);
    w->m_line[w->nh] = line;
    return w->nh++;
}

static int wanted(const struct ground_opts *o, long long m)
{
    if (!o->harmonics) return 1;
    for (int i = 0; i < o->nharmonics; i++)
        if (o->harmonics[i] == m) return 1;
    return 0;
}

static int receiver_slot(struct ground *g, const struct reading *rd, int predicted, int surf,
                         struct err *e)
{
    double x = rec_num(rd->r, rd->h[C_X]), y = rec_num(rd->r, rd->h[C_Y]),
           z = rec_num(rd->r, rd->h[C_Z]);
    struct rxset *s = &g->rx;
    int i = predicted;
    if (!(i >= 0 && i < s->n && s->x[i] == x && s->y[i] == y && s->z[i] == z))
        i = rxset_find(s, x, y, z);
    if (i < 0) {
        if (!isfinite(x) || !isfinite(y) || !isfinite(z))
            return err_set(e, "%s:%ld: the receiver position must be finite", rd->file,
                           rec_line(rd->r));
        i = rxset_add(s, x, y, z, surf, rec_line(rd->r));
        if (s->cap > g->acap) {
            int old = g->acap;
            g->acap = s->cap;
            for (int w = 0; w < g->nwp; w++)
                grow_arrays(g, &g->wp[w], old);
        }
    } else if (s->surf[i] != surf) {
        return err_set(e,
                       "%s:%ld: column %d 'surface': the receiver at (%g, %g, %g) is on '%s' "
                       "here but on '%s' on line %ld",
                       rd->file, rec_line(rd->r), rd->colno[C_SURF], x, y, z, surface_names[surf],
                       surface_names[s->surf[i]], s->line[i]);
    }
    return i;
}

/* The A-weighting of the current row: at f_rx_Hz if given, else harmonic h's. */
static int row_weight(const struct reading *rd, const struct ground_wp *w, int h, double *a,
                      struct err *e)
{
    *a = w->a_dB[h];
    if (rd->h[C_FRX] < 0) return 0;
    double f = rec_num(rd->r, rd->h[C_FRX]);
    if (isnan(f)) return 0;
    if (!(f > 0) || !isfinite(f))
        return err_set(e,
                       "%s:%ld: column %d 'f_rx_Hz': the received frequency %g must be "
                       "positive",
                       rd->file, rec_line(rd->r), rd->colno[C_FRX], f);
    *a = weight_a_dB(f);
    return 0;
}

int ground_read(struct rec_reader *r, const struct ground_opts *o, struct ground *g, struct err *e)
{
    struct reading rd = {r, rec_filename(r), {0}, {0}};
    size_t fl = strlen(rd.file) + 1;
    g->file = memcpy(err_xrealloc(NULL, fl), rd.file, fl);
    if (rec_bind_as(r, "ground/1", names, C_FRX, REC_REQUIRED, rd.h, e) ||
        rec_bind_as(r, "ground/1", &names[C_FRX], 1, 0, &rd.h[C_FRX], e))
        return -1;
    for (int k = 0; k < NCOL; k++)
        rd.colno[k] = rec_find(r, names[k]) + 1;
    int cw = -1, last = -1, st;
    while ((st = rec_next(r, e)) > 0) {
        long line = rec_line(r);
        long long id = rec_int(r, rd.h[C_WP]);
        if (g->rows == 0 || id < g->id_lo) g->id_lo = id;
        if (g->rows == 0 || id > g->id_hi) g->id_hi = id;
        g->rows++;
        long long m = rec_int(r, rd.h[C_M]);
        if (o->one_wp && id != o->wp) continue;
        g->wp_rows++;
        if (!wanted(o, m)) continue;
        const char *sname = rec_str(r, rd.h[C_SURF]);
        int surf = surface_parse(sname);
        if (surf < 0)
            return err_set(e,
                           "%s:%ld: column %d 'surface': unknown surface '%.40s' (ground, "
                           "roof, facade or free)",
                           rd.file, line, rd.colno[C_SURF], sname);
        if (!(o->surfaces & 1u << surf)) continue;
        double t = rec_num(r, rd.h[C_T]);
        if (cw < 0 || g->wp[cw].id != id || g->wp[cw].t_s != t)
            if ((cw = waypoint_slot(g, &rd, id, t, e)) < 0) return -1;
        struct ground_wp *w = &g->wp[cw];
        int h = harmonic_slot(w, &rd, m, rec_num(r, rd.h[C_F]), e);
        if (h < 0) return -1;
        int i = receiver_slot(g, &rd, last + 1, surf, e);
        if (i < 0) return -1;
        last = i;
        w = &g->wp[cw]; /* receiver_slot may have grown the arrays, not moved wp */
        double L = rec_num(r, rd.h[C_SPL]), a;
        if (isnan(L)) {
            if (!o->allow_nan)
                return err_set(e,
                               "%s:%ld: column %d 'spl_dB': the level is nan at receiver "
                               "(%g, %g, %g), waypoint %lld, harmonic %lld (--allow-nan maps "
                               "it as no data)",
                               rd.file, line, rd.colno[C_SPL], g->rx.x[i], g->rx.y[i], g->rx.z[i],
                               id, m);
            if (!g->nan_rows++) g->nan_line = line;
        } /* above 300 dB (the schema's range) lib/rec refuses: 10^(L/10) stays finite */
        if (row_weight(&rd, w, h, &a, e)) return -1;
        uint64_t bit = (uint64_t)1 << h;
        if (w->seen[i] & bit)
            return err_set(e,
                           "%s:%ld: a second row for receiver (%g, %g, %g) at waypoint %lld, "
                           "harmonic %lld",
                           rd.file, line, g->rx.x[i], g->rx.y[i], g->rx.z[i], id, m);
        w->seen[i] |= bit;
        w->E[i] += db_to_energy(L);
        w->EA[i] += db_to_energy(L + a);
    }
    return st;
}

static int by_time(const void *a, const void *b)
{
    const struct ground_wp *p = a, *q = b;
    return p->t_s < q->t_s ? -1 : p->t_s > q->t_s ? 1 : (p->id > q->id) - (p->id < q->id);
}

static int has_harmonic(const struct ground_wp *w, long long m)
{
    for (int h = 0; h < w->nh; h++)
        if (w->m[h] == m) return h;
    return -1;
}

static int complete(const struct ground *g, struct err *e)
{
    for (int k = 0; k < g->nwp; k++) {
        const struct ground_wp *w = &g->wp[k];
        uint64_t all = w->nh == 64 ? ~(uint64_t)0 : ((uint64_t)1 << w->nh) - 1;
        for (int i = 0; i < g->rx.n; i++) {
            if (w->seen[i] == all) continue;
            int h = 0;
            while (w->seen[i] >> h & 1)
                h++;
            return err_set(e,
                           "%s:%ld: the receiver at (%g, %g, %g) has no level at waypoint "
                           "%lld, harmonic %lld",
                           g->file, g->rx.line[i], g->rx.x[i], g->rx.y[i], g->rx.z[i], w->id,
                           w->m[h]);
        }
    }
    return 0;
}

int ground_finish(struct ground *g, const struct ground_opts *o, struct err *e)
{
    if (g->rows == 0) return err_set(e, "%s: no rows: an empty stream", g->file);
    if (o->one_wp && g->wp_rows == 0)
        return err_set(e,
                       "%s: --wp %lld: no such waypoint (the stream has waypoints %lld to "
                       "%lld)",
                       g->file, o->wp, g->id_lo, g->id_hi);
    if (g->nwp == 0 || g->rx.n == 0)
        return err_set(e,
                       "%s: no rows left for the harmonics and surfaces asked for (-H, "
                       "--surface)",
                       g->file);
    qsort(g->wp, (size_t)g->nwp, sizeof *g->wp, by_time);
    for (int k = 1; k < g->nwp; k++)
        if (g->wp[k].t_s == g->wp[k - 1].t_s)
            return err_set(e, "%s:%ld: waypoints %lld and %lld are both at t = %.17g s", g->file,
                           g->wp[k].line, g->wp[k - 1].id, g->wp[k].id, g->wp[k].t_s);
    for (int i = 0; o->harmonics && i < o->nharmonics; i++)
        for (int k = 0; k < g->nwp; k++)
            if (has_harmonic(&g->wp[k], o->harmonics[i]) < 0)
                return err_set(e, "%s:%ld: -H: waypoint %lld has no harmonic %lld", g->file,
                               g->wp[k].line, g->wp[k].id, o->harmonics[i]);
    for (int k = 1; k < g->nwp; k++) {
        const struct ground_wp *a = &g->wp[0], *b = &g->wp[k];
        for (int h = 0; h < a->nh; h++)
            if (has_harmonic(b, a->m[h]) < 0)
                return err_set(e,
                               "%s:%ld: waypoint %lld has no harmonic %lld, which waypoint %lld "
                               "has (line %ld): choose the harmonics common to all with -H",
                               g->file, b->line, b->id, a->m[h], a->id, a->m_line[h]);
        for (int h = 0; h < b->nh; h++)
            if (has_harmonic(a, b->m[h]) < 0)
                return err_set(e,
                               "%s:%ld: waypoint %lld has harmonic %lld, which waypoint %lld "
                               "has not: choose the harmonics common to all with -H",
                               g->file, b->m_line[h], b->id, b->m[h], a->id);
    }
    return complete(g, e);
}

static int by_value(const void *a, const void *b)
{
    long long p = *(const long long *)a, q = *(const long long *)b;
    return (p > q) - (p < q);
}

void ground_harmonics_text(const struct ground_wp *w, char *buf, size_t size)
{
    long long m[GROUND_MAX_H];
    memcpy(m, w->m, (size_t)w->nh * sizeof *m);
    qsort(m, (size_t)w->nh, sizeof *m, by_value);
    size_t len = 0;
    buf[0] = '\0';
    for (int i = 0; i < w->nh && len < size;) {
        int j = i;
        while (j + 1 < w->nh && m[j + 1] == m[j] + 1)
            j++;
        int n;
        if (j > i + 1)
            n = snprintf(buf + len, size - len, "%s%lld-%lld", i ? "," : "", m[i], m[j]);
        else if (j == i + 1)
            n = snprintf(buf + len, size - len, "%s%lld,%lld", i ? "," : "", m[i], m[j]);
        else
            n = snprintf(buf + len, size - len, "%s%lld", i ? "," : "", m[i]);
        if (n < 0) break;
        len += (size_t)n;
        i = j + 1;
    }
}

void ground_free(struct ground *g)
{
    for (int k = 0; k < g->nwp; k++) {
        free(g->wp[k].E);
        free(g->wp[k].EA);
        free(g->wp[k].seen);
    }
    free(g->wp);
    free(g->file);
    rxset_free(&g->rx);
    memset(g, 0, sizeof *g);
}
