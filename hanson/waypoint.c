/* waypoint: one waypoint's amplitudes, rotor by rotor and observer by
 * observer, the observers shared out among the threads. */
#include "waypoint.h"

#include "geometry.h"
#include "kernel.h"
#include "shape.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int hanson_check(const struct waypoint *wp, int nm, const int *m, struct err *e)
{
    for (int i = 0; i < wp->nrot; i++) {
        const struct rotor_block *b = &wp->rot[i];
        for (int mi = 0; mi < nm; mi++)
            if (m[mi] * b->B + b->K >= HANSON_MAX_ORDER)
                return err_set(e,
                               "%s:%ld: rotor '%s': harmonic %d of %d blades with K = %d: "
                               "m B + K must stay below %d",
                               wp->file, b->line, b->name, m[mi], b->B, b->K, HANSON_MAX_ORDER);
        for (int s = 0; s < b->n; s++)
            for (int k = 1; k <= b->K; k++)
                if (!b->have[s * LOADS_NK + k])
                    return err_set(e,
                                   "%s: waypoint %lld, rotor '%s', station %d lacks harmonic "
                                   "%d (K = %d)",
                                   wp->file, wp->wp, b->name, s, k, b->K);
    }
    return 0;
}

double hanson_waypoint_work(const struct waypoint *wp, int nm, const int *m)
{
    double est = 0;
    for (int i = 0; i < wp->nrot; i++)
        est += hanson_work(wp->rot[i].B, wp->rot[i].K, wp->rot[i].n, nm, m);
    return est;
}

/* The kernel's stations of every rotor, one array: rotor i's from st[i],
 * radii over R, chord over 2 R, the loads in place. */
static struct hanson_station *stations(const struct waypoint *wp, const struct hanson_station **st)
{
    size_t n = 0;
    for (int i = 0; i < wp->nrot; i++)
        n += (size_t)wp->rot[i].n;
    struct hanson_station *all = err_xrealloc(NULL, sizeof *all * (n ? n : 1)), *p = all;
    for (int i = 0; i < wp->nrot; i++) {
        const struct rotor_block *b = &wp->rot[i];
        st[i] = p;
        for (int s = 0; s < b->n; s++)
            *p++ = (struct hanson_station){b->r[s] / b->R,           b->dr[s] / b->R,
                                           b->chord[s] / (2 * b->R), b->tc[s],
                                           b->fx + s * LOADS_NK,     b->fphi + s * LOADS_NK};
    }
    return all;
}

/* The chordwise shapes other than the kernel's closed forms, tabulated up
 * to the largest |kx| of this waypoint, 2 B_D ((m B + K) / z + m B M_T /
 * (1 - M)), with 5 % to spare: shapes[j] NULL for a closed form, else
 * &tab[j] (shape_free it). */
static int build_shapes(const struct waypoint *wp, const struct hanson_plan *p,
                        struct hanson_shape *tab, const struct hanson_shape **shapes, struct err *e)
{
    const char *spec[2] = {p->thickness, p->loading};
    shapes[0] = shapes[1] = NULL;
    for (int j = 0; j < 2; j++) {
        if (!spec[j] || !strcmp(spec[j], j ? "uniform" : "parabolic")) continue;
        double kmax = 1, M = wp->V / wp->c;
        for (int i = 0; i < wp->nrot; i++) {
            const struct rotor_block *b = &wp->rot[i];
            double MT = b->omega * b->R / wp->c;
            for (int s = 0; s < b->n; s++)
                for (int mi = 0; mi < p->nm; mi++) {
                    double mB = (double)p->m[mi] * b->B;
                    kmax = fmax(kmax, b->chord[s] / b->R *
                                          ((mB + b->K) * b->R / b->r[s] + mB * MT / (1 - M)));
                }
        }
        if (shape_build(&tab[j], spec[j], j ? 'L' : 'V', 1.05 * kmax, e)) return -1;
        shapes[j] = &tab[j];
    }
    return 0;
}

int hanson_waypoint(const struct waypoint *wp, const struct observers *ob,
                    const struct hanson_plan *plan, hanson_progress_fn progress, void *ctx,
                    struct hanson_amps *a, struct err *e)
{
    const int nm = plan->nm, ndir = ob->n, nr = wp->nrot;
    struct hanson_shape tab[2];
    const struct hanson_shape *shapes[2];
    if (build_shapes(wp, plan, tab, shapes, e)) {
        if (shapes[0]) shape_free(&tab[0]);
        return -1;
    }
    const struct hanson_station **st = err_xrealloc(NULL, sizeof *st * (nr ? nr : 1));
    struct hanson_station *all = stations(wp, st);
    struct flight_state fs = {wp->pitch * M_PI / 180, wp->gamma * M_PI / 180, wp->V, wp->c};
    vec3 *hubs = err_xrealloc(NULL, sizeof *hubs * (nr ? nr : 1)); /* heading frame */
    for (int i = 0; i < nr; i++)
        hubs[i] = hub_in_heading(fs.pitch_rad, wp->rot[i].hx, wp->rot[i].hy, wp->rot[i].hz);
    size_t ncell = (size_t)ndir * nr * nm;
    *a = (struct hanson_amps){nm, ndir, nr, err_xrealloc(NULL, sizeof *a->PV * ncell),
                              err_xrealloc(NULL, sizeof *a->PL * ncell)};
    double complex *PV = a->PV, *PL = a->PL;
    int bad = 0;
    long ndone = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(| : bad)
    for (int q = 0; q < ndir; q++) {
        for (int i = 0; i < nr; i++) {
            const struct rotor_block *b = &wp->rot[i];
            struct hanson_observer o;
            double ca;
            if (observe(&fs, hubs[i], b->spin, ob->mic[q], &o, &ca)) {
                bad = 1;
                continue;
            }
            struct hanson_rotor hr = {.B = b->B,
                                      .R_m = b->R,
                                      .omega_radps = b->omega,
                                      .c0_mps = wp->c,
                                      .rho0_kgpm3 = wp->rho,
                                      .M = wp->V / wp->c,
                                      .cos_alpha = ca,
                                      .K = b->K,
                                      .conj_loads = b->spin < 0,
                                      .n = b->n,
                                      .st = st[i],
                                      .thickness = shapes[0],
                                      .loading = shapes[1]};
            double complex CL[HANSON_MAX_M], CV[HANSON_MAX_M];
            hanson_harmonics(&hr, &o, nm, plan->m, CL, CV);
            for (int mi = 0; mi < nm; mi++) {
                size_t c = ((size_t)mi * ndir + q) * nr + i;
                PV[c] = sqrt(2) * CV[mi], PL[c] = sqrt(2) * CL[mi];
            }
        }
        if (progress) {
            long d;
#pragma omp atomic capture
            d = ++ndone;
#pragma omp critical(hanson_progress)
            progress(ctx, d, ndir);
        }
    }
    if (progress) progress(ctx, ndir, ndir);
    free(hubs), free(all), free(st);
    for (int j = 0; j < 2; j++)
        if (shapes[j]) shape_free(&tab[j]);
    if (bad) hanson_amps_free(a);
    return bad ? HANSON_ON_HUB : 0;
}

void hanson_amps_free(struct hanson_amps *a)
{
    free(a->PV), free(a->PL);
    memset(a, 0, sizeof *a);
}
