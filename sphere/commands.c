/* commands: the subcommands' loops over waypoints.  See commands.h. */
#include "commands.h"

#include "output.h"

#include "combine.h"
#include "err.h"
#include "rec.h"
#include "reduce.h"
#include "render.h"
#include "weight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- select, weight, resample: sphere by sphere ---- */

static void run_each(const struct options *o, const char *file)
{
    struct sph_reader *rd = open_input(file);
    char *hist = o->cmd == CMD_RESAMPLE && o->radius_given ? history_with_air(o) : NULL;
    struct out out;
    out_init(&out, o, &rd, 1, hist);
    struct sph_set set;
    set_init(&set);
    struct err e;
    while (next_set(rd, &o->sel, &set)) {
        for (int i = 0; i < set.n; i++) {
            struct sph *s = &set.s[i];
            if (o->cmd == CMD_WEIGHT) die_if(weight_sphere(s, &e), &e);
            if (o->cmd != CMD_RESAMPLE) continue;
            if (o->rotate_given) resample_rotate(s, o->rotate);
            if (o->step_given) {
                struct sph g;
                resample_grid(&g, s, (int)lround(180 / o->step) + 1, (int)lround(360 / o->step));
                sph_free(s);
                *s = g;
            }
            if (o->radius_given) die_if(resample_radius(s, o->radius, &o->air, &e), &e);
        }
        if (o->cmd == CMD_RESAMPLE && o->heading_given) set.st.heading_deg = o->heading;
        out_set(&out, &set, flags_of(&set) | (o->cmd == CMD_WEIGHT ? W_SPLA : 0));
    }
    out_close(&out);
    set_free(&set);
    sphr_close(rd);
    free(hist);
}

/* ---- oaspl ---- */

static void run_oaspl(const struct options *o, const char *file)
{
    struct sph_reader *rd = open_input(file);
    struct out out;
    out_init(&out, o, &rd, 1, NULL);
    struct sph_set set, res;
    set_init(&set);
    set_init(&res);
    const struct sph **group = NULL;
    struct err e;
    while (next_set(rd, &o->sel, &set)) {
        set_clear(&res);
        res.st = set.st;
        group = err_xrealloc(group, (size_t)set.n * sizeof *group);
        for (int i = 0; i < set.n; i++) {
            int seen = 0;
            for (int k = 0; k < res.n; k++)
                seen |= strcmp(res.s[k].source, set.s[i].source) == 0;
            if (seen) continue;
            int n = 0;
            for (int j = i; j < set.n; j++)
                if (strcmp(set.s[j].source, set.s[i].source) == 0) group[n++] = &set.s[j];
            die_if(overall_spheres(set_add(&res), group, n, &e), &e);
        }
        out_set(&out, &res, W_SPLA);
    }
    out_close(&out);
    free(group);
    set_free(&set);
    set_free(&res);
    sphr_close(rd);
}

/* ---- spectrum ---- */

static void run_spectrum(const struct options *o, const char *file)
{
    struct sph_reader *rd = open_input(file);
    struct out out;
    out_init(&out, o, &rd, 1, NULL);
    struct sph_set set;
    set_init(&set);
    struct err e;
    out_open(&out, W_SPLA);
    while (next_set(rd, &o->sel, &set))
        for (int d = 0; d < o->ndirs; d++)
            for (int i = 0; i < set.n; i++) {
                const struct sph *s = &set.s[i];
                double lat = o->dirs[d][0], lon = o->dirs[d][1];
                double p = sqrt(sph_sample_p2(s, lat, lon));
                double spla = s->m      ? db_from_prms(p) + weight_a_dB(s->f_Hz)
                              : s->spla ? sph_sample(s->spla, s->nlat, s->nlon, lat, lon, 1)
                                        : NAN;
                if (isnan(spla))
                    err_die(EXIT_DATA, "%s:%ld: source '%s': an overall level without spla_dBA",
                            s->file, s->line, s->source);
                die_if(sphw_row(out.w, &set.st, s, lat, lon, p, 0, 0, spla, 0, &e), &e);
            }
    out_close(&out);
    set_free(&set);
    sphr_close(rd);
}

