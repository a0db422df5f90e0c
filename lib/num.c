#include "num.h"

#include <errno.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* One C locale object, created once, for strtod_l and for snprintf under
 * uselocale: output and input never depend on the process locale. */
static locale_t c_locale;
static pthread_once_t c_locale_once = PTHREAD_ONCE_INIT;

static void make_c_locale(void)
{
    c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
}

static locale_t get_c_locale(void)
{
    pthread_once(&c_locale_once, make_c_locale);
    return c_locale;
}

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* Exact powers of ten up to 1e22: every one is representable in a double. */
static const double pow10_exact[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static enum num_status parse_special(const char *s, size_t len, double *out)
{
    int neg = 0;
    const char *p = s;
    size_t n = len;
    if (n > 0 && (*p == '+' || *p == '-')) {
        neg = *p == '-';
        p++;
        n--;
    }
    if ((n == 3 && strncasecmp(p, "inf", 3) == 0) ||
        (n == 8 && strncasecmp(p, "infinity", 8) == 0)) {
        *out = neg ? -INFINITY : INFINITY;
        return NUM_OK;
    }
    if (n == 3 && strncasecmp(p, "nan", 3) == 0) {
        *out = NAN;
        return NUM_OK;
    }
    return NUM_SYNTAX;
}

/* A decimal number's parts: the first 19 significant digits, how many
 * digits there were, and the power of ten that scales them. */
struct decimal {
    uint64_t mant;
    int ndigits, exp10, neg;
};

/* The digits of s[*i..len) before and after the point into d; whether
 * there was one. */
static inline int scan_significand(const char *s, size_t len, size_t *i, struct decimal *d)
{
    int seen_digit = 0;
    while (*i < len && is_digit(s[*i])) {
        seen_digit = 1;
        if (!(d->mant == 0 && s[*i] == '0')) {
            if (d->ndigits < 19)
                d->mant = d->mant * 10 + (uint64_t)(s[*i] - '0');
            else
                d->exp10++;
            d->ndigits++;
        }
        (*i)++;
    }
    if (*i < len && s[*i] == '.') {
        (*i)++;
        while (*i < len && is_digit(s[*i])) {
            seen_digit = 1;
            if (!(d->mant == 0 && s[*i] == '0') && d->ndigits < 19) {
                d->mant = d->mant * 10 + (uint64_t)(s[*i] - '0');
                d->ndigits++;
            } else if (d->mant != 0) {
                d->ndigits++;
            }
            if (d->ndigits <= 19) d->exp10--;
            (*i)++;
        }
    }
    return seen_digit;
}

/* An exponent part at s[*i] ("e-5"), added to d->exp10; -1 if it has no
 * digits. */
static inline int scan_exponent(const char *s, size_t len, size_t *i, struct decimal *d)
{
    if (*i >= len || (s[*i] != 'e' && s[*i] != 'E')) return 0;
    (*i)++;
    int eneg = 0, e = 0, edigits = 0;
    if (*i < len && (s[*i] == '+' || s[*i] == '-')) {
        eneg = s[*i] == '-';
        (*i)++;
    }
    while (*i < len && is_digit(s[*i])) {
        if (e < 100000) e = e * 10 + (s[*i] - '0');
        edigits++;
        (*i)++;
    }
    if (edigits == 0) return -1;
    d->exp10 += eneg ? -e : e;
    return 0;
}

/* The double nearest d when one rounding makes it exactly; 0 if that
 * cannot be shown, and the caller falls back on strtod. */
static inline int fast_decimal(const struct decimal *d, double *out)
{
    /* Clinger's fast path: an exact significand times an exact power of ten
     * is one correctly rounded operation. */
    if (d->ndigits <= 19 && d->mant <= (UINT64_C(1) << 53) && d->exp10 >= -22 && d->exp10 <= 22) {
        double v = (double)d->mant;
        v = d->exp10 < 0 ? v / pow10_exact[-d->exp10] : v * pow10_exact[d->exp10];
        *out = d->neg ? -v : v;
        return 1;
    }
#if LDBL_MANT_DIG == 64
    /* x87 extended precision: a significand below 10^19 < 2^64 and 10^|e| for
     * |e| <= 27 are exact, so one extended operation rounds once to 64 bits
     * (error <= 1/2 ulp).  Rounding that to 53 bits gives the correctly
     * rounded double unless the 64-bit value lies on (or next to) a 53-bit
     * halfway point, which the 11 dropped bits show; those rare cases, and
     * results near the subnormal range, go to strtod. */
    if (d->ndigits <= 19 && d->exp10 >= -27 && d->exp10 <= 27 && d->mant != 0) {
        long double v = (long double)d->mant;
        long double p10 = 1.0L;
        for (int k = d->exp10 < 0 ? -d->exp10 : d->exp10; k > 0; k--)
            p10 *= 10.0L;
        v = d->exp10 < 0 ? v / p10 : v * p10;
        int bexp;
        long double frac = frexpl(v, &bexp);
        uint64_t bits = (uint64_t)ldexpl(frac, 64);
        unsigned low = (unsigned)(bits & 0x7ff);
        if (low < 0x3ff || low > 0x401) {
            double x = (double)v;
            *out = d->neg ? -x : x;
            return 1;
        }
    }
#endif
    return 0;
}

/* The C library's correctly rounded conversion of s[0..len), whose syntax
 * is already checked. */
static enum num_status slow_decimal(const char *s, size_t len, double *out)
{
    char stackbuf[128];
    char *buf = len < sizeof stackbuf ? stackbuf : malloc(len + 1);
    if (!buf) return NUM_RANGE;
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    double v = strtod_l(buf, &end, get_c_locale());
    int bad = end != buf + len;
    int range = errno == ERANGE && isinf(v);
    if (buf != stackbuf) free(buf);
    if (bad) return NUM_SYNTAX;
    if (range) return NUM_RANGE;
    *out = v;
    return NUM_OK;
}

enum num_status num_parse_double(const char *s, size_t len, double *out)
{
    if (len == 0) return NUM_EMPTY;
    /* Validate the syntax ourselves (strtod accepts hex, leading spaces, ...),
     * collecting the decimal significand for the fast paths. */
    size_t i = 0;
    struct decimal d = {0, 0, 0, 0};
    if (s[i] == '+' || s[i] == '-') {
        d.neg = s[i] == '-';
        i++;
    }
    if (!scan_significand(s, len, &i, &d)) return parse_special(s, len, out);
    if (scan_exponent(s, len, &i, &d) < 0 || i != len) return NUM_SYNTAX;
    if (fast_decimal(&d, out)) return NUM_OK;
    return slow_decimal(s, len, out);
}

enum num_status num_parse_int(const char *s, size_t len, long long *out)
{
    if (len == 0) return NUM_EMPTY;
    size_t i = 0;
    int neg = 0;
    if (s[0] == '+' || s[0] == '-') {
        neg = s[0] == '-';
        i++;
    }
    if (i == len) return NUM_SYNTAX;
    /* Accumulate as a negative number so that INT64_MIN fits. */
    long long v = 0;
    for (; i < len; i++) {
        if (!is_digit(s[i])) return NUM_SYNTAX;
        int d = s[i] - '0';
        if (v < (INT64_MIN + d) / 10) return NUM_RANGE;
        v = v * 10 - d;
    }
    if (!neg) {
        if (v == INT64_MIN) return NUM_RANGE;
        v = -v;
    }
    *out = v;
    return NUM_OK;
}

const char *num_status_str(enum num_status st)
{
    switch (st) {
    case NUM_OK: return "ok";
    case NUM_EMPTY: return "empty field";
    case NUM_SYNTAX: return "not a number";
    case NUM_RANGE: return "out of range";
    }
    return "?";
}

/* x's digits rounded from the 17 of d (a digit string, exponent *e10) to p,
 * in place; returns 0 if the dropped digits are exactly a half (then only
 * printf knows which way the true value rounds). */
static int round_digits(char *d, int p, int *e10)
{
    int half = d[p] == '5';
    for (int i = p + 1; i < 17 && half; i++)
        half = d[i] == '0';
    if (half) return 0;
    if (d[p] >= '5') {
        int i = p - 1;
        while (i >= 0 && d[i] == '9')
            d[i--] = '0';
        if (i < 0) { /* 9.99... -> 10.0 */
            memmove(d + 1, d, (size_t)p - 1);
            d[0] = '1';
            (*e10)++;
        } else {
            d[i]++;
        }
    }
    d[p] = 0;
    return 1;
}

/* %.pg of the p digits d (no trailing zeros kept) with exponent e10. */
static int format_g(char *buf, int neg, const char *d, int p, int e10)
{
    char *o = buf;
    if (neg) *o++ = '-';
    int last = p - 1;
    while (last > 0 && d[last] == '0')
        last--;
    if (e10 < -4 || e10 >= p) {
        *o++ = d[0];
        if (last > 0) {
            *o++ = '.';
            for (int i = 1; i <= last; i++)
                *o++ = d[i];
        }
        o += sprintf(o, "e%c%02d", e10 < 0 ? '-' : '+', e10 < 0 ? -e10 : e10);
    } else if (e10 >= 0) {
        for (int i = 0; i <= e10; i++)
            *o++ = d[i];
        if (last > e10) {
            *o++ = '.';
            for (int i = e10 + 1; i <= last; i++)
                *o++ = d[i];
        }
    } else {
        *o++ = '0';
        *o++ = '.';
        for (int i = 0; i < -e10 - 1; i++)
            *o++ = '0';
        for (int i = 0; i <= last; i++)
            *o++ = d[i];
    }
    *o = 0;
    return (int)(o - buf);
}

int num_format_double(double x, char *buf)
{
    if (isnan(x)) return (int)(strcpy(buf, "nan"), 3);
    if (isinf(x)) return x > 0 ? (int)(strcpy(buf, "inf"), 3) : (int)(strcpy(buf, "-inf"), 4);
    if (x == 0) /* keep the sign of -0, which reads back as -0 */
        return signbit(x) ? (int)(strcpy(buf, "-0"), 2) : (int)(strcpy(buf, "0"), 1);
    /* The shortest of %.15g, %.16g, %.17g that reads back as x.  One printf
     * gives the 17 correctly rounded digits; 15 and 16 are rounded from
     * them, which is exact unless the dropped digits are exactly a half
     * (then printf is asked). */
    locale_t old = uselocale(get_c_locale());
    char e17[NUM_BUFSIZE];
    snprintf(e17, sizeof e17, "%.16e", x);
    int neg = e17[0] == '-';
    const char *m = e17 + neg;
    char d17[18];
    d17[0] = m[0];
    memcpy(d17 + 1, m + 2, 16);
    d17[17] = 0;
    int e10 = atoi(m + 19); /* after "d.dddddddddddddddde" */
    int n = 0;
    for (int p = 15; p <= 17; p++) {
        char d[18];
        int e = e10;
        memcpy(d, d17, 18);
        if (p < 17 && !round_digits(d, p, &e))
            n = snprintf(buf, NUM_BUFSIZE, "%.*g", p, x);
        else
            n = format_g(buf, neg, d, p, e);
        double back;
        if (p == 17 || (num_parse_double(buf, (size_t)n, &back) == NUM_OK && back == x)) break;
    }
    uselocale(old);
    return n;
}

int num_parse_int_list(const char *s, long long *out, int max)
{
    int count = 0;
    const char *p = s;
    if (!*p) return -1;
    for (;;) {
        const char *end = p;
        while (*end && *end != ',')
            end++;
        /* item: a | a-b | a-b:step */
        const char *dash = NULL, *colon = NULL;
        for (const char *q = p + 1; q < end; q++) {
            if (*q == '-' && !dash)
                dash = q;
            else if (*q == ':' && dash && !colon)
                colon = q;
        }
        long long a, b, step = 1;
        if (!dash) {
            if (num_parse_int(p, (size_t)(end - p), &a) != NUM_OK) return -1;
            b = a;
        } else {
            const char *bend = colon ? colon : end;
            if (num_parse_int(p, (size_t)(dash - p), &a) != NUM_OK ||
                num_parse_int(dash + 1, (size_t)(bend - dash - 1), &b) != NUM_OK)
                return -1;
            if (colon &&
                (num_parse_int(colon + 1, (size_t)(end - colon - 1), &step) != NUM_OK || step <= 0))
                return -1;
            if (b < a) return -1;
        }
        for (long long v = a; v <= b; v += step) {
            if (count >= max) return -1;
            out[count++] = v;
        }
        if (!*end) break;
        p = end + 1;
    }
    return count;
}
