/* summary: region statistics.  See summary.h. */
#include "summary.h"

#include "num.h"
#include "weight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int region_parse(const char *s, struct region *r, struct err *e)
{
    const char *c = strchr(s, ':');
    size_t n = c ? (size_t)(c - s) : 0;
    if (!c || n == 0 || n >= sizeof r->name)
        return err_set(e, "'%s' is not a region NAME:X0:X1:Y0:Y1 (a name of 1 to %zu characters)",
                       s, sizeof r->name - 1);
    for (size_t i = 0; i < n; i++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.", s[i]))
            return err_set(e, "region '%s': the name may hold letters, digits, '_', '-' and '.'",
                           s);
    memcpy(r->name, s, n);
    r->name[n] = '\0';
    if (strcmp(r->name, "all") == 0) return err_set(e, "region '%s': 'all' names the whole map", s);
    double v[4];
    const char *p = c + 1;
    for (int k = 0; k < 4; k++) {
        const char *q = k < 3 ? strchr(p, ':') : p + strlen(p);
        if (!q || num_parse_double(p, (size_t)(q - p), &v[k]) != NUM_OK || !isfinite(v[k]))
            return err_set(e, "region '%s': wants NAME:X0:X1:Y0:Y1 with four finite numbers", s);
        p = q + 1;
    }
    if (!(v[0] < v[1]) || !(v[2] < v[3]))
        return err_set(e, "region '%s': wants X0 < X1 and Y0 < Y1", s);
    r->x0 = v[0], r->x1 = v[1], r->y0 = v[2], r->y1 = v[3];
    return 0;
}

void summary_region(const struct summary_in *in, const struct region *r, struct region_stats *s)
{
    memset(s, 0, sizeof *s);
    s->max = s->min = NAN;
    s->imax = s->imin = -1;
    double wsum = 0, esum = 0, dsum = 0, dw = 0, ea = 0, eb = 0, abw = 0;
    for (int i = 0; i < in->n; i++) {
        double w = in->area[i];
        if (!(w > 0)) continue;
        if (r &&
            !(in->x[i] >= r->x0 && in->x[i] <= r->x1 && in->y[i] >= r->y0 && in->y[i] <= r->y1))
            continue;
        s->receivers++;
        s->area += w;
        double v = in->v[i];
        if (isnan(v)) continue;
        if (s->imax < 0 || v > s->max) s->max = v, s->imax = i;
        if (s->imin < 0 || v < s->min) s->min = v, s->imin = i;
        for (int t = 0; t < in->nthresholds; t++)
            if (v >= in->thresholds[t]) s->area_ge[t] += w;
        wsum += w;
        esum += w * db_to_energy(v);
        if (isfinite(v)) dsum += w * v, dw += w;
        if (in->a && !isnan(in->a[i]) && !isnan(in->b[i])) {
            ea += w * db_to_energy(in->a[i]);
            eb += w * db_to_energy(in->b[i]);
            abw += w;
        }
    }
    s->energy_mean = wsum > 0 ? db_from_energy(esum / wsum) : NAN;
    s->mean = dw > 0 ? dsum / dw : NAN;
    s->energy_mean_a = abw > 0 ? db_from_energy(ea / abw) : NAN;
    s->energy_mean_b = abw > 0 ? db_from_energy(eb / abw) : NAN;
}

enum {
    S_METRIC,
    S_REGION,
    S_X0,
    S_X1,
    S_Y0,
    S_Y1,
    S_STAT,
    S_THR,
    S_VALUE,
    S_UNIT,
    S_X,
    S_Y,
    S_Z,
    NS
};
static const char *scols[NS] = {"metric",       "region", "x0_m", "x1_m", "y0_m", "y1_m", "stat",
                                "threshold_dB", "value",  "unit", "x_m",  "y_m",  "z_m"};

struct out {
    struct rec_writer *w;
    int c[NS];
    const char *column;
    const struct region *r;
    const struct summary_in *in;
};

static int row(const struct out *o, const char *stat, double thr, double value, const char *unit,
               int where, struct err *e)
{
    rec_w_str(o->w, o->c[S_METRIC], o->column);
    rec_w_str(o->w, o->c[S_REGION], o->r ? o->r->name : "all");
    rec_w_num(o->w, o->c[S_X0], o->r ? o->r->x0 : NAN);
    rec_w_num(o->w, o->c[S_X1], o->r ? o->r->x1 : NAN);
    rec_w_num(o->w, o->c[S_Y0], o->r ? o->r->y0 : NAN);
    rec_w_num(o->w, o->c[S_Y1], o->r ? o->r->y1 : NAN);
    rec_w_str(o->w, o->c[S_STAT], stat);
    rec_w_num(o->w, o->c[S_THR], thr);
    rec_w_num(o->w, o->c[S_VALUE], value);
    rec_w_str(o->w, o->c[S_UNIT], unit);
    rec_w_num(o->w, o->c[S_X], where >= 0 ? o->in->x[where] : NAN);
    rec_w_num(o->w, o->c[S_Y], where >= 0 ? o->in->y[where] : NAN);
    rec_w_num(o->w, o->c[S_Z], where >= 0 ? o->in->z[where] : NAN);
    return rec_w_row(o->w, e);
}

int summary_columns(struct rec_writer *w, struct err *e)
{
    for (int k = 0; k < NS; k++)
        if (rec_w_schema_col(w, scols[k], e) < 0) return -1;
    return 0;
}

int summary_write(struct rec_writer *w, const struct summary_in *in, const struct region *reg,
                  int nreg, const char *column, struct err *e)
{
    struct out o = {w, {0}, column, NULL, in};
    for (int k = 0; k < NS; k++)
        o.c[k] = rec_w_find(w, scols[k]);
    for (int k = -1; k < nreg; k++) {
        struct region_stats s;
        o.r = k < 0 ? NULL : &reg[k];
        summary_region(in, o.r, &s);
        int rc = row(&o, "receivers", NAN, s.receivers, "count", -1, e) ||
                 row(&o, "area", NAN, s.area, "m2", -1, e) ||
                 row(&o, "max", NAN, s.max, "dB", s.imax, e) ||
                 row(&o, "min", NAN, s.min, "dB", s.imin, e);
        if (!rc && !in->a) rc = row(&o, "energy_mean", NAN, s.energy_mean, "dB", -1, e);
        if (!rc && in->a)
            rc = row(&o, "mean", NAN, s.mean, "dB", -1, e) ||
                 row(&o, "energy_mean_a", NAN, s.energy_mean_a, "dB", -1, e) ||
                 row(&o, "energy_mean_b", NAN, s.energy_mean_b, "dB", -1, e);
        for (int t = 0; !rc && t < in->nthresholds; t++)
            rc = row(&o, "area_ge", in->thresholds[t], s.area_ge[t], "m2", -1, e);
        if (rc) return -1;
    }
    return 0;
}
