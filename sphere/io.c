/* io: sphere/1 streams in and out.  See io.h. */
#include "io.h"

#include "columns.h"
#include "num.h"
#include "rec.h"
#include "weight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- reading ---- */

struct acc {
    struct sph head; /* source, m, f, radius, file, line */
    struct row *rows;
    size_t n, cap;
};

/* A column read as text and parsed only when its text changes: the waypoint
 * and sphere columns repeat on every row, and parsing numbers is most of the
 * cost of reading. */
struct cached {
    char text[64];
    size_t len;
    int valid;
    double d;
    long long i;
};

struct sph_reader {
    struct rec_reader *r;
    const char *file;
    int h[NCOL];  /* bound columns (rec parses them), -1 for the cached ones */
    int ci[NCOL]; /* column index of every column present */
    struct cached cache[NCOL];
    int pending, ended, any;
    long long *seen;
    int nseen, capseen;
    struct acc *acc;
    int nacc, capacc;
    /* what the current waypoint holds, selected or not */
    char (*names)[SPH_NAME_MAX];
    int nnames, capnames;
    long long *ms;
    int nms, capms;
};

static int is_cached(int c)
{
    return c <= C_F && c != C_LAT && c != C_LON;
}

/* The value of cached column c in the current row (a number, or an integer
 * when as_int). */
static int cached_value(struct sph_reader *rd, int c, int as_int, double *d, long long *i,
                        struct err *e)
{
    size_t len;
    const char *t = rec_text(rd->r, rd->ci[c], &len);
    struct cached *k = &rd->cache[c];
    if (!(k->valid && len == k->len && memcmp(t, k->text, len) == 0)) {
        enum num_status ns =
            as_int ? num_parse_int(t, len, &k->i) : num_parse_double(t, len, &k->d);
        if (ns == NUM_OK && !as_int && isnan(k->d))
            return err_set(e, "%s:%ld: column %d '%s': nan is not allowed here", rd->file,
                           rec_line(rd->r), rd->ci[c] + 1, col_names[c]);
        if (ns != NUM_OK)
            return err_set(e, "%s:%ld: column %d '%s': %s: '%.*s'", rd->file, rec_line(rd->r),
                           rd->ci[c] + 1, col_names[c],
                           as_int && ns == NUM_SYNTAX ? "not an integer" : num_status_str(ns),
                           (int)(len > 40 ? 40 : len), t);
        k->valid = len < sizeof k->text;
        if (k->valid) {
            memcpy(k->text, t, len);
            k->len = len;
        }
    }
    if (d) *d = k->d;
    if (i) *i = k->i;
    return 0;
}

struct sph_reader *sphr_open(const char *path, struct err *e)
{
    struct rec_reader *r = rec_open_path(path, "sphere/1", 0, e);
    if (!r) return NULL;
    struct sph_reader *rd = err_xrealloc(NULL, sizeof *rd);
    memset(rd, 0, sizeof *rd);
    rd->r = r;
    rd->file = rec_filename(r);
    /* rec_open has checked the schema's columns, units and types */
    for (int c = 0; c < NCOL; c++) {
        rd->ci[c] = rec_find(r, col_names[c]);
        rd->h[c] = -1;
        if (is_cached(c)) continue;
        if (rec_bind_field(r, col_names[c], col_field(c)->required ? REC_REQUIRED : 0, &rd->h[c],
                           e)) {
            sphr_close(rd);
            return NULL;
        }
    }
    if ((rd->h[C_PRE] < 0) != (rd->h[C_PIM] < 0)) {
        err_set(e, "%s: p_re_Pa and p_im_Pa come together", rd->file);
        sphr_close(rd);
        return NULL;
    }
    return rd;
}

void sphr_close(struct sph_reader *rd)
{
    if (!rd) return;
    rec_close(rd->r);
    for (int i = 0; i < rd->capacc; i++)
        free(rd->acc[i].rows);
    free(rd->acc);
    free(rd->seen);
    free(rd->names);
    free(rd->ms);
    free(rd);
}

const char *sphr_file(const struct sph_reader *rd)
{
    return rd->file;
}

struct rec_reader *sphr_rec(struct sph_reader *rd)
{
    return rd->r;
}

