/* Unit tests of lib/num: strict parsing and shortest round-trip printing,
 * checked against strtod (the C library's correctly rounded conversion) and
 * under a German locale (decimal comma), where a locale-bound printf fails. */
#include "check.h"
#include "num.h"

#include <float.h>
#include <locale.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int parses(const char *s, double want)
{
    double v;
    return num_parse_double(s, strlen(s), &v) == NUM_OK &&
           (v == want || (v != v && want != want)) && signbit(v) == signbit(want);
}

static enum num_status status_of(const char *s)
{
    double v;
    return num_parse_double(s, strlen(s), &v);
}

static uint64_t state = 12345;
static uint64_t next_u64(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static void test_parse(void)
{
    CHECK(parses("0", 0.0), "0");
    CHECK(parses("-0", -0.0), "-0 keeps its sign");
    CHECK(parses("1.5", 1.5), "1.5");
    CHECK(parses("+2", 2.0), "+2");
    CHECK(parses(".25", 0.25), ".25");
    CHECK(parses("3.", 3.0), "3.");
    CHECK(parses("1e3", 1000.0), "1e3");
    CHECK(parses("1E-2", 0.01), "1E-2");
    CHECK(parses("0.1", 0.1), "0.1 is the double nearest 1/10");
    CHECK(parses("9007199254740993", 9007199254740992.0), "2^53+1 rounds to even");
    CHECK(parses("1.7976931348623157e308", DBL_MAX), "DBL_MAX");
    CHECK(parses("4.9406564584124654e-324", 4.9406564584124654e-324), "smallest subnormal");
    CHECK(parses("1e-400", 0.0), "underflow to 0 is accepted");
    CHECK(parses("nan", NAN) && parses("NaN", NAN), "nan in any case");
    CHECK(parses("inf", INFINITY) && parses("-inf", -INFINITY) && parses("Infinity", INFINITY),
          "inf, -inf, Infinity");
    CHECK(parses("123456789012345678901234567890", 1.2345678901234568e29), "more than 19 digits");
    CHECK(parses("0.000000000000000000000000000001", 1e-30), "many leading zeros");
    CHECK(status_of("") == NUM_EMPTY, "empty field");
    CHECK(status_of(" 1") == NUM_SYNTAX, "leading space");
    CHECK(status_of("1 ") == NUM_SYNTAX, "trailing space");
    CHECK(status_of("1,5") == NUM_SYNTAX, "decimal comma");
    CHECK(status_of("0x10") == NUM_SYNTAX, "hex is refused");
    CHECK(status_of("1e") == NUM_SYNTAX, "exponent without digits");
    CHECK(status_of("e5") == NUM_SYNTAX, "exponent alone");
    CHECK(status_of(".") == NUM_SYNTAX, "dot alone");
    CHECK(status_of("-") == NUM_SYNTAX, "sign alone");
    CHECK(status_of("1.2.3") == NUM_SYNTAX, "two dots");
    CHECK(status_of("abc") == NUM_SYNTAX, "letters");
    CHECK(status_of("nanx") == NUM_SYNTAX, "nan with a tail");
    CHECK(status_of("1e999") == NUM_RANGE, "overflow");
    CHECK(status_of("-1e400") == NUM_RANGE, "negative overflow");
    {
        double v = 7;
        /* a field that is not NUL-terminated: only len bytes count (libcsv's trap) */
        CHECK(num_parse_double("12345,9", 5, &v) == NUM_OK && v == 12345.0,
              "only len bytes are read");
    }
    /* random decimal strings against strtod */
    int agree = 1;
    for (int i = 0; i < 200000 && agree; i++) {
        char buf[64];
        uint64_t u = next_u64();
        int digits = 1 + (int)(u % 19);
        int exp10 = (int)((u >> 8) % 80) - 40;
        uint64_t m = next_u64() % 10000000000000000000ULL;
        snprintf(buf, sizeof buf, "%s%.*llue%d", (u >> 20) & 1 ? "-" : "", digits,
                 (unsigned long long)(m % 1000000000000000000ULL), exp10);
        double a, b = strtod(buf, NULL);
        if (num_parse_double(buf, strlen(buf), &a) != NUM_OK || a != b) {
            agree = 0;
            CHECK(0, buf);
        }
    }
    CHECK(agree, "200000 random decimals parse as strtod does");
    /* 19-digit decimals next to the halfway points between two doubles: the
     * cases where rounding twice (to 64 bits, then 53) would go wrong */
    agree = 1;
    for (int i = 0; i < 200000 && agree; i++) {
        uint64_t u = next_u64();
        double x = ldexp(1.0 + (double)(u >> 12) * 0x1p-52, (int)(u % 120) - 60);
        long double half = (long double)x + (long double)(nextafter(x, INFINITY) - x) / 2.0L;
        char buf[64];
        snprintf(buf, sizeof buf, "%.18Le", half);
        double a, b = strtod(buf, NULL);
        if (num_parse_double(buf, strlen(buf), &a) != NUM_OK || a != b) {
            agree = 0;
            CHECK(0, buf);
        }
    }
    CHECK(agree, "200000 decimals next to halfway points parse as strtod does");
}

static void test_int(void)
{
    long long v;
    CHECK(num_parse_int("42", 2, &v) == NUM_OK && v == 42, "42");
    CHECK(num_parse_int("-7", 2, &v) == NUM_OK && v == -7, "-7");
    CHECK(num_parse_int("9223372036854775807", 19, &v) == NUM_OK && v == INT64_MAX, "INT64_MAX");
    CHECK(num_parse_int("-9223372036854775808", 20, &v) == NUM_OK && v == INT64_MIN, "INT64_MIN");
    CHECK(num_parse_int("9223372036854775808", 19, &v) == NUM_RANGE, "INT64_MAX + 1");
    CHECK(num_parse_int("1.0", 3, &v) == NUM_SYNTAX, "1.0 is not an integer");
    CHECK(num_parse_int("", 0, &v) == NUM_EMPTY, "empty integer");
    CHECK(num_parse_int("+", 1, &v) == NUM_SYNTAX, "sign alone");
}

static void test_format(void)
{
    char buf[NUM_BUFSIZE];
    num_format_double(0.1, buf);
    CHECK_STR(buf, "0.1", "0.1 prints shortest");
    num_format_double(1.0 / 3.0, buf);
    CHECK_STR(buf, "0.3333333333333333", "1/3 needs 16 digits");
    num_format_double(0.1 + 0.2, buf);
    CHECK_STR(buf, "0.30000000000000004", "0.1 + 0.2 needs 17 digits");
    num_format_double(200, buf);
    CHECK_STR(buf, "200", "200");
    num_format_double(-0.0, buf);
    CHECK_STR(buf, "-0", "-0");
    num_format_double(NAN, buf);
    CHECK_STR(buf, "nan", "nan");
    num_format_double(-NAN, buf);
    CHECK_STR(buf, "nan", "-nan prints as nan");
    num_format_double(-INFINITY, buf);
    CHECK_STR(buf, "-inf", "-inf");
    num_format_double(1e300, buf);
    CHECK_STR(buf, "1e+300", "1e+300");
    int roundtrip = 1;
    for (int i = 0; i < 200000 && roundtrip; i++) {
        uint64_t bits = next_u64();
        double x;
        memcpy(&x, &bits, sizeof x);
        if (x != x) continue;
        int n = num_format_double(x, buf);
        double back;
        if (num_parse_double(buf, (size_t)n, &back) != NUM_OK || back != x || n >= NUM_BUFSIZE) {
            roundtrip = 0;
            CHECK(0, buf);
        }
        /* shortest: when more than 15 digits were written, 15 did not round-trip */
        char p15[64];
        snprintf(p15, sizeof p15, "%.15g", x);
        if (strcmp(p15, buf) != 0 && strtod(p15, NULL) == x) {
            roundtrip = 0;
            CHECK(0, "not the shortest form");
        }
    }
    CHECK(roundtrip, "200000 random bit patterns print shortest and read back exactly");
}

static void test_locale(void)
{
    /* Under de_DE, printf writes a decimal comma: num must not. */
    if (!setlocale(LC_ALL, "de_DE.UTF-8")) {
        CHECK(0, "the de_DE.UTF-8 locale exists (tools/deps.sh makes it)");
        return;
    }
    char raw[32];
    snprintf(raw, sizeof raw, "%.1f", 0.5);
    CHECK_STR(raw, "0,5", "the locale really is in force (printf writes 0,5)");
    char buf[NUM_BUFSIZE];
    num_format_double(0.5, buf);
    CHECK_STR(buf, "0.5", "num prints 0.5 under de_DE");
    double v;
    CHECK(num_parse_double("0.5", 3, &v) == NUM_OK && v == 0.5, "num reads 0.5 under de_DE");
    CHECK(num_parse_double("1.2345678901234567e-5", 21, &v) == NUM_OK && v == 1.2345678901234567e-5,
          "num reads a slow-path number under de_DE");
    CHECK(status_of("0,5") == NUM_SYNTAX, "num refuses 0,5 under de_DE");
    setlocale(LC_ALL, "C");
}

static void test_list(void)
{
    long long v[32];
    CHECK(num_parse_int_list("1-10", v, 32) == 10 && v[0] == 1 && v[9] == 10, "1-10");
    CHECK(num_parse_int_list("1,3,5", v, 32) == 3 && v[2] == 5, "1,3,5");
    CHECK(num_parse_int_list("2-10:4", v, 32) == 3 && v[2] == 10, "2-10:4");
    CHECK(num_parse_int_list("1-3,7", v, 32) == 4 && v[3] == 7, "1-3,7");
    CHECK(num_parse_int_list("5-1", v, 32) == -1, "reversed range");
    CHECK(num_parse_int_list("1,,2", v, 32) == -1, "empty item");
    CHECK(num_parse_int_list("1-100", v, 32) == -1, "too many values");
    CHECK(num_parse_int_list("", v, 32) == -1, "empty list");
}

/* The shortest of %.15g, %.16g, %.17g that reads back, by printf alone: the
 * reference num_format_double must reproduce byte for byte. */
static int format_reference(double x, char *buf)
{
    int n = 0;
    for (int p = 15; p <= 17; p++) {
        n = snprintf(buf, NUM_BUFSIZE, "%.*g", p, x);
        if (p == 17 || strtod(buf, NULL) == x) break;
    }
    return n;
}

static void test_format_against_printf(void)
{
    /* random bit patterns of every magnitude, decimal-looking values,
     * values at the edges of %g's fixed/exponent switch, halfway cases */
    unsigned long long st = 88172645463325252ULL;
    int bad = 0, total = 0;
    char a[NUM_BUFSIZE], b[NUM_BUFSIZE];
    for (int i = 0; i < 400000; i++) {
        st ^= st << 13, st ^= st >> 7, st ^= st << 17;
        double x;
        if (i % 4 == 0) {
            unsigned long long bits = st;
            memcpy(&x, &bits, sizeof x);
            if (!isfinite(x) || x == 0) continue;
        } else if (i % 4 == 1) {
            x = (double)(st % 100000000) / pow(10, (double)(st % 13)) * (st & 1 ? -1 : 1);
        } else if (i % 4 == 2) {
            x = ldexp((double)(st >> 11), (int)(st % 200) - 150);
        } else {
            x = pow(10, (double)((int)(st % 40) - 20)) * (1 + (double)(st % 1000) / 1000);
        }
        if (x == 0) continue;
        num_format_double(x, a);
        format_reference(x, b);
        total++;
        if (strcmp(a, b) != 0 && bad++ < 5) printf("# %.17g: %s, printf %s\n", x, a, b);
    }
    char what[96];
    snprintf(what, sizeof what, "num_format_double = the printf reference on %d values", total);
    CHECK(bad == 0, what);
}

int main(void)
{
    test_format_against_printf();
    test_parse();
    test_int();
    test_format();
    test_locale();
    test_list();
    return check_done();
}
