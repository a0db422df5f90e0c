#include "naca.h"

#include <ctype.h>
#include <math.h>
#include <string.h>

int naca4_parse(const char *designation, double *m, double *p, double *t, struct err *e)
{
    const char *s = designation;
    while (isspace((unsigned char)*s))
        s++;
    if (strncasecmp(s, "naca", 4) == 0) s += 4;
    while (isspace((unsigned char)*s) || *s == '-' || *s == '_')
        s++;
    if (strlen(s) != 4 || !isdigit((unsigned char)s[0]) || !isdigit((unsigned char)s[1]) ||
        !isdigit((unsigned char)s[2]) || !isdigit((unsigned char)s[3]))
        return err_set(e, "'%s' is not a NACA 4-digit airfoil", designation);
    *m = (s[0] - '0') / 100.0;
    *p = (s[1] - '0') / 10.0;
    *t = ((s[2] - '0') * 10 + (s[3] - '0')) / 100.0;
    if (*t <= 0) return err_set(e, "'%s': zero thickness", designation);
    if (*m > 0 && *p <= 0) return err_set(e, "'%s': camber without a camber position", designation);
    return 0;
}

/* Half thickness with the closed-trailing-edge coefficient (-0.1036). */
static double thickness(double t, double x)
{
    return 5 * t *
           (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
}

static void camber(double m, double p, double x, double *yc, double *slope)
{
    if (m == 0) {
        *yc = *slope = 0;
    } else if (x < p) {
        *yc = m / (p * p) * (2 * p * x - x * x);
        *slope = 2 * m / (p * p) * (p - x);
    } else {
        *yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
        *slope = 2 * m / ((1 - p) * (1 - p)) * (p - x);
    }
}

int naca4_coords(const char *designation, int n, double *x, double *y, struct err *e)
{
    double m, p, t;
    if (naca4_parse(designation, &m, &p, &t, e)) return -1;
    if (n < 21 || n % 2 == 0)
        return err_set(e, "NACA %s: %d points, need an odd number >= 21", designation, n);
    int half = (n - 1) / 2; /* intervals on each surface */
    for (int i = 0; i <= half; i++) {
        /* cosine clustering: xc from 1 (TE) to 0 (LE) on the upper surface */
        double xc = 0.5 * (1 + cos(M_PI * i / half));
        double yc, dy, th = thickness(t, xc);
        camber(m, p, xc, &yc, &dy);
        double a = atan(dy);
        /* upper: index i; lower: mirror index n - 1 - i */
        x[i] = xc - th * sin(a);
        y[i] = yc + th * cos(a);
        x[n - 1 - i] = xc + th * sin(a);
        y[n - 1 - i] = yc - th * cos(a);
    }
    /* exact closure: TE at (1, 0)... the camber line ends at (1, 0) */
    x[0] = x[n - 1] = 1;
    y[0] = y[n - 1] = 0;
    x[half] = y[half] = 0;
    return 0;
}