static int selected_int(const long long *v, int n, long long x)
{
    if (n == 0) return 1;
    for (int i = 0; i < n; i++)
        if (v[i] == x) return 1;
    return 0;
}

static int selected_source(const struct sel *sel, const char *name)
{
    if (sel->nsource == 0) return 1;
    for (int i = 0; i < sel->nsource; i++)
        if (strcmp(sel->source[i], name) == 0) return 1;
    return 0;
}

/* Notes that the waypoint holds source name and harmonic m. */
static void note_present(struct sph_reader *rd, const char *name, long long m)
{
    int i;
    for (i = 0; i < rd->nnames; i++)
        if (strcmp(rd->names[i], name) == 0) break;
    if (i == rd->nnames) {
        if (rd->nnames == rd->capnames) {
            rd->capnames = rd->capnames ? 2 * rd->capnames : 8;
            rd->names = err_xrealloc(rd->names, (size_t)rd->capnames * sizeof *rd->names);
        }
        snprintf(rd->names[rd->nnames++], SPH_NAME_MAX, "%s", name);
    }
    for (i = 0; i < rd->nms; i++)
        if (rd->ms[i] == m) return;
    if (rd->nms == rd->capms) {
        rd->capms = rd->capms ? 2 * rd->capms : 16;
        rd->ms = err_xrealloc(rd->ms, (size_t)rd->capms * sizeof *rd->ms);
    }
    rd->ms[rd->nms++] = m;
}

static struct acc *find_acc(struct sph_reader *rd, const char *name, long long m, int *last)
{
    if (*last >= 0 && rd->acc[*last].head.m == m && strcmp(rd->acc[*last].head.source, name) == 0)
        return &rd->acc[*last];
    for (int i = 0; i < rd->nacc; i++)
        if (rd->acc[i].head.m == m && strcmp(rd->acc[i].head.source, name) == 0) {
            *last = i;
            return &rd->acc[i];
        }
    if (rd->nacc == rd->capacc) {
        int cap = rd->capacc ? 2 * rd->capacc : 8;
        rd->acc = err_xrealloc(rd->acc, (size_t)cap * sizeof *rd->acc);
        memset(rd->acc + rd->capacc, 0, (size_t)(cap - rd->capacc) * sizeof *rd->acc);
        rd->capacc = cap;
    }
    *last = rd->nacc;
    struct acc *a = &rd->acc[rd->nacc++];
    memset(&a->head, 0, sizeof a->head);
    a->n = 0;
    return a;
}

static void push_row(struct acc *a, const struct row *r)
{
    if (a->n == a->cap) {
        a->cap = a->cap ? 2 * a->cap : 1024;
        a->rows = err_xrealloc(a->rows, a->cap * sizeof *a->rows);
    }
    a->rows[a->n++] = *r;
}

static int read_state(struct sph_reader *rd, struct sph_state *st, struct err *e)
{
    double v[8];
    for (int c = 0; c < 8; c++)
        if (cached_value(rd, state_cols[c], 0, &v[c], NULL, e)) return -1;
    if (cached_value(rd, C_WP, 1, NULL, &st->wp, e)) return -1;
    st->t_s = v[0], st->x_m = v[1], st->y_m = v[2], st->z_m = v[3];
    st->heading_deg = v[4], st->pitch_deg = v[5], st->gamma_deg = v[6], st->V_mps = v[7];
    return 0;
}

