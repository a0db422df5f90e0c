/* spherein: beamtrace's input rows.  See spherein.h. */
#include "spherein.h"

#include "beam.h"
#include "err.h"
#include "sphere_rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const spherein_names[NCOL] = {
    "wp",        "t_s",       "x_m",     "y_m",      "z_m",     "heading_deg",
    "pitch_deg", "gamma_deg", "V_mps",   "radius_m", "source",  "m",
    "f_Hz",      "lat_deg",   "lon_deg", "p_rms_Pa", "p_re_Pa", "p_im_Pa",
};

void spherein_add_row(struct waypoint *w, struct rec_reader *r, const int *h)
{
    const char *src = rec_str(r, h[C_SRC]);
    long long m = rec_int(r, h[C_M]);
    long line = rec_line(r);
    struct chan *c = NULL;
    for (int i = w->nch - 1; i >= 0 && !c; i--)
        if (w->ch[i].m == m && strcmp(w->ch[i].source, src) == 0) c = &w->ch[i];
    if (!c) {
        if (w->nch == BEAM_MAX_CH)
            err_die(EXIT_DATA, "%s:%ld: more than %d sources and harmonics at a waypoint", w->file,
                    line, BEAM_MAX_CH);
        if (w->nch == w->cap) {
            w->cap = w->cap ? 2 * w->cap : 8;
            w->ch = err_xrealloc(w->ch, (size_t)w->cap * sizeof *w->ch);
        }
        c = &w->ch[w->nch++];
        memset(c, 0, sizeof *c);
        snprintf(c->source, sizeof c->source, "%s", src);
        c->m = m, c->line = line;
        c->f_Hz = rec_num(r, h[C_F]);
        c->Rs = rec_num(r, h[C_RAD]);
        c->has_phase = h[C_PRE] >= 0 && h[C_PIM] >= 0;
        if (!(c->f_Hz > 0) || !isfinite(c->f_Hz) || !(c->Rs > 0) || !isfinite(c->Rs))
            err_die(EXIT_DATA, "%s:%ld: f_Hz and radius_m must be positive", w->file, line);
    }
    if (rec_num(r, h[C_F]) != c->f_Hz || rec_num(r, h[C_RAD]) != c->Rs)
        err_die(EXIT_DATA,
                "%s:%ld: source '%s', harmonic %lld: f_Hz or radius_m changes within "
                "the sphere",
                w->file, line, src, m);
    if (c->n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 256;
        c->lat = err_xrealloc(c->lat, (size_t)c->cap * sizeof *c->lat);
        c->lon = err_xrealloc(c->lon, (size_t)c->cap * sizeof *c->lon);
        c->p = err_xrealloc(c->p, (size_t)c->cap * sizeof *c->p);
    }
    double lat = rec_num(r, h[C_LAT]), lon = rec_num(r, h[C_LON]), prms = rec_num(r, h[C_PRMS]);
    if (!(lat >= -90 && lat <= 90) || !isfinite(lon) || !(prms >= 0) || !isfinite(prms))
        err_die(EXIT_DATA, "%s:%ld: lat_deg must be in -90..90, lon_deg finite and p_rms_Pa >= 0",
                w->file, line);
    c->lat[c->n] = lat, c->lon[c->n] = fmod(fmod(lon, 360) + 360, 360);
    c->p[c->n] = c->has_phase ? rec_num(r, h[C_PRE]) + I * rec_num(r, h[C_PIM]) : prms;
    c->n++;
}

/* The channel's rows as its sphere, or a data error naming the first row of
 * the sphere. */
void spherein_grid(const struct waypoint *w, struct chan *c)
{
    struct sphere_rows_fault f;
    if (!sphere_rows_grid(&c->g, c->lat, c->lon, c->p, c->n, &f)) return;
    if (f.kind == ROWS_TWICE)
        err_die(EXIT_DATA,
                "%s:%ld: waypoint %lld, source '%s', harmonic %lld: direction (%g, %g) "
                "given twice",
                w->file, c->line, w->wp, c->source, c->m, f.lat_deg, f.lon_deg);
    if (f.kind == ROWS_HOLE)
        err_die(EXIT_DATA,
                "%s:%ld: waypoint %lld, source '%s', harmonic %lld: the sphere has a "
                "hole at lat %g, lon %g",
                w->file, c->line, w->wp, c->source, c->m, f.lat_deg, f.lon_deg);
    err_die(EXIT_DATA,
            "%s:%ld: waypoint %lld, source '%s', harmonic %lld: the sphere's "
            "directions are not a grid (%s)",
            w->file, c->line, w->wp, c->source, c->m, f.why);
}

void spherein_clear(struct waypoint *w)
{
    for (int k = 0; k < w->nch; k++) {
        free(w->ch[k].lat);
        free(w->ch[k].lon);
        free(w->ch[k].p);
        free(w->ch[k].g.p);
    }
    w->nch = 0;
}
