/* run: metrics per receiver.  See run.h. */
#include "run.h"

#include "rec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *dup(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(err_xrealloc(NULL, n), s, n);
}

static double *values(int n)
{
    return err_xrealloc(NULL, (size_t)(n ? n : 1) * sizeof(double));
}

/* The checks that depend on the stream: metrics at one waypoint need one,
 * SEL and LAeq two or more, and an instantaneous map one harmonic or an
 * explicit -H list. */
static int check_metrics(const struct ground *g, const struct run_opts *o, struct err *e)
{
    for (int k = 0; k < o->nm; k++) {
        const struct metric_info *mi = &metric_info[o->met[k]];
        if (!mi->flight && !o->g.one_wp && g->nwp > 1)
            return err_set(e,
                           "%s: %s is a level at one waypoint and the stream holds %d: "
                           "choose one with --wp",
                           g->file, mi->name, g->nwp);
        if ((o->met[k] == MET_SEL || o->met[k] == MET_LAEQ) && g->nwp < 2)
            return err_set(e,
                           "%s: %s integrates over the waypoints' durations (from their t_s "
                           "spacing), and the stream holds one waypoint",
                           g->file, mi->name);
    }
    const struct ground_wp *w = &g->wp[0];
    if (o->g.one_wp && !o->g.harmonics && w->nh > 1) {
        char hs[256];
        ground_harmonics_text(w, hs, sizeof hs);
        return err_set(e,
                       "%s:%ld: waypoint %lld holds harmonics %s: an instantaneous map shows "
                       "the harmonics chosen with -H (one, or a list summed incoherently)",
                       g->file, w->line, w->id, hs);
    }
    return 0;
}

static void describe_ground(const struct ground *g, const struct run_opts *o, struct run *run)
{
    const struct ground_wp *w = &g->wp[0];
    char hs[128];
    ground_harmonics_text(w, hs, sizeof hs);
    int one = w->nh == 1;
    if (o->g.one_wp || g->nwp == 1) {
        if (one)
            snprintf(run->what, sizeof run->what,
                     "at waypoint %lld (t = %g s), harmonic %s "
                     "(%.4g Hz)",
                     w->id, w->t_s, hs, w->f_Hz[0]);
        else
            snprintf(run->what, sizeof run->what, "at waypoint %lld (t = %g s), harmonics %s",
                     w->id, w->t_s, hs);
    } else {
        snprintf(run->what, sizeof run->what, "over %d waypoints (t = %g to %g s), harmonic%s %s",
                 g->nwp, w->t_s, g->wp[g->nwp - 1].t_s, one ? "" : "s", hs);
    }
}

static int from_ground(struct rec_reader *r, const struct run_opts *o, struct run *run,
                       struct err *e)
{
    struct ground g;
    memset(&g, 0, sizeof g);
    if (ground_read(r, &o->g, &g, e) || ground_finish(&g, &o->g, e) || check_metrics(&g, o, e)) {
        ground_free(&g);
        return -1;
    }
    if (g.nan_rows)
        err_warn("%s:%ld: %ld rows with nan levels (the first here): their receivers' metrics "
                 "are nan, drawn as no data",
                 g.file, g.nan_line, g.nan_rows);
    int nw = g.nwp, n = g.rx.n;
    double *t = err_xrealloc(NULL, (size_t)nw * sizeof *t), *dt = values(nw);
    for (int k = 0; k < nw; k++)
        t[k] = g.wp[k].t_s;
    metric_durations(t, nw, dt);
    double T = o->period_s > 0 ? o->period_s : t[nw - 1] - t[0];
    run->nm = o->nm;
    for (int k = 0; k < o->nm; k++) {
        run->met[k] = o->met[k];
        run->v[k] = values(n);
    }
#pragma omp parallel
    {
        double *E = values(nw), *EA = values(nw);
#pragma omp for schedule(static)
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < nw; k++)
                E[k] = g.wp[k].E[i], EA[k] = g.wp[k].EA[i];
            for (int k = 0; k < o->nm; k++)
                run->v[k][i] = metric_value(o->met[k], E, EA, dt, nw, T);
        }
        free(E);
        free(EA);
    }
    describe_ground(&g, o, run);
    if (o->g.one_wp || g.nwp == 1) {
        run->has_wp = 1;
        run->wp = g.wp[0].id;
        run->wp_t_s = g.wp[0].t_s;
    }
    run->nwp = nw;
    run->wp_ids = err_xrealloc(NULL, (size_t)nw * sizeof *run->wp_ids);
    run->wp_times = t;
    for (int k = 0; k < nw; k++)
        run->wp_ids[k] = g.wp[k].id;
    t = NULL;
    run->rx = g.rx;
    memset(&g.rx, 0, sizeof g.rx);
    free(t);
    free(dt);
    ground_free(&g);
    return 0;
}

