/* loads: reading loads/1 rows into waypoints and rotor blocks, with the
 * checks that keep an absurd but well-formed value out of the kernel (it
 * would come out as p_rms_Pa = nan, or be ignored on a later row). */
#include "loads.h"

#include "num.h"
#include "wpgroup.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The columns hanson reads, by name (their units and types are the
 * schema's): the waypoint's, which wpgroup binds first, then the rotor
 * block's, in this order (lib/rec checks a row's fields in the order they
 * were bound, so the first bad field of a row is the one named). */
enum { W_T, W_X, W_Y, W_Z, W_HEAD, W_PITCH, W_GAMMA, W_V, W_RHO, W_C, NWCOL };
static const char *const wp_cols[NWCOL] = {
    [W_T] = "t_s",
    [W_X] = "x_m",
    [W_Y] = "y_m",
    [W_Z] = "z_m",
    [W_HEAD] = "heading_deg",
    [W_PITCH] = "pitch_deg",
    [W_GAMMA] = "gamma_deg",
    [W_V] = "V_mps",
    [W_RHO] = "rho_kgpm3",
    [W_C] = "c_mps",
};
enum {
    C_ROTOR,
    C_BLADES,
    C_R,
    C_HX,
    C_HY,
    C_HZ,
    C_SPIN,
    C_OMEGA,
    C_STATION,
    C_RS,
    C_DR,
    C_CHORD,
    C_TC,
    C_K,
    C_FXR,
    C_FXI,
    C_FPR,
    C_FPI,
    NCOL
};
static const char *const incols[NCOL] = {
    [C_ROTOR] = "rotor",     [C_BLADES] = "blades",
    [C_R] = "R_m",           [C_HX] = "hub_x_m",
    [C_HY] = "hub_y_m",      [C_HZ] = "hub_z_m",
    [C_SPIN] = "spin",       [C_OMEGA] = "omega_radps",
    [C_STATION] = "station", [C_RS] = "r_m",
    [C_DR] = "dr_m",         [C_CHORD] = "chord_m",
    [C_TC] = "tc",           [C_K] = "k",
    [C_FXR] = "fx_re_Npm",   [C_FXI] = "fx_im_Npm",
    [C_FPR] = "fphi_re_Npm", [C_FPI] = "fphi_im_Npm",
};

/* What every waypoint of a stream shares with its first: its rotors (by
 * name), and each rotor's number of stations and of load harmonics. */
struct shape_rotor {
    char name[64];
    int n, K;
};

struct loads_reader {
    struct rec_reader *r;
    struct wpgroup g;
    int h[NCOL];
    struct waypoint w;
    long nwp;           /* waypoints returned */
    long long first_wp; /* the first waypoint's shape */
    long first_line;
    int first_nrot;
    struct shape_rotor *first;
};

/* "who: column name = here, first on the first row of what (line)"; no
 * line if it is 0. */
/* "who: column name = here, first on the first row of what (line)"; no
 * line if it is 0. */
static int disagree(const struct rec_reader *r, const char *who, int col, double here, double first,
                    const char *what, long line, struct err *e)
{
    char a[NUM_BUFSIZE], b[NUM_BUFSIZE], at[32] = "";
    num_format_double(here, a);
    num_format_double(first, b);
    if (line > 0) snprintf(at, sizeof at, " (line %ld)", line);
    return err_set(e, "%s:%ld: %s: column %s = %s here, %s on the first row of the %s%s",
                   rec_filename(r), rec_line(r), who, incols[col], a, b, what, at);
}

/* A new waypoint from its first row (wpgroup has its columns).  They are in
 * their ranges, the schema's (lib/rec checks them as it reads: V_mps in
 * [0, c_mps)). */
