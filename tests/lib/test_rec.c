/* Unit tests of lib/rec through its C interface: chunked input, binding by
 * name, the forms of CSV and ECSV it must read, the writer, and flat memory. */
#include "check.h"
#include "memsrc.h"
#include "rec.h"

#include <malloc.h>
#include <stdlib.h>
#include <string.h>

static struct rec_reader *open_str(struct src *src, const char *s, size_t chunk, const char *schema,
                                   struct err *e)
{
    *src = (struct src){s, strlen(s), 0, chunk};
    return rec_open_fn(read_src, src, "test", schema, 0, e);
}

static const char *ground =
    "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
    "# - {name: wp, datatype: int64}\n# - {name: t_s, unit: s, datatype: float64}\n"
    "# - {name: m, datatype: int64}\n# - {name: f_Hz, unit: Hz, datatype: float64}\n"
    "# - {name: rx_m, unit: m, datatype: float64}\n# - {name: ry_m, unit: m, datatype: float64}\n"
    "# - {name: rz_m, unit: m, datatype: float64}\n# - {name: surface, datatype: string}\n"
    "# - {name: spl_dB, unit: dB, datatype: float64}\n"
    "# meta:\n#   schema: ground/1\n#   history:\n#   - 'a: b'\n#   - 'it''s'\n"
    "wp,t_s,m,f_Hz,rx_m,ry_m,rz_m,surface,spl_dB\n"
    "0,2.5,1,34.1,-100,0,0,ground,61.25\n"
    "0,2.5,1,34.1,-95,0,0,\"roof, high\",-inf\n"
    "1,3,2,68.2,1e2,5.5,130,roof,58.5\n";

/* Reads the ground stream and sums a checksum of what it bound. */
static double read_all(struct rec_reader *r, int *rows, struct err *e)
{
    int hx, hm, hs, hsurf;
    double sum = 0;
    *rows = 0;
    if (rec_bind(r, "rx_m", "m", REC_FLOAT64, REC_REQUIRED, &hx, e) < 0 ||
        rec_bind(r, "m", "", REC_INT64, REC_REQUIRED, &hm, e) < 0 ||
        rec_bind(r, "spl_dB", "dB", REC_FLOAT64, REC_REQUIRED, &hs, e) < 0 ||
        rec_bind(r, "surface", "", REC_STRING, REC_REQUIRED, &hsurf, e) < 0)
        return NAN;
    int st;
    while ((st = rec_next(r, e)) > 0) {
        double s = rec_num(r, hs);
        sum += rec_num(r, hx) + (double)rec_int(r, hm) + (isinf(s) ? 1000 : s) +
               (double)strlen(rec_str(r, hsurf));
        (*rows)++;
    }
    return st < 0 ? NAN : sum;
}

static void test_chunks(void)
{
    struct src src;
    struct err e;
    double want = -100 + 1 + 61.25 + 6 - 95 + 1 + 1000 + 10 + 100 + 2 + 58.5 + 4;
    size_t chunks[] = {1, 2, 3, 7, 64, 100000};
    for (size_t i = 0; i < sizeof chunks / sizeof *chunks; i++) {
        struct rec_reader *r = open_str(&src, ground, chunks[i], "ground/1", &e);
        int rows = 0;
        double got = r ? read_all(r, &rows, &e) : NAN;
        char what[64];
        snprintf(what, sizeof what, "chunks of %zu bytes read the same rows", chunks[i]);
        CHECK(r && rows == 3 && got == want, what);
        if (r && i == 0) {
            CHECK(rec_nhistory(r) == 2, "two history lines");
            CHECK_STR(rec_history(r, 1), "it's", "'' in a quoted history line");
            CHECK_STR(rec_schema(r), "ground/1", "meta.schema");
            CHECK_STR(rec_col(r, 4)->unit, "m", "unit of rx_m");
        }
        rec_close(r);
    }
}

