/* rec_int: what the files of lib/rec share and no one else sees: the reader's
 * and a saved row's layout, and the pieces that the row reader (rec_read.c),
 * the header parser (rec_header.c), the opening and binding (rec.c) and the
 * writer (rec_write.c) call across files.  Private to lib/rec*.c. */
#ifndef VTOL_REC_INT_H
#define VTOL_REC_INT_H

#include "rec.h"
#include "schema.h"

#include <csv.h>
#include <stdlib.h>
#include <string.h>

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
    int trailer;     /* meta.trailer: true, the stream must end with "# end: N rows" */
    int end_seen;    /* that line has been read */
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

struct rec_row {
    int ncols;
    long line;
    char *text;
    size_t cap;
    size_t *off, *flen;
};

/* ---- small helpers ---- */

#define xrealloc err_xrealloc

static inline char *xstrndup(const char *s, size_t n)
{
    char *d = xrealloc(NULL, n + 1);
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

static inline char *xstrdup(const char *s)
{
    return xstrndup(s, strlen(s));
}

static inline void push_str(char ***v, int *n, char *s)
{
    *v = xrealloc(*v, (size_t)(*n + 1) * sizeof **v);
    (*v)[(*n)++] = s;
}

/* Frees the n strings of v, and v. */
static inline void free_strs(char **v, int n)
{
    for (int i = 0; i < n; i++)
        free(v[i]);
    free(v);
}

/* ---- rec_read.c: lines and libcsv ---- */

/* The next line of input (its newline replaced by a NUL; the buffer keeps
 * room for one more byte), or NULL at the end of input, or on a read error
 * or a NUL byte with e set and r->eof < 0. */
char *rec_next_line(struct rec_reader *r, size_t *len, struct err *e);

/* Puts the newline back at the end of a line (a last line without one gets
 * one) so that the line goes to libcsv in one call. */
static inline size_t rec_with_newline(char *line, size_t len)
{
    line[len] = '\n';
    return len + 1;
}

/* libcsv's callbacks: a field into the row's arena, the end of a record. */
void rec_on_field(void *s, size_t len, void *data);
void rec_on_record(int c, void *data);
/* What libcsv's last error means, for a message. */
const char *rec_csv_reason(struct rec_reader *r);

/* ---- rec_header.c ---- */

/* Reads the header (ECSV, or a plain CSV's names row) up to the first
 * record, checks it against r->expect and binds every schema column. */
int rec_read_header(struct rec_reader *r, unsigned flags, struct err *e);

/* ---- rec.c: types and places ---- */

/* Whether a column declared with ECSV datatype `declared` ("" for plain CSV)
 * can be read as `want`; the rec_type of a schema datatype. */
int rec_type_fits(const char *declared, enum rec_type want);
enum rec_type rec_type_of(const char *datatype);
/* The line a message about column i names: its header line, or for plain
 * CSV the names row. */
long rec_col_place(const struct rec_reader *r, int i);

#endif