static void begin_waypoint(struct waypoint *w, const struct wpgroup *g, const char *file)
{
    w->file = file;
    w->wp = g->wp, w->line = g->line;
    const double *v = g->v;
    w->t = v[W_T], w->x = v[W_X], w->y = v[W_Y], w->z = v[W_Z], w->heading = v[W_HEAD];
    w->pitch = v[W_PITCH], w->gamma = v[W_GAMMA], w->V = v[W_V], w->rho = v[W_RHO];
    w->c = v[W_C];
    w->nrot = 0; /* the rotor blocks are kept, with their arrays, for the next */
}

/* A new rotor block from the rotor's first row in the waypoint. */
static int begin_rotor(struct rotor_block *b, const struct waypoint *w, const struct rec_reader *r,
                       const int *h, const char *name, struct err *e)
{
    const char *f = rec_filename(r);
    long line = rec_line(r);
    b->n = 0; /* its arrays are kept */
    snprintf(b->name, sizeof b->name, "%s", name);
    b->line = line;
    b->K = 0;
    char who[96];
    snprintf(who, sizeof who, "rotor '%s'", name);
    /* blades, spin, R, Omega and the hub in the schema's ranges */
    b->B = (int)rec_int(r, h[C_BLADES]), b->spin = (int)rec_int(r, h[C_SPIN]);
    b->R = rec_num(r, h[C_R]);
    b->omega = rec_num(r, h[C_OMEGA]);
    b->hx = rec_num(r, h[C_HX]), b->hy = rec_num(r, h[C_HY]), b->hz = rec_num(r, h[C_HZ]);
    if (!(b->omega * b->R / w->c < 1))
        return err_set(e,
                       "%s:%ld: %s: tip Mach number %.3g >= 1: the formulation is "
                       "subsonic",
                       f, line, who, b->omega * b->R / w->c);
    return 0;
}

/* A later row of the rotor: the same constants as its first. */
static int same_rotor(const struct rotor_block *b, const struct rec_reader *r, const int *h,
                      struct err *e)
{
    const int col[] = {C_BLADES, C_SPIN, C_R, C_OMEGA, C_HX, C_HY, C_HZ};
    const double first[] = {b->B, b->spin, b->R, b->omega, b->hx, b->hy, b->hz};
    for (int i = 0; i < (int)(sizeof col / sizeof *col); i++) {
        double x = i < 2 ? (double)rec_int(r, h[col[i]]) : rec_num(r, h[col[i]]);
        if (x != first[i]) {
            char who[96];
            snprintf(who, sizeof who, "rotor '%s'", b->name);
            return disagree(r, who, col[i], x, first[i], "rotor in its waypoint", b->line, e);
        }
    }
    return 0;
}

/* Room for station s (< MAX_STATIONS) of b. */
static void reserve_station(struct rotor_block *b, int s)
{
    if (s < b->cap) return;
    int cap = b->cap ? 2 * b->cap : 64;
    while (cap <= s)
        cap *= 2;
    size_t n = (size_t)cap, nk = n * LOADS_NK;
    b->r = err_xrealloc(b->r, sizeof *b->r * n), b->dr = err_xrealloc(b->dr, sizeof *b->dr * n);
    b->chord = err_xrealloc(b->chord, sizeof *b->chord * n);
    b->tc = err_xrealloc(b->tc, sizeof *b->tc * n);
    b->fx = err_xrealloc(b->fx, sizeof *b->fx * nk);
    b->fphi = err_xrealloc(b->fphi, sizeof *b->fphi * nk);
    b->have = err_xrealloc(b->have, sizeof *b->have * nk);
    b->cap = cap;
}

/* The k = 0 row of station s: its strip, r increasing (r inside (0, R),
 * chord and dr in (0, R] by the schema). */
