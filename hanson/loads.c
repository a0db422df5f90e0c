/* loads: reading loads/1 rows into waypoints and rotor blocks, with the
 * checks that keep an absurd but well-formed value out of the kernel (it
 * would come out as p_rms_Pa = nan, or be ignored on a later row). */
#include "loads.h"

#include "num.h"

#include <stdio.h>
#include <string.h>

static const struct {
    const char *name, *unit;
    enum rec_type type;
} incols[NCOL] = {
    {"wp", "", REC_INT64},
    {"t_s", "s", REC_FLOAT64},
    {"x_m", "m", REC_FLOAT64},
    {"y_m", "m", REC_FLOAT64},
    {"z_m", "m", REC_FLOAT64},
    {"heading_deg", "deg", REC_FLOAT64},
    {"pitch_deg", "deg", REC_FLOAT64},
    {"gamma_deg", "deg", REC_FLOAT64},
    {"V_mps", "m/s", REC_FLOAT64},
    {"rho_kgpm3", "kg/m3", REC_FLOAT64},
    {"c_mps", "m/s", REC_FLOAT64},
    {"rotor", "", REC_STRING},
    {"blades", "", REC_INT64},
    {"R_m", "m", REC_FLOAT64},
    {"hub_x_m", "m", REC_FLOAT64},
    {"hub_y_m", "m", REC_FLOAT64},
    {"hub_z_m", "m", REC_FLOAT64},
    {"spin", "", REC_INT64},
    {"omega_radps", "rad/s", REC_FLOAT64},
    {"station", "", REC_INT64},
    {"r_m", "m", REC_FLOAT64},
    {"dr_m", "m", REC_FLOAT64},
    {"chord_m", "m", REC_FLOAT64},
    {"tc", "", REC_FLOAT64},
    {"k", "", REC_INT64},
    {"fx_re_Npm", "N/m", REC_FLOAT64},
    {"fx_im_Npm", "N/m", REC_FLOAT64},
    {"fphi_re_Npm", "N/m", REC_FLOAT64},
    {"fphi_im_Npm", "N/m", REC_FLOAT64},
};

int loads_bind(struct rec_reader *r, int *h, struct err *e)
{
    for (int k = 0; k < NCOL; k++)
        if (rec_bind(r, incols[k].name, incols[k].unit, incols[k].type, REC_REQUIRED, &h[k], e))
            return -1;
    return 0;
}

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
                   rec_filename(r), rec_line(r), who, incols[col].name, a, b, what, at);
}

/* A new waypoint from its first row.  Its columns are in their ranges, the
 * schema's (lib/rec checks them as it reads: V_mps in [0, c_mps)). */
static int begin_waypoint(struct waypoint *w, const struct rec_reader *r, const int *h,
                          struct err *e)
{
    w->wp = rec_int(r, h[C_WP]);
    w->line = rec_line(r);
    w->t = rec_num(r, h[C_T]), w->x = rec_num(r, h[C_X]), w->y = rec_num(r, h[C_Y]);
    w->z = rec_num(r, h[C_Z]), w->heading = rec_num(r, h[C_HEAD]);
    w->pitch = rec_num(r, h[C_PITCH]), w->gamma = rec_num(r, h[C_GAMMA]);
    w->V = rec_num(r, h[C_V]), w->rho = rec_num(r, h[C_RHO]), w->c = rec_num(r, h[C_C]);
    return 0;
}

/* A later row of the waypoint: the same waypoint columns as its first. */
static int same_waypoint(const struct waypoint *w, const struct rec_reader *r, const int *h,
                         struct err *e)
{
    const double first[] = {w->t,     w->x,     w->y, w->z,   w->heading,
                            w->pitch, w->gamma, w->V, w->rho, w->c};
    for (int c = C_T; c <= C_C; c++) {
        double x = rec_num(r, h[c]);
        if (x != first[c - C_T]) {
            char who[64];
            snprintf(who, sizeof who, "waypoint %lld", w->wp);
            return disagree(r, who, c, x, first[c - C_T], "waypoint", w->line, e);
        }
    }
    return 0;
}

