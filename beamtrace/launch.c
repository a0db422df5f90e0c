/* launch: the launch grid and the noise sphere's levels (see launch.h). */
#include "launch.h"

#include "err.h"

#include <math.h>
#include <stdlib.h>

/* The rings of spacing dtheta: their count. */
static int rings(double dtheta)
{
    int n1 = (int)lround(M_PI / dtheta);
    return n1 < 2 ? 2 : n1;
}

double launch_count(double dtheta)
{
    int n1 = rings(dtheta);
    double d1 = M_PI / n1, total = 0;
    for (int i = 0; i < n1; i++) {
        double lat = -M_PI / 2 + (i + 0.5) * d1;
        int n2 = (int)lround(2 * M_PI * cos(lat) / d1);
        total += n2 < 3 ? 3 : n2;
    }
    return total;
}

int launch_grid(double dtheta, double heading, struct launch_dir **out)
{
    /* grid frame: e1 straight down, e2 forward along the heading, the pole
     * axis a = e1 x e2 to the vehicle's right */
    vec3 e1 = v3(0, 0, -1), e2 = frame_heading_to_earth(v3(1, 0, 0), heading);
    vec3 a = v3_cross(e1, e2);
    int n1 = rings(dtheta);
    double d1 = M_PI / n1;
    int total = (int)launch_count(dtheta);
    struct launch_dir *L = err_xrealloc(NULL, (size_t)total * sizeof *L);
    int k = 0;
    for (int i = 0; i < n1; i++) {
        double lat = -M_PI / 2 + (i + 0.5) * d1;
        int n2 = (int)lround(2 * M_PI * cos(lat) / d1);
        if (n2 < 3) n2 = 3;
        double d2 = 2 * M_PI / n2, cl = cos(lat), sl = sin(lat);
        for (int j = 0; j < n2; j++) {
            double lon = j * d2, co = cos(lon), so = sin(lon);
            vec3 r = v3_add(v3_add(v3_scale(e1, cl * co), v3_scale(e2, cl * so)), v3_scale(a, sl));
            vec3 dlat =
                v3_add(v3_add(v3_scale(e1, -sl * co), v3_scale(e2, -sl * so)), v3_scale(a, cl));
            vec3 dlon = v3_add(v3_scale(e1, -cl * so), v3_scale(e2, cl * co));
            L[k++] = (struct launch_dir){r, {v3_scale(dlat, d1), v3_scale(dlon, d2)}};
        }
    }
    *out = L;
    return total;
}

/* The grid value at latitude index i (continued across the poles) and
 * longitude index j (periodic). */
static double complex node(const struct sphere_grid *g, int i, int j)
{
    int across = g->nlon % 2 == 0;
    double top = g->lat0 + (g->nlat - 1) * g->dlat;
    if (i < 0) {
        if (across && fabs(g->lat0 + M_PI / 2) < 1e-9)
            i = -i, j += g->nlon / 2;
        else
            i = 0;
    } else if (i >= g->nlat) {
        if (across && fabs(top - M_PI / 2) < 1e-9)
            i = 2 * (g->nlat - 1) - i, j += g->nlon / 2;
        else
            i = g->nlat - 1;
    }
    if (i < 0) i = 0;
    if (i >= g->nlat) i = g->nlat - 1;
    j %= g->nlon;
    if (j < 0) j += g->nlon;
    return g->p[(size_t)i * g->nlon + j];
}

/* Catmull-Rom weights at fraction u of the interval between the middle two
 * of four nodes. */
static void cr_weights(double u, double w[4])
{
    double u2 = u * u, u3 = u2 * u;
    w[0] = 0.5 * (-u3 + 2 * u2 - u);
    w[1] = 0.5 * (3 * u3 - 5 * u2 + 2);
    w[2] = 0.5 * (-3 * u3 + 4 * u2 + u);
    w[3] = 0.5 * (u3 - u2);
}

double complex sphere_grid_at(const struct sphere_grid *g, vec3 d)
{
    double lat, lon;
    frame_dir_latlon(d, &lat, &lon);
    double x = (lat - g->lat0) / g->dlat;
    double y = (lon - g->lon0) / g->dlon;
    y -= g->nlon * floor(y / g->nlon);
    if (g->nlat == 1) x = 0;
    int i = (int)floor(x), j = (int)floor(y);
    if (i >= g->nlat - 1 && g->nlat > 1) i = g->nlat - 2;
    double wi[4], wj[4];
    cr_weights(x - i, wi);
    cr_weights(y - j, wj);
    double complex s = 0;
    for (int a = 0; a < 4; a++) {
        double complex row = 0;
        for (int b = 0; b < 4; b++)
            row += wj[b] * node(g, i - 1 + a, j - 1 + b);
        s += wi[a] * row;
    }
    return s;
}

void launch_visual(vec3 r, double heading, double gamma, double M, double Rs, vec3 *d, double *r_e)
{
    vec3 rh = frame_earth_to_heading(r, heading);
    vec3 w = v3_sub(rh, v3_scale(v3(cos(gamma), 0, sin(gamma)), M));
    double n = v3_norm(w);
    *d = v3_scale(w, 1 / n);
    *r_e = Rs / n;
}
