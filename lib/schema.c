#include "schema.h"

#include <string.h>

const struct schema *schema_find(const char *name)
{
    for (int i = 0; i < schema_count; i++)
        if (strcmp(schema_table[i].name, name) == 0)
            return &schema_table[i];
    return NULL;
}

const struct schema_field *schema_field_find(const struct schema *s, const char *name)
{
    for (int i = 0; i < s->nfields; i++)
        if (strcmp(s->fields[i].name, name) == 0)
            return &s->fields[i];
    return NULL;
}
