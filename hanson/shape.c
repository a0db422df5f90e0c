#include "shape.h"

#include "bessel.h"
#include "rec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DK 0.01
#define NPTS_NAMED 801

/* One segment [a, b] of a linear f times e^(i k x), exactly: with
 * E = e^(i k x), the integral of E is E / (i k) and that of (x - a) E is
 * (x - a) E / (i k) + E / k^2; Simpson's rule where k h is small (the closed
 * form cancels there; Simpson's error is then below 1e-13 of the segment). */
static double complex segment(double a, double b, double fa, double fb, double k)
{
    double h = b - a;
    if (fabs(k * h) < 1e-2) {
        double m = (a + b) / 2, fm = (fa + fb) / 2;
        return h / 6 * (fa * cexp(I * k * a) + 4 * fm * cexp(I * k * m) + fb * cexp(I * k * b));
    }
    double complex Ea = cexp(I * k * a), Eb = cexp(I * k * b), ik = I * k;
    return fa * (Eb - Ea) / ik + (fb - fa) / h * (h * Eb / ik + (Eb - Ea) / (k * k));
}

double complex shape_transform_pl(int np, const double *x, const double *f, double k)
{
    double complex sum = 0;
    for (int i = 0; i + 1 < np; i++)
        sum += segment(x[i], x[i + 1], f[i], f[i + 1], k);
    return sum;
}

double complex shape_flatplate_psi(double k)
{
    return bessel_j(0, k / 2) - I * bessel_j(1, k / 2);
}

/* NACA 4-digit thickness over its maximum, at xi from the leading edge
 * (closed trailing edge: the last coefficient -0.1036). */
static double naca_thickness(double xi)
{
    double t = 0.2969 * sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
               0.1036 * xi * xi * xi * xi;
    return 10 * t; /* the full thickness of a section of t / c = 1 (maximum ~1 at 0.3) */
}

/* Points of a named shape, clustered at both edges (xi = (1 - cos u) / 2). */
static void named_points(const char *name, double *x, double *f)
{
    for (int i = 0; i < NPTS_NAMED; i++) {
        double xi = (1 - cos(M_PI * i / (NPTS_NAMED - 1))) / 2;
        x[i] = xi - 0.5;
        if (strcmp(name, "naca") == 0)
            f[i] = naca_thickness(xi);
        else if (strcmp(name, "parabolic") == 0)
            f[i] = 1 - 4 * x[i] * x[i];
        else /* uniform */
            f[i] = 1;
    }
}

/* A table file: x_c (0 .. 1) and f. */
static int read_points(const char *path, int *np, double **x, double **f, struct err *e)
{
    struct rec_reader *r = rec_open_path(path, NULL, 0, e);
    if (!r) return -1;
    int hx, hf, cap = 0, st;
    *np = 0, *x = *f = NULL;
    if (rec_bind(r, "x_c", "", REC_FLOAT64, REC_REQUIRED, &hx, e) ||
        rec_bind(r, "f", "", REC_FLOAT64, REC_REQUIRED, &hf, e)) {
        rec_close(r);
        return -1;
    }
    while ((st = rec_next(r, e)) > 0) {
        double xc = rec_num(r, hx), fv = rec_num(r, hf);
        if (!(xc >= 0 && xc <= 1) || (*np && !(xc > (*x)[*np - 1] + 0.5)) || !(fv >= 0) ||
            !isfinite(fv)) {
            err_set(e, "%s:%ld: x_c must increase within [0, 1] and f be finite and >= 0",
                    rec_filename(r), rec_line(r));
            st = -1;
            break;
        }
        if (*np == cap) {
            cap = cap ? 2 * cap : 64;
            *x = err_xrealloc(*x, sizeof(double) * cap);
            *f = err_xrealloc(*f, sizeof(double) * cap);
        }
        (*x)[*np] = xc - 0.5, (*f)[*np] = fv;
        (*np)++;
    }
    if (st == 0 && *np < 2) {
        err_set(e, "%s: a shape needs at least two points", rec_filename(r));
        st = -1;
    }
    rec_close(r);
    if (st < 0) {
        free(*x), free(*f);
        *x = *f = NULL;
        return -1;
    }
    return 0;
}

int shape_build(struct hanson_shape *s, const char *spec, int kind, double kmax, struct err *e)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", spec);
    s->dk = DK;
    s->n = (int)ceil(kmax / DK) + 2;
    s->psi = err_xrealloc(NULL, sizeof *s->psi * s->n);
    int flat = kind == 'L' && strcmp(spec, "flatplate") == 0;
    int named = (kind == 'V' && (!strcmp(spec, "parabolic") || !strcmp(spec, "naca"))) ||
                (kind == 'L' && !strcmp(spec, "uniform"));
    int np = 0;
    double *x = NULL, *f = NULL;
    if (named) {
        np = NPTS_NAMED;
        x = err_xrealloc(NULL, sizeof(double) * np), f = err_xrealloc(NULL, sizeof(double) * np);
        named_points(spec, x, f);
    } else if (!flat && read_points(spec, &np, &x, &f, e)) {
        shape_free(s);
        return -1;
    }
    if (!flat) {
        /* normalise: thickness to a maximum of 1, loading to an area of 1 */
        double norm = 0;
        for (int i = 0; i < np; i++)
            norm = kind == 'V' ? fmax(norm, f[i]) : norm;
        if (kind == 'L') norm = creal(shape_transform_pl(np, x, f, 0));
        if (!(norm > 0)) {
            err_set(e, "%s: the shape is zero everywhere", spec);
            free(x), free(f), shape_free(s);
            return -1;
        }
        for (int i = 0; i < np; i++)
            f[i] /= norm;
    }
    for (int i = 0; i < s->n; i++)
        s->psi[i] = flat ? shape_flatplate_psi(i * DK) : shape_transform_pl(np, x, f, i * DK);
    free(x), free(f);
    return 0;
}

double complex shape_psi(const struct hanson_shape *s, double k)
{
    if (k < 0) return conj(shape_psi(s, -k));
    double u = k / s->dk;
    int i = (int)u;
    if (!(i + 1 < s->n)) return NAN;
    double w = u - i;
    return (1 - w) * s->psi[i] + w * s->psi[i + 1];
}

void shape_free(struct hanson_shape *s)
{
    free(s->psi);
    s->psi = NULL;
    s->n = 0;
}
