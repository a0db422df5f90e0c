/* rec: opening and closing a reader, its accessors, binding columns, and a
 * saved row.  The row reader is rec_read.c, the header parser rec_header.c,
 * the writer rec_write.c; rec_int.h is what they share. */
#include "rec_int.h"

#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <unistd.h>

/* ---- types and places ---- */

int rec_type_fits(const char *declared, enum rec_type want)
{
    if (!*declared) return 1; /* plain CSV: checked field by field */
    int is_float = strncmp(declared, "float", 5) == 0;
    int is_int = strncmp(declared, "int", 3) == 0 || strncmp(declared, "uint", 4) == 0;
    switch (want) {
    case REC_FLOAT64: return is_float || is_int;
    case REC_INT64: return is_int;
    case REC_STRING: return 1;
    }
    return 0;
}

enum rec_type rec_type_of(const char *datatype)
{
    if (strcmp(datatype, "int64") == 0) return REC_INT64;
    if (strcmp(datatype, "string") == 0) return REC_STRING;
    return REC_FLOAT64;
}

long rec_col_place(const struct rec_reader *r, int i)
{
    return r->plain ? r->row_line : r->col_line[i];
}

/* ---- opening ---- */

static ssize_t read_fd(void *ctx, char *buf, size_t n)
{
    int fd = *(int *)ctx;
    for (;;) {
        ssize_t k = read(fd, buf, n);
        if (k < 0 && errno == EINTR) continue;
        return k;
    }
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
    if (rec_read_header(r, flags, e) < 0) {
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
    if (strcmp(path, "-") == 0) return rec_open_fd(0, "-", schema, flags, e);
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
    if (!r) return;
    if (r->own_fd) close(r->fd);
    csv_free(&r->csv);
    for (int i = 0; i < r->ncols; i++) {
        free(r->cols[i].name);
        free(r->cols[i].unit);
        free(r->cols[i].datatype);
        free(r->cols[i].description);
    }
    free_strs(r->history, r->nhist);
    free_strs(r->meta_extra, r->nextra);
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
        if (strcmp(r->cols[i].name, name) == 0) return i;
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
                       rec_col_place(r, c), name, r->cols[c].unit, unit);
    if (!rec_type_fits(r->cols[c].datatype, type))
        return err_set(e, "%s:%ld: column '%s' is %s, expected %s", r->filename,
                       rec_col_place(r, c), name, r->cols[c].datatype,
                       type == REC_INT64     ? "an integer"
                       : type == REC_FLOAT64 ? "a number"
                                             : "text");
    for (int b = 0; b < r->nbind; b++)
        if (r->bind[b].col == c && r->bind[b].type == type) {
            *handle = b;
            return 0;
        }
    int nan_ok = (flags & REC_NAN_OK) != 0;
    const struct schema_field *f = r->expect ? schema_field_find(r->expect, name) : NULL;
    if (f) nan_ok = f->nan_ok;
    r->bind = xrealloc(r->bind, (size_t)(r->nbind + 1) * sizeof *r->bind);
    int b = r->nbind++;
    r->bind[b] = (struct binding){c, type, nan_ok, 0, 0, CHECK_NONE, 0, 0, f, -1, -1};
    *handle = b;
    if (!f || type == REC_STRING) return 0;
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
        if (rf && rec_bind(r, rf->name, rf->unit, REC_FLOAT64, 0, &h, e) < 0) return -1;
        if (k == 0)
            r->bind[b].lo_ref = h; /* r->bind may have moved: no bd here */
        else
            r->bind[b].hi_ref = h;
    }
    return 0;
}

/* Binds name with its unit and type in schema s (NULL: none). */
static int bind_from(struct rec_reader *r, const struct schema *s, const char *name, unsigned flags,
                     int *handle, struct err *e)
{
    *handle = -1;
    const struct schema_field *f = s ? schema_field_find(s, name) : NULL;
    if (!f)
        return err_set(e, "%s: column '%s' is not in schema '%s'", r->filename, name,
                       s ? s->name : "(none)");
    return rec_bind(r, name, r->plain ? "" : f->unit, rec_type_of(f->datatype), flags, handle, e);
}

int rec_bind_field(struct rec_reader *r, const char *name, unsigned flags, int *handle,
                   struct err *e)
{
    return bind_from(r, r->expect, name, flags, handle, e);
}

int rec_bind_as(struct rec_reader *r, const char *schema, const char *const *names, int n,
                unsigned flags, int *handle, struct err *e)
{
    const struct schema *s = schema_find(schema);
    for (int k = 0; k < n; k++)
        if (bind_from(r, s, names[k], flags, &handle[k], e) < 0) return -1;
    return 0;
}

int rec_bind_fields(struct rec_reader *r, const char *const *names, int n, unsigned flags,
                    int *handle, struct err *e)
{
    for (int k = 0; k < n; k++)
        if (rec_bind_field(r, names[k], flags, &handle[k], e) < 0) return -1;
    return 0;
}

/* ---- a saved row ---- */

struct rec_row *rec_row_save(const struct rec_reader *r, struct rec_row *row)
{
    if (!row) {
        row = calloc(1, sizeof *row);
        if (!row) return NULL;
    }
    if (row->ncols != r->ncols) {
        size_t *off = realloc(row->off, sizeof *off * (r->ncols ? r->ncols : 1));
        size_t *flen = off ? realloc(row->flen, sizeof *flen * (r->ncols ? r->ncols : 1)) : NULL;
        if (off) row->off = off;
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
    if (r->arena_len) memcpy(row->text, r->arena, r->arena_len);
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
    if (!row) return;
    free(row->text), free(row->off), free(row->flen);
    free(row);
}
