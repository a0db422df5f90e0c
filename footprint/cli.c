/* cli: option arguments.  See cli.h. */
#include "cli.h"

#include "num.h"

#include <math.h>
#include <string.h>

/* The numbers of s separated by sep: up to max, all finite; the count or -1. */
static int numbers(const char *s, char sep, double *out, int max)
{
    int n = 0;
    for (const char *p = s;; n++) {
        const char *q = strchr(p, sep);
        size_t len = q ? (size_t)(q - p) : strlen(p);
        if (n == max || num_parse_double(p, len, &out[n]) != NUM_OK || !isfinite(out[n])) return -1;
        if (!q) return n + 1;
        p = q + 1;
    }
}

int cli_levels(const char *s, double *out, int max)
{
    return numbers(s, ',', out, max);
}

int cli_window(const char *s, double v[4])
{
    if (numbers(s, ':', v, 4) != 4 || !(v[0] < v[1]) || !(v[2] < v[3])) return -1;
    return 0;
}