static void test_forms(void)
{
    struct src src;
    struct err e;
    int h, rows;
    /* plain CSV: leading comments, CRLF, blank lines, a comment between rows,
     * no newline at the end, a quoted field over two lines */
    const char *plain = "# a comment\r\n"
                        "a,b,c\r\n"
                        "1,x,2.5\r\n"
                        "\r\n"
                        "# between rows\n"
                        "2,\"two\nlines\",3.5\n"
                        "\n"
                        "3,z,4.5";
    struct rec_reader *r = open_str(&src, plain, 5, NULL, &e);
    CHECK(r && rec_is_plain(r) && rec_ncols(r) == 3, "plain CSV with comments and CRLF");
    double sum = 0;
    int hb;
    if (r && rec_bind(r, "c", "", REC_FLOAT64, REC_REQUIRED, &h, &e) == 0 &&
        rec_bind(r, "b", "", REC_STRING, REC_REQUIRED, &hb, &e) == 0) {
        rows = 0;
        while (rec_next(r, &e) > 0) {
            sum += rec_num(r, h);
            if (rows == 1) {
                CHECK_STR(rec_str(r, hb), "two\nlines", "a quoted field over two lines");
                CHECK(rec_line(r) == 6, "a record's line is where it starts");
            }
            rows++;
        }
        CHECK(rows == 3 && sum == 10.5, "rows across blank lines, comments, no final newline");
    }
    rec_close(r);

    /* astropy's !!omap form of meta */
    const char *omap = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                       "# - {name: x_m, unit: m, datatype: float64, description: 'x, in m'}\n"
                       "# meta: !!omap\n# - schema: none/1\n# - history:\n#   - one\n#   - 'two'\n"
                       "# - other: 5\n"
                       "x_m\n1.5\n";
    r = open_str(&src, omap, 1000, NULL, &e);
    CHECK(r && strcmp(rec_schema(r), "none/1") == 0 && rec_nhistory(r) == 2,
          "the !!omap form of meta");
    if (r) CHECK_STR(rec_col(r, 0)->description, "x, in m", "a quoted description");
    rec_close(r);

    /* binding errors */
    r = open_str(&src, ground, 1000, NULL, &e);
    CHECK(r && rec_bind(r, "rx_m", "ft", REC_FLOAT64, REC_REQUIRED, &h, &e) < 0 &&
              strstr(e.msg, "has unit 'm', expected 'ft'"),
          "binding with the wrong unit fails");
    CHECK(r && rec_bind(r, "nope_m", "m", REC_FLOAT64, REC_REQUIRED, &h, &e) < 0 &&
              strstr(e.msg, "missing required column 'nope_m'"),
          "binding a missing required column fails");
    CHECK(r && rec_bind(r, "nope_m", "m", REC_FLOAT64, 0, &h, &e) == 0 && h == -1,
          "an optional missing column binds to -1");
    CHECK(r && rec_bind(r, "surface", "", REC_INT64, 0, &h, &e) < 0, "a string is not an integer");
    rec_close(r);

    /* binding by name, the unit and type from the schema */
    r = open_str(&src, ground, 1000, "ground/1", &e);
    int hs[3];
    static const char *const names[] = {"rx_m", "m", "surface"};
    CHECK(r && rec_bind_fields(r, names, 3, REC_REQUIRED, hs, &e) == 0 && rec_next(r, &e) == 1 &&
              rec_num(r, hs[0]) == -100 && rec_int(r, hs[1]) == 1 &&
              strcmp(rec_str(r, hs[2]), "ground") == 0,
          "columns bound by name read as their schema types");
    CHECK(r && rec_bind_field(r, "nope_m", 0, &h, &e) < 0 &&
              strstr(e.msg, "column 'nope_m' is not in schema 'ground/1'"),
          "a name outside the schema is an error");
    rec_close(r);
    r = open_str(&src, ground, 1000, NULL, &e);
    CHECK(r && rec_bind_field(r, "rx_m", 0, &h, &e) < 0 && strstr(e.msg, "not in schema"),
          "binding by name needs a schema");
    rec_close(r);

    r = open_str(&src, ground, 1000, "sphere/1", &e);
    CHECK(!r && strstr(e.msg, "wrong schema: the stream is 'ground/1', expected 'sphere/1'"),
          "the wrong schema is refused");
}

