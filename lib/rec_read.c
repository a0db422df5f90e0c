/* rec_read: the row reader of lib/rec: input lines, libcsv, the end line of
 * a stream, and each row's fields parsed and checked against the schema. */
#include "rec_int.h"

#include "num.h"

#include <errno.h>
#include <math.h>

/* ---- input lines ---- */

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
            if (r->beg == r->end) return NULL;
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
        if (k == 0) r->eof = 1;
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
        err_set(e, "%s:%ld: character %ld is a NUL byte (a stream is text)", r->filename, r->lineno,
                (long)(nul - line) + 1);
        r->eof = -1;
        return NULL;
    }
    return line;
}

/* next_line for the header parser; the row reader calls next_line itself,
 * inlined in its loop. */
char *rec_next_line(struct rec_reader *r, size_t *len, struct err *e)
{
    return next_line(r, len, e);
}

/* ---- libcsv callbacks ---- */

void rec_on_field(void *s, size_t len, void *data)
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

void rec_on_record(int c, void *data)
{
    (void)c;
    struct rec_reader *r = data;
    r->row_done = 1;
}

const char *rec_csv_reason(struct rec_reader *r)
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
    return err_set(e,
                   "%s:%ld: the stream ends without its '# end: N rows' line: the stage that "
                   "wrote it did not finish",
                   r->filename, r->lineno);
}

/* Checks a '#' line of a stream that declares its trailer: the end line
 * (once, with the number of rows read) or a comment. */
static int end_line(struct rec_reader *r, const char *line, size_t n, struct err *e)
{
    size_t k = sizeof end_prefix - 1;
    if (n < k || memcmp(line, end_prefix, k) != 0) return 0;
    if (r->end_seen)
        return err_set(e, "%s:%ld: a second '# end: N rows' line", r->filename, r->lineno);
    long long count = 0;
    size_t i = k, digits = 0;
    if (i < n && line[i] == ' ') i++;
    for (; i < n && line[i] >= '0' && line[i] <= '9' && digits < 18; i++, digits++)
        count = 10 * count + (line[i] - '0');
    if (digits == 0 || n - i != 5 || memcmp(line + i, " rows", 5) != 0)
        return err_set(e, "%s:%ld: garbled end line '%.*s' (expected '# end: N rows')", r->filename,
                       r->lineno, (int)(n > 60 ? 60 : n), line);
    if (count != r->nrows)
        return err_set(e,
                       "%s:%ld: the stream's end line says %lld rows but has %lld: rows were "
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
            if (r->eof < 0) return -1;
            if (!r->pending) return r->trailer && !r->end_seen ? err_missing_end(r, e) : 0;
            if (csv_fini(&r->csv, rec_on_field, rec_on_record, r) != 0 || !r->row_done)
                return err_set(e,
                               "%s:%ld: field %d%s%s%s: unterminated quoted field (the "
                               "record starts here)",
                               r->filename, r->row_line, r->nfields + 1,
                               r->nfields < r->ncols ? " '" : "",
                               r->nfields < r->ncols ? r->cols[r->nfields].name : "",
                               r->nfields < r->ncols ? "'" : "");
            break;
        }
        if (!r->pending) {
            size_t n = len;
            if (n > 0 && line[n - 1] == '\r') n--;
            if (n == 0) continue;
            if (line[0] == '#') {
                if (r->trailer && end_line(r, line, n, e) < 0) return -1;
                continue;
            }
            if (r->end_seen)
                return err_set(e, "%s:%ld: a row after the stream's '# end: N rows' line",
                               r->filename, r->lineno);
            r->row_line = r->lineno;
        }
        r->pending = 1;
        size_t n = rec_with_newline(line, len);
        if (csv_parse(&r->csv, line, n, rec_on_field, rec_on_record, r) != n)
            return err_set(e, "%s:%ld: field %d%s%s%s: %s", r->filename, r->lineno, r->nfields + 1,
                           r->nfields < r->ncols ? " '" : "",
                           r->nfields < r->ncols ? r->cols[r->nfields].name : "",
                           r->nfields < r->ncols ? "'" : "", rec_csv_reason(r));
        if (r->row_done) break;
    }
    r->row_done = 0;
    r->pending = 0;
    return 1;
}

/* ---- the row's fields ---- */

static int bad_field(struct rec_reader *r, int col, const char *why, struct err *e)
{
    size_t len = r->flen[col];
    return err_set(e, "%s:%ld: column %d '%s': %s: '%.*s%s'", r->filename, r->row_line, col + 1,
                   r->cols[col].name, why, (int)(len > 40 ? 40 : len), r->arena + r->off[col],
                   len > 40 ? "..." : "");
}

int rec_next(struct rec_reader *r, struct err *e)
{
    int st = read_record(r, e);
    if (st <= 0) return st;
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
                if (!bd->nan_ok) return bad_field(r, bd->col, "nan is not allowed here", e);
                continue;
            }
        } else if (bd->type == REC_INT64) {
            if ((ns = num_parse_int(s, len, &bd->i)) != NUM_OK)
                return bad_field(r, bd->col,
                                 ns == NUM_SYNTAX ? "not an integer" : num_status_str(ns), e);
            bd->d = (double)bd->i;
        }
        if (bd->check == CHECK_INLINE) {
            if (bd->d >= bd->lo && bd->d <= bd->hi) continue;
            char why[256];
            schema_value_why(bd->field, NAN, NAN, why, sizeof why);
            return bad_field(r, bd->col, why, e);
        }
    }
    for (int k = 0; k < r->nrow_checks; k++) {
        const struct binding *bd = &r->bind[r->row_checks[k]];
        if (bd->d != bd->d) continue;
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
    if (len) *len = r->flen[i];
    return r->arena + r->off[i];
}
