/* rec_write: the writer of lib/rec: columns declared, the header written with
 * the first row (or at the end), rows of exact text, the end line. */
#include "rec_int.h"

#include "num.h"

#include <errno.h>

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
        if (strcmp(w->cols[i].name, name) == 0) return i;
    return -1;
}

static int add_wcol(struct rec_writer *w, const char *name, const char *unit, const char *datatype,
                    const char *description, int input_col)
{
    int i = rec_w_find(w, name);
    if (i >= 0) return i;
    w->cols = xrealloc(w->cols, (size_t)(w->ncols + 1) * sizeof *w->cols);
    w->cols[w->ncols] = (struct wcol){xstrdup(name), xstrdup(unit ? unit : ""), xstrdup(datatype),
                                      xstrdup(description ? description : ""), input_col};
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
    if (!f) return err_set(e, "schema '%s' has no column '%s'", w->schema_name, name);
    return add_wcol(w, f->name, f->unit, f->datatype, f->description, -1);
}

void rec_w_input_cols(struct rec_writer *w, const struct rec_reader *r)
{
    for (int i = 0; i < r->ncols; i++) {
        const struct rec_col *c = &r->cols[i];
        if (rec_w_find(w, c->name) >= 0) continue;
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
    if (line) push_str(&w->hist, &w->nhist, xstrdup(line));
}

/* YAML plain scalars cannot hold these; quote such text with single quotes. */
static int yaml_needs_quotes(const char *s)
{
    if (!*s || *s == ' ' || s[strlen(s) - 1] == ' ') return 1;
    if (strchr("!&*-?|>%@`'\"[]{},#:", *s)) return 1;
    for (const char *p = s; *p; p++)
        if (*p == ',' || *p == '{' || *p == '}' || *p == '[' || *p == ']' || *p == '\'' ||
            *p == '"' || (*p == ':' && (p[1] == ' ' || !p[1])) ||
            (*p == '#' && p > s && p[-1] == ' ') || (unsigned char)*p < 0x20)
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
        if (*p == '\'') fputc('\'', fp);
        fputc(*p, fp);
    }
    fputc('\'', fp);
}

static int csv_needs_quotes(const char *s, size_t len)
{
    if (len == 0 || s[0] == ' ' || s[len - 1] == ' ' || s[0] == '#') return 1;
    for (size_t i = 0; i < len; i++)
        if (s[i] == ',' || s[i] == '"' || s[i] == '\n' || s[i] == '\r') return 1;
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
        if (s[i] == '"') fputc_unlocked('"', fp);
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
            if (i) fputc(',', fp);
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
            if (!rec_type_fits(w->cols[c].datatype, rec_type_of(f->datatype)))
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
    if (!w->head_done) write_header(w);
    for (int i = 0; i < w->ncols; i++) {
        if (!w->set[i]) {
            w->failed = 1;
            return err_set(e, "%s: column '%s' was not set in this row", w->filename,
                           w->cols[i].name);
        }
        if (i) putc_unlocked(',', fp);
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
    if (w->begun && !w->failed && !w->head_done) write_header(w);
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
    free_strs(w->hist, w->nhist);
    free_strs(w->extra, w->nextra);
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
