/* output: the rotors' amplitudes as levels in sphere/1 rows. */
#include "output.h"

#include <math.h>

static const char *const names[NOUT] = {
    [O_WP] = "wp",
    [O_T] = "t_s",
    [O_X] = "x_m",
    [O_Y] = "y_m",
    [O_Z] = "z_m",
    [O_HEAD] = "heading_deg",
    [O_PITCH] = "pitch_deg",
    [O_GAMMA] = "gamma_deg",
    [O_V] = "V_mps",
    [O_RADIUS] = "radius_m",
    [O_SOURCE] = "source",
    [O_M] = "m",
    [O_F] = "f_Hz",
    [O_LAT] = "lat_deg",
    [O_LON] = "lon_deg",
    [O_PRMS] = "p_rms_Pa",
    [O_SPL] = "spl_dB",
    [O_PRE] = "p_re_Pa",
    [O_PIM] = "p_im_Pa",
    [O_SPLV] = "spl_thickness_dB",
    [O_SPLL] = "spl_loading_dB",
};

int output_cols(struct output *o, struct rec_writer *w, int per_rotor, int parts, struct err *e)
{
    o->w = w, o->per_rotor = per_rotor, o->parts = parts;
    for (int k = 0; k < NOUT; k++) {
        o->col[k] = -1;
        if ((k == O_PRE || k == O_PIM) && !per_rotor) continue;
        if ((k == O_SPLV || k == O_SPLL) && !parts) continue;
        if ((o->col[k] = rec_w_schema_col(w, names[k], e)) < 0) return -1;
    }
    return 0;
}

/* The level of an rms pressure; -inf for 0 (on the axis of a steady rotor),
 * as sphere/1 says. */
static double spl(double prms)
{
    return prms > 0 ? 20 * log10(prms / 20e-6) : -INFINITY;
}

/* One row at observer q; P (the complex amplitude) only for a single
 * rotor, pv and pl (the parts' rms pressures) only with --parts. */
static int put_row(const struct output *o, const struct waypoint *wp, const struct observers *ob,
                   int q, const char *source, int m, double f, double prms, const double complex *P,
                   const double *pv, const double *pl, struct err *e)
{
    struct rec_writer *w = o->w;
    const int *c = o->col;
    rec_w_int(w, c[O_WP], wp->wp);
    rec_w_num(w, c[O_T], wp->t);
    rec_w_num(w, c[O_X], wp->x);
    rec_w_num(w, c[O_Y], wp->y);
    rec_w_num(w, c[O_Z], wp->z);
    rec_w_num(w, c[O_HEAD], wp->heading);
    rec_w_num(w, c[O_PITCH], wp->pitch);
    rec_w_num(w, c[O_GAMMA], wp->gamma);
    rec_w_num(w, c[O_V], wp->V);
    rec_w_num(w, c[O_RADIUS], ob->radius_m[q]);
    rec_w_str(w, c[O_SOURCE], source);
    rec_w_int(w, c[O_M], m);
    rec_w_num(w, c[O_F], f);
    rec_w_num(w, c[O_LAT], ob->lat_deg[q]);
    rec_w_num(w, c[O_LON], ob->lon_deg[q]);
    rec_w_num(w, c[O_PRMS], prms);
    rec_w_num(w, c[O_SPL], spl(prms));
    if (P && c[O_PRE] >= 0) {
        rec_w_num(w, c[O_PRE], creal(*P));
        rec_w_num(w, c[O_PIM], cimag(*P));
    }
    if (pv && c[O_SPLV] >= 0) {
        rec_w_num(w, c[O_SPLV], spl(*pv));
        rec_w_num(w, c[O_SPLL], spl(*pl));
    }
    return rec_w_row(w, e);
}

int output_waypoint(struct output *o, const struct waypoint *wp, const struct observers *ob,
                    const struct hanson_plan *plan, const struct hanson_amps *a, struct err *e)
{
    const int nr = a->nrot, ndir = a->ndir;
    for (int mi = 0; mi < a->nm; mi++) {
        int m = plan->m[mi];
        for (int q = 0; q < ndir; q++) {
            double sum2 = 0, sumv = 0, suml = 0;
            for (int i = 0; i < nr; i++) {
                const struct rotor_block *b = &wp->rot[i];
                size_t c = ((size_t)mi * ndir + q) * nr + i;
                double complex Pi = a->PV[c] + a->PL[c];
                double prms = cabs(Pi), pv = cabs(a->PV[c]), pl = cabs(a->PL[c]);
                sum2 += prms * prms, sumv += pv * pv, suml += pl * pl;
                if (o->per_rotor &&
                    put_row(o, wp, ob, q, b->name, m, m * b->B * b->omega / (2 * M_PI), prms, &Pi,
                            o->parts ? &pv : NULL, o->parts ? &pl : NULL, e))
                    return -1;
            }
            /* all: incoherent, each part too; the harmonic's frequency of the
             * first rotor (all rotors share Omega and B in the seed's vehicle) */
            double pv = sqrt(sumv), pl = sqrt(suml);
            if (!o->per_rotor &&
                put_row(o, wp, ob, q, "all", m, m * wp->rot[0].B * wp->rot[0].omega / (2 * M_PI),
                        sqrt(sum2), NULL, o->parts ? &pv : NULL, o->parts ? &pl : NULL, e))
                return -1;
        }
    }
    return 0;
}
