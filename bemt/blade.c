#include "blade.h"

#include "bladetab.h"

#include "naca.h"
#include "rec.h"
#include "stl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int ends_with_stl(const char *path)
{
    size_t n = strlen(path);
    return n > 4 && strcasecmp(path + n - 4, ".stl") == 0;
}

static int add_shape(struct blade *b, const char *name, int n, const double *x, const double *y,
                     struct err *e)
{
    if (b->nshape == BLADE_MAX_SHAPES)
        return err_set(e, "more than %d distinct airfoils", BLADE_MAX_SHAPES);
    struct blade_shape *s = &b->shape[b->nshape];
    snprintf(s->name, sizeof s->name, "%s", name);
    s->n = n;
    memcpy(s->x, x, sizeof(double) * n);
    memcpy(s->y, y, sizeof(double) * n);
    return b->nshape++;
}

/* The index of a shape that matches (x, y) within tol of the chord, or -1. */
static int find_shape(const struct blade *b, int n, const double *x, const double *y, double tol)
{
    for (int k = 0; k < b->nshape; k++) {
        const struct blade_shape *s = &b->shape[k];
        if (s->n != n) continue;
        double d = 0;
        for (int i = 0; i < n && d <= tol; i++)
            d = fmax(d, hypot(s->x[i] - x[i], s->y[i] - y[i]));
        if (d <= tol) return k;
    }
    return -1;
}

static void stations(struct blade *b, double R, double r_hub, int n)
{
    b->n = n;
    double dr = (R - r_hub) / n;
    for (int i = 0; i < n; i++) {
        b->st[i].r_m = r_hub + (i + 0.5) * dr;
        b->st[i].dr_m = dr;
    }
}

static void at_75(struct blade *b, double R)
{
    double r = 0.75 * R;
    int i = 0;
    while (i + 2 < b->n && b->st[i + 1].r_m < r)
        i++;
    const struct blade_station *a = &b->st[i], *c = &b->st[i + (b->n > 1)];
    double t = c->r_m > a->r_m ? (r - a->r_m) / (c->r_m - a->r_m) : 0;
    b->twist75_rad = a->twist_rad + t * (c->twist_rad - a->twist_rad);
    b->chord75_m = a->chord_m + t * (c->chord_m - a->chord_m);
}

static int from_stl(const char *path, double scale, struct blade *b, struct err *e)
{
    struct stl_mesh m;
    if (stl_read(path, scale, &m, e)) return -1;
    double lo[3], hi[3];
    stl_bounds(&m, lo, hi);
    double ext = fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    if (ext > 10)
        err_warn("%s: the mesh spans %g m: is the scale right (CAD files are often in mm)?", path,
                 ext);
    struct section *s = err_xrealloc(NULL, sizeof *s); /* 24 kB: not on the stack */
    int rc = 0;
    /* from 0.75 R outwards: a cluster's outline is that of its station
     * nearest 0.75 R (cuts near the root are the most distorted by the
     * cylinder, and XFOIL likes them least) */
    int order[BLADE_MAX_STATIONS];
    double r75 = 0.75 * (b->st[b->n - 1].r_m + b->st[0].dr_m / 2);
    for (int i = 0; i < b->n; i++)
        order[i] = i;
    for (int i = 1; i < b->n; i++)
        for (int j = i;
             j > 0 && fabs(b->st[order[j]].r_m - r75) < fabs(b->st[order[j - 1]].r_m - r75); j--) {
            int t = order[j];
            order[j] = order[j - 1], order[j - 1] = t;
        }
    for (int q = 0; q < b->n && rc == 0; q++) {
        struct blade_station *st = &b->st[order[q]];
        if (section_cut(&m, st->r_m, 0, s, e)) {
            rc = -1;
            break;
        }
        st->chord_m = s->chord_m;
        st->twist_rad = s->twist_deg * M_PI / 180;
        st->tc = s->tc;
        int k = find_shape(b, s->n, s->x, s->y, 2e-3);
        if (k < 0) {
            char name[128];
            snprintf(name, sizeof name, "section at r = %.4g m", st->r_m);
            k = add_shape(b, name, s->n, s->x, s->y, e);
        }
        if (k < 0) rc = -1;
        st->shape = k;
    }
    stl_free(&m);
    free(s);
    if (rc) return err_prefix(e, "%s", path);
    return 0;
}

/* A coordinate file: "x y" lines (a first label line allowed), normalised,
 * XFOIL order. */
