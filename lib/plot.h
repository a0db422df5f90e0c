/* plot: figures on cairo, written as PNG or SVG (chosen by the file's
 * extension): colour maps, value grids drawn as raster images, axes with nice
 * tick values, a colour bar, titles and text, lines and markers.  What the
 * map-drawing stages (sphere, footprint) share; each lays out its own figure.
 *
 * Page units are pixels of a PNG or points of an SVG, from the top left corner
 * of the page, y down.  An axes maps a data window onto a page rectangle with
 * y up.  Text is UTF-8 in the sans-serif face.  No state outside a struct plot;
 * nothing is printed. */
#ifndef VTOL_PLOT_H
#define VTOL_PLOT_H

#include "err.h"

#include <cairo.h>
#include <stddef.h>

/* An sRGB colour, components in [0, 1]. */
struct plot_rgb {
    double r, g, b;
};

enum plot_cmap {
    /* perceptually uniform, dark violet - blue - green - yellow (a fit to the
     * published viridis table): levels */
    PLOT_CMAP_SEQUENTIAL,
    /* blue - light neutral grey - red, lightness symmetric about the middle
     * (built in CIELAB): differences, with the middle at 0 */
    PLOT_CMAP_DIVERGING,
};

/* The colour of "no data" (NaN): a neutral mid grey that neither map holds. */
extern const struct plot_rgb plot_nodata;

/* The colour of t on the map: t in [0, 1], clamped outside; NaN gives
 * plot_nodata. */
struct plot_rgb plot_cmap_rgb(enum plot_cmap map, double t);

/* A value range lo < hi, drawn from the first to the last colour of a map. */
struct plot_range {
    double lo, hi;
};

/* The position t in [0, 1] of v in r (not clamped; NaN stays NaN). */
double plot_range_t(struct plot_range r, double v);

/* Parses "LO:HI" (finite numbers, LO < HI).  Returns 0, or -1 with e set. */
int plot_range_parse(const char *s, struct plot_range *r, struct err *e);

/* The automatic range of the finite values of v[0..n) (NaN and infinities
 * left out): [min, max] widened to whole multiples of a nice step (about six
 * steps).  If span_max > 0 and max - min exceeds it, the lower end is raised to
 * max - span_max first (levels far below the maximum then share the lowest
 * colour).  A constant field gets [v - 1, v + 1].  Returns 0, or -1 if no value
 * is finite (r untouched). */
int plot_range_auto(const double *v, size_t n, double span_max, struct plot_range *r);

/* The symmetric range [-a, a] for differences: a = the largest finite |v|
 * rounded up to a nice number (1 when every finite value is 0).  Returns 0, or
 * -1 if no value is finite. */
int plot_range_symmetric(const double *v, size_t n, struct plot_range *r);

#define PLOT_MAX_TICKS 64

/* Tick values, increasing, and the step between them. */
struct plot_ticks {
    int n;
    double step;
    double v[PLOT_MAX_TICKS];
};

/* Ticks at the multiples of a nice step (1, 2 or 5 times a power of ten) that
 * lie in [lo, hi], at most about `target` of them. */
void plot_ticks_nice(double lo, double hi, int target, struct plot_ticks *t);

/* Ticks at the multiples of step that lie in [lo, hi] (at most
 * PLOT_MAX_TICKS, from lo). */
void plot_ticks_step(double lo, double hi, double step, struct plot_ticks *t);

/* The label of tick value v: as many decimals as step needs (at most 6), and
 * never "-0". */
void plot_tick_label(double v, double step, char *buf, size_t size);

/* ---- figures ---- */

struct plot;

/* A white page of width x height units to be written to path: PNG if the path
 * ends in ".png", SVG if in ".svg" (any case); another ending is an error.
 * The file is created here (a temporary beside path: lib/afile), so that a
 * path that cannot be written fails before anything is drawn.  Returns NULL
 * with e set on error. */
struct plot *plot_open(const char *path, double width, double height, struct err *e);

