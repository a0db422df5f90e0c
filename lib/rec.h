/* rec: the record streams of the toolchain (an ECSV 1.0 subset), on libcsv.
 *
 * A stream is "# " header lines (ECSV: delimiter, datatype list, meta with
 * schema and history), one row of column names, then one record a line.
 * Plain CSV with a header row (and optional leading # comment lines) is read
 * too, for hand-made tables.  See vtolnoise-records(5).
 *
 * Reading: open, bind the columns the program needs by name with their unit
 * and type, then call rec_next() row by row; bound fields are parsed and
 * checked on every row, so a bad record stops the stage with its file, line
 * and column.  Only the current row is held in memory.
 *
 * Writing: declare the columns (from the schema, from the input stream, or
 * custom), begin, set fields, write rows, end.  Input fields copied to the
 * output keep their exact text. */
#ifndef VTOL_REC_H
#define VTOL_REC_H

#include "err.h"

#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

enum rec_header { REC_HEADER_FULL, REC_HEADER_NAMES, REC_HEADER_NONE };
enum rec_type { REC_FLOAT64, REC_INT64, REC_STRING };

/* rec_open flags */
enum {
    REC_ECSV_ONLY = 1 << 0,      /* refuse plain CSV input */
    REC_CHECK_DECLARED = 1 << 1, /* schema NULL: check against the stream's own meta.schema */
};

/* rec_bind flags */
enum {
    REC_REQUIRED = 1 << 0, /* a missing column is an error */
    REC_NAN_OK = 1 << 1,   /* nan is accepted in a float column outside the schema */
};

struct rec_col {
    char *name;
    char *unit;     /* "" if none or not declared */
    char *datatype; /* as declared ("float64", ...), "" in plain CSV */
    char *description;
};

typedef ssize_t (*rec_readfn)(void *ctx, char *buf, size_t n);

struct rec_reader;

/* Opens a stream for reading.  schema: the schema the stream must have (e.g.
 * "loads/1"), or NULL for any.  filename is used in messages ("-" is shown as
 * "<stdin>").  Reads and checks the header; returns NULL with e set on error. */
struct rec_reader *rec_open_fd(int fd, const char *filename, const char *schema, unsigned flags,
                               struct err *e);
struct rec_reader *rec_open_path(const char *path, const char *schema, unsigned flags,
                                 struct err *e);
struct rec_reader *rec_open_fn(rec_readfn fn, void *ctx, const char *filename, const char *schema,
                               unsigned flags, struct err *e);
void rec_close(struct rec_reader *r);

const char *rec_filename(const struct rec_reader *r);
int rec_is_plain(const struct rec_reader *r);       /* no ECSV header */
const char *rec_schema(const struct rec_reader *r); /* meta.schema, "" if none */
int rec_ncols(const struct rec_reader *r);
const struct rec_col *rec_col(const struct rec_reader *r, int i);
int rec_find(const struct rec_reader *r, const char *name); /* index or -1 */
int rec_nhistory(const struct rec_reader *r);
const char *rec_history(const struct rec_reader *r, int i);

/* Binds column `name`: *handle is its handle for rec_num/rec_int/rec_str, or
 * -1 if the column is absent and not REC_REQUIRED.  The declared unit must be
 * `unit` ("" for none) and the declared datatype must fit `type`.  Returns 0,
 * or -1 with e set. */
int rec_bind(struct rec_reader *r, const char *name, const char *unit, enum rec_type type,
             unsigned flags, int *handle, struct err *e);

/* Binds column `name` of the schema the reader was opened with (or that the
 * stream declared, with REC_CHECK_DECLARED), its unit and type looked up in
 * that schema, so that a program names its columns and nothing else; flags
 * and *handle as for rec_bind.  A name the schema does not have is an error
 * of the program, reported in e. */
int rec_bind_field(struct rec_reader *r, const char *name, unsigned flags, int *handle,
                   struct err *e);
/* rec_bind_field for each of names[0..n-1] into handle[0..n-1]. */
int rec_bind_fields(struct rec_reader *r, const char *const *names, int n, unsigned flags,
                    int *handle, struct err *e);

/* rec_bind_fields with the units and types of schema `schema`, whatever the
 * stream declares: for a program that reads an input as that schema (a plain
 * CSV declares none; a track may come as a sphere/1 stream). */
int rec_bind_as(struct rec_reader *r, const char *schema, const char *const *names, int n,
                unsigned flags, int *handle, struct err *e);

/* Reads the next row: 1, 0 at the end of the stream, -1 with e set. */
int rec_next(struct rec_reader *r, struct err *e);
long rec_line(const struct rec_reader *r); /* line number of the current row */

double rec_num(const struct rec_reader *r, int handle);
long long rec_int(const struct rec_reader *r, int handle);
const char *rec_str(const struct rec_reader *r, int handle);
/* The text of column i of the current row (NUL-terminated; len may be NULL). */
const char *rec_text(const struct rec_reader *r, int i, size_t *len);

/* A copy of the current row's fields, so that a program can read ahead
 * (a batch of rows solved in parallel) and still copy each row's input
 * columns to its output (rec_w_copy_row).  Reuses row if not NULL; returns
 * NULL when out of memory (row is then freed). */
struct rec_row;
struct rec_row *rec_row_save(const struct rec_reader *r, struct rec_row *row);
long rec_row_line(const struct rec_row *row); /* the line the row was read from */
void rec_row_free(struct rec_row *row);

/* Writing */
struct rec_writer;

struct rec_writer *rec_writer_new(FILE *fp, const char *filename, const char *schema,
                                  enum rec_header mode);
/* Adds a column declared in the writer's schema; returns its index, or -1 if
 * the schema has no such column (a program error: e says so). */
int rec_w_schema_col(struct rec_writer *w, const char *name, struct err *e);
/* Adds a column of the program's own. */
int rec_w_col(struct rec_writer *w, const char *name, const char *unit, const char *datatype,
              const char *description);
/* Adds every column of r that the writer does not have yet, in r's order,
 * and remembers them for rec_w_copy_input(). */
void rec_w_input_cols(struct rec_writer *w, const struct rec_reader *r);
int rec_w_find(const struct rec_writer *w, const char *name);
void rec_w_history(struct rec_writer *w, const struct rec_reader *from, const char *line);
/* Checks the columns against the schema.  The header is written with the
 * first row, or by rec_w_end if there is none: a stage that dies before its
 * first row leaves nothing on its output. */
int rec_w_begin(struct rec_writer *w, struct err *e);

void rec_w_num(struct rec_writer *w, int col, double v);
void rec_w_int(struct rec_writer *w, int col, long long v);
void rec_w_str(struct rec_writer *w, int col, const char *s);
void rec_w_text(struct rec_writer *w, int col, const char *s, size_t len);
void rec_w_copy_input(struct rec_writer *w, const struct rec_reader *r);
/* rec_w_copy_input from a saved row of the same reader. */
void rec_w_copy_row(struct rec_writer *w, const struct rec_row *row);
/* Writes the row (every column must have been set) and clears it. */
int rec_w_row(struct rec_writer *w, struct err *e);
/* Writes the header if no row did, and the trailer, unless a write failed;
 * flushes, reports write errors and frees the writer (it does not close fp). */
int rec_w_end(struct rec_writer *w, struct err *e);

#endif
