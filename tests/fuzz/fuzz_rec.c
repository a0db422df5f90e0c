/* fuzz_rec: a fuzz target for the record reader and writer.
 *
 * The first byte picks the chunk size of the input and whether a schema is
 * expected; the rest is the stream.  Every column is bound (as a number when
 * it is declared numeric, else as text), every row is read and written back
 * to a memory stream.  Built with libFuzzer by `make fuzz`; tests/fuzz/replay.c
 * replays the corpus in `make check`. */
#include "err.h"
#include "rec.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct mem {
    const uint8_t *p;
    size_t len, pos, chunk;
};

static ssize_t read_mem(void *ctx, char *buf, size_t n)
{
    struct mem *m = ctx;
    size_t k = m->len - m->pos;
    if (k > m->chunk) k = m->chunk;
    if (k > n) k = n;
    memcpy(buf, m->p + m->pos, k);
    m->pos += k;
    return (ssize_t)k;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    static const char *schemas[] = {NULL, "ground/1", "loads/1", "waypoints/1"};
    struct mem m = {data + 1, size - 1, 0, 1 + (data[0] & 0x1f) * 37};
    struct err e;
    struct rec_reader *r =
        rec_open_fn(read_mem, &m, "fuzz", schemas[(data[0] >> 5) & 3], REC_CHECK_DECLARED, &e);
    if (!r) return 0;
    int n = rec_ncols(r);
    int *h = calloc((size_t)n + 1, sizeof *h);
    for (int i = 0; i < n; i++) {
        const struct rec_col *c = rec_col(r, i);
        enum rec_type t = strncmp(c->datatype, "float", 5) == 0 ? REC_FLOAT64
                          : strncmp(c->datatype, "int", 3) == 0 ? REC_INT64
                                                                : REC_STRING;
        if (rec_bind(r, c->name, c->unit, t, REC_NAN_OK, &h[i], &e) < 0) h[i] = -1;
    }
    char *out = NULL;
    size_t outlen = 0;
    FILE *fp = open_memstream(&out, &outlen);
    struct rec_writer *w = rec_writer_new(fp, "mem", NULL, REC_HEADER_FULL);
    rec_w_input_cols(w, r);
    rec_w_history(w, r, "fuzz");
    if (rec_w_begin(w, &e) == 0) {
        while (rec_next(r, &e) > 0) {
            rec_w_copy_input(w, r);
            if (rec_w_row(w, &e) < 0) break;
        }
    }
    rec_w_end(w, &e);
    fclose(fp);
    free(out);
    free(h);
    rec_close(r);
    return 0;
}