static int add_station(struct rotor_block *b, const struct rec_reader *r, const int *h, long long s,
                       const char *who, struct err *e)
{
    const char *f = rec_filename(r);
    long line = rec_line(r);
    if (s != b->n)
        return err_set(e,
                       "%s:%ld: %s: station %lld where %d was expected (stations in order "
                       "from 0)",
                       f, line, who, s, b->n);
    double rr = rec_num(r, h[C_RS]), dr = rec_num(r, h[C_DR]), ch = rec_num(r, h[C_CHORD]);
    if (b->n && !(rr > b->r[b->n - 1]))
        return err_set(e, "%s:%ld: %s: column r_m = %g m: r must increase (%g m at station %d)", f,
                       line, who, rr, b->r[b->n - 1], b->n - 1);
    reserve_station(b, (int)s);
    b->r[s] = rr, b->dr[s] = dr, b->chord[s] = ch, b->tc[s] = rec_num(r, h[C_TC]);
    memset(b->have + s * LOADS_NK, 0, LOADS_NK * sizeof *b->have);
    b->n++;
    return 0;
}

/* The rotor block of the row's rotor: found, or begun at its first row. */
static int rotor_of(struct waypoint *w, const struct rec_reader *r, const int *h,
                    struct rotor_block **out, struct err *e)
{
    const char *name = rec_str(r, h[C_ROTOR]);
    for (int i = 0; i < w->nrot; i++)
        if (strcmp(w->rot[i].name, name) == 0) {
            *out = &w->rot[i];
            return same_rotor(*out, r, h, e);
        }
    if (w->nrot == MAX_ROTORS)
        return err_set(e, "%s:%ld: more than %d rotors at a waypoint", rec_filename(r), rec_line(r),
                       MAX_ROTORS);
    if (w->nrot == w->cap) { /* new blocks empty, later ones keep their arrays */
        int cap = w->cap ? 2 * w->cap : 4;
        w->rot = err_xrealloc(w->rot, sizeof *w->rot * cap);
        memset(w->rot + w->cap, 0, sizeof *w->rot * (cap - w->cap));
        w->cap = cap;
    }
    *out = &w->rot[w->nrot];
    if (begin_rotor(*out, w, r, h, name, e)) return -1;
    w->nrot++;
    return 0;
}

/* Adds the reader's current row, of waypoint w, to its rotor block. */
static int add_row(struct waypoint *w, const struct rec_reader *r, const int *h, struct err *e)
{
    const char *f = rec_filename(r);
    long line = rec_line(r);
    struct rotor_block *b = NULL;
    if (rotor_of(w, r, h, &b, e)) return -1;
    long long s = rec_int(r, h[C_STATION]), k = rec_int(r, h[C_K]);
    if (s < 0 || s >= MAX_STATIONS || k < 0 || k > MAX_K)
        return err_set(e, "%s:%ld: station %lld or harmonic %lld out of range (0..%d, 0..%d)", f,
                       line, s, k, MAX_STATIONS - 1, MAX_K);
    char who[128];
    snprintf(who, sizeof who, "rotor '%s', station %lld", b->name, s);
    if (k == 0) {
        if (add_station(b, r, h, s, who, e)) return -1;
    } else if (s >= b->n) {
        return err_set(e, "%s:%ld: %s: harmonic %lld before its k = 0 row", f, line, who, k);
    } else {
        /* the strip is repeated on every harmonic's row: the same as at k = 0 */
        const int col[] = {C_RS, C_DR, C_CHORD, C_TC};
        const double first[] = {b->r[s], b->dr[s], b->chord[s], b->tc[s]};
        for (int i = 0; i < 4; i++)
            if (rec_num(r, h[col[i]]) != first[i])
                return disagree(r, who, col[i], rec_num(r, h[col[i]]), first[i], "station (k = 0)",
                                0, e);
        if (b->have[s * LOADS_NK + k])
            return err_set(e, "%s:%ld: %s: harmonic k = %lld repeats", f, line, who, k);
    }
    size_t sk = (size_t)s * LOADS_NK + (size_t)k;
    b->fx[sk] = rec_num(r, h[C_FXR]) + I * rec_num(r, h[C_FXI]);
    b->fphi[sk] = rec_num(r, h[C_FPR]) + I * rec_num(r, h[C_FPI]);
    b->have[sk] = 1;
    if (k > b->K) b->K = (int)k;
    return 0;
}