static void test_reorder(void)
{
    /* the same rows with the columns in another order bind to the same values */
    const char *a = "x_m,y_m,name\n1,2,p\n3,4,q\n";
    const char *b = "name,y_m,x_m\np,2,1\nq,4,3\n";
    struct src sa, sb;
    struct err e;
    struct rec_reader *ra = open_str(&sa, a, 3, NULL, &e), *rb = open_str(&sb, b, 3, NULL, &e);
    int hx[2], hy[2], ok = ra && rb;
    for (int k = 0; k < 2 && ok; k++) {
        struct rec_reader *r = k ? rb : ra;
        ok = rec_bind(r, "x_m", "", REC_FLOAT64, REC_REQUIRED, &hx[k], &e) == 0 &&
             rec_bind(r, "y_m", "", REC_FLOAT64, REC_REQUIRED, &hy[k], &e) == 0;
    }
    while (ok) {
        int s1 = rec_next(ra, &e), s2 = rec_next(rb, &e);
        if (s1 != s2) {
            ok = 0;
            break;
        }
        if (s1 <= 0) break;
        ok = rec_num(ra, hx[0]) == rec_num(rb, hx[1]) && rec_num(ra, hy[0]) == rec_num(rb, hy[1]);
    }
    CHECK(ok, "columns in another order give the same values");
    rec_close(ra);
    rec_close(rb);
}

static void test_writer(void)
{
    struct src src;
    struct err e;
    char *out = NULL;
    size_t outlen = 0;
    FILE *fp = open_memstream(&out, &outlen);
    struct rec_reader *r = open_str(&src, ground, 1000, "ground/1", &e);
    struct rec_writer *w = rec_writer_new(fp, "mem", "footprint/1", REC_HEADER_FULL);
    int cx = rec_w_schema_col(w, "rx_m", &e);
    int cy = rec_w_schema_col(w, "ry_m", &e);
    int cz = rec_w_schema_col(w, "rz_m", &e);
    int cs = rec_w_schema_col(w, "surface", &e);
    int cl = rec_w_schema_col(w, "lmax_dB", &e);
    CHECK(rec_w_schema_col(w, "nope", &e) < 0 && strstr(e.msg, "has no column 'nope'"),
          "a column outside the writer's schema is refused");
    rec_w_history(w, r, "test: writer");
    CHECK(rec_w_begin(w, &e) == 0, "footprint/1 header with its required columns");
    int hx, hy, hz, hs, hl;
    rec_bind(r, "rx_m", "m", REC_FLOAT64, REC_REQUIRED, &hx, &e);
    rec_bind(r, "ry_m", "m", REC_FLOAT64, REC_REQUIRED, &hy, &e);
    rec_bind(r, "rz_m", "m", REC_FLOAT64, REC_REQUIRED, &hz, &e);
    rec_bind(r, "surface", "", REC_STRING, REC_REQUIRED, &hs, &e);
    rec_bind(r, "spl_dB", "dB", REC_FLOAT64, REC_REQUIRED, &hl, &e);
    int n = 0;
    while (rec_next(r, &e) > 0) {
        rec_w_num(w, cx, rec_num(r, hx));
        rec_w_num(w, cy, rec_num(r, hy));
        rec_w_num(w, cz, rec_num(r, hz));
        rec_w_str(w, cs, rec_str(r, hs));
        rec_w_num(w, cl, rec_num(r, hl));
        n += rec_w_row(w, &e) == 0;
    }
    rec_w_num(w, cx, 1);
    CHECK(rec_w_row(w, &e) < 0 && strstr(e.msg, "column 'ry_m' was not set"),
          "a row with a column not set is refused");
    CHECK(rec_w_end(w, &e) == 0 && n == 3, "three rows written");
    fclose(fp);
    CHECK(strstr(out, "-95,0,0,\"roof, high\",-inf\n") != NULL, "a field with a comma is quoted");
    CHECK(strstr(out, "#   - 'a: b'\n#   - 'it''s'\n#   - 'test: writer'\n") != NULL,
          "history carried and appended");
    CHECK(strstr(out, "100,5.5,130,roof,58.5\n") != NULL, "1e2 is written as 100");
    rec_close(r);
    free(out);

    /* a writer missing a required column fails at begin */
    fp = open_memstream(&out, &outlen);
    w = rec_writer_new(fp, "mem", "footprint/1", REC_HEADER_FULL);
    rec_w_schema_col(w, "rx_m", &e);
    CHECK(rec_w_begin(w, &e) < 0 && strstr(e.msg, "lacks its required column 'ry_m'"),
          "a stream without a required column is refused");
    rec_w_end(w, &e);
    fclose(fp);
    free(out);
}

/* An endless generator of rows: memory must not depend on how many are read. */
struct gen {
    long rows, made;
    char line[128];
    size_t len, pos;
    int header_done;
};

