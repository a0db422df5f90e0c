#include "mapfile.h"

#include "rec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAP_MAX_ROWS 2000000
#define MAP_MAX_AXIS 1000
#define MAP_REL_TOL 1e-6  /* rotor and air against the vehicle and trajopt's ISA */
#define MAP_GRID_TOL 1e-6 /* a value off the even grid, in steps */

struct map_row {
    double x[RMAP_DIM], f[MAP_NF];
    long line;
};

static const char *const axis_col[RMAP_DIM] = {"u_mps", "w_mps", "ct"};

static int same(double a, double b)
{
    return fabs(a - b) <= MAP_REL_TOL * fabs(b);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One row's rotor and air against the vehicle's and trajopt's. */
static int check_row(const char *path, long line, long long blades, double R, double omega,
                     double rho, const struct mapfile_expect *x, struct err *e)
{
    if (blades != x->blades)
        return err_set(e,
                       "%s:%ld: blades %lld is not the vehicle's %d: the map is of another "
                       "rotor",
                       path, line, blades, x->blades);
    if (!same(R, x->R_m))
        return err_set(e,
                       "%s:%ld: R_m %.9g is not the vehicle's %.9g m: the map is of another "
                       "rotor",
                       path, line, R, x->R_m);
    if (!same(omega, x->omega_radps))
        return err_set(e,
                       "%s:%ld: omega_radps %.9g is not the vehicle's %.9g rad/s: the map is "
                       "of another rotor speed",
                       path, line, omega, x->omega_radps);
    if (!same(rho, x->rho_kgpm3))
        return err_set(e,
                       "%s:%ld: rho_kgpm3 %.9g is not the air trajopt flies in, %.9g kg/m3 "
                       "(ISA %+g K at the mission's %g m): make the map for this mission",
                       path, line, rho, x->rho_kgpm3, x->temperature_offset_K, x->altitude_m);
    return 0;
}

static int read_rows(struct rec_reader *r, const char *path, const struct mapfile_expect *x,
                     struct map_row **rows, long *nrows, struct err *e)
{
    int hx[RMAP_DIM], hp, hc, hb, hR, hom, hrho;
    static const char *const unit[RMAP_DIM] = {"m/s", "m/s", ""};
    for (int a = 0; a < RMAP_DIM; a++)
        if (rec_bind(r, axis_col[a], unit[a], REC_FLOAT64, REC_REQUIRED, &hx[a], e)) return -1;
    if (rec_bind(r, "power_W", "W", REC_FLOAT64, REC_REQUIRED, &hp, e) ||
        rec_bind(r, "collective_deg", "deg", REC_FLOAT64, REC_REQUIRED, &hc, e) ||
        rec_bind(r, "blades", "", REC_INT64, REC_REQUIRED, &hb, e) ||
        rec_bind(r, "R_m", "m", REC_FLOAT64, REC_REQUIRED, &hR, e) ||
        rec_bind(r, "omega_radps", "rad/s", REC_FLOAT64, REC_REQUIRED, &hom, e) ||
        rec_bind(r, "rho_kgpm3", "kg/m3", REC_FLOAT64, REC_REQUIRED, &hrho, e))
        return -1;
    long n = 0, cap = 0;
    int st;
    while ((st = rec_next(r, e)) > 0) {
        long line = rec_line(r);
        if (n == MAP_MAX_ROWS)
            return err_set(e, "%s:%ld: more than %d rows", path, line, MAP_MAX_ROWS);
        if (check_row(path, line, rec_int(r, hb), rec_num(r, hR), rec_num(r, hom), rec_num(r, hrho),
                      x, e))
            return -1;
        if (n == cap) {
            cap = cap ? 2 * cap : 1024;
            *rows = err_xrealloc(*rows, sizeof(struct map_row) * cap);
        }
        struct map_row *w = &(*rows)[n];
        for (int a = 0; a < RMAP_DIM; a++)
            w->x[a] = rec_num(r, hx[a]);
        w->f[MAP_POWER] = rec_num(r, hp);
        w->f[MAP_COLLECTIVE] = rec_num(r, hc);
        w->line = line;
        for (int a = 0; a < RMAP_DIM; a++)
            if (!isfinite(w->x[a]))
                return err_set(e, "%s:%ld: %s is not a finite number", path, line, axis_col[a]);
        if (!isfinite(w->f[MAP_POWER]) || !isfinite(w->f[MAP_COLLECTIVE]))
            return err_set(e, "%s:%ld: power_W and collective_deg must be finite", path, line);
        if (w->x[RMAP_U] < 0)
            return err_set(e,
                           "%s:%ld: u_mps %g is negative: a map holds u >= 0 (trajopt "
                           "mirrors it to negative u)",
                           path, line, w->x[RMAP_U]);
        n++;
    }
    if (st < 0) return -1;
    if (n == 0) return err_set(e, "%s: the map has no rows", path);
    *nrows = n;
    return 0;
}

/* Axis a of the grid from the rows: its distinct values must be evenly
 * spaced, at least 4 of them; each row's value is then a node. */
static int find_axis(const char *path, const struct map_row *rows, long n, int a,
                     struct rotormap_axis *ax, struct err *e)
{
    double *v = err_xrealloc(NULL, sizeof(double) * n);
    for (long i = 0; i < n; i++)
        v[i] = rows[i].x[a];
    qsort(v, n, sizeof *v, cmp_double);
    double lo = v[0], hi = v[n - 1];
    double merge = 1e-9 * fmax(fmax(fabs(lo), fabs(hi)), hi - lo);
    /* the distinct values (the first of each cluster within round-off) */
    long distinct = 1;
    for (long i = 1; i < n; i++)
        if (v[i] - v[distinct - 1] > merge) v[distinct++] = v[i];
    if (distinct < 4 || distinct > MAP_MAX_AXIS) {
        free(v);
        return err_set(e,
                       "%s:%ld: %s takes %ld value%s: a map needs at least 4 on each axis, "
                       "at most %d",
                       path, rows[0].line, axis_col[a], distinct, distinct == 1 ? "" : "s",
                       MAP_MAX_AXIS);
    }
    /* the step is the smallest gap; the first value off the lattice it
     * spans from the lowest value is the culprit */
    double h = INFINITY, bad = NAN;
    for (long k = 1; k < distinct; k++)
        h = fmin(h, v[k] - v[k - 1]);
    for (long k = 1; k < distinct && isnan(bad); k++)
        if (fabs(v[k] - (lo + k * h)) > MAP_GRID_TOL * h) bad = v[k];
    free(v);
    if (!isnan(bad)) {
        long i = 0;
        while (i < n - 1 && fabs(rows[i].x[a] - bad) > merge)
            i++;
        return err_set(e,
                       "%s:%ld: %s %.9g is off the evenly spaced grid of %s (from %g in "
                       "steps of %g): the grid must be uniform",
                       path, rows[i].line, axis_col[a], bad, axis_col[a], lo, h);
    }
    ax->n = (int)distinct;
    ax->lo = lo;
    ax->h = (hi - lo) / (distinct - 1);
    for (long i = 0; i < n; i++) {
        double s = (rows[i].x[a] - lo) / ax->h;
        if (fabs(s - round(s)) > MAP_GRID_TOL)
            return err_set(e,
                           "%s:%ld: %s %.9g is off the evenly spaced grid of %s (from %g in "
                           "steps of %g): the grid must be uniform",
                           path, rows[i].line, axis_col[a], rows[i].x[a], axis_col[a], lo, ax->h);
    }
    return 0;
}

int mapfile_load(const char *path, const struct mapfile_expect *x, struct rotormap *m,
                 struct err *e)
{
    memset(m, 0, sizeof *m);
    struct rec_reader *r = rec_open_path(path, "rotormap/1", 0, e);
    if (!r) return -1;
    const char *name = rec_filename(r);
    struct map_row *rows = NULL;
    long n = 0;
    long *cell = NULL;
    double *values = NULL;
    struct rotormap_axis ax[RMAP_DIM] = {{0}};
    int rc = read_rows(r, name, x, &rows, &n, e);
    for (int a = 0; !rc && a < RMAP_DIM; a++)
        rc = find_axis(name, rows, n, a, &ax[a], e);
    if (!rc && fabs(ax[RMAP_U].lo) > MAP_GRID_TOL * ax[RMAP_U].h &&
        fabs(ax[RMAP_U].lo - ax[RMAP_U].h / 2) > MAP_GRID_TOL * ax[RMAP_U].h) {
        long line = rows[0].line;
        for (long i = 0; i < n; i++)
            if (rows[i].x[RMAP_U] == ax[RMAP_U].lo) {
                line = rows[i].line;
                break;
            }
        rc = err_set(e,
                     "%s:%ld: the u_mps grid starts at %g m/s, step %g: it must start at 0 or "
                     "at half a step, so that it mirrors evenly to negative u",
                     name, line, ax[RMAP_U].lo, ax[RMAP_U].h);
    }
    size_t ncell = 0;
    if (!rc) {
        ncell = (size_t)ax[0].n * ax[1].n * ax[2].n;
        cell = calloc(ncell, sizeof *cell);
        values = malloc(sizeof(double) * MAP_NF * ncell);
        if (!cell || !values)
            rc = err_set(e, "%s: out of memory for a grid of %zu points", name, ncell);
    }
    for (long i = 0; !rc && i < n; i++) {
        size_t c = 0;
        for (int a = 0; a < RMAP_DIM; a++)
            c = c * ax[a].n + (size_t)lround((rows[i].x[a] - ax[a].lo) / ax[a].h);
        if (cell[c])
            rc = err_set(e,
                         "%s:%ld: the grid point (u_mps, w_mps, ct) = (%g, %g, %g) appears "
                         "twice (also on line %ld)",
                         name, rows[i].line, rows[i].x[0], rows[i].x[1], rows[i].x[2], cell[c]);
        cell[c] = rows[i].line;
        for (int f = 0; f < MAP_NF; f++)
            values[f * ncell + c] = rows[i].f[f];
    }
    for (size_t c = 0; !rc && c < ncell; c++)
        if (!cell[c]) {
            size_t i = c / ((size_t)ax[1].n * ax[2].n), j = c / ax[2].n % ax[1].n, k = c % ax[2].n;
            rc = err_set(e,
                         "%s:%ld: the map ends without the grid point (u_mps, w_mps, ct) = "
                         "(%g, %g, %g): %ld rows for a grid of %d x %d x %d",
                         name, rows[n - 1].line, ax[0].lo + i * ax[0].h, ax[1].lo + j * ax[1].h,
                         ax[2].lo + k * ax[2].h, n, ax[0].n, ax[1].n, ax[2].n);
        }
    if (!rc && rotormap_fit(m, ax, 1, MAP_NF, values, e)) rc = err_prefix(e, "%s", name);
    free(rows), free(cell), free(values);
    rec_close(r);
    return rc;
}