/* Checks one row's values; fills r. */
static int read_values(struct sph_reader *rd, struct row *r, struct err *e)
{
    struct rec_reader *rr = rd->r;
    long line = rec_line(rr);
    r->line = line;
    r->lat = rec_num(rr, rd->h[C_LAT]);
    r->lon = rec_num(rr, rd->h[C_LON]);
    r->p = rec_num(rr, rd->h[C_P]);
    double spl = rec_num(rr, rd->h[C_SPL]);
    if (!(r->lat >= -90 && r->lat <= 90) || !isfinite(r->lon))
        return err_set(e,
                       "%s:%ld: column 'lat_deg'/'lon_deg': direction (%g, %g) is not on the "
                       "sphere (lat -90..90)",
                       rd->file, line, r->lat, r->lon);
    if (!(r->p >= 0) || isinf(r->p))
        return err_set(e, "%s:%ld: column 'p_rms_Pa': %g is not a pressure >= 0", rd->file, line,
                       r->p);
    /* below 1e-15 Pa (-266 dB) a pressure is silence, whatever level a
     * writer clamps it to (hanson writes 20 lg(max(p, 1e-30)/20 uPa)) */
    double want = db_from_prms(r->p);
    int silent = r->p < 1e-15 && spl < -250;
    if (!(want == spl || fabs(want - spl) <= 0.05 || silent))
        return err_set(e, "%s:%ld: column 'spl_dB': %g disagrees with p_rms_Pa %g (%.4g dB)",
                       rd->file, line, spl, r->p, want);
    r->pre = r->pim = 0;
    if (rd->h[C_PRE] >= 0) {
        r->pre = rec_num(rr, rd->h[C_PRE]);
        r->pim = rec_num(rr, rd->h[C_PIM]);
        double mod = hypot(r->pre, r->pim);
        if (!(fabs(mod - r->p) <= 5e-3 * r->p + 1e-300))
            return err_set(e,
                           "%s:%ld: column 'p_re_Pa': the phasor's modulus %g is not "
                           "p_rms_Pa %g",
                           rd->file, line, mod, r->p);
    }
    r->spla = rd->h[C_SPLA] >= 0 ? rec_num(rr, rd->h[C_SPLA]) : 0;
    r->delta = rd->h[C_DELTA] >= 0 ? rec_num(rr, rd->h[C_DELTA]) : 0;
    return 0;
}

/* One row into the current waypoint; *stop is set when it starts the next. */
static int take_row(struct sph_reader *rd, const struct sel *sel, struct sph_state *st, int *nrows,
                    long *first_line, int *last, int *stop, struct err *e)
{
    struct rec_reader *rr = rd->r;
    long line = rec_line(rr);
    struct sph_state now;
    if (read_state(rd, &now, e)) return -1;
    if (*nrows == 0) {
        for (int i = 0; i < rd->nseen; i++)
            if (rd->seen[i] == now.wp)
                return err_set(e,
                               "%s:%ld: waypoint %lld again, after others: a sphere/1 stream "
                               "holds each waypoint's rows together",
                               rd->file, line, now.wp);
        if (rd->nseen == rd->capseen) {
            rd->capseen = rd->capseen ? 2 * rd->capseen : 16;
            rd->seen = err_xrealloc(rd->seen, (size_t)rd->capseen * sizeof *rd->seen);
        }
        rd->seen[rd->nseen++] = now.wp;
        *st = now;
        *first_line = line;
    } else if (now.wp != st->wp) {
        *stop = 1;
        return 0;
    } else {
        double a[8], b[8];
        state_values(st, a);
        state_values(&now, b);
        for (int c = 0; c < 8; c++)
            if (a[c] != b[c] && !(isnan(a[c]) && isnan(b[c])))
                return err_set(e,
                               "%s:%ld: column '%s': %.17g, where waypoint %lld has %.17g "
                               "(line %ld): the waypoint columns are constant within a "
                               "waypoint",
                               rd->file, line, col_names[state_cols[c]], b[c], now.wp, a[c],
                               *first_line);
    }
    (*nrows)++;
    const char *name = rec_text(rr, rd->ci[C_SOURCE], NULL);
    long long m;
    if (cached_value(rd, C_M, 1, NULL, &m, e)) return -1;
    if (strlen(name) >= SPH_NAME_MAX || !*name)
        return err_set(e, "%s:%ld: column 'source': a name of 1 to %d characters", rd->file, line,
                       SPH_NAME_MAX - 1);
    if (m < 0) return err_set(e, "%s:%ld: column 'm': harmonic %lld < 0", rd->file, line, m);
    note_present(rd, name, m);
    if (!selected_int(sel->wp, sel->nwp, now.wp) || !selected_int(sel->m, sel->nm, m) ||
        !selected_source(sel, name))
        return 0;
    double f, radius;
    if (cached_value(rd, C_F, 0, &f, NULL, e) || cached_value(rd, C_RADIUS, 0, &radius, NULL, e))
        return -1;
    if (!(f >= 0) || isinf(f))
        return err_set(e, "%s:%ld: column 'f_Hz': %g is not a frequency", rd->file, line, f);
    if (!(radius > 0) || isinf(radius))
        return err_set(e, "%s:%ld: column 'radius_m': %g is not a radius > 0", rd->file, line,
                       radius);
    struct acc *a = find_acc(rd, name, m, last);
    if (a->n == 0) {
        snprintf(a->head.source, SPH_NAME_MAX, "%s", name);
        a->head.m = m;
        a->head.f_Hz = f;
        a->head.radius_m = radius;
        a->head.file = rd->file;
        a->head.line = line;
    } else if (f != a->head.f_Hz || radius != a->head.radius_m) {
        return err_set(e,
                       "%s:%ld: column '%s': source '%s', harmonic %lld has %.17g here and "
                       "%.17g at line %ld",
                       rd->file, line, f != a->head.f_Hz ? "f_Hz" : "radius_m", name, m,
                       f != a->head.f_Hz ? f : radius,
                       f != a->head.f_Hz ? a->head.f_Hz : a->head.radius_m, a->head.line);
    }
    struct row r;
    if (read_values(rd, &r, e)) return -1;
    push_row(a, &r);
    return 0;
}