static ssize_t read_gen(void *ctx, char *buf, size_t n)
{
    struct gen *g = ctx;
    size_t k = 0;
    while (k < n) {
        if (g->pos == g->len) {
            if (!g->header_done) {
                g->len = (size_t)snprintf(g->line, sizeof g->line, "a_m,b,c\n");
                g->header_done = 1;
            } else if (g->made < g->rows) {
                g->len = (size_t)snprintf(g->line, sizeof g->line, "%ld,%.17g,name%ld\n", g->made,
                                          g->made * 0.1, g->made % 7);
                g->made++;
            } else {
                break;
            }
            g->pos = 0;
        }
        buf[k++] = g->line[g->pos++];
    }
    return (ssize_t)k;
}

static size_t heap_after(long rows)
{
    struct gen g = {rows, 0, {0}, 0, 0, 0};
    struct err e;
    struct rec_reader *r = rec_open_fn(read_gen, &g, "gen", NULL, 0, &e);
    int h;
    rec_bind(r, "b", "", REC_FLOAT64, REC_REQUIRED, &h, &e);
    size_t peak = 0;
    while (rec_next(r, &e) > 0) {
        if (g.made % 1000 == 0) {
            struct mallinfo2 mi = mallinfo2();
            if (mi.uordblks > peak) peak = mi.uordblks;
        }
    }
    rec_close(r);
    return peak;
}

static void test_memory(void)
{
    size_t small = heap_after(2000), large = heap_after(400000);
    char what[128];
    snprintf(what, sizeof what, "memory is flat in the row count (%zu B at 2e3 rows, %zu B at 4e5)",
             small, large);
    CHECK(large <= small + 4096, what);
}

/* Reads every row of s, `chunk` bytes at a time: the number of rows, or -1
 * with e set. */
static long read_rows(const char *s, size_t chunk, struct err *e)
{
    struct src src;
    struct rec_reader *r = open_str(&src, s, chunk, NULL, e);
    if (!r) return -1;
    long rows = 0;
    int st;
    while ((st = rec_next(r, e)) > 0)
        rows++;
    rec_close(r);
    return st < 0 ? -1 : rows;
}

/* s read whole and 1 byte at a time fails with a message holding want. */
static void check_refused(const char *s, const char *want, const char *what)
{
    struct err e1, e2;
    long n1 = read_rows(s, 100000, &e1), n2 = read_rows(s, 1, &e2);
    CHECK(n1 < 0 && n2 < 0 && strstr(e1.msg, want) && strcmp(e1.msg, e2.msg) == 0, what);
    if (n1 >= 0 || !strstr(e1.msg, want)) printf("#   got: %s\n", n1 < 0 ? e1.msg : "(read)");
}

static void check_read(const char *s, long rows, const char *what)
{
    struct err e1, e2;
    long n1 = read_rows(s, 100000, &e1), n2 = read_rows(s, 1, &e2);
    CHECK(n1 == rows && n2 == rows, what);
    if (n1 < 0) printf("#   got: %s\n", e1.msg);
}

/* The writer's "# end: N rows" line, and the reader's check of it
 * (vtolnoise-records(5), "The end of a stream"). */
