/* observers: where hanson's microphones are, the noise sphere's grid or
 * the points of an --observers table; positions in the heading frame from
 * the centre of gravity, moving with the vehicle. */
#ifndef HANSON_OBSERVERS_H
#define HANSON_OBSERVERS_H

#include "err.h"
#include "frame.h"

struct observers {
    int n;
    vec3 *mic;
    double *lat_deg, *lon_deg, *radius_m;
};

/* The sphere's lat/lon grid at radius Rs_m, every step_deg (which divides
 * 180): the poles once per longitude, longitudes from 0 up to below 360. */
void observers_sphere(double Rs_m, double step_deg, struct observers *ob);

/* The number of directions of that grid, without making it. */
int observers_sphere_count(double step_deg);

/* A table of x_m, y_m, z_m (any schema, or plain CSV) appended to ob.
 * Returns 0, or -1 with e naming the file and line (a point at the centre
 * of gravity, no points, a bad record). */
int observers_read(const char *path, struct observers *ob, struct err *e);

/* The observers of a waypoint: the table fixed if it has any (--observers),
 * else the sphere of radius Rs_m every step_deg, made in grid (observers_free
 * it after the waypoint). */
const struct observers *observers_of_waypoint(const struct observers *fixed, double Rs_m,
                                              double step_deg, struct observers *grid);

void observers_free(struct observers *ob);

#endif