static int read_coords(const char *path, double *x, double *y, int *n, struct err *e)
{
    FILE *f = fopen(path, "r");
    if (!f) return err_set(e, "%s: cannot open the airfoil file", path);
    char line[256];
    int k = 0, ln = 0, rc = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        double a, b;
        char extra;
        int got = sscanf(line, "%lf %lf %c", &a, &b, &extra);
        if (got == 2) {
            if (k == SECTION_MAX_POINTS) {
                rc = err_set(e, "%s:%d: more than %d points", path, ln, SECTION_MAX_POINTS);
                break;
            }
            x[k] = a, y[k] = b, k++;
        } else if (!(ln == 1 || line[0] == '#' || line[strspn(line, " \t\r\n")] == 0)) {
            rc = err_set(e, "%s:%d: expected two numbers", path, ln);
            break;
        }
    }
    fclose(f);
    if (!rc && k < 21) rc = err_set(e, "%s: %d points, an airfoil needs at least 21", path, k);
    *n = k;
    return rc;
}

/* The scratch of from_table: the table's rows and one airfoil's outline. */
struct table_work {
    struct bladetab_row *rows;
    double x[SECTION_MAX_POINTS], y[SECTION_MAX_POINTS];
};

/* The shape of airfoil (a NACA designation or a coordinate file beside the
 * table), added to b if new; x, y: room for its outline. */
static int table_shape(struct blade *b, const char *table, const char *airfoil, double *x,
                       double *y, struct err *e)
{
    for (int k = 0; k < b->nshape; k++)
        if (strcmp(b->shape[k].name, airfoil) == 0) return k;
    double m, p, t;
    struct err pe;
    if (naca4_parse(airfoil, &m, &p, &t, &pe) == 0) {
        if (naca4_coords(airfoil, 201, x, y, e)) return -1;
        return add_shape(b, airfoil, 201, x, y, e);
    }
    /* a coordinate file beside the table */
    char path[1024];
    const char *slash = strrchr(table, '/');
    if (airfoil[0] == '/' || !slash)
        snprintf(path, sizeof path, "%s", airfoil);
    else
        snprintf(path, sizeof path, "%.*s/%s", (int)(slash - table), table, airfoil);
    int n = 0;
    if (read_coords(path, x, y, &n, e)) return -1;
    return add_shape(b, airfoil, n, x, y, e);
}

static int stations_from_rows(const char *path, struct table_work *w, int nr, struct blade *b,
                              struct err *e)
{
    const struct bladetab_row *rows = w->rows;
    const double lo = b->st[0].r_m - b->st[0].dr_m / 2,
                 hi = b->st[b->n - 1].r_m + b->st[0].dr_m / 2;
    if (rows[0].r_m > lo + 1e-9 || rows[nr - 1].r_m < hi - 1e-9)
        return err_set(e, "%s: the rows cover r = %g to %g m, the blade runs from %g to %g m", path,
                       rows[0].r_m, rows[nr - 1].r_m, lo, hi);
    for (int i = 0; i < b->n; i++) {
        struct blade_station *st = &b->st[i];
        int j = 0;
        while (j + 2 < nr && rows[j + 1].r_m <= st->r_m)
            j++;
        const struct bladetab_row *a = &rows[j], *c = &rows[j + 1];
        double t = (st->r_m - a->r_m) / (c->r_m - a->r_m);
        st->chord_m = a->chord_m + t * (c->chord_m - a->chord_m);
        st->twist_rad = (a->twist_deg + t * (c->twist_deg - a->twist_deg)) * M_PI / 180;
        st->tc = a->tc + t * (c->tc - a->tc);
        int k = table_shape(b, path, a->airfoil, w->x, w->y, e);
        if (k < 0) return err_prefix(e, "%s:%ld", path, a->line);
        st->shape = k;
    }
    return 0;
}

static int from_table(const char *path, struct blade *b, struct err *e)
{
    struct table_work *w = err_xrealloc(NULL, sizeof *w); /* not on the stack */
    int nr, rc = bladetab_read(path, &w->rows, &nr, e);
    if (rc == 0) rc = stations_from_rows(path, w, nr, b, e);
    free(w->rows);
    free(w);
    return rc;
}

int blade_load(const char *path, double scale, double R_m, double r_hub_m, int n, struct blade *b,
               struct err *e)
{
    memset(b, 0, sizeof *b);
    if (n < 2 || n > BLADE_MAX_STATIONS)
        return err_set(e, "%d stations: need 2 to %d", n, BLADE_MAX_STATIONS);
    if (!(R_m > r_hub_m) || !(r_hub_m > 0)) return err_set(e, "the blade needs 0 < hub radius < R");
    b->shape = calloc(BLADE_MAX_SHAPES, sizeof *b->shape);
    if (!b->shape) return err_set(e, "out of memory");
    stations(b, R_m, r_hub_m, n);
    int rc = ends_with_stl(path) ? from_stl(path, scale, b, e) : from_table(path, b, e);
    if (rc) {
        blade_free(b);
        return -1;
    }
    at_75(b, R_m);
    return 0;
}

void blade_free(struct blade *b)
{
    free(b->shape);
    b->shape = NULL;
    b->nshape = 0;
}
