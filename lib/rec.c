#include "rec.h"

#include "num.h"
#include "schema.h"

#include <csv.h>
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

struct binding {
    int col;
    enum rec_type type;
    int nan_ok;
    double d;
    long long i;
    /* the schema's check of the value: none (strings, no schema), inline
     * (lo <= v <= hi, open ends made closed with nextafter; a float64
     * without a range must be finite: lo, hi = -+DBL_MAX), or once the row
     * is parsed (a set, or ends that refer to the values of other bindings:
     * lo_ref, hi_ref, -1 if none or the column is absent) */
    enum { CHECK_NONE, CHECK_INLINE, CHECK_ROW } check;
    double lo, hi;
    const struct schema_field *field;
    int lo_ref, hi_ref;
};

struct rec_reader {
    rec_readfn fn;
    void *ctx;
    int fd;
    int own_fd;
    char *filename;
    const struct schema *expect;

    /* input buffer: bytes [beg, end) not consumed yet */
    char *buf;
    size_t cap, beg, end;
    int eof;
    long lineno; /* lines consumed */

    struct csv_parser csv;
    int plain;
    char *schema_name;
    long schema_line; /* header line of meta.schema */
    struct rec_col *cols;
    long *col_line; /* header line that declared the column */
    int ncols;
    char **history;
    int nhist;
    char **meta_extra; /* meta lines other than schema, trailer and history, normalised */
    int nextra;
    int trailer;   /* meta.trailer: true, the stream must end with "# end: N rows" */
    int end_seen;  /* that line has been read */
    long long nrows; /* rows returned by rec_next */

    /* current row */
    char *arena;
    size_t arena_len, arena_cap;
    size_t *off, *flen;
    int nfields, maxfields, grow_fields;
    int row_done, pending, csv_failed;
    long row_line;

    struct binding *bind;
    int nbind;
    int *row_checks; /* the bindings checked once the row is parsed */
    int nrow_checks;
};

/* ---- small helpers ---- */

#define xrealloc err_xrealloc

