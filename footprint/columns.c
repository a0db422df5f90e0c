/* columns: input columns bound from a schema.  See columns.h. */
#include "columns.h"

#include "schema.h"

#include <string.h>

int columns_bind(struct rec_reader *r, const char *as, const char *const *names, int n,
                 unsigned flags, int *h, struct err *e)
{
    const struct schema *s = schema_find(as);
    for (int k = 0; k < n; k++) {
        const struct schema_field *f = s ? schema_field_find(s, names[k]) : NULL;
        if (!f)
            return err_set(e, "%s: column '%s' is not in schema '%s'", rec_filename(r), names[k],
                           as);
        enum rec_type type = strcmp(f->datatype, "int64") == 0    ? REC_INT64
                             : strcmp(f->datatype, "string") == 0 ? REC_STRING
                                                                  : REC_FLOAT64;
        if (rec_bind(r, names[k], f->unit, type, flags, &h[k], e))
            return -1;
    }
    return 0;
}
