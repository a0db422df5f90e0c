/* gen_loads: writes a synthetic stream of any schema with the library's own
 * writer, for the benchmarks and the round-trip tests.
 *
 *   gen_loads SCHEMA ROWS [SEED] > file
 *
 * Every column of the schema is written, each value inside the column's
 * range (schema `range` lines, whose ends may be other columns of the row).
 * Numbers come in the forms real streams hold (integers, short decimals,
 * full-precision doubles, exponents, negative values, nan where the schema
 * allows it); strings include ones that need CSV quoting. */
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

/* Where a range has no finite end the values stay within +-1e6. */
#define SPAN 1e6

static double bound(const struct schema_bound *b, const double *row, const struct schema *s,
                    double dflt)
{
    if (!b->ref) return isinf(b->v) ? dflt : b->v;
    for (int i = 0; i < s->nfields; i++)
        if (strcmp(s->fields[i].name, b->ref) == 0) return b->v * row[i];
    return dflt;
}

/* A number inside [lo, hi] (the ends themselves only if closed), in one of
 * the forms, checked by the schema itself; the middle if no form fits. */
static double sample_number(const struct schema_field *f, double lo, double hi, double lo_ref,
                            double hi_ref)
{
    for (int tries = 0; tries < 16; tries++) {
        double u = rng_unit(), v;
        switch (rng_next() % 8) {
        case 0: /* an integer */
            v = ceil(lo) + (double)(rng_next() % (uint64_t)fmin(2001, floor(hi) - ceil(lo) + 1));
            break;
        case 1: /* a short decimal */ v = round((lo + u * (hi - lo)) * 100) / 100; break;
        case 2:
            if (f->nan_ok && rng_next() % 4 == 0) return NAN;
            v = hi - u * (hi - lo);
            break;
        case 3: /* an exponent */ v = lo + u * 1e-7 * (hi - lo); break;
        default: v = lo + u * (hi - lo);
        }
        if (schema_value_ok(f, v, lo_ref, hi_ref)) return v;
    }
    return lo + 0.5 * (hi - lo);
}

/* The value of field i of the row, given the fields its range refers to. */
static double sample_field(const struct schema *s, int i, const double *row)
{
    const struct schema_field *f = &s->fields[i];
    const struct schema_range *r = f->range;
    if (r && r->nset > 0) return r->set[rng_next() % (uint64_t)r->nset];
    double lo = r ? bound(&r->lo, row, s, -SPAN) : -SPAN;
    double hi = r ? bound(&r->hi, row, s, SPAN) : SPAN;
    if (strcmp(f->datatype, "int64") == 0) {
        lo = ceil(fmax(lo, -64)), hi = floor(fmin(hi, lo + 63));
        return lo + (double)(rng_next() % (uint64_t)(hi - lo + 1));
    }
    double lo_ref = r && r->lo.ref ? bound(&r->lo, row, s, NAN) / r->lo.v : NAN;
    double hi_ref = r && r->hi.ref ? bound(&r->hi, row, s, NAN) / r->hi.v : NAN;
    return sample_number(f, lo, hi, lo_ref, hi_ref);
}

/* Whether field i's range refers only to fields already drawn. */
static int ready(const struct schema *s, int i, const unsigned char *done)
{
    const struct schema_range *r = s->fields[i].range;
    const char *refs[2] = {r ? r->lo.ref : NULL, r ? r->hi.ref : NULL};
    for (int k = 0; k < 2; k++)
        for (int j = 0; refs[k] && j < s->nfields; j++)
            if (strcmp(s->fields[j].name, refs[k]) == 0 && !done[j]) return 0;
    return 1;
}

static const char *strings[] = {"fl",     "fr",   "rl",  "rr",       "all",
                                "ground", "roof", "a,b", "say \"x\""};

int main(int argc, char **argv)
{
    err_init(argv[0]);
    if (argc < 3) err_die(EXIT_USAGE, "usage: gen_loads SCHEMA ROWS [SEED]");
    const struct schema *s = schema_find(argv[1]);
    if (!s) err_die(EXIT_USAGE, "unknown schema '%s'", argv[1]);
    long long rows = atoll(argv[2]);
    rng_state = argc > 3 ? strtoull(argv[3], NULL, 10) : 1;

    struct err e;
    static char buf[1 << 16];
    setvbuf(stdout, buf, _IOFBF, sizeof buf);
    struct rec_writer *w = rec_writer_new(stdout, NULL, s->name, REC_HEADER_FULL);
    for (int i = 0; i < s->nfields; i++)
        if (rec_w_schema_col(w, s->fields[i].name, &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    rec_w_history(w, NULL, "gen_loads: synthetic stream");
    if (rec_w_begin(w, &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    double *row = calloc((size_t)s->nfields, sizeof *row);
    unsigned char *done = calloc((size_t)s->nfields, 1);
    if (!row || !done) err_die(EXIT_DATA, "out of memory");
    for (long long n = 0; n < rows; n++) {
        /* the fields other fields' ranges refer to first */
        memset(done, 0, (size_t)s->nfields);
        for (int left = s->nfields, pass = 0; left > 0 && pass <= s->nfields; pass++)
            for (int i = 0; i < s->nfields; i++)
                if (!done[i] && ready(s, i, done)) {
                    if (strcmp(s->fields[i].datatype, "string") != 0)
                        row[i] = sample_field(s, i, row);
                    done[i] = 1, left--;
                }
        for (int i = 0; i < s->nfields; i++) {
            const struct schema_field *f = &s->fields[i];
            if (strcmp(f->datatype, "int64") == 0)
                rec_w_int(w, i, (long long)row[i]);
            else if (strcmp(f->datatype, "float64") == 0)
                rec_w_num(w, i, row[i]);
            else
                rec_w_str(w, i, strings[rng_next() % (sizeof strings / sizeof *strings)]);
        }
        if (rec_w_row(w, &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    }
    free(row), free(done);
    if (rec_w_end(w, &e) < 0) err_die(EXIT_DATA, "%s", e.msg);
    if (fclose(stdout) != 0) err_die(EXIT_DATA, "write error");
    return 0;
}