/* The selected sources and harmonics must be in the waypoint just read. */
static int check_present(const struct sph_reader *rd, const struct sel *sel,
                         const struct sph_state *st, long line, struct err *e)
{
    for (int i = 0; i < sel->nsource; i++) {
        int found = 0;
        for (int k = 0; k < rd->nnames; k++)
            found |= strcmp(rd->names[k], sel->source[i]) == 0;
        if (!found) {
            char list[512] = "";
            for (int k = 0; k < rd->nnames && strlen(list) < 400; k++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", k ? ", " : "",
                         rd->names[k]);
            return err_set(e, "%s:%ld: waypoint %lld has no source '%s' (it has %s)", rd->file,
                           line, st->wp, sel->source[i], list);
        }
    }
    for (int i = 0; i < sel->nm; i++)
        if (!selected_int(rd->ms, rd->nms, sel->m[i]) || rd->nms == 0)
            return err_set(e, "%s:%ld: waypoint %lld has no harmonic %lld", rd->file, line, st->wp,
                           sel->m[i]);
    return 0;
}

int sphr_next(struct sph_reader *rd, const struct sel *sel, struct sph_set *set, struct err *e)
{
    set_clear(set);
    for (;;) {
        if (rd->ended) return 0;
        struct sph_state st;
        int nrows = 0, last = -1, stop = 0, status = 1;
        long first_line = 0;
        rd->nacc = 0;
        rd->nnames = rd->nms = 0;
        while (!stop) {
            if (rd->pending)
                rd->pending = 0;
            else if ((status = rec_next(rd->r, e)) <= 0)
                break;
            if (take_row(rd, sel, &st, &nrows, &first_line, &last, &stop, e)) return -1;
            if (stop) rd->pending = 1;
        }
        if (status < 0) return -1;
        if (status == 0) rd->ended = 1;
        if (nrows == 0) {
            if (!rd->any)
                return err_set(e, "%s:%ld: no sphere rows: the stream ends after its header",
                               rd->file, rec_line(rd->r));
            return 0;
        }
        rd->any = 1;
        if (!selected_int(sel->wp, sel->nwp, st.wp)) continue;
        if (check_present(rd, sel, &st, first_line, e)) return -1;
        set->st = st;
        set->file = rd->file;
        set->line = first_line;
        for (int i = 0; i < rd->nacc; i++) {
            struct sph *s = set_add(set);
            *s = rd->acc[i].head;
            if (grid_build(s, rd->acc[i].rows, rd->acc[i].n, rd->h[C_PRE] >= 0, rd->h[C_SPLA] >= 0,
                           rd->h[C_DELTA] >= 0, NAN, e))
                return -1;
        }
        return 1;
    }
}

int sphr_check_end(const struct sph_reader *rd, const struct sel *sel, struct err *e)
{
    for (int i = 0; i < sel->nwp; i++)
        if (!selected_int(rd->seen, rd->nseen, sel->wp[i]) || rd->nseen == 0)
            return err_set(e, "%s: no waypoint %lld", rd->file, sel->wp[i]);
    return 0;
}