/* A new rotor block from the rotor's first row in the waypoint. */
static int begin_rotor(struct rotor_block *b, const struct waypoint *w, const struct rec_reader *r,
                       const int *h, const char *name, struct err *e)
{
    const char *f = rec_filename(r);
    long line = rec_line(r);
    b->n = 0; /* the block is not cleared: its station arrays are large */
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
    b->r[s] = rr, b->dr[s] = dr, b->chord[s] = ch, b->tc[s] = rec_num(r, h[C_TC]);
    memset(b->have[s], 0, sizeof b->have[s]);
    b->n++;
    return 0;
}

int loads_add_row(struct waypoint *w, const struct rec_reader *r, const int *h, struct err *e)
{
    const char *f = rec_filename(r);
    long line = rec_line(r);
    if (w->nrot == 0 ? begin_waypoint(w, r, h, e) : same_waypoint(w, r, h, e)) return -1;
    const char *name = rec_str(r, h[C_ROTOR]);
    struct rotor_block *b = NULL;
    for (int i = 0; i < w->nrot && !b; i++)
        if (strcmp(w->rot[i].name, name) == 0) b = &w->rot[i];
    if (b) {
        if (same_rotor(b, r, h, e)) return -1;
    } else {
        if (w->nrot == MAX_ROTORS)
            return err_set(e, "%s:%ld: more than %d rotors at a waypoint", f, line, MAX_ROTORS);
        b = &w->rot[w->nrot];
        if (begin_rotor(b, w, r, h, name, e)) return -1;
        w->nrot++;
    }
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
        if (b->have[s][k])
            return err_set(e, "%s:%ld: %s: harmonic k = %lld repeats", f, line, who, k);
    }
    b->fx[s][k] = rec_num(r, h[C_FXR]) + I * rec_num(r, h[C_FXI]);
    b->fphi[s][k] = rec_num(r, h[C_FPR]) + I * rec_num(r, h[C_FPI]);
    b->have[s][k] = 1;
    if (k > b->K) b->K = (int)k;
    return 0;
}

void loads_shape_of(const struct waypoint *w, struct loads_shape *s)
{
    s->wp = w->wp, s->line = w->line, s->nrot = w->nrot;
    for (int i = 0; i < w->nrot; i++) {
        snprintf(s->name[i], sizeof s->name[i], "%s", w->rot[i].name);
        s->n[i] = w->rot[i].n, s->K[i] = w->rot[i].K;
    }
}

int loads_same_shape(const struct waypoint *w, const struct loads_shape *s, const char *file,
                     struct err *e)
{
    char first[96];
    snprintf(first, sizeof first, "waypoint %lld (line %ld)", s->wp, s->line);
    for (int i = 0; i < s->nrot; i++) {
        const struct rotor_block *b = NULL;
        for (int j = 0; j < w->nrot && !b; j++)
            if (strcmp(w->rot[j].name, s->name[i]) == 0) b = &w->rot[j];
        if (!b)
            return err_set(e, "%s:%ld: waypoint %lld lacks rotor '%s', which %s has", file, w->line,
                           w->wp, s->name[i], first);
        if (b->n != s->n[i] || b->K != s->K[i])
            return err_set(e,
                           "%s:%ld: waypoint %lld, rotor '%s': %d stations and %d harmonics, "
                           "%d and %d in %s",
                           file, b->line, w->wp, b->name, b->n, b->K, s->n[i], s->K[i], first);
    }
    if (w->nrot != s->nrot)
        return err_set(e, "%s:%ld: waypoint %lld has %d rotors, %s has %d", file, w->line, w->wp,
                       w->nrot, first, s->nrot);
    return 0;
}
