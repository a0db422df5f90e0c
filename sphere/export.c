/* export: NoiseModelling and hemisphere tables.  See export.h. */
#include "export.h"

#include "err.h"
#include "num.h"
#include "render.h"
#include "weight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *nominal[] = {"10",   "12.5", "16",    "20",    "25",    "31.5", "40",
                                "50",   "63",   "80",    "100",   "125",   "160",  "200",
                                "250",  "315",  "400",   "500",   "630",   "800",  "1000",
                                "1250", "1600", "2000",  "2500",  "3150",  "4000", "5000",
                                "6300", "8000", "10000", "12500", "16000", "20000"};

int band_index(double f_Hz, int third)
{
    double per = third ? 10 : 10.0 / 3; /* bands per decade */
    /* f in (fc 10^(-1/(2 per)), fc 10^(1/(2 per))]: the upper edge belongs */
    double x = per * log10(f_Hz / 1000);
    return (int)ceil(x - 0.5 - 1e-12);
}

const char *band_nominal(int n)
{
    return n >= -20 && n <= 13 ? nominal[n + 20] : NULL;
}

static void put_num(FILE *fp, double v)
{
    char buf[NUM_BUFSIZE];
    num_format_double(v, buf);
    fputs(buf, fp);
}

/* NoiseModelling's octave bands: 63 Hz (n = -4) .. 8 kHz (n = 3). */
enum { NM_LO = -4, NM_HI = 3, NM_N = 8 };

/* The octave band (index 0 .. 7) of sphere s, clamped into 63 Hz .. 8 kHz. */
static int nm_band(const struct sph *s)
{
    int n = band_index(s->f_Hz, 0);
    if (n < NM_LO) n = NM_LO;
    if (n > NM_HI) n = NM_HI;
    return n - NM_LO;
}

static int nm_check(const struct sph_set *set, struct err *e)
{
    for (int i = 0; i < set->n; i++) {
        const struct sph *s = &set->s[i];
        if (strcmp(s->source, set->s[0].source) != 0)
            return err_set(e,
                           "%s:%ld: waypoint %lld has sources '%s' and '%s': export one "
                           "source (--source), or sum them first",
                           s->file, s->line, set->st.wp, set->s[0].source, s->source);
        if (s->m == 0)
            return err_set(e,
                           "%s:%ld: an overall level (m = 0) has no band: export the "
                           "harmonics",
                           s->file, s->line);
        if (!sph_same_grid(s, &set->s[0]))
            return err_set(e, "%s:%ld: harmonic %lld is on another grid than harmonic %lld",
                           s->file, s->line, s->m, set->s[0].m);
    }
    return 0;
}

int export_nm_header(FILE *fp, const struct sph_set *first, const struct export_opts *o, int *bands,
                     int *nbands, struct err *e)
{
    if (nm_check(first, e)) return -1;
    int have[NM_N] = {0};
    for (int i = 0; i < first->n; i++)
        have[nm_band(&first->s[i])] = 1;
    static const char *names[NM_N] = {"63", "125", "250", "500", "1000", "2000", "4000", "8000"};
    fputs("DIR_ID,THETA,PHI", fp);
    *nbands = 0;
    for (int b = 0; b < NM_N; b++)
        if (have[b]) {
            fprintf(fp, ",%s%s", o->prefix, names[b]);
            bands[(*nbands)++] = b;
        }
    fputc('\n', fp);
    return 0;
}

int export_nm_set(FILE *fp, const struct sph_set *set, int dir_id, const int *bands, int nbands,
                  const struct export_opts *o, struct err *e)
{
    if (nm_check(set, e)) return -1;
    const struct sph *g = &set->s[0];
    size_t nd = sph_ndir(g);
    /* band levels L[b][k] */
    double *L = err_xrealloc(NULL, (size_t)nbands * nd * sizeof *L);
    double *w = err_xrealloc(NULL, nd * sizeof *w);
    for (size_t q = 0; q < (size_t)nbands * nd; q++)
        L[q] = -INFINITY;
    for (int i = 0; i < set->n; i++) {
        int b = nm_band(&set->s[i]), col = -1;
        for (int c = 0; c < nbands; c++)
            if (bands[c] == b) col = c;
        if (col < 0) {
            free(L);
            free(w);
            return err_set(e,
                           "%s:%ld: waypoint %lld has a harmonic (%g Hz) in an octave band "
                           "the first waypoint has none in",
                           set->s[i].file, set->s[i].line, set->st.wp, set->s[i].f_Hz);
        }
        for (size_t k = 0; k < nd; k++)
            L[col * nd + k] = db_add(L[col * nd + k], sph_spl(&set->s[i], k));
    }
    for (int i = 0; i < g->nlat; i++)
        for (int j = 0; j < g->nlon; j++)
            w[(size_t)i * g->nlon + j] = sph_cell_sr(g->nlat, g->nlon, i);
    double ref[NM_N];
    for (int c = 0; c < nbands; c++) {
        ref[c] = db_mean(L + c * nd, w, nd);
        if (o->reference_max) {
            ref[c] = -INFINITY;
            for (size_t k = 0; k < nd; k++)
                ref[c] = fmax(ref[c], L[c * nd + k]);
        }
        if (!isfinite(ref[c])) {
            free(L);
            free(w);
            return err_set(e, "waypoint %lld: a band without sound (every level -inf)", set->st.wp);
        }
    }
    /* PHI = 0 ahead, 90 right: phi = -lon; rows by PHI, then THETA, as
     * NoiseModelling's own tables */
    for (int j = 0; j < g->nlon; j++) {
        int jl = (g->nlon - j) % g->nlon; /* lon of index jl is 360 - phi */
        for (int i = 0; i < g->nlat; i++) {
            size_t k = (size_t)i * g->nlon + jl;
            fprintf(fp, "%d,", dir_id);
            put_num(fp, sph_lat_deg(g->nlat, i));
            fputc(',', fp);
            put_num(fp, sph_lon_deg(g->nlon, j));
            for (int c = 0; c < nbands; c++) {
                fputc(',', fp);
                double att = L[c * nd + k] - ref[c];
                /* NoiseModelling reads numbers: no sound at all is -200 dB */
                put_num(fp, isfinite(att) ? att : -200);
            }
            fputc('\n', fp);
        }
    }
    free(L);
    free(w);
    return ferror(fp) ? err_set(e, "write error on standard output") : 0;
}

