/* schema: the stream and input-file schemas of schemas/, compiled in.
 *
 * The table is generated at build time from the files in schemas/ (see
 * tools/schemagen.awk), so the code and the files cannot drift apart; `rec
 * schema NAME` prints an entry back in the file's own format. */
#ifndef VTOL_SCHEMA_H
#define VTOL_SCHEMA_H

#include <stddef.h>

enum schema_kind { SCHEMA_STREAM, SCHEMA_TABLE, SCHEMA_KEYS };

/* One end of a range: a number, or a number times the value of another field
 * of the same row (streams) or file (keys), e.g. R_m in "(0, R_m]". */
struct schema_bound {
    double v;        /* the number, or the factor of ref */
    const char *ref; /* NULL, or the field */
    int open;        /* 1: the end itself is outside */
};

/* The physical range of a field (a `range` line of its schema): an interval,
 * or a set of the values allowed.  Where the other field of an end is absent
 * that end is not checked. */
struct schema_range {
    struct schema_bound lo, hi;
    int nset; /* > 0: the value must be one of set[] (and lo, hi are unused) */
    const double *set;
    const char *text; /* as written: "(0, R_m]", "{-1, 1}" */
};

struct schema_field {
    const char *name;
    const char *unit;     /* "" when dimensionless or not a quantity */
    const char *datatype; /* float64, int64, string */
    int required;
    int nan_ok; /* columns: nan allowed */
    int count;  /* keys: number of values, 0 = one or more */
    int repeat; /* keys: may appear on several lines */
    const char *description;
    /* The range of the values, NULL if none.  A float64 value outside any
     * range must be finite (nan only where nan_ok); a range with an infinite
     * closed end lets that infinity through. */
    const struct schema_range *range;
};

struct schema {
    const char *name; /* "waypoints/1", "vehicle/1", ... */
    enum schema_kind kind;
    const char *title;
    const char *file; /* the schemas/ file it came from */
    int nfields;
    const struct schema_field *fields;
};

extern const struct schema schema_table[];
extern const int schema_count;

const struct schema *schema_find(const char *name);
const struct schema_field *schema_field_find(const struct schema *s, const char *name);

/* 1 if v is inside the field's range, given the values of the fields its ends
 * refer to (lo_ref, hi_ref; nan when absent: that end is then not checked);
 * a float64 field without a range needs a finite v (or nan, checked apart). */
int schema_value_ok(const struct schema_field *f, double v, double lo_ref, double hi_ref);
/* "outside (0, R_m = 1.2]" or "not finite": why schema_value_ok said 0. */
void schema_value_why(const struct schema_field *f, double lo_ref, double hi_ref, char *buf,
                      size_t size);

#endif