static void test_trailer(void)
{
    struct err e;
    char *out = NULL;
    size_t outlen = 0;
    FILE *fp = open_memstream(&out, &outlen);
    struct rec_writer *w = rec_writer_new(fp, "mem", NULL, REC_HEADER_FULL);
    int cx = rec_w_col(w, "x_m", "m", "float64", NULL);
    int cn = rec_w_col(w, "name", NULL, "string", NULL);
    rec_w_history(w, NULL, "test: trailer");
    int ok = rec_w_begin(w, &e) == 0;
    for (int i = 0; i < 3 && ok; i++) {
        rec_w_num(w, cx, i + 0.5);
        rec_w_str(w, cn, i == 1 ? "# end: 3 rows" : "p");
        ok = rec_w_row(w, &e) == 0;
    }
    CHECK(ok && rec_w_end(w, &e) == 0, "three rows written");
    fclose(fp);
    CHECK(strstr(out, "# meta:\n#   trailer: true\n#   history:\n") != NULL,
          "the header says meta.trailer: true");
    CHECK(outlen > 14 && strcmp(out + outlen - 14, "# end: 3 rows\n") == 0,
          "the stream ends with '# end: 3 rows'");
    check_read(out, 3, "the whole stream reads, whole and 1 byte at a time");

    /* cut anywhere before its end line, the stream is refused */
    char *cut = malloc(outlen + 1);
    const char *names = strstr(out, "x_m,name\n");
    size_t from = (size_t)(names - out) + 9, refused = 0, tried = 0;
    for (size_t n = from; n < outlen - 1; n++, tried++) {
        memcpy(cut, out, n);
        cut[n] = '\0';
        refused += read_rows(cut, 7, &e) < 0;
    }
    CHECK(tried > 0 && refused == tried,
          "the stream cut at any byte after its names row is refused");
    memcpy(cut, out, outlen - 14);
    cut[outlen - 14] = '\0';
    check_refused(cut,
                  "test:14: the stream ends without its '# end: N rows' line: the stage that "
                  "wrote it did not finish",
                  "no end line: refused with the file and line");
    free(cut);

    /* names-only and header-free output carry no trailer (plain CSV for awk) */
    for (int mode = REC_HEADER_NAMES; mode <= REC_HEADER_NONE; mode++) {
        char *plain = NULL;
        size_t plainlen = 0;
        fp = open_memstream(&plain, &plainlen);
        w = rec_writer_new(fp, "mem", NULL, (enum rec_header)mode);
        cx = rec_w_col(w, "x_m", "m", "float64", NULL);
        rec_w_begin(w, &e);
        rec_w_num(w, cx, 1);
        rec_w_row(w, &e);
        rec_w_end(w, &e);
        fclose(fp);
        CHECK(strcmp(plain, mode == REC_HEADER_NAMES ? "x_m\n1\n" : "1\n") == 0,
              mode == REC_HEADER_NAMES ? "--header=names: no trailer"
                                       : "--header=none: no trailer");
        free(plain);
    }

    /* a writer whose row failed writes no trailer: its stream is not whole */
    char *part = NULL;
    size_t partlen = 0;
    fp = open_memstream(&part, &partlen);
    w = rec_writer_new(fp, "mem", NULL, REC_HEADER_FULL);
    cx = rec_w_col(w, "x_m", "m", "float64", NULL);
    cn = rec_w_col(w, "name", NULL, "string", NULL);
    rec_w_begin(w, &e);
    rec_w_num(w, cx, 1);
    rec_w_str(w, cn, "p");
    rec_w_row(w, &e);
    rec_w_num(w, cx, 2);
    CHECK(rec_w_row(w, &e) < 0, "a row with a column not set fails");
    rec_w_end(w, &e);
    fclose(fp);
    CHECK(!strstr(part, "# end:"), "after a failed row, no trailer");
    check_refused(part, "test:11: ", "... and a reader refuses it");
    free(part);
    free(out);

    const char *head = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                       "# - {name: x_m, unit: m, datatype: float64}\n"
                       "# meta:\n#   trailer: true\nx_m\n1\n2\n";
    char s[512];
    snprintf(s, sizeof s, "%s# end: 3 rows\n", head);
    check_refused(s, "test:11: the stream's end line says 3 rows but has 2", "too many rows said");
    snprintf(s, sizeof s, "%s# end: 1 rows\n", head);
    check_refused(s, "test:11: the stream's end line says 1 rows but has 2", "too few rows said");
    const char *garbled[] = {"# end: two rows\n", "# end: 2 row\n",
                             "# end: 2 rows x\n", "# end: -2 rows\n",
                             "# end:\n",          "# end: 99999999999999999999 rows\n"};
    for (size_t i = 0; i < sizeof garbled / sizeof *garbled; i++) {
        snprintf(s, sizeof s, "%s%s", head, garbled[i]);
        char what[80];
        snprintf(what, sizeof what, "a garbled end line is refused: %.*s",
                 (int)strlen(garbled[i]) - 1, garbled[i]);
        check_refused(s, "test:11: garbled end line", what);
    }
    snprintf(s, sizeof s, "%s# end: 2 rows\n3\n", head);
    check_refused(s, "test:12: a row after the stream's '# end: N rows' line",
                  "a row after the end line is refused");
    snprintf(s, sizeof s, "%s# end: 2 rows\n# end: 2 rows\n", head);
    check_refused(s, "test:12: a second '# end: N rows' line", "a second end line is refused");
    snprintf(s, sizeof s, "%s3", head);
    check_refused(s, "ends without its '# end: N rows' line", "a last row cut short is refused");
    snprintf(s, sizeof s, "%s# a comment\n\n# end: 2 rows\r\n\n# after\n", head);
    check_read(s, 2, "comments and blank lines around the end line, CRLF");
    snprintf(s, sizeof s, "%s# end: 2 rows", head);
    check_read(s, 2, "an end line without its newline");

    /* streams without the key (other tools) read as they are */
    const char *other = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                        "# - {name: x_m, unit: m, datatype: float64}\nx_m\n1\n2\n# end: 9 rows\n";
    check_read(other, 2, "without meta.trailer, an end line is a comment");
    check_read("x_m\n1\n2\n", 2, "plain CSV needs no end line");
    snprintf(s, sizeof s, "%s", head);
    char *t = strstr(s, "trailer: true");
    memcpy(t, "trailer: no  ", 13);
    check_refused(s, "test:7: meta.trailer must be true or false", "meta.trailer: no is refused");
    memcpy(t, "trailer: false", 14);
    strcpy(t + 14, "\nx_m\n1\n");
    check_read(s, 1, "meta.trailer: false needs no end line");
    /* astropy's !!omap form, as it writes back a stream of ours */
    const char *omap = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                       "# - {name: x_m, unit: m, datatype: float64}\n"
                       "# meta: !!omap\n# - {schema: none/1}\n# - {trailer: true}\nx_m\n1\n";
    check_refused(omap, "ends without its '# end: N rows'", "the !!omap form of meta.trailer");
}