/* The first waypoint's rotors, stations and harmonics kept. */
static void keep_shape(struct loads_reader *ld)
{
    const struct waypoint *w = &ld->w;
    ld->first_wp = w->wp, ld->first_line = w->line, ld->first_nrot = w->nrot;
    ld->first = err_xrealloc(NULL, sizeof *ld->first * (w->nrot ? w->nrot : 1));
    for (int i = 0; i < w->nrot; i++) {
        snprintf(ld->first[i].name, sizeof ld->first[i].name, "%s", w->rot[i].name);
        ld->first[i].n = w->rot[i].n, ld->first[i].K = w->rot[i].K;
    }
}

/* 0 if a later waypoint has the first one's shape; else -1 with e naming
 * the file, its line and what differs. */
static int same_shape(const struct loads_reader *ld, struct err *e)
{
    const struct waypoint *w = &ld->w;
    const char *file = w->file;
    char first[96];
    snprintf(first, sizeof first, "waypoint %lld (line %ld)", ld->first_wp, ld->first_line);
    for (int i = 0; i < ld->first_nrot; i++) {
        const struct shape_rotor *s = &ld->first[i];
        const struct rotor_block *b = NULL;
        for (int j = 0; j < w->nrot && !b; j++)
            if (strcmp(w->rot[j].name, s->name) == 0) b = &w->rot[j];
        if (!b)
            return err_set(e, "%s:%ld: waypoint %lld lacks rotor '%s', which %s has", file, w->line,
                           w->wp, s->name, first);
        if (b->n != s->n || b->K != s->K)
            return err_set(e,
                           "%s:%ld: waypoint %lld, rotor '%s': %d stations and %d harmonics, "
                           "%d and %d in %s",
                           file, b->line, w->wp, b->name, b->n, b->K, s->n, s->K, first);
    }
    if (w->nrot != ld->first_nrot)
        return err_set(e, "%s:%ld: waypoint %lld has %d rotors, %s has %d", file, w->line, w->wp,
                       w->nrot, first, ld->first_nrot);
    return 0;
}

struct loads_reader *loads_open(struct rec_reader *r, struct err *e)
{
    struct loads_reader *ld = err_xrealloc(NULL, sizeof *ld);
    *ld = (struct loads_reader){.r = r};
    if (wpgroup_bind(&ld->g, r, wp_cols, NWCOL, NULL, e) ||
        rec_bind_fields(r, incols, NCOL, REC_REQUIRED, ld->h, e)) {
        wpgroup_free(&ld->g);
        free(ld);
        return NULL;
    }
    return ld;
}

int loads_next(struct loads_reader *ld, const struct waypoint **w, struct err *e)
{
    int st;
    while ((st = wpgroup_next(&ld->g, e)) > 0) {
        if (st == WPGROUP_END) {
            if (ld->nwp == 0)
                keep_shape(ld);
            else if (same_shape(ld, e))
                return -1;
            ld->nwp++;
            *w = &ld->w;
            return 1;
        }
        if (st == WPGROUP_BEGIN) begin_waypoint(&ld->w, &ld->g, rec_filename(ld->r));
        if (add_row(&ld->w, ld->r, ld->h, e)) return -1;
    }
    return st;
}

long loads_next_line(const struct loads_reader *ld)
{
    return ld->g.next_line;
}

void loads_close(struct loads_reader *ld)
{
    if (!ld) return;
    for (int i = 0; i < ld->w.cap; i++) {
        struct rotor_block *b = &ld->w.rot[i];
        free(b->r), free(b->dr), free(b->chord), free(b->tc);
        free(b->fx), free(b->fphi), free(b->have);
    }
    free(ld->w.rot);
    free(ld->first);
    wpgroup_free(&ld->g);
    free(ld);
}
