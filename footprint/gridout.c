/* gridout: ESRI ASCII grids and GeoJSON contour polygons.  See gridout.h. */
#include "gridout.h"

#include "afile.h"
#include "num.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void put_num(FILE *fp, double v)
{
    char buf[NUM_BUFSIZE];
    num_format_double(v, buf);
    fputs(buf, fp);
}

int asc_write(const char *path, const struct contour_grid *g, struct err *e)
{
    struct afile out; /* a temporary renamed over path when whole */
    if (afile_open(&out, path, e)) return -1;
    FILE *fp = out.fp;
    fprintf(fp, "ncols %d\nnrows %d\nxllcorner ", g->nx, g->ny);
    put_num(fp, g->x0 - g->dx / 2);
    fputs("\nyllcorner ", fp);
    put_num(fp, g->y0 - g->dy / 2);
    if (fabs(g->dx - g->dy) <= 1e-12 * g->dx) {
        fputs("\ncellsize ", fp);
        put_num(fp, g->dx);
    } else {
        fputs("\ndx ", fp);
        put_num(fp, g->dx);
        fputs("\ndy ", fp);
        put_num(fp, g->dy);
    }
    fprintf(fp, "\nNODATA_value %d\n", GRIDOUT_NODATA);
    for (int j = g->ny - 1; j >= 0; j--) {
        for (int i = 0; i < g->nx; i++) {
            double v = g->v[(size_t)j * g->nx + i];
            if (i) putc(' ', fp);
            if (isfinite(v))
                put_num(fp, v);
            else
                fprintf(fp, "%d", GRIDOUT_NODATA);
        }
        putc('\n', fp);
    }
    return afile_close(&out, e);
}

static void put_ring(FILE *fp, const struct polyline *p)
{
    fputs("[", fp);
    for (int k = 0; k <= p->n; k++) { /* the first position again closes it */
        int q = k % p->n;
        fputs(k ? ",[" : "[", fp);
        put_num(fp, p->x[q]);
        putc(',', fp);
        put_num(fp, p->y[q]);
        putc(']', fp);
    }
    fputs("]", fp);
}

double contour_region_area(const struct contour_grid *g, double level)
{
    struct contour_set rings;
    contour_rings(g, level, &rings);
    double a = 0;
    for (int r = 0; r < rings.n; r++)
        a += contour_ring_area(&rings.p[r]);
    contour_set_free(&rings);
    return a;
}

int geojson_write(const char *path, const struct contour_grid *g, const double *levels, int n,
                  const char *column, struct err *e)
{
    struct afile out; /* a temporary renamed over path when whole */
    if (afile_open(&out, path, e)) return -1;
    FILE *fp = out.fp;
    fputs("{\"type\":\"FeatureCollection\",\"features\":[", fp);
    for (int l = 0; l < n; l++) {
        struct contour_set rings;
        contour_rings(g, levels[l], &rings);
        int *owner = err_xrealloc(NULL, (size_t)(rings.n ? rings.n : 1) * sizeof *owner);
        contour_owners(&rings, owner);
        double area = 0;
        for (int r = 0; r < rings.n; r++)
            area += contour_ring_area(&rings.p[r]);
        fprintf(fp, "%s\n{\"type\":\"Feature\",\"properties\":{\"metric\":\"%s\",\"level_dB\":",
                l ? "," : "", column);
        put_num(fp, levels[l]);
        fputs(",\"area_m2\":", fp);
        put_num(fp, area);
        fputs("},\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[", fp);
        int first = 1;
        for (int r = 0; r < rings.n; r++) {
            if (owner[r] != r) continue;
            fputs(first ? "\n[" : ",\n[", fp);
            first = 0;
            put_ring(fp, &rings.p[r]);
            for (int h = 0; h < rings.n; h++)
                if (owner[h] == r && h != r) {
                    putc(',', fp);
                    put_ring(fp, &rings.p[h]);
                }
            putc(']', fp);
        }
        fputs("]}}", fp);
        free(owner);
        contour_set_free(&rings);
    }
    fputs("\n]}\n", fp);
    return afile_close(&out, e);
}