/* ---- stats ---- */

/* The spherestats/1 columns, then one a region. */
enum {
    S_WP,
    S_T,
    S_SOURCE,
    S_M,
    S_F,
    S_RADIUS,
    S_VALUE,
    S_LMIN,
    S_LMIN_LAT,
    S_LMIN_LON,
    S_LMAX,
    S_LMAX_LAT,
    S_LMAX_LON,
    S_LMEAN,
    S_LW,
    S_DI,
    NSTAT
};
static const char *const stat_names[NSTAT] = {
    "wp",           "t_s",          "source",  "m",
    "f_Hz",         "radius_m",     "value",   "lmin_dB",
    "lmin_lat_deg", "lmin_lon_deg", "lmax_dB", "lmax_lat_deg",
    "lmax_lon_deg", "lmean_dB",     "lw_dB",   "di_dB"};

/* The spherestats/1 writer, its columns in c[] (NSTAT, then the nrg
 * regions'), begun. */
static struct rec_writer *stats_writer(const struct options *o, struct sph_reader *rd,
                                       const struct region *rg, int nrg, int *c)
{
    struct err e;
    struct rec_writer *w =
        rec_writer_new(stdout, "standard output", "spherestats/1", (enum rec_header)o->header_mode);
    for (int k = 0; k < NSTAT; k++)
        die_if((c[k] = rec_w_schema_col(w, stat_names[k], &e)) < 0, &e);
    for (int q = 0; q < nrg; q++) {
        char col[48];
        snprintf(col, sizeof col, "%.31s_dB", rg[q].name);
        char desc[160];
        snprintf(desc, sizeof desc, "%s mean level in region %.31s: lat %g..%g, lon %g..%g",
                 o->value == V_DELTA ? "arithmetic" : "energy", rg[q].name, rg[q].lat0, rg[q].lat1,
                 rg[q].lon0, rg[q].lon1);
        if (rec_w_find(w, col) >= 0)
            err_die(EXIT_USAGE, "--region %s: a region of that name is given already", rg[q].name);
        c[NSTAT + q] = rec_w_col(w, col, "dB", "float64", desc);
    }
    char *hist = history_with_air(o);
    struct rec_reader *in = sphr_rec(rd);
    history_of(w, &in, 1, hist);
    die_if(rec_w_begin(w, &e), &e);
    free(hist);
    return w;
}

/* The row of sphere s's statistics r. */
static void stats_row(struct rec_writer *w, const int *c, const struct options *o,
                      const struct sph_set *set, const struct sph *s, const struct sph_stats *r,
                      int nrg)
{
    rec_w_int(w, c[S_WP], set->st.wp);
    rec_w_num(w, c[S_T], set->st.t_s);
    rec_w_str(w, c[S_SOURCE], s->source);
    rec_w_int(w, c[S_M], s->m);
    rec_w_num(w, c[S_F], s->f_Hz);
    rec_w_num(w, c[S_RADIUS], s->radius_m);
    rec_w_str(w, c[S_VALUE], sph_value_name(o->value));
    double v[NSTAT] = {[S_LMIN] = r->lmin,
                       [S_LMIN_LAT] = r->lmin_lat,
                       [S_LMIN_LON] = r->lmin_lon,
                       [S_LMAX] = r->lmax,
                       [S_LMAX_LAT] = r->lmax_lat,
                       [S_LMAX_LON] = r->lmax_lon,
                       [S_LMEAN] = r->lmean,
                       [S_LW] = r->lw,
                       [S_DI] = r->di};
    for (int k = S_LMIN; k < NSTAT; k++)
        rec_w_num(w, c[k], v[k]);
    for (int q = 0; q < nrg; q++)
        rec_w_num(w, c[NSTAT + q], r->region[q]);
}

