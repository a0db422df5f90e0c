/* grid: spheres in memory, their geometry and the grid check of their rows.
 * See grid.h. */
#include "grid.h"

#include "err.h"
#include "sphgrid.h"
#include "weight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double *values(size_t n, int want)
{
    if (!want) return NULL;
    double *v = err_xrealloc(NULL, n * sizeof *v);
    memset(v, 0, n * sizeof *v);
    return v;
}

void sph_alloc(struct sph *s, int nlat, int nlon, int phasor, int spla, int delta)
{
    size_t n = (size_t)nlat * (size_t)nlon;
    s->nlat = nlat;
    s->nlon = nlon;
    s->p = values(n, 1);
    s->pre = values(n, phasor);
    s->pim = values(n, phasor);
    s->spla = values(n, spla);
    s->delta = values(n, delta);
}

void sph_free(struct sph *s)
{
    free(s->p);
    free(s->pre);
    free(s->pim);
    free(s->spla);
    free(s->delta);
    s->p = s->pre = s->pim = s->spla = s->delta = NULL;
}

static double *dup_values(const double *v, size_t n)
{
    if (!v) return NULL;
    return memcpy(err_xrealloc(NULL, n * sizeof *v), v, n * sizeof *v);
}

void sph_copy(struct sph *dst, const struct sph *src)
{
    size_t n = sph_ndir(src);
    *dst = *src;
    dst->p = dup_values(src->p, n);
    dst->pre = dup_values(src->pre, n);
    dst->pim = dup_values(src->pim, n);
    dst->spla = dup_values(src->spla, n);
    dst->delta = dup_values(src->delta, n);
}

size_t sph_ndir(const struct sph *s)
{
    return (size_t)s->nlat * (size_t)s->nlon;
}

double sph_lat_deg(int nlat, int i)
{
    return sphgrid_lat_deg(nlat, i);
}

double sph_lon_deg(int nlon, int j)
{
    return sphgrid_lon_deg(nlon, j);
}

double sph_cell_sr(int nlat, int nlon, int i)
{
    const double rad = M_PI / 180, half = 90.0 / (nlat - 1);
    double lo = fmax(-90, sph_lat_deg(nlat, i) - half), hi = fmin(90, sph_lat_deg(nlat, i) + half);
    return 2 * M_PI / nlon * (sin(hi * rad) - sin(lo * rad));
}

int sph_same_grid(const struct sph *a, const struct sph *b)
{
    return a->nlat == b->nlat && a->nlon == b->nlon &&
           fabs(a->radius_m - b->radius_m) <= 1e-9 * fmax(a->radius_m, b->radius_m);
}

double sph_spl(const struct sph *s, size_t k)
{
    return db_from_prms(s->p[k]);
}

/* The four grid neighbours of (lat, lon) and their bilinear weights. */
static void neighbours(int nlat, int nlon, double lat_deg, double lon_deg, size_t k[4], double w[4])
{
    double fi = (fmin(90, fmax(-90, lat_deg)) + 90) / 180 * (nlat - 1);
    int i = (int)floor(fi);
    if (i >= nlat - 1) i = nlat - 2;
    double u = fi - i;
    double lon = fmod(lon_deg, 360);
    if (lon < 0) lon += 360;
    double fj = lon / 360 * nlon;
    int j = (int)floor(fj);
    double v = fj - j;
    j %= nlon;
    int j1 = (j + 1) % nlon;
    k[0] = (size_t)i * nlon + j, w[0] = (1 - u) * (1 - v);
    k[1] = (size_t)i * nlon + j1, w[1] = (1 - u) * v;
    k[2] = (size_t)(i + 1) * nlon + j, w[2] = u * (1 - v);
    k[3] = (size_t)(i + 1) * nlon + j1, w[3] = u * v;
}

double sph_sample(const double *v, int nlat, int nlon, double lat_deg, double lon_deg, int energy)
{
    size_t k[4];
    double w[4], s = 0;
    neighbours(nlat, nlon, lat_deg, lon_deg, k, w);
    for (int q = 0; q < 4; q++) {
        if (w[q] == 0) continue; /* so that -inf levels at zero weight stay out */
        s += w[q] * (energy ? db_to_energy(v[k[q]]) : v[k[q]]);
    }
    return energy ? db_from_energy(s) : s;
}

double sph_sample_p2(const struct sph *s, double lat_deg, double lon_deg)
{
    size_t k[4];
    double w[4], sum = 0;
    neighbours(s->nlat, s->nlon, lat_deg, lon_deg, k, w);
    for (int q = 0; q < 4; q++)
        sum += w[q] * s->p[k[q]] * s->p[k[q]];
    return sum;
}

const char *sph_value_name(enum sph_value v)
{
    return v == V_SPLA ? "spla_dBA" : v == V_DELTA ? "delta_dB" : "spl_dB";
}

int sph_levels(const struct sph *s, enum sph_value v, double *L, struct err *e)
{
    size_t n = sph_ndir(s);
    const double *src = v == V_SPLA ? s->spla : v == V_DELTA ? s->delta : NULL;
    if (v != V_SPL && !src)
        return err_set(e, "%s:%ld: source '%s', harmonic %lld has no %s (%s)", s->file, s->line,
                       s->source, s->m, sph_value_name(v),
                       v == V_SPLA ? "sphere weight or sphere oaspl adds it"
                                   : "sphere diff adds it");
    for (size_t k = 0; k < n; k++)
        L[k] = src ? src[k] : db_from_prms(s->p[k]);
    return 0;
}

