#include "observers.h"

#include "rec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int sphere_nlon(double step_deg)
{
    return (int)floor(360 / step_deg - 1e-9) + 1;
}

int observers_sphere_count(double step_deg)
{
    return ((int)floor(180 / step_deg + 1e-9) + 1) * sphere_nlon(step_deg);
}

void observers_sphere(double Rs, double step_deg, struct observers *ob)
{
    int nlon = sphere_nlon(step_deg);
    ob->n = observers_sphere_count(step_deg);
    ob->mic = err_xrealloc(NULL, sizeof *ob->mic * ob->n);
    ob->lat_deg = err_xrealloc(NULL, sizeof(double) * ob->n);
    ob->lon_deg = err_xrealloc(NULL, sizeof(double) * ob->n);
    ob->radius_m = err_xrealloc(NULL, sizeof(double) * ob->n);
    for (int q = 0; q < ob->n; q++) {
        ob->lat_deg[q] = -90 + q / nlon * step_deg, ob->lon_deg[q] = q % nlon * step_deg;
        ob->radius_m[q] = Rs;
        ob->mic[q] = v3_scale(
            frame_sphere_dir(ob->lat_deg[q] * M_PI / 180, ob->lon_deg[q] * M_PI / 180), Rs);
    }
}

const struct observers *observers_of_waypoint(const struct observers *fixed, double Rs_m,
                                              double step_deg, struct observers *grid)
{
    *grid = (struct observers){0};
    if (fixed->n) return fixed;
    observers_sphere(Rs_m, step_deg, grid);
    return grid;
}

void observers_free(struct observers *ob)
{
    free(ob->mic), free(ob->lat_deg), free(ob->lon_deg), free(ob->radius_m);
    memset(ob, 0, sizeof *ob);
}

int observers_read(const char *path, struct observers *ob, struct err *e)
{
    struct rec_reader *r = rec_open_path(path, NULL, 0, e);
    if (!r) return -1;
    int h[3], st, cap = ob->n;
    const char *names[3] = {"x_m", "y_m", "z_m"};
    for (int k = 0; k < 3; k++)
        if (rec_bind(r, names[k], "m", REC_FLOAT64, REC_REQUIRED, &h[k], e)) {
            rec_close(r);
            return -1;
        }
    while ((st = rec_next(r, e)) > 0) {
        if (ob->n == cap) {
            cap = cap ? 2 * cap : 64;
            ob->mic = err_xrealloc(ob->mic, sizeof *ob->mic * cap);
            ob->lat_deg = err_xrealloc(ob->lat_deg, sizeof(double) * cap);
            ob->lon_deg = err_xrealloc(ob->lon_deg, sizeof(double) * cap);
            ob->radius_m = err_xrealloc(ob->radius_m, sizeof(double) * cap);
        }
        vec3 p = v3(rec_num(r, h[0]), rec_num(r, h[1]), rec_num(r, h[2]));
        double d = v3_norm(p);
        if (!(d > 0) || !isfinite(d)) {
            err_set(e, "%s:%ld: an observer at the centre of gravity (or not finite)",
                    rec_filename(r), rec_line(r));
            st = -1;
            break;
        }
        double lon = atan2(p.y, p.x) * 180 / M_PI;
        ob->mic[ob->n] = p, ob->radius_m[ob->n] = d;
        ob->lat_deg[ob->n] = asin(fmax(-1, fmin(1, p.z / d))) * 180 / M_PI;
        ob->lon_deg[ob->n] = lon < 0 ? lon + 360 : lon;
        ob->n++;
    }
    if (st == 0 && !ob->n) st = err_set(e, "%s: no observers", rec_filename(r));
    rec_close(r);
    return st < 0 ? -1 : 0;
}