static void run_stats(const struct options *o, const char *file)
{
    struct sph_reader *rd = open_input(file);
    struct region rg[MAX_REGIONS];
    int nrg = 0;
    rg[nrg++] = region_F;
    rg[nrg++] = region_R;
    for (int i = 0; i < o->nregions && nrg < MAX_REGIONS; i++)
        rg[nrg++] = o->regions[i];
    int c[NSTAT + MAX_REGIONS];
    struct rec_writer *w = stats_writer(o, rd, rg, nrg, c);
    struct err e;
    double rhoc = air_rho(&o->air) * air_c(&o->air);
    struct sph_set set;
    set_init(&set);
    double *L = NULL;
    while (next_set(rd, &o->sel, &set))
        for (int i = 0; i < set.n; i++) {
            const struct sph *s = &set.s[i];
            L = err_xrealloc(L, sph_ndir(s) * sizeof *L);
            die_if(sph_levels(s, o->value, L, &e), &e);
            struct sph_stats r;
            if (sphere_stats(L, s->nlat, s->nlon, s->radius_m, rhoc, o->value != V_DELTA, rg, nrg,
                             &r, &e))
                err_die(EXIT_DATA, "%s:%ld: waypoint %lld, source '%s', harmonic %lld: %s", s->file,
                        s->line, set.st.wp, s->source, s->m, e.msg);
            stats_row(w, c, o, &set, s, &r, nrg);
            die_if(rec_w_row(w, &e), &e);
        }
    die_if(rec_w_end(w, &e), &e);
    free(L);
    set_free(&set);
    sphr_close(rd);
}

/* ---- sum ---- */

/* Every (file, source) of the waypoint must hold the same harmonics. */
static void check_harmonics(const struct sph_set *sets, int nin)
{
    const struct sph *ref = NULL;
    for (int a = 0; a < nin; a++)
        for (int i = 0; i < sets[a].n; i++) {
            const struct sph *s = &sets[a].s[i];
            if (!ref) ref = s;
            /* each harmonic of any unit is in every unit */
            for (int b = 0; b < nin; b++)
                for (int j = 0; j < sets[b].n; j++) {
                    const struct sph *u = &sets[b].s[j];
                    int found = 0;
                    for (int k = 0; k < sets[b].n && !found; k++)
                        found =
                            sets[b].s[k].m == s->m && strcmp(sets[b].s[k].source, u->source) == 0;
                    if (!found)
                        err_die(EXIT_DATA,
                                "%s:%ld: waypoint %lld, source '%s' has no harmonic "
                                "%lld, which %s:%ld (source '%s') has: the spheres "
                                "of a sum must hold the same harmonics",
                                u->file, u->line, sets[b].st.wp, u->source, s->m, s->file, s->line,
                                s->source);
                }
        }
}