/* ---- hemisphere ---- */

int export_hemi_bands(const struct sph_set *set, int *bands, int max, struct err *e)
{
    if (nm_check(set, e)) return -1;
    int n = 0;
    for (int i = 0; i < set->n; i++) {
        int b = band_index(set->s[i].f_Hz, 1);
        if (!band_nominal(b))
            return err_set(e,
                           "%s:%ld: harmonic %lld at %g Hz is outside the one-third-octave "
                           "bands 10 Hz .. 20 kHz",
                           set->s[i].file, set->s[i].line, set->s[i].m, set->s[i].f_Hz);
        int k = 0;
        while (k < n && bands[k] < b)
            k++;
        if (k < n && bands[k] == b) continue;
        if (n == max) return err_set(e, "too many bands");
        memmove(bands + k + 1, bands + k, (size_t)(n - k) * sizeof *bands);
        bands[k] = b;
        n++;
    }
    return n;
}

int export_hemi_header(FILE *fp, const int *bands, int nbands, const struct export_opts *o)
{
    fputs("# noise hemisphere below the vehicle, written by vtolnoise sphere export "
          "--format hemisphere\n"
          "# theta_deg: emission angle about the lateral axis, 0 ahead (the heading), 90 straight "
          "down, 180 behind\n"
          "# phi_deg: emission angle about the longitudinal axis from straight down, + to the "
          "right (starboard), - to the left\n"
          "# direction in the heading frame (x nose, y left, z up): (cos theta, -sin theta sin "
          "phi, -sin theta cos phi)\n"
          "# L<band>_dB: sound pressure level [dB re 20 uPa] at radius_m, the tonal harmonics "
          "summed as energies into their one-third-octave band (exact base-10 edges); only bands "
          "holding a harmonic\n"
          "# alpha_disk_deg = pitch - gamma; levels heard by microphones moving with the "
          "vehicle; no absorption applied\n",
          fp);
    for (const char *h = o->history; h && *h;) {
        const char *nl = strchr(h, '\n');
        size_t len = nl ? (size_t)(nl - h) : strlen(h);
        fprintf(fp, "# history: %.*s\n", (int)len, h);
        h += len + (nl != NULL);
    }
    fputs("wp,t_s,V_mps,alpha_disk_deg,radius_m,theta_deg,phi_deg", fp);
    for (int b = 0; b < nbands; b++)
        fprintf(fp, ",L%s_dB", band_nominal(bands[b]));
    fputc('\n', fp);
    return 0;
}

int export_hemi_set(FILE *fp, const struct sph_set *set, const int *bands, int nbands,
                    const struct export_opts *o, struct err *e)
{
    int mine[64], n = export_hemi_bands(set, mine, 64, e);
    if (n < 0) return -1;
    for (int i = 0; i < n; i++) {
        int found = 0;
        for (int b = 0; b < nbands; b++)
            found |= bands[b] == mine[i];
        if (!found)
            return err_set(e,
                           "%s:%ld: waypoint %lld has a harmonic in band %s Hz, which the "
                           "first waypoint has not",
                           set->file, set->line, set->st.wp, band_nominal(mine[i]));
    }
    int nth = (int)lround(180 / o->step_deg), nph = nth;
    double *p2 = err_xrealloc(NULL, (size_t)nbands * sizeof *p2);
    for (int it = 0; it <= nth; it++)
        for (int ip = 0; ip <= nph; ip++) {
            double th = it * o->step_deg * M_PI / 180, ph = (-90 + ip * o->step_deg) * M_PI / 180;
            double dx = cos(th), dy = -sin(th) * sin(ph), dz = -sin(th) * cos(ph);
            double lat = asin(fmax(-1, fmin(1, dz))) * 180 / M_PI;
            double lon = atan2(dy, dx) * 180 / M_PI;
            for (int b = 0; b < nbands; b++)
                p2[b] = 0;
            for (int i = 0; i < set->n; i++) {
                int b = band_index(set->s[i].f_Hz, 1), c = 0;
                while (bands[c] != b)
                    c++;
                p2[c] += sph_sample_p2(&set->s[i], lat, lon);
            }
            fprintf(fp, "%lld,", set->st.wp);
            double lead[5] = {set->st.t_s, set->st.V_mps, render_alpha_disk_deg(&set->st),
                              set->s[0].radius_m, it * o->step_deg};
            for (int q = 0; q < 5; q++) {
                put_num(fp, lead[q]);
                fputc(',', fp);
            }
            put_num(fp, -90 + ip * o->step_deg);
            for (int b = 0; b < nbands; b++) {
                fputc(',', fp);
                put_num(fp, 10 * log10(p2[b] / (WEIGHT_P_REF_PA * WEIGHT_P_REF_PA)));
            }
            fputc('\n', fp);
        }
    free(p2);
    return ferror(fp) ? err_set(e, "write error on standard output") : 0;
}