/* A NUL byte is refused where it stands, in a row or in the header: read
 * as a C string it would cut a field or a name short. */
static void test_nul(void)
{
    static const char row[] = "x_m,name\n1,ab\n2,a\0b\n";
    static const char head[] = "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n"
                               "# - {name: x\0_m, datatype: float64}\nx_m\n1\n";
    const struct {
        const char *s;
        size_t len;
        const char *want, *what;
    } cases[] = {
        {row, sizeof row - 1, "test:3: character 4 is a NUL byte", "a NUL byte inside a field"},
        {head, sizeof head - 1, "test:5: character 13 is a NUL byte", "a NUL byte in the header"},
    };
    for (int k = 0; k < 2; k++) {
        for (size_t chunk = 1; chunk <= 100000; chunk *= 100000) {
            struct src src = {cases[k].s, cases[k].len, 0, chunk};
            struct err e = {""};
            struct rec_reader *r = rec_open_fn(read_src, &src, "test", NULL, 0, &e);
            int st = 0, rows = 0;
            while (r && (st = rec_next(r, &e)) > 0)
                rows++;
            int ok = (!r || st < 0) && strstr(e.msg, cases[k].want) != NULL;
            char what[160];
            snprintf(what, sizeof what, "%s (read %zu bytes at a time)", cases[k].what, chunk);
            CHECK(ok, what);
            if (!ok) printf("#   got: %s\n", e.msg);
            rec_close(r);
        }
    }
}

/* The header goes out with the first row (or at the end of a stream of no
 * rows): a stage that fails before its first row leaves its output empty. */
static void test_lazy_header(void)
{
    struct err e;
    char *out = NULL;
    size_t outlen = 0;
    FILE *fp = open_memstream(&out, &outlen);
    struct rec_writer *w = rec_writer_new(fp, "mem", NULL, REC_HEADER_FULL);
    int c = rec_w_col(w, "x_m", "m", "float64", "");
    CHECK(c == 0 && rec_w_begin(w, &e) == 0, "a writer begun");
    fflush(fp);
    CHECK(outlen == 0, "nothing written before the first row");
    rec_w_num(w, c, 1.5);
    CHECK(rec_w_row(w, &e) == 0, "a row");
    fflush(fp);
    CHECK(strncmp(out, "# %ECSV 1.0\n", 12) == 0 && strstr(out, "\nx_m\n1.5\n") != NULL,
          "the header then the row, with the first row");
    CHECK(rec_w_end(w, &e) == 0 && strstr(out, "1.5\n# end: 1 rows\n") != NULL,
          "the trailer at the end");
    fclose(fp);
    free(out);

    out = NULL;
    fp = open_memstream(&out, &outlen);
    w = rec_writer_new(fp, "mem", NULL, REC_HEADER_FULL);
    c = rec_w_col(w, "x_m", "m", "float64", "");
    rec_w_begin(w, &e);
    CHECK(rec_w_end(w, &e) == 0, "a stream of no rows ends");
    fclose(fp);
    CHECK(out && strncmp(out, "# %ECSV 1.0\n", 12) == 0 && strstr(out, "\nx_m\n# end: 0 rows\n"),
          "a stream of no rows: its header and trailer, written at the end");
    free(out);
}

