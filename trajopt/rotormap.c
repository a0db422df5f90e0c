#include "rotormap.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The interpolation operator of one axis: A ((n + 2) x n, row-major), the
 * B-spline coefficients c_{-1..n} = A y of the data y_0..y_{n-1} under the
 * not-a-knot ends.  M c = (y, 0, 0) is solved for the n unit vectors at once
 * by Gaussian elimination with partial pivoting (n is a few tens). */
static int axis_operator(int n, double *A, struct err *e)
{
    int m = n + 2, w = m + n; /* the augmented matrix [M | I_n; 0] */
    double *M = calloc((size_t)m * w, sizeof(double));
    if (!M) return err_set(e, "out of memory for a rotor map axis of %d nodes", n);
    for (int j = 0; j < n; j++) {
        M[j * w + j] = 1.0 / 6, M[j * w + j + 1] = 4.0 / 6, M[j * w + j + 2] = 1.0 / 6;
        M[j * w + m + j] = 1;
    }
    /* fourth differences of c at the first and last five coefficients */
    static const double d4[5] = {-1, 4, -6, 4, -1};
    for (int k = 0; k < 5; k++) {
        M[n * w + k] = d4[k];
        M[(n + 1) * w + n - 3 + k] = d4[k];
    }
    for (int col = 0; col < m; col++) {
        int piv = col;
        for (int r = col + 1; r < m; r++)
            if (fabs(M[r * w + col]) > fabs(M[piv * w + col])) piv = r;
        if (fabs(M[piv * w + col]) < 1e-12) {
            free(M);
            return err_set(e, "the spline system of an axis of %d nodes is singular", n);
        }
        if (piv != col)
            for (int k = 0; k < w; k++) {
                double t = M[col * w + k];
                M[col * w + k] = M[piv * w + k];
                M[piv * w + k] = t;
            }
        double d = M[col * w + col];
        for (int k = 0; k < w; k++)
            M[col * w + k] /= d;
        for (int r = 0; r < m; r++) {
            double f = M[r * w + col];
            if (r == col || f == 0) continue;
            for (int k = 0; k < w; k++)
                M[r * w + k] -= f * M[col * w + k];
        }
    }
    for (int r = 0; r < m; r++)
        memcpy(A + (size_t)r * n, M + (size_t)r * w + m, sizeof(double) * n);
    free(M);
    return 0;
}

/* Applies A (an axis of n nodes) along the middle index of in[outer][n][inner]
 * into out[outer][n + 2][inner]. */
static void apply_axis(const double *A, int n, int outer, int inner, const double *in, double *out)
{
    for (int o = 0; o < outer; o++)
        for (int r = 0; r < n + 2; r++) {
            double *dst = out + ((size_t)o * (n + 2) + r) * inner;
            for (int k = 0; k < inner; k++)
                dst[k] = 0;
            for (int j = 0; j < n; j++) {
                double a = A[(size_t)r * n + j];
                const double *src = in + ((size_t)o * n + j) * inner;
                for (int k = 0; k < inner; k++)
                    dst[k] += a * src[k];
            }
        }
}

void rotormap_free(struct rotormap *m)
{
    free(m->coef);
    memset(m, 0, sizeof *m);
}