static int from_table(struct rec_reader *r, const struct run_opts *o, struct run *run,
                      struct err *e)
{
    const char *file = rec_filename(r);
    if (o->g.one_wp || o->g.harmonics)
        return err_set(e,
                       "%s: --wp and -H choose among the rows of a ground/1 stream; this is a "
                       "footprint/1 table",
                       file);
    enum { P_X, P_Y, P_Z, P_SURF, NPOS };
    static const char *const pos[NPOS] = {"rx_m", "ry_m", "rz_m", "surface"};
    int hp[NPOS], h[MET_COUNT];
    if (rec_bind_as(r, "footprint/1", pos, NPOS, REC_REQUIRED, hp, e)) return -1;
    run->nm = 0;
    for (int k = 0; k < (o->explicit_metrics ? o->nm : MET_COUNT); k++) {
        int m = o->explicit_metrics ? o->met[k] : k;
        if (rec_bind_as(r, "footprint/1", &metric_info[m].column, 1,
                        (o->explicit_metrics ? REC_REQUIRED : 0) | REC_NAN_OK, &h[run->nm], e))
            return -1;
        if (h[run->nm] >= 0) run->met[run->nm++] = m;
    }
    if (!run->nm)
        return err_set(e, "%s: no metric columns (%s, %s, ...)", file, metric_info[0].column,
                       metric_info[1].column);
    int cap = 0, st;
    while ((st = rec_next(r, e)) > 0) {
        double x = rec_num(r, hp[P_X]), y = rec_num(r, hp[P_Y]), z = rec_num(r, hp[P_Z]);
        int s = surface_parse(rec_str(r, hp[P_SURF]));
        if (s < 0)
            return err_set(e,
                           "%s:%ld: column %d 'surface': unknown surface '%.40s' (ground, "
                           "roof, facade or free)",
                           file, rec_line(r), rec_find(r, "surface") + 1, rec_str(r, hp[P_SURF]));
        if (!(o->g.surfaces & 1u << s)) continue;
        if (!isfinite(x) || !isfinite(y) || !isfinite(z))
            return err_set(e, "%s:%ld: the receiver position must be finite", file, rec_line(r));
        int i = rxset_find(&run->rx, x, y, z);
        if (i >= 0)
            return err_set(e, "%s:%ld: the receiver at (%g, %g, %g) is on line %ld already", file,
                           rec_line(r), x, y, z, run->rx.line[i]);
        i = rxset_add(&run->rx, x, y, z, s, rec_line(r));
        if (run->rx.cap > cap) {
            cap = run->rx.cap;
            for (int k = 0; k < run->nm; k++)
                run->v[k] = err_xrealloc(run->v[k], (size_t)cap * sizeof(double));
        }
        for (int k = 0; k < run->nm; k++)
            run->v[k][i] = rec_num(r, h[k]);
    }
    if (st < 0) return -1;
    if (!run->rx.n) return err_set(e, "%s: no receivers: an empty table", file);
    snprintf(run->what, sizeof run->what, "from %s", file);
    return 0;
}

int run_read(const char *path, const struct run_opts *o, struct run *run, struct err *e)
{
    memset(run, 0, sizeof *run);
    struct rec_reader *r = rec_open_path(path, NULL, REC_CHECK_DECLARED, e);
    if (!r) return -1;
    run->r = r;
    run->file = dup(rec_filename(r));
    const char *schema = rec_schema(r);
    int ground = strcmp(schema, "ground/1") == 0, table = strcmp(schema, "footprint/1") == 0;
    if (!*schema) { /* plain CSV: by its columns */
        ground = rec_find(r, "spl_dB") >= 0 && rec_find(r, "wp") >= 0;
        table = !ground && rec_find(r, "rx_m") >= 0;
    }
    int rc;
    if (ground)
        rc = from_ground(r, o, run, e);
    else if (table)
        rc = from_table(r, o, run, e);
    else
        rc = err_set(e,
                     "%s: a %s stream: footprint reads ground/1 levels or a footprint/1 "
                     "table",
                     run->file, *schema ? schema : "plain CSV");
    if (rc) run_free(run);
    return rc;
}

int run_diff(const struct run *A, const struct run *B, struct run *D, long *only_a, long *only_b,
             struct err *e)
{
    memset(D, 0, sizeof *D);
    D->diff = 1;
    int ka[MET_COUNT], kb[MET_COUNT];
    for (int k = 0; k < A->nm; k++)
        for (int j = 0; j < B->nm; j++)
            if (A->met[k] == B->met[j]) {
                ka[D->nm] = k;
                kb[D->nm] = j;
                D->met[D->nm++] = A->met[k];
            }
    if (!D->nm) return err_set(e, "%s and %s hold no metric in common", A->file, B->file);
    int *ia = err_xrealloc(NULL, (size_t)(A->rx.n ? A->rx.n : 1) * sizeof *ia);
    int *ib = err_xrealloc(NULL, (size_t)(A->rx.n ? A->rx.n : 1) * sizeof *ib), n = 0;
    for (int i = 0; i < A->rx.n; i++) {
        int j = rxset_find(&B->rx, A->rx.x[i], A->rx.y[i], A->rx.z[i]);
        if (j >= 0) ia[n] = i, ib[n++] = j;
    }
    *only_a = A->rx.n - n;
    *only_b = B->rx.n - n;
    if (!n) {
        free(ia);
        free(ib);
        return err_set(e, "%s and %s have no receiver in common (receivers match by position)",
                       A->file, B->file);
    }
    for (int k = 0; k < D->nm; k++) {
        D->v[k] = values(n), D->a[k] = values(n), D->b[k] = values(n);
        for (int q = 0; q < n; q++) {
            D->a[k][q] = A->v[ka[k]][ia[q]];
            D->b[k][q] = B->v[kb[k]][ib[q]];
            D->v[k][q] = D->b[k][q] - D->a[k][q];
        }
    }
    for (int q = 0; q < n; q++)
        rxset_add(&D->rx, A->rx.x[ia[q]], A->rx.y[ia[q]], A->rx.z[ia[q]], A->rx.surf[ia[q]],
                  A->rx.line[ia[q]]);
    free(ia);
    free(ib);
    D->file = dup(A->file);
    snprintf(D->what, sizeof D->what, "B - A = %s - %s", B->file, A->file);
    return 0;
}

void run_free(struct run *run)
{
    if (run->r) rec_close(run->r);
    for (int k = 0; k < MET_COUNT; k++) {
        free(run->v[k]);
        free(run->a[k]);
        free(run->b[k]);
    }
    free(run->file);
    free(run->wp_ids);
    free(run->wp_times);
    rxset_free(&run->rx);
    memset(run, 0, sizeof *run);
}
