/* profile: the stratified, moving atmosphere the rays run through: sound
 * speed c(z), wind v(z) = (vx, vy, 0), density, and the ISO 9613-1
 * absorption, from a table (atmosphere/1, beamtrace -a FILE) or uniform.
 *
 * Between the table's rows the temperature, the wind components, the
 * humidity and the pressure are natural cubic splines (linear with two rows),
 * so that c, v and their first two derivatives, which the dynamic ray
 * equations need (docs/physics.md §5.2), are continuous; outside the table the end
 * values hold (derivatives 0). */
#ifndef BEAMTRACE_PROFILE_H
#define BEAMTRACE_PROFILE_H

#include "err.h"

/* The medium at one height, with the z derivatives (1 = d/dz, 2 = d2/dz2). */
struct medium {
    double c, c1, c2;    /* sound speed [m/s] */
    double vx, vx1, vx2; /* wind towards +x [m/s] */
    double vy, vy1, vy2; /* wind towards +y [m/s] */
    double rho;          /* density [kg/m3] */
};

struct profile;

/* Reads an atmosphere/1 table (z_m, T_K, wind_x_mps, wind_y_mps, rh_pct,
 * optionally p_Pa; z increasing, at least 2 rows).  Without p_Pa the pressure
 * is the ISA one at each height.  NULL with e set (file, line, column). */
struct profile *profile_read(const char *path, struct err *e);

/* Uniform quiescent air at T_K, p_Pa and rh_pct. */
struct profile *profile_uniform(double T_K, double p_Pa, double rh_pct);

void profile_free(struct profile *p);

/* 1 when the profile is uniform and still (straight rays). */
int profile_is_homogeneous(const struct profile *p);

/* The table's height range (-inf, +inf for uniform air). */
void profile_range(const struct profile *p, double *z0, double *z1);

/* The medium at height z. */
void profile_at(const struct profile *p, double z, struct medium *m);

/* 1 when a ray at height z with slowness s may turn back vertically: above
 * z (dir +1) or below it (dir -1) the horizontal slowness could meet
 * c |s_h| + v.s_h = 1 somewhere (a bound from the profile's extremes on a
 * 1 m grid; 0 in uniform air). */
int profile_may_turn(const struct profile *p, double z, double sx, double sy, int dir);

/* Temperature [K], pressure [Pa] and relative humidity [%] at height z. */
void profile_air(const struct profile *p, double z, double *T_K, double *p_Pa, double *rh_pct);

/* A table of the ISO 9613-1 absorption at frequency f_Hz against height, for
 * profile_absorption; built once per frequency. */
struct absorption {
    double f_Hz, z0, dz;
    int n;
    double *a_dBpm; /* n values, dz apart from z0 (1 value if uniform) */
};

int absorption_init(struct absorption *a, const struct profile *p, double f_Hz);
void absorption_free(struct absorption *a);

/* The absorption [dB/m] at height z (linear between the table's points). */
double absorption_at(const struct absorption *a, double z);

#endif