int rotormap_fit(struct rotormap *m, const struct rotormap_axis data[RMAP_DIM], int mirror_u,
                 int nf, const double *values, struct err *e)
{
    memset(m, 0, sizeof *m);
    static const char *const nm[RMAP_DIM] = {"u", "w", "ct"};
    for (int a = 0; a < RMAP_DIM; a++)
        if (data[a].n < 4 || !(data[a].h > 0) || !isfinite(data[a].lo))
            return err_set(e, "the %s axis needs at least 4 evenly spaced values (%d, step %g)",
                           nm[a], data[a].n, data[a].h);
    if (nf < 1) return err_set(e, "a rotor map needs at least one field");
    int n0 = data[RMAP_U].n, n1 = data[RMAP_W].n, n2 = data[RMAP_CT].n, shift = 0;
    double h0 = data[RMAP_U].h;
    m->ax[RMAP_U] = data[RMAP_U];
    if (mirror_u) {
        /* nodes -u_{n-1} .. -u_0 (u_0 = h/2) or -u_{n-1} .. -u_1 (u_0 = 0), then u */
        if (fabs(data[RMAP_U].lo) <= 1e-6 * h0)
            shift = n0 - 1;
        else if (fabs(data[RMAP_U].lo - h0 / 2) <= 1e-6 * h0)
            shift = n0;
        else
            return err_set(e,
                           "the u axis starts at %g, not at 0 or half its step %g: it cannot "
                           "be mirrored to negative u",
                           data[RMAP_U].lo, h0);
        m->ax[RMAP_U].n = n0 + shift;
        m->ax[RMAP_U].lo = data[RMAP_U].lo - shift * h0;
    }
    m->ax[RMAP_W] = data[RMAP_W];
    m->ax[RMAP_CT] = data[RMAP_CT];
    for (int a = 0; a < RMAP_DIM; a++) {
        m->box_lo[a] = data[a].lo;
        m->box_hi[a] = data[a].lo + (data[a].n - 1) * data[a].h;
    }
    if (mirror_u) m->box_lo[RMAP_U] = -m->box_hi[RMAP_U];
    int N0 = m->ax[RMAP_U].n;
    size_t cell = (size_t)(N0 + 2) * (n1 + 2) * (n2 + 2);
    double *A0 = malloc(sizeof(double) * (N0 + 2) * N0);
    double *A1 = malloc(sizeof(double) * (n1 + 2) * n1);
    double *A2 = malloc(sizeof(double) * (n2 + 2) * n2);
    double *y = malloc(sizeof(double) * N0 * n1 * n2);
    double *t2 = malloc(sizeof(double) * N0 * n1 * (n2 + 2));
    double *t1 = malloc(sizeof(double) * N0 * (n1 + 2) * (n2 + 2));
    m->coef = malloc(sizeof(double) * cell * nf);
    int rc = 0;
    if (!A0 || !A1 || !A2 || !y || !t2 || !t1 || !m->coef)
        rc = err_set(e, "out of memory for a rotor map of %d x %d x %d", N0, n1, n2);
    else if (axis_operator(N0, A0, e) || axis_operator(n1, A1, e) || axis_operator(n2, A2, e))
        rc = -1;
    for (int f = 0; !rc && f < nf; f++) {
        for (int i = 0; i < N0; i++) {
            /* mirrored node i is data node |i - shift| (u_0 = 0) or the one
             * at the same |u| (u_0 = h/2) */
            int src = i;
            if (mirror_u) src = i >= shift ? i - shift : (shift == n0 ? shift - 1 - i : shift - i);
            memcpy(y + (size_t)i * n1 * n2, values + ((size_t)f * n0 + src) * n1 * n2,
                   sizeof(double) * n1 * n2);
        }
        apply_axis(A2, n2, N0 * n1, 1, y, t2);
        apply_axis(A1, n1, N0, n2 + 2, t2, t1);
        apply_axis(A0, N0, 1, (n1 + 2) * (n2 + 2), t1, m->coef + f * cell);
    }
    m->nf = nf;
    free(A0), free(A1), free(A2), free(y), free(t2), free(t1);
    if (rc) rotormap_free(m);
    return rc;
}

/* The piece of axis a at x (the end pieces continued beyond the grid) and
 * the weights of its four coefficients, with their first and second
 * derivatives in x.  Returns the index of the first coefficient. */
