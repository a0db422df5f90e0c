/* read_bench: streams a record file through lib/rec, binding and parsing
 * every column of its schema, and prints bytes, rows, seconds and MB/s.
 *
 *   read_bench FILE
 *
 * Peak memory is read from getrusage so that the benchmark can show it does
 * not grow with the row count. */
#include "err.h"
#include "rec.h"
#include "schema.h"

#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

int main(int argc, char **argv)
{
    err_init(argv[0]);
    if (argc != 2) err_die(EXIT_USAGE, "usage: read_bench FILE");
    struct err e;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    struct rec_reader *r = rec_open_path(argv[1], NULL, REC_CHECK_DECLARED, &e);
    if (!r) err_die(EXIT_DATA, "%s", e.msg);
    const struct schema *s = schema_find(rec_schema(r));
    if (!s) err_die(EXIT_DATA, "%s: no known schema", argv[1]);
    int h[256];
    double sum = 0;
    for (int i = 0; i < s->nfields && i < 256; i++) {
        const struct schema_field *f = &s->fields[i];
        enum rec_type t = strcmp(f->datatype, "int64") == 0     ? REC_INT64
                          : strcmp(f->datatype, "float64") == 0 ? REC_FLOAT64
                                                                : REC_STRING;
        if (rec_bind(r, f->name, f->unit, t, 0, &h[i], &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    }
    long long rows = 0;
    int st;
    while ((st = rec_next(r, &e)) > 0) {
        rows++;
        sum += rec_num(r, h[1]); /* keep the parse observable */
    }
    if (st < 0) err_die(EXIT_DATA, "%s", e.msg);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    rec_close(r);
    struct stat sb;
    stat(argv[1], &sb);
    double sec = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("bytes=%lld rows=%lld seconds=%.3f MBps=%.1f maxrss_kB=%ld checksum=%g\n",
           (long long)sb.st_size, rows, sec, (double)sb.st_size / sec / 1e6, ru.ru_maxrss, sum);
    return 0;
}