/* Writes the figure, closes the file, renames it to the path and frees p.
 * Returns 0, or -1 with e set (a drawing or write error, a full disk: the
 * temporary is then removed and a file already at the path left as it was). */
int plot_close(struct plot *p, struct err *e);

/* Frees p without writing, and removes the temporary (for error paths): a
 * file already at the path is left as it was. */
void plot_discard(struct plot *p);

/* Frees the font caches cairo and fontconfig keep for the whole process; call
 * it once at the end of a program that drew figures (leak checkers report the
 * caches otherwise).  No plot may be open. */
void plot_release(void);

/* The cairo context, for drawing of a stage's own (page units). */
cairo_t *plot_cairo(struct plot *p);

/* An axes: the data window [x0, x1] x [y0, y1] drawn in the page rectangle
 * (left, top, width, height), x to the right and y up. */
struct plot_axes {
    double left, top, width, height;
    double x0, x1, y0, y1;
};

/* Shrinks the page rectangle of a about its centre so that a data unit has
 * the same length along x and y (maps). */
void plot_axes_equal(struct plot_axes *a);

/* The page position of the data point (x, y). */
void plot_axes_page(const struct plot_axes *a, double x, double y, double *px, double *py);

/* Text at the page point (x, y), turned counter-clockwise by angle [rad].  ax
 * is the fraction of the text's advance left of the point (0 left-aligned,
 * 0.5 centred, 1 right-aligned), ay that of its height above it (0 the top of
 * the font at the point, 1 its bottom).  size in page units. */
void plot_text(struct plot *p, double x, double y, double size, double ax, double ay, double angle,
               int bold, const char *utf8);

/* The advance width of the text at size. */
double plot_text_width(struct plot *p, double size, int bold, const char *utf8);

/* The frame of a, with tick marks (outwards) and their labels for xt under it
 * and yt left of it (either may be NULL), and the axis titles xlabel, ylabel
 * (NULL for none).  size: the font size of the labels. */
void plot_axes_frame(struct plot *p, const struct plot_axes *a, const struct plot_ticks *xt,
                     const struct plot_ticks *yt, const char *xlabel, const char *ylabel,
                     double size);

/* A value grid as a raster image in a, clipped to its window: the cell of
 * v[j * nx + i] is the rectangle of size |dx| x |dy| centred on the data point
 * (xc0 + i dx, yc0 + j dy), in the colour of map over r (NaN in plot_nodata).
 * Cells are drawn flat, without smoothing.  Returns 0, or -1 with e set (a
 * grid cairo cannot hold). */
int plot_raster(struct plot *p, const struct plot_axes *a, const double *v, int nx, int ny,
                double xc0, double dx, double yc0, double dy, enum plot_cmap map,
                struct plot_range r, struct err *e);

/* A vertical colour bar in the page rectangle (left, top, width, height): the
 * map from r.lo at the bottom edge to r.hi at the top edge, with a frame, the
 * ticks t (NULL: nice ticks of r) and their labels on the right, and label (NULL
 * for none) turned upright beside them.  size: the font size. */
void plot_colorbar(struct plot *p, double left, double top, double width, double height,
                   enum plot_cmap map, struct plot_range r, const struct plot_ticks *t,
                   const char *label, double size);

/* A line through the n data points (x[i], y[i]) in a, clipped to its window;
 * a NaN coordinate breaks it; closed joins the last point to the first. */
void plot_line(struct plot *p, const struct plot_axes *a, const double *x, const double *y, int n,
               struct plot_rgb colour, double width, int closed);

enum plot_marker { PLOT_MARK_CIRCLE, PLOT_MARK_SQUARE, PLOT_MARK_TRIANGLE_DOWN, PLOT_MARK_CROSS };

/* A marker of page size `size` at the data point (x, y) of a (not clipped),
 * filled with fill and outlined in edge (a cross is drawn in edge only). */
void plot_marker(struct plot *p, const struct plot_axes *a, double x, double y,
                 enum plot_marker kind, double size, struct plot_rgb fill, struct plot_rgb edge);

#endif
