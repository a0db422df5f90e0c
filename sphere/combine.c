/* combine: sums and differences of spheres.  See combine.h. */
#include "combine.h"

#include "weight.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void grid_desc(const struct sph *s, char *buf, size_t size)
{
    snprintf(buf, size, "grid %g x %g deg at radius %g m", 180.0 / (s->nlat - 1), 360.0 / s->nlon,
             s->radius_m);
}

/* b must fit a: same grid and radius. */
static int check_fit(const struct sph *a, const struct sph *b, struct err *e)
{
    if (sph_same_grid(a, b)) return 0;
    char ga[96], gb[96];
    grid_desc(a, ga, sizeof ga);
    grid_desc(b, gb, sizeof gb);
    return err_set(e,
                   "%s:%ld: source '%s', harmonic %lld: %s, where %s:%ld has %s (sphere "
                   "resample makes them match)",
                   b->file, b->line, b->source, b->m, gb, a->file, a->line, ga);
}

int sum_spheres(struct sph *out, const struct sph *const *in, int n, int coherent, const char *name,
                struct err *e)
{
    int spla = 1;
    for (int i = 0; i < n; i++) {
        if (check_fit(in[0], in[i], e)) return -1;
        if (coherent && !in[i]->pre)
            return err_set(e,
                           "%s:%ld: source '%s', harmonic %lld has no phase (p_re_Pa, "
                           "p_im_Pa): only an incoherent sum is possible",
                           in[i]->file, in[i]->line, in[i]->source, in[i]->m);
        if (coherent && fabs(in[i]->f_Hz - in[0]->f_Hz) > 1e-9 * in[0]->f_Hz)
            return err_set(e,
                           "%s:%ld: source '%s', harmonic %lld is at %g Hz, %s:%ld at %g Hz: "
                           "a coherent sum needs one frequency",
                           in[i]->file, in[i]->line, in[i]->source, in[i]->m, in[i]->f_Hz,
                           in[0]->file, in[0]->line, in[0]->f_Hz);
        spla &= in[i]->spla != NULL;
    }
    *out = *in[0];
    snprintf(out->source, sizeof out->source, "%s", name);
    sph_alloc(out, in[0]->nlat, in[0]->nlon, coherent, spla, 0);
    size_t nd = sph_ndir(out);
    double *acc = spla ? err_xrealloc(NULL, (size_t)n * sizeof *acc) : NULL;
    for (size_t k = 0; k < nd; k++) {
        if (coherent) {
            double complex P = 0;
            for (int i = 0; i < n; i++)
                P += in[i]->pre[k] + I * in[i]->pim[k];
            out->pre[k] = creal(P);
            out->pim[k] = cimag(P);
            out->p[k] = cabs(P);
        } else {
            double p2 = 0;
            for (int i = 0; i < n; i++)
                p2 += in[i]->p[k] * in[i]->p[k];
            out->p[k] = sqrt(p2);
        }
        if (spla && coherent) {
            /* one frequency, one weighting */
            out->spla[k] = db_from_prms(out->p[k]) + weight_a_dB(out->f_Hz);
        } else if (spla) {
            for (int i = 0; i < n; i++)
                acc[i] = in[i]->spla[k];
            out->spla[k] = db_sum(acc, (size_t)n);
        }
    }
    free(acc);
    return 0;
}

int diff_spheres(struct sph *out, const struct sph *a, const struct sph *b, enum sph_value v,
                 struct err *e)
{
    if (check_fit(a, b, e)) return -1;
    size_t nd = sph_ndir(a);
    double *La = err_xrealloc(NULL, nd * sizeof *La), *Lb = err_xrealloc(NULL, nd * sizeof *Lb);
    if (sph_levels(a, v, La, e) || sph_levels(b, v, Lb, e)) {
        free(La);
        free(Lb);
        return -1;
    }
    sph_copy(out, a);
    free(out->delta);
    out->delta = err_xrealloc(NULL, nd * sizeof *out->delta);
    for (size_t k = 0; k < nd; k++)
        out->delta[k] = La[k] - Lb[k]; /* -inf - -inf is nan: no level on either side */
    free(La);
    free(Lb);
    return 0;
}
