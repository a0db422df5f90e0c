/* rec_header: the header parser of lib/rec: an ECSV header (a YAML subset:
 * delimiter, the datatype list, meta with schema, trailer and history) or a
 * plain CSV's names row, then the columns checked against the schema. */
#include "rec_int.h"

#include <strings.h>

/* ---- the ECSV header: a YAML subset ---- */

static const char *skip_ws(const char *p)
{
    while (*p == ' ' || *p == '\t')
        p++;
    return p;
}

/* Parses a YAML scalar at *pp that ends at one of the characters in `stops`
 * (outside quotes) or at the end; returns it unquoted, advances *pp. */
static char *yaml_scalar(const char **pp, const char *stops, int *bad)
{
    const char *p = skip_ws(*pp);
    char *out = xrealloc(NULL, strlen(p) + 1);
    size_t n = 0;
    if (*p == '\'') {
        p++;
        for (;; p++) {
            if (!*p) {
                *bad = 1;
                break;
            }
            if (*p == '\'') {
                if (p[1] == '\'') {
                    out[n++] = '\'';
                    p++;
                    continue;
                }
                p++;
                break;
            }
            out[n++] = *p;
        }
    } else if (*p == '"') {
        p++;
        for (;; p++) {
            if (!*p) {
                *bad = 1;
                break;
            }
            if (*p == '"') {
                p++;
                break;
            }
            if (*p == '\\' && p[1]) {
                p++;
                out[n++] = *p == 'n' ? '\n' : *p == 't' ? '\t' : *p;
                continue;
            }
            out[n++] = *p;
        }
    } else {
        int depth = 0;
        for (; *p; p++) {
            if (depth == 0 && strchr(stops, *p)) break;
            if (*p == '#' && n > 0 && (out[n - 1] == ' ' || out[n - 1] == '\t'))
                break; /* comment */
            if (*p == '{' || *p == '[') depth++;
            if ((*p == '}' || *p == ']') && depth > 0) depth--;
            out[n++] = *p;
        }
        while (n > 0 && (out[n - 1] == ' ' || out[n - 1] == '\t'))
            n--;
    }
    out[n] = '\0';
    *pp = skip_ws(p);
    return out;
}

/* "{name: a, unit: m, datatype: float64, description: text}" */
static int parse_column_map(struct rec_reader *r, const char *p, struct err *e)
{
    struct rec_col c = {0};
    int bad = 0;
    p = skip_ws(p);
    if (*p != '{')
        return err_set(e, "%s:%ld: expected a {name: ..., datatype: ...} column entry", r->filename,
                       r->lineno);
    p++;
    while (!bad) {
        p = skip_ws(p);
        if (*p == '}') break;
        const char *k = p;
        while (*p && *p != ':' && *p != ',' && *p != '}')
            p++;
        if (*p != ':') {
            bad = 1;
            break;
        }
        char *key = xstrndup(k, (size_t)(p - k));
        p++;
        char *val = yaml_scalar(&p, ",}", &bad);
        char **slot = strcmp(key, "name") == 0          ? &c.name
                      : strcmp(key, "unit") == 0        ? &c.unit
                      : strcmp(key, "datatype") == 0    ? &c.datatype
                      : strcmp(key, "description") == 0 ? &c.description
                                                        : NULL;
        if (slot) {
            free(*slot);
            *slot = val;
        } else {
            free(val);
        }
        free(key);
        if (*p == ',')
            p++;
        else if (*p != '}')
            bad = 1;
    }
    if (bad || !c.name || !c.datatype) {
        free(c.name);
        free(c.unit);
        free(c.datatype);
        free(c.description);
        return err_set(e, "%s:%ld: malformed column entry (a flow mapping with name and datatype)",
                       r->filename, r->lineno);
    }
    if (!c.unit) c.unit = xstrdup("");
    if (!c.description) c.description = xstrdup("");
    r->cols = xrealloc(r->cols, (size_t)(r->ncols + 1) * sizeof *r->cols);
    r->col_line = xrealloc(r->col_line, (size_t)(r->ncols + 1) * sizeof *r->col_line);
    r->col_line[r->ncols] = r->lineno;
    r->cols[r->ncols++] = c;
    return 0;
}

