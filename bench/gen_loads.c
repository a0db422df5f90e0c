/* gen_loads: writes a synthetic stream of any schema with the library's own
 * writer, for the benchmarks and the round-trip tests.
 *
 *   gen_loads SCHEMA ROWS [SEED] > file
 *
 * Every column of the schema is written.  Numbers come in the forms real
 * streams hold (integers, short decimals, full-precision doubles, exponents,
 * negative values, nan where the schema allows it); strings include ones
 * that need CSV quoting. */
#include "err.h"
#include "num.h"
#include "rec.h"
#include "schema.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng_state;

static uint64_t rng_next(void)
{
    /* splitmix64: reproducible across machines */
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double rng_unit(void)
{
    return (double)(rng_next() >> 11) * (1.0 / 9007199254740992.0);
}

static double sample_number(int nan_ok)
{
    switch (rng_next() % 8) {
    case 0:
        return (double)(int)(rng_next() % 2001) - 1000.0;
    case 1:
        return (double)(int)(rng_next() % 100000) / 100.0;
    case 2:
        return nan_ok && rng_next() % 4 == 0 ? NAN : -rng_unit() * 300.0;
    case 3:
        return rng_unit() * 1e-7;
    case 4:
        return rng_unit() * 3e22;
    default:
        return (rng_unit() - 0.5) * 200.0;
    }
}

static const char *strings[] = {"fl", "fr", "rl", "rr", "all", "ground", "roof", "a,b", "say \"x\""};

int main(int argc, char **argv)
{
    err_init(argv[0]);
    if (argc < 3)
        err_die(EXIT_USAGE, "usage: gen_loads SCHEMA ROWS [SEED]");
    const struct schema *s = schema_find(argv[1]);
    if (!s)
        err_die(EXIT_USAGE, "unknown schema '%s'", argv[1]);
    long long rows = atoll(argv[2]);
    rng_state = argc > 3 ? strtoull(argv[3], NULL, 10) : 1;

    struct err e;
    static char buf[1 << 16];
    setvbuf(stdout, buf, _IOFBF, sizeof buf);
    struct rec_writer *w = rec_writer_new(stdout, NULL, s->name, REC_HEADER_FULL);
    for (int i = 0; i < s->nfields; i++)
        if (rec_w_schema_col(w, s->fields[i].name, &e) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, NULL, "gen_loads: synthetic stream");
    if (rec_w_begin(w, &e) < 0)
        err_die(EXIT_DATA, "%s", e.msg);
    for (long long n = 0; n < rows; n++) {
        for (int i = 0; i < s->nfields; i++) {
            const struct schema_field *f = &s->fields[i];
            if (strcmp(f->datatype, "int64") == 0)
                rec_w_int(w, i, (long long)(rng_next() % 64) - (i == 0 ? 0 : 2));
            else if (strcmp(f->datatype, "float64") == 0)
                rec_w_num(w, i, sample_number(f->nan_ok));
            else
                rec_w_str(w, i, strings[rng_next() % (sizeof strings / sizeof *strings)]);
        }
        if (rec_w_row(w, &e) < 0)
            err_die(EXIT_DATA, "%s", e.msg);
    }
    if (rec_w_end(w, &e) < 0)
        err_die(EXIT_DATA, "%s", e.msg);
    if (fclose(stdout) != 0)
        err_die(EXIT_DATA, "write error");
    return 0;
}
