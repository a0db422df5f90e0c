/* beamcase.h: what the tracer's tests share: a noise sphere made from a
 * function of direction, a scene written from text, and one call of the
 * field at a list of receivers. */
#ifndef BEAMCASE_H
#define BEAMCASE_H

#include "check.h"
#include "field.h"
#include "launch.h"
#include "profile.h"
#include "scene.h"

#include <complex.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* A sphere on a grid of step_deg from -90 to 90 in latitude, p = fn(d). */
static inline void case_sphere(struct sphere_grid *g, double step_deg,
                               double complex (*fn)(vec3 d, void *ctx), void *ctx)
{
    g->nlat = (int)lround(180 / step_deg) + 1;
    g->nlon = (int)lround(360 / step_deg);
    g->lat0 = -M_PI / 2, g->dlat = step_deg * M_PI / 180;
    g->lon0 = 0, g->dlon = 2 * M_PI / g->nlon;
    g->p = malloc((size_t)g->nlat * g->nlon * sizeof *g->p);
    for (int i = 0; i < g->nlat; i++)
        for (int j = 0; j < g->nlon; j++)
            g->p[i * g->nlon + j] =
                fn(frame_sphere_dir(g->lat0 + i * g->dlat, g->lon0 + j * g->dlon), ctx);
}

static inline double complex case_omni(vec3 d, void *ctx)
{
    (void)d;
    return *(const double *)ctx;
}

/* A profile of the given rows (z, T, wind_x, wind_y; wind NULL: still),
 * read from a scratch file; NULL on error (printed). */
static inline struct profile *case_profile(int n, const double *z, const double *T,
                                           const double *wx, const double *wy, double rh)
{
    char path[] = "/tmp/beamcase-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return NULL;
    FILE *f = fdopen(fd, "w");
    fprintf(f, "z_m,T_K,wind_x_mps,wind_y_mps,rh_pct\n");
    for (int i = 0; i < n; i++)
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%g\n", z[i], T[i], wx ? wx[i] : 0, wy ? wy[i] : 0, rh);
    fclose(f);
    struct err e;
    struct profile *p = profile_read(path, &e);
    if (!p) printf("# profile: %s\n", e.msg);
    unlink(path);
    return p;
}

/* Still air with c(z) = c0 + g z exactly at rows every 10 m from -1000 to
 * 2000 m (T = c^2 / (gamma R)), so that the spline's end effects are far
 * from where the rays run. */
static inline struct profile *case_linear_c(double c0, double g)
{
    enum { N = 301 };
    double z[N], T[N];
    for (int i = 0; i < N; i++) {
        z[i] = -1000 + 10.0 * i;
        double c = c0 + g * z[i];
        T[i] = c * c / (1.4 * 287.05);
    }
    return case_profile(N, z, T, NULL, NULL, 70);
}

/* A scene from text (written to a scratch file and loaded); NULL on error
 * (printed). */
static inline struct scene *case_scene(const char *text)
{
    char path[] = "/tmp/beamcase-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return NULL;
    FILE *f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
    struct err e;
    struct scene *s = scene_load(path, &e);
    if (!s) printf("# scene: %s\n", e.msg);
    unlink(path);
    return s;
}

struct case_run {
    double dtheta_deg, step_m, floor_dB, f_Hz, Rs;
    int reflections, incoherent;
    double V, gamma, heading; /* flight (rad), 0 for a still source */
};

static inline struct case_run case_defaults(void)
{
    struct case_run c = {2, 0, -200, 100, 1, 3, 0, 0, 0, 0};
    return c;
}

/* The field of one sphere at src over the receivers p[0..n): the rms phasor
 * (or mean square, incoherent) of each in out. */
static inline int case_field(const struct scene *sc, const struct profile *atm,
                             const struct sphere_grid *g, vec3 src, const vec3 *p, int n,
                             const struct case_run *c, double complex *out, struct field_stats *st)
{
    const struct sphere_grid *grids[1] = {g};
    double f = c->f_Hz;
    struct field_source fs = {src, c->heading, c->gamma, c->V, c->Rs, 1, grids, &f};
    struct field_opts o = {c->dtheta_deg * M_PI / 180,
                           fmin(1.0, c->Rs),
                           c->step_m,
                           c->reflections,
                           c->incoherent,
                           20e-6 * pow(10, c->floor_dB / 20),
                           NULL,
                           NULL};
    struct field_stats st0;
    struct err e;
    if (field_compute(sc, atm, p, n, &fs, &o, out, st ? st : &st0, &e)) {
        printf("# field: %s\n", e.msg);
        return -1;
    }
    return 0;
}

static inline double case_spl(double complex p, int incoherent)
{
    double prms = incoherent ? sqrt(creal(p)) : cabs(p);
    return 20 * log10(prms / 20e-6);
}

/* The largest level difference between the field on 1 and on 2 threads
 * (n <= 64 receivers). */
static inline double case_threads(const struct scene *sc, const struct profile *atm,
                                  const struct sphere_grid *g, vec3 src, const vec3 *p, int n,
                                  const struct case_run *c)
{
    double complex a[64], b[64];
    omp_set_num_threads(1);
    case_field(sc, atm, g, src, p, n, c, a, NULL);
    omp_set_num_threads(2);
    case_field(sc, atm, g, src, p, n, c, b, NULL);
    double d = 0;
    for (int i = 0; i < n; i++)
        d = fmax(d, fabs(case_spl(a[i], 0) - case_spl(b[i], 0)));
    return d;
}

#endif