static int is_key_line(const char *p, size_t *keylen)
{
    const char *q = p;
    if (!((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') || *q == '_')) return 0;
    while ((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') || (*q >= '0' && *q <= '9') ||
           *q == '_' || *q == '-')
        q++;
    if (*q != ':' || (q[1] != '\0' && q[1] != ' ')) return 0;
    *keylen = (size_t)(q - p);
    return 1;
}

enum section { SEC_NONE, SEC_DATATYPE, SEC_META, SEC_OTHER };

/* What the header parser knows between lines. */
struct ecsv_state {
    enum section sec;
    int seen_dashes, delim_ok;
    int in_history;      /* the "- item" lines now are meta.history's */
    int meta_key_indent; /* the indent of meta's entries, -1 before the first */
    int omap;            /* meta is an !!omap: its entries are "- key: value" */
};

/* A line before "# ---": the dashes, or a blank comment. */
static int ecsv_dashes(struct rec_reader *r, struct ecsv_state *h, const char *p, struct err *e)
{
    if (strncmp(p, "---", 3) == 0 && *skip_ws(p + 3) == '\0')
        h->seen_dashes = 1;
    else if (*skip_ws(p) != '\0')
        return err_set(e, "%s:%ld: expected '# ---' after '# %%ECSV 1.0'", r->filename, r->lineno);
    return 0;
}

/* A top-level "key: value" line: the delimiter (only ',' is read), or the
 * start of a section: datatype, meta, or another that is ignored. */
static int ecsv_top_key(struct rec_reader *r, struct ecsv_state *h, const char *p, struct err *e)
{
    size_t kl;
    int bad = 0;
    if (!is_key_line(p, &kl))
        return err_set(e, "%s:%ld: cannot read this ECSV header line", r->filename, r->lineno);
    const char *v = p + kl + 1;
    h->in_history = 0;
    if (kl == 9 && strncmp(p, "delimiter", 9) == 0) {
        char *d = yaml_scalar(&v, "", &bad);
        h->delim_ok = strcmp(d, ",") == 0;
        free(d);
        if (!h->delim_ok)
            return err_set(e, "%s:%ld: only the ',' delimiter is read", r->filename, r->lineno);
        h->sec = SEC_NONE;
    } else if (kl == 8 && strncmp(p, "datatype", 8) == 0) {
        h->sec = SEC_DATATYPE;
    } else if (kl == 4 && strncmp(p, "meta", 4) == 0) {
        h->sec = SEC_META;
        h->meta_key_indent = -1;
        h->omap = 0;
    } else {
        h->sec = SEC_OTHER;
    }
    return 0;
}

/* A "- item" line under a meta entry (p the line past its indent, item the
 * text past the dash): a line of the history, or another entry's, kept as
 * it stands. */
static int meta_item(struct rec_reader *r, const struct ecsv_state *h, const char *p,
                     const char *item, struct err *e)
{
    int bad = 0;
    char *s = yaml_scalar(&item, "", &bad);
    if (bad) {
        free(s);
        return err_set(e, "%s:%ld: unterminated quoted string", r->filename, r->lineno);
    }
    if (h->in_history) {
        push_str(&r->history, &r->nhist, s);
    } else {
        char *raw = xrealloc(NULL, strlen(p) + 4);
        sprintf(raw, "  %s", p);
        push_str(&r->meta_extra, &r->nextra, raw);
        free(s);
    }
    return 0;
}

/* meta.history's value v: a flow sequence [a, 'b', ...], or nothing (its
 * "- item" lines follow); *bad set if it is neither. */
static void meta_history(struct rec_reader *r, struct ecsv_state *h, const char *v, int *bad)
{
    v = skip_ws(v);
    if (*v == '[') {
        for (v++; !*bad && *(v = skip_ws(v)) && *v != ']';) {
            push_str(&r->history, &r->nhist, yaml_scalar(&v, ",]", bad));
            if (*v == ',') v++;
        }
        *bad = *bad || *v != ']';
    } else if (*v != '\0') {
        *bad = 1;
    } else {
        h->in_history = 1;
    }
}

/* A meta entry "key: value" (q past the dash of the !!omap form): schema,
 * trailer and history are read, any other is kept as it stands. */
static int meta_entry(struct rec_reader *r, struct ecsv_state *h, const char *q, struct err *e)
{
    size_t kl;
    int bad = 0;
    /* astropy writes omap entries as one-key flow mappings: "- {schema: x}" */
    char *flow = NULL;
    if (*q == '{') {
        const char *in = skip_ws(q + 1), *close = strrchr(in, '}');
        if (close) q = flow = xstrndup(in, (size_t)(close - in));
    }
    if (!is_key_line(q, &kl)) {
        free(flow);
        return err_set(e, "%s:%ld: cannot read this meta line", r->filename, r->lineno);
    }
    const char *v = q + kl + 1;
    h->in_history = 0;
    if (kl == 6 && strncmp(q, "schema", 6) == 0) {
        free(r->schema_name);
        r->schema_name = yaml_scalar(&v, "", &bad);
        r->schema_line = r->lineno;
    } else if (kl == 7 && strncmp(q, "trailer", 7) == 0) {
        char *b = yaml_scalar(&v, "", &bad);
        if (!bad && strcasecmp(b, "true") != 0 && strcasecmp(b, "false") != 0) {
            free(b);
            free(flow);
            return err_set(e, "%s:%ld: meta.trailer must be true or false", r->filename, r->lineno);
        }
        r->trailer = strcasecmp(b, "true") == 0;
        free(b);
    } else if (kl == 7 && strncmp(q, "history", 7) == 0) {
        meta_history(r, h, v, &bad);
    } else {
        char *raw = xrealloc(NULL, strlen(q) + 4);
        sprintf(raw, "  %s", q);
        push_str(&r->meta_extra, &r->nextra, raw);
    }
    free(flow);
    if (bad)
        return err_set(e, "%s:%ld: malformed meta value (an unterminated quote or list?)",
                       r->filename, r->lineno);
    return 0;
}

/* A line of the meta section: "key: value" entries (or "- key: value" in
 * the !!omap form) and the "- item" lists under them. */
static int meta_line(struct rec_reader *r, struct ecsv_state *h, const char *p, int indent,
                     struct err *e)
{
    int dash = strncmp(p, "- ", 2) == 0;
    const char *q = dash ? skip_ws(p + 2) : p;
    if (h->meta_key_indent < 0) {
        h->omap = dash;
        h->meta_key_indent = indent;
    }
    int is_entry = h->omap ? dash && indent == h->meta_key_indent : !dash;
    if (is_entry) return meta_entry(r, h, q, e);
    if (!dash) return err_set(e, "%s:%ld: cannot read this meta line", r->filename, r->lineno);
    return meta_item(r, h, p, q, e);
}

/* One '#' line of the header after "# %ECSV 1.0", p past the '#' and one
 * space. */
static int ecsv_line(struct rec_reader *r, struct ecsv_state *h, const char *p, struct err *e)
{
    if (!h->seen_dashes) return ecsv_dashes(r, h, p, e);
    int indent = (int)(skip_ws(p) - p);
    p = skip_ws(p);
    if (*p == '\0' || *p == '#') return 0;
    if (indent == 0 && strncmp(p, "- ", 2) != 0) return ecsv_top_key(r, h, p, e);
    if (h->sec == SEC_DATATYPE) {
        if (strncmp(p, "- ", 2) != 0)
            return err_set(e, "%s:%ld: expected a '- {name: ...}' column entry", r->filename,
                           r->lineno);
        return parse_column_map(r, p + 2, e);
    }
    if (h->sec == SEC_META) return meta_line(r, h, p, indent, e);
    return 0; /* SEC_OTHER (e.g. "schema: astropy-2.0") is ignored */
}

/* Parses the "# " lines after "# %ECSV 1.0", up to the names row, which is
 * returned (or NULL, with e set on error, or with *eof at the end). */
static char *parse_ecsv_header(struct rec_reader *r, size_t *namelen, struct err *e)
{
    struct ecsv_state h = {.sec = SEC_NONE, .meta_key_indent = -1};
    size_t len;
    char *line;
    while ((line = rec_next_line(r, &len, e))) {
        if (len > 0 && line[len - 1] == '\r') line[--len] = '\0';
        if (line[0] != '#') {
            if (!h.seen_dashes) {
                err_set(e, "%s:%ld: ECSV header has no '# ---' line", r->filename, r->lineno);
                return NULL;
            }
            if (!h.delim_ok) {
                err_set(e,
                        "%s:%ld: ECSV header must declare delimiter: ',' (only commas are "
                        "read; astropy: write with delimiter=',')",
                        r->filename, r->lineno);
                return NULL;
            }
            *namelen = len;
            return line;
        }
        const char *p = line + 1;
        if (*p == ' ') p++;
        if (ecsv_line(r, &h, p, e) < 0) return NULL;
    }
    if (r->eof >= 0)
        err_set(e, "%s:%ld: the stream ends inside its header (no column names row)", r->filename,
                r->lineno);
    return NULL;
}

/* ---- the names row and the schema ---- */

static int check_schema(struct rec_reader *r, struct err *e)
{
    const struct schema *s = r->expect;
    if (!r->plain && strcmp(r->schema_name, s->name) != 0)
        return err_set(e, "%s:%ld: wrong schema: the stream is '%s', expected '%s'", r->filename,
                       r->schema_line ? r->schema_line : r->lineno,
                       *r->schema_name ? r->schema_name : "(none: no meta.schema)", s->name);
    for (int i = 0; i < s->nfields; i++) {
        const struct schema_field *f = &s->fields[i];
        int c = rec_find(r, f->name);
        if (c < 0) {
            if (f->required)
                return err_set(e, "%s:%ld: missing required column '%s' (%s)", r->filename,
                               r->plain ? r->row_line : r->lineno, f->name, s->name);
            continue;
        }
        if (r->plain) continue;
        if (strcmp(r->cols[c].unit, f->unit) != 0)
            return err_set(e, "%s:%ld: column '%s' has unit '%s', %s wants '%s'", r->filename,
                           rec_col_place(r, c), f->name, r->cols[c].unit, s->name, f->unit);
        if (!rec_type_fits(r->cols[c].datatype, rec_type_of(f->datatype)))
            return err_set(e, "%s:%ld: column '%s' is %s, %s wants %s", r->filename,
                           rec_col_place(r, c), f->name, r->cols[c].datatype, s->name, f->datatype);
    }
    return 0;
}

/* The first lines up to the names row, which is returned with its length
 * (or NULL with e set): an ECSV header, or a plain CSV's leading '#' and
 * blank lines. */
static char *read_to_names(struct rec_reader *r, unsigned flags, size_t *len, struct err *e)
{
    char *line = rec_next_line(r, len, e);
    if (!line) {
        if (r->eof >= 0) err_set(e, "%s: empty stream (no header)", r->filename);
        return NULL;
    }
    if (*len > 0 && line[*len - 1] == '\r') line[--*len] = '\0';
    if (strncmp(line, "# %ECSV ", 8) == 0) {
        if (strncmp(line + 8, "1.", 2) != 0) {
            err_set(e, "%s:1: ECSV version %s is not read (1.0 is)", r->filename, line + 8);
            return NULL;
        }
        return parse_ecsv_header(r, len, e);
    }
    r->plain = 1;
    if (flags & REC_ECSV_ONLY) {
        err_set(e, "%s:1: not an ECSV stream (no '# %%ECSV 1.0' line)", r->filename);
        return NULL;
    }
    while (line[0] == '#' || *len == 0) {
        line = rec_next_line(r, len, e);
        if (!line) {
            if (r->eof >= 0) err_set(e, "%s:%ld: no header row", r->filename, r->lineno);
            return NULL;
        }
        if (*len > 0 && line[*len - 1] == '\r') line[--*len] = '\0';
    }
    return line;
}

/* The names row, through libcsv like every record: the plain CSV's columns,
 * or the ECSV header's, which it must name in order; no name empty or twice. */
static int read_names(struct rec_reader *r, char *line, size_t len, struct err *e)
{
    r->row_line = r->lineno;
    r->grow_fields = 1;
    size_t n = rec_with_newline(line, len);
    if (csv_parse(&r->csv, line, n, rec_on_field, rec_on_record, r) != n || !r->row_done)
        return err_set(e, "%s:%ld: cannot read the column names row (%s)", r->filename, r->lineno,
                       r->row_done ? rec_csv_reason(r) : "a quoted name spans lines");
    r->row_done = 0;
    r->grow_fields = 0;
    if (r->plain) {
        r->ncols = r->nfields;
        r->cols = xrealloc(NULL, (size_t)r->ncols * sizeof *r->cols);
        for (int i = 0; i < r->ncols; i++)
            r->cols[i] = (struct rec_col){xstrdup(r->arena + r->off[i]), xstrdup(""), xstrdup(""),
                                          xstrdup("")};
    } else {
        if (r->nfields != r->ncols)
            return err_set(e, "%s:%ld: %d column names, but the header declares %d columns",
                           r->filename, r->lineno, r->nfields, r->ncols);
        for (int i = 0; i < r->ncols; i++)
            if (strcmp(r->arena + r->off[i], r->cols[i].name) != 0)
                return err_set(e, "%s:%ld: column %d is named '%s' here but '%s' in the header",
                               r->filename, r->lineno, i + 1, r->arena + r->off[i],
                               r->cols[i].name);
    }
    for (int i = 0; i < r->ncols; i++) {
        if (!*r->cols[i].name)
            return err_set(e, "%s:%ld: column %d has an empty name", r->filename, r->row_line,
                           i + 1);
        for (int j = 0; j < i; j++)
            if (strcmp(r->cols[i].name, r->cols[j].name) == 0)
                return err_set(e, "%s:%ld: column '%s' appears twice", r->filename, r->row_line,
                               r->cols[i].name);
    }
    return 0;
}

int rec_read_header(struct rec_reader *r, unsigned flags, struct err *e)
{
    size_t len;
    char *line = read_to_names(r, flags, &len, e);
    if (!line || read_names(r, line, len, e) < 0) return -1;
    if (r->ncols > r->maxfields) {
        r->maxfields = r->ncols;
        r->off = xrealloc(r->off, (size_t)r->maxfields * sizeof *r->off);
        r->flen = xrealloc(r->flen, (size_t)r->maxfields * sizeof *r->flen);
    }
    r->maxfields = r->ncols;
    if (!r->schema_name) r->schema_name = xstrdup("");
    if (!r->expect && (flags & REC_CHECK_DECLARED) && *r->schema_name)
        r->expect = schema_find(r->schema_name);
    if (r->expect && check_schema(r, e) < 0) return -1;
    /* Every schema column is checked on every row, used by the program or not. */
    for (int i = 0; r->expect && i < r->expect->nfields; i++) {
        const struct schema_field *f = &r->expect->fields[i];
        int h;
        if (rec_find(r, f->name) >= 0 &&
            rec_bind(r, f->name, r->plain ? "" : f->unit, rec_type_of(f->datatype), 0, &h, e) < 0)
            return -1;
    }
    return 0;
}
