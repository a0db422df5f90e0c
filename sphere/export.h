/* export: spheres in the directivity formats of other noise tools.
 *
 * NoiseModelling (its DIRECTIVITY table, a CSV file for CSVREAD): columns
 * DIR_ID, THETA (elevation, -90 down .. 90 up), PHI (azimuth, 0 ahead, 90 to
 * the right, 0 .. 360) in degrees, then one column per octave band,
 * <prefix><band> (HZ63 .. HZ8000), holding the attenuation in dB that
 * NoiseModelling adds to the source's band power: the band level at that
 * direction less its energy mean over the sphere (the directivity index; or
 * less its maximum with reference_max).  The harmonics are summed as energies
 * into the octave band holding them (exact base-10 edges; below 63 Hz or above
 * 8 kHz into the end band); bands without a harmonic are not written.  One
 * DIR_ID per waypoint.
 *
 * Hemisphere (in the manner of the hemisphere tables of NORAH and ECAC Doc 32
 * style rotorcraft methods): the lower half only, on emission angles theta
 * (0 ahead, 90 straight down, 180 behind, about the lateral axis) and phi
 * (about the longitudinal axis from straight down, + to the right), d = (cos
 * theta, -sin theta sin phi, -sin theta cos phi) in the heading frame; the
 * sound pressure levels at the sphere's radius in one-third-octave bands
 * (tones summed as energies into their band), interpolated from the sphere;
 * '#' comment lines first say what the table holds, then a header row and one
 * row per waypoint and direction: wp, t_s, V_mps, alpha_disk_deg, radius_m,
 * theta_deg, phi_deg, L<band>_dB... */
#ifndef SPHERE_EXPORT_H
#define SPHERE_EXPORT_H

#include "grid.h"

#include <stdio.h>

struct export_opts {
    int reference_max;   /* NoiseModelling: attenuation relative to the maximum, not the mean */
    const char *prefix;  /* NoiseModelling band column prefix, "HZ" or "LW" */
    double step_deg;     /* hemisphere: angle step */
    const char *history; /* comment lines of the hemisphere table, '\n'-separated */
};

/* The band of f: n with exact midband 1000 * 10^(n/10) for one-third octaves
 * (third = 1) or 1000 * 10^(3n/10) for octaves (third = 0), edges at the
 * midband times 10^(-+1/20) (10^(-+3/20)); f on an edge is in the lower band. */
int band_index(double f_Hz, int third);
/* The nominal frequency of one-third-octave band n (n = -20 .. 13: "10" ..
 * "20000"), or NULL outside. */
const char *band_nominal(int n_third);

/* Writes the header line of a NoiseModelling table. */
int export_nm_header(FILE *fp, const struct sph_set *first, const struct export_opts *o, int *bands,
                     int *nbands, struct err *e);
/* Writes the rows of one waypoint (one source) with DIR_ID dir_id. */
int export_nm_set(FILE *fp, const struct sph_set *set, int dir_id, const int *bands, int nbands,
                  const struct export_opts *o, struct err *e);

/* The bands (third octaves) the hemisphere table of set has. */
int export_hemi_bands(const struct sph_set *set, int *bands, int max, struct err *e);
int export_hemi_header(FILE *fp, const int *bands, int nbands, const struct export_opts *o);
int export_hemi_set(FILE *fp, const struct sph_set *set, const int *bands, int nbands,
                    const struct export_opts *o, struct err *e);

#endif