static void run_sum(const struct options *o, char *const *files, int nin)
{
    struct sph_reader *rd[64];
    struct sph_set sets[64], res;
    for (int a = 0; a < nin; a++) {
        rd[a] = open_input(files[a]);
        set_init(&sets[a]);
    }
    set_init(&res);
    struct out out;
    out_init(&out, o, rd, nin, NULL);
    const char *name = o->name ? o->name : o->coherent ? "coherent" : "all";
    const struct sph **group = NULL;
    struct err e;
    for (;;) {
        int got = 0;
        for (int a = 0; a < nin; a++)
            got += next_set(rd[a], &o->sel, &sets[a]);
        if (got == 0) break;
        int r0 = 0;
        while (!sets[r0].n)
            r0++;
        const struct sph_set *ref = &sets[r0];
        for (int a = 0; a < nin; a++) {
            if (!sets[a].n)
                err_die(EXIT_DATA, "%s: the stream ends before %s's waypoint %lld",
                        sphr_file(rd[a]), ref->file, ref->st.wp);
            if (sets[a].st.wp != ref->st.wp || fabs(sets[a].st.t_s - ref->st.t_s) > 1e-6)
                err_die(EXIT_DATA,
                        "%s:%ld: waypoint %lld at t = %g s, where %s:%ld has "
                        "waypoint %lld at t = %g s: a sum adds spheres of one "
                        "waypoint",
                        sets[a].file, sets[a].line, sets[a].st.wp, sets[a].st.t_s, ref->file,
                        ref->line, ref->st.wp, ref->st.t_s);
        }
        check_harmonics(sets, nin);
        set_clear(&res);
        res.st = sets[0].st;
        int total = 0;
        for (int a = 0; a < nin; a++)
            total += sets[a].n;
        group = err_xrealloc(group, (size_t)total * sizeof *group);
        /* one sum a harmonic, in the order of the first input */
        for (int i = 0; i < sets[0].n; i++) {
            long long m = sets[0].s[i].m;
            int done = 0;
            for (int k = 0; k < res.n; k++)
                done |= res.s[k].m == m;
            if (done) continue;
            int n = 0;
            for (int a = 0; a < nin; a++)
                for (int j = 0; j < sets[a].n; j++)
                    if (sets[a].s[j].m == m) group[n++] = &sets[a].s[j];
            for (int k = 1; k < n && !o->coherent; k++)
                if (fabs(group[k]->f_Hz - group[0]->f_Hz) > 1e-9 * group[0]->f_Hz)
                    err_warn("%s:%ld: harmonic %lld is at %g Hz here and %g Hz in %s:%ld; the "
                             "sum keeps %g Hz",
                             group[k]->file, group[k]->line, m, group[k]->f_Hz, group[0]->f_Hz,
                             group[0]->file, group[0]->line, group[0]->f_Hz);
            die_if(sum_spheres(set_add(&res), group, n, o->coherent, name, &e), &e);
        }
        out_set(&out, &res, flags_of(&res));
    }
    out_close(&out);
    free(group);
    for (int a = 0; a < nin; a++) {
        set_free(&sets[a]);
        sphr_close(rd[a]);
    }
    set_free(&res);
}

/* ---- diff ---- */

static void run_diff(const struct options *o, char *const *files)
{
    struct sph_reader *rd[2] = {open_input(files[0]), open_input(files[1])};
    struct sph_set a, b, res;
    set_init(&a);
    set_init(&b);
    set_init(&res);
    struct out out;
    out_init(&out, o, rd, 2, NULL);
    enum sph_value v = o->value_given ? o->value : V_SPL;
    struct err e;
    for (;;) {
        int ga = next_set(rd[0], &o->sel, &a), gb = next_set(rd[1], &o->sel, &b);
        if (!ga && !gb) break;
        if (ga != gb)
            err_die(EXIT_DATA, "%s: the stream ends before %s's waypoint %lld",
                    ga ? files[1] : files[0], ga ? a.file : b.file, ga ? a.st.wp : b.st.wp);
        set_clear(&res);
        res.st = a.st;
        for (int i = 0; i < a.n; i++) {
            const struct sph *sa = &a.s[i], *sb = NULL;
            if (a.n == 1 && b.n == 1) sb = &b.s[0];
            for (int j = 0; j < b.n && !sb; j++)
                if (b.s[j].m == sa->m && strcmp(b.s[j].source, sa->source) == 0) sb = &b.s[j];
            if (!sb)
                err_die(EXIT_DATA,
                        "%s:%ld: waypoint %lld, source '%s', harmonic %lld has no "
                        "counterpart in %s's waypoint %lld",
                        sa->file, sa->line, a.st.wp, sa->source, sa->m, b.file, b.st.wp);
            die_if(diff_spheres(set_add(&res), sa, sb, v, &e), &e);
        }
        if (b.n > a.n)
            err_die(EXIT_DATA, "%s:%ld: waypoint %lld holds %d spheres, %s's waypoint %lld %d",
                    b.file, b.line, b.st.wp, b.n, a.file, a.st.wp, a.n);
        out_set(&out, &res, flags_of(&res));
    }
    out_close(&out);
    set_free(&a);
    set_free(&b);
    set_free(&res);
    sphr_close(rd[0]);
    sphr_close(rd[1]);
}

/* ---- export ---- */

