/* write: sphere/1 streams out.  See io.h. */
#include "io.h"

#include "columns.h"
#include "num.h"
#include "rec.h"
#include "weight.h"

#include <stdlib.h>
#include <string.h>

/* ---- writing ---- */

struct sph_writer {
    struct rec_writer *w;
    unsigned flags;
    int c[NCOL];
};

void history_of(struct rec_writer *w, struct rec_reader *const *inputs, int ninputs,
                const char *line)
{
    if (ninputs > 0) rec_w_history(w, inputs[0], NULL);
    for (int i = 1; i < ninputs; i++)
        for (int k = 0; k < rec_nhistory(inputs[i]); k++)
            rec_w_history(w, NULL, rec_history(inputs[i], k));
    rec_w_history(w, NULL, line);
}

struct sph_writer *sphw_open(FILE *fp, int header_mode, unsigned flags,
                             struct rec_reader *const *inputs, int ninputs, const char *history,
                             struct err *e)
{
    struct sph_writer *sw = err_xrealloc(NULL, sizeof *sw);
    sw->w = rec_writer_new(fp, "standard output", "sphere/1", (enum rec_header)header_mode);
    sw->flags = flags;
    for (int c = 0; c < NCOL; c++) {
        sw->c[c] = -1;
        int want = col_field(c)->required || ((c == C_PRE || c == C_PIM) && (flags & W_PHASOR)) ||
                   (c == C_SPLA && (flags & W_SPLA)) || (c == C_DELTA && (flags & W_DELTA));
        if (want && (sw->c[c] = rec_w_schema_col(sw->w, col_names[c], e)) < 0) goto fail;
    }
    history_of(sw->w, inputs, ninputs, history);
    if (rec_w_begin(sw->w, e)) goto fail;
    return sw;
fail:
    rec_w_end(sw->w, NULL);
    free(sw);
    return NULL;
}

/* Sets the columns every row of (st, s) shares. */
static void put_common(struct sph_writer *sw, const struct sph_state *st, const struct sph *s)
{
    double v[8];
    state_values(st, v);
    rec_w_int(sw->w, sw->c[C_WP], st->wp);
    for (int c = 0; c < 8; c++)
        rec_w_num(sw->w, sw->c[state_cols[c]], v[c]);
    rec_w_num(sw->w, sw->c[C_RADIUS], s->radius_m);
    rec_w_str(sw->w, sw->c[C_SOURCE], s->source);
    rec_w_int(sw->w, sw->c[C_M], s->m);
    rec_w_num(sw->w, sw->c[C_F], s->f_Hz);
}

int sphw_row(struct sph_writer *w, const struct sph_state *st, const struct sph *s, double lat,
             double lon, double p, double pre, double pim, double spla, double delta, struct err *e)
{
    put_common(w, st, s);
    rec_w_num(w->w, w->c[C_LAT], lat);
    rec_w_num(w->w, w->c[C_LON], lon);
    rec_w_num(w->w, w->c[C_P], p);
    rec_w_num(w->w, w->c[C_SPL], db_from_prms(p));
    if (w->flags & W_PHASOR) {
        rec_w_num(w->w, w->c[C_PRE], pre);
        rec_w_num(w->w, w->c[C_PIM], pim);
    }
    if (w->flags & W_SPLA) rec_w_num(w->w, w->c[C_SPLA], spla);
    if (w->flags & W_DELTA) rec_w_num(w->w, w->c[C_DELTA], delta);
    return rec_w_row(w->w, e);
}

/* A number's text, formatted once. */
struct numtext {
    char s[NUM_BUFSIZE];
    size_t n;
};

static void numtext(struct numtext *t, double v)
{
    t->n = (size_t)num_format_double(v, t->s);
}

/* Every row of s.  The columns a sphere shares, and its latitudes and
 * longitudes, are formatted once: printing numbers is most of the cost. */
static int write_sphere(struct sph_writer *w, const struct sph_state *st, const struct sph *s,
                        struct err *e)
{
    struct numtext common[10], *lat = err_xrealloc(NULL, (size_t)s->nlat * sizeof *lat),
                               *lon = err_xrealloc(NULL, (size_t)s->nlon * sizeof *lon);
    double v[8];
    state_values(st, v);
    for (int c = 0; c < 8; c++)
        numtext(&common[c], v[c]);
    numtext(&common[8], s->radius_m);
    numtext(&common[9], s->f_Hz);
    for (int i = 0; i < s->nlat; i++)
        numtext(&lat[i], sph_lat_deg(s->nlat, i));
    for (int j = 0; j < s->nlon; j++)
        numtext(&lon[j], sph_lon_deg(s->nlon, j));
    char wp[32], m[32];
    snprintf(wp, sizeof wp, "%lld", st->wp);
    snprintf(m, sizeof m, "%lld", s->m);
    int rc = 0;
    for (int i = 0; i < s->nlat && !rc; i++)
        for (int j = 0; j < s->nlon && !rc; j++) {
            size_t k = (size_t)i * s->nlon + j;
            struct rec_writer *rw = w->w;
            rec_w_str(rw, w->c[C_WP], wp);
            for (int c = 0; c < 8; c++)
                rec_w_text(rw, w->c[state_cols[c]], common[c].s, common[c].n);
            rec_w_text(rw, w->c[C_RADIUS], common[8].s, common[8].n);
            rec_w_str(rw, w->c[C_SOURCE], s->source);
            rec_w_str(rw, w->c[C_M], m);
            rec_w_text(rw, w->c[C_F], common[9].s, common[9].n);
            rec_w_text(rw, w->c[C_LAT], lat[i].s, lat[i].n);
            rec_w_text(rw, w->c[C_LON], lon[j].s, lon[j].n);
            rec_w_num(rw, w->c[C_P], s->p[k]);
            rec_w_num(rw, w->c[C_SPL], db_from_prms(s->p[k]));
            if (w->flags & W_PHASOR) {
                rec_w_num(rw, w->c[C_PRE], s->pre[k]);
                rec_w_num(rw, w->c[C_PIM], s->pim[k]);
            }
            if (w->flags & W_SPLA) rec_w_num(rw, w->c[C_SPLA], s->spla[k]);
            if (w->flags & W_DELTA) rec_w_num(rw, w->c[C_DELTA], s->delta[k]);
            rc = rec_w_row(rw, e);
        }
    free(lat);
    free(lon);
    return rc;
}

int sphw_set(struct sph_writer *w, const struct sph_set *set, struct err *e)
{
    for (int q = 0; q < set->n; q++) {
        const struct sph *s = &set->s[q];
        const char *lack = (w->flags & W_PHASOR) && !s->pre    ? "no phase (p_re_Pa, p_im_Pa)"
                           : (w->flags & W_SPLA) && !s->spla   ? "no A-weighted level"
                           : (w->flags & W_DELTA) && !s->delta ? "no level difference"
                                                               : NULL;
        if (lack)
            return err_set(e,
                           "%s:%ld: waypoint %lld, source '%s', harmonic %lld: %s, which the "
                           "output's first waypoint has",
                           s->file, s->line, set->st.wp, s->source, s->m, lack);
        if (write_sphere(w, &set->st, s, e)) return -1;
    }
    return 0;
}

int sphw_close(struct sph_writer *w, struct err *e)
{
    int rc = rec_w_end(w->w, e);
    free(w);
    return rc;
}
