/* import: a (lat, lon, level) table into a sphere.  See import.h. */
#include "import.h"

#include "io.h"
#include "rec.h"
#include "schema.h"
#include "weight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Binds column name, standing for sphere/1's column `as`: its unit, when
 * the file declares one, must be that of `as`. */
static int bind_col(struct rec_reader *r, const char *name, const char *as, int *h, struct err *e)
{
    const char *unit = schema_field_find(schema_find("sphere/1"), as)->unit;
    int c = rec_find(r, name);
    const char *declared = c >= 0 ? rec_col(r, c)->unit : "";
    if (c >= 0 && *declared && strcmp(declared, unit) != 0)
        return err_set(e, "%s: column '%s' has unit '%s', expected '%s'", rec_filename(r), name,
                       declared, unit);
    return rec_bind(r, name, declared, REC_FLOAT64, REC_REQUIRED, h, e);
}

int import_table(const char *path, const struct import_opts *o, struct sph *s,
                 struct rec_reader **rr, struct err *e)
{
    struct rec_reader *r = rec_open_path(path, NULL, 0, e);
    *rr = r;
    if (!r) return -1;
    int hlat, hlon, hlev;
    if (bind_col(r, o->lat_col, "lat_deg", &hlat, e) ||
        bind_col(r, o->lon_col, "lon_deg", &hlon, e) ||
        bind_col(r, o->level_col, "spl_dB", &hlev, e))
        return -1;
    size_t n = 0, cap = 1024;
    struct row *rows = err_xrealloc(NULL, cap * sizeof *rows);
    int st;
    while ((st = rec_next(r, e)) > 0) {
        long line = rec_line(r);
        struct row w = {rec_num(r, hlat), rec_num(r, hlon), 0, 0, 0, 0, 0, line};
        double L = rec_num(r, hlev);
        if (!(w.lat >= -90 && w.lat <= 90) || !isfinite(w.lon)) {
            free(rows);
            return err_set(e,
                           "%s:%ld: column '%s'/'%s': (%g, %g) is not a direction (lat "
                           "-90..90)",
                           rec_filename(r), line, o->lat_col, o->lon_col, w.lat, w.lon);
        }
        if (isnan(L) || (isinf(L) && L > 0)) {
            free(rows);
            return err_set(e, "%s:%ld: column '%s': %g is not a level", rec_filename(r), line,
                           o->level_col, L);
        }
        w.p = db_to_prms(L);
        if (n == cap) rows = err_xrealloc(rows, (cap *= 2) * sizeof *rows);
        rows[n++] = w;
    }
    if (st < 0) {
        free(rows);
        return -1;
    }
    if (n == 0) {
        free(rows);
        return err_set(e, "%s:%ld: no rows: the table ends after its header", rec_filename(r),
                       rec_line(r));
    }
    memset(s, 0, sizeof *s);
    snprintf(s->source, sizeof s->source, "%s", o->source);
    s->m = o->m;
    s->f_Hz = o->f_Hz;
    s->radius_m = o->radius_m;
    s->file = rec_filename(r);
    s->line = rows[0].line;
    int rc = grid_build(s, rows, n, 0, 0, 0, o->fill_dB, e);
    free(rows);
    return rc;
}