/* The history of an input and this run's line, one a line. */
static char *history_text(struct rec_reader *in, const char *line)
{
    size_t n = strlen(line) + 2;
    for (int i = 0; i < rec_nhistory(in); i++)
        n += strlen(rec_history(in, i)) + 1;
    char *h = err_xrealloc(NULL, n), *p = h;
    for (int i = 0; i < rec_nhistory(in); i++)
        p += sprintf(p, "%s\n", rec_history(in, i));
    strcpy(p, line);
    return h;
}

static void run_export(const struct options *o, const char *file)
{
    struct sph_reader *rd = open_input(file);
    struct sph_set set;
    set_init(&set);
    int bands[64], nbands = 0, id = o->dir_id, first = 1;
    struct export_opts ex = o->ex;
    char *hist = history_text(sphr_rec(rd), o->history);
    ex.history = hist;
    struct err e;
    while (next_set(rd, &o->sel, &set)) {
        if (o->format == FORMAT_NM) {
            if (first) {
                die_if(export_nm_header(stdout, &set, &ex, bands, &nbands, &e), &e);
                for (int i = 0; i < set.n; i++) {
                    int b = band_index(set.s[i].f_Hz, 0);
                    if (b < -4 || b > 3)
                        err_warn("%s:%ld: harmonic %lld (%g Hz) is outside NoiseModelling's "
                                 "octave bands 63 Hz .. 8 kHz: counted in the %s band",
                                 set.s[i].file, set.s[i].line, set.s[i].m, set.s[i].f_Hz,
                                 b < -4 ? "63 Hz" : "8 kHz");
                }
            }
            die_if(export_nm_set(stdout, &set, id++, bands, nbands, &ex, &e), &e);
        } else {
            if (first) {
                nbands = export_hemi_bands(&set, bands, 64, &e);
                die_if(nbands < 0, &e);
                export_hemi_header(stdout, bands, nbands, &ex);
            }
            die_if(export_hemi_set(stdout, &set, bands, nbands, &ex, &e), &e);
        }
        first = 0;
    }
    free(hist);
    set_free(&set);
    sphr_close(rd);
}

/* ---- import ---- */

static void run_import(const struct options *o, const char *file)
{
    struct sph_set set;
    set_init(&set);
    struct rec_reader *r;
    struct err e;
    struct sph *s = set_add(&set);
    if (import_table(file, &o->imp, s, &r, &e)) err_die(EXIT_DATA, "%s", e.msg);
    set.st = o->imp.st;
    struct sph_writer *w = sphw_open(stdout, o->header_mode, 0, &r, r ? 1 : 0, o->history, &e);
    if (!w) err_die(EXIT_DATA, "%s", e.msg);
    die_if(sphw_set(w, &set, &e), &e);
    die_if(sphw_close(w, &e), &e);
    rec_close(r);
    set_free(&set);
}

void run_command(const struct options *o, char *const *files, int n)
{
    static char *stdin_name[] = {"-"};
    double t0 = now_s();
    if (n == 0) {
        files = stdin_name;
        n = 1;
    }
    switch (o->cmd) {
    case CMD_SELECT:
    case CMD_WEIGHT:
    case CMD_RESAMPLE:
    case CMD_PNG: run_each(o, files[0]); break;
    case CMD_OASPL: run_oaspl(o, files[0]); break;
    case CMD_SPECTRUM: run_spectrum(o, files[0]); break;
    case CMD_STATS: run_stats(o, files[0]); break;
    case CMD_SUM: run_sum(o, files, n); break;
    case CMD_DIFF: run_diff(o, files); break;
    case CMD_EXPORT: run_export(o, files[0]); break;
    case CMD_IMPORT: run_import(o, files[0]); break;
    case NCMD: break;
    }
    double all = now_s() - t0;
    err_info("%.4f s: reading %.4f s, computing %.4f s, writing %.4f s, drawing %.4f s", all,
             out_spent.read, all - out_spent.read - out_spent.write - out_spent.draw,
             out_spent.write, out_spent.draw);
}