/* The ECSV header parser, piece by piece: each refusal with its line, one
 * case a line, and the forms it reads. */
static void test_header_lines(void)
{
#define HEAD "# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n# - {name: a, datatype: int64}\n"
    static const struct {
        const char *in, *want, *what;
    } bad[] = {
        {"# %ECSV 1.0\n# delimiter: ','\na\n1\n", "test:2: expected '# ---' after", "no dashes"},
        {"# %ECSV 1.0\na\n1\n", "test:2: ECSV header has no '# ---' line", "names before dashes"},
        {"# %ECSV 1.0\n# ---\n# datatype:\n# - {name: a, datatype: int64}\na\n1\n",
         "test:5: ECSV header must declare delimiter", "no delimiter"},
        {"# %ECSV 1.0\n# ---\n# delimiter: ';'\na\n1\n", "test:3: only the ',' delimiter is read",
         "a semicolon delimiter"},
        {"# %ECSV 1.0\n# ---\n# delimiter: ','\n# 9bad line\na\n1\n",
         "test:4: cannot read this ECSV header line", "a top-level line that is no key"},
        {"# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n#   {name: a}\na\n1\n",
         "test:5: expected a '- {name: ...}' column entry", "a column entry without its dash"},
        {"# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n# - {name: a}\na\n1\n",
         "test:5: malformed column entry", "a column entry without its datatype"},
        {HEAD "# meta:\n#   schema: x\n#    ! odd\na\n1\n", "test:8: cannot read this meta line",
         "a meta line that is neither entry nor item"},
        {HEAD "# meta:\n#   9x: 1\na\n1\n", "test:7: cannot read this meta line",
         "a meta key that is no key"},
        {HEAD "# meta:\n#   trailer: 'true\na\n1\n", "test:7: malformed meta value",
         "an unterminated quote in meta.trailer"},
        {HEAD "# meta:\n#   history: [a, 'b c'\na\n1\n", "test:7: malformed meta value",
         "an unclosed flow sequence in meta.history"},
        {HEAD "# meta:\n#   history: x\na\n1\n", "test:7: malformed meta value",
         "meta.history as a plain value"},
        {HEAD "# meta:\n#   history:\n#   - 'open\na\n1\n", "test:8: unterminated quoted string",
         "an unterminated quote in a history item"},
        {HEAD "# meta: !!omap\n# - {schema: y/1}\n#   notdash: 1\na\n1\n",
         "test:8: cannot read this meta line", "an !!omap entry without its dash"},
        {"# %ECSV 1.0\n# ---\n# delimiter: ','\n# datatype:\n",
         "test:4: the stream ends inside its header", "a stream cut in its header"},
        {"# %ECSV 2.0\n# ---\na\n1\n", "test:1: ECSV version 2.0 is not read", "ECSV 2"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++)
        check_refused(bad[k].in, bad[k].want, bad[k].what);
    check_read(HEAD "# meta:\n#   history: [a, 'b c', \"d\"]\n#   units: {a: b}\n#   list:\n"
                    "#   - a1\n#   # a comment\na\n1\n2\n",
               2, "a flow history, a flow value and an item list under another key");
    struct src src;
    struct err e;
    struct rec_reader *r =
        open_str(&src, HEAD "# meta:\n#   history: [a, 'b c', \"d\"]\na\n1\n", 1000, NULL, &e);
    CHECK(r && rec_nhistory(r) == 3 && strcmp(rec_history(r, 1), "b c") == 0 &&
              strcmp(rec_history(r, 2), "d") == 0,
          "meta.history as a flow sequence: three lines, unquoted");
    rec_close(r);
#undef HEAD
}

int main(void)
{
    test_chunks();
    test_forms();
    test_reorder();
    test_writer();
    test_trailer();
    test_header_lines();
    test_nul();
    test_lazy_header();
    test_memory();
    return check_done();
}
