#include "schema.h"

#include <stdio.h>
#include <string.h>

const struct schema *schema_find(const char *name)
{
    for (int i = 0; i < schema_count; i++)
        if (strcmp(schema_table[i].name, name) == 0) return &schema_table[i];
    return NULL;
}

const struct schema_field *schema_field_find(const struct schema *s, const char *name)
{
    for (int i = 0; i < s->nfields; i++)
        if (strcmp(s->fields[i].name, name) == 0) return &s->fields[i];
    return NULL;
}

static int end_ok(const struct schema_bound *b, double ref, double v, int upper)
{
    double lim = b->ref ? b->v * ref : b->v;
    if (b->ref && !(ref == ref)) return 1;
    if (upper) return b->open ? v < lim : v <= lim;
    return b->open ? v > lim : v >= lim;
}

int schema_value_ok(const struct schema_field *f, double v, double lo_ref, double hi_ref)
{
    const struct schema_range *r = f->range;
    if (!r) return f->datatype[0] != 'f' || (v - v == 0) || v != v;
    if (r->nset) {
        for (int i = 0; i < r->nset; i++)
            if (v == r->set[i]) return 1;
        return 0;
    }
    return end_ok(&r->lo, lo_ref, v, 0) && end_ok(&r->hi, hi_ref, v, 1);
}

static size_t put_ref(char *buf, size_t size, const struct schema_bound *b, double ref)
{
    if (!b->ref) return 0;
    int n = snprintf(buf, size, "%s = %.6g", b->ref, ref);
    return n < 0 ? 0 : (size_t)n < size ? (size_t)n : size - 1;
}

void schema_value_why(const struct schema_field *f, double lo_ref, double hi_ref, char *buf,
                      size_t size)
{
    const struct schema_range *r = f->range;
    if (!r) {
        snprintf(buf, size, "not finite");
        return;
    }
    int n = snprintf(buf, size, "outside %s", r->text);
    if (n < 0 || (size_t)n >= size || r->nset) return;
    char refs[160] = "";
    size_t k = 0;
    if (r->lo.ref) k += put_ref(refs + k, sizeof refs - k, &r->lo, lo_ref);
    if (r->hi.ref && !(r->lo.ref && strcmp(r->lo.ref, r->hi.ref) == 0)) {
        if (k) k += (size_t)snprintf(refs + k, sizeof refs - k, ", ");
        put_ref(refs + k, sizeof refs - k, &r->hi, hi_ref);
    }
    if (*refs) snprintf(buf + n, size - (size_t)n, " (%s)", refs);
}
