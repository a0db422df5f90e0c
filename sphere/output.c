/* output: the subcommands' input and output.  See output.h. */
#include "output.h"

#include "err.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Seconds spent reading, writing and drawing, for -v. */
struct out_spent out_spent;

double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

struct sph_reader *open_input(const char *file)
{
    struct err e;
    struct sph_reader *rd = sphr_open(file, &e);
    if (!rd) err_die(EXIT_DATA, "%s", e.msg);
    return rd;
}

/* The next waypoint of rd into set: 1, or 0 at the end (checked). */
int next_set(struct sph_reader *rd, const struct sel *sel, struct sph_set *set)
{
    struct err e;
    double t0 = now_s();
    int st = sphr_next(rd, sel, set, &e);
    out_spent.read += now_s() - t0;
    if (st < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (st == 0 && sphr_check_end(rd, sel, &e)) err_die(EXIT_DATA, "%s", e.msg);
    return st;
}

/* The optional columns every sphere of set can fill. */
unsigned flags_of(const struct sph_set *set)
{
    unsigned f = W_PHASOR | W_SPLA | W_DELTA;
    for (int i = 0; i < set->n; i++) {
        if (!set->s[i].pre) f &= ~(unsigned)W_PHASOR;
        if (!set->s[i].spla) f &= ~(unsigned)W_SPLA;
        if (!set->s[i].delta) f &= ~(unsigned)W_DELTA;
    }
    return set->n ? f : 0;
}

void out_init(struct out *out, const struct options *o, struct sph_reader *const *rd, int n,
              const char *history)
{
    memset(out, 0, sizeof *out);
    out->o = o;
    for (int i = 0; i < n && i < 64; i++)
        out->in[out->nin++] = sphr_rec(rd[i]);
    out->history = history ? history : o->history;
}

void out_open(struct out *out, unsigned flags)
{
    struct err e;
    if (out->w || out->o->output) return;
    out->w = sphw_open(stdout, out->o->header_mode, flags, out->in, out->nin, out->history, &e);
    if (!out->w) err_die(EXIT_DATA, "%s", e.msg);
}

/* Keeps the spheres of set for the picture. */
static void keep_for_picture(struct out *out, const struct sph_set *set)
{
    for (int i = 0; i < set->n; i++) {
        const struct sph *s = &set->s[i];
        if (out->nkeep == RENDER_MAX_PANELS)
            err_die(EXIT_DATA,
                    "%s:%ld: more than %d spheres to draw: select fewer (--wp, -H, "
                    "--source)",
                    s->file, s->line, RENDER_MAX_PANELS);
        if (out->nkeep && !out->o->grid)
            err_die(EXIT_DATA,
                    "%s:%ld: a second sphere (waypoint %lld, source '%s', harmonic "
                    "%lld): select one with --wp, -H and --source, or draw them all "
                    "with --grid",
                    s->file, s->line, set->st.wp, s->source, s->m);
        sph_copy(&out->keep[out->nkeep], s);
        out->states[out->nkeep++] = set->st;
    }
}

void out_set(struct out *out, const struct sph_set *set, unsigned flags)
{
    struct err e;
    if (out->o->output) {
        keep_for_picture(out, set);
        return;
    }
    double t0 = now_s();
    out_open(out, flags);
    if (sphw_set(out->w, set, &e)) err_die(EXIT_DATA, "%s", e.msg);
    out_spent.write += now_s() - t0;
}

static void draw_picture(struct out *out)
{
    const struct options *o = out->o;
    const struct sph *s[RENDER_MAX_PANELS];
    const struct sph_state *st[RENDER_MAX_PANELS];
    if (out->nkeep == 0) err_die(EXIT_DATA, "%s: no sphere to draw", o->output);
    for (int i = 0; i < out->nkeep; i++)
        s[i] = &out->keep[i], st[i] = &out->states[i];
    struct render_opts ro = {o->output, o->value, o->range_given, o->range,
                             o->cols,   o->width, o->height,      o->title};
    /* a difference draws its delta, unless --value says otherwise (diff's
     * --value is what it differences) */
    if ((!o->value_given || o->cmd == CMD_DIFF) && out->keep[0].delta) ro.value = V_DELTA;
    struct render_layout lay;
    struct err e;
    double t0 = now_s();
    if (render_spheres(&ro, s, st, out->nkeep, &lay, &e)) err_die(EXIT_DATA, "%s", e.msg);
    out_spent.draw += now_s() - t0;
    plot_release();
    for (int i = 0; i < out->nkeep; i++)
        sph_free(&out->keep[i]);
}

void out_close(struct out *out)
{
    struct err e;
    double t0 = now_s();
    if (out->o->output)
        draw_picture(out);
    else if (out->w && sphw_close(out->w, &e))
        err_die(EXIT_DATA, "%s", e.msg);
    out_spent.write += out->o->output ? 0 : now_s() - t0;
}

/* The history line with the air it used. */
char *history_with_air(const struct options *o)
{
    char air[160];
    air_describe(&o->air, air, sizeof air);
    size_t n = strlen(o->history) + sizeof air + 80;
    char *h = err_xrealloc(NULL, n);
    snprintf(h, n, "%s [still air: %s; rho c = %.6g Pa s/m]", o->history, air,
             air_rho(&o->air) * air_c(&o->air));
    return h;
}

void die_if(int rc, const struct err *e)
{
    if (rc) err_die(EXIT_DATA, "%s", e->msg);
}
