/* reduce: A-weighting and overall levels.  See reduce.h. */
#include "reduce.h"

#include "combine.h"
#include "weight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int weight_sphere(struct sph *s, struct err *e)
{
    if (s->m == 0) {
        if (!s->spla)
            return err_set(e,
                           "%s:%ld: source '%s': an overall level (m = 0) without spla_dBA "
                           "cannot be weighted (weight the harmonics, then sum them)",
                           s->file, s->line, s->source);
        return 0;
    }
    size_t n = sph_ndir(s);
    double A = weight_a_dB(s->f_Hz);
    if (!s->spla) s->spla = err_xrealloc(NULL, n * sizeof *s->spla);
    for (size_t k = 0; k < n; k++)
        s->spla[k] = db_from_prms(s->p[k]) + A;
    return 0;
}

int overall_spheres(struct sph *out, const struct sph *const *in, int n, struct err *e)
{
    for (int i = 0; i < n; i++) {
        if (in[i]->m == 0)
            return err_set(e, "%s:%ld: source '%s' is already an overall level (m = 0)",
                           in[i]->file, in[i]->line, in[i]->source);
        for (int j = 0; j < i; j++)
            if (in[j]->m == in[i]->m)
                return err_set(e, "%s:%ld: source '%s' has harmonic %lld twice", in[i]->file,
                               in[i]->line, in[i]->source, in[i]->m);
        if (!sph_same_grid(in[0], in[i])) {
            char ga[96], gb[96];
            grid_desc(in[0], ga, sizeof ga);
            grid_desc(in[i], gb, sizeof gb);
            return err_set(e, "%s:%ld: source '%s', harmonic %lld: %s, where harmonic %lld has %s",
                           in[i]->file, in[i]->line, in[i]->source, in[i]->m, gb, in[0]->m, ga);
        }
    }
    *out = *in[0];
    out->m = 0;
    out->f_Hz = 0;
    sph_alloc(out, in[0]->nlat, in[0]->nlon, 0, 1, 0);
    size_t nd = sph_ndir(out);
    double *A = err_xrealloc(NULL, (size_t)n * sizeof *A),
           *L = err_xrealloc(NULL, (size_t)n * sizeof *L);
    for (int i = 0; i < n; i++)
        A[i] = weight_a_dB(in[i]->f_Hz);
    for (size_t k = 0; k < nd; k++) {
        double p2 = 0;
        for (int i = 0; i < n; i++) {
            p2 += in[i]->p[k] * in[i]->p[k];
            L[i] = db_from_prms(in[i]->p[k]) + A[i];
        }
        out->p[k] = sqrt(p2);
        out->spla[k] = db_sum(L, (size_t)n);
    }
    free(A);
    free(L);
    return 0;
}
