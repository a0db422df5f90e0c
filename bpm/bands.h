/* bands: base-10 1/3-octave bands (IEC 61260-1): band n has the exact
 * centre 10^(n/10) Hz and edges 10^((n -+ 0.5)/10) (n 13 is 20 Hz, n 43 is
 * 20 kHz), and a band spectrum moved by a Doppler factor and shared out over
 * the bands it then covers (docs/physics.md §7.2). */
#ifndef BPM_BANDS_H
#define BPM_BANDS_H

double bands_centre(int n);
void bands_edges(int n, double *lo, double *hi);

/* Adds to out[0..nout) (bands m0 ..) the mean-square pressures src[0..nsrc)
 * (bands n0 ..) with every frequency multiplied by d (> 0): each source
 * band's energy, spread evenly over its frequencies, goes to the output
 * bands in proportion to the frequencies they share.  Returns the energy
 * that falls outside the output bands. */
double bands_shift(const double *src, int n0, int nsrc, double d, double *out, int m0, int nout);

/* The ratio of the frequency heard to the frequency emitted by a source
 * moving at v_src (m/s) towards unit direction r (source to observer, in the
 * air), heard by an observer moving at mach_obs times c0 along unit x: the
 * co-moving sphere's microphones move with the vehicle. */
double bands_doppler(const double r[3], const double v_src[3], const double x[3], double mach_obs,
                     double c0);

#endif