static int basis(const struct rotormap_axis *a, double x, double b[4], double d1[4], double d2[4])
{
    double s = (x - a->lo) / a->h;
    double fl = floor(s);
    int k = fl < 0 ? 0 : fl > a->n - 2 ? a->n - 2 : (int)fl;
    double t = s - k, u = 1 - t, t2 = t * t, ih = 1 / a->h;
    b[0] = u * u * u / 6;
    b[1] = (3 * t2 * t - 6 * t2 + 4) / 6;
    b[2] = (-3 * t2 * t + 3 * t2 + 3 * t + 1) / 6;
    b[3] = t2 * t / 6;
    d1[0] = -u * u / 2 * ih;
    d1[1] = (3 * t2 - 4 * t) / 2 * ih;
    d1[2] = (-3 * t2 + 2 * t + 1) / 2 * ih;
    d1[3] = t2 / 2 * ih;
    d2[0] = u * ih * ih;
    d2[1] = (3 * t - 2) * ih * ih;
    d2[2] = (1 - 3 * t) * ih * ih;
    d2[3] = t * ih * ih;
    return k; /* piece k uses c_{k-1} .. c_{k+2}, stored from index 0 = c_{-1} */
}

void rotormap_eval(const struct rotormap *m, int f, const double x[RMAP_DIM], double *v,
                   double g[RMAP_DIM], double H[RMAP_DIM][RMAP_DIM])
{
    if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2]) || f < 0 || f >= m->nf) {
        *v = NAN;
        for (int a = 0; a < RMAP_DIM; a++) {
            if (g) g[a] = NAN;
            for (int b = 0; H && b < RMAP_DIM; b++)
                H[a][b] = NAN;
        }
        return;
    }
    double B[RMAP_DIM][3][4]; /* per axis: weights, first, second derivatives */
    int k[RMAP_DIM];
    for (int a = 0; a < RMAP_DIM; a++)
        k[a] = basis(&m->ax[a], x[a], B[a][0], B[a][1], B[a][2]);
    int n1 = m->ax[1].n + 2, n2 = m->ax[2].n + 2;
    const double *c = m->coef + (size_t)f * (m->ax[0].n + 2) * n1 * n2;
    /* sums S[p][q][r] = sum c B0^(p) B1^(q) B2^(r), derivative orders p + q + r <= 2 */
    double S[3][3][3] = {{{0}}};
    int need = H ? 2 : g ? 1 : 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            const double *row = c + ((size_t)(k[0] + i) * n1 + k[1] + j) * n2 + k[2];
            double r0 = 0, r1 = 0, r2 = 0; /* along ct: value, d, d2 */
            for (int l = 0; l < 4; l++) {
                r0 += row[l] * B[2][0][l];
                r1 += row[l] * B[2][1][l];
                r2 += row[l] * B[2][2][l];
            }
            const double r[3] = {r0, r1, r2};
            for (int p = 0; p <= need; p++)
                for (int q = 0; p + q <= need; q++)
                    for (int s = 0; p + q + s <= need; s++)
                        S[p][q][s] += B[0][p][i] * B[1][q][j] * r[s];
        }
    *v = S[0][0][0];
    if (g) {
        g[0] = S[1][0][0];
        g[1] = S[0][1][0];
        g[2] = S[0][0][1];
    }
    if (H) {
        H[0][0] = S[2][0][0];
        H[1][1] = S[0][2][0];
        H[2][2] = S[0][0][2];
        H[0][1] = H[1][0] = S[1][1][0];
        H[0][2] = H[2][0] = S[1][0][1];
        H[1][2] = H[2][1] = S[0][1][1];
    }
}

double rotormap_outside(const struct rotormap *m, const double x[RMAP_DIM], int *axis)
{
    double worst = 0;
    *axis = -1;
    for (int a = 0; a < RMAP_DIM; a++) {
        double d = fmax(m->box_lo[a] - x[a], x[a] - m->box_hi[a]);
        if (!(d <= 0) && d / m->ax[a].h > worst) {
            worst = d / m->ax[a].h;
            *axis = a;
        }
    }
    return worst;
}
