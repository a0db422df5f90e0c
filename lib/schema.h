/* schema: the stream and input-file schemas of schemas/, compiled in.
 *
 * The table is generated at build time from the files in schemas/ (see
 * tools/schemagen.awk), so the code and the files cannot drift apart; `rec
 * schema NAME` prints an entry back in the file's own format. */
#ifndef VTOL_SCHEMA_H
#define VTOL_SCHEMA_H

enum schema_kind { SCHEMA_STREAM, SCHEMA_TABLE, SCHEMA_KEYS };

struct schema_field {
    const char *name;
    const char *unit;     /* "" when dimensionless or not a quantity */
    const char *datatype; /* float64, int64, string */
    int required;
    int nan_ok;   /* columns: nan allowed */
    int count;    /* keys: number of values, 0 = one or more */
    int repeat;   /* keys: may appear on several lines */
    const char *description;
};

struct schema {
    const char *name;  /* "waypoints/1", "vehicle/1", ... */
    enum schema_kind kind;
    const char *title;
    const char *file;  /* the schemas/ file it came from */
    int nfields;
    const struct schema_field *fields;
};

extern const struct schema schema_table[];
extern const int schema_count;

const struct schema *schema_find(const char *name);
const struct schema_field *schema_field_find(const struct schema *s, const char *name);

#endif