void set_init(struct sph_set *set)
{
    memset(set, 0, sizeof *set);
}

struct sph *set_add(struct sph_set *set)
{
    if (set->n == set->cap) {
        set->cap = set->cap ? 2 * set->cap : 8;
        set->s = err_xrealloc(set->s, (size_t)set->cap * sizeof *set->s);
    }
    struct sph *s = &set->s[set->n++];
    memset(s, 0, sizeof *s);
    return s;
}

void set_clear(struct sph_set *set)
{
    for (int i = 0; i < set->n; i++)
        sph_free(&set->s[i]);
    set->n = 0;
}

void set_free(struct sph_set *set)
{
    set_clear(set);
    free(set->s);
    set_init(set);
}

/* ---- the grid check: lib/sphgrid's, in sphere's words ---- */

static int grid_error(const struct sph *s, const struct row *rows, const struct sphgrid *g,
                      const struct sphgrid_error *f, struct err *e)
{
    char id[SPH_NAME_MAX + 64];
    snprintf(id, sizeof id, "source '%s', harmonic %lld", s->source, s->m);
    switch (f->fault) {
    case SPHGRID_NO_ROWS: return err_set(e, "%s:%ld: %s: no rows", s->file, s->line, id);
    case SPHGRID_LAT_UNEVEN:
        return err_set(e,
                       "%s:%ld: %s: the latitudes are not evenly spaced (%zu of them from %g "
                       "to %g)",
                       s->file, s->line, id, f->n, f->lo, f->hi);
    case SPHGRID_LAT_STEP:
        return err_set(e, "%s:%ld: %s: the latitude step %g does not divide 180", s->file, s->line,
                       id, f->step);
    case SPHGRID_LAT_RANGE:
        return err_set(e,
                       "%s:%ld: %s: the latitudes run from %g to %g; a sphere/1 grid runs "
                       "from -90 to 90",
                       s->file, s->line, id, f->lo, f->hi);
    case SPHGRID_LAT_OFFSET:
        return err_set(e, "%s:%ld: %s: the latitudes are not on a grid of step %g from -90",
                       s->file, s->line, id, f->step);
    case SPHGRID_LON_UNEVEN:
        return err_set(e, "%s:%ld: %s: the longitudes are not evenly spaced (%zu of them)", s->file,
                       s->line, id, f->n);
    case SPHGRID_LON_STEP:
        return err_set(e, "%s:%ld: %s: the longitude step %g does not divide 360", s->file, s->line,
                       id, f->step);
    case SPHGRID_LON_RANGE:
        return err_set(e, "%s:%ld: %s: the longitudes must run from 0 to 360 - %g", s->file,
                       s->line, id, f->step);
    case SPHGRID_OFF_GRID:
        return err_set(e, "%s:%ld: direction (lat %g, lon %g) is off the grid of %g x %g deg",
                       s->file, rows[f->row].line, rows[f->row].lat, rows[f->row].lon,
                       180.0 / (g->nlat - 1), 360.0 / g->nlon);
    case SPHGRID_TWICE:
        return err_set(e, "%s:%ld: %s: direction (lat %g, lon %g) given twice (first at line %ld)",
                       s->file, rows[f->row].line, id, rows[f->row].lat, rows[f->row].lon,
                       rows[f->first].line);
    case SPHGRID_MISSING:
        return err_set(e,
                       "%s:%ld: %s: direction (lat %g, lon %g) is missing from the %g x %g deg "
                       "grid",
                       s->file, s->line, id, f->lat_deg, f->lon_deg, 180.0 / (g->nlat - 1),
                       360.0 / g->nlon);
    case SPHGRID_OK: break;
    }
    return err_set(e, "%s:%ld: %s: not a grid", s->file, s->line, id);
}

int grid_build(struct sph *s, struct row *rows, size_t n, int phasor, int spla, int delta,
               double fill_dB, struct err *e)
{
    int fill = isfinite(fill_dB) || (isinf(fill_dB) && fill_dB < 0);
    double *lat = err_xrealloc(NULL, (n ? n : 1) * sizeof *lat);
    double *lon = err_xrealloc(NULL, (n ? n : 1) * sizeof *lon);
    for (size_t q = 0; q < n; q++)
        lat[q] = rows[q].lat, lon[q] = rows[q].lon;
    struct sphgrid g;
    struct sphgrid_error f;
    size_t *row_of;
    int rc = sphgrid_build(lat, lon, n, fill, &g, &row_of, &f);
    free(lat);
    free(lon);
    if (rc) return grid_error(s, rows, &g, &f, e);
    sph_alloc(s, g.nlat, g.nlon, phasor, spla, delta);
    for (size_t k = 0; k < sph_ndir(s); k++) {
        if (row_of[k] == SPHGRID_NONE) { /* an imported hemisphere's missing half */
            s->p[k] = db_to_prms(fill_dB);
            if (spla) s->spla[k] = fill_dB;
            if (delta) s->delta[k] = NAN;
            continue;
        }
        const struct row *r = &rows[row_of[k]];
        s->p[k] = r->p;
        if (phasor) s->pre[k] = r->pre, s->pim[k] = r->pim;
        if (spla) s->spla[k] = r->spla;
        if (delta) s->delta[k] = r->delta;
    }
    free(row_of);
    return 0;
}