static char *xstrndup(const char *s, size_t n)
{
    char *d = xrealloc(NULL, n + 1);
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

static char *xstrdup(const char *s)
{
    return xstrndup(s, strlen(s));
}

static void push_str(char ***v, int *n, char *s)
{
    *v = xrealloc(*v, (size_t)(*n + 1) * sizeof **v);
    (*v)[(*n)++] = s;
}

/* ---- input lines ---- */

static ssize_t read_fd(void *ctx, char *buf, size_t n)
{
    int fd = *(int *)ctx;
    for (;;) {
        ssize_t k = read(fd, buf, n);
        if (k < 0 && errno == EINTR)
            continue;
        return k;
    }
}

/* A UTF-8 byte order mark that spreadsheet programs put before a CSV file's
 * first line is not part of the first column's name. */
static char *skip_bom(const struct rec_reader *r, char *line, size_t *len)
{
    if (r->lineno == 1 && *len >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) {
        *len -= 3;
        return line + 3;
    }
    return line;
}

/* Returns the next line (its newline replaced by a NUL; the buffer keeps room
 * for one more byte) or NULL at the end of input, or on a read error with e set
 * and r->eof < 0. */
static char *next_raw_line(struct rec_reader *r, size_t *len, struct err *e)
{
    size_t scan = r->beg;
    for (;;) {
        char *nl = memchr(r->buf + scan, '\n', r->end - scan);
        if (nl) {
            char *line = r->buf + r->beg;
            *len = (size_t)(nl - line);
            *nl = '\0';
            r->beg += *len + 1;
            r->lineno++;
            return skip_bom(r, line, len);
        }
        if (r->eof) {
            if (r->beg == r->end)
                return NULL;
            char *line = r->buf + r->beg;
            *len = r->end - r->beg;
            /* room for the NUL and an added newline was kept by the refill */
            line[*len] = '\0';
            r->beg = r->end;
            r->lineno++;
            return skip_bom(r, line, len);
        }
        /* refill: move the partial line to the front, grow if it fills the buffer */
        scan = r->end;
        if (r->beg > 0) {
            memmove(r->buf, r->buf + r->beg, r->end - r->beg);
            scan -= r->beg;
            r->end -= r->beg;
            r->beg = 0;
        }
        if (r->cap - r->end < 4096) {
            r->cap *= 2;
            r->buf = xrealloc(r->buf, r->cap);
        }
        ssize_t k = r->fn(r->ctx, r->buf + r->end, r->cap - r->end - 2);
        if (k < 0) {
            err_set(e, "%s: read error: %s", r->filename, strerror(errno));
            r->eof = -1;
            return NULL;
        }
        if (k == 0)
            r->eof = 1;
        r->end += (size_t)k;
    }
}

/* next_raw_line, refusing a NUL byte (as a read error: r->eof < 0), which
 * would cut a field or a name short where it is read as a C string. */
static char *next_line(struct rec_reader *r, size_t *len, struct err *e)
{
    char *line = next_raw_line(r, len, e);
    const char *nul = line ? memchr(line, '\0', *len) : NULL;
    if (nul) {
        err_set(e, "%s:%ld: character %ld is a NUL byte (a stream is text)", r->filename,
                r->lineno, (long)(nul - line) + 1);
        r->eof = -1;
        return NULL;
    }
    return line;
}

/* Puts the newline back at the end of a line (a last line without one gets
 * one) so that the line goes to libcsv in one call. */
static size_t with_newline(char *line, size_t len)
{
    line[len] = '\n';
    return len + 1;
}

/* ---- libcsv callbacks ---- */

static void on_field(void *s, size_t len, void *data)
{
    struct rec_reader *r = data;
    if (r->nfields >= r->maxfields) {
        if (!r->grow_fields) {
            r->nfields++; /* counted for the message, not kept */
            return;
        }
        r->maxfields = r->maxfields ? 2 * r->maxfields : 16;
        r->off = xrealloc(r->off, (size_t)r->maxfields * sizeof *r->off);
        r->flen = xrealloc(r->flen, (size_t)r->maxfields * sizeof *r->flen);
    }
    if (r->arena_len + len + 1 > r->arena_cap) {
        while (r->arena_len + len + 1 > r->arena_cap)
            r->arena_cap = r->arena_cap ? 2 * r->arena_cap : 4096;
        r->arena = xrealloc(r->arena, r->arena_cap);
    }
    memcpy(r->arena + r->arena_len, s, len);
    r->arena[r->arena_len + len] = '\0';
    r->off[r->nfields] = r->arena_len;
    r->flen[r->nfields] = len;
    r->arena_len += len + 1;
    r->nfields++;
}

static void on_record(int c, void *data)
{
    (void)c;
    struct rec_reader *r = data;
    r->row_done = 1;
}

static const char *csv_reason(struct rec_reader *r)
{
    int code = csv_error(&r->csv);
    if (code == CSV_EPARSE)
        return "malformed field: a quote inside an unquoted field, or text after a closing quote";
    return csv_strerror(code);
}

/* ---- the end of a stream ---- */

/* A stream whose header says meta.trailer: true ends with "# end: N rows",
 * N its number of rows: a stream cut short (its writer killed, a disk full, a
 * stage that failed midway) lacks the line, and the reader refuses it, so that
 * the last stage of a pipeline fails when any stage before it did not finish.
 * Other '#' lines after the header stay comments. */
static const char end_prefix[] = "# end:";

static int err_missing_end(const struct rec_reader *r, struct err *e)
{
    return err_set(e, "%s:%ld: the stream ends without its '# end: N rows' line: the stage that "
                   "wrote it did not finish",
                   r->filename, r->lineno);
}

/* Checks a '#' line of a stream that declares its trailer: the end line
 * (once, with the number of rows read) or a comment. */
static int end_line(struct rec_reader *r, const char *line, size_t n, struct err *e)
{
    size_t k = sizeof end_prefix - 1;
    if (n < k || memcmp(line, end_prefix, k) != 0)
        return 0;
    if (r->end_seen)
        return err_set(e, "%s:%ld: a second '# end: N rows' line", r->filename, r->lineno);
    long long count = 0;
    size_t i = k, digits = 0;
    if (i < n && line[i] == ' ')
        i++;
    for (; i < n && line[i] >= '0' && line[i] <= '9' && digits < 18; i++, digits++)
        count = 10 * count + (line[i] - '0');
    if (digits == 0 || n - i != 5 || memcmp(line + i, " rows", 5) != 0)
        return err_set(e, "%s:%ld: garbled end line '%.*s' (expected '# end: N rows')",
                       r->filename, r->lineno, (int)(n > 60 ? 60 : n), line);
    if (count != r->nrows)
        return err_set(e, "%s:%ld: the stream's end line says %lld rows but has %lld: rows were "
                       "lost or added after it was written",
                       r->filename, r->lineno, count, r->nrows);
    r->end_seen = 1;
    return 0;
}

/* Reads one CSV record (which may span lines inside quotes) into the row.
 * Returns 1, 0 at the end, -1 on error.  Comment and blank lines between
 * records are skipped. */
static int read_record(struct rec_reader *r, struct err *e)
{
    r->nfields = 0;
    r->arena_len = 0;
    r->pending = 0;
    for (;;) {
        size_t len;
        char *line = next_line(r, &len, e);
        if (!line) {
            if (r->eof < 0)
                return -1;
            if (!r->pending)
                return r->trailer && !r->end_seen ? err_missing_end(r, e) : 0;
            if (csv_fini(&r->csv, on_field, on_record, r) != 0 || !r->row_done)
                return err_set(e, "%s:%ld: field %d%s%s%s: unterminated quoted field (the "
                               "record starts here)",
                               r->filename, r->row_line, r->nfields + 1,
                               r->nfields < r->ncols ? " '" : "",
                               r->nfields < r->ncols ? r->cols[r->nfields].name : "",
                               r->nfields < r->ncols ? "'" : "");
            break;
        }
        if (!r->pending) {
            size_t n = len;
            if (n > 0 && line[n - 1] == '\r')
                n--;
            if (n == 0)
                continue;
            if (line[0] == '#') {
                if (r->trailer && end_line(r, line, n, e) < 0)
                    return -1;
                continue;
            }
            if (r->end_seen)
                return err_set(e, "%s:%ld: a row after the stream's '# end: N rows' line",
                               r->filename, r->lineno);
            r->row_line = r->lineno;
        }
        r->pending = 1;
        size_t n = with_newline(line, len);
        if (csv_parse(&r->csv, line, n, on_field, on_record, r) != n)
            return err_set(e, "%s:%ld: field %d%s%s%s: %s", r->filename, r->lineno,
                           r->nfields + 1, r->nfields < r->ncols ? " '" : "",
                           r->nfields < r->ncols ? r->cols[r->nfields].name : "",
                           r->nfields < r->ncols ? "'" : "", csv_reason(r));
        if (r->row_done)
            break;
    }
    r->row_done = 0;
    r->pending = 0;
    return 1;
}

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
            if (depth == 0 && strchr(stops, *p))
                break;
            if (*p == '#' && n > 0 && (out[n - 1] == ' ' || out[n - 1] == '\t'))
                break; /* comment */
            if (*p == '{' || *p == '[')
                depth++;
            if ((*p == '}' || *p == ']') && depth > 0)
                depth--;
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
        return err_set(e, "%s:%ld: expected a {name: ..., datatype: ...} column entry",
                       r->filename, r->lineno);
    p++;
    while (!bad) {
        p = skip_ws(p);
        if (*p == '}')
            break;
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
    if (!c.unit)
        c.unit = xstrdup("");
    if (!c.description)
        c.description = xstrdup("");
    r->cols = xrealloc(r->cols, (size_t)(r->ncols + 1) * sizeof *r->cols);
    r->col_line = xrealloc(r->col_line, (size_t)(r->ncols + 1) * sizeof *r->col_line);
    r->col_line[r->ncols] = r->lineno;
    r->cols[r->ncols++] = c;
    return 0;
}

static int is_key_line(const char *p, size_t *keylen)
{
    const char *q = p;
    if (!((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') || *q == '_'))
        return 0;
    while ((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') || (*q >= '0' && *q <= '9') ||
           *q == '_' || *q == '-')
        q++;
    if (*q != ':' || (q[1] != '\0' && q[1] != ' '))
        return 0;
    *keylen = (size_t)(q - p);
    return 1;
}

enum section { SEC_NONE, SEC_DATATYPE, SEC_META, SEC_OTHER };

/* Parses the "# " lines after "# %ECSV 1.0", up to the names row, which is
 * returned (or NULL, with e set on error, or with *eof at the end). */
static char *parse_ecsv_header(struct rec_reader *r, size_t *namelen, struct err *e)
{
    enum section sec = SEC_NONE;
    int seen_dashes = 0, delim_ok = 0, in_history = 0;
    int meta_key_indent = -1, omap = 0;
    size_t len;
    char *line;
    while ((line = next_line(r, &len, e))) {
        if (len > 0 && line[len - 1] == '\r')
            line[--len] = '\0';
        if (line[0] != '#') {
            if (!seen_dashes) {
                err_set(e, "%s:%ld: ECSV header has no '# ---' line", r->filename, r->lineno);
                return NULL;
            }
            if (!delim_ok) {
                err_set(e, "%s:%ld: ECSV header must declare delimiter: ',' (only commas are "
                        "read; astropy: write with delimiter=',')",
                        r->filename, r->lineno);
                return NULL;
            }
            *namelen = len;
            return line;
        }
        const char *p = line + 1;
        if (*p == ' ')
            p++;
        if (!seen_dashes) {
            if (strncmp(p, "---", 3) == 0 && *skip_ws(p + 3) == '\0')
                seen_dashes = 1;
            else if (*skip_ws(p) != '\0') {
                err_set(e, "%s:%ld: expected '# ---' after '# %%ECSV 1.0'", r->filename,
                        r->lineno);
                return NULL;
            }
            continue;
        }
        int indent = (int)(skip_ws(p) - p);
        p = skip_ws(p);
        if (*p == '\0' || *p == '#')
            continue;
        size_t kl;
        int bad = 0;
        if (indent == 0 && strncmp(p, "- ", 2) != 0) {
            if (!is_key_line(p, &kl)) {
                err_set(e, "%s:%ld: cannot read this ECSV header line", r->filename, r->lineno);
                return NULL;
            }
            const char *v = p + kl + 1;
            in_history = 0;
            if (kl == 9 && strncmp(p, "delimiter", 9) == 0) {
                char *d = yaml_scalar(&v, "", &bad);
                delim_ok = strcmp(d, ",") == 0;
                free(d);
                if (!delim_ok) {
                    err_set(e, "%s:%ld: only the ',' delimiter is read", r->filename, r->lineno);
                    return NULL;
                }
                sec = SEC_NONE;
            } else if (kl == 8 && strncmp(p, "datatype", 8) == 0) {
                sec = SEC_DATATYPE;
            } else if (kl == 4 && strncmp(p, "meta", 4) == 0) {
                sec = SEC_META;
                meta_key_indent = -1;
                omap = 0;
            } else {
                sec = SEC_OTHER;
            }
            continue;
        }
        if (sec == SEC_DATATYPE) {
            if (strncmp(p, "- ", 2) != 0) {
                err_set(e, "%s:%ld: expected a '- {name: ...}' column entry", r->filename,
                        r->lineno);
                return NULL;
            }
            if (parse_column_map(r, p + 2, e) < 0)
                return NULL;
        } else if (sec == SEC_META) {
            /* "key: value" entries (or "- key: value" in the !!omap form) and the
             * "- item" lists under them. */
            const char *item = NULL;
            int dash = strncmp(p, "- ", 2) == 0;
            const char *q = dash ? skip_ws(p + 2) : p;
            if (meta_key_indent < 0) {
                omap = dash;
                meta_key_indent = indent;
            }
            int is_entry = omap ? dash && indent == meta_key_indent : !dash;
            if (!is_entry) {
                if (!dash) {
                    err_set(e, "%s:%ld: cannot read this meta line", r->filename, r->lineno);
                    return NULL;
                }
                item = q;
            }
            if (item) {
                char *s = yaml_scalar(&item, "", &bad);
                if (bad) {
                    free(s);
                    err_set(e, "%s:%ld: unterminated quoted string", r->filename, r->lineno);
                    return NULL;
                }
                if (in_history) {
                    push_str(&r->history, &r->nhist, s);
                } else {
                    char *raw = xrealloc(NULL, strlen(p) + 4);
                    sprintf(raw, "  %s", p);
                    push_str(&r->meta_extra, &r->nextra, raw);
                    free(s);
                }
                continue;
            }
            /* astropy writes omap entries as one-key flow mappings: "- {schema: x}" */
            char *flow = NULL;
            if (*q == '{') {
                const char *in = skip_ws(q + 1), *close = strrchr(in, '}');
                if (close)
                    q = flow = xstrndup(in, (size_t)(close - in));
            }
            if (!is_key_line(q, &kl)) {
                free(flow);
                err_set(e, "%s:%ld: cannot read this meta line", r->filename, r->lineno);
                return NULL;
            }
            const char *v = q + kl + 1;
            in_history = 0;
            if (kl == 6 && strncmp(q, "schema", 6) == 0) {
                free(r->schema_name);
                r->schema_name = yaml_scalar(&v, "", &bad);
                r->schema_line = r->lineno;
            } else if (kl == 7 && strncmp(q, "trailer", 7) == 0) {
                char *b = yaml_scalar(&v, "", &bad);
                if (!bad && strcasecmp(b, "true") != 0 && strcasecmp(b, "false") != 0) {
                    free(b);
                    free(flow);
                    err_set(e, "%s:%ld: meta.trailer must be true or false", r->filename,
                            r->lineno);
                    return NULL;
                }
                r->trailer = strcasecmp(b, "true") == 0;
                free(b);
            } else if (kl == 7 && strncmp(q, "history", 7) == 0) {
                v = skip_ws(v);
                if (*v == '[') { /* flow sequence: [a, 'b', ...] */
                    for (v++; !bad && *(v = skip_ws(v)) && *v != ']';) {
                        push_str(&r->history, &r->nhist, yaml_scalar(&v, ",]", &bad));
                        if (*v == ',')
                            v++;
                    }
                    bad = bad || *v != ']';
                } else if (*v != '\0') {
                    bad = 1;
                } else {
                    in_history = 1;
                }
            } else {
                char *raw = xrealloc(NULL, strlen(q) + 4);
                sprintf(raw, "  %s", q);
                push_str(&r->meta_extra, &r->nextra, raw);
            }
            free(flow);
            if (bad) {
                err_set(e, "%s:%ld: malformed meta value (an unterminated quote or list?)",
                        r->filename, r->lineno);
                return NULL;
            }
        }
        /* SEC_OTHER (e.g. "schema: astropy-2.0") is ignored */
    }
    if (r->eof >= 0)
        err_set(e, "%s:%ld: the stream ends inside its header (no column names row)",
                r->filename, r->lineno);
    return NULL;
}

/* ---- opening ---- */

static int type_fits(const char *declared, enum rec_type want)
{
    if (!*declared)
        return 1; /* plain CSV: checked field by field */
    int is_float = strncmp(declared, "float", 5) == 0;
    int is_int = strncmp(declared, "int", 3) == 0 || strncmp(declared, "uint", 4) == 0;
    switch (want) {
    case REC_FLOAT64:
        return is_float || is_int;
    case REC_INT64:
        return is_int;
    case REC_STRING:
        return 1;
    }
    return 0;
}

static enum rec_type type_of(const char *datatype)
{
    if (strcmp(datatype, "int64") == 0)
        return REC_INT64;
    if (strcmp(datatype, "string") == 0)
        return REC_STRING;
    return REC_FLOAT64;
}

static long col_place(const struct rec_reader *r, int i)
{
    return r->plain ? r->row_line : r->col_line[i];
}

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
        if (r->plain)
            continue;
        if (strcmp(r->cols[c].unit, f->unit) != 0)
            return err_set(e, "%s:%ld: column '%s' has unit '%s', %s wants '%s'", r->filename,
                           col_place(r, c), f->name, r->cols[c].unit, s->name, f->unit);
        if (!type_fits(r->cols[c].datatype, type_of(f->datatype)))
            return err_set(e, "%s:%ld: column '%s' is %s, %s wants %s", r->filename,
                           col_place(r, c), f->name, r->cols[c].datatype, s->name, f->datatype);
    }
    return 0;
}

static int read_header(struct rec_reader *r, unsigned flags, struct err *e)
{
    size_t len;
    char *line = next_line(r, &len, e);
    if (!line) {
        if (r->eof >= 0)
            err_set(e, "%s: empty stream (no header)", r->filename);
        return -1;
    }
    if (len > 0 && line[len - 1] == '\r')
        line[--len] = '\0';
    if (strncmp(line, "# %ECSV ", 8) == 0) {
        if (strncmp(line + 8, "1.", 2) != 0)
            return err_set(e, "%s:1: ECSV version %s is not read (1.0 is)", r->filename,
                           line + 8);
        line = parse_ecsv_header(r, &len, e);
        if (!line)
            return -1;
    } else {
        r->plain = 1;
        if (flags & REC_ECSV_ONLY)
            return err_set(e, "%s:1: not an ECSV stream (no '# %%ECSV 1.0' line)", r->filename);
        while (line[0] == '#' || len == 0) {
            line = next_line(r, &len, e);
            if (!line) {
                if (r->eof >= 0)
                    err_set(e, "%s:%ld: no header row", r->filename, r->lineno);
                return -1;
            }
            if (len > 0 && line[len - 1] == '\r')
                line[--len] = '\0';
        }
    }
    /* the names row, through libcsv like every record */
    r->row_line = r->lineno;
    r->grow_fields = 1;
    size_t n = with_newline(line, len);
    if (csv_parse(&r->csv, line, n, on_field, on_record, r) != n || !r->row_done)
        return err_set(e, "%s:%ld: cannot read the column names row (%s)", r->filename,
                       r->lineno, r->row_done ? csv_reason(r) : "a quoted name spans lines");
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
    if (r->ncols > r->maxfields) {
        r->maxfields = r->ncols;
        r->off = xrealloc(r->off, (size_t)r->maxfields * sizeof *r->off);
        r->flen = xrealloc(r->flen, (size_t)r->maxfields * sizeof *r->flen);
    }
    r->maxfields = r->ncols;
    if (!r->schema_name)
        r->schema_name = xstrdup("");
    if (!r->expect && (flags & REC_CHECK_DECLARED) && *r->schema_name)
        r->expect = schema_find(r->schema_name);
    if (r->expect && check_schema(r, e) < 0)
        return -1;
    /* Every schema column is checked on every row, used by the program or not. */
    for (int i = 0; r->expect && i < r->expect->nfields; i++) {
        const struct schema_field *f = &r->expect->fields[i];
        int h;
        if (rec_find(r, f->name) >= 0 &&
            rec_bind(r, f->name, r->plain ? "" : f->unit, type_of(f->datatype), 0, &h, e) < 0)
            return -1;
    }
    return 0;
}

/* A reader over fn/ctx, its header read and checked; NULL with e set. */
static struct rec_reader *reader_open(rec_readfn fn, void *ctx, int fd, const char *filename,
                                      const char *schema, unsigned flags, struct err *e)
{
    const struct schema *expect = NULL;
    if (schema && !(expect = schema_find(schema))) {
        err_set(e, "unknown schema '%s'", schema);
        return NULL;
    }
    struct rec_reader *r = xrealloc(NULL, sizeof *r);
    memset(r, 0, sizeof *r);
    r->fn = fn;
    r->fd = fd;
    r->ctx = fn == read_fd ? &r->fd : ctx;
    r->filename = xstrdup(!filename || strcmp(filename, "-") == 0 ? "<stdin>" : filename);
    r->expect = expect;
    r->cap = 1 << 16;
    r->buf = xrealloc(NULL, r->cap);
    if (csv_init(&r->csv, CSV_STRICT | CSV_APPEND_NULL | CSV_STRICT_FINI) != 0) {
        err_set(e, "%s: cannot start the CSV parser", r->filename);
        rec_close(r);
        return NULL;
    }
    if (read_header(r, flags, e) < 0) {
        rec_close(r);
        return NULL;
    }
    return r;
}

struct rec_reader *rec_open_fn(rec_readfn fn, void *ctx, const char *filename, const char *schema,
                               unsigned flags, struct err *e)
{
    return reader_open(fn, ctx, -1, filename, schema, flags, e);
}

struct rec_reader *rec_open_fd(int fd, const char *filename, const char *schema, unsigned flags,
                               struct err *e)
{
    return reader_open(read_fd, NULL, fd, filename, schema, flags, e);
}

struct rec_reader *rec_open_path(const char *path, const char *schema, unsigned flags,
                                 struct err *e)
{
    if (strcmp(path, "-") == 0)
        return rec_open_fd(0, "-", schema, flags, e);
    int fd = open(path, O_RDONLY);
    if (fd < 0) {
        err_set(e, "%s: %s", path, strerror(errno));
        return NULL;
    }
    struct rec_reader *r = rec_open_fd(fd, path, schema, flags, e);
    if (!r) {
        close(fd);
        return NULL;
    }
    r->own_fd = 1;
    return r;
}

void rec_close(struct rec_reader *r)
{
    if (!r)
        return;
    if (r->own_fd)
        close(r->fd);
    csv_free(&r->csv);
    for (int i = 0; i < r->ncols; i++) {
        free(r->cols[i].name);
        free(r->cols[i].unit);
        free(r->cols[i].datatype);
        free(r->cols[i].description);
    }
    for (int i = 0; i < r->nhist; i++)
        free(r->history[i]);
    for (int i = 0; i < r->nextra; i++)
        free(r->meta_extra[i]);
    free(r->history);
    free(r->meta_extra);
    free(r->cols);
    free(r->col_line);
    free(r->schema_name);
    free(r->filename);
    free(r->buf);
    free(r->arena);
    free(r->off);
    free(r->flen);
    free(r->bind);
    free(r->row_checks);
    free(r);
}

/* ---- reader accessors ---- */

const char *rec_filename(const struct rec_reader *r)
{
    return r->filename;
}

int rec_is_plain(const struct rec_reader *r)
{
    return r->plain;
}

const char *rec_schema(const struct rec_reader *r)
{
    return r->schema_name;
}

int rec_ncols(const struct rec_reader *r)
{
    return r->ncols;
}

const struct rec_col *rec_col(const struct rec_reader *r, int i)
{
    return &r->cols[i];
}

int rec_find(const struct rec_reader *r, const char *name)
{
    for (int i = 0; i < r->ncols; i++)
        if (strcmp(r->cols[i].name, name) == 0)
            return i;
    return -1;
}

int rec_nhistory(const struct rec_reader *r)
{
    return r->nhist;
}

const char *rec_history(const struct rec_reader *r, int i)
{
    return r->history[i];
}

long rec_line(const struct rec_reader *r)
{
    return r->row_line;
}

int rec_bind(struct rec_reader *r, const char *name, const char *unit, enum rec_type type,
             unsigned flags, int *handle, struct err *e)
{
    *handle = -1;
    int c = rec_find(r, name);
    if (c < 0) {
        if (flags & REC_REQUIRED)
            return err_set(e, "%s:%ld: missing required column '%s'", r->filename,
                           r->plain ? r->row_line : r->lineno, name);
        return 0;
    }
    if (!r->plain && strcmp(r->cols[c].unit, unit) != 0)
        return err_set(e, "%s:%ld: column '%s' has unit '%s', expected '%s'", r->filename,
                       col_place(r, c), name, r->cols[c].unit, unit);
    if (!type_fits(r->cols[c].datatype, type))
        return err_set(e, "%s:%ld: column '%s' is %s, expected %s", r->filename, col_place(r, c),
                       name, r->cols[c].datatype,
                       type == REC_INT64 ? "an integer" : type == REC_FLOAT64 ? "a number" : "text");
    for (int b = 0; b < r->nbind; b++)
        if (r->bind[b].col == c && r->bind[b].type == type) {
            *handle = b;
            return 0;
        }
    int nan_ok = (flags & REC_NAN_OK) != 0;
    const struct schema_field *f = r->expect ? schema_field_find(r->expect, name) : NULL;
    if (f)
        nan_ok = f->nan_ok;
    r->bind = xrealloc(r->bind, (size_t)(r->nbind + 1) * sizeof *r->bind);
    int b = r->nbind++;
    r->bind[b] = (struct binding){c, type, nan_ok, 0, 0, CHECK_NONE, 0, 0, f, -1, -1};
    *handle = b;
    if (!f || type == REC_STRING)
        return 0;
    const struct schema_range *rg = f->range;
    struct binding *bd = &r->bind[b];
    if (!rg) {
        bd->check = type == REC_FLOAT64 ? CHECK_INLINE : CHECK_NONE;
        bd->lo = -DBL_MAX, bd->hi = DBL_MAX;
        return 0;
    }
    if (!rg->nset && !rg->lo.ref && !rg->hi.ref) {
        bd->check = CHECK_INLINE;
        bd->lo = rg->lo.open ? nextafter(rg->lo.v, INFINITY) : rg->lo.v;
        bd->hi = rg->hi.open ? nextafter(rg->hi.v, -INFINITY) : rg->hi.v;
        return 0;
    }
    bd->check = CHECK_ROW;
    r->row_checks = xrealloc(r->row_checks, (size_t)(r->nrow_checks + 1) * sizeof *r->row_checks);
    r->row_checks[r->nrow_checks++] = b;
    /* The fields a range refers to are read too (their own checks with them). */
    const char *refs[2] = {f->range ? f->range->lo.ref : NULL, f->range ? f->range->hi.ref : NULL};
    for (int k = 0; k < 2; k++) {
        int h = -1;
        const struct schema_field *rf = refs[k] ? schema_field_find(r->expect, refs[k]) : NULL;
        if (rf && rec_bind(r, rf->name, rf->unit, REC_FLOAT64, 0, &h, e) < 0)
            return -1;
        if (k == 0)
            r->bind[b].lo_ref = h; /* r->bind may have moved: no bd here */
        else
            r->bind[b].hi_ref = h;
    }
    return 0;
}

static int bad_field(struct rec_reader *r, int col, const char *why, struct err *e)
{
    size_t len = r->flen[col];
    return err_set(e, "%s:%ld: column %d '%s': %s: '%.*s%s'", r->filename, r->row_line, col + 1,
                   r->cols[col].name, why, (int)(len > 40 ? 40 : len), r->arena + r->off[col],
                   len > 40 ? "..." : "");
}

int rec_bind_field(struct rec_reader *r, const char *name, unsigned flags, int *handle,
                   struct err *e)
{
    *handle = -1;
    const struct schema_field *f = r->expect ? schema_field_find(r->expect, name) : NULL;
    if (!f)
        return err_set(e, "%s: column '%s' is not in schema '%s'", r->filename, name,
                       r->expect ? r->expect->name : "(none)");
    return rec_bind(r, name, r->plain ? "" : f->unit, type_of(f->datatype), flags, handle, e);
}

int rec_bind_fields(struct rec_reader *r, const char *const *names, int n, unsigned flags,
                    int *handle, struct err *e)
{
    for (int k = 0; k < n; k++)
        if (rec_bind_field(r, names[k], flags, &handle[k], e) < 0)
            return -1;
    return 0;
}

int rec_next(struct rec_reader *r, struct err *e)
{
    int st = read_record(r, e);
    if (st <= 0)
        return st;
    if (r->nfields != r->ncols)
        return err_set(e, "%s:%ld: %d fields, expected %d", r->filename, r->row_line, r->nfields,
                       r->ncols);
    r->nrows++;
    /* Each field parsed, then checked against its range when it has two
     * numeric ends; a range that refers to other fields (or a set) is checked
     * once the whole row is parsed (nrow_checks of them). */
    for (int b = 0; b < r->nbind; b++) {
        struct binding *bd = &r->bind[b];
        const char *s = r->arena + r->off[bd->col];
        size_t len = r->flen[bd->col];
        enum num_status ns;
        if (bd->type == REC_FLOAT64) {
            if ((ns = num_parse_double(s, len, &bd->d)) != NUM_OK)
                return bad_field(r, bd->col, num_status_str(ns), e);
            if (bd->d != bd->d) {
                if (!bd->nan_ok)
                    return bad_field(r, bd->col, "nan is not allowed here", e);
                continue;
            }
        } else if (bd->type == REC_INT64) {
            if ((ns = num_parse_int(s, len, &bd->i)) != NUM_OK)
                return bad_field(r, bd->col,
                                 ns == NUM_SYNTAX ? "not an integer" : num_status_str(ns), e);
            bd->d = (double)bd->i;
        }
        if (bd->check == CHECK_INLINE) {
            if (bd->d >= bd->lo && bd->d <= bd->hi)
                continue;
            char why[256];
            schema_value_why(bd->field, NAN, NAN, why, sizeof why);
            return bad_field(r, bd->col, why, e);
        }
    }
    for (int k = 0; k < r->nrow_checks; k++) {
        const struct binding *bd = &r->bind[r->row_checks[k]];
        if (bd->d != bd->d)
            continue;
        double lo = bd->lo_ref >= 0 ? r->bind[bd->lo_ref].d : NAN;
        double hi = bd->hi_ref >= 0 ? r->bind[bd->hi_ref].d : NAN;
        if (!schema_value_ok(bd->field, bd->d, lo, hi)) {
            char why[256];
            schema_value_why(bd->field, lo, hi, why, sizeof why);
            return bad_field(r, bd->col, why, e);
        }
    }
    return 1;
}

double rec_num(const struct rec_reader *r, int handle)
{
    return r->bind[handle].d;
}

long long rec_int(const struct rec_reader *r, int handle)
{
    return r->bind[handle].i;
}

const char *rec_str(const struct rec_reader *r, int handle)
{
    return r->arena + r->off[r->bind[handle].col];
}

const char *rec_text(const struct rec_reader *r, int i, size_t *len)
{
    if (len)
        *len = r->flen[i];
    return r->arena + r->off[i];
}

struct rec_row {
    int ncols;
    long line;
    char *text;
    size_t cap;
    size_t *off, *flen;
};

struct rec_row *rec_row_save(const struct rec_reader *r, struct rec_row *row)
{
    if (!row) {
        row = calloc(1, sizeof *row);
        if (!row)
            return NULL;
    }
    if (row->ncols != r->ncols) {
        size_t *off = realloc(row->off, sizeof *off * (r->ncols ? r->ncols : 1));
        size_t *flen = off ? realloc(row->flen, sizeof *flen * (r->ncols ? r->ncols : 1)) : NULL;
        if (off)
            row->off = off;
        if (!flen) {
            rec_row_free(row);
            return NULL;
        }
        row->flen = flen;
        row->ncols = r->ncols;
    }
    if (r->arena_len > row->cap) {
        char *t = realloc(row->text, r->arena_len);
        if (!t) {
            rec_row_free(row);
            return NULL;
        }
        row->text = t, row->cap = r->arena_len;
    }
    if (r->arena_len)
        memcpy(row->text, r->arena, r->arena_len);
    memcpy(row->off, r->off, sizeof *row->off * r->ncols);
    memcpy(row->flen, r->flen, sizeof *row->flen * r->ncols);
    row->line = r->row_line;
    return row;
}

long rec_row_line(const struct rec_row *row)
{
    return row->line;
}

void rec_row_free(struct rec_row *row)
{
    if (!row)
        return;
    free(row->text), free(row->off), free(row->flen);
    free(row);
}

/* ---- writing ---- */

struct wcol {
    char *name, *unit, *datatype, *description;
    int input_col; /* column of the input stream copied by rec_w_copy_input, or -1 */
};

struct rec_writer {
    FILE *fp;
    char *filename;
    char *schema_name;
    const struct schema *schema;
    enum rec_header mode;
    struct wcol *cols;
    int ncols;
    char **hist;
    int nhist;
    char **extra;
    int nextra;
    int begun;
    int head_done;   /* the header is written (with the first row, or at the end) */
    int failed;      /* a write failed: the stream is not whole, so it gets no trailer */
    long long nrows; /* rows written */
    /* current row */
    char *arena;
    size_t len, cap;
    size_t *off, *flen;
    unsigned char *set;
};

struct rec_writer *rec_writer_new(FILE *fp, const char *filename, const char *schema,
                                  enum rec_header mode)
{
    struct rec_writer *w = xrealloc(NULL, sizeof *w);
    memset(w, 0, sizeof *w);
    w->fp = fp;
    w->filename = xstrdup(filename ? filename : "<stdout>");
    w->schema_name = xstrdup(schema ? schema : "");
    w->schema = schema ? schema_find(schema) : NULL;
    w->mode = mode;
    return w;
}

int rec_w_find(const struct rec_writer *w, const char *name)
{
    for (int i = 0; i < w->ncols; i++)
        if (strcmp(w->cols[i].name, name) == 0)
            return i;
    return -1;
}

static int add_wcol(struct rec_writer *w, const char *name, const char *unit, const char *datatype,
                    const char *description, int input_col)
{
    int i = rec_w_find(w, name);
    if (i >= 0)
        return i;
    w->cols = xrealloc(w->cols, (size_t)(w->ncols + 1) * sizeof *w->cols);
    w->cols[w->ncols] = (struct wcol){xstrdup(name), xstrdup(unit ? unit : ""),
                                      xstrdup(datatype), xstrdup(description ? description : ""),
                                      input_col};
    return w->ncols++;
}

int rec_w_col(struct rec_writer *w, const char *name, const char *unit, const char *datatype,
              const char *description)
{
    return add_wcol(w, name, unit, datatype, description, -1);
}

int rec_w_schema_col(struct rec_writer *w, const char *name, struct err *e)
{
    const struct schema_field *f = w->schema ? schema_field_find(w->schema, name) : NULL;
    if (!f)
        return err_set(e, "schema '%s' has no column '%s'", w->schema_name, name);
    return add_wcol(w, f->name, f->unit, f->datatype, f->description, -1);
}

void rec_w_input_cols(struct rec_writer *w, const struct rec_reader *r)
{
    for (int i = 0; i < r->ncols; i++) {
        const struct rec_col *c = &r->cols[i];
        if (rec_w_find(w, c->name) >= 0)
            continue;
        const char *dt = c->datatype;
        const char *unit = c->unit, *desc = c->description;
        const struct schema_field *f = w->schema ? schema_field_find(w->schema, c->name) : NULL;
        if (!*dt) /* plain input: take what the schema says, or call it text */
            dt = f ? f->datatype : "string";
        if (r->plain && f) {
            unit = f->unit;
            desc = f->description;
        }
        add_wcol(w, c->name, unit, dt, desc, i);
    }
}

void rec_w_history(struct rec_writer *w, const struct rec_reader *from, const char *line)
{
    if (from) {
        for (int i = 0; i < from->nhist; i++)
            push_str(&w->hist, &w->nhist, xstrdup(from->history[i]));
        for (int i = 0; i < from->nextra; i++)
            push_str(&w->extra, &w->nextra, xstrdup(from->meta_extra[i]));
    }
    if (line)
        push_str(&w->hist, &w->nhist, xstrdup(line));
}

/* YAML plain scalars cannot hold these; quote such text with single quotes. */
static int yaml_needs_quotes(const char *s)
{
    if (!*s || *s == ' ' || s[strlen(s) - 1] == ' ')
        return 1;
    if (strchr("!&*-?|>%@`'\"[]{},#:", *s))
        return 1;
    for (const char *p = s; *p; p++)
        if (*p == ',' || *p == '{' || *p == '}' || *p == '[' || *p == ']' || *p == '\'' ||
            *p == '"' || (*p == ':' && (p[1] == ' ' || !p[1])) || (*p == '#' && p > s && p[-1] == ' ') ||
            (unsigned char)*p < 0x20)
            return 1;
    return 0;
}

static void put_yaml(FILE *fp, const char *s, int force_quotes)
{
    if (!force_quotes && !yaml_needs_quotes(s)) {
        fputs(s, fp);
        return;
    }
    fputc('\'', fp);
    for (const char *p = s; *p; p++) {
        if (*p == '\'')
            fputc('\'', fp);
        fputc(*p, fp);
    }
    fputc('\'', fp);
}

static int csv_needs_quotes(const char *s, size_t len)
{
    if (len == 0 || s[0] == ' ' || s[len - 1] == ' ' || s[0] == '#')
        return 1;
    for (size_t i = 0; i < len; i++)
        if (s[i] == ',' || s[i] == '"' || s[i] == '\n' || s[i] == '\r')
            return 1;
    return 0;
}

/* The writer is one thread's: the unlocked stdio calls save a lock a call. */
static void put_csv(FILE *fp, const char *s, size_t len)
{
    if (!csv_needs_quotes(s, len)) {
        fwrite_unlocked(s, 1, len, fp);
        return;
    }
    fputc_unlocked('"', fp);
    for (size_t i = 0; i < len; i++) {
        if (s[i] == '"')
            fputc_unlocked('"', fp);
        fputc_unlocked(s[i], fp);
    }
    fputc_unlocked('"', fp);
}

/* The header, written with the first row or at the end of a stream without
 * rows, so that a stage that fails before its first row leaves its output
 * empty (a header alone would read as a stream in the making). */
static void write_header(struct rec_writer *w)
{
    FILE *fp = w->fp;
    if (w->mode == REC_HEADER_FULL) {
        fputs("# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n", fp);
        for (int i = 0; i < w->ncols; i++) {
            struct wcol *c = &w->cols[i];
            fputs("# - {name: ", fp);
            put_yaml(fp, c->name, 0);
            if (*c->unit) {
                fputs(", unit: ", fp);
                put_yaml(fp, c->unit, 0);
            }
            fprintf(fp, ", datatype: %s", c->datatype);
            if (*c->description) {
                fputs(", description: ", fp);
                put_yaml(fp, c->description, 0);
            }
            fputs("}\n", fp);
        }
        fputs("# meta:\n", fp);
        if (*w->schema_name) {
            fputs("#   schema: ", fp);
            put_yaml(fp, w->schema_name, 0);
            fputc('\n', fp);
        }
        fputs("#   trailer: true\n", fp);
        if (w->nhist) {
            fputs("#   history:\n", fp);
            for (int i = 0; i < w->nhist; i++) {
                fputs("#   - ", fp);
                put_yaml(fp, w->hist[i], 1);
                fputc('\n', fp);
            }
        }
        for (int i = 0; i < w->nextra; i++)
            fprintf(fp, "# %s\n", w->extra[i]);
    }
    if (w->mode != REC_HEADER_NONE) {
        for (int i = 0; i < w->ncols; i++) {
            if (i)
                fputc(',', fp);
            put_csv(fp, w->cols[i].name, strlen(w->cols[i].name));
        }
        fputc('\n', fp);
    }
    w->head_done = 1;
}

int rec_w_begin(struct rec_writer *w, struct err *e)
{
    if (w->schema) {
        for (int i = 0; i < w->schema->nfields; i++) {
            const struct schema_field *f = &w->schema->fields[i];
            int c = rec_w_find(w, f->name);
            if (c < 0) {
                if (f->required)
                    return err_set(e, "%s: the %s stream lacks its required column '%s'",
                                   w->filename, w->schema->name, f->name);
                continue;
            }
            if (strcmp(w->cols[c].unit, f->unit) != 0)
                return err_set(e, "%s: column '%s' has unit '%s', %s wants '%s'", w->filename,
                               f->name, w->cols[c].unit, w->schema->name, f->unit);
            if (!type_fits(w->cols[c].datatype, type_of(f->datatype)))
                return err_set(e, "%s: column '%s' is %s, %s wants %s", w->filename, f->name,
                               w->cols[c].datatype, w->schema->name, f->datatype);
        }
    }
    w->off = xrealloc(NULL, (size_t)(w->ncols ? w->ncols : 1) * sizeof *w->off);
    w->flen = xrealloc(NULL, (size_t)(w->ncols ? w->ncols : 1) * sizeof *w->flen);
    w->set = xrealloc(NULL, (size_t)(w->ncols ? w->ncols : 1));
    memset(w->set, 0, (size_t)w->ncols);
    w->begun = 1;
    return 0;
}

void rec_w_text(struct rec_writer *w, int col, const char *s, size_t len)
{
    if (w->len + len + 1 > w->cap) {
        while (w->len + len + 1 > w->cap)
            w->cap = w->cap ? 2 * w->cap : 4096;
        w->arena = xrealloc(w->arena, w->cap);
    }
    memcpy(w->arena + w->len, s, len);
    w->off[col] = w->len;
    w->flen[col] = len;
    w->len += len;
    w->set[col] = 1;
}

void rec_w_num(struct rec_writer *w, int col, double v)
{
    char buf[NUM_BUFSIZE];
    int n = num_format_double(v, buf);
    rec_w_text(w, col, buf, (size_t)n);
}

void rec_w_int(struct rec_writer *w, int col, long long v)
{
    char buf[32];
    int n = snprintf(buf, sizeof buf, "%lld", v);
    rec_w_text(w, col, buf, (size_t)n);
}

void rec_w_str(struct rec_writer *w, int col, const char *s)
{
    rec_w_text(w, col, s, strlen(s));
}

void rec_w_copy_input(struct rec_writer *w, const struct rec_reader *r)
{
    for (int i = 0; i < w->ncols; i++)
        if (w->cols[i].input_col >= 0)
            rec_w_text(w, i, r->arena + r->off[w->cols[i].input_col],
                       r->flen[w->cols[i].input_col]);
}

void rec_w_copy_row(struct rec_writer *w, const struct rec_row *row)
{
    for (int i = 0; i < w->ncols; i++)
        if (w->cols[i].input_col >= 0 && w->cols[i].input_col < row->ncols)
            rec_w_text(w, i, row->text + row->off[w->cols[i].input_col],
                       row->flen[w->cols[i].input_col]);
}

int rec_w_row(struct rec_writer *w, struct err *e)
{
    FILE *fp = w->fp;
    if (!w->head_done)
        write_header(w);
    for (int i = 0; i < w->ncols; i++) {
        if (!w->set[i]) {
            w->failed = 1;
            return err_set(e, "%s: column '%s' was not set in this row", w->filename,
                           w->cols[i].name);
        }
        if (i)
            putc_unlocked(',', fp);
        put_csv(fp, w->arena + w->off[i], w->flen[i]);
        w->set[i] = 0;
    }
    putc_unlocked('\n', fp);
    w->len = 0;
    w->nrows++;
    if (ferror(fp)) {
        w->failed = 1;
        return err_set(e, "%s: write error: %s", w->filename, strerror(errno));
    }
    return 0;
}

int rec_w_end(struct rec_writer *w, struct err *e)
{
    int st = 0;
    /* The trailer says the stream is whole: only a full header declares it,
     * and a writer whose header or a row failed leaves it out. */
    if (w->begun && !w->failed && !w->head_done)
        write_header(w);
    if (w->begun && !w->failed && w->mode == REC_HEADER_FULL)
        fprintf(w->fp, "# end: %lld rows\n", w->nrows);
    if (fflush(w->fp) != 0 || ferror(w->fp))
        st = err_set(e, "%s: write error: %s", w->filename, strerror(errno));
    for (int i = 0; i < w->ncols; i++) {
        free(w->cols[i].name);
        free(w->cols[i].unit);
        free(w->cols[i].datatype);
        free(w->cols[i].description);
    }
    for (int i = 0; i < w->nhist; i++)
        free(w->hist[i]);
    for (int i = 0; i < w->nextra; i++)
        free(w->extra[i]);
    free(w->hist);
    free(w->extra);
    free(w->cols);
    free(w->filename);
    free(w->schema_name);
    free(w->arena);
    free(w->off);
    free(w->flen);
    free(w->set);
    free(w);
    return st;
}
